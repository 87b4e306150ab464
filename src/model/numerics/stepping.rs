//! The interface every time-stepping scheme of the model implements, and the one loop that
//! covers a span with its steps.

use crate::model::error::ModelError;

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

/// How `integrate` cuts a span into steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Steps {
    /// Steps of `max_step`, the last one shortened to land exactly on the end.
    AtMost,
    /// `count` equal steps of `step`: the clock of step `i` reads `start + i·step` and the last
    /// one lands exactly on the end (`step·count` is the span up to round-off).
    Equal { count: u64, step: f64 },
}

/// A one-step scheme for systems of type `S`: what `integrate` needs to step them.
pub trait Stepper<S: OdeSystem + ?Sized> {
    /// One step of length `step` from `time`.
    fn step(&mut self, system: &mut S, time: f64, state: &mut [f64], step: f64);

    /// The step `integrate` takes: of length `step` from `time`, on a clock that reads `end`
    /// after it (`time + step` up to round-off; exactly the end of the span on its last step).
    /// The default is `step`, whose stages read the clock at `time + c_i·step`.
    fn step_between(&mut self, system: &mut S, time: f64, end: f64, state: &mut [f64], step: f64) {
        let _ = end;
        self.step(system, time, state, step);
    }

    /// How a span of `span` (more than `TIME_SLACK·max_step`) is cut into steps of at most
    /// `max_step`; `Err` says why this scheme cannot step it. The default: `Steps::AtMost`.
    fn steps(&mut self, span: f64, max_step: f64) -> Result<Steps, String> {
        let _ = (span, max_step);
        Ok(Steps::AtMost)
    }

    /// Called after the last step of a span that ended at `time`. The default does nothing.
    fn after_span(&mut self, system: &mut S, time: f64) {
        let _ = (system, time);
    }
}

/// Relative slack below which a remaining interval counts as zero, and above `max_step` by
/// which a last step may still be taken whole (round-off of `t + h` sums).
pub(crate) const TIME_SLACK: f64 = 1e-9;

/// The fewest equal steps of at most `max_step` (up to `TIME_SLACK`) that cover `span`.
pub(crate) fn equal_step_count(span: f64, max_step: f64) -> f64 {
    (span / max_step * (1.0 - TIME_SLACK)).ceil().max(1.0)
}

/// Advances `state` from `*time` to exactly `end` in the steps of `stepper` (`Stepper::steps`),
/// none longer than `max_step`, calling `check` after every step and then letting the system
/// change its coordinates (`OdeSystem::between_steps`); stops at the first error. A scheme that
/// cannot step the span is refused as a divergence at `*time`.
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
    S: OdeSystem + ?Sized,
    T: Stepper<S> + ?Sized,
    E: From<ModelError>,
{
    let start = *time;
    let span = end - start;
    if span <= TIME_SLACK * max_step {
        *time = end;
        return Ok(());
    }
    let steps = stepper
        .steps(span, max_step)
        .map_err(|what| ModelError::Diverged { time: start, what })?;
    let mut taken = 0;
    while let Some((step, next)) = next_step(steps, start, *time, end, taken, max_step) {
        stepper.step_between(system, *time, next, state, step);
        *time = next;
        taken += 1;
        check(*time, state)?;
        system.between_steps(*time, state);
    }
    *time = end;
    stepper.after_span(system, end);
    Ok(())
}

/// The length and the end on the clock of the step after `taken` steps, now at `time`; `None`
/// once the span is covered.
#[inline(always)]
fn next_step(
    steps: Steps,
    start: f64,
    time: f64,
    end: f64,
    taken: u64,
    max_step: f64,
) -> Option<(f64, f64)> {
    match steps {
        Steps::AtMost => {
            let remaining = end - time;
            if remaining <= TIME_SLACK * max_step {
                return None;
            }
            Some(if remaining <= max_step * (1.0 + TIME_SLACK) {
                (remaining, end)
            } else {
                (max_step, time + max_step)
            })
        }
        Steps::Equal { count, step } => {
            let next = taken + 1;
            match next.cmp(&count) {
                std::cmp::Ordering::Less => Some((step, start + next as f64 * step)),
                std::cmp::Ordering::Equal => Some((step, end)),
                std::cmp::Ordering::Greater => None,
            }
        }
    }
}
