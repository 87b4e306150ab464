//! The track with the contact springs on its own (Track.fmu): it takes the tread
//! displacements and the wheel positions, and gives the contact forces.

use crate::model::contact::{hertz_compression, hertz_force, hertz_stiffness, WheelRailContacts};
use crate::model::error::ModelError;
use crate::model::guards::{
    check_dynamic_state, check_on_track, check_speed, check_wheel_input, Watched,
};
use crate::model::initial::moving_start;
use crate::model::numerics::exponential::ContactForcing;
use crate::model::numerics::{OdeSystem, TrackScheme};
use crate::model::outputs::ContactOutputs;
use crate::model::params::{self, ContactParams, SolverParams, TrackParams};
use crate::model::signal::InputSignal;
use crate::model::track::{SleeperProbe, SleeperResponse, Track};
use crate::model::trajectory::Trajectory;
use crate::model::window::{Advanced, TrackWindow};

/// The track subsystem's value watched for divergence: the first rail mode, which carries
/// most of the rail's static deflection.
const WATCHED_RAIL: [Watched; 1] = [Watched {
    index: 0,
    name: "rail mode amplitude q1",
}];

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
        params::validate_hertz_coefficient(contact.hertz_coefficient)?;
        solver.validate(track_params)?;
        let max_step = solver.max_step;
        for (j, load) in static_loads.iter().enumerate() {
            params::positive_at_most(
                &format!("wheel[{}].staticLoad", j + 1),
                *load,
                params::limits::WHEEL_LOAD,
                "N",
            )?;
        }
        check_speed(&InputSignal::held(speed), 0.0)?;
        let mut track = Track::new(track_params);
        // On the line the window starts where the wheels are (at o = 0 when that holds them);
        // on a fixed rail they must be on it.
        let window = TrackWindow::around(track_params, positions);
        track.place_supports(window.offset());
        let local = [window.local(positions[0]), window.local(positions[1])];
        check_on_track(0.0, local, track.rail_length())?;
        track.check_static(&[(local[0], static_loads[0]), (local[1], static_loads[1])])?;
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
        // The support defects where the window is (also after a restored state).
        let eq = &mut self.equations;
        eq.track.place_supports(eq.window.offset());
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
