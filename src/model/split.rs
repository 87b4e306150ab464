//! The model split into two subsystems that each own their state and step on their own
//! (the basis of Vehicle.fmu and Track.fmu).
//!
//! - `VehicleSubsystem` takes the two contact forces and the motion (speed, acceleration, slip
//!   velocities), and gives the wheel tread displacements `w_wj − r_j(s_j)` (wheel centre minus
//!   defect depth at the contact point) and the wheel positions.
//! - `TrackSubsystem` takes the tread displacements and the wheel positions, and gives the
//!   contact forces `P_j = C_H·max(0, u_j − w_r(x_j))^{3/2}`.
//!
//! Over a step every input is the polynomial of an `InputSignal`: held, linear, or quadratic.

use super::contact::{hertz_compression, hertz_force, hertz_stiffness, WheelRailContacts};
use super::defects::WheelProfile;
use super::error::ModelError;
use super::guards::{check_dynamic_state, check_on_track, check_speed, check_wheel_input, Watched};
use super::initial::moving_start;
use super::motion::Motion;
use super::numerics::exponential::ContactForcing;
use super::numerics::{OdeSystem, Rk4, TrackScheme};
use super::outputs::{BodyOutputs, ContactOutputs, VehicleWheelOutputs};
use super::params::{ContactParams, Flat, SolverParams, TrackParams, VehicleParams};
use super::signal::InputSignal;
use super::system::{body_outputs, WATCHED_WHEELS};
use super::track::{SleeperProbe, SleeperResponse, Track};
use super::trajectory::Trajectory;
use super::vehicle::{Vehicle, RATES, VEHICLE_STATES, WHEEL};
use super::window::{Advanced, TrackWindow};

/// The track subsystem's value watched for divergence: the first rail mode, which carries
/// most of the rail's static deflection.
const WATCHED_RAIL: [Watched; 1] = [Watched {
    index: 0,
    name: "rail mode amplitude q1",
}];

// ---------------------------------------------------------------------------------------------
// Vehicle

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
            super::params::validate_flats(index + 1, wheel_flats, circumference)?;
        }
        super::params::validate_max_step(max_step)?;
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
        state[RATES + super::vehicle::PITCH] = pitch_rate;
        state[RATES + super::vehicle::BOGIE] = wheel_rates[0] - lf * pitch_rate;
        state[RATES + super::vehicle::CAR_BODY] = state[RATES + super::vehicle::BOGIE];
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

// ---------------------------------------------------------------------------------------------
// Track

#[derive(Debug, Clone)]
struct TrackEquations {
    track: Track,
    contacts: WheelRailContacts,
    tread: [InputSignal; 2],
    positions: [InputSignal; 2],
    /// Added to the tread inputs to make them absolute (see `TrackSubsystem::new`).
    tread_offset: [f64; 2],
    step_start: f64,
    /// The sleepers the track state holds; it follows the wheel positions.
    window: TrackWindow,
}

impl TrackEquations {
    /// Wheel positions on the line at `tau` into the step.
    #[inline(always)]
    fn positions_at(&self, tau: f64) -> [f64; 2] {
        [self.positions[0].at(tau), self.positions[1].at(tau)]
    }
}

impl OdeSystem for TrackEquations {
    #[inline(always)]
    fn derivative(&mut self, time: f64, state: &[f64], rate: &mut [f64]) {
        let tau = time - self.step_start;
        let [front, rear] = self.positions_at(tau);
        let positions = [self.window.local(front), self.window.local(rear)];
        let tread = [
            self.tread[0].at(tau) + self.tread_offset[0],
            self.tread[1].at(tau) + self.tread_offset[1],
        ];
        self.contacts
            .track_derivative(&mut self.track, state, positions, tread, rate);
    }

    /// The window follows the wheels' mean position (MODEL.md "Running any distance").
    fn between_steps(&mut self, time: f64, state: &mut [f64]) {
        let [front, rear] = self.positions_at(time - self.step_start);
        self.window
            .follow(&mut self.track, state, 0.5 * (front + rear));
    }
}

/// The exponential scheme on the track alone: no explicit states, the contact forces from the
/// tread inputs.
impl ContactForcing for TrackEquations {
    fn keep_mode_shape(&mut self, wheel: usize, x: f64, shape: &[f64]) {
        self.contacts.keep_shape(wheel, x, shape);
    }

    #[inline(always)]
    fn load_positions(&self, time: f64) -> [f64; 2] {
        let [front, rear] = self.positions_at(time - self.step_start);
        [self.window.local(front), self.window.local(rear)]
    }

    #[inline(always)]
    fn contact_forces(
        &mut self,
        time: f64,
        _explicit: &[f64],
        rail: [f64; 2],
        _explicit_rate: &mut [f64],
    ) -> [f64; 2] {
        let tau = time - self.step_start;
        let hertz = self.contacts.hertz_coefficient;
        [0, 1].map(|j| {
            hertz_force(
                hertz,
                self.tread[j].at(tau) + self.tread_offset[j] - rail[j],
            )
        })
    }
}

/// The track (with the contact springs) on its own.
#[derive(Debug, Clone)]
pub struct TrackSubsystem {
    equations: TrackEquations,
    trajectory: Trajectory<TrackScheme>,
    /// Inputs at the current instant.
    tread_now: [f64; 2],
    positions_now: [f64; 2],
}

impl TrackSubsystem {
    /// The track in static equilibrium under `static_loads` at `positions` (front, rear), with
    /// the quasi-static moving start at `speed` (MODEL.md "Initial state"). `tread_datum` are the
    /// tread displacement inputs at that instant: they become the equilibrium datum, i.e. the
    /// track adds the constant offset that makes them sit exactly on the static rail plus the
    /// static Hertz compression (`None`: the inputs are absolute).
    pub fn new(
        track_params: &TrackParams,
        contact: &ContactParams,
        solver: &SolverParams,
        static_loads: [f64; 2],
        positions: [f64; 2],
        speed: f64,
        tread_datum: Option<[f64; 2]>,
    ) -> Result<Self, ModelError> {
        track_params.validate()?;
        super::params::validate_hertz_coefficient(contact.hertz_coefficient)?;
        solver.validate(track_params)?;
        let max_step = solver.max_step;
        for (j, load) in static_loads.iter().enumerate() {
            super::params::positive_at_most(
                &format!("wheel[{}].staticLoad", j + 1),
                *load,
                super::params::limits::WHEEL_LOAD,
                "N",
            )?;
        }
        check_speed(&InputSignal::held(speed), 0.0)?;
        let track = Track::new(track_params);
        // On the line the window starts where the wheels are (at o = 0 when that holds them);
        // on a fixed rail they must be on it.
        let window = TrackWindow::around(track_params, positions);
        let local = [window.local(positions[0]), window.local(positions[1])];
        check_on_track(0.0, local, track.rail_length())?;
        let state = moving_start(speed, local, track.rail_length(), &[0], |shift| {
            track.static_state(&[
                (local[0] + shift, static_loads[0]),
                (local[1] + shift, static_loads[1]),
            ])
        });
        let mut tread_offset = [0.0; 2];
        let mut tread_now = [0.0; 2];
        for j in 0..2 {
            let absolute = track.rail_displacement(&state, &track.mode_shape_at(local[j]))
                + hertz_compression(contact.hertz_coefficient, static_loads[j]);
            match tread_datum {
                Some(datum) => {
                    tread_offset[j] = absolute - datum[j];
                    tread_now[j] = datum[j];
                }
                None => tread_now[j] = absolute,
            }
        }
        let scheme = TrackScheme::new(solver.method, &track, 0, max_step)?;
        Ok(TrackSubsystem {
            equations: TrackEquations {
                contacts: WheelRailContacts::new(contact.hertz_coefficient, track.mode_count()),
                track,
                tread: [
                    InputSignal::held(tread_now[0]),
                    InputSignal::held(tread_now[1]),
                ],
                positions: [
                    InputSignal::held(positions[0]),
                    InputSignal::held(positions[1]),
                ],
                tread_offset,
                step_start: 0.0,
                window,
            },
            trajectory: Trajectory::new(state, max_step, scheme),
            tread_now,
            positions_now: positions,
        })
    }

    pub fn time(&self) -> f64 {
        self.trajectory.time()
    }

    pub fn state(&self) -> &[f64] {
        self.trajectory.state()
    }

    pub fn track(&self) -> &Track {
        &self.equations.track
    }

    /// The absolute tread displacement of the static equilibrium at the start, per wheel, and
    /// its rate in the moving start: what a vehicle model coupled in absolute coordinates
    /// should start from.
    pub fn static_tread(&self) -> [f64; 2] {
        [
            self.tread_now[0] + self.equations.tread_offset[0],
            self.tread_now[1] + self.equations.tread_offset[1],
        ]
    }

    /// Rate of the tread displacement that keeps the static contact compression at `speed`:
    /// `d/dt w_r(x_j(t)) = ∂w_r/∂t + v·∂w_r/∂x` (the wheel rates of a quasi-static start).
    pub fn static_tread_rates(&self, speed: f64) -> [f64; 2] {
        let slope = self.rail_slopes();
        let mut rates = [0.0; 2];
        for j in 0..2 {
            rates[j] = self.rail_velocity_at(self.positions_now[j]) + speed * slope[j];
        }
        rates
    }

    /// `∂w_r/∂t` at the line position `x` (0 off the window: the track there is at rest).
    fn rail_velocity_at(&self, x: f64) -> f64 {
        let eq = &self.equations;
        if !eq.window.holds(x) {
            return 0.0;
        }
        let shape = eq.track.mode_shape_at(eq.window.local(x));
        eq.track.rail_velocity(self.trajectory.state(), &shape)
    }

    /// The track window: which sleepers of the line the track state holds.
    pub fn window(&self) -> &TrackWindow {
        &self.equations.window
    }

    /// Advances to `end` with the tread displacements and wheel positions (on the line) given
    /// as signals; the travelling window follows the wheels, also when the position inputs
    /// jumped since the last step. On a fixed rail a wheel that would pass a rail support stops
    /// the run there (`Advanced::RailEnd`). On error nothing changes.
    pub fn advance(
        &mut self,
        end: f64,
        tread: [InputSignal; 2],
        positions: [InputSignal; 2],
    ) -> Result<Advanced, ModelError> {
        let span = self.trajectory.span_to(end)?;
        for j in 0..2 {
            check_wheel_input(j + 1, "treadDisplacement", &tread[j], "m")?;
            check_wheel_input(j + 1, "position", &positions[j], "m")?;
        }
        let rail_end =
            self.equations
                .window
                .rail_end_within(span, self.trajectory.max_step(), |tau| {
                    [positions[0].at(tau), positions[1].at(tau)]
                });
        let start = self.time();
        let target = rail_end.map_or(end, |stop| start + stop.tau);
        // The inputs may have moved the wheels since the last step: the window follows first
        // (kept transactional: the state and the window come back if the step fails).
        let saved_window = self.equations.window.clone();
        let centre = 0.5 * (positions[0].value + positions[1].value);
        let saved_state = if saved_window.would_move(centre) {
            let state = self.trajectory.state().to_vec();
            let eq = &mut self.equations;
            eq.window
                .follow(&mut eq.track, self.trajectory.state_mut(), centre);
            Some(state)
        } else {
            None
        };
        self.equations.tread = tread;
        self.equations.positions = positions;
        self.equations.step_start = start;
        let tau = match self
            .trajectory
            .advance(&mut self.equations, target, &WATCHED_RAIL)
        {
            Ok(tau) => tau,
            Err(error) => {
                self.equations.window = saved_window;
                if let Some(state) = saved_state {
                    self.trajectory.state_mut().copy_from_slice(&state);
                }
                return Err(error);
            }
        };
        self.tread_now = [tread[0].at(tau), tread[1].at(tau)];
        self.positions_now = [positions[0].at(tau), positions[1].at(tau)];
        Ok(match rail_end {
            Some(stop) => Advanced::RailEnd {
                time: self.time(),
                wheel: stop.wheel,
                position: stop.position,
                rail_length: self.equations.window.rail_length(),
            },
            None => Advanced::Completed,
        })
    }

    /// Everything that changes during a run: time, inputs of the current instant, the tread
    /// datum offset and the state vector.
    pub fn dynamic_state(&self) -> Vec<f64> {
        let mut values = vec![self.time()];
        values.extend_from_slice(&self.tread_now);
        values.extend_from_slice(&self.positions_now);
        values.extend_from_slice(&self.equations.tread_offset);
        let window = &self.equations.window;
        let (start_offset, start_centre) = window.start();
        values.extend_from_slice(&[window.offset() as f64, start_offset, start_centre]);
        values.extend_from_slice(self.trajectory.state());
        values
    }

    /// Restores what `dynamic_state` returned (nothing changes on error).
    pub fn restore_dynamic_state(&mut self, values: &[f64]) -> Result<(), ModelError> {
        let state = check_dynamic_state(
            self.trajectory.path(),
            values,
            10,
            self.trajectory.state().len(),
        )?;
        self.equations
            .window
            .restore(values[7], (values[8], values[9]))?;
        self.trajectory.set_time(values[0]);
        self.tread_now = [values[1], values[2]];
        self.positions_now = [values[3], values[4]];
        self.equations.tread_offset = [values[5], values[6]];
        self.equations.step_start = values[0];
        self.trajectory.state_mut().copy_from_slice(state);
        Ok(())
    }

    /// Sets the inputs of the current instant (the contact forces react to them at once).
    pub fn set_inputs(&mut self, tread: [f64; 2], positions: [f64; 2]) {
        self.tread_now = tread;
        self.positions_now = positions;
    }

    pub fn positions(&self) -> [f64; 2] {
        self.positions_now
    }

    /// Rail displacement at the given wheel positions.
    pub fn rail_displacements_at(&self, positions: [f64; 2]) -> [f64; 2] {
        let eq = &self.equations;
        [0, 1].map(|j| {
            if !eq.window.holds(positions[j]) {
                return 0.0; // off the window the rail is at rest
            }
            let local = eq.window.local(positions[j]);
            eq.contacts
                .rail_displacement(&eq.track, self.trajectory.state(), j, local)
        })
    }

    fn compressions(&self, tread: [f64; 2], positions: [f64; 2]) -> [f64; 2] {
        let rail = self.rail_displacements_at(positions);
        let offset = self.equations.tread_offset;
        [
            tread[0] + offset[0] - rail[0],
            tread[1] + offset[1] - rail[1],
        ]
    }

    /// Contact forces at the current state and inputs.
    pub fn contact_forces(&self) -> [f64; 2] {
        self.contact_forces_at(self.tread_now, self.positions_now)
    }

    /// Contact forces at the current state for the given inputs (direct feedthrough).
    pub fn contact_forces_at(&self, tread: [f64; 2], positions: [f64; 2]) -> [f64; 2] {
        let c = self.compressions(tread, positions);
        let ch = self.equations.contacts.hertz_coefficient;
        [hertz_force(ch, c[0]), hertz_force(ch, c[1])]
    }

    /// Contact force and rail displacement under each wheel for the given inputs.
    pub fn contact_outputs_at(&self, tread: [f64; 2], positions: [f64; 2]) -> [ContactOutputs; 2] {
        let forces = self.contact_forces_at(tread, positions);
        let rail = self.rail_displacements_at(positions);
        [0, 1].map(|j| ContactOutputs {
            contact_force: forces[j],
            rail_displacement: rail[j],
        })
    }

    /// `∂P_j/∂u_j`: the contact stiffness (the only direct dependence of a contact force on
    /// the tread inputs).
    pub fn contact_stiffness(&self) -> [f64; 2] {
        self.contact_stiffness_at(self.tread_now, self.positions_now)
    }

    /// `∂P_j/∂u_j` for the given inputs.
    pub fn contact_stiffness_at(&self, tread: [f64; 2], positions: [f64; 2]) -> [f64; 2] {
        let c = self.compressions(tread, positions);
        let ch = self.equations.contacts.hertz_coefficient;
        [hertz_stiffness(ch, c[0]), hertz_stiffness(ch, c[1])]
    }

    /// `∂w_r/∂x` under each wheel.
    pub fn rail_slopes(&self) -> [f64; 2] {
        self.rail_slopes_at(self.positions_now)
    }

    /// `∂w_r/∂x` at the given wheel positions.
    pub fn rail_slopes_at(&self, positions: [f64; 2]) -> [f64; 2] {
        let (track, window) = (&self.equations.track, &self.equations.window);
        let mut slope_shape = vec![0.0; track.mode_count()];
        positions.map(|x| {
            if !window.holds(x) {
                return 0.0;
            }
            track.mode_slope(window.local(x), &mut slope_shape);
            track.rail_displacement(self.trajectory.state(), &slope_shape)
        })
    }

    /// `dP_j/dt = k_H·(u̇_j − ∂w_r/∂t − v·∂w_r/∂x)` for given tread and wheel velocities.
    pub fn contact_force_rates(&self, tread_rates: [f64; 2], speed: f64) -> [f64; 2] {
        let k = self.contact_stiffness();
        let slope = self.rail_slopes();
        let mut rates = [0.0; 2];
        for j in 0..2 {
            let rail_rate = self.rail_velocity_at(self.positions_now[j]);
            rates[j] = k[j] * (tread_rates[j] - rail_rate - speed * slope[j]);
        }
        rates
    }

    /// A probe for sleeper `sleeper` of the line (on a fixed rail only 1..N exist).
    pub fn sleeper_probe(&self, sleeper: i64) -> Result<SleeperProbe, ModelError> {
        let eq = &self.equations;
        eq.window.check_sleeper(sleeper)?;
        Ok(eq.window.probe(&eq.track, sleeper))
    }

    /// Makes `probe` fit the window as it is now (after the window moved).
    pub fn refresh_probe(&self, probe: &mut SleeperProbe) {
        let eq = &self.equations;
        if probe.offset != eq.window.offset() {
            *probe = eq.window.probe(&eq.track, probe.line_sleeper);
        }
    }

    /// The response at the probed sleeper (0 while the window does not hold it).
    pub fn sleeper_response(&self, probe: &SleeperProbe) -> SleeperResponse {
        let eq = &self.equations;
        if probe.offset == eq.window.offset() {
            eq.track.sleeper_response(self.trajectory.state(), probe)
        } else {
            let fresh = eq.window.probe(&eq.track, probe.line_sleeper);
            eq.track.sleeper_response(self.trajectory.state(), &fresh)
        }
    }
}
