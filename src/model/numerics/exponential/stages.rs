//! The five stages of one step of the scheme (module docs, "The scheme"): the contact forces
//! at each stage from the rail rows it needs, their generalized loads, and the update.

use super::checked::{Init, UpdateOperands};
use super::forcing::ContactForcing;
use super::kernels::{dot_pair, multiply, multiply_terms, propagate_update, update};
use super::layout::{
    early_rows, fused_update, Group, GroupWork, Workspace, COMBINATION, SECOND_COMBINATION,
    SHAPE_SLOTS, SUM_2_3,
};
use super::propagators::{Propagators, A21, A41, A42, A52, HALF_PHI2};
use super::shapes::update_shapes;
use crate::model::simd::CodePath;
use crate::model::track::dot;

/// Where a stage's rail rows start from (`stage_rails`).
#[derive(Clone, Copy)]
pub(super) enum Start {
    /// The rail rows of `e^{hL/2} z` (stage 2, summed into `GroupWork::second_rail`).
    Half,
    /// The rail rows of `e^{hL} z`.
    Full,
    /// Stage 2's rail rows: those of `e^{hL/2} z` plus `h·a21·B g1`, common to stages 2, 3
    /// and 5.
    Second,
}

/// Where the rail-mode displacements of a stage are.
#[derive(Clone, Copy)]
pub(super) enum Rails<'a> {
    /// The first rows of the gathered state (the stage at t).
    State,
    /// The first rows of the track state itself (the stage at t; one group in the track's
    /// layout, `Workspace::in_place`).
    Track(&'a [f64]),
    /// The stage rows computed for stage 3, 4 or 5.
    Stage,
    /// Stage 2's rows.
    Second,
}

/// Wheel `wheel`'s mode shape at `slot` in a group's layout: the group's own `shapes`, or (one
/// group in the mode order, `Workspace::in_place`) the shapes in mode order `modal`.
#[inline(always)]
pub(super) fn wheel_shape<'a>(
    shapes: &'a [[Vec<f64>; SHAPE_SLOTS]],
    modal: Option<&'a [Vec<f64>]>,
    wheel: usize,
    slot: usize,
) -> &'a [f64] {
    match modal {
        Some(modal) => &modal[SHAPE_SLOTS * wheel + slot],
        None => &shapes[wheel][slot],
    }
}

/// Two wheels' mode shapes at `slot` (`wheel_shape`).
#[inline(always)]
pub(super) fn wheel_shapes<'a>(
    shapes: &'a [[Vec<f64>; SHAPE_SLOTS]],
    modal: Option<&'a [Vec<f64>]>,
    wheels: [usize; 2],
    slot: usize,
) -> [&'a [f64]; 2] {
    wheels.map(|wheel| wheel_shape(shapes, modal, wheel, slot))
}

/// `Σ_groups shape · q` for each wheel into `total`: the rail displacement under it (`dot`
/// stops at the shorter slice, the rail rows); on the AVX2 path two wheels in one pass
/// (`dot_pair`, the bits of `dot`).
#[inline(always)]
pub(super) fn rail_under(
    work: &[GroupWork],
    modal: Option<&[Vec<f64>]>,
    rails: Rails,
    slot: usize,
    path: CodePath,
    total: &mut [f64],
) {
    total.fill(-0.0);
    let wheels = total.len();
    for w in work {
        let q = match rails {
            Rails::State => &w.state,
            Rails::Track(state) => state,
            Rails::Stage => &w.stage_rail,
            Rails::Second => &w.second_rail,
        };
        let mut wheel = 0;
        while wheel + 1 < wheels {
            let shapes = wheel_shapes(&w.shapes, modal, [wheel, wheel + 1], slot);
            let under = dot_pair(path, shapes, q);
            total[wheel] += under[0];
            total[wheel + 1] += under[1];
            wheel += 2;
        }
        if wheel < wheels {
            total[wheel] += dot(wheel_shape(&w.shapes, modal, wheel, slot), q);
        }
    }
}

/// The update's weights `(w1, w2, w3)` of `h·φ_k(hL)·B` (k = 1, 2, 3) from the loads of
/// stages 1, 4 and 5: `Σ_i b_i g_i = φ1·g1 + φ2·(4(g5 − g1) + (g1 − g4)) + φ3·4((g1 − g5) +
/// (g4 − g5))` (module docs). w2 and w3 are sums of differences, exactly zero for equal loads,
/// so a constant load stays exact.
#[inline(always)]
pub(super) fn phi_weights(g1: f64, g4: f64, g5: f64) -> [f64; 3] {
    [
        g1,
        4.0 * (g5 - g1) + (g1 - g4),
        4.0 * ((g1 - g5) + (g4 - g5)),
    ]
}

/// `g_i = Σ_j P_j·shape_j` of stage `stage + 1` (shapes at `slot`, wheels in their order), and
/// (in the same pass for two wheels) what later stages read of it: after g2 `g2 − g1` (stage 3), after g3 the sum `g2 + g3`
/// (stages 4 and 5), after g4 `¼(g4 − g1)` and `(g2 + g3) − g1 − g4` (stage 5), after g5 the
/// update's weights of φ2 and φ3 (`phi_weights`). Each combination is zero for equal loads, so
/// a constant load stays exact.
#[inline(always)]
pub(super) fn set_loads(
    work: &mut [GroupWork],
    modal: Option<&[Vec<f64>]>,
    stage: usize,
    slot: usize,
    forces: impl AsRef<[f64]>,
) {
    let forces = forces.as_ref();
    let &[f1, f2] = forces else {
        return set_wheel_loads(work, modal, stage, slot, forces);
    };
    let load = |s1: &f64, s2: &f64| f1 * s1 + f2 * s2;
    for w in work {
        let GroupWork { loads, shapes, .. } = w;
        let shapes = wheel_shapes(shapes, modal, [0, 1], slot);
        let new = shapes[0].iter().zip(shapes[1]);
        let [g1, g2, g3, g4, g5, sum, combination, second] = loads;
        match stage {
            1 => {
                let derived = g2.iter_mut().zip(combination.iter_mut()).zip(g1.iter());
                for (((g2, difference), g1), (s1, s2)) in derived.zip(new) {
                    *g2 = load(s1, s2);
                    *difference = *g2 - g1;
                }
            }
            2 => {
                let derived = g3.iter_mut().zip(sum.iter_mut()).zip(g2.iter());
                for (((g3, sum), g2), (s1, s2)) in derived.zip(new) {
                    *g3 = load(s1, s2);
                    *sum = g2 + *g3;
                }
            }
            3 => {
                let derived = g4
                    .iter_mut()
                    .zip(combination.iter_mut())
                    .zip(second.iter_mut());
                let sources = g1.iter().zip(sum.iter());
                for (((g4, quarter), rest), ((g1, sum), (s1, s2))) in derived.zip(sources.zip(new))
                {
                    *g4 = load(s1, s2);
                    *quarter = 0.25 * (*g4 - g1);
                    *rest = (sum - g1) - *g4;
                }
            }
            4 => {
                // The update's weights of φ2 and φ3 (`phi_weights`).
                let derived = g5
                    .iter_mut()
                    .zip(combination.iter_mut())
                    .zip(second.iter_mut());
                let sources = g1.iter().zip(g4.iter());
                for (((g5, w2), w3), ((g1, g4), (s1, s2))) in derived.zip(sources.zip(new)) {
                    *g5 = load(s1, s2);
                    [_, *w2, *w3] = phi_weights(*g1, *g4, *g5);
                }
            }
            _ => {
                for (g, (s1, s2)) in g1.iter_mut().zip(new) {
                    *g = load(s1, s2);
                }
            }
        }
    }
}

/// `set_loads` for any number of wheels but two: the load summed wheel after wheel, then the
/// combinations later stages read of it.
#[inline(always)]
fn set_wheel_loads(
    work: &mut [GroupWork],
    modal: Option<&[Vec<f64>]>,
    stage: usize,
    slot: usize,
    forces: &[f64],
) {
    for w in work {
        let GroupWork { loads, shapes, .. } = w;
        let [g1, g2, g3, g4, g5, sum, combination, second] = loads;
        let target: &mut Vec<f64> = match stage {
            1 => g2,
            2 => g3,
            3 => g4,
            4 => g5,
            _ => g1,
        };
        for (wheel, &force) in forces.iter().enumerate() {
            let shape = wheel_shape(shapes, modal, wheel, slot);
            if wheel == 0 {
                for (g, s) in target.iter_mut().zip(shape) {
                    *g = force * s;
                }
            } else {
                for (g, s) in target.iter_mut().zip(shape) {
                    *g += force * s;
                }
            }
        }
        if forces.is_empty() {
            target.fill(0.0);
        }
        match stage {
            1 => {
                for ((difference, g2), g1) in combination.iter_mut().zip(&*g2).zip(&*g1) {
                    *difference = g2 - g1;
                }
            }
            2 => {
                for ((sum, g3), g2) in sum.iter_mut().zip(&*g3).zip(&*g2) {
                    *sum = g2 + g3;
                }
            }
            3 => {
                let derived = combination.iter_mut().zip(second.iter_mut());
                let sources = g1.iter().zip(sum.iter()).zip(g4.iter());
                for ((quarter, rest), ((g1, sum), g4)) in derived.zip(sources) {
                    *quarter = 0.25 * (g4 - g1);
                    *rest = (sum - g1) - g4;
                }
            }
            4 => {
                let derived = combination.iter_mut().zip(second.iter_mut());
                let sources = g1.iter().zip(g4.iter()).zip(g5.iter());
                for ((w2, w3), ((g1, g4), g5)) in derived.zip(sources) {
                    [_, *w2, *w3] = phi_weights(*g1, *g4, *g5);
                }
            }
            _ => {}
        }
    }
}

/// `y = y0 + Σ weight·k` over the explicit states (the classical tableau of the scheme).
#[inline(always)]
pub(super) fn explicit_stage(
    stage: &mut [f64],
    start: &[f64],
    rates: &[Vec<f64>],
    weights: &[f64],
) {
    stage.copy_from_slice(start);
    for (k, weight) in rates.iter().zip(weights) {
        if *weight != 0.0 {
            for (y, rate) in stage.iter_mut().zip(k) {
                *y += weight * rate;
            }
        }
    }
}

/// The rail rows of one stage: `start` plus `Σ coefficient·loads` over `terms` (index into
/// `GroupPropagators::stage`, index into `GroupWork::loads`), into `stage_rail` or (stage 2,
/// which stages 3 and 5 start from) `second_rail`.
#[inline(always)]
pub(super) fn stage_rails(
    groups: &[Group],
    work: &mut [GroupWork],
    propagators: &Propagators,
    start: Start,
    terms: &[(usize, usize)],
) {
    for ((group, w), p) in groups.iter().zip(work.iter_mut()).zip(&propagators.groups) {
        let (r, n) = (group.rails, group.stride);
        let GroupWork {
            propagated,
            second_rail,
            stage_rail,
            loads,
            ..
        } = w;
        let (start, out): (&[f64], &mut [f64]) = match start {
            Start::Half => {
                let half = early_rows(r, group.states) * n;
                (&propagated[half..half + r * n], second_rail)
            }
            Start::Full => (&propagated[..r * n], stage_rail),
            Start::Second => (second_rail, stage_rail),
        };
        // The same sums as copying `start` and accumulating term after term.
        let (stage, init) = (&p.stage, Init::From(start));
        match *terms {
            [(a, g)] => multiply_terms(out, [&stage[a]], [&loads[g]], r, r, n, init),
            [(a, g), (b, h)] => multiply_terms(
                out,
                [&stage[a], &stage[b]],
                [&loads[g], &loads[h]],
                r,
                r,
                n,
                init,
            ),
            _ => {}
        }
    }
}

/// One step of the exponential Runge–Kutta scheme (see the module docs) of the explicit
/// states and the track.
#[inline(always)]
pub(super) fn exponential_step<S: ContactForcing>(
    workspace: &mut Workspace,
    system: &mut S,
    propagators: &Propagators,
    time: f64,
    next: f64,
    state: &mut [f64],
) {
    // `next` is `time + h` up to round-off (exactly the end of the call on its last step).
    let step = propagators.step;
    if workspace.wheel_count() != system.wheel_count() {
        workspace.set_wheel_count(system.wheel_count());
    }
    let (half, inverse_step) = (0.5 * step, 1.0 / step);
    update_shapes(workspace, system, [time, time + half, next]);
    let path = workspace.path;
    let Workspace {
        groups,
        work,
        explicit_len,
        in_place,
        modal_shapes,
        explicit_rates: rates,
        explicit_stage: stage,
        rail,
        forces,
        ..
    } = workspace;
    let groups: &[Group] = groups;
    let in_place = *in_place;
    let modal: Option<&[Vec<f64>]> = in_place.then_some(&modal_shapes[..]);
    let (explicit, track_state) = state.split_at_mut(*explicit_len);

    // Gather the track state into the group layouts (unless it is in that layout already).
    if !in_place {
        for (group, w) in groups.iter().zip(work.iter_mut()) {
            for ((row, indices), run) in w
                .state
                .chunks_exact_mut(group.stride)
                .zip(group.state_index.chunks_exact(group.stride))
                .zip(&group.state_runs)
            {
                run.gather(&mut row[..group.blocks], indices, track_state);
            }
        }
    }

    // Stage 1 at t.
    let start = if in_place {
        Rails::Track(track_state)
    } else {
        Rails::State
    };
    rail_under(work, modal, start, 0, path, rail);
    system.wheel_contact_forces(time, explicit, rail, &mut rates[0], forces);
    set_loads(work, modal, 0, 0, &*forces);

    // The early rows of e^{hL} z and the rail rows of e^{hL/2} z, in one product (the other
    // rows of e^{hL} z are summed by the update).
    for ((group, w), p) in groups.iter().zip(work.iter_mut()).zip(&propagators.groups) {
        let (r, s, n) = (group.rails, group.states, group.stride);
        let GroupWork {
            state, propagated, ..
        } = w;
        let z: &[f64] = if in_place { track_state } else { state };
        let rows = early_rows(r, s) + r;
        multiply(propagated, &p.early_propagation, z, rows, s, n, Init::Zero);
    }

    // Stage 2 at t + h/2. Stages 3 and 5 add to it (with `φ'` of hL/2 and `R_i` the rail rows
    // of `U_i`, the scheme's sums regrouped):
    //   R3 = R2 + φ2'(g2 − g1),   R5 = R2 + φ2'·¼(g4 − g1) + a52·((g2 + g3) − g1 − g4),
    // as a31 = a21 − φ2', a32 = φ2', a51 = a21 − ¼φ2' − a52, a54 = ¼φ2' − a52. Each stage so
    // reads at most two r × r matrices, and five hold every stage: the stage products are
    // bound by reading their matrices at K ≥ 4N.
    stage_rails(groups, work, propagators, Start::Half, &[(A21, 0)]);
    rail_under(work, modal, Rails::Second, 1, path, rail);
    explicit_stage(stage, explicit, &rates[..1], &[half]);
    system.wheel_contact_forces(time + half, stage, rail, &mut rates[1], forces);
    set_loads(work, modal, 1, 1, &*forces);

    // Stage 3 at t + h/2.
    stage_rails(
        groups,
        work,
        propagators,
        Start::Second,
        &[(HALF_PHI2, COMBINATION)],
    );
    rail_under(work, modal, Rails::Stage, 1, path, rail);
    explicit_stage(stage, explicit, &rates[..2], &[0.0, half]);
    system.wheel_contact_forces(time + half, stage, rail, &mut rates[2], forces);
    set_loads(work, modal, 2, 1, &*forces);

    // Stage 4 at t + h (a43 = a42).
    stage_rails(
        groups,
        work,
        propagators,
        Start::Full,
        &[(A41, 0), (A42, SUM_2_3)],
    );
    rail_under(work, modal, Rails::Stage, 2, path, rail);
    explicit_stage(stage, explicit, &rates[..3], &[0.0, half, half]);
    system.wheel_contact_forces(next, stage, rail, &mut rates[3], forces);
    set_loads(work, modal, 3, 2, &*forces);

    // Stage 5 at t + h/2 (a53 = a52).
    stage_rails(
        groups,
        work,
        propagators,
        Start::Second,
        &[(HALF_PHI2, COMBINATION), (A52, SECOND_COMBINATION)],
    );
    rail_under(work, modal, Rails::Stage, 1, path, rail);
    explicit_stage(
        stage,
        explicit,
        &rates[..4],
        &[0.25 * step, 0.125 * step, 0.125 * step, 0.0],
    );
    system.wheel_contact_forces(time + half, stage, rail, &mut rates[4], forces);
    set_loads(work, modal, 4, 1, &*forces);

    // z⁺ = e^{hL} z + h(b1 g1 + b4 g4 + b5 g5) in φ-form, scattered back (or written over the
    // track state itself: the same sums). Narrow blocks (`fused_update`) write it over the
    // state they read; wider ones add the update to `e^{hL} z` where the early product left it
    // (fewer vectors touched: the group's state was gathered long before).
    for ((group, w), p) in groups.iter().zip(work.iter_mut()).zip(&propagators.groups) {
        let (r, s, n) = (group.rails, group.states, group.stride);
        let GroupWork {
            state,
            loads,
            propagated,
            ..
        } = w;
        let inputs = [&p.inputs[0][..], &p.inputs[1], &p.inputs[2], &p.inputs[3]];
        let weights = [
            &loads[0][..],
            &loads[COMBINATION],
            &loads[SECOND_COMBINATION],
        ];
        let out: &mut [f64] = if fused_update(r, s) {
            let operands = UpdateOperands {
                early_rows: &propagated[..early_rows(r, s) * n],
                propagation: &p.propagation,
                inputs,
                weights,
            };
            if in_place {
                propagate_update(track_state, operands, (r, s, n), inverse_step);
                continue;
            }
            propagate_update(state, operands, (r, s, n), inverse_step);
            state
        } else {
            // Never in place (that layout has one rail mode per block).
            update(
                propagated,
                inputs,
                weights,
                r,
                s,
                n,
                inverse_step,
                Init::Accumulate,
            );
            propagated
        };
        for ((row, indices), run) in out[..s * n]
            .chunks_exact(group.stride)
            .zip(group.state_index.chunks_exact(group.stride))
            .zip(&group.state_runs)
        {
            run.scatter(&row[..group.blocks], indices, track_state);
        }
    }
    let [k1, _, _, k4, k5] = &*rates;
    let (sixth, two_thirds) = (step / 6.0, 2.0 * step / 3.0);
    for (((y, a), d), e) in explicit.iter_mut().zip(k1).zip(k4).zip(k5) {
        *y += sixth * (a + d) + two_thirds * e;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::numerics::exponential::propagators::{
        BlockFunctions, PropagatorCache, StageCoefficients,
    };
    use crate::model::scenarios::Scenario;
    use crate::model::test_values::values;
    use crate::model::track::Track;
    use nalgebra::DMatrix;
    use std::sync::Arc;

    /// The work space of a step over a track of one to four rail modes per bay (and bays without a sleeper
    /// mode: N = 7, K = 29, groups of several shapes), with its propagators at 78 µs and the mode
    /// shapes at the three instants close to each other, as in a step (the load combinations
    /// are differences), and its mode count.
    fn workspace_with_near_shapes() -> (Workspace, Arc<Propagators>, usize) {
        let mut track_params = Scenario::S1.parameters().track;
        track_params.sleeper_count = 7;
        track_params.mode_count = 29;
        let track = Track::new(&track_params);
        let step = 78e-6;
        let mut workspace = Workspace::new(&track, 3, CodePath::detected());
        let mut cache = PropagatorCache::default();
        let propagators = cache
            .get(&workspace.groups, step)
            .unwrap_or_else(|e| panic!("{e}"));
        assert!(workspace.groups.len() >= 3, "groups of several shapes");
        let groups = workspace.groups.clone();
        for (g, w) in groups.iter().zip(workspace.work.iter_mut()) {
            let len = g.rails * g.stride;
            for (wheel, shapes) in w.shapes.iter_mut().enumerate() {
                for (slot, shape) in shapes.iter_mut().enumerate() {
                    let near = values(len, 10 + 3 * wheel as u64 + slot as u64);
                    let base = values(len, 2 + wheel as u64);
                    *shape = base.iter().zip(near).map(|(b, n)| b + 1e-3 * n).collect();
                }
            }
        }
        (workspace, propagators, track_params.mode_count)
    }

    /// The update in φ-form is the scheme's `h(b1 g1 + b4 g4 + b5 g5)B` (module docs, with the
    /// b_i from the φ functions of the whole state), to round-off, in every group; and the rate
    /// rows of `h·φ_{k+1}(hL)·B` are those of the displacements of `h·φ_k(hL)·B` over h.
    #[test]
    fn phi_form_update_is_the_schemes_sum() {
        let (mut workspace, propagators, modes) = workspace_with_near_shapes();
        // The step the propagators are for (`canonical_step`).
        let step = propagators.step;
        let groups = workspace.groups.clone();
        let work = &mut workspace.work;
        // Loads of the five stages as far apart as in a hard step (the weights of φ2 and φ3
        // are differences), the stage products between them left out (the update reads only
        // g1, g4, g5 and the weights).
        let force = |stage: usize| {
            [
                1.0e5 * (1.0 + 0.07 * stage as f64),
                0.6e5 - 3e3 * stage as f64,
            ]
        };
        for (stage, slot) in [(0, 0), (1, 1), (2, 1), (3, 2), (4, 1)] {
            set_loads(work, None, stage, slot, force(stage));
        }
        let mut compared = 0;
        for ((g, w), p) in groups.iter().zip(work.iter()).zip(&propagators.groups) {
            let (r, s, n) = (g.rails, g.states, g.stride);
            let inputs = [&p.inputs[0][..], &p.inputs[1], &p.inputs[2], &p.inputs[3]];
            let weights = [
                &w.loads[0][..],
                &w.loads[COMBINATION],
                &w.loads[SECOND_COMBINATION],
            ];
            let mut sum = vec![0.0; s * n];
            update(&mut sum, inputs, weights, r, s, n, 1.0 / step, Init::Zero);
            for (b, block) in g.members.iter().enumerate() {
                let full = BlockFunctions::new(block, step).unwrap_or_else(|e| panic!("{e}"));
                let [q1, q2, q3] = &full.phi;
                let d = s / 2;
                for (higher, lower) in [(q2, q1), (q3, q2)] {
                    let rates = higher.rows(d, d);
                    let displacements = lower.rows(0, d) / step;
                    let scale = displacements.abs().max();
                    assert!(
                        (rates - &displacements).abs().max() <= 1e-12 * scale,
                        "r = {r}, block {b}: {rates} against {displacements}"
                    );
                }
                let b1 = q1 - q2 * 3.0 + q3 * 4.0;
                let b4 = q3 * 4.0 - q2;
                let b5 = q2 * 4.0 - q3 * 8.0;
                let load = |k: usize| {
                    nalgebra::DVector::from_iterator(r, (0..r).map(|i| w.loads[k][i * n + b]))
                };
                let (g1, g4, g5) = (load(0), load(3), load(4));
                let expected = &b1 * &g1 + &b4 * &g4 + &b5 * &g5;
                let size = b1.abs() * g1.abs() + b4.abs() * g4.abs() + b5.abs() * g5.abs();
                for i in 0..s {
                    let got = sum[i * n + b];
                    assert!(
                        (got - expected[i]).abs() <= 1e-12 * size[i],
                        "r = {r}, block {b}, row {i}: {got} against {}",
                        expected[i]
                    );
                    compared += 1;
                }
            }
        }
        // Every state of the track: two per rail mode, two more per sleeper mode.
        assert_eq!(compared, 2 * modes + 4 * 7);
    }

    /// Stages 3 and 5, summed from stage 2 with the regrouped matrices, are the scheme's
    /// sums `e^{hL/2}z + h·Σ a_ij·B g_j` with a31, a32, a51, a52 = a53, a54 computed from
    /// the φ functions as the module docs write them, to round-off, in every group of a
    /// track with one to four rail modes per bay (and bays without a sleeper mode).
    #[test]
    fn regrouped_stages_are_the_schemes_sums() {
        let (mut workspace, propagators, modes) = workspace_with_near_shapes();
        // The step the propagators are for (`canonical_step`).
        let step = propagators.step;
        let groups = workspace.groups.clone();
        // The rail rows of e^{hL/2} z of the size of the stage terms (so that the comparison
        // sees them).
        for (g, w) in groups.iter().zip(workspace.work.iter_mut()) {
            let half_rail = &mut w.propagated[early_rows(g.rails, g.states) * g.stride..];
            for (value, v) in half_rail.iter_mut().zip(values(g.rails * g.stride, 1)) {
                *value = 1e-9 * v;
            }
        }
        let force = |stage: usize| [1.0e5 + 37.0 * stage as f64, 0.6e5 - 11.0 * stage as f64];
        let work = &mut workspace.work;
        set_loads(work, None, 0, 0, force(0));
        stage_rails(&groups, work, &propagators, Start::Half, &[(A21, 0)]);
        set_loads(work, None, 1, 1, force(1));
        stage_rails(
            &groups,
            work,
            &propagators,
            Start::Second,
            &[(HALF_PHI2, COMBINATION)],
        );
        let third: Vec<Vec<f64>> = work.iter().map(|w| w.stage_rail.clone()).collect();
        set_loads(work, None, 2, 1, force(2));
        set_loads(work, None, 3, 2, force(3));
        let terms = [(HALF_PHI2, COMBINATION), (A52, SECOND_COMBINATION)];
        stage_rails(&groups, work, &propagators, Start::Second, &terms);
        let mut compared = 0;
        for ((g, w), third) in groups.iter().zip(work.iter()).zip(&third) {
            let (r, n) = (g.rails, g.stride);
            for (b, block) in g.members.iter().enumerate() {
                let full = BlockFunctions::new(block, step).unwrap_or_else(|e| panic!("{e}"));
                let half = BlockFunctions::new(block, 0.5 * step).unwrap_or_else(|e| panic!("{e}"));
                let coefficients = StageCoefficients::new(&half, &full);
                let (a31, a51, a54) = (coefficients.a31(), coefficients.a51(), coefficients.a54());
                let (p2, a52) = (&coefficients.a32, &coefficients.a52);
                let load = |k: usize| {
                    nalgebra::DVector::from_iterator(r, (0..r).map(|i| w.loads[k][i * n + b]))
                };
                let rows =
                    |m: &DMatrix<f64>, x: &nalgebra::DVector<f64>| (m * x).rows(0, r).into_owned();
                let half_rail = &w.propagated[early_rows(r, g.states) * n..];
                let start =
                    nalgebra::DVector::from_iterator(r, (0..r).map(|i| half_rail[i * n + b]));
                let expected_3 = &start + rows(&a31, &load(0)) + rows(p2, &load(1));
                let expected_5 = &start
                    + rows(&a51, &load(0))
                    + rows(a52, &load(1))
                    + rows(a52, &load(2))
                    + rows(&a54, &load(3));
                // The size of the summands, against which round-off is measured.
                let size = |m: &DMatrix<f64>, k: usize| rows(&m.abs(), &load(k).abs());
                let size_3 = start.abs() + size(&a31, 0) + size(p2, 1);
                let size_5 =
                    start.abs() + size(&a51, 0) + size(a52, 1) + size(a52, 2) + size(&a54, 3);
                for i in 0..r {
                    for (got, expected, scale, stage) in [
                        (third[i * n + b], expected_3[i], size_3[i], 3),
                        (w.stage_rail[i * n + b], expected_5[i], size_5[i], 5),
                    ] {
                        assert!(
                            (got - expected).abs() <= 1e-13 * scale,
                            "stage {stage}, r = {r}, block {b}, row {i}: {got} against {expected}"
                        );
                    }
                    compared += 1;
                }
            }
        }
        assert_eq!(compared, modes);
    }
}
