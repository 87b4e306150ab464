//! The inputs of a step: each a polynomial in the time since the start of the step, so that a
//! host's held, linear or quadratic input is known exactly at every stage of the integrator.

/// An input over one step, as the Taylor polynomial `value + first·τ + second·τ²/2` in the time
/// `τ` since the start of the step (held: both derivatives 0; linear: `second` = 0).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InputSignal {
    pub value: f64,
    pub first: f64,
    pub second: f64,
}

impl InputSignal {
    pub fn held(value: f64) -> Self {
        InputSignal {
            value,
            first: 0.0,
            second: 0.0,
        }
    }

    pub fn linear(value: f64, rate: f64) -> Self {
        InputSignal {
            value,
            first: rate,
            second: 0.0,
        }
    }

    /// Value at `tau` after the start of the step.
    pub fn at(&self, tau: f64) -> f64 {
        self.value + tau * (self.first + 0.5 * tau * self.second)
    }

    /// Rate at `tau`.
    pub fn rate_at(&self, tau: f64) -> f64 {
        self.first + tau * self.second
    }

    /// `∫₀^τ` of the signal.
    pub fn integral(&self, tau: f64) -> f64 {
        tau * (self.value + tau * (0.5 * self.first + tau * self.second / 6.0))
    }

    pub fn is_finite(&self) -> bool {
        self.value.is_finite() && self.first.is_finite() && self.second.is_finite()
    }
}
