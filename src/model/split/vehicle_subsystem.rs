//! The vehicle on its own (Vehicle.fmu): it takes the two contact forces and the motion, and
//! gives the wheel tread displacements and positions.

use crate::model::defects::WheelProfile;
use crate::model::error::ModelError;
use crate::model::guards::{check_dynamic_state, check_speed, check_wheel_input};
use crate::model::motion::Motion;
use crate::model::numerics::{OdeSystem, Rk4};
use crate::model::outputs::{BodyOutputs, VehicleWheelOutputs};
use crate::model::params::{self, Flat, VehicleParams};
use crate::model::signal::InputSignal;
use crate::model::trajectory::Trajectory;
use crate::model::vehicle::{body_outputs, Vehicle, RATES, VEHICLE_STATES, WATCHED_WHEELS, WHEEL};

#[derive(Debug, Clone)]
struct VehicleEquations {
    vehicle: Vehicle,
    contact: [InputSignal; 2],
    /// Forward acceleration over the step (MODEL.md "Longitudinal load transfer").
    acceleration: InputSignal,
    step_start: f64,
}

impl OdeSystem for VehicleEquations {
    #[inline(always)]
    fn derivative(&mut self, time: f64, state: &[f64], rate: &mut [f64]) {
        let tau = time - self.step_start;
        let forces = [self.contact[0].at(tau), self.contact[1].at(tau)];
        let moment = self.vehicle.pitch_moment(self.acceleration.at(tau));
        self.vehicle.derivative(state, forces, moment, rate);
    }
}

/// The vehicle on its own: state, clock, distance travelled and rolled distances.
#[derive(Debug, Clone)]
pub struct VehicleSubsystem {
    equations: VehicleEquations,
    profiles: [WheelProfile; 2],
    initial_position: f64,
    trajectory: Trajectory<Rk4>,
    /// Distance travelled `∫ v dt` (the wheel positions).
    rolled: f64,
    /// Each wheel's rolled distance `s_j = ∫ (v − slip_j) dt` (its defect profile).
    wheel_rolled: [f64; 2],
    /// Speed, acceleration and slip velocities at the current instant (held).
    motion: Motion,
    /// Static wheel loads of the initial equilibrium (under its constant acceleration).
    static_loads: [f64; 2],
}

impl VehicleSubsystem {
    /// The vehicle in static equilibrium under its static wheel loads, with its wheel centres at
    /// `wheel_centres` (m, absolute) moving at `wheel_rates` (m/s), at `speed`, with no load
    /// transfer and rolling wheels.
    pub fn new(
        params: &VehicleParams,
        flats: &[Vec<Flat>; 2],
        speed: f64,
        max_step: f64,
        wheel_centres: [f64; 2],
        wheel_rates: [f64; 2],
    ) -> Result<Self, ModelError> {
        Self::with_motion(
            params,
            flats,
            Motion::rolling(InputSignal::held(speed)),
            max_step,
            wheel_centres,
            wheel_rates,
        )
    }

    /// As `new`, in the static equilibrium under the constant acceleration of `motion`
    /// (MODEL.md "Longitudinal load transfer"), with its speed and slip velocities held.
    pub fn with_motion(
        params: &VehicleParams,
        flats: &[Vec<Flat>; 2],
        motion: Motion,
        max_step: f64,
        wheel_centres: [f64; 2],
        wheel_rates: [f64; 2],
    ) -> Result<Self, ModelError> {
        let motion = motion.held_at(0.0);
        params.validate()?;
        let circumference = params.wheel_circumference();
        for (index, wheel_flats) in flats.iter().enumerate() {
            params::validate_flats(index + 1, wheel_flats, circumference)?;
        }
        params::validate_max_step(max_step)?;
        check_speed(&motion.speed, 0.0)?;
        motion.check(0.0)?;
        if !(wheel_centres
            .iter()
            .chain(&wheel_rates)
            .all(|v| v.is_finite()))
        {
            return Err(ModelError::Input(
                "the initial wheel centres and rates must be finite".into(),
            ));
        }
        let vehicle = Vehicle::new(params);
        let acceleration = motion.acceleration.value;
        let mut state = vehicle.static_state(wheel_centres, acceleration).to_vec();
        for j in 0..2 {
            state[RATES + WHEEL[j]] = wheel_rates[j];
        }
        // The bogie follows its wheels rigidly in a quasi-static start.
        let (lf, lr) = (params.front_wheel_distance, params.rear_wheel_distance);
        let pitch_rate = (wheel_rates[0] - wheel_rates[1]) / (lf + lr);
        state[RATES + crate::model::vehicle::PITCH] = pitch_rate;
        state[RATES + crate::model::vehicle::BOGIE] = wheel_rates[0] - lf * pitch_rate;
        state[RATES + crate::model::vehicle::CAR_BODY] =
            state[RATES + crate::model::vehicle::BOGIE];
        let loads = vehicle.static_wheel_loads(acceleration);
        Ok(VehicleSubsystem {
            equations: VehicleEquations {
                vehicle,
                contact: [InputSignal::held(loads[0]), InputSignal::held(loads[1])],
                acceleration: motion.acceleration,
                step_start: 0.0,
            },
            profiles: [
                WheelProfile::new(&flats[0], params.wheel_radius),
                WheelProfile::new(&flats[1], params.wheel_radius),
            ],
            initial_position: params.initial_position,
            trajectory: Trajectory::new(state, max_step, Rk4::new(VEHICLE_STATES)),
            rolled: 0.0,
            wheel_rolled: [0.0; 2],
            motion,
            static_loads: loads,
        })
    }

    /// Static wheel loads of the initial equilibrium (under its constant acceleration).
    pub fn static_wheel_loads(&self) -> [f64; 2] {
        self.static_loads
    }

    pub fn time(&self) -> f64 {
        self.trajectory.time()
    }

    pub fn state(&self) -> &[f64] {
        self.trajectory.state()
    }

    pub fn rolled(&self) -> f64 {
        self.rolled
    }

    /// Each wheel's rolled distance `s_j` (MODEL.md "Wheel rotation").
    pub fn wheel_rolled(&self) -> [f64; 2] {
        self.wheel_rolled
    }

    /// Advances to `end` under the given contact forces, rolling at `speed` with no load
    /// transfer.
    pub fn advance(
        &mut self,
        end: f64,
        contact: [InputSignal; 2],
        speed: InputSignal,
    ) -> Result<(), ModelError> {
        self.advance_with(end, contact, Motion::rolling(speed))
    }

    /// Advances to `end` under the given contact forces and motion (speed, acceleration and
    /// slip velocities).
    pub fn advance_with(
        &mut self,
        end: f64,
        contact: [InputSignal; 2],
        motion: Motion,
    ) -> Result<(), ModelError> {
        let span = self.trajectory.span_to(end)?;
        check_speed(&motion.speed, span)?;
        motion.check(span)?;
        for (j, force) in contact.iter().enumerate() {
            check_wheel_input(j + 1, "contactForce", force, "N")?;
        }
        self.equations.contact = contact;
        self.equations.acceleration = motion.acceleration;
        self.equations.step_start = self.trajectory.time();
        let result = self
            .trajectory
            .advance(&mut self.equations, end, &WATCHED_WHEELS);
        if let Ok(covered) = result {
            self.rolled += motion.speed.integral(covered);
            for j in 0..2 {
                self.wheel_rolled[j] += motion.rolled(j, covered);
            }
            self.motion = motion.held_at(covered);
        }
        self.equations.acceleration = self.motion.acceleration;
        result.map(|_| ())
    }

    /// Everything that changes during a run: time, distance travelled, rolled distances, speed,
    /// acceleration, slip velocities and the state.
    pub fn dynamic_state(&self) -> Vec<f64> {
        let mut values = vec![
            self.time(),
            self.rolled,
            self.wheel_rolled[0],
            self.wheel_rolled[1],
        ];
        values.extend_from_slice(&self.motion.values());
        values.extend_from_slice(self.trajectory.state());
        values
    }

    /// Restores what `dynamic_state` returned (nothing changes on error).
    pub fn restore_dynamic_state(&mut self, values: &[f64]) -> Result<(), ModelError> {
        let state = check_dynamic_state(
            self.trajectory.path(),
            values,
            8,
            self.trajectory.state().len(),
        )?;
        self.trajectory.set_time(values[0]);
        self.rolled = values[1];
        self.wheel_rolled = [values[2], values[3]];
        self.motion = Motion::held([values[4], values[5], values[6], values[7]]);
        self.equations.acceleration = self.motion.acceleration;
        self.equations.step_start = values[0];
        self.trajectory.state_mut().copy_from_slice(state);
        Ok(())
    }

    /// Wheel positions `x_1 = x_0 + s`, `x_2 = x_1 − (l_f + l_r)`.
    pub fn wheel_positions(&self) -> [f64; 2] {
        let front = self.initial_position + self.rolled;
        [front, front - self.equations.vehicle.params.wheelbase()]
    }

    /// Defect depth at each wheel's contact point `r_j(s_j)`.
    pub fn flat_depths(&self) -> [f64; 2] {
        [
            self.profiles[0].depth(self.wheel_rolled[0]),
            self.profiles[1].depth(self.wheel_rolled[1]),
        ]
    }

    pub fn wheel_displacements(&self) -> [f64; 2] {
        [
            self.trajectory.state()[WHEEL[0]],
            self.trajectory.state()[WHEEL[1]],
        ]
    }

    /// Tread displacement `w_wj − r_j(s)` (absolute, as the wheel centres).
    pub fn tread_displacements(&self) -> [f64; 2] {
        let depth = self.flat_depths();
        [
            self.trajectory.state()[WHEEL[0]] - depth[0],
            self.trajectory.state()[WHEEL[1]] - depth[1],
        ]
    }

    /// Tread velocity `ẇ_wj − (v − slip_j)·dr_j/ds`.
    pub fn tread_velocities(&self) -> [f64; 2] {
        let mut rates = [0.0; 2];
        for j in 0..2 {
            let rolling_speed = self.motion.rolling_speed(j, 0.0);
            rates[j] = self.trajectory.state()[RATES + WHEEL[j]]
                - rolling_speed * self.profiles[j].slope(self.wheel_rolled[j]);
        }
        rates
    }

    /// Primary suspension (bearing) forces.
    pub fn bearing_forces(&self) -> [f64; 2] {
        self.equations
            .vehicle
            .suspension_forces(self.trajectory.state())
            .bearing
    }

    /// Every wheel quantity of the vehicle at the current instant (index 0: front wheel).
    pub fn wheel_outputs(&self) -> [VehicleWheelOutputs; 2] {
        let tread = self.tread_displacements();
        let tread_velocity = self.tread_velocities();
        let positions = self.wheel_positions();
        let displacement = self.wheel_displacements();
        let depth = self.flat_depths();
        let bearing = self.bearing_forces();
        [0, 1].map(|j| VehicleWheelOutputs {
            tread_displacement: tread[j],
            tread_velocity: tread_velocity[j],
            position: positions[j],
            speed: self.motion.speed.value,
            rolled_distance: self.wheel_rolled[j],
            displacement: displacement[j],
            flat_depth: depth[j],
            bearing_force: bearing[j],
        })
    }

    pub fn body(&self) -> BodyOutputs {
        body_outputs(&self.trajectory.state()[..VEHICLE_STATES])
    }

    /// The speed at the current instant.
    pub fn speed(&self) -> f64 {
        self.motion.speed.value
    }
}
