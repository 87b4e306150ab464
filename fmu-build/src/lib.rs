//! Library side of `fmu-build`: packaging and the FMUs' documentation, the importer and the masters that run the FMUs,
//! the SSP writer, the main job and its figure.
//!
//! Unsafe code is denied but in the importer, the C boundary to the FMUs' binaries.
#![deny(unsafe_code)]

pub mod braking;
pub mod coupling;
pub mod cross;
pub mod documentation;
#[allow(unsafe_code)] // the C boundary: loads the FMU binary and calls it
pub mod importer;
pub mod main_job;
pub mod master;
pub mod package;
pub mod pair;
pub mod plot;
pub mod reference;
pub mod scenarios;
pub mod settings;
pub mod simulate;
pub mod ssp;
pub mod strong;
