//! What the tests of FMU states, derivatives and reset share: an instance of any FMU driven
//! through the exported C functions (`Fmu`), its input program, and the offsets of the
//! serialized format of `crate::fmi::state`.

use std::ffi::CString;
use std::ptr;

use crate::fmi::exports::*;
use crate::fmi::hash::fnv1a64;
use crate::fmi::logging::CallbackFunctions;
use crate::fmi::types::{fmi2Component, fmi2FMUstate, fmi2Status};
use crate::fmi::{Causality, FmuAdapter, FmuDescription, VariableKind};
use crate::fmi2Instantiate;
use crate::fmus::toy::ToyOscillator;

/// Callbacks without a logger (every member may be NULL, FMI 2.0 §2.1.5).
pub(super) const NO_LOGGER: CallbackFunctions = CallbackFunctions {
    logger: None,
    allocate_memory: None,
    free_memory: None,
    step_finished: None,
    component_environment: ptr::null_mut(),
};

pub(super) fn adapter(model_identifier: &str) -> &'static dyn FmuAdapter {
    if model_identifier == "ToyOscillator" {
        return &ToyOscillator;
    }
    crate::fmus::adapters()
        .iter()
        .copied()
        .find(|a| a.description().model_identifier == model_identifier)
        .unwrap()
}

pub(super) struct Fmu {
    pub(super) c: fmi2Component,
    pub(super) description: &'static FmuDescription,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

impl Fmu {
    pub(super) fn new(model_identifier: &str) -> Fmu {
        let description = adapter(model_identifier).description();
        let name = CString::new(format!("{model_identifier}-test")).unwrap();
        let guid = CString::new(description.guid()).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                ptr::null(),
                &NO_LOGGER,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        Fmu { c, description }
    }

    pub(super) fn vr(&self, name: &str) -> u32 {
        self.description.index_of(name).unwrap() as u32
    }

    pub(super) fn has(&self, name: &str) -> bool {
        self.description.index_of(name).is_some()
    }

    pub(super) fn set_integer(&self, name: &str, value: i32) {
        let status = unsafe { fmi2SetInteger(self.c, &self.vr(name), 1, &value) };
        assert_eq!(status, fmi2Status::Ok, "{name}");
    }

    pub(super) fn set_real(&self, name: &str, value: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &self.vr(name), 1, &value) }
    }

    pub(super) fn get_real(&self, name: &str) -> f64 {
        let mut value = f64::NAN;
        let status = unsafe { fmi2GetReal(self.c, &self.vr(name), 1, &mut value) };
        assert_eq!(status, fmi2Status::Ok, "{name}");
        value
    }

    /// Small track sizes, so that the tests stay fast.
    pub(super) fn small(&self) {
        if self.has("track.sleeperCount") {
            self.set_integer("track.sleeperCount", 30);
            self.set_integer("track.modeCount", 30);
            self.set_integer("monitor.sleeper", 15);
        }
    }

    pub(super) fn initialize(&self, stop: f64) {
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 1, stop),
                fmi2Status::Ok
            );
            assert_eq!(fmi2EnterInitializationMode(self.c), fmi2Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(self.c), fmi2Status::Ok);
        }
    }

    pub(super) fn real_vrs(&self) -> Vec<u32> {
        (0..self.description.variables.len() as u32)
            .filter(|&vr| self.description.variables[vr as usize].is_real())
            .collect()
    }

    /// The bits of every Real value.
    pub(super) fn snapshot_bits(&self) -> Vec<u64> {
        let vrs = self.real_vrs();
        let mut values = vec![0.0; vrs.len()];
        let status = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        assert_eq!(status, fmi2Status::Ok);
        values.iter().map(|v| v.to_bits()).collect()
    }

    pub(super) fn inputs(&self) -> Vec<(u32, f64)> {
        self.description
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Input && v.is_real())
            .map(|(vr, v)| match v.kind {
                VariableKind::Real { start, .. } => (vr as u32, start.unwrap_or(0.0)),
                _ => (vr as u32, 0.0),
            })
            .collect()
    }

    /// The input program: every Real input wobbles around its start value, with its slope
    /// set as the 1st input derivative where the FMU interpolates inputs.
    pub(super) fn set_inputs(&self, step: usize) {
        for (position, (vr, start)) in self.inputs().into_iter().enumerate() {
            let amplitude = 1e-3 * start.abs() + 1e-6;
            let phase = 0.3 * step as f64 + position as f64;
            let value = start + amplitude * phase.sin();
            let slope = amplitude * 0.3 * phase.cos() / 1e-4;
            unsafe {
                assert_eq!(fmi2SetReal(self.c, &vr, 1, &value), fmi2Status::Ok);
                if self.description.can_interpolate_inputs {
                    assert_eq!(
                        fmi2SetRealInputDerivatives(self.c, &vr, 1, &1, &slope),
                        fmi2Status::Ok
                    );
                }
            }
        }
    }

    pub(super) fn step_size(&self) -> f64 {
        self.description.default_experiment.step_size
    }

    pub(super) fn time(&self) -> f64 {
        let mut time = f64::NAN;
        unsafe { fmi2GetRealStatus(self.c, 2, &mut time) };
        time
    }

    /// Steps `first..first + count` of the input program; the inputs of step `first` are
    /// set only when `set_first`. Returns the bits of every Real value after each step.
    pub(super) fn run(&self, first: usize, count: usize, set_first: bool) -> Vec<Vec<u64>> {
        let h = self.step_size();
        let mut trace = Vec::with_capacity(count);
        for k in first..first + count {
            if k > first || set_first {
                self.set_inputs(k);
            }
            let status = unsafe { fmi2DoStep(self.c, h * k as f64, h, 1) };
            assert_eq!(status, fmi2Status::Ok, "step {k}");
            trace.push(self.snapshot_bits());
        }
        trace
    }

    pub(super) fn get_state(&self) -> fmi2FMUstate {
        let mut state: fmi2FMUstate = ptr::null_mut();
        assert_eq!(
            unsafe { fmi2GetFMUstate(self.c, &mut state) },
            fmi2Status::Ok
        );
        assert!(!state.is_null());
        state
    }

    pub(super) fn serialize(&self, state: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0;
        unsafe {
            assert_eq!(
                fmi2SerializedFMUstateSize(self.c, state, &mut size),
                fmi2Status::Ok
            );
            let mut bytes = vec![0u8; size];
            assert_eq!(
                fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr(), size),
                fmi2Status::Ok
            );
            bytes
        }
    }

    pub(super) fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut state: fmi2FMUstate = ptr::null_mut();
        let status =
            unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr(), bytes.len(), &mut state) };
        (status, state)
    }

    pub(super) fn free_state(&self, mut state: fmi2FMUstate) {
        assert_eq!(
            unsafe { fmi2FreeFMUstate(self.c, &mut state) },
            fmi2Status::Ok
        );
        assert!(state.is_null());
    }
}

/// An initialized instance of the model, `steps` steps into the input program, with the
/// inputs of the next step set.
pub(super) fn running(model_identifier: &str, steps: usize) -> Fmu {
    let fmu = Fmu::new(model_identifier);
    fmu.small();
    fmu.initialize(1.0);
    fmu.run(0, steps, true);
    fmu.set_inputs(steps);
    fmu
}

pub(super) const MODELS: [&str; 4] = ["ToyOscillator", "VehicleTrack", "Vehicle", "Track"];

// ---- the serialized format (`crate::fmi::state`) -------------------------------------------

/// Offsets of the four length fields of a well-formed buffer: GUID length, value count,
/// input-derivative count and dynamic-state length (if any).
pub(super) fn length_fields(bytes: &[u8]) -> Vec<(usize, usize)> {
    let u32_at = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()) as usize;
    let mut fields = vec![(12, 4)];
    let mut at = 16 + u32_at(12) + 1 + 16;
    at += if bytes[at] == 1 { 9 } else { 1 };
    fields.push((at, 4));
    let count = u32_at(at);
    at += 4;
    for _ in 0..count {
        // Type tags: 1 Real (f64), 2 Integer (i32), 3 Boolean (one byte).
        at += match bytes[at] {
            1 => 9,
            3 => 2,
            _ => 5,
        };
    }
    fields.push((at, 4));
    at += 4 + 16 * u32_at(at);
    if bytes[at] == 1 {
        fields.push((at + 1, 8));
    }
    fields
}

pub(super) fn with_checksum(mut bytes: Vec<u8>) -> Vec<u8> {
    if bytes.len() >= 8 {
        let body = bytes.len() - 8;
        let checksum = fnv1a64(&bytes[..body]);
        bytes[body..].copy_from_slice(&checksum.to_le_bytes());
    }
    bytes
}

/// Builds the buffer of `model` with one change to the instance part, checksum fixed.
pub(super) fn edited(bytes: &[u8], edit: impl FnOnce(&mut Vec<u8>)) -> Vec<u8> {
    let mut copy = bytes.to_vec();
    edit(&mut copy);
    with_checksum(copy)
}

/// Offset of the i32 value of the variable at `vr` in a well-formed buffer.
pub(super) fn value_offset(bytes: &[u8], vr: usize) -> usize {
    let u32_at = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()) as usize;
    let mut at = 16 + u32_at(12) + 1 + 16;
    at += if bytes[at] == 1 { 9 } else { 1 };
    at += 4;
    for _ in 0..vr {
        // Type tags: 1 Real (f64), 2 Integer (i32), 3 Boolean (one byte).
        at += match bytes[at] {
            1 => 9,
            3 => 2,
            _ => 5,
        };
    }
    at + 1
}
