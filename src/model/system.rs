//! The monolithic model: vehicle, track and contact in one right-hand side (the reference).
//!
//! State layout: the 10 vehicle states, then the track state. The rolled distance `s` is not
//! integrated: within a call of `advance` it is the exact integral of the speed polynomial,
//! so every RK4 stage at the same instant sees bit-identical wheel positions (and reuses the
//! mode shapes computed there).

use super::contact::{hertz_compression, hertz_force};
use super::defects::WheelProfile;
use super::error::ModelError;
use super::integrator::{integrate, InputSignal, OdeSystem, Rk4};
use super::outputs::{BodyOutputs, Outputs, WheelOutputs};
use super::params::Parameters;
use super::track::{PointLoad, SleeperProbe, SleeperResponse, Track};
use super::vehicle::{Vehicle, BOGIE, CAR_BODY, PITCH, RATES, VEHICLE_STATES, WHEEL};

pub(crate) const VEHICLE: usize = 0;
pub(crate) const TRACK: usize = VEHICLE + VEHICLE_STATES;

/// Largest wheel displacement taken as physical (m): beyond it the run has diverged.
pub const ABSURD_DISPLACEMENT: f64 = 1.0;

/// Step used for the central difference of the quasi-static moving start (m).
const MOVING_START_STEP: f64 = 1e-4;

/// Mode shapes at the last two positions of one wheel: RK4 evaluates each position twice
/// (stages 2 and 3) and the end of one step is the start of the next.
#[derive(Debug, Clone)]
pub(crate) struct ModeShapeCache {
    positions: [f64; 2],
    shapes: [Vec<f64>; 2],
    newest: usize,
}

impl ModeShapeCache {
    pub(crate) fn new(modes: usize) -> Self {
        ModeShapeCache {
            positions: [f64::NAN; 2],
            shapes: [vec![0.0; modes], vec![0.0; modes]],
            newest: 0,
        }
    }

    /// Index of the slot holding the shape at `x`, computing it if needed.
    #[inline(always)]
    pub(crate) fn slot(&mut self, track: &Track, x: f64) -> usize {
        for slot in 0..2 {
            if self.positions[slot].to_bits() == x.to_bits() {
                return slot;
            }
        }
        let slot = 1 - self.newest;
        track.mode_shape(x, &mut self.shapes[slot]);
        self.positions[slot] = x;
        self.newest = slot;
        slot
    }

    /// The shape at `x` if it is cached.
    pub(crate) fn find(&self, x: f64) -> Option<&[f64]> {
        (0..2)
            .find(|&slot| self.positions[slot].to_bits() == x.to_bits())
            .map(|slot| self.shapes[slot].as_slice())
    }

    pub(crate) fn shape(&self, slot: usize) -> &[f64] {
        &self.shapes[slot]
    }
}

/// The two wheel–rail contacts acting on the track: the Hertz law at each wheel and the
/// moving point loads it puts on the rail (MODEL.md "Wheel–rail contact"), shared by the
/// monolithic model and the track subsystem.
#[derive(Debug, Clone)]
pub(crate) struct WheelRailContacts {
    pub(crate) hertz_coefficient: f64,
    shapes: [ModeShapeCache; 2],
}

impl WheelRailContacts {
    pub(crate) fn new(hertz_coefficient: f64, modes: usize) -> Self {
        WheelRailContacts {
            hertz_coefficient,
            shapes: [ModeShapeCache::new(modes), ModeShapeCache::new(modes)],
        }
    }

    /// The contact forces for wheel treads at `tread` (wheel centre minus defect depth) over
    /// `positions`, and the track's rate of change under them into `track_rate`.
    #[inline(always)]
    pub(crate) fn track_derivative(
        &mut self,
        track: &mut Track,
        track_state: &[f64],
        positions: [f64; 2],
        tread: [f64; 2],
        track_rate: &mut [f64],
    ) -> [f64; 2] {
        let slots = [
            self.shapes[0].slot(track, positions[0]),
            self.shapes[1].slot(track, positions[1]),
        ];
        let mut forces = [0.0; 2];
        for j in 0..2 {
            let rail = track.rail_displacement(track_state, self.shapes[j].shape(slots[j]));
            forces[j] = hertz_force(self.hertz_coefficient, tread[j] - rail);
        }
        let loads = [
            PointLoad {
                force: forces[0],
                shape: self.shapes[0].shape(slots[0]),
            },
            PointLoad {
                force: forces[1],
                shape: self.shapes[1].shape(slots[1]),
            },
        ];
        track.derivative(track_state, &loads, track_rate);
        forces
    }

    /// `w_r(x)` under wheel `wheel` at `x`, from the cached mode shape when there is one.
    pub(crate) fn rail_displacement(
        &self,
        track: &Track,
        track_state: &[f64],
        wheel: usize,
        x: f64,
    ) -> f64 {
        match self.shapes.get(wheel).and_then(|cache| cache.find(x)) {
            Some(shape) => track.rail_displacement(track_state, shape),
            None => track.rail_displacement(track_state, &track.mode_shape_at(x)),
        }
    }
}

/// The coupled right-hand side.
#[derive(Debug, Clone)]
struct CoupledSystem {
    vehicle: Vehicle,
    track: Track,
    contacts: WheelRailContacts,
    profiles: [WheelProfile; 2],
    initial_position: f64,
    wheelbase: f64,
    /// Speed over the current call of `advance`, its start time and the distance rolled then.
    speed: InputSignal,
    step_start: f64,
    rolled_start: f64,
}

impl CoupledSystem {
    /// `s(t) = s(t₀) + ∫ v dt` (MODEL.md "Wheel–rail contact").
    fn rolled_at(&self, time: f64) -> f64 {
        self.rolled_start + self.speed.integral(time - self.step_start)
    }

    fn positions(&self, rolled: f64) -> [f64; 2] {
        let front = self.initial_position + rolled;
        [front, front - self.wheelbase]
    }

    /// Static state with the front wheel at `front` after rolling `rolled` (MODEL.md "Initial
    /// state"): the wheel loads follow from the vehicle's statics, the track is linear, and the
    /// Hertz law is inverted exactly, so the equilibrium holds to round-off.
    fn static_state(&self, front: f64, rolled: f64) -> Vec<f64> {
        let loads = self.vehicle.static_wheel_loads();
        let positions = [front, front - self.wheelbase];
        let track_state = self
            .track
            .static_state(&[(positions[0], loads[0]), (positions[1], loads[1])]);
        let mut centres = [0.0; 2];
        for j in 0..2 {
            let shape = self.track.mode_shape_at(positions[j]);
            centres[j] = self.track.rail_displacement(&track_state, &shape)
                + self.profiles[j].depth(rolled)
                + hertz_compression(self.contacts.hertz_coefficient, loads[j]);
        }
        let mut state = Vec::with_capacity(TRACK + track_state.len());
        state.extend_from_slice(&self.vehicle.static_state(centres));
        state.extend_from_slice(&track_state);
        state
    }
}

impl OdeSystem for CoupledSystem {
    #[inline(always)]
    fn derivative(&mut self, time: f64, state: &[f64], rate: &mut [f64]) {
        let rolled = self.rolled_at(time);
        let positions = self.positions(rolled);
        let (vehicle_state, track_state) = state.split_at(VEHICLE_STATES);
        let tread = [
            vehicle_state[WHEEL[0]] - self.profiles[0].depth(rolled),
            vehicle_state[WHEEL[1]] - self.profiles[1].depth(rolled),
        ];
        let (vehicle_rate, track_rate) = rate.split_at_mut(VEHICLE_STATES);
        let forces = self.contacts.track_derivative(
            &mut self.track,
            track_state,
            positions,
            tread,
            track_rate,
        );
        self.vehicle.derivative(vehicle_state, forces, vehicle_rate);
    }
}

/// The monolithic model with its state and clock.
#[derive(Debug, Clone)]
pub struct Monolithic {
    system: CoupledSystem,
    state: Vec<f64>,
    time: f64,
    stepper: Rk4,
    max_step: f64,
    speed: f64,
    /// The state at the start of `advance`, restored if the call fails.
    backup: Vec<f64>,
}

impl Monolithic {
    /// Validates `params` and sets up the initial state of MODEL.md: static equilibrium at
    /// `x_0` with the rates of the quasi-static moving start at `params.speed`.
    pub fn new(params: &Parameters) -> Result<Self, ModelError> {
        params.validate()?;
        let track = Track::new(&params.track);
        let modes = track.mode_count();
        let system = CoupledSystem {
            vehicle: Vehicle::new(&params.vehicle),
            contacts: WheelRailContacts::new(params.contact.hertz_coefficient, modes),
            profiles: [
                WheelProfile::new(&params.wheel_flats[0], params.vehicle.wheel_radius),
                WheelProfile::new(&params.wheel_flats[1], params.vehicle.wheel_radius),
            ],
            initial_position: params.vehicle.initial_position,
            wheelbase: params.vehicle.wheelbase(),
            speed: InputSignal::held(params.speed),
            step_start: 0.0,
            rolled_start: 0.0,
            track,
        };
        let state = moving_start(&system, params.speed);
        let len = state.len();
        Ok(Monolithic {
            system,
            state,
            time: 0.0,
            stepper: Rk4::new(len),
            max_step: params.solver.max_step,
            speed: params.speed,
            backup: Vec::with_capacity(len),
        })
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn state(&self) -> &[f64] {
        &self.state
    }

    pub fn track(&self) -> &Track {
        &self.system.track
    }

    /// Current speed (m/s): the speed signal at the end of the last step.
    pub fn speed(&self) -> f64 {
        self.speed
    }

    pub fn max_step(&self) -> f64 {
        self.max_step
    }

    /// Replaces the state (same layout and length as `state()`), e.g. to start off equilibrium.
    pub fn set_state(&mut self, state: &[f64]) -> Result<(), ModelError> {
        if state.len() != self.state.len() || !all_finite(state) {
            return Err(ModelError::Input(format!(
                "a state must hold {} finite values, got {}",
                self.state.len(),
                state.len()
            )));
        }
        self.state.copy_from_slice(state);
        Ok(())
    }

    /// Everything that changes during a run: time, rolled distance, speed and the state vector
    /// (the parameters and caches are not part of it).
    pub fn dynamic_state(&self) -> Vec<f64> {
        let mut values = vec![self.time, self.system.rolled_start, self.speed];
        values.extend_from_slice(&self.state);
        values
    }

    /// Restores what `dynamic_state` returned on a model built from the same parameters, so the
    /// run continues bit-identically (nothing changes on error).
    pub fn restore_dynamic_state(&mut self, values: &[f64]) -> Result<(), ModelError> {
        let state = check_dynamic_state(values, 3, self.state.len())?;
        self.time = values[0];
        self.system.rolled_start = values[1];
        self.speed = values[2];
        self.system.step_start = self.time;
        self.system.speed = InputSignal::held(self.speed);
        self.state.copy_from_slice(state);
        Ok(())
    }

    /// Right-hand side at the current state (accelerations etc.), for checks.
    pub fn derivative(&mut self) -> Vec<f64> {
        let mut rate = vec![0.0; self.state.len()];
        self.system.derivative(self.time, &self.state, &mut rate);
        rate
    }

    /// Advances to `end` with the speed `speed` (a polynomial in the time since now), in RK4
    /// steps of at most `max_step`. On error (bad input, a wheel that would leave the track,
    /// divergence) the model is left as it was before the call.
    pub fn advance(&mut self, end: f64, speed: InputSignal) -> Result<(), ModelError> {
        let span = check_span(self.time, end, self.max_step)?;
        check_speed(&speed, span)?;
        let rail_length = self.system.track.rail_length();
        let end_positions = self
            .system
            .positions(self.system.rolled_start + speed.integral(span));
        check_on_track(end, end_positions, rail_length)?;
        self.system.speed = speed;
        self.backup.clear();
        self.backup.extend_from_slice(&self.state);
        let (mut time, max_step) = (self.time, self.max_step);
        let result = integrate(
            &mut self.stepper,
            &mut self.system,
            &mut time,
            &mut self.state,
            end,
            max_step,
            |t, state| check_finite(t, state, VEHICLE + WHEEL[0], VEHICLE + WHEEL[1]),
        );
        if result.is_err() {
            // A failed call leaves the model where it was (the host may retry or roll back).
            self.state.copy_from_slice(&self.backup);
            self.system.speed = InputSignal::held(self.speed);
            return result;
        }
        self.system.rolled_start = self.system.rolled_at(time);
        self.system.step_start = time;
        self.speed = speed.at(time - self.time);
        self.system.speed = InputSignal::held(self.speed);
        self.time = time;
        Ok(())
    }

    /// Every wheel and body quantity at the current instant.
    pub fn outputs(&self) -> Outputs {
        let sys = &self.system;
        let rolled = sys.rolled_start;
        let positions = sys.positions(rolled);
        let (vehicle_state, track_state) = self.state.split_at(VEHICLE_STATES);
        let bearing = sys.vehicle.suspension_forces(vehicle_state).bearing;
        let mut wheels = [WheelOutputs::default(); 2];
        for j in 0..2 {
            let rail = sys
                .contacts
                .rail_displacement(&sys.track, track_state, j, positions[j]);
            let flat_depth = sys.profiles[j].depth(rolled);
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
            };
        }
        Outputs {
            wheels,
            body: body_outputs(vehicle_state),
        }
    }

    /// A probe for sleeper `sleeper` (1-based).
    pub fn sleeper_probe(&self, sleeper: usize) -> Result<SleeperProbe, ModelError> {
        self.system.track.sleeper_probe(sleeper).ok_or_else(|| {
            ModelError::Input(format!(
                "sleeper {sleeper} does not exist (the track has sleepers 1 to {})",
                self.system.track.sleeper_count()
            ))
        })
    }

    /// Pad and ballast forces and displacements at the probed sleeper.
    pub fn sleeper_response(&self, probe: &SleeperProbe) -> SleeperResponse {
        self.system
            .track
            .sleeper_response(&self.state[TRACK..], probe)
    }
}

pub(crate) fn body_outputs(vehicle_state: &[f64]) -> BodyOutputs {
    BodyOutputs {
        car_body_displacement: vehicle_state[CAR_BODY],
        bogie_displacement: vehicle_state[BOGIE],
        bogie_pitch: vehicle_state[PITCH],
    }
}

/// MODEL.md "Initial state": `y(0)` static, `ẏ(0) = v·∂y_static/∂x_0` by a central difference
/// of two static solves (the flat rolls along with the shift: `s = ±ε`).
fn moving_start(system: &CoupledSystem, speed: f64) -> Vec<f64> {
    let x0 = system.initial_position;
    let mut state = system.static_state(x0, 0.0);
    if speed == 0.0 {
        return state;
    }
    let margin = (x0 - system.wheelbase).min(system.track.rail_length() - x0);
    let eps = MOVING_START_STEP.min(0.5 * margin);
    let ahead = system.static_state(x0 + eps, eps);
    let behind = system.static_state(x0 - eps, -eps);
    let vehicle_rates = VEHICLE + RATES;
    for i in 0..RATES {
        state[vehicle_rates + i] = speed * (ahead[VEHICLE + i] - behind[VEHICLE + i]) / (2.0 * eps);
    }
    let positions = (state.len() - TRACK) / 2;
    for i in 0..positions {
        state[TRACK + positions + i] = speed * (ahead[TRACK + i] - behind[TRACK + i]) / (2.0 * eps);
    }
    state
}

/// Most RK4 steps one call may take: 10⁷ steps (about 20 s of computing, 780 s simulated at
/// 78 µs). A longer call is refused at once instead of hanging its host.
pub const MAX_STEPS_PER_CALL: f64 = 1e7;

/// The span from `time` to `end`, if it is a forward span the integrator can cover.
pub(crate) fn check_span(time: f64, end: f64, max_step: f64) -> Result<f64, ModelError> {
    let span = end - time;
    if !(end.is_finite() && span >= 0.0) {
        return Err(ModelError::Input(format!(
            "cannot advance from t = {time} s to t = {end} s"
        )));
    }
    if span / max_step > MAX_STEPS_PER_CALL {
        return Err(ModelError::Input(format!(
            "a step of {span} s needs {:.3e} RK4 steps of at most solver.maxStep = {max_step} s; \
             at most {MAX_STEPS_PER_CALL:e} are taken in one call: use shorter communication steps",
            (span / max_step).ceil()
        )));
    }
    Ok(span)
}

pub(crate) fn check_speed(speed: &InputSignal, span: f64) -> Result<(), ModelError> {
    if !speed.is_finite() {
        return Err(ModelError::Input(format!(
            "speed must be finite, got {} m/s (rate {}, {})",
            speed.value, speed.first, speed.second
        )));
    }
    let end_speed = speed.at(span);
    if speed.value < 0.0 || end_speed < 0.0 {
        return Err(ModelError::Input(format!(
            "speed must not be negative (the vehicle runs towards +x), got {} m/s at the start \
             and {end_speed} m/s at the end of the step",
            speed.value
        )));
    }
    Ok(())
}

pub(crate) fn check_on_track(
    time: f64,
    positions: [f64; 2],
    rail_length: f64,
) -> Result<(), ModelError> {
    for (j, &x) in positions.iter().enumerate() {
        if !(x > 0.0 && x < rail_length) {
            return Err(ModelError::LeftTrack {
                time,
                wheel: j + 1,
                position: x,
                rail_length,
            });
        }
    }
    Ok(())
}

/// Every state value finite and the wheel displacements physical.
pub(crate) fn check_finite(
    time: f64,
    state: &[f64],
    front_wheel: usize,
    rear_wheel: usize,
) -> Result<(), ModelError> {
    if !all_finite(state) {
        return Err(ModelError::Diverged {
            time,
            what: "a state became NaN or infinite".into(),
        });
    }
    for index in [front_wheel, rear_wheel] {
        if state[index].abs() > ABSURD_DISPLACEMENT {
            return Err(ModelError::Diverged {
                time,
                what: format!("a wheel moved {:.3} m", state[index]),
            });
        }
    }
    Ok(())
}

/// `0·v` is 0 for a finite `v` and NaN otherwise; summed in independent lanes this checks a
/// whole state at vector speed.
pub(crate) fn all_finite(values: &[f64]) -> bool {
    const LANES: usize = 8;
    let mut lanes = [0.0; LANES];
    let mut chunks = values.chunks_exact(LANES);
    for chunk in &mut chunks {
        for lane in 0..LANES {
            lanes[lane] += 0.0 * chunk[lane];
        }
    }
    let tail: f64 = chunks.remainder().iter().map(|v| 0.0 * v).sum();
    (lanes.iter().sum::<f64>() + tail) == 0.0
}

/// Splits a saved dynamic state into its `header` scalars and a state vector of `state_len`
/// values, checking the length and that every value is finite.
pub(crate) fn check_dynamic_state(
    values: &[f64],
    header: usize,
    state_len: usize,
) -> Result<&[f64], ModelError> {
    if values.len() != header + state_len {
        return Err(ModelError::Input(format!(
            "a saved state of this model holds {} values, got {}",
            header + state_len,
            values.len()
        )));
    }
    if !all_finite(values) {
        return Err(ModelError::Input(
            "a saved state holds a NaN or infinite value".into(),
        ));
    }
    Ok(&values[header..])
}
