//! What an FMU provides to this layer: an adapter that declares the variables and builds the
//! running model, and the running model itself.

use super::description::FmuDescription;
use super::values::{Inputs, Values};

/// One FMU = one adapter.
pub trait FmuAdapter: Send + Sync + 'static {
    /// The interface, built once (e.g. in a `std::sync::OnceLock` inside the adapter).
    fn description(&self) -> &FmuDescription;

    /// Called in `fmi2ExitInitializationMode` with the value of every variable (parameters set
    /// by the host, inputs, start values). `Err(message)` → `fmi2Error`; the message, which
    /// names the offending variable, is logged and the instance goes to the error state.
    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String>;
}

/// The running model of one instance.
pub trait Simulation: Send {
    /// Advance from `time` to `time + step`. `inputs` gives the current input values (and
    /// tunable parameters) and, when the host set them with `fmi2SetRealInputDerivatives`,
    /// their 1st/2nd derivatives at `time` (0 otherwise). `Err` → `fmi2Error`, error state.
    fn do_step(&mut self, inputs: &Inputs, time: f64, step: f64) -> Result<(), String>;

    /// Write the current outputs and calculated parameters into `values`.
    fn write_outputs(&self, values: &mut Values);

    /// `fmi2GetRealOutputDerivatives` for the output at `index` (value reference) and
    /// `order` (1..=maxOutputDerivativeOrder, checked by the caller).
    fn output_derivative(&self, index: usize, order: i32) -> Result<f64, String> {
        let _ = (index, order);
        Err("output derivatives are not supported".to_owned())
    }

    /// A copy of the running model (`fmi2GetFMUstate`).
    fn clone_box(&self) -> Box<dyn Simulation>;

    /// Everything that changes while the model runs, as numbers (for
    /// `fmi2SerializeFMUstate`). Parameters are not part of it: deserialization rebuilds the
    /// simulation with `FmuAdapter::initialize` from the serialized values first, then calls
    /// `restore_dynamic_state`.
    fn dynamic_state(&self) -> Vec<f64>;

    /// Restores what `dynamic_state` returned, so that the run continues bit-identically;
    /// `Err` (and nothing changed) on a wrong length or a non-finite value.
    fn restore_dynamic_state(&mut self, state: &[f64]) -> Result<(), String>;

    /// `∂output/∂input` at the current state, with the inputs at their values in `values`
    /// (`fmi2GetDirectionalDerivative`; value references as indices). The default, 0, is right
    /// for every output that does not react to the input in the same instant.
    fn partial_derivative(
        &self,
        values: &Values,
        output: usize,
        input: usize,
    ) -> Result<f64, String> {
        let _ = (values, output, input);
        Ok(0.0)
    }
}
