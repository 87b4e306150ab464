//! Library side of `fmu-build`: packaging, running FMUs through fmi-rs's importer, the main job.

pub mod main_job;
pub mod master;
pub mod package;
pub mod simulate;
pub mod ssp;
pub mod strong;
