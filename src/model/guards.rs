//! The checks every runner makes before and while it steps: a forward span the integrator can
//! cover, a usable speed, wheels on the modelled rail, a finite and physical state, a saved
//! state of the right shape. Each names what it checks, so a refused call says which value was
//! wrong.

use super::error::ModelError;
use super::signal::InputSignal;
use super::simd::{self, CodePath, Kernel};

/// Largest displacement of a watched state value taken as physical (m): beyond it the run
/// has diverged.
pub const ABSURD_DISPLACEMENT: f64 = 1.0;

/// Most RK4 steps one call may take: 10⁷ steps (780 s simulated at 78 µs). A longer call is
/// refused at once instead of hanging its host.
pub const MAX_STEPS_PER_CALL: f64 = 1e7;

/// A state value watched for divergence, with the name a message gives it (a fixed text, or
/// one made for the wheel of a consist).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Watched<Name = &'static str> {
    pub index: usize,
    pub name: Name,
}

/// The span from `time` to `end`, if it is a forward span the integrator can cover.
pub fn check_span(time: f64, end: f64, max_step: f64) -> Result<f64, ModelError> {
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

/// A finite speed over a step. Any sign is fine: standstill and running backwards are part
/// of the model (MODEL.md "Wheel rotation"), so a polynomial that touches or crosses zero, or
/// ends at −1e-16 m/s after round-off, is never refused.
pub fn check_speed(speed: &InputSignal, span: f64) -> Result<(), ModelError> {
    if !speed.is_finite() || !speed.at(span).is_finite() {
        return Err(ModelError::Input(format!(
            "speed must be finite, got {} m/s (rate {}, {})",
            speed.value, speed.first, speed.second
        )));
    }
    Ok(())
}

/// The variable of input `input`: `wheel[j].{input}` for wheel `j` (1 or 2), else `input`.
/// The per-step checks call it only for a refusal, so that a step formats no string.
pub fn input_variable(wheel: Option<usize>, input: &str) -> String {
    match wheel {
        Some(wheel) => format!("wheel[{wheel}].{input}"),
        None => input.to_owned(),
    }
}

/// An input signal of wheel `wheel` (1 or 2) that is finite over the step; its variable and
/// `unit` go into the message.
pub fn check_wheel_input(
    wheel: usize,
    input: &str,
    signal: &InputSignal,
    unit: &str,
) -> Result<(), ModelError> {
    if signal.is_finite() {
        return Ok(());
    }
    Err(ModelError::Input(format!(
        "{} must be finite, got {} {unit}",
        input_variable(Some(wheel), input),
        signal.value
    )))
}

/// Every wheel strictly between the rail's simply supported ends at `time`.
pub fn check_on_track(time: f64, positions: &[f64], rail_length: f64) -> Result<(), ModelError> {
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

/// Every state value finite and each watched value within `ABSURD_DISPLACEMENT`.
pub fn check_finite<Name: std::fmt::Display>(
    path: CodePath,
    time: f64,
    state: &[f64],
    watched: &[Watched<Name>],
) -> Result<(), ModelError> {
    if !all_finite(path, state) {
        return Err(ModelError::Diverged {
            time,
            what: "a state became NaN or infinite".into(),
        });
    }
    for watch in watched {
        let value = state.get(watch.index).copied().unwrap_or(0.0);
        if value.abs() > ABSURD_DISPLACEMENT {
            return Err(ModelError::Diverged {
                time,
                what: format!("{} reached {value:.3} m", watch.name),
            });
        }
    }
    Ok(())
}

/// `0·v` is 0 for a finite `v` and NaN otherwise; summed in independent lanes this checks a
/// whole state at vector speed. It runs after every integration step (`check_finite`), so it is
/// built for `path` (AVX2 has twice the lanes of baseline x86-64's SSE2; the answer does not
/// depend on the order of the sums).
pub fn all_finite(path: CodePath, values: &[f64]) -> bool {
    simd::avx2(path, AllFinite(values))
}

/// `all_finite` as a kernel of `simd`.
struct AllFinite<'a>(&'a [f64]);

impl Kernel for AllFinite<'_> {
    type Output = bool;

    #[inline(always)]
    fn run(self) -> bool {
        all_finite_by_lanes(self.0)
    }
}

#[inline(always)]
fn all_finite_by_lanes(values: &[f64]) -> bool {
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
pub fn check_dynamic_state(
    path: CodePath,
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
    if !all_finite(path, values) {
        return Err(ModelError::Input(
            "a saved state holds a NaN or infinite value".into(),
        ));
    }
    Ok(&values[header..])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_non_finite_wheel_input_is_named() {
        assert!(check_wheel_input(1, "position", &InputSignal::linear(3.0, 20.0), "m").is_ok());
        let refused = check_wheel_input(2, "contactForce", &InputSignal::held(f64::NAN), "N");
        match refused {
            Err(ModelError::Input(message)) => assert_eq!(
                message, "wheel[2].contactForce must be finite, got NaN N",
                "{message}"
            ),
            other => panic!("expected an input refusal, got {other:?}"),
        }
        // A finite value with a non-finite rate is refused too (the signal over the step).
        assert!(check_wheel_input(
            1,
            "treadDisplacement",
            &InputSignal::linear(0.0, f64::INFINITY),
            "m"
        )
        .is_err());
    }

    #[test]
    fn a_diverged_watched_value_is_named() {
        let watched = [Watched {
            index: 1,
            name: "rail mode q1",
        }];
        let path = CodePath::detected();
        let message = check_finite(path, 0.5, &[0.0, 2.0], &watched)
            .map_err(|e| e.to_string())
            .err()
            .unwrap_or_default();
        assert!(
            message.contains("rail mode q1 reached 2.000 m"),
            "{message}"
        );
        assert!(check_finite(path, 0.5, &[0.0, 0.5], &watched).is_ok());
        assert!(check_finite(path, 0.5, &[f64::NAN, 0.5], &watched).is_err());
    }

    #[test]
    fn all_finite_finds_a_nan_in_any_lane_and_the_tail() {
        for len in [1, 7, 8, 9, 17] {
            for at in 0..len {
                let mut values = vec![1.0; len];
                values[at] = f64::INFINITY;
                assert!(
                    !all_finite(CodePath::detected(), &values),
                    "len {len} at {at}"
                );
            }
            assert!(all_finite(CodePath::detected(), &vec![1.0; len]));
        }
    }

    #[test]
    fn both_builds_of_all_finite_agree() {
        for len in [0, 1, 8, 9, 610, 1203] {
            for bad in [
                None,
                Some(f64::NAN),
                Some(f64::NEG_INFINITY),
                Some(f64::MAX),
            ] {
                let mut values: Vec<f64> = (0..len).map(|i| (i as f64 - 300.0) * 1e-3).collect();
                if let (Some(value), Some(last)) = (bad, values.last_mut()) {
                    *last = value;
                }
                let expected = values.iter().all(|v| v.is_finite());
                assert_eq!(all_finite_by_lanes(&values), expected, "len {len}, {bad:?}");
                for path in [CodePath::detected(), CodePath::baseline()] {
                    assert_eq!(all_finite(path, &values), expected, "len {len}, {bad:?}");
                }
            }
        }
    }
}
