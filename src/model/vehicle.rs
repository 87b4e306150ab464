//! The 5-DOF pitch-plane quarter car (MODEL.md "Vehicle").
//!
//! State layout (10 values): displacements `w_c, w_t, ψ, w_w1, w_w2`, then their rates.
//! Displacements are positive downward; suspension forces positive in compression.

use super::guards::Watched;
use super::outputs::BodyOutputs;
use super::params::{VehicleParams, GRAVITY};

pub const VEHICLE_STATES: usize = 10;
pub const CAR_BODY: usize = 0;
pub const BOGIE: usize = 1;
pub const PITCH: usize = 2;
/// Index of wheel `j` (0 front, 1 rear) in the displacement half of the state.
pub const WHEEL: [usize; 2] = [3, 4];
/// Offset of the rates in the state.
pub const RATES: usize = 5;

/// The values watched for divergence: the two wheel displacements, in a state whose first
/// values are the vehicle's (the monolithic model's and the vehicle subsystem's).
pub(crate) const WATCHED_WHEELS: [Watched; 2] = [
    Watched {
        index: WHEEL[0],
        name: "the front wheel's displacement",
    },
    Watched {
        index: WHEEL[1],
        name: "the rear wheel's displacement",
    },
];

/// Suspension forces of one state (MODEL.md: `F_2`, `F_1`, `F_r`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuspensionForces {
    pub secondary: f64,
    /// Primary suspension (bearing) forces of the front and rear wheel.
    pub bearing: [f64; 2],
}

/// The vehicle's equations of motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    pub params: VehicleParams,
}

impl Vehicle {
    pub fn new(params: &VehicleParams) -> Self {
        Vehicle {
            params: params.clone(),
        }
    }

    /// `F_2`, `F_1`, `F_r` of MODEL.md "Vehicle".
    #[inline(always)]
    pub fn suspension_forces(&self, state: &[f64]) -> SuspensionForces {
        let p = &self.params;
        let (w, v) = state.split_at(RATES);
        let (lf, lr) = (p.front_wheel_distance, p.rear_wheel_distance);
        let secondary = p.secondary_stiffness * (w[CAR_BODY] - w[BOGIE])
            + p.secondary_damping * (v[CAR_BODY] - v[BOGIE]);
        let front = p.primary_stiffness * (w[BOGIE] + lf * w[PITCH] - w[WHEEL[0]])
            + p.primary_damping * (v[BOGIE] + lf * v[PITCH] - v[WHEEL[0]]);
        let rear = p.primary_stiffness * (w[BOGIE] - lr * w[PITCH] - w[WHEEL[1]])
            + p.primary_damping * (v[BOGIE] - lr * v[PITCH] - v[WHEEL[1]]);
        SuspensionForces {
            secondary,
            bearing: [front, rear],
        }
    }

    /// Pitch moment on the bogie from a forward acceleration `acceleration` (m/s², negative
    /// when braking): `M_a = −a (M_c h_p + M_t h_t)` (MODEL.md "Longitudinal load transfer").
    /// The car body's inertia acts at the pivot, the bogie's at its centre; both heights are
    /// measured above the axles, where the wheelsets pull. With both heights 0 it is 0.
    #[inline(always)]
    pub fn pitch_moment(&self, acceleration: f64) -> f64 {
        let p = &self.params;
        -acceleration * (p.car_body_mass * p.pivot_height + p.bogie_mass * p.bogie_centre_height)
    }

    /// Time derivative of the vehicle state under the contact forces `contact` and the pitch
    /// moment `pitch_moment` of the load transfer (MODEL.md "Vehicle", the five equations of
    /// motion, with `M_a` added to the bogie's pitch equation).
    #[inline(always)]
    pub fn derivative(
        &self,
        state: &[f64],
        contact: [f64; 2],
        pitch_moment: f64,
        rate: &mut [f64],
    ) {
        let p = &self.params;
        let f = self.suspension_forces(state);
        rate[..RATES].copy_from_slice(&state[RATES..VEHICLE_STATES]);
        let a = &mut rate[RATES..VEHICLE_STATES];
        a[CAR_BODY] = GRAVITY - f.secondary / p.car_body_mass;
        a[BOGIE] = GRAVITY + (f.secondary - f.bearing[0] - f.bearing[1]) / p.bogie_mass;
        // `x + 0.0 == x` for every non-zero `x`: with no load transfer the result is the
        // paper's equation bit for bit.
        a[PITCH] = (-p.front_wheel_distance * f.bearing[0]
            + p.rear_wheel_distance * f.bearing[1]
            + pitch_moment)
            / p.bogie_pitch_inertia;
        a[WHEEL[0]] = GRAVITY + (f.bearing[0] - contact[0]) / p.wheel_mass;
        a[WHEEL[1]] = GRAVITY + (f.bearing[1] - contact[1]) / p.wheel_mass;
    }

    /// Static suspension forces under a constant forward acceleration `acceleration` (m/s²):
    /// the bogie on two supports is statically determinate, so `F_2 = M_c g`,
    /// `F_1 + F_r = (M_c + M_t) g` and `l_f F_1 − l_r F_r = M_a` (the pitch equation at rest,
    /// MODEL.md "Longitudinal load transfer"): braking (`a < 0`, `M_a > 0`) loads the front wheel
    /// by `M_a/(l_f + l_r)` and unloads the rear one by as much.
    pub fn static_forces(&self, acceleration: f64) -> SuspensionForces {
        let p = &self.params;
        let secondary = p.car_body_mass * GRAVITY;
        let above_primary = (p.car_body_mass + p.bogie_mass) * GRAVITY;
        let wheelbase = p.wheelbase();
        let transfer = self.pitch_moment(acceleration) / wheelbase;
        SuspensionForces {
            secondary,
            bearing: [
                above_primary * p.rear_wheel_distance / wheelbase + transfer,
                above_primary * p.front_wheel_distance / wheelbase - transfer,
            ],
        }
    }

    /// Static wheel loads `P_j = M_w g + F_j` under a constant forward acceleration (MODEL.md:
    /// `W = ((M_c + M_t)/2 + M_w) g` for `l_f = l_r` and no load transfer).
    pub fn static_wheel_loads(&self, acceleration: f64) -> [f64; 2] {
        let f = self.static_forces(acceleration);
        let wheel_weight = self.params.wheel_mass * GRAVITY;
        [wheel_weight + f.bearing[0], wheel_weight + f.bearing[1]]
    }

    /// Static displacements of the vehicle whose wheel centres sit at `wheel_centres`
    /// (rates zero) under a constant forward acceleration: the suspension deflections follow
    /// from the static forces.
    pub fn static_state(
        &self,
        wheel_centres: [f64; 2],
        acceleration: f64,
    ) -> [f64; VEHICLE_STATES] {
        let p = &self.params;
        let f = self.static_forces(acceleration);
        // w_t + l_f ψ = w_w1 + F_1/K_s1 and w_t − l_r ψ = w_w2 + F_r/K_s1.
        let front_top = wheel_centres[0] + f.bearing[0] / p.primary_stiffness;
        let rear_top = wheel_centres[1] + f.bearing[1] / p.primary_stiffness;
        let pitch = (front_top - rear_top) / p.wheelbase();
        let bogie = front_top - p.front_wheel_distance * pitch;
        let car_body = bogie + f.secondary / p.secondary_stiffness;
        let mut state = [0.0; VEHICLE_STATES];
        state[CAR_BODY] = car_body;
        state[BOGIE] = bogie;
        state[PITCH] = pitch;
        state[WHEEL[0]] = wheel_centres[0];
        state[WHEEL[1]] = wheel_centres[1];
        state
    }
}

/// The car body and bogie quantities of a vehicle state.
pub(crate) fn body_outputs(vehicle_state: &[f64]) -> BodyOutputs {
    BodyOutputs {
        car_body_displacement: vehicle_state[CAR_BODY],
        bogie_displacement: vehicle_state[BOGIE],
        bogie_pitch: vehicle_state[PITCH],
    }
}
