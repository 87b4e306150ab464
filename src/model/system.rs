//! The monolithic model: vehicle, track and contact in one right-hand side (the reference).
//!
//! State layout: the 10 vehicle states, then the track state. The distance travelled and each
//! wheel's rolled distance `s_j` are not integrated: within a call of `advance` they are the
//! exact integrals of the speed and slip polynomials (MODEL.md "Wheel rotation"), so every RK4
//! stage at the same instant sees bit-identical wheel positions (and reuses the mode shapes
//! computed there).

use super::contact::{hertz_compression, hertz_force, WheelRailContacts};
use super::defects::WheelProfile;
use super::error::ModelError;
use super::guards::{all_finite, check_dynamic_state, check_speed};
use super::initial::moving_start;
use super::motion::Motion;
use super::numerics::exponential::ContactForcing;
use super::numerics::{OdeSystem, TrackScheme};
use super::outputs::{Outputs, WheelOutputs};
use super::params::Parameters;
use super::signal::InputSignal;
use super::track::{SleeperProbe, SleeperResponse, Track};
use super::trajectory::Trajectory;
use super::vehicle::{body_outputs, Vehicle, VEHICLE_STATES, WATCHED_WHEELS, WHEEL};
use super::window::{Advanced, TrackWindow};

pub use super::guards::{ABSURD_DISPLACEMENT, MAX_STEPS_PER_CALL};

pub(crate) const VEHICLE: usize = 0;
pub(crate) const TRACK: usize = VEHICLE + VEHICLE_STATES;

/// The coupled right-hand side.
#[derive(Debug, Clone)]
struct CoupledSystem {
    vehicle: Vehicle,
    track: Track,
    contacts: WheelRailContacts,
    profiles: [WheelProfile; 2],
    /// The sleepers the track state holds (MODEL.md "Running any distance").
    window: TrackWindow,
    initial_position: f64,
    wheelbase: f64,
    /// Speed, acceleration and slip velocities over the current call of `advance`, its start
    /// time, the distance travelled and each wheel's rolled distance `s_j` then.
    motion: Motion,
    step_start: f64,
    rolled_start: f64,
    wheel_rolled_start: [f64; 2],
}

impl CoupledSystem {
    /// Distance travelled `∫ v dt` (MODEL.md "Wheel–rail contact": `x_1 = x_0 + ∫ v dt`).
    fn rolled_at(&self, time: f64) -> f64 {
        self.rolled_start + self.motion.speed.integral(time - self.step_start)
    }

    /// Each wheel's rolled distance `s_j(t) = s_j(t₀) + ∫ (v − slip_j) dt` (MODEL.md "Wheel
    /// rotation"): the argument of its defect profile.
    #[inline(always)]
    fn wheel_rolled_at(&self, time: f64) -> [f64; 2] {
        let tau = time - self.step_start;
        [
            self.wheel_rolled_start[0] + self.motion.rolled(0, tau),
            self.wheel_rolled_start[1] + self.motion.rolled(1, tau),
        ]
    }

    /// Wheel positions on the line.
    fn positions(&self, rolled: f64) -> [f64; 2] {
        let front = self.initial_position + rolled;
        [front, front - self.wheelbase]
    }

    /// Wheel positions in the window's coordinate (what the track's equations see).
    #[inline(always)]
    fn local_positions(&self, rolled: f64) -> [f64; 2] {
        let [front, rear] = self.positions(rolled);
        [self.window.local(front), self.window.local(rear)]
    }

    /// Whether the track's static deflection under the static wheel loads with the front wheel
    /// at `front` can be found (support defects make it non-linear).
    fn check_static(&self, front: f64) -> Result<(), ModelError> {
        let loads = self
            .vehicle
            .static_wheel_loads(self.motion.acceleration.value);
        let rear = front - self.wheelbase;
        self.track
            .check_static(&[(front, loads[0]), (rear, loads[1])])
    }

    /// Static state with the front wheel at `front` after rolling `rolled` (MODEL.md "Initial
    /// state"): the wheel loads follow from the vehicle's statics, the track is linear, and the
    /// Hertz law is inverted exactly, so the equilibrium holds to round-off.
    fn static_state(&self, front: f64, rolled: [f64; 2]) -> Vec<f64> {
        let acceleration = self.motion.acceleration.value;
        let loads = self.vehicle.static_wheel_loads(acceleration);
        let positions = [front, front - self.wheelbase];
        let track_state = self
            .track
            .static_state(&[(positions[0], loads[0]), (positions[1], loads[1])]);
        let mut centres = [0.0; 2];
        for j in 0..2 {
            let shape = self.track.mode_shape_at(positions[j]);
            centres[j] = self.track.rail_displacement(&track_state, &shape)
                + self.profiles[j].depth(rolled[j])
                + hertz_compression(self.contacts.hertz_coefficient, loads[j]);
        }
        let mut state = Vec::with_capacity(TRACK + track_state.len());
        state.extend_from_slice(&self.vehicle.static_state(centres, acceleration));
        state.extend_from_slice(&track_state);
        state
    }
}

impl OdeSystem for CoupledSystem {
    #[inline(always)]
    fn derivative(&mut self, time: f64, state: &[f64], rate: &mut [f64]) {
        let positions = self.local_positions(self.rolled_at(time));
        let rolled = self.wheel_rolled_at(time);
        let (vehicle_state, track_state) = state.split_at(VEHICLE_STATES);
        let tread = [
            vehicle_state[WHEEL[0]] - self.profiles[0].depth(rolled[0]),
            vehicle_state[WHEEL[1]] - self.profiles[1].depth(rolled[1]),
        ];
        let (vehicle_rate, track_rate) = rate.split_at_mut(VEHICLE_STATES);
        let forces = self.contacts.track_derivative(
            &mut self.track,
            track_state,
            positions,
            tread,
            track_rate,
        );
        let moment = self
            .vehicle
            .pitch_moment(self.motion.acceleration.at(time - self.step_start));
        self.vehicle
            .derivative(vehicle_state, forces, moment, vehicle_rate);
    }

    /// The window follows the bogie centre (MODEL.md "Running any distance").
    fn between_steps(&mut self, time: f64, state: &mut [f64]) {
        let [front, rear] = self.positions(self.rolled_at(time));
        let centre = 0.5 * (front + rear);
        self.window
            .follow(&mut self.track, &mut state[TRACK..], centre);
    }
}

/// The exponential scheme sees the vehicle as the explicit states and the Hertz contacts as the
/// forcing of the track.
impl ContactForcing for CoupledSystem {
    fn keep_mode_shape(&mut self, wheel: usize, x: f64, shape: &[f64]) {
        self.contacts.keep_shape(wheel, x, shape);
    }

    #[inline(always)]
    fn load_positions(&self, time: f64) -> [f64; 2] {
        self.local_positions(self.rolled_at(time))
    }

    #[inline(always)]
    fn contact_forces(
        &mut self,
        time: f64,
        explicit: &[f64],
        rail: [f64; 2],
        explicit_rate: &mut [f64],
    ) -> [f64; 2] {
        let rolled = self.wheel_rolled_at(time);
        let hertz = self.contacts.hertz_coefficient;
        let forces = [0, 1].map(|j| {
            hertz_force(
                hertz,
                explicit[WHEEL[j]] - self.profiles[j].depth(rolled[j]) - rail[j],
            )
        });
        let moment = self
            .vehicle
            .pitch_moment(self.motion.acceleration.at(time - self.step_start));
        self.vehicle
            .derivative(explicit, forces, moment, explicit_rate);
        forces
    }
}

/// The monolithic model with its state and clock.
#[derive(Debug, Clone)]
pub struct Monolithic {
    system: CoupledSystem,
    trajectory: Trajectory<TrackScheme>,
    /// Speed, acceleration and slip velocities at the current instant (held).
    motion_now: Motion,
}

impl Monolithic {
    /// Validates `params` and sets up the initial state of MODEL.md: static equilibrium at
    /// `x_0` with the rates of the quasi-static moving start at `params.speed`.
    pub fn new(params: &Parameters) -> Result<Self, ModelError> {
        params.validate()?;
        let motion_now = Motion {
            speed: InputSignal::held(params.speed),
            acceleration: InputSignal::held(params.acceleration),
            slip: [
                InputSignal::held(params.slip[0]),
                InputSignal::held(params.slip[1]),
            ],
        };
        motion_now.check(0.0)?;
        let track = Track::new(&params.track);
        let modes = track.mode_count();
        let scheme = TrackScheme::new(
            params.solver.method,
            &track,
            VEHICLE_STATES,
            params.solver.max_step,
        )?;
        let system = CoupledSystem {
            vehicle: Vehicle::new(&params.vehicle),
            contacts: WheelRailContacts::new(params.contact.hertz_coefficient, modes),
            profiles: [
                WheelProfile::new(&params.wheel_flats[0], params.vehicle.wheel_radius),
                WheelProfile::new(&params.wheel_flats[1], params.vehicle.wheel_radius),
            ],
            window: TrackWindow::new(&params.track, params.vehicle.bogie_centre_at_start()),
            initial_position: params.vehicle.initial_position,
            wheelbase: params.vehicle.wheelbase(),
            motion: motion_now,
            step_start: 0.0,
            rolled_start: 0.0,
            wheel_rolled_start: [0.0; 2],
            track,
        };
        // Each flat turns with its wheel through the shift of the moving start: by exactly the
        // shift when rolling ((v − 0)/v is exactly 1), not at all when locked.
        let turn = |j: usize| {
            if params.speed == 0.0 {
                1.0
            } else {
                (params.speed - params.slip[j]) / params.speed
            }
        };
        let turns = [turn(0), turn(1)];
        let x0 = system.initial_position;
        system.check_static(x0)?;
        let state = moving_start(
            params.speed,
            system.positions(0.0),
            system.track.rail_length(),
            &[VEHICLE, TRACK],
            |shift| system.static_state(x0 + shift, [shift * turns[0], shift * turns[1]]),
        );
        Ok(Monolithic {
            system,
            trajectory: Trajectory::new(state, params.solver.max_step, scheme),
            motion_now,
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

    /// Current speed (m/s): the speed signal at the end of the last step.
    pub fn speed(&self) -> f64 {
        self.motion_now.speed.value
    }

    /// Each wheel's rolled distance `s_j` (m, MODEL.md "Wheel rotation").
    pub fn wheel_rolled(&self) -> [f64; 2] {
        self.system.wheel_rolled_start
    }

    pub fn max_step(&self) -> f64 {
        self.trajectory.max_step()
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

    /// Everything that changes during a run: time, distance travelled, rolled distances, speed,
    /// acceleration, slip velocities, the window offset and the state vector (the parameters and caches are not
    /// part of it).
    pub fn dynamic_state(&self) -> Vec<f64> {
        let sys = &self.system;
        let mut values = vec![
            self.time(),
            sys.rolled_start,
            sys.wheel_rolled_start[0],
            sys.wheel_rolled_start[1],
        ];
        values.extend_from_slice(&self.motion_now.values());
        values.push(sys.window.offset() as f64);
        values.extend_from_slice(self.trajectory.state());
        values
    }

    /// Static wheel loads (front, rear) without acceleration: `M_w g` plus each bearing force
    /// at rest (MODEL.md: `W = ((M_c + M_t)/2 + M_w) g` for `l_f = l_r`).
    pub fn static_wheel_loads(&self) -> [f64; 2] {
        self.system.vehicle.static_wheel_loads(0.0)
    }

    /// The track window: which sleepers of the line the track state holds.
    pub fn window(&self) -> &TrackWindow {
        &self.system.window
    }

    /// Restores what `dynamic_state` returned on a model built from the same parameters, so the
    /// run continues bit-identically (nothing changes on error).
    pub fn restore_dynamic_state(&mut self, values: &[f64]) -> Result<(), ModelError> {
        let state = check_dynamic_state(
            self.trajectory.path(),
            values,
            9,
            self.trajectory.state().len(),
        )?;
        self.system.window.set_offset(values[8])?;
        self.trajectory.set_time(values[0]);
        self.system.rolled_start = values[1];
        self.system.wheel_rolled_start = [values[2], values[3]];
        self.motion_now = Motion::held([values[4], values[5], values[6], values[7]]);
        self.system.step_start = values[0];
        self.system.motion = self.motion_now;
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

    /// Advances to `end` under `motion` (speed, acceleration and slip velocities, polynomials
    /// in the time since now), in steps of at most `max_step` (RK4 or the exponential scheme,
    /// `solver.method`), of any sign (standstill and reversing are fine); the travelling
    /// window follows the vehicle between steps. On a fixed rail (`track.travelling = false`) a wheel that would pass a
    /// rail support stops the run there: the model advances as far as the rail allows and says
    /// so (`Advanced::RailEnd`). On error (bad input, divergence) the model is left as it was
    /// before the call.
    pub fn advance_with(&mut self, end: f64, motion: Motion) -> Result<Advanced, ModelError> {
        let span = self.trajectory.span_to(end)?;
        // The support defects where the window is (also after a restored state).
        let system = &mut self.system;
        system.track.place_supports(system.window.offset());
        let speed = motion.speed;
        check_speed(&speed, span)?;
        motion.check(span)?;
        let (start, rolled_start) = (self.time(), self.system.rolled_start);
        let rail_end = {
            let system = &self.system;
            system
                .window
                .rail_end_within(span, self.trajectory.max_step(), |tau| {
                    system.positions(rolled_start + speed.integral(tau))
                })
        };
        let target = rail_end.map_or(end, |stop| start + stop.tau);
        let window = self.system.window.clone();
        self.system.motion = motion;
        let result = self
            .trajectory
            .advance(&mut self.system, target, &WATCHED_WHEELS);
        match result {
            Ok(covered) => {
                let time = self.trajectory.time();
                self.system.wheel_rolled_start = self.system.wheel_rolled_at(time);
                self.system.rolled_start = self.system.rolled_at(time);
                self.system.step_start = time;
                self.motion_now = motion.held_at(covered);
            }
            // A failed call leaves the window where it was, with the state.
            Err(_) => self.system.window = window,
        }
        // Between calls the inputs are held at their values now (also after a refused call).
        self.system.motion = self.motion_now;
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

    /// Every wheel and body quantity at the current instant.
    pub fn outputs(&self) -> Outputs {
        let sys = &self.system;
        let positions = sys.positions(sys.rolled_start);
        let local = sys.local_positions(sys.rolled_start);
        let rolled = sys.wheel_rolled_start;
        let (vehicle_state, track_state) = self.trajectory.state().split_at(VEHICLE_STATES);
        let bearing = sys.vehicle.suspension_forces(vehicle_state).bearing;
        let mut wheels = [WheelOutputs::default(); 2];
        for j in 0..2 {
            let rail = sys
                .contacts
                .rail_displacement(&sys.track, track_state, j, local[j]);
            let flat_depth = sys.profiles[j].depth(rolled[j]);
            wheels[j] = WheelOutputs {
                contact_force: hertz_force(
                    sys.contacts.hertz_coefficient,
                    vehicle_state[WHEEL[j]] - rail - flat_depth,
                ),
                bearing_force: bearing[j],
                displacement: vehicle_state[WHEEL[j]],
                rail_displacement: rail,
                flat_depth,
                position: positions[j],
                rolled_distance: rolled[j],
            };
        }
        Outputs {
            wheels,
            body: body_outputs(vehicle_state),
        }
    }

    /// A probe for sleeper `sleeper` of the line (sleeper `i` at `x = i·l_s`; on a fixed rail
    /// only 1..N exist).
    pub fn sleeper_probe(&self, sleeper: i64) -> Result<SleeperProbe, ModelError> {
        self.system.window.check_sleeper(sleeper)?;
        Ok(self.system.window.probe(&self.system.track, sleeper))
    }

    /// Makes `probe` fit the window as it is now (after the window moved).
    pub fn refresh_probe(&self, probe: &mut SleeperProbe) {
        if probe.offset != self.system.window.offset() {
            *probe = self
                .system
                .window
                .probe(&self.system.track, probe.line_sleeper);
        }
    }

    /// Pad and ballast forces and displacements at the probed sleeper (0 while the window does
    /// not hold it: the track there is at rest).
    pub fn sleeper_response(&self, probe: &SleeperProbe) -> SleeperResponse {
        let state = &self.trajectory.state()[TRACK..];
        let track = &self.system.track;
        if probe.offset == self.system.window.offset() {
            track.sleeper_response(state, probe)
        } else {
            let fresh = self.system.window.probe(track, probe.line_sleeper);
            track.sleeper_response(state, &fresh)
        }
    }
}
