//! Library side of `fmu-build`, so that its tests can drive the packaging.

pub mod package;
