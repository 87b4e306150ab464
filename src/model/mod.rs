//! The physics of `MODEL.md`: parameters, vehicle, track, contact, wheel defects, the coupled
//! system, its split into two subsystems, the static initial state and the integrator.
