//! The monolithic model: vehicle, track and contact in one right-hand side (the reference),
//! for the paper's quarter car and for any vehicle made of cars (MODEL.md "Wagons and trains").
//!
//! State layout: the vehicle states (`consist::ConsistVehicle`; the quarter car's 10 values),
//! then the track state. The distance travelled and each wheel's rolled distance `s_j` are not
//! integrated: within a call of `advance` they are the exact integrals of the speed and slip
//! polynomials (MODEL.md "Wheel rotation"), so every RK4 stage at the same instant sees
//! bit-identical wheel positions (and reuses the mode shapes computed there).

use std::borrow::Cow;

use super::consist::ConsistVehicle;
use super::contact::{hertz_compression, hertz_force, WheelRailContacts};
use super::defects::{consist_wheel_profiles, WheelProfile};
use super::error::ModelError;
use super::guards::{all_finite, check_dynamic_state, check_speed, Watched};
use super::initial::moving_start;
use super::motion::{ConsistMotion, Motion};
use super::numerics::exponential::ContactForcing;
use super::numerics::{OdeSystem, TrackScheme};
use super::outputs::{ConsistOutputs, Outputs, WheelOutputs};
use super::params::{ConsistParameters, Parameters};
use super::rail_top::RailTop;
use super::signal::InputSignal;
use super::track::Track;
use super::trajectory::Trajectory;
use super::window::{Advanced, TrackWindow};

pub use super::guards::{ABSURD_DISPLACEMENT, MAX_STEPS_PER_CALL};

mod probes;

/// The coupled right-hand side.
#[derive(Debug, Clone)]
struct CoupledSystem {
    vehicle: ConsistVehicle,
    /// Where the track state starts (after the vehicle's).
    track_start: usize,
    track: Track,
    contacts: WheelRailContacts,
    profiles: Vec<WheelProfile>,
    /// The rail-top profile `η` on the line (MODEL.md "Real track").
    rail_top: RailTop,
    /// The longest step: how far ahead of the wheels `rail_top` is prepared.
    max_step: f64,
    /// The sleepers the track state holds (MODEL.md "Running any distance").
    window: TrackWindow,
    initial_position: f64,
    /// Each wheel's distance behind the front wheel (the quarter car: 0 and its wheelbase).
    offsets: Vec<f64>,
    /// Speed, acceleration and slip velocities over the current call of `advance`, its start
    /// time, the distance travelled and each wheel's rolled distance `s_j` then.
    motion: ConsistMotion,
    step_start: f64,
    rolled_start: f64,
    wheel_rolled_start: Vec<f64>,
    /// Work space of the right-hand side: wheel positions (window coordinates), treads and
    /// contact forces.
    positions: Vec<f64>,
    tread: Vec<f64>,
    forces: Vec<f64>,
}

impl CoupledSystem {
    /// Distance travelled `∫ v dt` (MODEL.md "Wheel–rail contact": `x_1 = x_0 + ∫ v dt`).
    fn rolled_at(&self, time: f64) -> f64 {
        self.rolled_start + self.motion.speed.integral(time - self.step_start)
    }

    /// Wheel `j`'s rolled distance `s_j(t) = s_j(t₀) + ∫ (v − slip_j) dt` (MODEL.md "Wheel
    /// rotation"): the argument of its defect profile.
    #[inline(always)]
    fn wheel_rolled_at(&self, wheel: usize, time: f64) -> f64 {
        self.wheel_rolled_start[wheel] + self.motion.rolled(wheel, time - self.step_start)
    }

    /// Wheel `j`'s position on the line after the front wheel rolled `rolled`.
    #[inline(always)]
    fn position(&self, rolled: f64, wheel: usize) -> f64 {
        let front = self.initial_position + rolled;
        front - self.offsets[wheel]
    }

    /// Wheel positions on the line.
    fn positions(&self, rolled: f64) -> Vec<f64> {
        (0..self.offsets.len())
            .map(|j| self.position(rolled, j))
            .collect()
    }

    /// The mean of the first and the last wheel position on the line: what the window follows.
    fn centre(&self, rolled: f64) -> f64 {
        let last = self.offsets.len() - 1;
        0.5 * (self.position(rolled, 0) + self.position(rolled, last))
    }

    /// Wheel positions in the window's coordinate (what the track's equations see).
    #[inline(always)]
    fn local_positions_into(&self, rolled: f64, positions: &mut [f64]) {
        for (j, x) in positions.iter_mut().enumerate() {
            *x = self.window.local(self.position(rolled, j));
        }
    }

    /// Whether the track's static deflection under the static wheel loads with the front wheel
    /// at `front` can be found (support defects make it non-linear).
    fn check_static(&self, front: f64) -> Result<(), ModelError> {
        let loads = self
            .vehicle
            .static_wheel_loads(self.motion.acceleration.value);
        let point_loads: Vec<(f64, f64)> = self
            .offsets
            .iter()
            .map(|d| front - d)
            .zip(loads.iter().copied())
            .collect();
        self.track.check_static(&point_loads)
    }

    /// Static state with the front wheel at `front` after each wheel rolled `rolled` (MODEL.md
    /// "Initial state"): the wheel loads follow from the vehicle's statics, the track is
    /// linear, and the Hertz law is inverted exactly, so the equilibrium holds to round-off.
    fn static_state(&self, front: f64, rolled: &[f64]) -> Vec<f64> {
        let acceleration = self.motion.acceleration.value;
        let loads = self.vehicle.static_wheel_loads(acceleration);
        let positions: Vec<f64> = self.offsets.iter().map(|d| front - d).collect();
        let point_loads: Vec<(f64, f64)> = positions
            .iter()
            .copied()
            .zip(loads.iter().copied())
            .collect();
        let track_state = self.track.static_state(&point_loads);
        let centres: Vec<f64> = (0..positions.len())
            .map(|j| {
                let shape = self.track.mode_shape_at(positions[j]);
                self.track.rail_displacement(&track_state, &shape)
                    + self.profiles[j].start_depth(rolled[j])
                    + self.rail_top.eta(positions[j])
                    + hertz_compression(self.contacts.hertz_coefficient, loads[j])
            })
            .collect();
        let mut state = self.vehicle.static_state(&centres, acceleration);
        state.extend_from_slice(&track_state);
        state
    }
}

impl OdeSystem for CoupledSystem {
    #[inline(always)]
    fn derivative(&mut self, time: f64, state: &[f64], rate: &mut [f64]) {
        let mut positions = std::mem::take(&mut self.positions);
        self.local_positions_into(self.rolled_at(time), &mut positions);
        let (vehicle_state, track_state) = state.split_at(self.track_start);
        let travelled = self.rolled_at(time);
        for j in 0..positions.len() {
            let rolled = self.wheel_rolled_at(j, time);
            // MODEL.md "Real track": the gap less `r_j(s_j)` and `η(x_j)` on the line.
            let eta = self.rail_top.eta(self.position(travelled, j));
            self.tread[j] =
                vehicle_state[self.vehicle.wheel_index(j)] - self.profiles[j].depth(rolled) - eta;
        }
        let (vehicle_rate, track_rate) = rate.split_at_mut(self.track_start);
        self.contacts.track_derivative(
            &mut self.track,
            track_state,
            &positions,
            &self.tread,
            &mut self.forces,
            track_rate,
        );
        self.positions = positions;
        let acceleration = self.motion.acceleration.at(time - self.step_start);
        self.vehicle
            .derivative(vehicle_state, &self.forces, acceleration, vehicle_rate);
    }

    /// The window follows the mean of the first and last wheel (MODEL.md "Running any
    /// distance").
    fn between_steps(&mut self, time: f64, state: &mut [f64]) {
        let centre = self.centre(self.rolled_at(time));
        self.window
            .follow(&mut self.track, &mut state[self.track_start..], centre);
        self.prepare_rail_top(time);
    }
}

impl CoupledSystem {
    /// Readies `η` for the wheels over the step from `time` (MODEL.md "Real track"): the line
    /// positions of the first and the last wheel at both ends of a longest step.
    fn prepare_rail_top(&mut self, time: f64) {
        if self.rail_top.is_flat() {
            return;
        }
        let last = self.offsets.len() - 1;
        let (now, next) = (self.rolled_at(time), self.rolled_at(time + self.max_step));
        let ends = [
            self.position(now, 0),
            self.position(next, 0),
            self.position(now, last),
            self.position(next, last),
        ];
        let low = ends.iter().copied().fold(f64::INFINITY, f64::min);
        let high = ends.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        self.rail_top.prepare(low, high);
    }
}

/// The exponential scheme sees the vehicle as the explicit states and the Hertz contacts as the
/// forcing of the track.
impl ContactForcing for CoupledSystem {
    fn keep_mode_shape(&mut self, wheel: usize, x: f64, shape: &[f64]) {
        self.contacts.keep_shape(wheel, x, shape);
    }

    fn wheel_count(&self) -> usize {
        self.offsets.len()
    }

    #[inline(always)]
    fn wheel_positions(&self, time: f64, positions: &mut [f64]) {
        self.local_positions_into(self.rolled_at(time), positions);
    }

    #[inline(always)]
    fn wheel_contact_forces(
        &mut self,
        time: f64,
        explicit: &[f64],
        rail: &[f64],
        explicit_rate: &mut [f64],
        forces: &mut [f64],
    ) {
        let hertz = self.contacts.hertz_coefficient;
        let travelled = self.rolled_at(time);
        for (j, force) in forces.iter_mut().enumerate() {
            let rolled = self.wheel_rolled_at(j, time);
            let eta = self.rail_top.eta(self.position(travelled, j));
            let tread =
                explicit[self.vehicle.wheel_index(j)] - self.profiles[j].depth(rolled) - eta;
            *force = hertz_force(hertz, tread - rail[j]);
        }
        let acceleration = self.motion.acceleration.at(time - self.step_start);
        self.vehicle
            .derivative(explicit, forces, acceleration, explicit_rate);
    }
}

/// The monolithic model with its state and clock.
#[derive(Debug, Clone)]
pub struct Monolithic {
    system: CoupledSystem,
    trajectory: Trajectory<TrackScheme>,
    /// Speed, acceleration and slip velocities at the current instant (held).
    motion_now: ConsistMotion,
    /// The values checked for divergence after every step (every wheel's displacement).
    watched: Vec<Watched<Cow<'static, str>>>,
}

impl Monolithic {
    /// Validates `params` and sets up the initial state of MODEL.md: static equilibrium at
    /// `x_0` with the rates of the quasi-static moving start at `params.speed` (the paper's
    /// quarter car).
    pub fn new(params: &Parameters) -> Result<Self, ModelError> {
        params.validate()?;
        Self::build(&ConsistParameters::from(params))
    }

    /// Validates `params` and sets up the initial state of MODEL.md for a vehicle made of cars
    /// (a wagon, a consist of wagons, or the quarter car): static equilibrium with the front
    /// wheel at `initial_position`, every wheel's load from the vehicle's statics, and the rates
    /// of the quasi-static moving start at `params.speed`.
    pub fn with_consist(params: &ConsistParameters) -> Result<Self, ModelError> {
        params.validate()?;
        Self::build(params)
    }

    fn build(params: &ConsistParameters) -> Result<Self, ModelError> {
        let slips = params.wheel_slips();
        let motion_now = ConsistMotion::held(params.speed, params.acceleration, &slips);
        let wheels = slips.len();
        motion_now.check(0.0, wheels)?;
        let vehicle = ConsistVehicle::new(&params.consist);
        let track = Track::new(&params.track);
        let modes = track.mode_count();
        let track_start = vehicle.state_len();
        let scheme = TrackScheme::new(
            params.solver.method,
            &track,
            track_start,
            wheels,
            params.solver.max_step,
        )?;
        let profiles = consist_wheel_profiles(&params.consist)?;
        let offsets = params.consist.wheel_offsets();
        // The quarter car's centre at t = 0 is its bogie centre, `x_0 − (l_f + l_r)/2`.
        let span = offsets[wheels - 1];
        let initial_centre = params.initial_position - 0.5 * span;
        let system = CoupledSystem {
            vehicle,
            track_start,
            contacts: WheelRailContacts::new(params.contact.hertz_coefficient, modes, wheels),
            profiles,
            rail_top: RailTop::new(&params.track.profile)?,
            max_step: params.solver.max_step,
            window: TrackWindow::new(&params.track, initial_centre),
            initial_position: params.initial_position,
            offsets,
            motion: motion_now.clone(),
            step_start: 0.0,
            rolled_start: 0.0,
            wheel_rolled_start: vec![0.0; wheels],
            positions: vec![0.0; wheels],
            tread: vec![0.0; wheels],
            forces: vec![0.0; wheels],
            track,
        };
        // Each flat turns with its wheel through the shift of the moving start: by exactly the
        // shift when rolling ((v − 0)/v is exactly 1), not at all when locked.
        let turns: Vec<f64> = slips
            .iter()
            .map(|slip| {
                if params.speed == 0.0 {
                    1.0
                } else {
                    (params.speed - slip) / params.speed
                }
            })
            .collect();
        let mut system = system;
        system.prepare_rail_top(0.0);
        let x0 = system.initial_position;
        system.check_static(x0)?;
        let mut blocks = system.vehicle.car_starts().to_vec();
        blocks.push(track_start);
        let start = system.positions(0.0);
        let state = moving_start(
            params.speed,
            [start[0], start[wheels - 1]],
            system.track.rail_length(),
            &blocks,
            |shift| {
                let rolled: Vec<f64> = turns.iter().map(|turn| shift * turn).collect();
                system.static_state(x0 + shift, &rolled)
            },
        );
        let watched = system.vehicle.watched();
        Ok(Monolithic {
            system,
            trajectory: Trajectory::new(state, params.solver.max_step, scheme),
            motion_now,
            watched,
        })
    }

    pub fn time(&self) -> f64 {
        self.trajectory.time()
    }

    pub fn state(&self) -> &[f64] {
        self.trajectory.state()
    }

    pub fn track(&self) -> &Track {
        &self.system.track
    }

    /// The vehicle's equations and state layout.
    pub fn vehicle(&self) -> &ConsistVehicle {
        &self.system.vehicle
    }

    /// Number of wheels (2 for the quarter car).
    pub fn wheel_count(&self) -> usize {
        self.system.offsets.len()
    }

    /// Current speed (m/s): the speed signal at the end of the last step.
    pub fn speed(&self) -> f64 {
        self.motion_now.speed.value
    }

    /// Speed, acceleration and slip velocities at the current instant.
    pub fn motion(&self) -> &ConsistMotion {
        &self.motion_now
    }

    /// The rolled distances `s_j` (m, MODEL.md "Wheel rotation") of the first two wheels (the
    /// quarter car's; `consist_wheel_rolled` gives every wheel's).
    pub fn wheel_rolled(&self) -> [f64; 2] {
        first_two(&self.system.wheel_rolled_start)
    }

    /// Every wheel's rolled distance `s_j` (m), front to rear.
    pub fn consist_wheel_rolled(&self) -> &[f64] {
        &self.system.wheel_rolled_start
    }

    pub fn max_step(&self) -> f64 {
        self.trajectory.max_step()
    }

    /// What the rail-top profile asked to be logged once since the last call (a measured file
    /// that does not cover the wheels: η is zero beyond it).
    pub fn take_profile_notice(&mut self) -> Option<String> {
        self.system.rail_top.take_notice().map(|n| n.to_string())
    }

    /// Replaces the state (same layout and length as `state()`), e.g. to start off equilibrium.
    pub fn set_state(&mut self, state: &[f64]) -> Result<(), ModelError> {
        let len = self.trajectory.state().len();
        if state.len() != len || !all_finite(self.trajectory.path(), state) {
            return Err(ModelError::Input(format!(
                "a state must hold {len} finite values, got {}",
                state.len()
            )));
        }
        self.trajectory.state_mut().copy_from_slice(state);
        Ok(())
    }

    /// Everything that changes during a run: time, distance travelled, every wheel's rolled
    /// distance, speed, acceleration, every wheel's slip velocity, the window offset and the
    /// state vector (the parameters and caches are not part of it). For `n` wheels its header
    /// holds `2n + 5` values (9 for the quarter car).
    pub fn dynamic_state(&self) -> Vec<f64> {
        let sys = &self.system;
        let mut values = vec![self.time(), sys.rolled_start];
        values.extend_from_slice(&sys.wheel_rolled_start);
        values.extend_from_slice(&self.motion_now.values());
        values.push(sys.window.offset() as f64);
        values.extend_from_slice(self.trajectory.state());
        values
    }

    /// Static wheel loads of the first two wheels (the quarter car's front and rear) without
    /// acceleration: `M_w g` plus each bearing force at rest (MODEL.md: `W = ((M_c + M_t)/2 +
    /// M_w) g` for `l_f = l_r`). `consist_static_loads` gives every wheel's.
    pub fn static_wheel_loads(&self) -> [f64; 2] {
        first_two(&self.consist_static_loads())
    }

    /// Every wheel's static load without acceleration (N), front to rear.
    pub fn consist_static_loads(&self) -> Vec<f64> {
        self.system.vehicle.static_wheel_loads(0.0)
    }

    /// The track window: which sleepers of the line the track state holds.
    pub fn window(&self) -> &TrackWindow {
        &self.system.window
    }

    /// Restores what `dynamic_state` returned on a model built from the same parameters, so the
    /// run continues bit-identically (nothing changes on error).
    pub fn restore_dynamic_state(&mut self, values: &[f64]) -> Result<(), ModelError> {
        let n = self.wheel_count();
        let header = 2 * n + 5;
        let state = check_dynamic_state(
            self.trajectory.path(),
            values,
            header,
            self.trajectory.state().len(),
        )?;
        self.system.window.set_offset(values[header - 1])?;
        self.trajectory.set_time(values[0]);
        self.system.rolled_start = values[1];
        self.system
            .wheel_rolled_start
            .copy_from_slice(&values[2..2 + n]);
        let motion = &values[2 + n..4 + 2 * n];
        self.motion_now = ConsistMotion::held(motion[0], motion[1], &motion[2..]);
        self.system.step_start = values[0];
        self.system.motion.assign(&self.motion_now);
        self.trajectory.state_mut().copy_from_slice(state);
        Ok(())
    }

    /// Right-hand side at the current state (accelerations etc.), for checks.
    pub fn derivative(&mut self) -> Vec<f64> {
        let system = &mut self.system;
        system.track.place_supports(system.window.offset());
        let state = self.trajectory.state();
        let mut rate = vec![0.0; state.len()];
        self.system
            .derivative(self.trajectory.time(), state, &mut rate);
        rate
    }

    /// Advances to `end` rolling at `speed` (a polynomial in the time since now) with no load
    /// transfer: `advance_with(end, Motion::rolling(speed))`.
    pub fn advance(&mut self, end: f64, speed: InputSignal) -> Result<Advanced, ModelError> {
        self.advance_with(end, Motion::rolling(speed))
    }

    /// Advances to `end` under `motion` (speed, acceleration and the slip velocities of two
    /// wheels): `advance_consist` for a vehicle of two wheels; a vehicle of more wheels takes
    /// only a rolling `Motion` this way (both slips 0: every wheel rolls).
    pub fn advance_with(&mut self, end: f64, motion: Motion) -> Result<Advanced, ModelError> {
        let wheels = self.wheel_count();
        let Some(motion) = ConsistMotion::from_motion(&motion, wheels) else {
            return Err(ModelError::Input(format!(
                "this vehicle has {wheels} wheels: give a slip velocity for each \
                 (advance_consist)"
            )));
        };
        self.advance_consist(end, &motion)
    }

    /// Advances to `end` under `motion` (speed, acceleration and every wheel's slip velocity,
    /// polynomials in the time since now), in steps of at most `max_step` (RK4 or the
    /// exponential scheme, `solver.method`), of any sign (standstill and reversing are fine);
    /// the travelling window follows the vehicle between steps. On a fixed rail
    /// (`track.travelling = false`) a wheel that would pass a rail support stops the run there:
    /// the model advances as far as the rail allows and says so (`Advanced::RailEnd`). On error
    /// (bad input, divergence) the model is left as it was before the call.
    pub fn advance_consist(
        &mut self,
        end: f64,
        motion: &ConsistMotion,
    ) -> Result<Advanced, ModelError> {
        let span = self.trajectory.span_to(end)?;
        // The support defects where the window is (also after a restored state).
        let system = &mut self.system;
        system.track.place_supports(system.window.offset());
        let speed = motion.speed;
        check_speed(&speed, span)?;
        motion.check(span, self.wheel_count())?;
        let (start, rolled_start) = (self.time(), self.system.rolled_start);
        let rail_end = {
            let system = &self.system;
            system.window.rail_end_within(
                span,
                self.trajectory.max_step(),
                system.offsets.len(),
                |tau, wheel| system.position(rolled_start + speed.integral(tau), wheel),
            )
        };
        let target = rail_end.map_or(end, |stop| start + stop.tau);
        let window = self.system.window.clone();
        self.system.motion.assign(motion);
        self.system.prepare_rail_top(start);
        let result = self
            .trajectory
            .advance(&mut self.system, target, &self.watched);
        match result {
            Ok(covered) => {
                let time = self.trajectory.time();
                for j in 0..self.system.wheel_rolled_start.len() {
                    self.system.wheel_rolled_start[j] = self.system.wheel_rolled_at(j, time);
                }
                self.system.rolled_start = self.system.rolled_at(time);
                self.system.step_start = time;
                self.motion_now = motion.held_at(covered);
            }
            // A failed call leaves the window where it was, with the state.
            Err(_) => self.system.window = window,
        }
        // Between calls the inputs are held at their values now (also after a refused call).
        self.system.motion.assign(&self.motion_now);
        result?;
        Ok(match rail_end {
            Some(stop) => Advanced::RailEnd {
                time: self.time(),
                wheel: stop.wheel,
                position: stop.position,
                rail_length: self.system.window.rail_length(),
            },
            None => Advanced::Completed,
        })
    }

    /// Wheel `j`'s quantities at the current instant, with the bearing forces `bearing`.
    fn wheel_outputs(&self, wheel: usize, bearing: &[f64]) -> WheelOutputs {
        let sys = &self.system;
        let (vehicle_state, track_state) = self.trajectory.state().split_at(sys.track_start);
        let position = sys.position(sys.rolled_start, wheel);
        let local = sys.window.local(position);
        let rolled = sys.wheel_rolled_start[wheel];
        let rail = sys
            .contacts
            .rail_displacement(&sys.track, track_state, wheel, local);
        let flat_depth = sys.profiles[wheel].depth(rolled);
        let rail_profile = sys.rail_top.eta(position);
        let displacement = vehicle_state[sys.vehicle.wheel_index(wheel)];
        WheelOutputs {
            contact_force: hertz_force(
                sys.contacts.hertz_coefficient,
                displacement - rail - flat_depth - rail_profile,
            ),
            rail_profile,
            bearing_force: bearing[wheel],
            displacement,
            rail_displacement: rail,
            flat_depth,
            position,
            rolled_distance: rolled,
        }
    }

    fn bearing_forces(&self) -> Vec<f64> {
        let sys = &self.system;
        let mut bearing = vec![0.0; sys.offsets.len()];
        sys.vehicle
            .bearing_forces(&self.trajectory.state()[..sys.track_start], &mut bearing);
        bearing
    }

    /// The quantities of the first two wheels and the first car's body and leading bogie at
    /// the current instant: every wheel and body quantity of the quarter car
    /// (`consist_outputs` gives every wheel, body and bogie of any vehicle).
    pub fn outputs(&self) -> Outputs {
        let bearing = self.bearing_forces();
        Outputs {
            wheels: [0, 1].map(|j| self.wheel_outputs(j, &bearing)),
            body: self
                .system
                .vehicle
                .leading_body(&self.trajectory.state()[..self.system.track_start]),
        }
    }

    /// Every wheel, car body and bogie quantity at the current instant, front to rear.
    pub fn consist_outputs(&self) -> ConsistOutputs {
        let bearing = self.bearing_forces();
        let (cars, bogies) = self
            .system
            .vehicle
            .body_outputs(&self.trajectory.state()[..self.system.track_start]);
        ConsistOutputs {
            wheels: (0..self.wheel_count())
                .map(|j| self.wheel_outputs(j, &bearing))
                .collect(),
            cars,
            bogies,
        }
    }
}

/// The first two values (a vehicle has at least two wheels).
fn first_two(values: &[f64]) -> [f64; 2] {
    [
        values.first().copied().unwrap_or(0.0),
        values.get(1).copied().unwrap_or(0.0),
    ]
}
