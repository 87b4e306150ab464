//! What drives the vehicle along the rail over one step: its speed, its acceleration (the load
//! transfer, MODEL.md "Longitudinal load transfer") and the slip velocity of each wheel (its
//! rotation, MODEL.md "Wheel rotation"). Each is a polynomial in the time since the start of
//! the step.

use super::error::ModelError;
use super::guards::input_variable;
use super::params::limits;
use super::signal::InputSignal;

/// The longitudinal inputs of one step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion {
    /// Speed `v` along the rail (m/s).
    pub speed: InputSignal,
    /// Forward acceleration `a` (m/s², negative when braking) of the load transfer.
    pub acceleration: InputSignal,
    /// Slip velocity `v − ω_j R` of each wheel (m/s): 0 rolling, `v` locked.
    pub slip: [InputSignal; 2],
}

impl Motion {
    /// Pure rolling at `speed`, no load transfer: the paper's model.
    pub fn rolling(speed: InputSignal) -> Self {
        Motion {
            speed,
            acceleration: InputSignal::held(0.0),
            slip: [InputSignal::held(0.0); 2],
        }
    }

    /// Every input held: speed, acceleration, slip velocity of wheel 1 and of wheel 2.
    pub fn held(values: [f64; 4]) -> Self {
        Motion {
            speed: InputSignal::held(values[0]),
            acceleration: InputSignal::held(values[1]),
            slip: [InputSignal::held(values[2]), InputSignal::held(values[3])],
        }
    }

    /// The values at the start of the step, in the order of `held`.
    pub fn values(&self) -> [f64; 4] {
        [
            self.speed.value,
            self.acceleration.value,
            self.slip[0].value,
            self.slip[1].value,
        ]
    }

    /// Every input held at the value it has `tau` after the start of the step.
    pub fn held_at(&self, tau: f64) -> Self {
        Motion {
            speed: InputSignal::held(self.speed.at(tau)),
            acceleration: InputSignal::held(self.acceleration.at(tau)),
            slip: [
                InputSignal::held(self.slip[0].at(tau)),
                InputSignal::held(self.slip[1].at(tau)),
            ],
        }
    }

    /// The distance wheel `j` rolls in the first `tau` of the step: `∫ (v − slip_j) dt`
    /// (with no slip exactly `∫ v dt`, bit for bit).
    #[inline(always)]
    pub fn rolled(&self, wheel: usize, tau: f64) -> f64 {
        self.speed.integral(tau) - self.slip[wheel].integral(tau)
    }

    /// The rolling speed `ω_j R = v − slip_j` of wheel `j` at `tau`.
    #[inline(always)]
    pub fn rolling_speed(&self, wheel: usize, tau: f64) -> f64 {
        self.speed.at(tau) - self.slip[wheel].at(tau)
    }

    /// Refuses non-finite or implausible accelerations and slip velocities (at the start and
    /// the end of a step of length `span`); the speed is checked by the model that moves.
    pub fn check(&self, span: f64) -> Result<(), ModelError> {
        ConsistMotion::from(*self).check(span, 2)
    }
}

/// The longitudinal inputs of one step for a vehicle of any number of wheels (MODEL.md
/// "Wagons and trains": one speed and acceleration per consist, a slip velocity per wheel).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ConsistMotion {
    /// Speed `v` along the rail (m/s).
    pub speed: InputSignal,
    /// Forward acceleration `a` (m/s², negative when braking) of the load transfer.
    pub acceleration: InputSignal,
    /// Slip velocity `v − ω_j R` of each wheel, front to rear (m/s).
    pub slip: Vec<InputSignal>,
}

impl ConsistMotion {
    /// Pure rolling of `wheels` wheels at `speed`, no load transfer.
    pub fn rolling(speed: InputSignal, wheels: usize) -> Self {
        ConsistMotion {
            speed,
            acceleration: InputSignal::held(0.0),
            slip: vec![InputSignal::held(0.0); wheels],
        }
    }

    /// Every input held: speed, acceleration and one slip velocity per wheel.
    pub fn held(speed: f64, acceleration: f64, slip: &[f64]) -> Self {
        ConsistMotion {
            speed: InputSignal::held(speed),
            acceleration: InputSignal::held(acceleration),
            slip: slip.iter().map(|&s| InputSignal::held(s)).collect(),
        }
    }

    /// The motion of a vehicle of `wheels` wheels from a two-wheel `Motion`: its slip
    /// velocities for two wheels, and for any other count only a rolling one (both slips
    /// exactly 0, which then rolls every wheel). `None` otherwise.
    pub fn from_motion(motion: &Motion, wheels: usize) -> Option<Self> {
        if wheels == 2 {
            return Some(ConsistMotion::from(*motion));
        }
        let rolling = motion.slip.iter().all(|s| *s == InputSignal::held(0.0));
        rolling.then(|| ConsistMotion {
            speed: motion.speed,
            acceleration: motion.acceleration,
            slip: vec![InputSignal::held(0.0); wheels],
        })
    }

    /// The values at the start of the step: speed, acceleration, then the slip velocities.
    pub fn values(&self) -> Vec<f64> {
        let mut values = vec![self.speed.value, self.acceleration.value];
        values.extend(self.slip.iter().map(|s| s.value));
        values
    }

    /// Every input held at the value it has `tau` after the start of the step.
    pub fn held_at(&self, tau: f64) -> Self {
        ConsistMotion {
            speed: InputSignal::held(self.speed.at(tau)),
            acceleration: InputSignal::held(self.acceleration.at(tau)),
            slip: self
                .slip
                .iter()
                .map(|s| InputSignal::held(s.at(tau)))
                .collect(),
        }
    }

    /// Sets `self` to `other` without allocating when the wheel counts agree.
    pub fn assign(&mut self, other: &ConsistMotion) {
        self.speed = other.speed;
        self.acceleration = other.acceleration;
        self.slip.clone_from(&other.slip);
    }

    /// The distance wheel `j` rolls in the first `tau` of the step: `∫ (v − slip_j) dt`.
    #[inline(always)]
    pub fn rolled(&self, wheel: usize, tau: f64) -> f64 {
        self.speed.integral(tau) - self.slip[wheel].integral(tau)
    }

    /// The rolling speed `ω_j R = v − slip_j` of wheel `j` at `tau`.
    #[inline(always)]
    pub fn rolling_speed(&self, wheel: usize, tau: f64) -> f64 {
        self.speed.at(tau) - self.slip[wheel].at(tau)
    }

    /// Refuses non-finite or implausible accelerations and slip velocities (at the start and
    /// the end of a step of length `span`), and a slip count other than `wheels`; the speed is
    /// checked by the model that moves.
    pub fn check(&self, span: f64, wheels: usize) -> Result<(), ModelError> {
        if self.slip.len() != wheels {
            return Err(ModelError::Input(format!(
                "one slip velocity per wheel: the vehicle has {wheels} wheels, got {}",
                self.slip.len()
            )));
        }
        bounded(
            None,
            "acceleration",
            &self.acceleration,
            span,
            limits::ACCELERATION,
            "m/s2",
        )?;
        for (j, slip) in self.slip.iter().enumerate() {
            let max = limits::SLIP_VELOCITY;
            bounded(Some(j + 1), "slipVelocity", slip, span, max, "m/s")?;
        }
        Ok(())
    }
}

impl From<Motion> for ConsistMotion {
    fn from(motion: Motion) -> Self {
        ConsistMotion {
            speed: motion.speed,
            acceleration: motion.acceleration,
            slip: motion.slip.to_vec(),
        }
    }
}

/// An input finite and within `±max` at the start and the end of a step of length `span`.
fn bounded(
    wheel: Option<usize>,
    input: &str,
    signal: &InputSignal,
    span: f64,
    max: f64,
    unit: &str,
) -> Result<(), ModelError> {
    let end = signal.at(span);
    if !signal.is_finite() || !end.is_finite() {
        return Err(ModelError::Input(format!(
            "{} must be finite, got {} {unit} (rate {}, {})",
            input_variable(wheel, input),
            signal.value,
            signal.first,
            signal.second
        )));
    }
    if signal.value.abs() > max || end.abs() > max {
        return Err(ModelError::Input(format!(
            "{} must lie within ±{max} {unit}, got {} {unit} at the start and {end} {unit} at \
             the end of the step",
            input_variable(wheel, input),
            signal.value
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refusal(motion: Motion, span: f64) -> String {
        match motion.check(span) {
            Err(ModelError::Input(message)) => message,
            other => panic!("expected an input refusal, got {other:?}"),
        }
    }

    #[test]
    fn plausible_inputs_pass_and_each_refusal_names_its_input() {
        let mut motion = Motion::held([20.0, -1.5, 0.3, 0.0]);
        assert!(motion.check(1e-3).is_ok());

        // In range at the start, out of range at the end of the step (a ramp).
        motion.slip[1] = InputSignal::linear(150.0, 1e5);
        let message = refusal(motion, 1e-3);
        assert!(
            message.starts_with("wheel[2].slipVelocity must lie within ±200 m/s"),
            "{message}"
        );
        assert!(message.contains("250 m/s at the end"), "{message}");

        motion.slip[1] = InputSignal::held(0.0);
        motion.slip[0] = InputSignal::held(f64::NAN);
        let message = refusal(motion, 1e-3);
        assert!(
            message.starts_with("wheel[1].slipVelocity must be finite"),
            "{message}"
        );

        motion.slip[0] = InputSignal::held(0.0);
        motion.acceleration = InputSignal::held(-31.0);
        let message = refusal(motion, 1e-3);
        assert!(
            message.starts_with("acceleration must lie within ±30 m/s2"),
            "{message}"
        );
    }
}
