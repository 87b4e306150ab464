//! Tests of the FMI layer through the exported C functions, on the toy oscillator and the
//! shipped FMUs (kept outside `fmi`, which never names the FMUs it serves).

mod fmi_layer;
mod fmu_state;
