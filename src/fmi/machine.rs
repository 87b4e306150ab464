//! The FMI 2.0 Co-Simulation state machine (§4.2.4): the states, which call is allowed in
//! which state, and the calls themselves, each named once (`Call`): its exported name and its
//! allowed-states mask come from the same token.

/// The states of FMI 2.0 §4.2.4. `StepInProgress` is never entered: `fmi2DoStep` is
/// synchronous, so it never returns `fmi2Pending`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl State {
    pub fn bit(self) -> u16 {
        1 << (self as u16)
    }

    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepInProgress => "stepInProgress",
            State::StepFailed => "stepFailed",
            State::StepCanceled => "stepCanceled",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        }
    }
}

/// The table of allowed calls per state, FMI 2.0 §4.2.4 (one bit per `State`).
pub mod allowed {
    use super::State::*;

    const fn set(states: &[super::State]) -> u16 {
        let mut mask = 0;
        let mut i = 0;
        while i < states.len() {
            mask |= 1 << (states[i] as u16);
            i += 1;
        }
        mask
    }

    pub const SET_DEBUG_LOGGING: u16 = set(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepInProgress,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ]);
    pub const SETUP_EXPERIMENT: u16 = set(&[Instantiated]);
    pub const ENTER_INITIALIZATION_MODE: u16 = set(&[Instantiated]);
    pub const EXIT_INITIALIZATION_MODE: u16 = set(&[InitializationMode]);
    pub const TERMINATE: u16 = set(&[StepComplete, StepFailed, StepCanceled]);
    pub const RESET: u16 = set(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ]);
    pub const GET_VALUES: u16 = set(&[
        InitializationMode,
        StepComplete,
        StepFailed,
        StepCanceled,
        Terminated,
        Error,
    ]);
    pub const SET_VALUES: u16 = set(&[Instantiated, InitializationMode, StepComplete]);
    pub const FMU_STATE: u16 = RESET;
    pub const DIRECTIONAL_DERIVATIVE: u16 = GET_VALUES;
    pub const SET_REAL_INPUT_DERIVATIVES: u16 = SET_VALUES;
    pub const GET_REAL_OUTPUT_DERIVATIVES: u16 =
        set(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]);
    pub const DO_STEP: u16 = set(&[StepComplete]);
    pub const CANCEL_STEP: u16 = set(&[StepInProgress]);
    pub const GET_STATUS: u16 = set(&[StepComplete, StepInProgress, StepFailed, Terminated]);
}

/// A value written in `<CoSimulation>`-free form: what `fmi2GetStatus` & co. ask about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusKind {
    DoStepStatus,
    PendingStatus,
    LastSuccessfulTime,
    Terminated,
}

impl StatusKind {
    pub fn from_c(kind: i32) -> Result<StatusKind, String> {
        match kind {
            0 => Ok(StatusKind::DoStepStatus),
            1 => Ok(StatusKind::PendingStatus),
            2 => Ok(StatusKind::LastSuccessfulTime),
            3 => Ok(StatusKind::Terminated),
            other => Err(format!("unknown fmi2StatusKind {other}")),
        }
    }
}

/// Declares `Call` from `function => mask` pairs: each variant is spelled as the exported C
/// function it guards, so one token gives the function its Rust name, its C symbol (the
/// `fmi_function!` of `exports`), the name its log messages carry and its allowed states.
macro_rules! calls {
    ($($variant:ident => $mask:expr),* $(,)?) => {
        /// An FMI function guarded by the state machine.
        #[allow(non_camel_case_types)]
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Call {
            $($variant),*
        }

        impl Call {
            pub const ALL: &'static [Call] = &[$(Call::$variant),*];

            /// The exported C name, e.g. `fmi2DoStep`.
            pub fn name(self) -> &'static str {
                match self {
                    $(Call::$variant => stringify!($variant)),*
                }
            }

            /// The states it is allowed in (one bit per `State`).
            pub fn allowed(self) -> u16 {
                match self {
                    $(Call::$variant => $mask),*
                }
            }
        }
    };
}

calls! {
    fmi2SetDebugLogging => allowed::SET_DEBUG_LOGGING,
    fmi2SetupExperiment => allowed::SETUP_EXPERIMENT,
    fmi2EnterInitializationMode => allowed::ENTER_INITIALIZATION_MODE,
    fmi2ExitInitializationMode => allowed::EXIT_INITIALIZATION_MODE,
    fmi2Terminate => allowed::TERMINATE,
    fmi2Reset => allowed::RESET,
    fmi2GetReal => allowed::GET_VALUES,
    fmi2GetInteger => allowed::GET_VALUES,
    fmi2GetBoolean => allowed::GET_VALUES,
    fmi2GetString => allowed::GET_VALUES,
    fmi2SetReal => allowed::SET_VALUES,
    fmi2SetInteger => allowed::SET_VALUES,
    fmi2SetBoolean => allowed::SET_VALUES,
    fmi2SetString => allowed::SET_VALUES,
    fmi2GetFMUstate => allowed::FMU_STATE,
    fmi2SetFMUstate => allowed::FMU_STATE,
    fmi2FreeFMUstate => allowed::FMU_STATE,
    fmi2SerializedFMUstateSize => allowed::FMU_STATE,
    fmi2SerializeFMUstate => allowed::FMU_STATE,
    fmi2DeSerializeFMUstate => allowed::FMU_STATE,
    fmi2GetDirectionalDerivative => allowed::DIRECTIONAL_DERIVATIVE,
    fmi2SetRealInputDerivatives => allowed::SET_REAL_INPUT_DERIVATIVES,
    fmi2GetRealOutputDerivatives => allowed::GET_REAL_OUTPUT_DERIVATIVES,
    fmi2DoStep => allowed::DO_STEP,
    fmi2CancelStep => allowed::CANCEL_STEP,
    fmi2GetStatus => allowed::GET_STATUS,
    fmi2GetRealStatus => allowed::GET_STATUS,
    fmi2GetIntegerStatus => allowed::GET_STATUS,
    fmi2GetBooleanStatus => allowed::GET_STATUS,
    fmi2GetStringStatus => allowed::GET_STATUS,
}

impl Call {
    /// Why a call is refused in `state`: the state table, and for a call that is never
    /// allowed in a state these FMUs reach, why not.
    pub fn check(self, state: State) -> Result<(), String> {
        if self.allowed() & state.bit() != 0 {
            return Ok(());
        }
        let mut message = format!("{} is not allowed in state {}", self.name(), state.name());
        if self == Call::fmi2CancelStep {
            // stepInProgress is never entered (fmi2DoStep is synchronous).
            message.push_str(
                ": not supported, fmi2DoStep is synchronous, there is never a step to cancel",
            );
        }
        Err(message)
    }
}
