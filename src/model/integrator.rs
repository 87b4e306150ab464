//! Time integration: the classical fourth-order Runge–Kutta scheme behind a small interface,
//! the sub-stepping that never exceeds `max_step` and lands exactly on the requested time, and
//! the transactional `Trajectory` every runner steps with.

use super::error::ModelError;
use super::exponential::{ContactForcing, ExponentialStepper};
use super::guards::{check_finite, check_span, Watched};
use super::simd::{self, CodePath, Kernel};

/// Input signals, where code written against this module finds them.
pub use super::signal::InputSignal;

/// A first-order system `ẏ = f(t, y)`. `&mut self` lets a system keep work space and caches.
pub trait OdeSystem {
    fn derivative(&mut self, time: f64, state: &[f64], rate: &mut [f64]);

    /// Called between two steps, after the step that ended at `time` passed its checks: an
    /// exact change of the state's coordinates the system may make there (the travelling
    /// window's shift, MODEL.md "Running any distance"). The default changes nothing.
    fn between_steps(&mut self, time: f64, state: &mut [f64]) {
        let _ = (time, state);
    }
}

/// One explicit step of a one-step scheme.
pub trait Stepper {
    fn step<S: OdeSystem>(&mut self, system: &mut S, time: f64, state: &mut [f64], step: f64);
}

/// Classical RK4 with its stage storage.
#[derive(Debug, Clone, Default)]
pub struct Rk4 {
    stage_rate: Vec<f64>,
    stage_state: Vec<f64>,
    increment: Vec<f64>,
    /// The code path the step is built for.
    path: CodePath,
}

impl Rk4 {
    /// RK4 for a state of `len` values, on the fastest code path this CPU has.
    pub fn new(len: usize) -> Self {
        Rk4::on(CodePath::detected(), len)
    }

    /// RK4 on the baseline code path only (to check that every path gives the same bits).
    pub fn baseline(len: usize) -> Self {
        Rk4::on(CodePath::baseline(), len)
    }

    fn on(path: CodePath, len: usize) -> Self {
        Rk4 {
            stage_rate: vec![0.0; len],
            stage_state: vec![0.0; len],
            increment: vec![0.0; len],
            path,
        }
    }
}

impl Stepper for Rk4 {
    fn step<S: OdeSystem>(&mut self, system: &mut S, time: f64, state: &mut [f64], step: f64) {
        let path = self.path;
        simd::avx2(
            path,
            Rk4Step {
                rk4: self,
                system,
                time,
                state,
                step,
            },
        );
    }
}

/// One RK4 step as a kernel of `simd`: the AVX2 build has 4-wide vectors for the stage updates
/// and the track's block loops inlined into it, and rounds as the baseline build does.
struct Rk4Step<'a, S> {
    rk4: &'a mut Rk4,
    system: &'a mut S,
    time: f64,
    state: &'a mut [f64],
    step: f64,
}

impl<S: OdeSystem> Kernel for Rk4Step<'_, S> {
    type Output = ();

    #[inline(always)]
    fn run(self) {
        rk4_step(self.rk4, self.system, self.time, self.state, self.step);
    }
}

/// One classical RK4 step.
#[inline(always)]
fn rk4_step<S: OdeSystem>(rk4: &mut Rk4, system: &mut S, time: f64, state: &mut [f64], step: f64) {
    if rk4.stage_rate.len() != state.len() {
        // Keep the code path chosen for this stepper; only the storage changes.
        *rk4 = Rk4::on(rk4.path, state.len());
    }
    let half = 0.5 * step;
    let Rk4 {
        stage_rate: k,
        stage_state: y,
        increment: sum,
        ..
    } = rk4;
    // k1
    system.derivative(time, state, k);
    for (((sum, y), k), y0) in sum.iter_mut().zip(y.iter_mut()).zip(k.iter()).zip(&*state) {
        *sum = *k;
        *y = y0 + half * k;
    }
    // k2
    system.derivative(time + half, y, k);
    for (((sum, y), k), y0) in sum.iter_mut().zip(y.iter_mut()).zip(k.iter()).zip(&*state) {
        *sum += 2.0 * k;
        *y = y0 + half * k;
    }
    // k3
    system.derivative(time + half, y, k);
    for (((sum, y), k), y0) in sum.iter_mut().zip(y.iter_mut()).zip(k.iter()).zip(&*state) {
        *sum += 2.0 * k;
        *y = y0 + step * k;
    }
    // k4
    system.derivative(time + step, y, k);
    let sixth = step / 6.0;
    for ((y0, sum), k) in state.iter_mut().zip(sum.iter()).zip(k.iter()) {
        *y0 += sixth * (sum + k);
    }
}

/// Relative slack below which a remaining interval counts as zero, and above `max_step` by
/// which a last step may still be taken whole (round-off of `t + h` sums).
const TIME_SLACK: f64 = 1e-9;

/// Advances `state` from `*time` to exactly `end` in steps of at most `max_step` (the last one
/// shortened), calling `check` after every step; stops at the first error.
pub fn integrate<S, T, E>(
    stepper: &mut T,
    system: &mut S,
    time: &mut f64,
    state: &mut [f64],
    end: f64,
    max_step: f64,
    mut check: impl FnMut(f64, &[f64]) -> Result<(), E>,
) -> Result<(), E>
where
    S: OdeSystem,
    T: Stepper,
{
    loop {
        let remaining = end - *time;
        if remaining <= TIME_SLACK * max_step {
            *time = end;
            return Ok(());
        }
        let last = remaining <= max_step * (1.0 + TIME_SLACK);
        let step = if last { remaining } else { max_step };
        stepper.step(system, *time, state, step);
        *time = if last { end } else { *time + step };
        check(*time, state)?;
        system.between_steps(*time, state);
        if last {
            return Ok(());
        }
    }
}

/// A state vector with its clock, stepped as a transaction: a call of `advance` either reaches
/// its end with every step checked, or fails and leaves state and clock as they were (so a host
/// may retry or roll back, FMI 2.0 §4.2.2 `fmi2DoStep` returning `fmi2Error`). The runners of the
/// monolithic model and of both subsystems step through it.
#[derive(Debug, Clone)]
pub struct Trajectory {
    state: Vec<f64>,
    time: f64,
    stepper: Rk4,
    /// The exponential scheme (`solver.method = exponential`), which then replaces `stepper`
    /// for the systems that are a track with its contact forcing (`advance_track`).
    exponential: Option<Box<ExponentialStepper>>,
    max_step: f64,
    /// The state at the start of the running call, restored if it fails (kept to reuse its
    /// storage: no allocation per call).
    backup: Vec<f64>,
    /// The code path of the checks after every step.
    path: CodePath,
}

impl Trajectory {
    /// `state` at t = 0, stepped in RK4 steps of at most `max_step`.
    pub fn new(state: Vec<f64>, max_step: f64) -> Self {
        Trajectory {
            stepper: Rk4::new(state.len()),
            exponential: None,
            backup: Vec::with_capacity(state.len()),
            state,
            time: 0.0,
            max_step,
            path: CodePath::detected(),
        }
    }

    /// The same trajectory stepped by `exponential` where `advance_track` is used (`None`:
    /// RK4).
    pub fn with_exponential(mut self, exponential: Option<Box<ExponentialStepper>>) -> Self {
        self.exponential = exponential;
        self
    }

    pub fn state(&self) -> &[f64] {
        &self.state
    }

    /// The state, for a caller that replaces it whole (same length, checked by the caller).
    pub fn state_mut(&mut self) -> &mut [f64] {
        &mut self.state
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    pub fn max_step(&self) -> f64 {
        self.max_step
    }

    /// The code path of the checks (for a runner's own checks of a state).
    pub fn path(&self) -> CodePath {
        self.path
    }

    /// The span from now to `end`, if the integrator can cover it in one call.
    pub fn span_to(&self, end: f64) -> Result<f64, ModelError> {
        check_span(self.time, end, self.max_step)
    }

    /// Steps `system` from now to exactly `end`, checking after every step that the state is
    /// finite and the `watched` values physical. Returns the span covered; on error the state
    /// and the clock are those of the start of the call.
    pub fn advance<S: OdeSystem>(
        &mut self,
        system: &mut S,
        end: f64,
        watched: &[Watched],
    ) -> Result<f64, ModelError> {
        let (max_step, path) = (self.max_step, self.path);
        self.transaction(end, |stepper, _, time, state| {
            integrate(stepper, system, time, state, end, max_step, |t, state| {
                check_finite(path, t, state, watched)
            })
        })
    }

    /// As `advance`, for a system that holds a track: with the exponential scheme when the
    /// trajectory has one.
    pub fn advance_track<S: OdeSystem + ContactForcing>(
        &mut self,
        system: &mut S,
        end: f64,
        watched: &[Watched],
    ) -> Result<f64, ModelError> {
        let (max_step, path) = (self.max_step, self.path);
        self.transaction(end, |stepper, exponential, time, state| {
            let check = |t: f64, state: &[f64]| check_finite(path, t, state, watched);
            match exponential {
                Some(exponential) => {
                    exponential.integrate(system, time, state, end, max_step, check)
                }
                None => integrate(stepper, system, time, state, end, max_step, check),
            }
        })
    }

    /// The transaction around one call: `run` steps the state and the clock; on error both
    /// are put back.
    fn transaction(
        &mut self,
        end: f64,
        run: impl FnOnce(
            &mut Rk4,
            Option<&mut ExponentialStepper>,
            &mut f64,
            &mut [f64],
        ) -> Result<(), ModelError>,
    ) -> Result<f64, ModelError> {
        self.span_to(end)?;
        self.backup.clear();
        self.backup.extend_from_slice(&self.state);
        let (start, mut time) = (self.time, self.time);
        let result = run(
            &mut self.stepper,
            self.exponential.as_deref_mut(),
            &mut time,
            &mut self.state,
        );
        match result {
            Ok(()) => {
                self.time = time;
                Ok(time - start)
            }
            Err(error) => {
                self.state.copy_from_slice(&self.backup);
                Err(error)
            }
        }
    }
}
