//! Tests of the FMI layer through the exported C functions, on the toy oscillator and the
//! shipped FMUs (kept outside `fmi`, which never names the FMUs it serves).

mod corrupted_states;
mod directional_derivatives;
mod driver;
mod enumerations;
mod fmi_layer;
mod fmu_state;
mod real_track;
mod reset_and_outputs;
