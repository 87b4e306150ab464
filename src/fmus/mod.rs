//! The registry of the FMUs this binary serves. `fmi2Instantiate` picks the adapter whose
//! GUID the host passes, so one cdylib serves every FMU (copied into each archive under its
//! model identifier).

use crate::fmi::FmuAdapter;

pub mod documentation;
pub mod parameters;
#[cfg(any(test, feature = "toy-fmu"))]
pub mod toy;
pub mod track;
pub mod vehicle;
pub mod vehicle_track;

/// The parts every railvti FMU shares: SI units with display units, the S1 default experiment
/// at the paper's 78 µs step, interpolated inputs.
fn fmu_description(
    model_identifier: &'static str,
    description: &str,
    variables: Vec<crate::fmi::Variable>,
    max_output_derivative_order: u32,
    documentation_html: String,
) -> crate::fmi::FmuDescription {
    crate::fmi::FmuDescription {
        model_identifier,
        model_name: model_identifier.into(),
        description: description.into(),
        variables,
        default_experiment: crate::fmi::DefaultExperiment {
            start_time: 0.0,
            stop_time: crate::model::Scenario::S1.duration(),
            step_size: crate::model::Parameters::default().solver.max_step,
        },
        can_interpolate_inputs: true,
        max_output_derivative_order,
        units: crate::fmi::standard_units(),
        documentation_html: Some(documentation_html),
    }
}

/// An input over the coming step: its value and the derivatives the host set with
/// `fmi2SetRealInputDerivatives` (0 where none).
fn input_signal(
    inputs: &crate::fmi::Inputs,
    index: usize,
) -> Result<crate::model::InputSignal, String> {
    Ok(crate::model::InputSignal {
        value: inputs.real_at(index)?,
        first: inputs.derivative_at(index, 1),
        second: inputs.derivative_at(index, 2),
    })
}

/// The FMUs that are packaged and shipped.
pub fn adapters() -> &'static [&'static dyn FmuAdapter] {
    &[
        &vehicle_track::VehicleTrack,
        &vehicle::Vehicle,
        &track::Track,
    ]
}

/// What `fmi2Instantiate` may instantiate: the shipped FMUs plus, in test builds or with the
/// `toy-fmu` feature (never in shipped binaries), the toy oscillator.
pub fn instantiable_adapters() -> &'static [&'static dyn FmuAdapter] {
    #[cfg(any(test, feature = "toy-fmu"))]
    {
        static ALL: std::sync::OnceLock<Vec<&'static dyn FmuAdapter>> = std::sync::OnceLock::new();
        ALL.get_or_init(|| {
            let mut all = adapters().to_vec();
            all.push(&toy::ToyOscillator);
            all
        })
    }
    #[cfg(not(any(test, feature = "toy-fmu")))]
    {
        adapters()
    }
}
