//! FMU states (FMI 2.0 §2.1.8), their serialization, directional derivatives (§2.1.9) and
//! fmi2Reset (§2.1.6), through the exported C functions, on the toy and the shipped adapters.

use std::cell::Cell;
use std::ffi::CString;
use std::ptr;
use std::sync::Once;

use crate::fmi::exports::*;
use crate::fmi::hash::fnv1a64;
use crate::fmi::logging::CallbackFunctions;
use crate::fmi::types::{fmi2Component, fmi2FMUstate, fmi2Status};
use crate::fmi::{Causality, FmuAdapter, FmuDescription, VariableKind};
use crate::fmi2Instantiate;
use crate::fmus::toy::ToyOscillator;

const NO_LOGGER: CallbackFunctions = CallbackFunctions {
    logger: None,
    allocate_memory: None,
    free_memory: None,
    step_finished: None,
    component_environment: ptr::null_mut(),
};

// ---- panics caught by the exports are counted per thread -----------------------------------

thread_local! {
    static PANICS: Cell<usize> = const { Cell::new(0) };
}

fn count_panics() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            PANICS.with(|count| count.set(count.get() + 1));
            previous(info);
        }));
    });
}

fn panics() -> usize {
    PANICS.with(Cell::get)
}

// ---- a small deterministic PRNG (SplitMix64) -----------------------------------------------

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next() % n as u64) as usize
        }
    }
}

// ---- driving an FMU --------------------------------------------------------------------------

fn adapter(model_identifier: &str) -> &'static dyn FmuAdapter {
    if model_identifier == "ToyOscillator" {
        return &ToyOscillator;
    }
    crate::fmus::adapters()
        .iter()
        .copied()
        .find(|a| a.description().model_identifier == model_identifier)
        .unwrap()
}

struct Fmu {
    c: fmi2Component,
    description: &'static FmuDescription,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

impl Fmu {
    fn new(model_identifier: &str) -> Fmu {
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

    fn vr(&self, name: &str) -> u32 {
        self.description.index_of(name).unwrap() as u32
    }

    fn has(&self, name: &str) -> bool {
        self.description.index_of(name).is_some()
    }

    fn set_integer(&self, name: &str, value: i32) {
        let status = unsafe { fmi2SetInteger(self.c, &self.vr(name), 1, &value) };
        assert_eq!(status, fmi2Status::Ok, "{name}");
    }

    fn set_real(&self, name: &str, value: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &self.vr(name), 1, &value) }
    }

    fn get_real(&self, name: &str) -> f64 {
        let mut value = f64::NAN;
        let status = unsafe { fmi2GetReal(self.c, &self.vr(name), 1, &mut value) };
        assert_eq!(status, fmi2Status::Ok, "{name}");
        value
    }

    /// Small track sizes, so that the tests stay fast.
    fn small(&self) {
        if self.has("track.sleeperCount") {
            self.set_integer("track.sleeperCount", 30);
            self.set_integer("track.modeCount", 30);
            self.set_integer("monitor.sleeper", 15);
        }
    }

    fn initialize(&self, stop: f64) {
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 1, stop),
                fmi2Status::Ok
            );
            assert_eq!(fmi2EnterInitializationMode(self.c), fmi2Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(self.c), fmi2Status::Ok);
        }
    }

    fn real_vrs(&self) -> Vec<u32> {
        (0..self.description.variables.len() as u32)
            .filter(|&vr| self.description.variables[vr as usize].is_real())
            .collect()
    }

    /// The bits of every Real value.
    fn snapshot_bits(&self) -> Vec<u64> {
        let vrs = self.real_vrs();
        let mut values = vec![0.0; vrs.len()];
        let status = unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        assert_eq!(status, fmi2Status::Ok);
        values.iter().map(|v| v.to_bits()).collect()
    }

    fn inputs(&self) -> Vec<(u32, f64)> {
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
    fn set_inputs(&self, step: usize) {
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

    fn step_size(&self) -> f64 {
        self.description.default_experiment.step_size
    }

    fn time(&self) -> f64 {
        let mut time = f64::NAN;
        unsafe { fmi2GetRealStatus(self.c, 2, &mut time) };
        time
    }

    /// Steps `first..first + count` of the input program; the inputs of step `first` are
    /// set only when `set_first`. Returns the bits of every Real value after each step.
    fn run(&self, first: usize, count: usize, set_first: bool) -> Vec<Vec<u64>> {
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

    fn get_state(&self) -> fmi2FMUstate {
        let mut state: fmi2FMUstate = ptr::null_mut();
        assert_eq!(
            unsafe { fmi2GetFMUstate(self.c, &mut state) },
            fmi2Status::Ok
        );
        assert!(!state.is_null());
        state
    }

    fn serialize(&self, state: fmi2FMUstate) -> Vec<u8> {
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

    fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut state: fmi2FMUstate = ptr::null_mut();
        let status =
            unsafe { fmi2DeSerializeFMUstate(self.c, bytes.as_ptr(), bytes.len(), &mut state) };
        (status, state)
    }

    fn free_state(&self, mut state: fmi2FMUstate) {
        assert_eq!(
            unsafe { fmi2FreeFMUstate(self.c, &mut state) },
            fmi2Status::Ok
        );
        assert!(state.is_null());
    }
}

/// An initialized instance of the model, `steps` steps into the input program, with the
/// inputs of the next step set.
fn running(model_identifier: &str, steps: usize) -> Fmu {
    let fmu = Fmu::new(model_identifier);
    fmu.small();
    fmu.initialize(1.0);
    fmu.run(0, steps, true);
    fmu.set_inputs(steps);
    fmu
}

const MODELS: [&str; 4] = ["ToyOscillator", "VehicleTrack", "Vehicle", "Track"];

// ---- get / set / serialize -------------------------------------------------------------------

#[test]
fn get_and_set_continue_bit_identically() {
    for model in MODELS {
        let (before, after) = (40, 60);
        let fmu = running(model, before);
        let at_state = fmu.snapshot_bits();
        let state = fmu.get_state();
        let first = fmu.run(before, after, false);
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2Status::Ok);
        assert_eq!(
            fmu.snapshot_bits(),
            at_state,
            "{model}: values right after set"
        );
        assert!((fmu.time() - fmu.step_size() * before as f64).abs() < 1e-12);
        let second = fmu.run(before, after, false);
        assert!(
            first == second,
            "{model}: the run after SetFMUstate differs"
        );
        // A state may be set again; on another instance of the same model too.
        let other = Fmu::new(model);
        assert_eq!(unsafe { fmi2SetFMUstate(other.c, state) }, fmi2Status::Ok);
        assert!(
            other.run(before, after, false) == first,
            "{model}: other instance"
        );
        // Overwriting an existing FMUstate (§2.1.8) with a later state.
        let mut reused = state;
        assert_eq!(
            unsafe { fmi2GetFMUstate(fmu.c, &mut reused) },
            fmi2Status::Ok
        );
        assert_eq!(reused, state);
        fmu.run(before + after, 5, true);
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2Status::Ok);
        assert!((fmu.time() - fmu.step_size() * (before + after) as f64).abs() < 1e-12);
        fmu.free_state(state);
    }
}

#[test]
fn serialized_states_continue_bit_identically() {
    for model in MODELS {
        let (before, after) = (30, 50);
        let fmu = running(model, before);
        let state = fmu.get_state();
        let bytes = fmu.serialize(state);
        assert_eq!(bytes.get(..8), Some(&b"RVTIFMU\0"[..]));
        let first = fmu.run(before, after, false);

        let fresh = Fmu::new(model);
        let (status, restored) = fresh.deserialize(&bytes);
        assert_eq!(status, fmi2Status::Ok, "{model}");
        assert_eq!(fresh.serialize(restored), bytes, "{model}: round trip");
        assert_eq!(
            unsafe { fmi2SetFMUstate(fresh.c, restored) },
            fmi2Status::Ok
        );
        let second = fresh.run(before, after, false);
        assert!(
            first == second,
            "{model}: the run after DeSerialize differs"
        );
        fresh.free_state(restored);
        fmu.free_state(state);
    }
}

#[test]
fn states_before_initialization_and_after_termination() {
    for model in MODELS {
        let fmu = Fmu::new(model);
        fmu.small();
        let instantiated = fmu.get_state();
        let bytes = fmu.serialize(instantiated);
        fmu.initialize(1.0);
        let reference = fmu.run(0, 20, true);
        assert_eq!(unsafe { fmi2Terminate(fmu.c) }, fmi2Status::Ok);
        let terminated = fmu.get_state();
        let terminated_bytes = fmu.serialize(terminated);
        // Back to instantiated (with the small sizes set), then a run identical to the first.
        let (status, restored) = fmu.deserialize(&bytes);
        assert_eq!(status, fmi2Status::Ok);
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, restored) }, fmi2Status::Ok);
        fmu.initialize(1.0);
        assert!(fmu.run(0, 20, true) == reference, "{model}");
        // A terminated state refuses steps once set.
        let (status, terminated_copy) = fmu.deserialize(&terminated_bytes);
        assert_eq!(status, fmi2Status::Ok);
        assert_eq!(
            unsafe { fmi2SetFMUstate(fmu.c, terminated_copy) },
            fmi2Status::Ok
        );
        assert_eq!(
            unsafe { fmi2DoStep(fmu.c, fmu.time(), fmu.step_size(), 1) },
            fmi2Status::Error
        );
        for state in [instantiated, terminated, restored, terminated_copy] {
            fmu.free_state(state);
        }
    }
}

#[test]
fn fmu_state_pointers_are_checked() {
    let track = running("Track", 3);
    let vehicle = running("Vehicle", 3);
    let vehicle_state = vehicle.get_state();
    let vehicle_bytes = vehicle.serialize(vehicle_state);
    unsafe {
        // NULL pointers.
        assert_eq!(fmi2GetFMUstate(track.c, ptr::null_mut()), fmi2Status::Error);
        assert_eq!(fmi2SetFMUstate(track.c, ptr::null_mut()), fmi2Status::Error);
        assert_eq!(fmi2FreeFMUstate(track.c, ptr::null_mut()), fmi2Status::Ok);
        let mut null: fmi2FMUstate = ptr::null_mut();
        assert_eq!(fmi2FreeFMUstate(track.c, &mut null), fmi2Status::Ok);
        let mut size = 0;
        assert_eq!(
            fmi2SerializedFMUstateSize(track.c, ptr::null_mut(), &mut size),
            fmi2Status::Error
        );
        let state = track.get_state();
        assert_eq!(
            fmi2SerializedFMUstateSize(track.c, state, ptr::null_mut()),
            fmi2Status::Error
        );
        assert_eq!(
            fmi2SerializeFMUstate(track.c, state, ptr::null_mut(), 0),
            fmi2Status::Error
        );
        let bytes = track.serialize(state);
        let mut short = vec![0u8; bytes.len() - 1];
        assert_eq!(
            fmi2SerializeFMUstate(track.c, state, short.as_mut_ptr(), short.len()),
            fmi2Status::Error
        );
        let mut out: fmi2FMUstate = ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(track.c, ptr::null(), bytes.len(), &mut out),
            fmi2Status::Error
        );
        assert_eq!(
            fmi2DeSerializeFMUstate(track.c, bytes.as_ptr(), bytes.len(), ptr::null_mut()),
            fmi2Status::Error
        );
        assert!(out.is_null());

        // A state of another model: refused everywhere, not freed by the wrong instance.
        assert_eq!(fmi2SetFMUstate(track.c, vehicle_state), fmi2Status::Error);
        let mut foreign = vehicle_state;
        assert_eq!(fmi2GetFMUstate(track.c, &mut foreign), fmi2Status::Error);
        assert_eq!(
            fmi2SerializedFMUstateSize(track.c, vehicle_state, &mut size),
            fmi2Status::Error
        );
        assert_eq!(fmi2FreeFMUstate(track.c, &mut foreign), fmi2Status::Error);
        assert_eq!(foreign, vehicle_state);
        // Bytes of another model.
        let (status, refused) = track.deserialize(&vehicle_bytes);
        assert_eq!(status, fmi2Status::Error);
        assert!(refused.is_null());
        // An instance handle is no FMU state.
        assert_eq!(fmi2SetFMUstate(track.c, vehicle.c), fmi2Status::Error);
        // The refusals changed nothing.
        let reference = {
            let copy = running("Track", 3);
            copy.run(3, 10, false)
        };
        assert!(track.run(3, 10, false) == reference);

        vehicle.free_state(vehicle_state);
        track.free_state(state);
    }
}

#[test]
fn fmu_state_calls_follow_the_state_table() {
    let fmu = running("ToyOscillator", 2);
    let state = fmu.get_state();
    unsafe {
        // Error state (§4.2.4): FMU states may be got and set, a set state leaves it.
        assert_eq!(
            fmu.set_real("force", crate::fmus::toy::FAILING_FORCE),
            fmi2Status::Ok
        );
        assert_eq!(
            fmi2DoStep(fmu.c, fmu.time(), fmu.step_size(), 1),
            fmi2Status::Error
        );
        let error_state = fmu.get_state();
        let bytes = fmu.serialize(error_state);
        assert_eq!(fmi2SetFMUstate(fmu.c, state), fmi2Status::Ok);
        assert_eq!(
            fmi2DoStep(fmu.c, fmu.time(), fmu.step_size(), 1),
            fmi2Status::Ok
        );
        let (status, copy) = fmu.deserialize(&bytes);
        assert_eq!(status, fmi2Status::Ok);
        assert_eq!(fmi2SetFMUstate(fmu.c, copy), fmi2Status::Ok);
        assert_eq!(
            fmi2DoStep(fmu.c, fmu.time(), fmu.step_size(), 1),
            fmi2Status::Error
        );
        for s in [state, error_state, copy] {
            fmu.free_state(s);
        }
    }
}

// ---- corrupted buffers ---------------------------------------------------------------------

/// Offsets of the four length fields of a well-formed buffer: GUID length, value count,
/// input-derivative count and dynamic-state length (if any).
fn length_fields(bytes: &[u8]) -> Vec<(usize, usize)> {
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

fn with_checksum(mut bytes: Vec<u8>) -> Vec<u8> {
    if bytes.len() >= 8 {
        let body = bytes.len() - 8;
        let checksum = fnv1a64(&bytes[..body]);
        bytes[body..].copy_from_slice(&checksum.to_le_bytes());
    }
    bytes
}

#[test]
fn every_single_byte_corruption_and_truncation_is_refused() {
    let fmu = running("VehicleTrack", 10);
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let mut refused = 0;
    for position in 0..bytes.len() {
        for mask in [1u8 << (position % 8), 0xff] {
            let mut corrupted = bytes.clone();
            corrupted[position] ^= mask;
            let (status, out) = fmu.deserialize(&corrupted);
            assert_eq!(status, fmi2Status::Error, "byte {position} ^ {mask:#x}");
            assert!(out.is_null());
            refused += 1;
        }
    }
    for length in 0..bytes.len() {
        let (status, out) = fmu.deserialize(&bytes[..length]);
        assert_eq!(status, fmi2Status::Error, "truncated to {length}");
        assert!(out.is_null());
        // With a valid checksum over the truncated body, the structure check refuses it.
        let (status, _) = fmu.deserialize(&with_checksum(bytes[..length].to_vec()));
        assert_eq!(
            status,
            fmi2Status::Error,
            "truncated to {length}, checksum fixed"
        );
        refused += 2;
    }
    let mut longer = bytes.clone();
    longer.extend_from_slice(&[0; 9]);
    assert_eq!(fmu.deserialize(&longer).0, fmi2Status::Error);
    assert_eq!(fmu.deserialize(&with_checksum(longer)).0, fmi2Status::Error);
    // Crafted lengths with a valid checksum: nothing is allocated for them.
    for (at, width) in length_fields(&bytes) {
        for huge in [1u64 << 60, u64::MAX, u64::from(u32::MAX), 1 << 31] {
            let mut crafted = bytes.clone();
            crafted[at..at + width].copy_from_slice(&huge.to_le_bytes()[..width]);
            assert_eq!(
                fmu.deserialize(&with_checksum(crafted)).0,
                fmi2Status::Error,
                "length at {at} = {huge}"
            );
        }
    }
    assert!(refused > 2 * bytes.len());
    // The original still works.
    let (status, copy) = fmu.deserialize(&bytes);
    assert_eq!(status, fmi2Status::Ok);
    fmu.free_state(copy);
    fmu.free_state(state);
}

/// Builds the buffer of `model` with one change to the instance part, checksum fixed.
fn edited(bytes: &[u8], edit: impl FnOnce(&mut Vec<u8>)) -> Vec<u8> {
    let mut copy = bytes.to_vec();
    edit(&mut copy);
    with_checksum(copy)
}

#[test]
fn structural_checks_name_their_reason() {
    let fmu = running("Track", 5);
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let guid_length = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let state_at = 16 + guid_length;
    let fields = length_fields(&bytes);
    let values_at = fields[1].0 + 4;
    let refused = |buffer: Vec<u8>, what: &str| {
        let (status, out) = fmu.deserialize(&buffer);
        assert_eq!(status, fmi2Status::Error, "{what}");
        assert!(out.is_null(), "{what}");
    };
    refused(edited(&bytes, |b| b[0] = b'X'), "magic");
    refused(edited(&bytes, |b| b[8] = 2), "version");
    refused(edited(&bytes, |b| b[16] ^= 1), "GUID");
    for code in [3u8, 8, 9, 255] {
        refused(edited(&bytes, |b| b[state_at] = code), "state code");
    }
    // stepComplete without a simulation, instantiated with one.
    refused(
        edited(&bytes, |b| b[state_at] = 0),
        "instantiated with a simulation",
    );
    refused(
        edited(&bytes, |b| {
            b[state_at + 1..state_at + 9].copy_from_slice(&f64::NAN.to_le_bytes())
        }),
        "time NaN",
    );
    refused(edited(&bytes, |b| b[state_at + 17] = 2), "stop-time flag");
    // The first value: track.railMassPerLength, a Real parameter.
    refused(edited(&bytes, |b| b[values_at] = 2), "type tag");
    for bad in [f64::NAN, f64::INFINITY, -1.0] {
        refused(
            edited(&bytes, |b| {
                b[values_at + 1..values_at + 9].copy_from_slice(&bad.to_le_bytes())
            }),
            "parameter value",
        );
    }
    // track.sleeperCount (vr 13, after 13 Reals): out of its declared range.
    let sleepers_at = values_at + 13 * 9;
    assert_eq!(bytes[sleepers_at], 2);
    for bad in [0i32, -5, 1_000_000] {
        refused(
            edited(&bytes, |b| {
                b[sleepers_at + 1..sleepers_at + 5].copy_from_slice(&bad.to_le_bytes())
            }),
            "integer range",
        );
    }
    // In range but not matching the dynamic state's length: refused by restore.
    refused(
        edited(&bytes, |b| {
            b[sleepers_at + 1..sleepers_at + 5].copy_from_slice(&31i32.to_le_bytes())
        }),
        "dynamic state length",
    );
    fmu.free_state(state);
}

// ---- fuzzing -----------------------------------------------------------------------------------

fn mutate(rng: &mut Rng, base: &[u8], other: &[u8]) -> Vec<u8> {
    let mut bytes = base.to_vec();
    let rounds = 1 + rng.below(3);
    for _ in 0..rounds {
        let len = bytes.len();
        match rng.below(9) {
            0 | 1 => {
                for _ in 0..1 + rng.below(4) {
                    if len > 0 {
                        let at = rng.below(len);
                        bytes[at] ^= 1 << rng.below(8);
                    }
                }
            }
            2 => {
                // A huge or random number over a length field or anywhere.
                let fields = length_fields(base);
                let (at, width) = if rng.below(2) == 0 && !fields.is_empty() {
                    fields[rng.below(fields.len())]
                } else {
                    (rng.below(len.max(1)), 4 + 4 * rng.below(2))
                };
                let value = match rng.below(5) {
                    0 => 1u64 << 60,
                    1 => u64::MAX,
                    2 => u64::from(u32::MAX),
                    3 => rng.below(64) as u64,
                    _ => rng.next(),
                };
                for (k, byte) in value.to_le_bytes().iter().take(width).enumerate() {
                    if let Some(slot) = bytes.get_mut(at + k) {
                        *slot = *byte;
                    }
                }
            }
            3 => bytes.truncate(rng.below(len + 1)),
            4 => {
                // Splice: a prefix of one buffer and a suffix of another.
                let cut = rng.below(len + 1);
                let from = rng.below(other.len() + 1);
                bytes.truncate(cut);
                bytes.extend_from_slice(&other[from..]);
            }
            5 => {
                let at = rng.below(len + 1);
                let extra: Vec<u8> = (0..1 + rng.below(16)).map(|_| rng.next() as u8).collect();
                bytes.splice(at..at, extra);
            }
            6 => {
                if len > 0 {
                    let at = rng.below(len);
                    let end = (at + 1 + rng.below(16)).min(len);
                    bytes.drain(at..end);
                }
            }
            7 => {
                // A random f64 (NaN, infinity, huge, tiny) at an 8-byte window.
                let value = [f64::NAN, f64::INFINITY, -1e308, 1e-300, -0.0, 1e9][rng.below(6)]
                    .to_le_bytes();
                if len >= 8 {
                    let at = rng.below(len - 7);
                    bytes[at..at + 8].copy_from_slice(&value);
                }
            }
            _ => {
                // Random bytes after a valid header.
                let keep = 12.min(len);
                bytes.truncate(keep);
                let extra = rng.below(256);
                bytes.extend((0..extra).map(|_| rng.next() as u8));
            }
        }
    }
    if rng.below(2) == 0 {
        with_checksum(bytes)
    } else {
        bytes
    }
}

/// What the scratch instance does with an accepted state: set it, read everything, step.
fn exercise(fmu: &Fmu, state: fmi2FMUstate) {
    unsafe {
        if fmi2SetFMUstate(fmu.c, state) != fmi2Status::Ok {
            return;
        }
        let vrs = fmu.real_vrs();
        let mut values = vec![0.0; vrs.len()];
        fmi2GetReal(fmu.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr());
        // A bounded number of solver substeps, whatever solver.maxStep was decoded.
        let mut h = fmu.step_size();
        if fmu.has("solver.maxStep") {
            let mut max_step = 0.0;
            fmi2GetReal(fmu.c, &fmu.vr("solver.maxStep"), 1, &mut max_step);
            if max_step.is_finite() && max_step > 0.0 {
                h = h.min(20.0 * max_step);
            }
        }
        let mut time = 0.0;
        fmi2GetRealStatus(fmu.c, 2, &mut time);
        fmi2DoStep(fmu.c, time, h, 1);
        let mut again = ptr::null_mut();
        if fmi2GetFMUstate(fmu.c, &mut again) == fmi2Status::Ok {
            let mut size = 0;
            fmi2SerializedFMUstateSize(fmu.c, again, &mut size);
            fmi2FreeFMUstate(fmu.c, &mut again);
        }
    }
}

#[test]
fn fuzzed_buffers_never_crash() {
    count_panics();
    let start = std::time::Instant::now();
    // Well-formed buffers of every model in several states.
    let mut bases: Vec<(&str, Vec<u8>)> = Vec::new();
    for model in MODELS {
        let fresh = Fmu::new(model);
        fresh.small();
        let s = fresh.get_state();
        bases.push((model, fresh.serialize(s)));
        fresh.free_state(s);
        let fmu = running(model, 4);
        let s = fmu.get_state();
        bases.push((model, fmu.serialize(s)));
        fmu.free_state(s);
    }
    let decoders: Vec<Fmu> = MODELS.iter().map(|m| Fmu::new(m)).collect();
    let scratch: Vec<Fmu> = MODELS.iter().map(|m| Fmu::new(m)).collect();
    let mut rng = Rng(0x5eed_f00d_1234_5678);
    let (mut accepted, mut total) = (0usize, 0usize);
    let panics_before = panics();
    while total < 250_000 {
        let (model, base) = &bases[rng.below(bases.len())];
        let (_, other) = &bases[rng.below(bases.len())];
        let buffer = mutate(&mut rng, base, other);
        let target = MODELS.iter().position(|m| m == model).unwrap();
        // Now and then the buffer goes to another model's instance.
        let target = if rng.below(8) == 0 {
            rng.below(MODELS.len())
        } else {
            target
        };
        let (status, state) = decoders[target].deserialize(&buffer);
        total += 1;
        if status == fmi2Status::Ok {
            accepted += 1;
            exercise(&scratch[target], state);
            decoders[target].free_state(state);
        } else {
            assert!(state.is_null());
        }
    }
    assert_eq!(panics(), panics_before, "a call panicked");
    let elapsed = start.elapsed();
    eprintln!(
        "fuzz: {total} buffers, {accepted} accepted and exercised, {:.1} s",
        elapsed.as_secs_f64()
    );
    assert!(accepted > 0);
}

// ---- directional derivatives -----------------------------------------------------------------

#[test]
fn directional_derivative_of_the_toy() {
    let fmu = Fmu::new("ToyOscillator");
    let (spring, force, position) = (fmu.vr("springForce"), fmu.vr("force"), fmu.vr("position"));
    unsafe {
        let mut out = [f64::NAN; 2];
        // Not allowed in instantiated (§4.2.4).
        assert_eq!(
            fmi2GetDirectionalDerivative(fmu.c, &spring, 1, &force, 1, &1.0, out.as_mut_ptr()),
            fmi2Status::Error
        );
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2Status::Ok);
        // initializationMode: from the simulation the current values would start.
        assert_eq!(
            fmi2GetDirectionalDerivative(fmu.c, &spring, 1, &force, 1, &2.0, out.as_mut_ptr()),
            fmi2Status::Ok
        );
        assert_eq!(out[0], 2.0);
        assert_eq!(fmi2ExitInitializationMode(fmu.c), fmi2Status::Ok);
        fmu.run(0, 5, true);
        let unknowns = [spring, position];
        assert_eq!(
            fmi2GetDirectionalDerivative(
                fmu.c,
                unknowns.as_ptr(),
                2,
                &force,
                1,
                &1.0,
                out.as_mut_ptr()
            ),
            fmi2Status::Ok
        );
        assert_eq!(out, [1.0, 0.0]);
        // Refused: unknown is an input or a parameter, known is an output or a parameter,
        // an unknown vr, an Integer, a non-finite seed, NULL arrays.
        let mass = fmu.vr("toy.mass");
        let substeps = fmu.vr("toy.substeps");
        for (unknown, known) in [
            (force, force),
            (mass, force),
            (spring, position),
            (spring, mass),
            (spring, 999),
            (999, force),
            (substeps, force),
            (spring, substeps),
        ] {
            let mut value = 7.0;
            assert_eq!(
                fmi2GetDirectionalDerivative(fmu.c, &unknown, 1, &known, 1, &1.0, &mut value),
                fmi2Status::Error,
                "{unknown} / {known}"
            );
            assert_eq!(value, 7.0, "nothing written on refusal");
        }
        let mut value = 0.0;
        assert_eq!(
            fmi2GetDirectionalDerivative(fmu.c, &spring, 1, &force, 1, &f64::NAN, &mut value),
            fmi2Status::Error
        );
        assert_eq!(
            fmi2GetDirectionalDerivative(fmu.c, ptr::null(), 1, &force, 1, &1.0, &mut value),
            fmi2Status::Error
        );
        assert_eq!(
            fmi2GetDirectionalDerivative(fmu.c, &spring, 1, &force, 1, ptr::null(), &mut value),
            fmi2Status::Error
        );
        assert_eq!(
            fmi2GetDirectionalDerivative(fmu.c, &spring, 1, &force, 1, &1.0, ptr::null_mut()),
            fmi2Status::Error
        );
        assert_eq!(
            fmi2GetDirectionalDerivative(
                fmu.c,
                ptr::null(),
                0,
                ptr::null(),
                0,
                ptr::null(),
                ptr::null_mut()
            ),
            fmi2Status::Ok
        );
        // No knowns: the derivative along the zero direction.
        assert_eq!(
            fmi2GetDirectionalDerivative(
                fmu.c,
                &spring,
                1,
                ptr::null(),
                0,
                ptr::null(),
                &mut value
            ),
            fmi2Status::Ok
        );
        assert_eq!(value, 0.0);
    }
}

/// Track.fmu's exact partial derivatives against central differences through fmi2SetReal /
/// fmi2GetReal (the outputs react to the inputs at once; no step).
#[test]
fn directional_derivatives_of_track_match_finite_differences() {
    check_track_directional_derivatives(&running("Track", 20));
}

/// The same with `solver.method = exponential` and more rail modes than RK4 allows at the
/// default step (70 on 30 sleepers), with the wheels driven along the line so that the window
/// has moved (the outputs are those of the shifted modal state).
#[test]
fn directional_derivatives_of_track_match_finite_differences_with_the_exponential_scheme() {
    let fmu = Fmu::new("Track");
    fmu.small();
    fmu.set_integer("track.modeCount", 70);
    fmu.set_integer("solver.method", 2);
    // Sleeper 40 (24 m) is beyond the first window (sleepers 1-30).
    fmu.set_integer("monitor.sleeper", 40);
    fmu.initialize(1.0);
    let h = 1e-3;
    let speed = fmu.get_real("speed");
    let starts = [
        fmu.get_real("wheel[1].position"),
        fmu.get_real("wheel[2].position"),
    ];
    assert_eq!(fmu.get_real("monitor.padForce"), 0.0);
    // 0.6 s at 70 km/h: 11.7 m, the window moves by some 15 bays.
    for k in 0..600 {
        for (j, start) in starts.iter().enumerate() {
            let position = start + speed * h * k as f64;
            let name = format!("wheel[{}].position", j + 1);
            assert_eq!(fmu.set_real(&name, position), fmi2Status::Ok);
        }
        let status = unsafe { fmi2DoStep(fmu.c, h * k as f64, h, 1) };
        assert_eq!(status, fmi2Status::Ok, "step {k}");
    }
    assert!(
        fmu.get_real("monitor.padForce").abs() > 1.0,
        "sleeper 40 is in the window"
    );
    assert!(fmu.get_real("wheel[1].contactForce") > 5e4);
    check_track_directional_derivatives(&fmu);
}

/// Track.fmu's exact partial derivatives at its current instant against central differences.
fn check_track_directional_derivatives(fmu: &Fmu) {
    let unknowns: Vec<u32> = [
        "wheel[1].contactForce",
        "wheel[1].railDisplacement",
        "wheel[2].contactForce",
        "wheel[2].railDisplacement",
    ]
    .iter()
    .map(|n| fmu.vr(n))
    .collect();
    let knowns = [
        ("wheel[1].treadDisplacement", 1e-9),
        ("wheel[1].position", 1e-6),
        ("wheel[2].treadDisplacement", 1e-9),
        ("wheel[2].position", 1e-6),
        ("speed", 1e-4),
    ];
    let mut checked = 0;
    for (known, epsilon) in knowns {
        let vr = fmu.vr(known);
        let mut exact = vec![f64::NAN; unknowns.len()];
        let status = unsafe {
            fmi2GetDirectionalDerivative(
                fmu.c,
                unknowns.as_ptr(),
                unknowns.len(),
                &vr,
                1,
                &1.0,
                exact.as_mut_ptr(),
            )
        };
        assert_eq!(status, fmi2Status::Ok);
        let read = || -> Vec<f64> {
            let mut out = vec![0.0; unknowns.len()];
            let status =
                unsafe { fmi2GetReal(fmu.c, unknowns.as_ptr(), unknowns.len(), out.as_mut_ptr()) };
            assert_eq!(status, fmi2Status::Ok);
            out
        };
        let value = fmu.get_real(known);
        assert_eq!(fmu.set_real(known, value + epsilon), fmi2Status::Ok);
        let plus = read();
        assert_eq!(fmu.set_real(known, value - epsilon), fmi2Status::Ok);
        let minus = read();
        assert_eq!(fmu.set_real(known, value), fmi2Status::Ok);
        for (i, &unknown) in unknowns.iter().enumerate() {
            let difference = (plus[i] - minus[i]) / (2.0 * epsilon);
            let scale = exact[i].abs().max(difference.abs());
            let tolerance = 1e-5 * scale + 1e-9;
            assert!(
                (exact[i] - difference).abs() <= tolerance,
                "∂{}/∂{known}: exact {} vs difference {}",
                fmu.description.variables[unknown as usize].name,
                exact[i],
                difference
            );
            if exact[i] != 0.0 {
                checked += 1;
            }
        }
    }
    // k_H for each wheel, and the rail-slope terms.
    assert!(checked >= 2, "only {checked} non-zero derivatives");
    // A direction: Σ_j ∂/∂u_j · dv_j.
    let all: Vec<u32> = knowns.iter().map(|(n, _)| fmu.vr(n)).collect();
    let seed = [1.0, 0.0, 2.0, 0.0, 0.0];
    let mut combined = vec![0.0; unknowns.len()];
    let mut parts = [vec![0.0; unknowns.len()], vec![0.0; unknowns.len()]];
    unsafe {
        fmi2GetDirectionalDerivative(
            fmu.c,
            unknowns.as_ptr(),
            unknowns.len(),
            all.as_ptr(),
            all.len(),
            seed.as_ptr(),
            combined.as_mut_ptr(),
        );
        for (part, k) in parts.iter_mut().zip([0, 2]) {
            fmi2GetDirectionalDerivative(
                fmu.c,
                unknowns.as_ptr(),
                unknowns.len(),
                &all[k],
                1,
                &1.0,
                part.as_mut_ptr(),
            );
        }
    }
    for i in 0..unknowns.len() {
        assert_eq!(combined[i], parts[0][i] + 2.0 * parts[1][i]);
    }
}

// ---- fmi2Reset -------------------------------------------------------------------------------

#[test]
fn reset_returns_to_start_values_and_repeats_the_run() {
    let fmu = Fmu::new("VehicleTrack");
    let start_values: Vec<(u32, f64)> = fmu.inputs();
    let run = |fmu: &Fmu| {
        fmu.small();
        fmu.initialize(1.0);
        fmu.run(0, 50, true)
    };
    let first = run(&fmu);
    unsafe {
        assert_eq!(fmi2Terminate(fmu.c), fmi2Status::Ok);
        assert_eq!(fmi2Reset(fmu.c), fmi2Status::Ok);
        // Instantiated: values are not readable, experiment set-up is allowed again.
        let mut x = 0.0;
        assert_eq!(
            fmi2GetReal(fmu.c, &fmu.vr("speed"), 1, &mut x),
            fmi2Status::Error
        );
        assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2Status::Ok);
        for (vr, start) in &start_values {
            let mut value = f64::NAN;
            assert_eq!(fmi2GetReal(fmu.c, vr, 1, &mut value), fmi2Status::Ok);
            assert_eq!(value, *start);
        }
        // The small sizes set before the first run are gone too.
        let mut sleepers = 0;
        assert_eq!(
            fmi2GetInteger(fmu.c, &fmu.vr("track.sleeperCount"), 1, &mut sleepers),
            fmi2Status::Ok
        );
        assert_ne!(sleepers, 30);
        assert_eq!(fmi2Reset(fmu.c), fmi2Status::Ok);
    }
    let second = run(&fmu);
    assert!(first == second, "the run after fmi2Reset differs");
}

// ---- outputs are never -0 ---------------------------------------------------------------------

/// Every Real output and calculated parameter: a zero is +0, never -0 (a `-0` in a CSV or a
/// plot label reads as a sign that is not there). At rest without flats, where most zeros are.
#[test]
fn outputs_are_never_negative_zero() {
    let mut zeros = 0;
    for model in ["VehicleTrack", "Vehicle", "Track"] {
        let fmu = Fmu::new(model);
        fmu.small();
        assert_eq!(fmu.set_real("speed", 0.0), fmi2Status::Ok);
        for wheel in 1..=2 {
            let name = format!("wheel[{wheel}].flat[1].depth");
            if fmu.has(&name) {
                assert_eq!(fmu.set_real(&name, 0.0), fmi2Status::Ok);
            }
        }
        fmu.initialize(1.0);
        let computed: Vec<u32> = fmu
            .real_vrs()
            .into_iter()
            .filter(|&vr| {
                matches!(
                    fmu.description.variables[vr as usize].causality,
                    Causality::Output | Causality::CalculatedParameter
                )
            })
            .collect();
        for step in 0..5 {
            if step > 0 {
                let status = unsafe { fmi2DoStep(fmu.c, (step - 1) as f64 * 1e-3, 1e-3, 1) };
                assert_eq!(status, fmi2Status::Ok, "{model}");
            }
            for &vr in &computed {
                let value = fmu.get_real(&fmu.description.variables[vr as usize].name);
                let name = &fmu.description.variables[vr as usize].name;
                assert!(
                    !(value == 0.0 && value.is_sign_negative()),
                    "{model}: {name} is -0 after {step} steps"
                );
                zeros += usize::from(value == 0.0);
            }
        }
    }
    assert!(zeros > 0, "no zero output to check");
}

// ---- enumerations (FMI 2.0 §2.2.3, accessed as Integers §2.1.7) ---------------------------

/// Offset of the i32 value of the variable at `vr` in a well-formed buffer.
fn value_offset(bytes: &[u8], vr: usize) -> usize {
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

#[test]
fn solver_method_is_an_enumeration_in_the_xml() {
    for model in ["VehicleTrack", "Track"] {
        let description = adapter(model).description();
        let xml = description.model_description_xml();
        assert!(xml.contains(r#"<SimpleType name="SolverMethod""#), "{xml}");
        assert!(xml.contains(r#"<Item name="rk4" value="1""#));
        assert!(xml.contains(r#"<Item name="exponential" value="2""#));
        assert!(xml.contains(r#"<Enumeration declaredType="SolverMethod" start="1"/>"#));
        // Schema order (§2.2.1): units, type definitions, log categories.
        let types = xml.find("<TypeDefinitions>").unwrap();
        assert!(xml.find("</UnitDefinitions>").unwrap() < types);
        assert!(types < xml.find("<LogCategories>").unwrap());
        let parsed = fmi_rs::model_description::fmi2::ModelDescription::from_string(&xml).unwrap();
        let problems: Vec<String> = parsed.validate().into_iter().map(|p| p.message).collect();
        assert_eq!(problems, Vec::<String>::new());
        assert!(matches!(
            description.variables[description.index_of("solver.method").unwrap()].kind,
            VariableKind::Enumeration { start: Some(1), .. }
        ));
    }
    // The vehicle alone has no rail modes to choose a scheme for.
    assert!(adapter("Vehicle")
        .description()
        .index_of("solver.method")
        .is_none());
}

#[test]
fn description_problems_catch_bad_enumerations() {
    use crate::fmi::{EnumerationItem, EnumerationType, Variability, Variable};
    static TWICE: EnumerationType = EnumerationType {
        name: "Twice",
        description: "an item value used twice",
        items: &[
            EnumerationItem {
                name: "a",
                value: 1,
                description: "",
            },
            EnumerationItem {
                name: "b",
                value: 1,
                description: "",
            },
        ],
    };
    let mut broken = ToyOscillator.description().clone();
    broken.variables.push(
        Variable::enumeration(
            "e1",
            "bad start",
            Causality::Parameter,
            Variability::Fixed,
            &TWICE,
        )
        .start_integer(7),
    );
    let problems = broken.problems().join("\n");
    assert!(
        problems.contains("e1: 7 is not an item of the enumeration Twice"),
        "{problems}"
    );
    assert!(
        problems.contains("enumeration Twice: item name or value"),
        "{problems}"
    );
    broken.variables.push(Variable::enumeration(
        "e2",
        "no start",
        Causality::Parameter,
        Variability::Fixed,
        &TWICE,
    ));
    assert!(broken
        .problems()
        .join("\n")
        .contains("e2: start is required"));
}

#[test]
fn solver_method_is_read_and_set_as_an_integer_item() {
    for model in ["VehicleTrack", "Track"] {
        let fmu = Fmu::new(model);
        fmu.small();
        let vr = fmu.vr("solver.method");
        let set = |value: i32| unsafe { fmi2SetInteger(fmu.c, &vr, 1, &value) };
        let get = || {
            let mut value = -7;
            let status = unsafe { fmi2GetInteger(fmu.c, &vr, 1, &mut value) };
            assert_eq!(status, fmi2Status::Ok);
            value
        };
        assert_eq!(set(2), fmi2Status::Ok);
        assert_eq!(set(1), fmi2Status::Ok);
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 1, 1.0),
                fmi2Status::Ok
            );
            assert_eq!(fmi2EnterInitializationMode(fmu.c), fmi2Status::Ok);
        }
        assert_eq!(get(), 1);
        let mut real = 0.0;
        assert_eq!(
            unsafe { fmi2GetReal(fmu.c, &vr, 1, &mut real) },
            fmi2Status::Error
        );
        assert_eq!(
            unsafe { fmi2SetReal(fmu.c, &vr, 1, &2.0) },
            fmi2Status::Error
        );
        // Only item values are accepted; a refused call changes nothing.
        for bad in [0, 3, -1, i32::MIN, i32::MAX] {
            assert_eq!(set(bad), fmi2Status::Error, "{model}: {bad}");
            assert_eq!(get(), 1);
        }
        // Two values in one call, the second bad: neither is stored.
        let both = [vr, vr];
        let values = [2, 5];
        assert_eq!(
            unsafe { fmi2SetInteger(fmu.c, both.as_ptr(), 2, values.as_ptr()) },
            fmi2Status::Error
        );
        assert_eq!(get(), 1);
        assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, fmi2Status::Ok);
        assert_eq!(get(), 1);
        // Fixed: not settable once initialized.
        assert_eq!(set(2), fmi2Status::Error);
        assert_eq!(get(), 1);
    }
}

#[test]
fn serialized_states_keep_and_check_the_enumeration() {
    let fmu = running("VehicleTrack", 3);
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let at = value_offset(&bytes, fmu.vr("solver.method") as usize);
    assert_eq!(bytes[at - 1], 2, "type tag Integer");
    assert_eq!(i32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()), 1);
    let (status, copy) = fmu.deserialize(&bytes);
    assert_eq!(status, fmi2Status::Ok);
    fmu.free_state(copy);
    // A value that is no item is refused even with a valid checksum.
    for bad in [0, 3, -5] {
        let corrupted = edited(&bytes, |b| {
            b[at..at + 4].copy_from_slice(&i32::to_le_bytes(bad))
        });
        let (status, out) = fmu.deserialize(&corrupted);
        assert_eq!(status, fmi2Status::Error, "{bad}");
        assert!(out.is_null());
    }
    fmu.free_state(state);
}

/// With `solver.method = exponential` (70 rail modes on 30 sleepers: beyond RK4's limit at the
/// default step), FMU states continue bit-identically, set again and after serialization.
#[test]
fn exponential_states_continue_bit_identically() {
    for model in ["VehicleTrack", "Track"] {
        let (before, after) = (20, 30);
        let fmu = Fmu::new(model);
        fmu.small();
        fmu.set_integer("track.modeCount", 70);
        fmu.set_integer("solver.method", 2);
        fmu.initialize(1.0);
        fmu.run(0, before, true);
        fmu.set_inputs(before);
        let state = fmu.get_state();
        let bytes = fmu.serialize(state);
        let first = fmu.run(before, after, false);
        assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2Status::Ok);
        assert!(
            fmu.run(before, after, false) == first,
            "{model}: the run after SetFMUstate differs"
        );
        let fresh = Fmu::new(model);
        let (status, restored) = fresh.deserialize(&bytes);
        assert_eq!(status, fmi2Status::Ok, "{model}");
        assert_eq!(
            unsafe { fmi2SetFMUstate(fresh.c, restored) },
            fmi2Status::Ok
        );
        assert!(
            fresh.run(before, after, false) == first,
            "{model}: the run after DeSerialize differs"
        );
        fresh.free_state(restored);
        fmu.free_state(state);
    }
}

/// With `solver.method = exponential` and the travelling window moving (VehicleTrack.fmu at
/// 70 km/h on a 30-sleeper window, 1 ms steps: a bay every 31 ms), a state taken after 0.3 s
/// continues bit-identically through the next 0.2 s (some 6 shifts) when set again and when
/// deserialized into another instance; the monitored sleeper 45 (27 m), outside the window
/// at 0.3 s, comes into it on the way.
#[test]
fn exponential_states_with_a_moving_window_continue_bit_identically() {
    let h = 1e-3;
    let setup = || {
        let fmu = Fmu::new("VehicleTrack");
        fmu.small();
        fmu.set_integer("track.modeCount", 70);
        fmu.set_integer("solver.method", 2);
        fmu.set_integer("monitor.sleeper", 45);
        fmu.initialize(1.0);
        fmu
    };
    let steps = |fmu: &Fmu, first: usize, count: usize| -> Vec<Vec<u64>> {
        (first..first + count)
            .map(|k| {
                let status = unsafe { fmi2DoStep(fmu.c, h * k as f64, h, 1) };
                assert_eq!(status, fmi2Status::Ok, "step {k}");
                fmu.snapshot_bits()
            })
            .collect()
    };
    let fmu = setup();
    steps(&fmu, 0, 300);
    assert_eq!(fmu.get_real("monitor.padForce"), 0.0);
    let state = fmu.get_state();
    let bytes = fmu.serialize(state);
    let first = steps(&fmu, 300, 200);
    assert!(
        fmu.get_real("monitor.padForce").abs() > 1.0,
        "sleeper 45 came into the window"
    );
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2Status::Ok);
    assert!(
        steps(&fmu, 300, 200) == first,
        "the run after SetFMUstate differs"
    );
    let fresh = setup();
    let (status, restored) = fresh.deserialize(&bytes);
    assert_eq!(status, fmi2Status::Ok);
    assert_eq!(
        unsafe { fmi2SetFMUstate(fresh.c, restored) },
        fmi2Status::Ok
    );
    assert!(
        steps(&fresh, 300, 200) == first,
        "the run after DeSerialize differs"
    );
    fresh.free_state(restored);
    fmu.free_state(state);
}
