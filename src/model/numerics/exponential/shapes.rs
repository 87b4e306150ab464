//! The mode shapes of every wheel at the instants of a step (`t`, `t + h/2`, `t + h`), kept
//! from one step to the next and laid out as each group reads them.

use super::forcing::ContactForcing;
use super::kernels::mode_shapes;
use super::layout::{Workspace, SHAPE_SLOTS};
use crate::model::simd::CodePath;
use crate::model::track::Track;

/// The mode shapes of every wheel at `t`, `t + h/2`, `t + h` (`next`) in the group layouts;
/// the one at `t` is usually the end of the previous step. Inlined into the step, so that
/// it is compiled for the step's code path (the same bits on each).
#[inline(always)]
pub(super) fn update_shapes<S: ContactForcing>(
    workspace: &mut Workspace,
    system: &S,
    times: [f64; 3],
) {
    let wheels = workspace.wheel_count();
    let mut positions = std::mem::take(&mut workspace.positions);
    for (slot, &time) in times.iter().enumerate() {
        system.wheel_positions(time, &mut positions[slot]);
    }
    // What each (wheel, slot) needs: nothing, a copy of an earlier slot, or computing.
    let mut copies = std::mem::take(&mut workspace.copies);
    let mut computed = std::mem::take(&mut workspace.computed);
    copies.fill(None);
    let mut count = 0;
    for wheel in 0..wheels {
        let held = &mut workspace.shape_positions[wheel];
        let x0 = positions[0][wheel];
        if held[0].to_bits() != x0.to_bits() && held[2].to_bits() == x0.to_bits() {
            for work in &mut workspace.work {
                work.shapes[wheel].swap(0, 2);
            }
            held.swap(0, 2);
            workspace
                .modal_shapes
                .swap(SHAPE_SLOTS * wheel, SHAPE_SLOTS * wheel + 2);
        }
        for slot in 0..SHAPE_SLOTS {
            let x = positions[slot][wheel];
            if held[slot].to_bits() == x.to_bits() {
                continue;
            }
            match (0..slot).find(|&s| held[s].to_bits() == x.to_bits()) {
                Some(from) => copies[SHAPE_SLOTS * wheel + slot] = Some(from),
                None => {
                    computed[count] = SHAPE_SLOTS * wheel + slot;
                    count += 1;
                }
            }
            held[slot] = x;
        }
    }
    // The shapes to compute, four (two wheels at t + h/2 and t + h: the usual step), two or
    // one at a time.
    let mut pending = &computed[..count];
    while !pending.is_empty() {
        let taken = match pending.len() {
            1 => 1,
            2 | 3 => 2,
            _ => 4,
        };
        let (now, rest) = pending.split_at(taken);
        let x = |index: usize| positions[index % SHAPE_SLOTS][index / SHAPE_SLOTS];
        let path = workspace.path;
        compute_shapes(&workspace.track, path, &mut workspace.modal_shapes, now, x);
        if !workspace.in_place {
            for &index in now {
                gather_shape(workspace, index / SHAPE_SLOTS, index % SHAPE_SLOTS);
            }
        }
        pending = rest;
    }
    // Copies last, in slot order (a slot copies an earlier one, computed or held).
    for (index, copy) in copies.iter().enumerate() {
        let Some(from) = *copy else { continue };
        let (wheel, slot) = (index / SHAPE_SLOTS, index % SHAPE_SLOTS);
        if !workspace.in_place {
            for work in &mut workspace.work {
                let (low, high) = work.shapes[wheel].split_at_mut(slot);
                high[0].copy_from_slice(&low[from]);
            }
        }
        let (low, high) = workspace.modal_shapes.split_at_mut(index);
        high[0].copy_from_slice(&low[SHAPE_SLOTS * wheel + from]);
    }
    workspace.positions = positions;
    workspace.copies = copies;
    workspace.computed = computed;
}

/// The shape of `wheel` at `slot` from its mode order into the group layouts.
#[inline(always)]
fn gather_shape(workspace: &mut Workspace, wheel: usize, slot: usize) {
    let modal = &workspace.modal_shapes[SHAPE_SLOTS * wheel + slot];
    for (group, work) in workspace.groups.iter().zip(&mut workspace.work) {
        let shape = &mut work.shapes[wheel][slot];
        for ((row, modes), run) in shape
            .chunks_exact_mut(group.stride)
            .zip(group.rail_mode.chunks_exact(group.stride))
            .zip(&group.rail_runs)
        {
            run.gather(&mut row[..group.blocks], modes, modal);
        }
    }
}

/// The mode shapes at the positions `x(index)` of the (wheel, slot) indices `now` (one, two or
/// four of them) into `modal_shapes[index]`.
#[inline(always)]
fn compute_shapes(
    track: &Track,
    path: CodePath,
    modal_shapes: &mut [Vec<f64>],
    now: &[usize],
    x: impl Fn(usize) -> f64,
) {
    match *now {
        [a] => {
            if let Ok([sa]) = modal_shapes.get_disjoint_mut([a]) {
                mode_shapes(track, path, [x(a)], [sa]);
            }
        }
        [a, b] => {
            if let Ok([sa, sb]) = modal_shapes.get_disjoint_mut([a, b]) {
                mode_shapes(track, path, [x(a), x(b)], [sa, sb]);
            }
        }
        [a, b, c, d] => {
            if let Ok([sa, sb, sc, sd]) = modal_shapes.get_disjoint_mut([a, b, c, d]) {
                mode_shapes(track, path, [x(a), x(b), x(c), x(d)], [sa, sb, sc, sd]);
            }
        }
        _ => {}
    }
}
