//! The exponential integrator of one track and the explicit states beside it, as a `Stepper`.

use super::forcing::ContactForcing;
use super::layout::{Workspace, SHAPE_SLOTS};
use super::propagators::{PropagatorCache, Propagators};
use super::stages::exponential_step;
use crate::model::numerics::stepping::{equal_step_count, OdeSystem, Stepper, Steps};
use crate::model::simd::{self, CodePath, Kernel};
use crate::model::track::Track;

/// The exponential integrator of one track (and the explicit states beside it).
#[derive(Debug, Clone)]
pub struct ExponentialStepper {
    workspace: Workspace,
    cache: PropagatorCache,
}

impl ExponentialStepper {
    /// The integrator for `track`, with `explicit_len` explicit states before the track state,
    /// and its propagators for `step` computed at once. `Err` if they are not finite (track
    /// parameters beyond any physical meaning).
    pub fn new(track: &Track, explicit_len: usize, step: f64) -> Result<Self, String> {
        Self::with_wheels(track, explicit_len, 2, step)
    }

    /// As `new`, for `wheels` contact forces on the track (`ContactForcing::wheel_count`).
    pub fn with_wheels(
        track: &Track,
        explicit_len: usize,
        wheels: usize,
        step: f64,
    ) -> Result<Self, String> {
        let mut stepper = ExponentialStepper {
            workspace: Workspace::with_wheels(track, explicit_len, wheels, CodePath::detected()),
            cache: PropagatorCache::default(),
        };
        stepper.cache.get(&stepper.workspace.groups, step)?;
        Ok(stepper)
    }

    /// The same integrator on the baseline code path only (to check that both paths agree).
    pub fn baseline(mut self) -> Self {
        self.workspace.path = CodePath::baseline();
        self
    }

    fn step_with<S: ContactForcing>(
        &mut self,
        system: &mut S,
        propagators: &Propagators,
        time: f64,
        next: f64,
        state: &mut [f64],
    ) {
        let path = self.workspace.path;
        simd::avx2_fma(
            path,
            ExponentialStep {
                workspace: &mut self.workspace,
                system,
                propagators,
                time,
                next,
                state,
            },
        );
    }
}

/// The exponential scheme steps the explicit states and the track of a system that gives it
/// the contact forcing, in equal steps (the propagators depend on the step size, so a span
/// meets as few step sizes as it can).
impl<S: ContactForcing + OdeSystem> Stepper<S> for ExponentialStepper {
    fn step(&mut self, system: &mut S, time: f64, state: &mut [f64], step: f64) {
        self.step_between(system, time, time + step, state, step);
    }

    /// A step whose propagators cannot be made (not finite: `steps` refuses such a span
    /// before any step) leaves a NaN state, which the check after the step reports.
    fn step_between(&mut self, system: &mut S, time: f64, end: f64, state: &mut [f64], step: f64) {
        match self.cache.ready(&self.workspace.groups, step) {
            Ok(propagators) => self.step_with(system, &propagators, time, end, state),
            Err(_) => state.fill(f64::NAN),
        }
    }

    /// Equal steps, and their propagators made ready.
    fn steps(&mut self, span: f64, max_step: f64) -> Result<Steps, String> {
        let count = equal_step_count(span, max_step);
        let propagators = self.cache.get(&self.workspace.groups, span / count)?;
        // The step the propagators are for (`canonical_step`): the clocks of the steps are
        // `start + index·step` and the last one is the end. The track blocks are the same in
        // every window (a uniform line), so the propagators stay valid when the window moves;
        // the state is gathered afresh at every step and the mode shapes are cached by window
        // coordinate. `count` is at most MAX_STEPS_PER_CALL (checked by the caller's span check).
        Ok(Steps::Equal {
            count: count as u64,
            step: propagators.step,
        })
    }

    /// The shapes at the end, where the system's outputs read the rail (unless the window
    /// moved after the last step).
    fn after_span(&mut self, system: &mut S, time: f64) {
        let mut positions = std::mem::take(&mut self.workspace.positions[0]);
        positions.resize(system.wheel_count(), 0.0);
        system.wheel_positions(time, &mut positions);
        for (wheel, &x) in positions.iter().enumerate() {
            let Some(held) = self.workspace.shape_positions.get(wheel) else {
                continue;
            };
            if let Some(slot) = (0..3).find(|&s| held[s].to_bits() == x.to_bits()) {
                let shape = &self.workspace.modal_shapes[SHAPE_SLOTS * wheel + slot];
                system.keep_mode_shape(wheel, x, shape);
            }
        }
        self.workspace.positions[0] = positions;
    }
}

/// One step as a kernel of `simd` (built for AVX2 and FMA where the CPU has both).
struct ExponentialStep<'a, S> {
    workspace: &'a mut Workspace,
    system: &'a mut S,
    propagators: &'a Propagators,
    time: f64,
    next: f64,
    state: &'a mut [f64],
}

impl<S: ContactForcing> Kernel for ExponentialStep<'_, S> {
    type Output = ();

    #[inline(always)]
    fn run(self) {
        let ExponentialStep {
            workspace,
            system,
            propagators,
            time,
            next,
            state,
        } = self;
        exponential_step(workspace, system, propagators, time, next, state);
    }
}
