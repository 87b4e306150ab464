//! railvti: railway vehicle–track interaction with wheel flats.
//!
//! `model` is the physics of `MODEL.md` and knows nothing of FMI; `fmi` is a generic FMI 2.0
//! co-simulation layer; `fmus` holds the thin adapters that expose the model as FMUs.
//!
//! Unsafe code is denied everywhere but at the C boundary (`fmi::exports`, the C logger call
//! in `fmi::logging`, `export_fmus!`), the model's one CPU dispatch (`model::simd`) and the
//! exponential step's kernels, each marked where it is allowed.
#![deny(unsafe_code)]

pub mod fmi;
pub mod fmus;
pub mod model;

// The FMI layer serves the FMUs of `fmus` (the toy oscillator too in test builds and with the
// `toy-fmu` feature) and those of the consist file in an FMU's resources: the registry is
// handed to it here, never looked up from inside it.
export_fmus!(
    crate::fmus::instantiable_adapters,
    factory = crate::fmus::consist_fmus::consist_fmus
);

#[cfg(test)]
#[allow(unsafe_code)] // the tests call the FMI functions through the C boundary
mod tests;
