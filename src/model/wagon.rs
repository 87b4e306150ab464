//! The 10-DOF wagon (MODEL.md "Wagons and trains"): a car body with bounce `w_c` and pitch `β`
//! on two of the paper's bogies (bogie 1 leading, its centre `l_c` ahead of the body centre;
//! bogie 2 `l_c` behind), each with its bounce `w_t,i`, pitch `ψ_i` and two wheels.
//!
//! State layout (20 values): displacements `w_c, β, w_t,1, ψ_1, w_t,2, ψ_2, w_w1 … w_w4`, then
//! their rates. Displacements are positive downward, `β, ψ_i > 0` lower the front; suspension
//! forces are positive in compression.

use super::params::{VehicleParams, WagonBody, GRAVITY};

pub const WAGON_STATES: usize = 20;
/// Offset of the rates in the state.
pub const WAGON_RATES: usize = 10;
pub const CAR_BODY: usize = 0;
pub const CAR_BODY_PITCH: usize = 1;
/// Bounce of bogie `i` (0 leading, 1 trailing).
pub const BOGIE: [usize; 2] = [2, 4];
/// Pitch of bogie `i`.
pub const PITCH: [usize; 2] = [3, 5];
/// Wheel `j` of the wagon (0–3, front to rear; bogie `i` carries wheels `2i` and `2i + 1`).
pub const WHEEL: [usize; 4] = [6, 7, 8, 9];

/// `s_i`: bogie 1 sits `l_c` ahead of the body centre, bogie 2 `l_c` behind.
const SIDE: [f64; 2] = [1.0, -1.0];

/// Suspension forces of one wagon state (MODEL.md: `F_2,i`, and `F_1,i`, `F_r,i` per bogie).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WagonForces {
    /// Secondary suspension of bogie 1 and bogie 2.
    pub secondary: [f64; 2],
    /// Primary suspension (bearing) forces of the four wheels, front to rear.
    pub bearing: [f64; 4],
}

/// The wagon's equations of motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Wagon {
    /// The bogies', wheels' and suspension's parameters and the body's mass `M_c` (the whole
    /// body's share on the rail).
    pub params: VehicleParams,
    pub body: WagonBody,
}

impl Wagon {
    pub fn new(params: &VehicleParams, body: &WagonBody) -> Self {
        Wagon {
            params: params.clone(),
            body: body.clone(),
        }
    }

    /// `F_2,i`, `F_1,i`, `F_r,i` of MODEL.md "Wagons and trains".
    #[inline(always)]
    pub fn suspension_forces(&self, state: &[f64]) -> WagonForces {
        let p = &self.params;
        let (w, v) = state.split_at(WAGON_RATES);
        let (lf, lr) = (p.front_wheel_distance, p.rear_wheel_distance);
        let lc = self.body.half_bogie_distance();
        let mut secondary = [0.0; 2];
        let mut bearing = [0.0; 4];
        for i in 0..2 {
            let arm = SIDE[i] * lc;
            let (bogie, pitch) = (BOGIE[i], PITCH[i]);
            secondary[i] = p.secondary_stiffness
                * (w[CAR_BODY] + arm * w[CAR_BODY_PITCH] - w[bogie])
                + p.secondary_damping * (v[CAR_BODY] + arm * v[CAR_BODY_PITCH] - v[bogie]);
            let (front, rear) = (WHEEL[2 * i], WHEEL[2 * i + 1]);
            bearing[2 * i] = p.primary_stiffness * (w[bogie] + lf * w[pitch] - w[front])
                + p.primary_damping * (v[bogie] + lf * v[pitch] - v[front]);
            bearing[2 * i + 1] = p.primary_stiffness * (w[bogie] - lr * w[pitch] - w[rear])
                + p.primary_damping * (v[bogie] - lr * v[pitch] - v[rear]);
        }
        WagonForces { secondary, bearing }
    }

    /// Pitch moment on the body from a forward acceleration `a` (m/s²): its inertia acts at
    /// its centre of mass, `h_c` above the axles, and reaches the bogies at the pivots (`h_p`):
    /// `M_β = −a M_c (h_c − h_p)`.
    #[inline(always)]
    pub fn body_moment(&self, acceleration: f64) -> f64 {
        let p = &self.params;
        -acceleration * p.car_body_mass * (self.body.centre_of_mass_height - p.pivot_height)
    }

    /// Pitch moment on each bogie: `M_a,i = −a (M_c h_p / 2 + M_t h_t)` (the quarter car's
    /// `M_a` with its half body).
    #[inline(always)]
    pub fn bogie_moment(&self, acceleration: f64) -> f64 {
        let p = &self.params;
        -acceleration
            * (0.5 * p.car_body_mass * p.pivot_height + p.bogie_mass * p.bogie_centre_height)
    }

    /// Time derivative of the wagon state under the contact forces `contact` (its four wheels,
    /// front to rear) and a forward acceleration `acceleration` (MODEL.md "Wagons and trains").
    #[inline(always)]
    pub fn derivative(&self, state: &[f64], contact: &[f64], acceleration: f64, rate: &mut [f64]) {
        let p = &self.params;
        let f = self.suspension_forces(state);
        let lc = self.body.half_bogie_distance();
        let bogie_moment = self.bogie_moment(acceleration);
        rate[..WAGON_RATES].copy_from_slice(&state[WAGON_RATES..WAGON_STATES]);
        let a = &mut rate[WAGON_RATES..WAGON_STATES];
        a[CAR_BODY] = GRAVITY - (f.secondary[0] + f.secondary[1]) / p.car_body_mass;
        a[CAR_BODY_PITCH] =
            (-lc * f.secondary[0] + lc * f.secondary[1] + self.body_moment(acceleration))
                / self.body.car_body_pitch_inertia;
        for i in 0..2 {
            let (front, rear) = (f.bearing[2 * i], f.bearing[2 * i + 1]);
            a[BOGIE[i]] = GRAVITY + (f.secondary[i] - front - rear) / p.bogie_mass;
            a[PITCH[i]] =
                (-p.front_wheel_distance * front + p.rear_wheel_distance * rear + bogie_moment)
                    / p.bogie_pitch_inertia;
        }
        for (j, &wheel) in WHEEL.iter().enumerate() {
            a[wheel] = GRAVITY + (f.bearing[j] - contact[j]) / p.wheel_mass;
        }
    }

    /// Static suspension forces under a constant forward acceleration (m/s²): the body on two
    /// bogies and each bogie on two wheels are statically determinate. `F_2,1 + F_2,2 = M_c g`,
    /// `l_c (F_2,1 − F_2,2) = M_β`; per bogie `F_1 + F_r = M_t g + F_2,i`,
    /// `l_f F_1 − l_r F_r = M_a,i` (the pitch equations at rest).
    pub fn static_forces(&self, acceleration: f64) -> WagonForces {
        let p = &self.params;
        let lc = self.body.half_bogie_distance();
        let body_transfer = self.body_moment(acceleration) / (2.0 * lc);
        let half_body = 0.5 * p.car_body_mass * GRAVITY;
        let secondary = [half_body + body_transfer, half_body - body_transfer];
        let wheelbase = p.wheelbase();
        let transfer = self.bogie_moment(acceleration) / wheelbase;
        let mut bearing = [0.0; 4];
        for i in 0..2 {
            let above_primary = p.bogie_mass * GRAVITY + secondary[i];
            bearing[2 * i] = above_primary * p.rear_wheel_distance / wheelbase + transfer;
            bearing[2 * i + 1] = above_primary * p.front_wheel_distance / wheelbase - transfer;
        }
        WagonForces { secondary, bearing }
    }

    /// Static wheel loads `P_j = M_w g + F_j` of the four wheels under a constant forward
    /// acceleration (`((M_c/2 + M_t)/2 + M_w) g` each for `l_f = l_r` and no load transfer).
    pub fn static_wheel_loads(&self, acceleration: f64) -> [f64; 4] {
        let f = self.static_forces(acceleration);
        let wheel_weight = self.params.wheel_mass * GRAVITY;
        f.bearing.map(|bearing| wheel_weight + bearing)
    }

    /// Static displacements of the wagon whose wheel centres sit at `wheel_centres` (four,
    /// front to rear; rates zero) under a constant forward acceleration.
    pub fn static_state(&self, wheel_centres: &[f64], acceleration: f64) -> [f64; WAGON_STATES] {
        let p = &self.params;
        let f = self.static_forces(acceleration);
        let mut state = [0.0; WAGON_STATES];
        let mut pivots = [0.0; 2];
        for i in 0..2 {
            let front_top = wheel_centres[2 * i] + f.bearing[2 * i] / p.primary_stiffness;
            let rear_top = wheel_centres[2 * i + 1] + f.bearing[2 * i + 1] / p.primary_stiffness;
            let pitch = (front_top - rear_top) / p.wheelbase();
            let bogie = front_top - p.front_wheel_distance * pitch;
            state[BOGIE[i]] = bogie;
            state[PITCH[i]] = pitch;
            // w_c + s_i l_c β = w_t,i + F_2,i/K_s2.
            pivots[i] = bogie + f.secondary[i] / p.secondary_stiffness;
        }
        state[CAR_BODY_PITCH] = (pivots[0] - pivots[1]) / self.body.bogie_centre_distance;
        state[CAR_BODY] = 0.5 * (pivots[0] + pivots[1]);
        for (j, &wheel) in WHEEL.iter().enumerate() {
            state[wheel] = wheel_centres[j];
        }
        state
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn braked() -> Wagon {
        let params = VehicleParams {
            car_body_mass: 38_800.0,
            pivot_height: 0.28,
            bogie_centre_height: 0.03,
            ..VehicleParams::default()
        };
        let body = WagonBody {
            centre_of_mass_height: 1.8,
            ..WagonBody::default()
        };
        Wagon::new(&params, &body)
    }

    /// The static state is an equilibrium of the equations: every acceleration zero under the
    /// static wheel loads, with and without a load transfer.
    #[test]
    fn the_static_state_is_an_equilibrium() {
        let wagon = braked();
        for acceleration in [0.0, -1.0, 0.7] {
            let centres = [1.2e-3, 1.3e-3, 1.1e-3, 1.25e-3];
            let state = wagon.static_state(&centres, acceleration);
            let loads = wagon.static_wheel_loads(acceleration);
            let mut rate = [0.0; WAGON_STATES];
            wagon.derivative(&state, &loads, acceleration, &mut rate);
            for (i, r) in rate.iter().enumerate() {
                assert!(r.abs() < 1e-9, "a = {acceleration}: rate {i} is {r}");
            }
        }
    }

    /// Braking moves load forward: the body's moment between the bogies, each bogie's between
    /// its wheels, and the total stays the weight.
    #[test]
    fn braking_loads_the_front() {
        let wagon = braked();
        let rest = wagon.static_wheel_loads(0.0);
        let loads = wagon.static_wheel_loads(-1.0);
        let weight = (38_800.0 + 2.0 * 500.0 + 4.0 * 500.0) * GRAVITY;
        assert!((loads.iter().sum::<f64>() - weight).abs() < 1e-6);
        assert!((rest.iter().sum::<f64>() - weight).abs() < 1e-6);
        assert!(loads[0] + loads[1] > loads[2] + loads[3]);
        assert!(loads[0] > loads[1] && loads[2] > loads[3]);
    }
}
