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
