//! The track with the contact springs on its own (Track.fmu, and the track side of a wagon's or
//! a consist's split pair): it takes the tread displacements and the positions of its wheel
//! ports, and gives the contact forces.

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
use crate::model::rail_top::RailTop;
use crate::model::signal::InputSignal;
use crate::model::track::Track;
use crate::model::trajectory::Trajectory;
use crate::model::window::{Advanced, TrackWindow};

mod probes;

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
    tread: Vec<InputSignal>,
    positions: Vec<InputSignal>,
    /// Added to the tread inputs to make them absolute (see `TrackSubsystem::new`).
    tread_offset: Vec<f64>,
    /// The rail-top profile `η` on the line (MODEL.md "Real track"), and the longest step,
    /// how far ahead of the ports it is prepared.
    rail_top: RailTop,
    max_step: f64,
    step_start: f64,
    /// The sleepers the track state holds; it follows the wheel positions.
    window: TrackWindow,
    /// Work space of the right-hand side: port positions (window coordinates), absolute
    /// treads, contact forces.
    local: Vec<f64>,
    absolute_tread: Vec<f64>,
    forces: Vec<f64>,
}

impl TrackEquations {
    /// The mean of the first and the last port's position on the line at `tau` into the step:
    /// what the window follows.
    fn centre_at(&self, tau: f64) -> f64 {
        let last = self.positions.len() - 1;
        0.5 * (self.positions[0].at(tau) + self.positions[last].at(tau))
    }

    /// Readies `η` for the ports over the step from `time`: the line positions of the first
    /// and the last port at both ends of a longest step.
    fn prepare_rail_top(&mut self, time: f64) {
        if self.rail_top.is_flat() {
            return;
        }
        let (now, next) = (
            time - self.step_start,
            time - self.step_start + self.max_step,
        );
        let last = self.positions.len() - 1;
        let ends = [
            self.positions[0].at(now),
            self.positions[0].at(next),
            self.positions[last].at(now),
            self.positions[last].at(next),
        ];
        let low = ends.iter().copied().fold(f64::INFINITY, f64::min);
        let high = ends.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        self.rail_top.prepare(low, high);
    }
}

impl OdeSystem for TrackEquations {
    #[inline(always)]
    fn derivative(&mut self, time: f64, state: &[f64], rate: &mut [f64]) {
        let tau = time - self.step_start;
        for j in 0..self.positions.len() {
            let x = self.positions[j].at(tau);
            self.local[j] = self.window.local(x);
            // MODEL.md "Real track": the gap less `η(x_j)` on the line.
            self.absolute_tread[j] =
                self.tread[j].at(tau) + self.tread_offset[j] - self.rail_top.eta(x);
        }
        self.contacts.track_derivative(
            &mut self.track,
            state,
            &self.local,
            &self.absolute_tread,
            &mut self.forces,
            rate,
        );
    }

    /// The window follows the wheels (MODEL.md "Running any distance").
    fn between_steps(&mut self, time: f64, state: &mut [f64]) {
        let centre = self.centre_at(time - self.step_start);
        self.window.follow(&mut self.track, state, centre);
        self.prepare_rail_top(time);
    }
}

/// The exponential scheme on the track alone: no explicit states, the contact forces from the
/// tread inputs.
impl ContactForcing for TrackEquations {
    fn keep_mode_shape(&mut self, wheel: usize, x: f64, shape: &[f64]) {
        self.contacts.keep_shape(wheel, x, shape);
    }

    fn wheel_count(&self) -> usize {
        self.positions.len()
    }

    #[inline(always)]
    fn wheel_positions(&self, time: f64, positions: &mut [f64]) {
        let tau = time - self.step_start;
        for (x, signal) in positions.iter_mut().zip(&self.positions) {
            *x = self.window.local(signal.at(tau));
        }
    }

    #[inline(always)]
    fn wheel_contact_forces(
        &mut self,
        time: f64,
        _explicit: &[f64],
        rail: &[f64],
        _explicit_rate: &mut [f64],
        forces: &mut [f64],
    ) {
        let tau = time - self.step_start;
        let hertz = self.contacts.hertz_coefficient;
        for (j, force) in forces.iter_mut().enumerate() {
            let eta = self.rail_top.eta(self.positions[j].at(tau));
            let tread = self.tread[j].at(tau) + self.tread_offset[j] - eta;
            *force = hertz_force(hertz, tread - rail[j]);
        }
    }
}

/// The track (with the contact springs) on its own, with any number of wheel ports.
#[derive(Debug, Clone)]
pub struct TrackSubsystem {
    equations: TrackEquations,
    trajectory: Trajectory<TrackScheme>,
    /// Inputs at the current instant.
    tread_now: Vec<f64>,
    positions_now: Vec<f64>,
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
        Self::with_ports(
            track_params,
            contact,
            solver,
            &static_loads,
            &positions,
            speed,
            tread_datum.as_ref().map(|datum| datum.as_slice()),
        )
    }

    /// As `new`, with one wheel port per entry of `static_loads` and `positions` (on the line;
    /// a vehicle's wheels front to rear: the window follows the mean of the first and the last
    /// port), and `tread_datum` one value per port.
    pub fn with_ports(
        track_params: &TrackParams,
        contact: &ContactParams,
        solver: &SolverParams,
        static_loads: &[f64],
        positions: &[f64],
        speed: f64,
        tread_datum: Option<&[f64]>,
    ) -> Result<Self, ModelError> {
        track_params.validate()?;
        params::validate_hertz_coefficient(contact.hertz_coefficient)?;
        solver.validate(track_params)?;
        let max_step = solver.max_step;
        let ports = positions.len();
        if ports == 0
            || static_loads.len() != ports
            || tread_datum.is_some_and(|d| d.len() != ports)
        {
            return Err(ModelError::Input(format!(
                "one static load, position and tread datum per wheel port: got {} loads, {ports} \
                 positions and {} datum values",
                static_loads.len(),
                tread_datum.map_or(ports, <[f64]>::len)
            )));
        }
        for (j, load) in static_loads.iter().enumerate() {
            params::positive_at_most(
                &format!("wheel[{}].staticLoad", j + 1),
                *load,
                params::limits::WHEEL_LOAD,
                "N",
            )?;
        }
        check_speed(&InputSignal::held(speed), 0.0)?;
        let mut rail_top = RailTop::new(&track_params.profile)?;
        let low = positions.iter().copied().fold(f64::INFINITY, f64::min);
        let high = positions.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        rail_top.prepare(low, high);
        let mut track = Track::new(track_params);
        // On the line the window starts where the wheels are (at o = 0 when that holds them);
        // on a fixed rail they must be on it.
        let window = TrackWindow::around(track_params, positions);
        track.place_supports(window.offset());
        let local: Vec<f64> = positions.iter().map(|&x| window.local(x)).collect();
        check_on_track(0.0, &local, track.rail_length())?;
        let static_point_loads: Vec<(f64, f64)> = local
            .iter()
            .copied()
            .zip(static_loads.iter().copied())
            .collect();
        track.check_static(&static_point_loads)?;
        // The difference step of the moving start keeps clear of the supports for the port
        // nearest either end.
        let nearest = [
            local.iter().copied().fold(f64::MIN, f64::max),
            local.iter().copied().fold(f64::MAX, f64::min),
        ];
        let state = moving_start(speed, nearest, track.rail_length(), &[0], |shift| {
            let loads: Vec<(f64, f64)> = local
                .iter()
                .zip(static_loads)
                .map(|(&x, &load)| (x + shift, load))
                .collect();
            track.static_state(&loads)
        });
        let mut tread_offset = vec![0.0; ports];
        let mut tread_now = vec![0.0; ports];
        for j in 0..ports {
            let absolute = track.rail_displacement(&state, &track.mode_shape_at(local[j]))
                + rail_top.eta(positions[j])
                + hertz_compression(contact.hertz_coefficient, static_loads[j]);
            match tread_datum {
                Some(datum) => {
                    tread_offset[j] = absolute - datum[j];
                    tread_now[j] = datum[j];
                }
                None => tread_now[j] = absolute,
            }
        }
        let scheme = TrackScheme::new(solver.method, &track, 0, ports, max_step)?;
        Ok(TrackSubsystem {
            equations: TrackEquations {
                contacts: WheelRailContacts::new(
                    contact.hertz_coefficient,
                    track.mode_count(),
                    ports,
                ),
                track,
                tread: tread_now.iter().map(|&u| InputSignal::held(u)).collect(),
                positions: positions.iter().map(|&x| InputSignal::held(x)).collect(),
                tread_offset,
                rail_top,
                max_step,
                step_start: 0.0,
                window,
                local: vec![0.0; ports],
                absolute_tread: vec![0.0; ports],
                forces: vec![0.0; ports],
            },
            trajectory: Trajectory::new(state, max_step, scheme),
            tread_now,
            positions_now: positions.to_vec(),
        })
    }

    /// What the rail-top profile asked to be logged once since the last call (a measured file
    /// that does not cover the wheels: η is zero beyond it).
    pub fn take_profile_notice(&mut self) -> Option<String> {
        self.equations.rail_top.take_notice().map(|n| n.to_string())
    }

    /// Number of wheel ports.
    pub fn port_count(&self) -> usize {
        self.positions_now.len()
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

    /// Every port's absolute tread displacement of the static equilibrium at the start: what a
    /// vehicle model coupled in absolute coordinates should start from.
    pub fn port_static_tread(&self) -> Vec<f64> {
        self.tread_now
            .iter()
            .zip(&self.equations.tread_offset)
            .map(|(u, offset)| u + offset)
            .collect()
    }

    /// The absolute tread displacement of the static equilibrium at the start, per wheel, and
    /// its rate in the moving start: what a vehicle model coupled in absolute coordinates
    /// should start from (the first two ports).
    pub fn static_tread(&self) -> [f64; 2] {
        first_two(&self.port_static_tread())
    }

    /// Every port's rate of the tread displacement that keeps the static contact compression
    /// at `speed`: `d/dt w_r(x_j(t)) = ∂w_r/∂t + v·∂w_r/∂x`.
    pub fn port_static_tread_rates(&self, speed: f64) -> Vec<f64> {
        let slope = self.port_rail_slopes_at(&self.positions_now);
        self.positions_now
            .iter()
            .zip(slope)
            .map(|(&x, slope)| {
                let eta_slope = self.equations.rail_top.slope(x);
                self.rail_velocity_at(x) + speed * (slope + eta_slope)
            })
            .collect()
    }

    /// Rate of the tread displacement that keeps the static contact compression at `speed`:
    /// `d/dt w_r(x_j(t)) = ∂w_r/∂t + v·∂w_r/∂x` (the wheel rates of a quasi-static start; the
    /// first two ports).
    pub fn static_tread_rates(&self, speed: f64) -> [f64; 2] {
        first_two(&self.port_static_tread_rates(speed))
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

    /// Advances to `end` with the tread displacements and wheel positions (on the line, one
    /// per port) given as signals; the travelling window follows the wheels, also when the
    /// position inputs jumped since the last step. On a fixed rail a wheel that would pass a
    /// rail support stops the run there (`Advanced::RailEnd`). On error nothing changes.
    pub fn advance(
        &mut self,
        end: f64,
        tread: impl AsRef<[InputSignal]>,
        positions: impl AsRef<[InputSignal]>,
    ) -> Result<Advanced, ModelError> {
        let (tread, positions) = (tread.as_ref(), positions.as_ref());
        let ports = self.port_count();
        let span = self.trajectory.span_to(end)?;
        // The support defects where the window is (also after a restored state).
        let eq = &mut self.equations;
        eq.track.place_supports(eq.window.offset());
        if tread.len() != ports || positions.len() != ports {
            return Err(ModelError::Input(format!(
                "one tread displacement and position per wheel port: the track has {ports} \
                 ports, got {} and {}",
                tread.len(),
                positions.len()
            )));
        }
        for j in 0..ports {
            check_wheel_input(j + 1, "treadDisplacement", &tread[j], "m")?;
            check_wheel_input(j + 1, "position", &positions[j], "m")?;
        }
        let rail_end = self.equations.window.rail_end_within(
            span,
            self.trajectory.max_step(),
            ports,
            |tau, j| positions[j].at(tau),
        );
        let start = self.time();
        let target = rail_end.map_or(end, |stop| start + stop.tau);
        // The inputs may have moved the wheels since the last step: the window follows first
        // (kept transactional: the state and the window come back if the step fails).
        let saved_window = self.equations.window.clone();
        let centre = 0.5 * (positions[0].value + positions[ports - 1].value);
        let saved_state = if saved_window.would_move(centre) {
            let state = self.trajectory.state().to_vec();
            let eq = &mut self.equations;
            eq.window
                .follow(&mut eq.track, self.trajectory.state_mut(), centre);
            Some(state)
        } else {
            None
        };
        self.equations.tread.copy_from_slice(tread);
        self.equations.positions.copy_from_slice(positions);
        self.equations.step_start = start;
        self.equations.prepare_rail_top(start);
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
        for j in 0..ports {
            self.tread_now[j] = tread[j].at(tau);
            self.positions_now[j] = positions[j].at(tau);
        }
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
    /// datum offset, the window and the state vector. For `n` ports its header holds `3n + 4`
    /// values (10 for two).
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
        let n = self.port_count();
        let header = 3 * n + 4;
        let state = check_dynamic_state(
            self.trajectory.path(),
            values,
            header,
            self.trajectory.state().len(),
        )?;
        let window = &values[3 * n + 1..header];
        self.equations
            .window
            .restore(window[0], (window[1], window[2]))?;
        self.trajectory.set_time(values[0]);
        self.tread_now.copy_from_slice(&values[1..1 + n]);
        self.positions_now
            .copy_from_slice(&values[1 + n..1 + 2 * n]);
        self.equations
            .tread_offset
            .copy_from_slice(&values[1 + 2 * n..1 + 3 * n]);
        self.equations.step_start = values[0];
        self.trajectory.state_mut().copy_from_slice(state);
        Ok(())
    }

    /// Sets the inputs of the current instant (the contact forces react to them at once; the
    /// first two ports).
    pub fn set_inputs(&mut self, tread: [f64; 2], positions: [f64; 2]) {
        self.set_port_inputs(&tread, &positions);
    }

    /// Sets the inputs of the current instant of as many ports as given (the contact forces
    /// react to them at once).
    pub fn set_port_inputs(&mut self, tread: &[f64], positions: &[f64]) {
        for (now, &u) in self.tread_now.iter_mut().zip(tread) {
            *now = u;
        }
        for (now, &x) in self.positions_now.iter_mut().zip(positions) {
            *now = x;
        }
    }

    /// Every port's position at the current instant.
    pub fn port_positions(&self) -> &[f64] {
        &self.positions_now
    }

    /// The first two ports' positions.
    pub fn positions(&self) -> [f64; 2] {
        first_two(&self.positions_now)
    }

    /// Rail displacement at the given wheel positions (one per port, or fewer).
    pub fn port_rail_displacements_at(&self, positions: &[f64]) -> Vec<f64> {
        let eq = &self.equations;
        positions
            .iter()
            .enumerate()
            .map(|(j, &x)| {
                if !eq.window.holds(x) {
                    return 0.0; // off the window the rail is at rest
                }
                let local = eq.window.local(x);
                eq.contacts
                    .rail_displacement(&eq.track, self.trajectory.state(), j, local)
            })
            .collect()
    }

    /// Rail displacement at the given wheel positions (the first two ports).
    pub fn rail_displacements_at(&self, positions: [f64; 2]) -> [f64; 2] {
        first_two(&self.port_rail_displacements_at(&positions))
    }

    fn compressions(&self, tread: &[f64], positions: &[f64]) -> Vec<f64> {
        let rail = self.port_rail_displacements_at(positions);
        let eq = &self.equations;
        tread
            .iter()
            .zip(&eq.tread_offset)
            .zip(positions)
            .zip(rail)
            .map(|(((u, offset), &x), rail)| u + offset - eq.rail_top.eta(x) - rail)
            .collect()
    }

    /// `dη/dx` at each given line position.
    pub fn rail_profile_slopes_at(&self, positions: &[f64]) -> Vec<f64> {
        let eq = &self.equations;
        positions.iter().map(|&x| eq.rail_top.slope(x)).collect()
    }

    /// `η(x)` (m, positive down) at each given line position (MODEL.md "Real track").
    pub fn rail_profile_at(&self, positions: &[f64]) -> Vec<f64> {
        let eq = &self.equations;
        positions.iter().map(|&x| eq.rail_top.eta(x)).collect()
    }

    /// Every port's contact force at the current state and inputs.
    pub fn port_contact_forces(&self) -> Vec<f64> {
        self.port_contact_forces_at(&self.tread_now, &self.positions_now)
    }

    /// Contact forces at the current state and inputs (the first two ports).
    pub fn contact_forces(&self) -> [f64; 2] {
        first_two(&self.port_contact_forces())
    }

    /// Contact forces at the current state for the given inputs (direct feedthrough), one per
    /// port given.
    pub fn port_contact_forces_at(&self, tread: &[f64], positions: &[f64]) -> Vec<f64> {
        let ch = self.equations.contacts.hertz_coefficient;
        self.compressions(tread, positions)
            .into_iter()
            .map(|c| hertz_force(ch, c))
            .collect()
    }

    /// Contact forces at the current state for the given inputs (direct feedthrough; the first
    /// two ports).
    pub fn contact_forces_at(&self, tread: [f64; 2], positions: [f64; 2]) -> [f64; 2] {
        first_two(&self.port_contact_forces_at(&tread, &positions))
    }

    /// Contact force and rail displacement under each port for the given inputs.
    pub fn port_contact_outputs_at(&self, tread: &[f64], positions: &[f64]) -> Vec<ContactOutputs> {
        let forces = self.port_contact_forces_at(tread, positions);
        let rail = self.port_rail_displacements_at(positions);
        let profile = self.rail_profile_at(positions);
        forces
            .into_iter()
            .zip(rail)
            .zip(profile)
            .map(
                |((contact_force, rail_displacement), rail_profile)| ContactOutputs {
                    contact_force,
                    rail_displacement,
                    rail_profile,
                },
            )
            .collect()
    }

    /// Contact force and rail displacement under each wheel for the given inputs (the first
    /// two ports).
    pub fn contact_outputs_at(&self, tread: [f64; 2], positions: [f64; 2]) -> [ContactOutputs; 2] {
        let outputs = self.port_contact_outputs_at(&tread, &positions);
        [0, 1].map(|j| outputs.get(j).copied().unwrap_or_default())
    }

    /// `∂P_j/∂u_j`: the contact stiffness (the only direct dependence of a contact force on
    /// the tread inputs; the first two ports).
    pub fn contact_stiffness(&self) -> [f64; 2] {
        first_two(&self.port_contact_stiffness_at(&self.tread_now, &self.positions_now))
    }

    /// `∂P_j/∂u_j` for the given inputs (the first two ports).
    pub fn contact_stiffness_at(&self, tread: [f64; 2], positions: [f64; 2]) -> [f64; 2] {
        first_two(&self.port_contact_stiffness_at(&tread, &positions))
    }

    /// `∂P_j/∂u_j` of every port given, for the given inputs.
    pub fn port_contact_stiffness_at(&self, tread: &[f64], positions: &[f64]) -> Vec<f64> {
        let ch = self.equations.contacts.hertz_coefficient;
        self.compressions(tread, positions)
            .into_iter()
            .map(|c| hertz_stiffness(ch, c))
            .collect()
    }

    /// `∂w_r/∂x` under each wheel (the first two ports).
    pub fn rail_slopes(&self) -> [f64; 2] {
        first_two(&self.port_rail_slopes_at(&self.positions_now))
    }

    /// `∂w_r/∂x` at the given wheel positions (the first two ports).
    pub fn rail_slopes_at(&self, positions: [f64; 2]) -> [f64; 2] {
        first_two(&self.port_rail_slopes_at(&positions))
    }

    /// `∂w_r/∂x` at the given wheel positions (any number).
    pub fn port_rail_slopes_at(&self, positions: &[f64]) -> Vec<f64> {
        let (track, window) = (&self.equations.track, &self.equations.window);
        let mut slope_shape = vec![0.0; track.mode_count()];
        positions
            .iter()
            .map(|&x| {
                if !window.holds(x) {
                    return 0.0;
                }
                track.mode_slope(window.local(x), &mut slope_shape);
                track.rail_displacement(self.trajectory.state(), &slope_shape)
            })
            .collect()
    }

    /// `dP_j/dt = k_H·(u̇_j − ∂w_r/∂t − v·∂w_r/∂x)` for given tread velocities (one per port)
    /// and speed.
    pub fn port_contact_force_rates(&self, tread_rates: &[f64], speed: f64) -> Vec<f64> {
        let k = self.port_contact_stiffness_at(&self.tread_now, &self.positions_now);
        let slope = self.port_rail_slopes_at(&self.positions_now);
        tread_rates
            .iter()
            .enumerate()
            .map(|(j, &rate)| {
                let x = self.positions_now[j];
                let rail_rate = self.rail_velocity_at(x);
                let eta_slope = self.equations.rail_top.slope(x);
                k[j] * (rate - rail_rate - speed * (slope[j] + eta_slope))
            })
            .collect()
    }

    /// `dP_j/dt = k_H·(u̇_j − ∂w_r/∂t − v·∂w_r/∂x)` for given tread and wheel velocities (the
    /// first two ports).
    pub fn contact_force_rates(&self, tread_rates: [f64; 2], speed: f64) -> [f64; 2] {
        first_two(&self.port_contact_force_rates(&tread_rates, speed))
    }
}

/// The first two values (a port list of fewer gives 0 for the missing ones).
fn first_two(values: &[f64]) -> [f64; 2] {
    [
        values.first().copied().unwrap_or(0.0),
        values.get(1).copied().unwrap_or(0.0),
    ]
}
