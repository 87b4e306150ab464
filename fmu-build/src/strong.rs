//! The strongly coupled (iterative) scheme for the split pair.
//!
//! Every communication step `[t, t + h]` is repeated from FMU states saved at `t` until the
//! contact forces `P_j` and tread displacements `u_j` at the step's end agree between the two
//! FMUs. One iteration, for a guess `P_end` of the end forces:
//!
//! 1. Vehicle.fmu steps with its contact-force inputs following the quadratic through the
//!    forces at `t − h_prev`, `t` and `P_end` (value at `t`, first and second derivative at `t`
//!    through `fmi2SetRealInputDerivatives`); its end tread is `u_end`, its end tread rate
//!    `u̇_end` (`fmi2GetRealOutputDerivatives`);
//! 2. Track.fmu steps with its tread inputs following the quadratic through `u(t)` and `u_end`
//!    with the slope `u̇_end` at the end; with the end tread and end positions set, its
//!    contact-force output (direct feedthrough) is the response `G(P_end)`.
//!
//! `P_end = G(P_end)` is the fixed point. The first step has no force before `t`: the vehicle's
//! force input follows the line through `t` and `t + h`.
//!
//! Why the tread is not interpolated through three points like the force: the tread is the
//! wheel displacement minus the flat's depth under the rail, and a flat passes in a few
//! communication steps (S1's rear flat in 2.7 ms, 8.6 steps of 312 µs). Three points do not
//! resolve that shape, the Hertz compression is a fraction of the flat depth, and the peak
//! force at 312 µs came out 2.6 % off on S1 with the three-point tread against 0.6 % with the
//! vehicle's exact end rate (S4, slower: 0.07 % against 0.02 %). The force, in turn, is better
//! through three points than with Track's end force rate (S4 at 312 µs: 0.04 % against 0.3 %).
//!
//! The literal scheme, with both inputs on the quadratic through the previous, current and new
//! coupling values, is kept as [`TreadInput::ThreePoint`] (`iterative-three-point`) so that
//! the two can be compared on the same code path: only Track's tread derivatives differ.
//!
//! The update is a per-wheel quasi-Newton step on the residual `r = G(P) − P`:
//! `P ← P + r / (1 − a)` with `a ≈ ∂G_j/∂P_j`. Once a step has two iterates, `a` is their
//! secant. Before that, `a = k_H · c`: Track's contact stiffness `k_H = ∂P_j/∂u_j` (exact, from
//! `fmi2GetDirectionalDerivative`) times the vehicle's compliance `c = ∂u_end/∂P_end`, which the
//! vehicle does not provide but which is estimated from the iterates (`Δu / ΔP`, constant for
//! the linear vehicle at a fixed step) and carried from step to step. `k_H` is zero when a
//! wheel has lost contact, so the force there is accepted after one plain iteration.
//!
//! The wheels interact only through the bogie (vehicle side) and the rail (track side), which
//! within one step are far weaker paths than the Hertz contact: a diagonal (per wheel)
//! update is enough.

use crate::importer::FmuState;
use crate::pair::SplitPair;

/// More than this many iterations in one step is reported as an error.
pub const MAX_ITERATIONS: u32 = 20;

/// A step has converged when the track's end force differs from the one the vehicle was given
/// by less than this fraction of the static wheel load (0.1 N for Table 1), and the end tread
/// moved between the last two iterates by less than the displacement that would change the
/// static contact force by as much.
pub const FORCE_TOLERANCE: f64 = 1e-6;

/// The update slope `a = ∂G/∂P` is physically ≤ 0 (more force lifts the wheel, which lowers the
/// force); a positive secant is noise or a contact transition, so the update then falls back
/// to a plain fixed-point step. The lower bound keeps a noisy secant from freezing the update.
const SLOPE_RANGE: (f64, f64) = (-10.0, 0.0);

/// How Track's tread input follows the step `[t, t + h]`; the vehicle's force input always
/// follows the three-point quadratic.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TreadInput {
    /// The quadratic through `u(t)` and `u_end` with the vehicle's end tread rate as slope.
    EndSlope,
    /// The quadratic through `u(t − h_prev)`, `u(t)` and `u_end`; on the first step, the line
    /// through `u(t)` and `u_end`.
    ThreePoint,
}

/// What the scheme keeps between steps, owned by the run loop (a `coupling::Coupling`).
/// The saved states free themselves when it is dropped.
#[derive(Default)]
pub struct IterativeMemory {
    /// States of both FMUs at the start of the current step, reused (overwritten) every step.
    vehicle_state: Option<FmuState>,
    track_state: Option<FmuState>,
    /// Forces and treads at the communication point before the current one and the length of
    /// the step since then: the first point of the input quadratics.
    previous: Option<Exchange>,
    /// The vehicle's compliance `∂u_end,j/∂P_end,j` (m/N) from the last secant.
    compliance: [Option<f64>; 2],
    /// Track's contact stiffness at the static state (N/m): turns the force tolerance into one
    /// on the tread.
    reference_stiffness: Option<[f64; 2]>,
    /// Fixed-point iterations of each step.
    pub(crate) iterations: Vec<u32>,
}

#[derive(Clone, Copy)]
struct Exchange {
    force: [f64; 2],
    tread: [f64; 2],
    step: f64,
}

/// Iterations per communication step of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IterationStats {
    pub steps: usize,
    pub mean: f64,
    pub max: u32,
}

impl IterationStats {
    pub fn of(counts: &[u32]) -> Option<IterationStats> {
        let max = *counts.iter().max()?;
        Some(IterationStats {
            steps: counts.len(),
            mean: counts.iter().map(|&n| f64::from(n)).sum::<f64>() / counts.len() as f64,
            max,
        })
    }
}

/// First and second derivative at `t` of the quadratic with value `now` at `t`, `end` at
/// `t + h` and slope `end_rate` at `t + h`.
pub fn end_slope_derivatives(now: f64, end: f64, end_rate: f64, h: f64) -> (f64, f64) {
    let mean_slope = (end - now) / h;
    let second = 2.0 * (end_rate - mean_slope) / h;
    (mean_slope - 0.5 * second * h, second)
}

/// First and second derivative at `t` of the quadratic through `(t − h_prev, past)`,
/// `(t, now)`, `(t + h, end)`; without a past point, of the line through `now` and `end`.
pub fn input_derivatives(past: Option<(f64, f64)>, now: f64, end: f64, h: f64) -> (f64, f64) {
    let ahead = (end - now) / h;
    match past {
        None => (ahead, 0.0),
        Some((value, h_prev)) => {
            let behind = (now - value) / h_prev;
            let second = 2.0 * (ahead - behind) / (h + h_prev);
            (ahead - 0.5 * second * h, second)
        }
    }
}

fn pair_of(values: Vec<f64>, what: &str) -> Result<[f64; 2], String> {
    <[f64; 2]>::try_from(values).map_err(|_| format!("{what}: expected one value per wheel"))
}

/// Track's `∂P_j/∂u_j` for both wheels at its current state and inputs. `P_j` depends on `u_j`
/// only (ModelStructure), so one seed of ones gives both diagonal entries.
fn contact_stiffness(pair: &SplitPair) -> Result<[f64; 2], String> {
    pair_of(
        pair.track
            .directional_derivative(&pair.track_contact, &pair.track_tread, &[1.0, 1.0])?,
        "contact stiffness",
    )
}

/// One communication step `[time, time + h]` of the iterative scheme with Track's tread input
/// following `tread_input`; `speed` = (value at `time`, rate).
pub(crate) fn step(
    pair: &SplitPair,
    memory: &mut IterativeMemory,
    tread_input: TreadInput,
    time: f64,
    h: f64,
    speed: (f64, f64),
) -> Result<(), String> {
    // The exchange at `time`: Track's inputs hold the vehicle's tread and positions there, so
    // its output is the force at `time` (which the vehicle's input also holds).
    let force_now = pair_of(pair.track.get_reals(&pair.track_contact)?, "contact force")?;
    let tread_now = pair_of(pair.vehicle.get_reals(&pair.vehicle_tread)?, "tread")?;
    let position_now = pair.vehicle.get_reals(&pair.vehicle_position)?;
    let reference_stiffness = match memory.reference_stiffness {
        Some(k) => k,
        None => {
            let k = contact_stiffness(pair)?;
            if !k.iter().all(|&k| k > 0.0) {
                return Err(format!(
                    "iterative coupling: no contact stiffness at the start ({k:?} N/m)"
                ));
            }
            memory.reference_stiffness = Some(k);
            k
        }
    };
    let force_tolerance = pair.static_loads.map(|w| FORCE_TOLERANCE * w);
    let tread_tolerance = [0, 1].map(|j| force_tolerance[j] / reference_stiffness[j]);

    // Predictor: the force extrapolated with Track's force rate, never below zero.
    let rate = pair_of(pair.track.output_rates(&pair.track_contact)?, "force rate")?;
    let mut force = [0, 1].map(|j| (force_now[j] + h * rate[j]).max(0.0));

    memory.vehicle_state = Some(pair.vehicle.get_state(memory.vehicle_state.take())?);
    memory.track_state = Some(pair.track.get_state(memory.track_state.take())?);
    let previous = memory.previous;
    let past_force = |j: usize| previous.map(|p| (p.force[j], p.step));
    let past_tread = |j: usize| previous.map(|p| (p.tread[j], p.step));

    // (force given, tread obtained, force returned) of the last iterate.
    let mut last: Option<([f64; 2], [f64; 2], [f64; 2])> = None;
    let mut residual = [f64::NAN; 2];
    for iteration in 0..MAX_ITERATIONS {
        if iteration > 0 {
            if let (Some(v), Some(t)) = (&memory.vehicle_state, &memory.track_state) {
                pair.vehicle.set_state(v)?;
                pair.track.set_state(t)?;
            }
        }
        // Every input with its derivatives, each iteration: nothing is left to what the
        // restored state happens to hold.
        for (fmu, vr) in [
            (&pair.vehicle, &pair.vehicle_speed),
            (&pair.track, &pair.track_speed),
        ] {
            fmu.set_reals(vr, &[speed.0])?;
            fmu.set_input_derivatives(vr, 1, &[speed.1])?;
            fmu.set_input_derivatives(vr, 2, &[0.0])?;
        }

        let (first, second): (Vec<f64>, Vec<f64>) = (0..2)
            .map(|j| input_derivatives(past_force(j), force_now[j], force[j], h))
            .unzip();
        pair.vehicle.set_reals(&pair.vehicle_contact, &force_now)?;
        pair.vehicle
            .set_input_derivatives(&pair.vehicle_contact, 1, &first)?;
        pair.vehicle
            .set_input_derivatives(&pair.vehicle_contact, 2, &second)?;
        pair.vehicle.do_step_with_rollback(time, h, true)?;
        let tread = pair_of(pair.vehicle.get_reals(&pair.vehicle_tread)?, "tread")?;
        let tread_rate = pair_of(
            pair.vehicle.output_rates(&pair.vehicle_tread)?,
            "tread rate",
        )?;
        let position_end = pair.vehicle.get_reals(&pair.vehicle_position)?;

        let (first, second): (Vec<f64>, Vec<f64>) = (0..2)
            .map(|j| match tread_input {
                TreadInput::EndSlope => {
                    end_slope_derivatives(tread_now[j], tread[j], tread_rate[j], h)
                }
                TreadInput::ThreePoint => {
                    input_derivatives(past_tread(j), tread_now[j], tread[j], h)
                }
            })
            .unzip();
        pair.track
            .set_reals(&pair.track_tread, &pair.shifted(&tread_now))?;
        pair.track
            .set_input_derivatives(&pair.track_tread, 1, &first)?;
        pair.track
            .set_input_derivatives(&pair.track_tread, 2, &second)?;
        // Positions are the kinematic start of the step; Track advances them with the speed.
        pair.track.set_reals(&pair.track_position, &position_now)?;
        pair.track.do_step_with_rollback(time, h, true)?;
        pair.track
            .set_reals(&pair.track_tread, &pair.shifted(&tread))?;
        pair.track.set_reals(&pair.track_position, &position_end)?;
        let response = pair_of(pair.track.get_reals(&pair.track_contact)?, "contact force")?;

        residual = [0, 1].map(|j| response[j] - force[j]);
        // The tread's change since the last iterate; on the first, the change the correction
        // would bring (compliance × force change), unknown until a compliance is estimated.
        let tread_change = [0, 1].map(|j| match last {
            Some((_, last_tread, _)) => tread[j] - last_tread[j],
            None => memory.compliance[j].map_or(f64::INFINITY, |c| c * residual[j]),
        });
        let converged = (0..2).all(|j| {
            residual[j].abs() <= force_tolerance[j] && tread_change[j].abs() <= tread_tolerance[j]
        });
        if converged {
            // The exchange at the new point is the track's force, as in the other schemes.
            pair.vehicle.set_reals(&pair.vehicle_contact, &response)?;
            memory.previous = Some(Exchange {
                force: force_now,
                tread: tread_now,
                step: h,
            });
            memory.iterations.push(iteration + 1);
            return Ok(());
        }

        let stiffness = contact_stiffness(pair)?;
        let mut next = force;
        for j in 0..2 {
            let mut slope = None;
            if let Some((last_force, last_tread, last_response)) = last {
                let change = force[j] - last_force[j];
                // Below this the secants are round-off.
                if change.abs() > 1e-9 * force_tolerance[j] {
                    memory.compliance[j] = Some((tread[j] - last_tread[j]) / change);
                    slope = Some((response[j] - last_response[j]) / change);
                }
            }
            let slope = slope.unwrap_or_else(|| stiffness[j] * memory.compliance[j].unwrap_or(0.0));
            let slope = if slope.is_finite() {
                slope.clamp(SLOPE_RANGE.0, SLOPE_RANGE.1)
            } else {
                0.0
            };
            // With a ≤ 0 this lies between the force given and the force returned (both ≥ 0).
            next[j] = force[j] + residual[j] / (1.0 - slope);
        }
        last = Some((force, tread, response));
        force = next;
    }
    Err(format!(
        "iterative coupling: no convergence in {MAX_ITERATIONS} iterations on [{time}, {}] s: \
         end-force residuals {residual:?} N, tolerance {force_tolerance:?} N",
        time + h
    ))
}

#[cfg(test)]
mod tests {
    use super::{end_slope_derivatives, input_derivatives};

    #[test]
    fn input_quadratic_passes_through_its_three_points() {
        // p(τ) = 2 + 3τ − 5τ²/2 sampled at τ = −0.4, 0, 0.3.
        let p = |tau: f64| 2.0 + 3.0 * tau - 2.5 * tau * tau;
        let (first, second) = input_derivatives(Some((p(-0.4), 0.4)), p(0.0), p(0.3), 0.3);
        assert!((first - 3.0).abs() < 1e-12, "first derivative {first}");
        assert!((second + 5.0).abs() < 1e-12, "second derivative {second}");
        let (first, second) = input_derivatives(None, 1.0, 1.6, 0.3);
        assert!((first - 2.0).abs() < 1e-12 && second == 0.0);
        // The same quadratic from its values at 0 and 0.3 and its slope 3 − 5·0.3 at 0.3.
        let (first, second) = end_slope_derivatives(p(0.0), p(0.3), 3.0 - 1.5, 0.3);
        assert!((first - 3.0).abs() < 1e-12, "first derivative {first}");
        assert!((second + 5.0).abs() < 1e-12, "second derivative {second}");
    }
}
