//! The vehicle on its own (Vehicle.fmu, and the vehicle side of a wagon's or a consist's split
//! pair): it takes every wheel's contact force and the motion, and gives the wheel tread
//! displacements and positions.

use std::borrow::Cow;

use crate::model::consist::ConsistVehicle;
use crate::model::defects::{consist_wheel_profiles, WheelProfile};
use crate::model::error::ModelError;
use crate::model::guards::{check_dynamic_state, check_speed, check_wheel_input, Watched};
use crate::model::motion::{ConsistMotion, Motion};
use crate::model::numerics::{OdeSystem, Rk4};
use crate::model::outputs::{BodyOutputs, VehicleConsistOutputs, VehicleWheelOutputs};
use crate::model::params::{self, Consist, Flat, VehicleParams};
use crate::model::signal::InputSignal;
use crate::model::trajectory::Trajectory;

#[derive(Debug, Clone)]
struct VehicleEquations {
    vehicle: ConsistVehicle,
    contact: Vec<InputSignal>,
    /// Forward acceleration over the step (MODEL.md "Longitudinal load transfer").
    acceleration: InputSignal,
    step_start: f64,
    /// Work space: the contact forces at a stage.
    forces: Vec<f64>,
}

impl OdeSystem for VehicleEquations {
    #[inline(always)]
    fn derivative(&mut self, time: f64, state: &[f64], rate: &mut [f64]) {
        let tau = time - self.step_start;
        for (force, signal) in self.forces.iter_mut().zip(&self.contact) {
            *force = signal.at(tau);
        }
        let acceleration = self.acceleration.at(tau);
        self.vehicle
            .derivative(state, &self.forces, acceleration, rate);
    }
}

/// The vehicle on its own: state, clock, distance travelled and rolled distances.
#[derive(Debug, Clone)]
pub struct VehicleSubsystem {
    equations: VehicleEquations,
    profiles: Vec<WheelProfile>,
    initial_position: f64,
    /// Each wheel's distance behind the front wheel.
    offsets: Vec<f64>,
    trajectory: Trajectory<Rk4>,
    /// Distance travelled `∫ v dt` (the wheel positions).
    rolled: f64,
    /// Each wheel's rolled distance `s_j = ∫ (v − slip_j) dt` (its defect profile).
    wheel_rolled: Vec<f64>,
    /// Speed, acceleration and slip velocities at the current instant (held).
    motion: ConsistMotion,
    /// Static wheel loads of the initial equilibrium (under its constant acceleration).
    static_loads: Vec<f64>,
    watched: Vec<Watched<Cow<'static, str>>>,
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
        params.validate()?;
        let circumference = params.wheel_circumference();
        for (index, wheel_flats) in flats.iter().enumerate() {
            params::validate_flats(index + 1, wheel_flats, circumference)?;
        }
        Self::build(
            &Consist::quarter_car(params, flats),
            params.initial_position,
            &ConsistMotion::from(motion),
            max_step,
            &wheel_centres,
            &wheel_rates,
        )
    }

    /// A vehicle made of cars (MODEL.md "Wagons and trains") in static equilibrium under its
    /// static wheel loads and the constant acceleration of `motion` (its speed and every
    /// wheel's slip velocity held), its front wheel at `initial_position`, its wheel centres at
    /// `wheel_centres` (m, absolute, every wheel) moving at `wheel_rates` (m/s): every bogie
    /// follows its wheels rigidly, every body its bogies.
    pub fn with_consist(
        consist: &Consist,
        initial_position: f64,
        motion: &ConsistMotion,
        max_step: f64,
        wheel_centres: &[f64],
        wheel_rates: &[f64],
    ) -> Result<Self, ModelError> {
        consist.validate()?;
        params::validate_finite("vehicle.initialPosition", initial_position)?;
        Self::build(
            consist,
            initial_position,
            motion,
            max_step,
            wheel_centres,
            wheel_rates,
        )
    }

    fn build(
        consist: &Consist,
        initial_position: f64,
        motion: &ConsistMotion,
        max_step: f64,
        wheel_centres: &[f64],
        wheel_rates: &[f64],
    ) -> Result<Self, ModelError> {
        let motion = motion.held_at(0.0);
        let wheels = consist.wheel_count();
        params::validate_max_step(max_step)?;
        check_speed(&motion.speed, 0.0)?;
        motion.check(0.0, wheels)?;
        if wheel_centres.len() != wheels || wheel_rates.len() != wheels {
            return Err(ModelError::Input(format!(
                "the vehicle has {wheels} wheels: give as many initial wheel centres and rates, \
                 got {} and {}",
                wheel_centres.len(),
                wheel_rates.len()
            )));
        }
        if !(wheel_centres
            .iter()
            .chain(wheel_rates)
            .all(|v| v.is_finite()))
        {
            return Err(ModelError::Input(
                "the initial wheel centres and rates must be finite".into(),
            ));
        }
        let vehicle = ConsistVehicle::new(consist);
        let acceleration = motion.acceleration.value;
        let mut state = vehicle.static_state(wheel_centres, acceleration);
        vehicle.set_rigid_rates(&mut state, wheel_rates);
        let loads = vehicle.static_wheel_loads(acceleration);
        let profiles = consist_wheel_profiles(consist)?;
        let watched = vehicle.watched();
        let len = vehicle.state_len();
        Ok(VehicleSubsystem {
            equations: VehicleEquations {
                vehicle,
                contact: loads.iter().map(|&load| InputSignal::held(load)).collect(),
                acceleration: motion.acceleration,
                step_start: 0.0,
                forces: vec![0.0; wheels],
            },
            profiles,
            initial_position,
            offsets: consist.wheel_offsets(),
            trajectory: Trajectory::new(state, max_step, Rk4::new(len)),
            rolled: 0.0,
            wheel_rolled: vec![0.0; wheels],
            motion,
            static_loads: loads,
            watched,
        })
    }

    /// Number of wheels.
    pub fn wheel_count(&self) -> usize {
        self.offsets.len()
    }

    /// The vehicle's equations and state layout.
    pub fn vehicle(&self) -> &ConsistVehicle {
        &self.equations.vehicle
    }

    /// Static wheel loads of the initial equilibrium (under its constant acceleration) of the
    /// first two wheels (the quarter car's; `consist_static_loads` gives every wheel's).
    pub fn static_wheel_loads(&self) -> [f64; 2] {
        first_two(&self.static_loads)
    }

    /// Every wheel's static load of the initial equilibrium, front to rear.
    pub fn consist_static_loads(&self) -> &[f64] {
        &self.static_loads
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

    /// The first two wheels' rolled distances `s_j` (MODEL.md "Wheel rotation").
    pub fn wheel_rolled(&self) -> [f64; 2] {
        first_two(&self.wheel_rolled)
    }

    /// Every wheel's rolled distance `s_j`, front to rear.
    pub fn consist_wheel_rolled(&self) -> &[f64] {
        &self.wheel_rolled
    }

    /// Advances to `end` under the given contact forces (one per wheel), rolling at `speed`
    /// with no load transfer.
    pub fn advance(
        &mut self,
        end: f64,
        contact: impl AsRef<[InputSignal]>,
        speed: InputSignal,
    ) -> Result<(), ModelError> {
        let motion = ConsistMotion::rolling(speed, self.wheel_count());
        self.advance_consist(end, contact, &motion)
    }

    /// Advances to `end` under the given contact forces (one per wheel) and motion (speed,
    /// acceleration and two slip velocities): `advance_consist` for two wheels; more wheels
    /// take only a rolling `Motion` this way (both slips 0: every wheel rolls).
    pub fn advance_with(
        &mut self,
        end: f64,
        contact: impl AsRef<[InputSignal]>,
        motion: Motion,
    ) -> Result<(), ModelError> {
        let wheels = self.wheel_count();
        let Some(motion) = ConsistMotion::from_motion(&motion, wheels) else {
            return Err(ModelError::Input(format!(
                "this vehicle has {wheels} wheels: give a slip velocity for each \
                 (advance_consist)"
            )));
        };
        self.advance_consist(end, contact, &motion)
    }

    /// Advances to `end` under the given contact forces (one per wheel, front to rear) and
    /// motion (speed, acceleration and every wheel's slip velocity).
    pub fn advance_consist(
        &mut self,
        end: f64,
        contact: impl AsRef<[InputSignal]>,
        motion: &ConsistMotion,
    ) -> Result<(), ModelError> {
        let contact = contact.as_ref();
        let wheels = self.wheel_count();
        let span = self.trajectory.span_to(end)?;
        check_speed(&motion.speed, span)?;
        motion.check(span, wheels)?;
        if contact.len() != wheels {
            return Err(ModelError::Input(format!(
                "one contact force per wheel: the vehicle has {wheels} wheels, got {}",
                contact.len()
            )));
        }
        for (j, force) in contact.iter().enumerate() {
            check_wheel_input(j + 1, "contactForce", force, "N")?;
        }
        self.equations.contact.copy_from_slice(contact);
        self.equations.acceleration = motion.acceleration;
        self.equations.step_start = self.trajectory.time();
        let result = self
            .trajectory
            .advance(&mut self.equations, end, &self.watched);
        if let Ok(covered) = result {
            self.rolled += motion.speed.integral(covered);
            for j in 0..wheels {
                self.wheel_rolled[j] += motion.rolled(j, covered);
            }
            self.motion = motion.held_at(covered);
        }
        self.equations.acceleration = self.motion.acceleration;
        result.map(|_| ())
    }

    /// Everything that changes during a run: time, distance travelled, every wheel's rolled
    /// distance, speed, acceleration, every wheel's slip velocity and the state. For `n`
    /// wheels its header holds `2n + 4` values (8 for the quarter car).
    pub fn dynamic_state(&self) -> Vec<f64> {
        let mut values = vec![self.time(), self.rolled];
        values.extend_from_slice(&self.wheel_rolled);
        values.extend_from_slice(&self.motion.values());
        values.extend_from_slice(self.trajectory.state());
        values
    }

    /// Restores what `dynamic_state` returned (nothing changes on error).
    pub fn restore_dynamic_state(&mut self, values: &[f64]) -> Result<(), ModelError> {
        let n = self.wheel_count();
        let state = check_dynamic_state(
            self.trajectory.path(),
            values,
            2 * n + 4,
            self.trajectory.state().len(),
        )?;
        self.trajectory.set_time(values[0]);
        self.rolled = values[1];
        self.wheel_rolled.copy_from_slice(&values[2..2 + n]);
        let motion = &values[2 + n..4 + 2 * n];
        self.motion = ConsistMotion::held(motion[0], motion[1], &motion[2..]);
        self.equations.acceleration = self.motion.acceleration;
        self.equations.step_start = values[0];
        self.trajectory.state_mut().copy_from_slice(state);
        Ok(())
    }

    /// Every wheel's position, `x_j = x_0 + s − d_j` (`d_j` its distance behind the front
    /// wheel), front to rear.
    pub fn consist_wheel_positions(&self) -> Vec<f64> {
        let front = self.initial_position + self.rolled;
        self.offsets.iter().map(|d| front - d).collect()
    }

    /// Wheel positions `x_1 = x_0 + s`, `x_2 = x_1 − (l_f + l_r)` (the first two wheels).
    pub fn wheel_positions(&self) -> [f64; 2] {
        first_two(&self.consist_wheel_positions())
    }

    /// Every wheel's defect depth at its contact point `r_j(s_j)`.
    pub fn consist_flat_depths(&self) -> Vec<f64> {
        self.profiles
            .iter()
            .zip(&self.wheel_rolled)
            .map(|(profile, &rolled)| profile.depth(rolled))
            .collect()
    }

    /// Defect depth at each wheel's contact point `r_j(s_j)` (the first two wheels).
    pub fn flat_depths(&self) -> [f64; 2] {
        first_two(&self.consist_flat_depths())
    }

    /// Every wheel centre's displacement `w_wj`.
    pub fn consist_wheel_displacements(&self) -> Vec<f64> {
        let state = self.trajectory.state();
        (0..self.wheel_count())
            .map(|j| state[self.equations.vehicle.wheel_index(j)])
            .collect()
    }

    pub fn wheel_displacements(&self) -> [f64; 2] {
        first_two(&self.consist_wheel_displacements())
    }

    /// Every wheel's tread displacement `w_wj − r_j(s_j)` (absolute, as the wheel centres).
    pub fn consist_tread_displacements(&self) -> Vec<f64> {
        self.consist_wheel_displacements()
            .iter()
            .zip(self.consist_flat_depths())
            .map(|(w, depth)| w - depth)
            .collect()
    }

    /// Tread displacement `w_wj − r_j(s)` (absolute, as the wheel centres; the first two
    /// wheels).
    pub fn tread_displacements(&self) -> [f64; 2] {
        first_two(&self.consist_tread_displacements())
    }

    /// Every wheel's tread velocity `ẇ_wj − (v − slip_j)·dr_j/ds`.
    pub fn consist_tread_velocities(&self) -> Vec<f64> {
        let state = self.trajectory.state();
        (0..self.wheel_count())
            .map(|j| {
                let rolling_speed = self.motion.rolling_speed(j, 0.0);
                state[self.equations.vehicle.wheel_rate_index(j)]
                    - rolling_speed * self.profiles[j].slope(self.wheel_rolled[j])
            })
            .collect()
    }

    /// Tread velocity `ẇ_wj − (v − slip_j)·dr_j/ds` (the first two wheels).
    pub fn tread_velocities(&self) -> [f64; 2] {
        first_two(&self.consist_tread_velocities())
    }

    /// Every wheel's primary suspension (bearing) force.
    pub fn consist_bearing_forces(&self) -> Vec<f64> {
        let mut bearing = vec![0.0; self.wheel_count()];
        self.equations
            .vehicle
            .bearing_forces(self.trajectory.state(), &mut bearing);
        bearing
    }

    /// Primary suspension (bearing) forces (the first two wheels).
    pub fn bearing_forces(&self) -> [f64; 2] {
        first_two(&self.consist_bearing_forces())
    }

    /// Every wheel quantity of the vehicle at the current instant, front to rear.
    pub fn consist_wheel_outputs(&self) -> Vec<VehicleWheelOutputs> {
        let tread = self.consist_tread_displacements();
        let tread_velocity = self.consist_tread_velocities();
        let positions = self.consist_wheel_positions();
        let displacement = self.consist_wheel_displacements();
        let depth = self.consist_flat_depths();
        let bearing = self.consist_bearing_forces();
        (0..self.wheel_count())
            .map(|j| VehicleWheelOutputs {
                tread_displacement: tread[j],
                tread_velocity: tread_velocity[j],
                position: positions[j],
                speed: self.motion.speed.value,
                rolled_distance: self.wheel_rolled[j],
                displacement: displacement[j],
                flat_depth: depth[j],
                bearing_force: bearing[j],
            })
            .collect()
    }

    /// Every wheel quantity of the vehicle at the current instant (index 0: front wheel; the
    /// first two wheels).
    pub fn wheel_outputs(&self) -> [VehicleWheelOutputs; 2] {
        let wheels = self.consist_wheel_outputs();
        [0, 1].map(|j| wheels.get(j).copied().unwrap_or_default())
    }

    /// Every wheel, car body and bogie quantity, front to rear.
    pub fn consist_outputs(&self) -> VehicleConsistOutputs {
        let (cars, bogies) = self.equations.vehicle.body_outputs(self.trajectory.state());
        VehicleConsistOutputs {
            wheels: self.consist_wheel_outputs(),
            cars,
            bogies,
        }
    }

    /// The first car's body and leading bogie (the quarter car's whole body).
    pub fn body(&self) -> BodyOutputs {
        self.equations.vehicle.leading_body(self.trajectory.state())
    }

    /// The speed at the current instant.
    pub fn speed(&self) -> f64 {
        self.motion.speed.value
    }
}

/// The first two values (a vehicle has at least two wheels).
fn first_two(values: &[f64]) -> [f64; 2] {
    [
        values.first().copied().unwrap_or(0.0),
        values.get(1).copied().unwrap_or(0.0),
    ]
}
