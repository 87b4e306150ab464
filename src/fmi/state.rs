//! FMU states (FMI 2.0 §2.1.8): the object behind an `fmi2FMUstate` and the byte format of
//! `fmi2SerializeFMUstate` / `fmi2DeSerializeFMUstate`.
//!
//! # The object
//! An `fmi2FMUstate` is a `Box<FmuState>` turned into a raw pointer. It starts with a magic
//! number and holds the GUID and model identifier of the model it was taken from; both are
//! checked before the object is used, so a state taken from another FMU of this binary (the
//! realistic mistake: one process, several FMUs from one cdylib) is refused. A pointer to
//! something that is no `FmuState` at all, or one already freed, cannot be detected: reading
//! its first 8 bytes is itself undefined behaviour when they are not readable. The standard
//! puts this on the importer (§2.1.8: only states from `fmi2GetFMUstate` /
//! `fmi2DeSerializeFMUstate` of this instance's model, not yet freed).
//!
//! # The byte format (version 1, all numbers little-endian)
//! | field | bytes |
//! |---|---|
//! | magic `b"RVTIFMU\0"` | 8 |
//! | format version (u32) = 1 | 4 |
//! | GUID: length (u32), UTF-8 | 4 + n |
//! | state code (u8, see `state_code`) | 1 |
//! | time, start time (f64) | 16 |
//! | stop time defined (u8 0/1), stop time (f64, only if defined) | 1 (+ 8) |
//! | value count (u32) = number of variables; then per variable, in table order: type tag (u8: 1 Real, 2 Integer, 3 Boolean) and the value (f64 / i32 / u8 0 or 1) | 4 + Σ (9 / 5 / 2) |
//! | input-derivative count (u32) = number of variables; then 1st and 2nd derivative (f64) of each | 4 + 16 n |
//! | simulation present (u8 0/1); if present: count (u64) and the `Simulation::dynamic_state` values (f64) | 1 (+ 8 + 8 m) |
//! | checksum: FNV-1a 64 (u64) of every byte before it | 8 |
//!
//! Deserialization refuses, naming the reason: a wrong magic, another version, another GUID,
//! a bad checksum, a truncated or overlong buffer, a count that does not match the variable
//! table or the bytes left (checked before anything is allocated), a flag other than 0/1, a
//! wrong type tag, a non-finite or out-of-range value of a parameter or input, an
//! out-of-range Integer, a non-finite derivative or one of a variable that is no Real input,
//! non-finite dynamic state, an unknown state code and a state code that does not fit the
//! presence of a simulation. The instance then rebuilds the simulation with
//! `FmuAdapter::initialize` and `Simulation::restore_dynamic_state` (see `Instance`).

use super::adapter::Simulation;
use super::description::FmuDescription;
use super::hash::fnv1a64;
use super::machine::State;
use super::values::{Value, Values};
use super::variables::{Causality, VariableKind};

/// Everything of an instance that changes after `fmi2Instantiate`: what an FMU state holds
/// (FMI 2.0 §2.1.8). The logger and the resource directory stay with the instance.
pub struct Snapshot {
    pub(super) state: State,
    pub(super) time: f64,
    pub(super) start_time: f64,
    pub(super) stop_time: Option<f64>,
    pub(super) values: Values,
    pub(super) input_derivatives: Vec<[f64; 2]>,
    pub(super) simulation: Option<Box<dyn Simulation>>,
}

impl Snapshot {
    /// A deep copy (the simulation through `Simulation::clone_box`).
    pub(super) fn duplicate(&self) -> Snapshot {
        Snapshot {
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            values: self.values.clone(),
            input_derivatives: self.input_derivatives.clone(),
            simulation: self.simulation.as_ref().map(|s| s.clone_box()),
        }
    }
}

/// First field of every `FmuState`.
const FMU_STATE_MAGIC: u64 = 0x5256_5449_5354_4154;

pub const SERIALIZED_MAGIC: [u8; 8] = *b"RVTIFMU\0";
pub const FORMAT_VERSION: u32 = 1;

const TAG_REAL: u8 = 1;
const TAG_INTEGER: u8 = 2;
const TAG_BOOLEAN: u8 = 3;

/// The object behind an `fmi2FMUstate` (FMI 2.0 §2.1.8). `repr(C)` keeps `magic` first, so
/// that it is read before anything else.
#[repr(C)]
pub struct FmuState {
    magic: u64,
    guid: String,
    model_identifier: String,
    pub(super) snapshot: Snapshot,
}

impl FmuState {
    pub fn new(guid: &str, model_identifier: &str, snapshot: Snapshot) -> FmuState {
        FmuState {
            magic: FMU_STATE_MAGIC,
            guid: guid.to_owned(),
            model_identifier: model_identifier.to_owned(),
            snapshot,
        }
    }

    /// Refuses a state of another model (or one whose magic is gone).
    pub fn check(&self, guid: &str, model_identifier: &str) -> Result<(), String> {
        if self.magic != FMU_STATE_MAGIC {
            return Err("the FMUstate is not one of this binary's FMU states".to_owned());
        }
        if self.guid != guid || self.model_identifier != model_identifier {
            return Err(format!(
                "the FMUstate belongs to {} (GUID {}), not to {model_identifier} (GUID {guid})",
                self.model_identifier, self.guid
            ));
        }
        Ok(())
    }

    /// Called right before the object is dropped, so that a stale copy of the pointer fails
    /// the magic check as long as the memory is not reused.
    pub fn invalidate(&mut self) {
        self.magic = 0;
    }
}

/// The state codes of the byte format. `stepInProgress` and `fatal` are never saved.
fn state_code(state: State) -> u8 {
    match state {
        State::Instantiated => 0,
        State::InitializationMode => 1,
        State::StepComplete => 2,
        State::StepInProgress => 3,
        State::StepFailed => 4,
        State::StepCanceled => 5,
        State::Terminated => 6,
        State::Error => 7,
        State::Fatal => 8,
    }
}

fn state_from_code(code: u8) -> Result<State, String> {
    match code {
        0 => Ok(State::Instantiated),
        1 => Ok(State::InitializationMode),
        2 => Ok(State::StepComplete),
        4 => Ok(State::StepFailed),
        5 => Ok(State::StepCanceled),
        6 => Ok(State::Terminated),
        7 => Ok(State::Error),
        other => Err(format!("unknown or unsavable state code {other}")),
    }
}

/// Whether a state needs (`Some(true)`), forbids (`Some(false)`) or allows either (`None`) a
/// running simulation: one exists exactly from a successful `fmi2ExitInitializationMode` on.
fn needs_simulation(state: State) -> Option<bool> {
    match state {
        State::Instantiated | State::InitializationMode => Some(false),
        State::StepComplete
        | State::StepInProgress
        | State::StepFailed
        | State::StepCanceled
        | State::Terminated => Some(true),
        State::Error | State::Fatal => None,
    }
}

fn push_u32(out: &mut Vec<u8>, value: usize) {
    out.extend_from_slice(&u32::try_from(value).unwrap_or(u32::MAX).to_le_bytes());
}

fn push_f64(out: &mut Vec<u8>, value: f64) {
    out.extend_from_slice(&value.to_le_bytes());
}

/// The bytes of `snapshot` (format above). `dynamic_state` is the simulation's
/// `dynamic_state()`, `None` when there is no simulation.
pub fn serialize(guid: &str, snapshot: &Snapshot, dynamic_state: Option<&[f64]>) -> Vec<u8> {
    let values = snapshot.values.len();
    let dynamic = dynamic_state.map_or(0, <[f64]>::len);
    let capacity = guid
        .len()
        .saturating_add(values.saturating_mul(9 + 16))
        .saturating_add(dynamic.saturating_mul(8))
        .saturating_add(96);
    let mut out = Vec::with_capacity(capacity.min(1 << 30));
    out.extend_from_slice(&SERIALIZED_MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    push_u32(&mut out, guid.len());
    out.extend_from_slice(guid.as_bytes());
    out.push(state_code(snapshot.state));
    push_f64(&mut out, snapshot.time);
    push_f64(&mut out, snapshot.start_time);
    match snapshot.stop_time {
        Some(stop) => {
            out.push(1);
            push_f64(&mut out, stop);
        }
        None => out.push(0),
    }
    push_u32(&mut out, values);
    for index in 0..values {
        match snapshot.values.get(index) {
            Some(Value::Real(value)) => {
                out.push(TAG_REAL);
                push_f64(&mut out, value);
            }
            Some(Value::Integer(value)) => {
                out.push(TAG_INTEGER);
                out.extend_from_slice(&value.to_le_bytes());
            }
            Some(Value::Boolean(value)) => {
                out.push(TAG_BOOLEAN);
                out.push(u8::from(value));
            }
            // Not reachable: `index < len`. A 0 tag makes the buffer unreadable, never wrong.
            None => out.push(0),
        }
    }
    push_u32(&mut out, snapshot.input_derivatives.len());
    for [first, second] in &snapshot.input_derivatives {
        push_f64(&mut out, *first);
        push_f64(&mut out, *second);
    }
    match dynamic_state {
        Some(state) => {
            out.push(1);
            out.extend_from_slice(&u64::try_from(state.len()).unwrap_or(u64::MAX).to_le_bytes());
            for value in state {
                push_f64(&mut out, *value);
            }
        }
        None => out.push(0),
    }
    let checksum = fnv1a64(&out);
    out.extend_from_slice(&checksum.to_le_bytes());
    out
}

/// What a buffer holds, checked against the variable table but before the simulation is
/// rebuilt.
#[derive(Debug)]
pub struct Decoded {
    pub state: State,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub values: Vec<Value>,
    pub input_derivatives: Vec<[f64; 2]>,
    pub dynamic_state: Option<Vec<f64>>,
}

/// A cursor that never reads past the end and never panics.
struct Reader<'a> {
    rest: &'a [u8],
}

impl<'a> Reader<'a> {
    fn take(&mut self, count: usize, what: &str) -> Result<&'a [u8], String> {
        if count > self.rest.len() {
            return Err(format!(
                "truncated: {what} needs {count} bytes, {} are left",
                self.rest.len()
            ));
        }
        let (head, tail) = self.rest.split_at(count);
        self.rest = tail;
        Ok(head)
    }

    fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], String> {
        let bytes = self.take(N, what)?;
        <[u8; N]>::try_from(bytes).map_err(|_| format!("truncated: {what}"))
    }

    fn u8(&mut self, what: &str) -> Result<u8, String> {
        Ok(u8::from_le_bytes(self.array::<1>(what)?))
    }

    fn flag(&mut self, what: &str) -> Result<bool, String> {
        match self.u8(what)? {
            0 => Ok(false),
            1 => Ok(true),
            other => Err(format!("{what} is {other}, not 0 or 1")),
        }
    }

    fn u32(&mut self, what: &str) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array::<4>(what)?))
    }

    fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array::<8>(what)?))
    }

    fn i32(&mut self, what: &str) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.array::<4>(what)?))
    }

    fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array::<8>(what)?))
    }

    fn finite(&mut self, what: &str) -> Result<f64, String> {
        let value = self.f64(what)?;
        if value.is_finite() {
            Ok(value)
        } else {
            Err(format!("{what} is {value}, not a finite number"))
        }
    }

    /// A count of items of `item_size` bytes each, checked against the bytes left before
    /// anything is allocated for them.
    fn count(&mut self, value: u64, item_size: usize, what: &str) -> Result<usize, String> {
        let count = usize::try_from(value).map_err(|_| format!("{what} {value} is too large"))?;
        match count.checked_mul(item_size) {
            Some(bytes) if bytes <= self.rest.len() => Ok(count),
            _ => Err(format!(
                "{what} {value} needs more than the {} bytes left",
                self.rest.len()
            )),
        }
    }
}

/// Reads and checks a buffer of this format for the model `description` with `guid`.
pub fn deserialize(
    bytes: &[u8],
    guid: &str,
    description: &FmuDescription,
) -> Result<Decoded, String> {
    let header = SERIALIZED_MAGIC.len() + 4;
    if bytes.len() < header + 8 {
        return Err(format!(
            "truncated: {} bytes are fewer than magic, version and checksum",
            bytes.len()
        ));
    }
    if bytes.get(..SERIALIZED_MAGIC.len()) != Some(&SERIALIZED_MAGIC[..]) {
        return Err("not a serialized railvti FMU state (wrong magic bytes)".to_owned());
    }
    let Some((body, checksum)) = bytes.split_last_chunk::<8>() else {
        return Err("truncated: no checksum".to_owned());
    };
    let mut reader = Reader {
        rest: body.get(SERIALIZED_MAGIC.len()..).unwrap_or_default(),
    };
    let version = reader.u32("format version")?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "format version {version} is not the supported version {FORMAT_VERSION}"
        ));
    }
    let expected = fnv1a64(body);
    let stored = u64::from_le_bytes(*checksum);
    if stored != expected {
        return Err(format!(
            "bad checksum {stored:#018x} (the bytes give {expected:#018x}): corrupted, truncated or overlong"
        ));
    }

    let guid_length = reader.u32("GUID length")?;
    let guid_length = reader.count(u64::from(guid_length), 1, "GUID length")?;
    let saved_guid = reader.take(guid_length, "GUID")?;
    if saved_guid != guid.as_bytes() {
        return Err(format!(
            "the state belongs to another model (GUID {}), not to {} (GUID {guid})",
            String::from_utf8_lossy(saved_guid),
            description.model_identifier
        ));
    }

    let state = state_from_code(reader.u8("state code")?)?;
    let time = reader.finite("time")?;
    let start_time = reader.finite("start time")?;
    let stop_time = if reader.flag("stop-time flag")? {
        let stop = reader.finite("stop time")?;
        if stop < start_time {
            return Err(format!(
                "stop time {stop} is before start time {start_time}"
            ));
        }
        Some(stop)
    } else {
        None
    };
    let slack = 1e-9 * time.abs().max(1.0);
    if time < start_time - slack || stop_time.is_some_and(|stop| time > stop + slack) {
        return Err(format!(
            "time {time} is outside [start time {start_time}, stop time {stop_time:?}]"
        ));
    }

    let variables = &description.variables;
    let value_count = reader.u32("value count")?;
    if usize::try_from(value_count).ok() != Some(variables.len()) {
        return Err(format!(
            "{value_count} values, but {} has {} variables",
            description.model_identifier,
            variables.len()
        ));
    }
    let mut values = Vec::with_capacity(variables.len());
    for (vr, variable) in variables.iter().enumerate() {
        let tag = reader.u8("type tag")?;
        let settable = matches!(variable.causality, Causality::Parameter | Causality::Input);
        let value = match (&variable.kind, tag) {
            (VariableKind::Real { .. }, TAG_REAL) => {
                let value = reader.f64(&variable.name)?;
                // Outputs and calculated parameters are recomputed, so any saved value will do.
                if settable {
                    variable.check_real(vr, value)?;
                }
                Value::Real(value)
            }
            // Enumerations are stored as their item values (Integers, FMI 2.0 §2.1.7).
            (VariableKind::Integer { .. } | VariableKind::Enumeration { .. }, TAG_INTEGER) => {
                let value = reader.i32(&variable.name)?;
                variable.check_integer(vr, value)?;
                Value::Integer(value)
            }
            (VariableKind::Boolean { .. }, TAG_BOOLEAN) => match reader.u8(&variable.name)? {
                0 => Value::Boolean(false),
                1 => Value::Boolean(true),
                other => {
                    return Err(format!(
                        "{} (value reference {vr}): {other} is not a Boolean (0 or 1)",
                        variable.name
                    ))
                }
            },
            (kind, tag) => {
                return Err(format!(
                    "{} (value reference {vr}) is a {}, but the type tag is {tag}",
                    variable.name,
                    kind.type_name()
                ))
            }
        };
        values.push(value);
    }

    let derivative_count = reader.u32("input-derivative count")?;
    if usize::try_from(derivative_count).ok() != Some(variables.len()) {
        return Err(format!(
            "{derivative_count} input derivatives, but {} has {} variables",
            description.model_identifier,
            variables.len()
        ));
    }
    let mut input_derivatives = Vec::with_capacity(variables.len());
    for variable in variables {
        let first = reader.finite("input derivative")?;
        let second = reader.finite("input derivative")?;
        let may_have = description.can_interpolate_inputs
            && variable.causality == Causality::Input
            && variable.is_real();
        if !may_have && (first != 0.0 || second != 0.0) {
            return Err(format!(
                "{} has input derivatives but is no Real input of an FMU that interpolates inputs",
                variable.name
            ));
        }
        input_derivatives.push([first, second]);
    }

    let dynamic_state = if reader.flag("simulation flag")? {
        let count = reader.u64("dynamic-state length")?;
        let count = reader.count(count, 8, "dynamic-state length")?;
        let mut state = Vec::with_capacity(count);
        for _ in 0..count {
            state.push(reader.finite("dynamic state")?);
        }
        Some(state)
    } else {
        None
    };
    if needs_simulation(state).is_some_and(|needed| needed != dynamic_state.is_some()) {
        return Err(format!(
            "state {} {} a running simulation",
            state.name(),
            if dynamic_state.is_some() {
                "cannot have"
            } else {
                "needs"
            }
        ));
    }
    if !reader.rest.is_empty() {
        return Err(format!(
            "overlong: {} bytes follow the dynamic state",
            reader.rest.len()
        ));
    }
    Ok(Decoded {
        state,
        time,
        start_time,
        stop_time,
        values,
        input_derivatives,
        dynamic_state,
    })
}
