//! What the exponential scheme needs of the system it steps.

/// The non-linear part of the model around the track: the two contact forces, and the rates of
/// the states integrated explicitly (the vehicle's, none for the track alone).
pub trait ContactForcing {
    /// Positions of the two point loads along the rail at `time`.
    fn load_positions(&self, time: f64) -> [f64; 2];

    /// Contact forces at `time` for the explicit states `explicit` and the rail displacement
    /// under each wheel `rail`; writes the explicit states' rates into `explicit_rate`.
    fn contact_forces(
        &mut self,
        time: f64,
        explicit: &[f64],
        rail: [f64; 2],
        explicit_rate: &mut [f64],
    ) -> [f64; 2];

    /// The rail mode shapes `shape` (`Track::mode_shape`) of wheel `wheel` at `x`, the
    /// wheel's position at the end of a call: a system that reads the rail displacement there
    /// afterwards (its outputs) may keep them instead of computing them again.
    fn keep_mode_shape(&mut self, _wheel: usize, _x: f64, _shape: &[f64]) {}
}
