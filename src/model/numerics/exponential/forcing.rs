//! What the exponential scheme needs of the system it steps.

/// The non-linear part of the model around the track: the contact forces of its wheels, and
/// the rates of the states integrated explicitly (the vehicle's, none for the track alone).
///
/// A system of two wheels may implement the two-wheel methods (`load_positions`,
/// `contact_forces`); a system of any number of wheels implements `wheel_count`,
/// `wheel_positions` and `wheel_contact_forces`. Each pair's defaults are written in terms of
/// the other, so a system implements one of them (the scheme calls only the second).
pub trait ContactForcing {
    /// Positions of the two point loads along the rail at `time`.
    fn load_positions(&self, time: f64) -> [f64; 2] {
        let mut positions = [0.0; 2];
        self.wheel_positions(time, &mut positions);
        positions
    }

    /// Contact forces at `time` for the explicit states `explicit` and the rail displacement
    /// under each wheel `rail`; writes the explicit states' rates into `explicit_rate`.
    fn contact_forces(
        &mut self,
        time: f64,
        explicit: &[f64],
        rail: [f64; 2],
        explicit_rate: &mut [f64],
    ) -> [f64; 2] {
        let mut forces = [0.0; 2];
        self.wheel_contact_forces(time, explicit, &rail, explicit_rate, &mut forces);
        forces
    }

    /// The number of wheels (point loads on the rail).
    fn wheel_count(&self) -> usize {
        2
    }

    /// Positions of the `wheel_count` point loads along the rail at `time` into `positions`.
    #[inline(always)]
    fn wheel_positions(&self, time: f64, positions: &mut [f64]) {
        positions.copy_from_slice(&self.load_positions(time));
    }

    /// Contact forces into `forces` at `time` for the explicit states `explicit` and the rail
    /// displacement under each wheel `rail`; writes the explicit states' rates into
    /// `explicit_rate`.
    #[inline(always)]
    fn wheel_contact_forces(
        &mut self,
        time: f64,
        explicit: &[f64],
        rail: &[f64],
        explicit_rate: &mut [f64],
        forces: &mut [f64],
    ) {
        let rail = [rail[0], rail[1]];
        forces.copy_from_slice(&self.contact_forces(time, explicit, rail, explicit_rate));
    }

    /// The rail mode shapes `shape` (`Track::mode_shape`) of wheel `wheel` at `x`, the
    /// wheel's position at the end of a call: a system that reads the rail displacement there
    /// afterwards (its outputs) may keep them instead of computing them again.
    fn keep_mode_shape(&mut self, _wheel: usize, _x: f64, _shape: &[f64]) {}
}
