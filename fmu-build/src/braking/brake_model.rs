//! The brake model: the Rust twin of `examples/brake/BrakeModel.py` (equations in the module
//! doc of `braking`), integrated with the library's RK4.

use railvti::model::integrator::{OdeSystem, Rk4, Stepper};
use railvti::model::Parameters;

/// Parameters of the brake model (defaults: scenario S5).
#[derive(Debug, Clone, PartialEq)]
pub struct BrakeParams {
    /// Car's share of mass carried by the quarter car (kg): M_c + M_t + 2 M_w.
    pub mass: f64,
    /// J_w/R² of one wheel (kg).
    pub wheel_rotating_mass: f64,
    pub initial_speed: f64,
    pub brake_start: f64,
    /// Demanded deceleration (m/s², positive).
    pub demand_deceleration: f64,
    pub cylinder_time_constant: f64,
    pub adhesion_coefficient: f64,
    pub release_slip: f64,
    pub reapply_slip: f64,
    /// Largest internal RK4 sub-step (s).
    pub max_step: f64,
}

impl BrakeParams {
    /// S5's brake for the car of `params` (its quarter-car mass and initial speed).
    pub fn s5(params: &Parameters) -> BrakeParams {
        let v = &params.vehicle;
        BrakeParams {
            mass: v.car_body_mass + v.bogie_mass + 2.0 * v.wheel_mass,
            wheel_rotating_mass: 500.0,
            initial_speed: params.speed,
            brake_start: 0.5,
            demand_deceleration: 1.0,
            cylinder_time_constant: 0.5,
            adhesion_coefficient: 0.25,
            release_slip: 1.0,
            reapply_slip: 0.2,
            max_step: 1e-4,
        }
    }

    /// [`analytic_stop`] of this brake: stopping time and distance from t = 0 on rolling wheels.
    pub fn analytic_stop(&self) -> (f64, f64) {
        let (v0, t_b) = (self.initial_speed, self.brake_start);
        analytic_stop(
            v0,
            t_b,
            self.demand_deceleration,
            self.cylinder_time_constant,
        )
    }
}

/// Stopping time and distance (both from t = 0) of a constant demand `demand` behind a
/// first-order lag `tau` applied at `brake_start` on rolling wheels:
/// `v(u) = v0 − a (u − τ (1 − e^{−u/τ}))`, u = t − t_b.
pub fn analytic_stop(initial_speed: f64, brake_start: f64, demand: f64, tau: f64) -> (f64, f64) {
    let (v0, a) = (initial_speed, demand);
    let speed = |u: f64| v0 - a * (u - tau * (1.0 - (-u / tau).exp()));
    let mut u = v0 / a + tau;
    for _ in 0..100 {
        let step = speed(u) / (-a * (1.0 - (-u / tau).exp()));
        u -= step;
        if step.abs() < 1e-15 * u.max(1.0) {
            break;
        }
    }
    let distance = v0 * brake_start + v0 * u
        - a * (0.5 * u * u - tau * u + tau * tau * (1.0 - (-u / tau).exp()));
    (brake_start + u, distance)
}

/// The brake model's state and its communication-step routine.
#[derive(Debug, Clone)]
pub struct BrakeModel {
    pub params: BrakeParams,
    /// Contact forces held over the step (N).
    pub contact_force: [f64; 2],
    /// [distance, speed, cylinder force, ω_1 R, ω_2 R].
    state: [f64; 5],
    sliding: [bool; 2],
    released: [bool; 2],
    stopped: bool,
    /// Forward acceleration at the end of the last step (m/s²).
    pub acceleration: f64,
    /// Σ F_j at the end of the last step (N).
    pub brake_force: f64,
    rk4: Rk4,
}

/// The brake's equations over one RK4 sub-step: the contact forces, the adhesion and
/// wheel-slide-protection modes and the brake demand are held; only the state moves.
struct BrakeDynamics<'a> {
    params: &'a BrakeParams,
    contact_force: [f64; 2],
    sliding: [bool; 2],
    released: [bool; 2],
    demand: f64,
}

impl BrakeDynamics<'_> {
    /// The brake force on wheel `i`: half the cylinder force, none while released.
    fn brake(&self, state: &[f64], i: usize) -> f64 {
        if self.released[i] {
            0.0
        } else {
            0.5 * state[2]
        }
    }

    /// (dv/dt, rail forces F_j, d(ω_j R)/dt) in the current modes.
    fn accelerations(&self, state: &[f64]) -> (f64, [f64; 2], [f64; 2]) {
        let p = self.params;
        let mu = p.adhesion_coefficient;
        let brake = [0, 1].map(|i| self.brake(state, i));
        let adhesion = [0, 1].map(|i| mu * self.contact_force[i].max(0.0));
        let (mut mass, mut pushing) = (p.mass, 0.0);
        for i in 0..2 {
            if self.sliding[i] {
                pushing += adhesion[i];
            } else {
                pushing += brake[i];
                mass += p.wheel_rotating_mass;
            }
        }
        let accel = -pushing / mass;
        let (mut forces, mut wheel) = ([0.0; 2], [0.0; 2]);
        for i in 0..2 {
            if self.sliding[i] {
                forces[i] = adhesion[i];
                wheel[i] = (forces[i] - brake[i]) / p.wheel_rotating_mass;
                if state[3 + i] <= 0.0 && wheel[i] < 0.0 {
                    wheel[i] = 0.0; // locked: the brake holds the wheel
                }
            } else {
                forces[i] = brake[i] + p.wheel_rotating_mass * accel;
                wheel[i] = accel;
            }
        }
        (accel, forces, wheel)
    }
}

impl OdeSystem for BrakeDynamics<'_> {
    fn derivative(&mut self, _time: f64, state: &[f64], rate: &mut [f64]) {
        let (accel, _, wheel) = self.accelerations(state);
        let cylinder = (self.demand - state[2]) / self.params.cylinder_time_constant;
        rate.copy_from_slice(&[state[1], accel, cylinder, wheel[0], wheel[1]]);
    }
}

impl BrakeModel {
    pub fn new(params: BrakeParams, contact_force: [f64; 2]) -> BrakeModel {
        let v0 = params.initial_speed;
        BrakeModel {
            stopped: v0 <= 0.0,
            params,
            contact_force,
            state: [0.0, v0, 0.0, v0, v0],
            sliding: [false; 2],
            released: [false; 2],
            acceleration: 0.0,
            brake_force: 0.0,
            rk4: Rk4::new(5),
        }
    }

    pub fn speed(&self) -> f64 {
        self.state[1]
    }

    pub fn distance(&self) -> f64 {
        self.state[0]
    }

    /// Slip velocity `v − ω_j R` of each wheel.
    pub fn slip(&self) -> [f64; 2] {
        [self.state[1] - self.state[3], self.state[1] - self.state[4]]
    }

    pub fn stopped(&self) -> bool {
        self.stopped
    }

    fn demand(&self, time: f64) -> f64 {
        let p = &self.params;
        if time < p.brake_start {
            0.0
        } else {
            (p.mass + 2.0 * p.wheel_rotating_mass) * p.demand_deceleration
        }
    }

    /// The equations in the current modes with `demand` held.
    fn dynamics(&self, demand: f64) -> BrakeDynamics<'_> {
        BrakeDynamics {
            params: &self.params,
            contact_force: self.contact_force,
            sliding: self.sliding,
            released: self.released,
            demand,
        }
    }

    /// Mode changes at the end of a sub-step, at `time`: adhesion lost or regained,
    /// wheel-slide protection released or reapplied.
    fn update_modes(&mut self, time: f64) {
        let demand = self.demand(time);
        for i in 0..2 {
            self.state[3 + i] = self.state[3 + i].max(0.0).min(self.state[1]);
        }
        // A change of one wheel changes the other's rolling force.
        for _ in 0..3 {
            let mut changed = false;
            let dynamics = self.dynamics(demand);
            let (accel, forces, _) = dynamics.accelerations(&self.state);
            let brake = [0, 1].map(|i| dynamics.brake(&self.state, i));
            let p = &self.params;
            for (i, force) in forces.iter().enumerate() {
                let limit = p.adhesion_coefficient * self.contact_force[i].max(0.0);
                if !self.sliding[i] && *force > limit * (1.0 + 1e-12) {
                    self.sliding[i] = true;
                    changed = true;
                } else if self.sliding[i]
                    && self.state[3 + i] >= self.state[1]
                    && brake[i] + p.wheel_rotating_mass * accel <= limit
                {
                    self.sliding[i] = false;
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        let p = &self.params;
        for i in 0..2 {
            let slip = self.state[1] - self.state[3 + i];
            if !self.released[i] && slip > p.release_slip {
                self.released[i] = true;
            } else if self.released[i] && slip < p.reapply_slip {
                self.released[i] = false;
            }
        }
    }

    /// Advances from `time` by `step` with the contact forces held: RK4 sub-steps of at most
    /// `max_step`, split at `brake_start` (where the demand steps) and ended at standstill.
    pub fn step(&mut self, time: f64, step: f64) {
        let end = time + step;
        let mut t = time;
        while t < end - 1e-12 * step && !self.stopped {
            let mut h = self.params.max_step.min(end - t);
            let start = self.params.brake_start;
            if t < start && start < t + h && start - t > 1e-12 {
                h = start - t; // the demand steps exactly at brake_start
            }
            let mut dynamics = BrakeDynamics {
                params: &self.params,
                contact_force: self.contact_force,
                sliding: self.sliding,
                released: self.released,
                demand: self.demand(t + 0.5 * h),
            };
            let mut new = self.state;
            self.rk4.step(&mut dynamics, t, &mut new, h);
            if new[1] <= 0.0 {
                // Standstill inside this sub-step: where the cubic Hermite of v through the
                // accelerations at both ends crosses 0; the sub-step is taken again to there.
                let (mut start_rate, mut end_rate) = ([0.0; 5], [0.0; 5]);
                dynamics.derivative(t, &self.state, &mut start_rate);
                dynamics.derivative(t + h, &new, &mut end_rate);
                h *= zero_fraction(self.state[1], start_rate[1], new[1], end_rate[1], h);
                new = self.state;
                self.rk4.step(&mut dynamics, t, &mut new, h);
                new[1] = 0.0;
                new[3] = 0.0;
                new[4] = 0.0;
                self.stopped = true;
            }
            self.state = new;
            t += h;
            if !self.stopped {
                self.update_modes(t);
            }
        }
        if self.stopped {
            self.state[1] = 0.0;
            self.state[3] = 0.0;
            self.state[4] = 0.0;
            self.sliding = [false; 2];
            self.released = [false; 2];
            // The cylinder goes on filling (exactly: the demand is constant); the car stands.
            let demand = self.demand(end);
            let decay = (-(end - t).max(0.0) / self.params.cylinder_time_constant).exp();
            self.state[2] = demand + (self.state[2] - demand) * decay;
            self.acceleration = 0.0;
            self.brake_force = 0.0;
            return;
        }
        let (accel, forces, _) = self.dynamics(self.demand(end)).accelerations(&self.state);
        self.acceleration = accel;
        self.brake_force = forces[0] + forces[1];
    }
}

/// Fraction of a sub-step at which the cubic Hermite of v through (v0, a0) and (v1, a1)
/// crosses zero (bisection).
fn zero_fraction(v0: f64, a0: f64, v1: f64, a1: f64, h: f64) -> f64 {
    let v = |s: f64| {
        let (s2, s3) = (s * s, s * s * s);
        (2.0 * s3 - 3.0 * s2 + 1.0) * v0
            + (s3 - 2.0 * s2 + s) * h * a0
            + (-2.0 * s3 + 3.0 * s2) * v1
            + (s3 - s2) * h * a1
    };
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if v(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}
