//! A generic FMI 2.0 Co-Simulation layer in the style of the Modelica Reference FMUs: this
//! layer owns the C interface, the state machine, the argument checks and the logging; each
//! FMU is a thin `FmuAdapter` that declares its variables and builds a `Simulation`.
//!
//! Value references are the 0-based positions in `FmuDescription::variables`.

pub mod adapter;
pub mod description;
pub mod exports;
pub mod hash;
pub mod instance;
pub mod logging;
pub mod machine;
pub mod registry;
pub mod state;
pub mod types;
pub mod uri;
pub mod value_types;
pub mod values;
pub mod variables;
pub mod xml;

pub use adapter::{DomainEnd, FmuAdapter, Simulation};
pub use description::{DefaultExperiment, FmuDescription, Identity};
pub use values::{Inputs, Value, Values};
pub use variables::{
    BaseUnit, Causality, DisplayUnit, EnumerationItem, EnumerationType, Initial, UnitDefinition,
    Variability, Variable, VariableKind,
};
