//! Library side of `fmu-build`: packaging, the importer and the masters that run the FMUs,
//! the SSP writer, the main job.

pub mod coupling;
pub mod importer;
pub mod main_job;
pub mod master;
pub mod package;
pub mod pair;
pub mod settings;
pub mod simulate;
pub mod ssp;
pub mod strong;
