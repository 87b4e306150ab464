//! Exponential time integration: every linear track block is propagated exactly over a step,
//! only the contact forces (and the states outside the track, the vehicle's) are integrated
//! by quadrature, so the step is set by the contact and the flat, not by the stiffest rail mode.
//!
//! # The scheme
//! The track obeys `ż = L z + B g(t)` with `L` block diagonal (`Track::blocks`, MODEL.md
//! "Structure worth knowing") and `g` the generalized loads of the two contact forces, the only
//! non-linear term. The step is the five-stage exponential Runge–Kutta scheme of Hochbruck and
//! Ostermann (SIAM J. Numer. Anal. 43, 2005, eq. 5.19), of order 4 also when `hL` is large
//! (the Cox–Matthews ETDRK4 scheme drops to order 2–3 there: 6× per halving on S4 with
//! K = 4N; Krogstad's four-stage scheme falls 9–11×, README). With `φ_{k,i} = φ_k(c_i hL)`,
//! `c = (0, ½, ½, 1, ½)`:
//!
//! ```text
//! U_i = e^{c_i hL} z + h Σ_j a_ij B g(U_j, t + c_j h),      z⁺ = e^{hL} z + h Σ_i b_i B g_i
//! a21 = ½φ_{1,2}
//! a31 = ½φ_{1,3} − φ_{2,3},  a32 = φ_{2,3}
//! a41 = φ_{1,4} − 2φ_{2,4},  a42 = a43 = φ_{2,4}
//! a52 = a53 = ½φ_{2,5} − φ_{3,4} + ¼φ_{2,4} − ½φ_{3,5},  a54 = ¼φ_{2,5} − a52,
//! a51 = ½φ_{1,5} − 2a52 − a54
//! b1 = φ1 − 3φ2 + 4φ3,  b2 = b3 = 0,  b4 = −φ2 + 4φ3,  b5 = 4φ2 − 8φ3   (φ_k of hL)
//! ```
//!
//! On states with `L = 0` (the vehicle) the coefficients are those of a classical fourth-order
//! Runge–Kutta tableau, so the vehicle is integrated by it with the same contact forces. A
//! constant load is propagated exactly, so the static equilibrium is a fixed point to
//! round-off.
//!
//! The contact forces need only the rail displacement under each wheel, so the stages need
//! only the rail rows of `e^{hL/2} z` and of `e^{hL} z`; the whole block is propagated once per
//! step (its other rows, in blocks of one or two rail modes, by the update, in the pass that
//! writes the new state: `propagate_update`). Stages 3 and 5 are summed from stage 2
//! (`a31 = a21 − φ_{2,3}`, `a51 = a21 − ¼φ_{2,5} − a52`, `a54 = ¼φ_{2,5} − a52`), so that five r × r matrices hold all the stage coefficients'
//! rail rows and a stage reads at most two of them: at K ≥ 4N the stage products are bound by
//! reading their matrices. The update is summed in φ-form, `z⁺ = e^{hL} z + h(φ1 w1 + φ2 w2 +
//! φ3 w3)B` with `w1 = g1`, `w2 = 4(g5 − g1) + (g1 − g4)`, `w3 = 4((g1 − g5) + (g4 − g5))`:
//! the loads act on the rates only, so the rate rows of `φ_{k+1}(hL)·hB` are the displacement
//! rows of `φ_k(hL)·hB` over h, and four half-height matrices hold its inputs (`update`).
//!
//! # The propagators
//! For each block and each step size they are computed once (`nalgebra`'s matrix
//! exponential), from the augmented matrix `[[τL, τB, 0, 0], [0, 0, I, 0], [0, 0, 0, I],
//! [0, 0, 0, 0]]`, whose exponential holds `e^{τL}`, `φ1(τL)τB`, `φ2(τL)τB`, `φ3(τL)τB` in its
//! first block row (Saad 1992). Each rate is scaled by its own natural frequency first, so the
//! matrix passed to the exponential has a norm of order `ω_K·τ`, not `ω_K²·τ`.
//!
//! # Data layout
//! Blocks of the same shape form a group; a group's vectors are stored row by row with the
//! blocks innermost (`[row][block]`), its matrices per group of `LANES` blocks with the blocks
//! innermost (`[lane group][entry][lane]`), so every matrix–vector product is a loop over
//! independent blocks that vectorises without reordering any sum and reads each matrix once, in
//! order; its terms are fused multiply–adds, so every CPU gives the same bits (`CodePath`).
//! Products of the same input (the three loads of the last update, the terms of a stage) are
//! summed in one pass. A row of a group is mostly a run of consecutive state
//! values (the rail modes that alias onto sleeper modes 1, 2, … are k = m, 2(N+1) − m, …):
//! such rows are gathered and scattered as slices. At K = N with N a multiple of `LANES` the
//! one group's layout is the track state's own, and the step works on the state in place.

use std::sync::Arc;

use nalgebra::DMatrix;

use crate::model::numerics::stepping::{equal_step_count, OdeSystem, Stepper, Steps};
use crate::model::simd::{self, CodePath, Kernel};
use crate::model::track::{dot, ChainRotation, Chains, PortableRotation, Track, TrackBlock};

/// The non-linear part of the model around the track: the two contact forces, and the rates of
/// the states integrated explicitly (the vehicle's, none for the track alone).
pub trait ContactForcing {
    /// Positions of the two point loads along the rail at `time`.
    fn load_positions(&self, time: f64) -> [f64; 2];

    /// Contact forces at `time` for the explicit states `explicit` and the rail displacement
    /// under each wheel `rail`; writes the explicit states' rates into `explicit_rate`.
    fn contact_forces(
        &mut self,
        time: f64,
        explicit: &[f64],
        rail: [f64; 2],
        explicit_rate: &mut [f64],
    ) -> [f64; 2];

    /// The rail mode shapes `shape` (`Track::mode_shape`) of wheel `wheel` at `x`, the
    /// wheel's position at the end of a call: a system that reads the rail displacement there
    /// afterwards (its outputs) may keep them instead of computing them again.
    fn keep_mode_shape(&mut self, _wheel: usize, _x: f64, _shape: &[f64]) {}
}

/// Low mantissa bits dropped from a step size before its propagators are looked up or
/// computed: the steps `span / count` of communication intervals that differ by round-off
/// (`t + h − t`) then map to one step size, and the propagators (so the results) depend on
/// the step size alone, never on which step sizes the instance met before (a restored FMU
/// state continues bit for bit in any instance). 32 significant bits leave the track's clock
/// off by less than 2.4e-10 of a step; the last step of a call lands exactly on its end.
const DROPPED_STEP_BITS: u32 = 20;

/// `step` rounded to the nearest value with `52 − DROPPED_STEP_BITS` mantissa bits (`step` is
/// positive and finite).
fn canonical_step(step: f64) -> f64 {
    let half = 1u64 << (DROPPED_STEP_BITS - 1);
    let mask = !((1u64 << DROPPED_STEP_BITS) - 1);
    f64::from_bits((step.to_bits() + half) & mask)
}

/// How many step sizes keep their propagators (a fixed communication step needs two at most:
/// the full and the last, shortened sub-step).
const CACHED_STEPS: usize = 4;

/// Mode shapes held per step: two wheels at three instants.
const SHAPE_SLOTS: usize = 6;

/// Blocks of one shape.
#[derive(Debug, Clone)]
struct Group {
    /// Rail modes per block `r` and states per block `s` (`2(r + 2)` with a sleeper mode,
    /// `2r` without).
    rails: usize,
    states: usize,
    blocks: usize,
    /// Length of one row of a `[entry][block]` array: `blocks` rounded up to whole `LANES`
    /// (the blocks beyond `blocks` hold zeros and are never gathered or scattered).
    stride: usize,
    /// `[row][block]`: index of each state row of each block in the track state.
    state_index: Vec<usize>,
    /// `[slot][block]`: the 0-based rail mode of each rail slot.
    rail_mode: Vec<usize>,
    /// How each row of `state_index` and of `rail_mode` runs through the track state.
    state_runs: Vec<Run>,
    rail_runs: Vec<Run>,
    /// The blocks, for computing propagators of further step sizes.
    members: Vec<TrackBlock>,
}

impl Group {
    /// Whether row `r` of the group layout is the slice `r·stride .. (r + 1)·stride` of a track
    /// state of `track_len` values, for every row (no padding blocks), and its one rail row
    /// the `modes` rail modes in order.
    fn is_track_layout(&self, track_len: usize, modes: usize) -> bool {
        self.stride == self.blocks
            && self.states * self.stride == track_len
            && self.state_runs.len() == self.states
            && self
                .state_runs
                .iter()
                .enumerate()
                .all(|(row, &run)| run == Run::Ascending(row * self.stride))
            && self.rails == 1
            && self.blocks == modes
            && self.rail_runs == [Run::Ascending(0)]
    }
}

/// How one row of a group's indices runs through a vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Run {
    /// `start, start + 1, …`
    Ascending(usize),
    /// `start, start − 1, …`
    Descending(usize),
    /// Anything else (the `[row][block]` indices are used).
    Scattered,
}

impl Run {
    fn of(indices: &[usize]) -> Run {
        let Some(&start) = indices.first() else {
            return Run::Scattered;
        };
        if indices.iter().enumerate().all(|(b, &i)| i == start + b) {
            Run::Ascending(start)
        } else if indices
            .iter()
            .enumerate()
            .all(|(b, &i)| start.checked_sub(b) == Some(i))
        {
            Run::Descending(start)
        } else {
            Run::Scattered
        }
    }

    /// `row[b] = source[indices[b]]`.
    #[inline(always)]
    fn gather(self, row: &mut [f64], indices: &[usize], source: &[f64]) {
        match self {
            Run::Ascending(start) => row.copy_from_slice(&source[start..start + row.len()]),
            Run::Descending(start) => {
                let from = &source[start + 1 - row.len()..=start];
                for (value, s) in row.iter_mut().zip(from.iter().rev()) {
                    *value = *s;
                }
            }
            Run::Scattered => {
                for (value, &index) in row.iter_mut().zip(indices) {
                    *value = source[index];
                }
            }
        }
    }

    /// `target[indices[b]] = row[b]`.
    #[inline(always)]
    fn scatter(self, row: &[f64], indices: &[usize], target: &mut [f64]) {
        match self {
            Run::Ascending(start) => target[start..start + row.len()].copy_from_slice(row),
            Run::Descending(start) => {
                let to = &mut target[start + 1 - row.len()..=start];
                for (t, value) in to.iter_mut().rev().zip(row) {
                    *t = *value;
                }
            }
            Run::Scattered => {
                for (value, &index) in row.iter().zip(indices) {
                    target[index] = *value;
                }
            }
        }
    }
}

/// A group's propagators for one step size (layout of `multiply`).
#[derive(Debug, Clone)]
struct GroupPropagators {
    /// The rows of `e^{hL}` the step sums first (`early_rows`: the rail rows, or all of them)
    /// with the rail rows of `e^{hL/2}` (r × s) below them, as one matrix: one product gives
    /// what the stages read, reading each block's state once.
    early_propagation: Vec<f64>,
    /// The other rows of `e^{hL}` ((s − r) × s, none where the early product has them all),
    /// which only the update reads: summed there, in the pass that writes the new state
    /// (`propagate_update`), they never pass through a vector of their own.
    propagation: Vec<f64>,
    /// Rail rows (r × r) of the stage matrices (`A21` …): the coefficients `h·a_ij(hL)·B`
    /// that stages 2 and 4 use and the two from which stages 3 and 5 add to stage 2.
    stage: [Vec<f64>; 5],
    /// The update's inputs in φ-form (`update`; d × r each, d = s/2 degrees of freedom): the
    /// displacement rows of `h·φ_k(hL)·B` (k = 1, 2, 3), and h times the rate rows of
    /// `h·φ1(hL)·B`.
    inputs: [Vec<f64>; 4],
}

/// The stage matrices kept (rail rows, `GroupPropagators::stage`): `h·a21·B = ½h·φ1(hL/2)·B`,
/// `h·φ2(hL/2)·B`, `h·a52·B` (= `h·a53·B`), `h·a41·B` and `h·a42·B` (= `h·a43·B`).
const A21: usize = 0;
const HALF_PHI2: usize = 1;
const A52: usize = 2;
const A41: usize = 3;
const A42: usize = 4;

/// Indices into `GroupWork::loads` after those of stages 1–5: the sum of stages 2 and 3, and
/// two combinations of the loads that a stage product reads (made just before it); after
/// stage 5 the two are the update's weights of φ2 and φ3 (`phi_weights`).
const SUM_2_3: usize = 5;
const COMBINATION: usize = 6;
const SECOND_COMBINATION: usize = 7;

/// Where a stage's rail rows start from (`stage_rails`).
#[derive(Clone, Copy)]
enum Start {
    /// The rail rows of `e^{hL/2} z` (stage 2, summed into `GroupWork::second_rail`).
    Half,
    /// The rail rows of `e^{hL} z`.
    Full,
    /// Stage 2's rail rows: those of `e^{hL/2} z` plus `h·a21·B g1`, common to stages 2, 3
    /// and 5.
    Second,
}

#[derive(Debug)]
struct Propagators {
    step: f64,
    groups: Vec<GroupPropagators>,
}

/// Work space of one group.
#[derive(Debug, Clone)]
struct GroupWork {
    state: Vec<f64>,
    /// The early rows of `e^{hL} z` (`early_rows`, the rail rows first), then the rail rows of
    /// `e^{hL/2} z` (r rows).
    propagated: Vec<f64>,
    stage_rail: Vec<f64>,
    /// Stage 2's rail rows, from which stages 3 and 5 start.
    second_rail: Vec<f64>,
    /// Generalized loads of stages 1–5, then the sum of stages 2 and 3 and two combinations
    /// (r × blocks each; `SUM_2_3`, `COMBINATION`, `SECOND_COMBINATION`).
    loads: [Vec<f64>; 8],
    /// Mode shapes `[wheel][t, t + h/2, t + h]` in the group's rail layout.
    shapes: [[Vec<f64>; 3]; 2],
}

/// The exponential integrator of one track (and the explicit states beside it).
#[derive(Debug, Clone)]
pub struct ExponentialStepper {
    groups: Arc<Vec<Group>>,
    work: Vec<GroupWork>,
    cache: Vec<Arc<Propagators>>,
    /// Offset of the track in the whole state (the explicit states come first).
    explicit_len: usize,
    /// The track, for its mode shapes (the same values as the right-hand side uses).
    track: Track,
    /// Positions of the shapes held in `work.shapes`.
    shape_positions: [[f64; 3]; 2],
    /// The same shapes in mode order, `[wheel][slot]` flattened (the system may keep the last
    /// ones, `ContactForcing::keep_mode_shape`).
    modal_shapes: Vec<Vec<f64>>,
    /// Whether the one group's `[row][block]` layout is the track state's own and its rail
    /// layout the mode order (K = N with N a multiple of `LANES`): the step then reads the state
    /// and the mode shapes where they are and writes the new state there, without gathering and
    /// scattering (the same sums, so the same bits). The group's own state and shapes are then
    /// unused.
    in_place: bool,
    /// Explicit-state stages: rates 1–5 and the stage state.
    explicit_rates: [Vec<f64>; 5],
    explicit_stage: Vec<f64>,
    /// The code path the step is built for: AVX2 and FMA where the CPU has both. Its block
    /// products are fused multiply–adds (`f64::mul_add`), done in hardware there and in
    /// software on the baseline path, with the same bits.
    path: CodePath,
}

impl ExponentialStepper {
    /// The integrator for `track`, with `explicit_len` explicit states before the track state,
    /// and its propagators for `step` computed at once. `Err` if they are not finite (track
    /// parameters beyond any physical meaning).
    pub fn new(track: &Track, explicit_len: usize, step: f64) -> Result<Self, String> {
        let mut shapes: Vec<(usize, bool, Vec<TrackBlock>)> = Vec::new();
        for block in track.blocks() {
            let key = (block.rail_modes.len(), block.sleeper_mode.is_some());
            match shapes.iter_mut().find(|(r, s, _)| (*r, *s) == key) {
                Some((_, _, members)) => members.push(block),
                None => shapes.push((key.0, key.1, vec![block])),
            }
        }
        let positions = track.positions_count();
        let groups: Vec<Group> = shapes
            .into_iter()
            .map(|(rails, _, members)| {
                let blocks = members.len();
                let stride = blocks.div_ceil(LANES) * LANES;
                let dof = members.first().map_or(0, TrackBlock::dof);
                let states = 2 * dof;
                let mut state_index = vec![0; states * stride];
                let mut rail_mode = vec![0; rails * stride];
                for (b, block) in members.iter().enumerate() {
                    for (row, &index) in block.state_index.iter().enumerate() {
                        state_index[row * stride + b] = index;
                        state_index[(dof + row) * stride + b] = positions + index;
                    }
                    for (slot, &k) in block.rail_modes.iter().enumerate() {
                        rail_mode[slot * stride + b] = k;
                    }
                }
                let runs = |indices: &[usize]| {
                    indices
                        .chunks_exact(stride)
                        .map(|row| Run::of(&row[..blocks]))
                        .collect()
                };
                Group {
                    rails,
                    states,
                    blocks,
                    stride,
                    state_runs: runs(&state_index),
                    rail_runs: runs(&rail_mode),
                    state_index,
                    rail_mode,
                    members,
                }
            })
            .collect();
        let work = groups
            .iter()
            .map(|g| {
                let rail = || vec![0.0; g.rails * g.stride];
                GroupWork {
                    state: vec![0.0; g.states * g.stride],
                    propagated: vec![0.0; (early_rows(g.rails, g.states) + g.rails) * g.stride],
                    stage_rail: rail(),
                    second_rail: rail(),
                    loads: std::array::from_fn(|_| rail()),
                    shapes: [[rail(), rail(), rail()], [rail(), rail(), rail()]],
                }
            })
            .collect();
        let in_place = match groups.as_slice() {
            [group] => group.is_track_layout(2 * positions, track.mode_count()),
            _ => false,
        };
        let mut stepper = ExponentialStepper {
            in_place,
            groups: Arc::new(groups),
            work,
            cache: Vec::new(),
            explicit_len,
            track: track.clone(),
            shape_positions: [[f64::NAN; 3]; 2],
            modal_shapes: vec![vec![0.0; track.mode_count()]; SHAPE_SLOTS],
            explicit_rates: std::array::from_fn(|_| vec![0.0; explicit_len]),
            explicit_stage: vec![0.0; explicit_len],
            path: CodePath::detected(),
        };
        stepper.propagators(step)?;
        Ok(stepper)
    }

    /// The same integrator on the baseline code path only (to check that both paths agree).
    pub fn baseline(mut self) -> Self {
        self.path = CodePath::baseline();
        self
    }

    /// The propagators for `step`, from the cache or computed now.
    fn propagators(&mut self, step: f64) -> Result<Arc<Propagators>, String> {
        let step = canonical_step(step);
        if let Some(position) = self
            .cache
            .iter()
            .position(|p| p.step.to_bits() == step.to_bits())
        {
            let found = self.cache.remove(position);
            self.cache.insert(0, found.clone());
            return Ok(found);
        }
        let groups = self
            .groups
            .iter()
            .map(|group| group_propagators(group, step))
            .collect::<Result<Vec<_>, _>>()?;
        let computed = Arc::new(Propagators { step, groups });
        self.cache.insert(0, computed.clone());
        self.cache.truncate(CACHED_STEPS);
        Ok(computed)
    }

    /// The propagators for a step of `step` (canonically rounded): those `Stepper::steps`
    /// made ready, else from the cache or computed now.
    fn propagators_for(&mut self, step: f64) -> Result<Arc<Propagators>, String> {
        let canonical = canonical_step(step);
        match self.cache.first() {
            Some(ready) if ready.step.to_bits() == canonical.to_bits() => Ok(ready.clone()),
            _ => self.propagators(step),
        }
    }

    fn step_with<S: ContactForcing>(
        &mut self,
        system: &mut S,
        propagators: &Propagators,
        time: f64,
        next: f64,
        state: &mut [f64],
    ) {
        let path = self.path;
        simd::avx2_fma(
            path,
            ExponentialStep {
                stepper: self,
                system,
                propagators,
                time,
                next,
                state,
            },
        );
    }

    /// The mode shapes of both wheels at `t`, `t + h/2`, `t + h` (`next`) in the group layouts;
    /// the one at `t` is usually the end of the previous step. Inlined into the step, so that
    /// it is compiled for the step's code path (the same bits on each).
    #[inline(always)]
    fn update_shapes<S: ContactForcing>(&mut self, system: &S, times: [f64; 3]) {
        let positions = times.map(|t| system.load_positions(t));
        // What each (wheel, slot) needs: nothing, a copy of an earlier slot, or computing.
        let mut copies: [Option<usize>; SHAPE_SLOTS] = [None; SHAPE_SLOTS];
        let mut computed = [0usize; SHAPE_SLOTS];
        let mut count = 0;
        for wheel in 0..2 {
            let held = &mut self.shape_positions[wheel];
            let x0 = positions[0][wheel];
            if held[0].to_bits() != x0.to_bits() && held[2].to_bits() == x0.to_bits() {
                for work in &mut self.work {
                    work.shapes[wheel].swap(0, 2);
                }
                held.swap(0, 2);
                self.modal_shapes.swap(3 * wheel, 3 * wheel + 2);
            }
            for slot in 0..3 {
                let x = positions[slot][wheel];
                if held[slot].to_bits() == x.to_bits() {
                    continue;
                }
                match (0..slot).find(|&s| held[s].to_bits() == x.to_bits()) {
                    Some(from) => copies[3 * wheel + slot] = Some(from),
                    None => {
                        computed[count] = 3 * wheel + slot;
                        count += 1;
                    }
                }
                held[slot] = x;
            }
        }
        // The shapes to compute, four (both wheels at t + h/2 and t + h: the usual step), two
        // or one at a time.
        let mut pending = &computed[..count];
        while !pending.is_empty() {
            let taken = match pending.len() {
                1 => 1,
                2 | 3 => 2,
                _ => 4,
            };
            let (now, rest) = pending.split_at(taken);
            let x = |index: usize| positions[index % 3][index / 3];
            match Avx2Rotation::on(self.path) {
                #[cfg(target_arch = "x86_64")]
                Some(rotation) => {
                    compute_shapes(&self.track, &rotation, &mut self.modal_shapes, now, x)
                }
                _ => compute_shapes(
                    &self.track,
                    &PortableRotation,
                    &mut self.modal_shapes,
                    now,
                    x,
                ),
            }
            if !self.in_place {
                for &index in now {
                    self.gather_shape(index / 3, index % 3);
                }
            }
            pending = rest;
        }
        // Copies last, in slot order (a slot copies an earlier one, computed or held).
        for (index, copy) in copies.iter().enumerate() {
            let Some(from) = *copy else { continue };
            let (wheel, slot) = (index / 3, index % 3);
            if !self.in_place {
                for work in &mut self.work {
                    let (low, high) = work.shapes[wheel].split_at_mut(slot);
                    high[0].copy_from_slice(&low[from]);
                }
            }
            let (low, high) = self.modal_shapes.split_at_mut(index);
            high[0].copy_from_slice(&low[3 * wheel + from]);
        }
    }

    /// The shape of `wheel` at `slot` from its mode order into the group layouts.
    #[inline(always)]
    fn gather_shape(&mut self, wheel: usize, slot: usize) {
        let modal = &self.modal_shapes[3 * wheel + slot];
        for (group, work) in self.groups.iter().zip(&mut self.work) {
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
        match self.propagators_for(step) {
            Ok(propagators) => self.step_with(system, &propagators, time, end, state),
            Err(_) => state.fill(f64::NAN),
        }
    }

    /// Equal steps, and their propagators made ready.
    fn steps(&mut self, span: f64, max_step: f64) -> Result<Steps, String> {
        let count = equal_step_count(span, max_step);
        let propagators = self.propagators(span / count)?;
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
        let positions = system.load_positions(time);
        for (wheel, x) in positions.into_iter().enumerate() {
            if let Some(slot) =
                (0..3).find(|&s| self.shape_positions[wheel][s].to_bits() == x.to_bits())
            {
                system.keep_mode_shape(wheel, x, &self.modal_shapes[3 * wheel + slot]);
            }
        }
    }
}

/// The mode shapes at the positions `x(index)` of the (wheel, slot) indices `now` (one, two or
/// four of them) into `modal_shapes[index]`.
#[inline(always)]
fn compute_shapes<R: ChainRotation>(
    track: &Track,
    rotation: &R,
    modal_shapes: &mut [Vec<f64>],
    now: &[usize],
    x: impl Fn(usize) -> f64,
) {
    match *now {
        [a] => {
            if let Ok([sa]) = modal_shapes.get_disjoint_mut([a]) {
                track.mode_shapes_by(rotation, [x(a)], [sa]);
            }
        }
        [a, b] => {
            if let Ok([sa, sb]) = modal_shapes.get_disjoint_mut([a, b]) {
                track.mode_shapes_by(rotation, [x(a), x(b)], [sa, sb]);
            }
        }
        [a, b, c, d] => {
            if let Ok([sa, sb, sc, sd]) = modal_shapes.get_disjoint_mut([a, b, c, d]) {
                track.mode_shapes_by(rotation, [x(a), x(b), x(c), x(d)], [sa, sb, sc, sd]);
            }
        }
        _ => {}
    }
}

/// The rotation chains of the mode shapes in AVX2 registers: the portable loop's
/// multiplications, additions and subtractions lane for lane (no fused multiply–add), so the
/// same bits. LLVM's vectoriser pairs and shuffles lanes in the portable loop: 4.1
/// instructions per value there, 2.2 here (K = 4N), 7 % of the exponential step's
/// instructions. Exists only where the CPU has AVX2.
#[derive(Debug, Clone, Copy)]
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
struct Avx2Rotation {
    _detected: (),
}

impl Avx2Rotation {
    /// The rotation on the AVX2 code path, `None` on any other.
    #[inline(always)]
    fn on(path: CodePath) -> Option<Avx2Rotation> {
        path.has_avx2_fma()
            .then_some(Avx2Rotation { _detected: () })
    }
}

impl ChainRotation for Avx2Rotation {
    #[inline(always)]
    fn rotate_pair(
        &self,
        chains: [Chains; 2],
        first: &mut [[f64; 4]],
        second: &mut [[f64; 4]],
    ) -> [Chains; 2] {
        #[cfg(target_arch = "x86_64")]
        {
            // SAFETY: an `Avx2Rotation` exists only on the AVX2 code path (`on`).
            #[allow(unsafe_code)] // SIMD: callable only where the CPU has AVX2
            unsafe {
                rotate_chain_pair_avx2(chains, first, second)
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        PortableRotation.rotate_pair(chains, first, second)
    }
}

/// `track::rotate_chain_pair` in AVX2 registers: `sin' = sin·C + cos·S`, `cos' = cos·C −
/// sin·S` lane for lane, rounded after every operation as there.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[allow(unsafe_code)] // SIMD: callable only where the CPU has AVX2
unsafe fn rotate_chain_pair_avx2(
    chains: [Chains; 2],
    first: &mut [[f64; 4]],
    second: &mut [[f64; 4]],
) -> [Chains; 2] {
    use std::arch::x86_64::{
        __m256d, _mm256_add_pd, _mm256_loadu_pd, _mm256_mul_pd, _mm256_set1_pd, _mm256_storeu_pd,
        _mm256_sub_pd,
    };
    // SAFETY (loads and stores): every pointer is that of a `[f64; 4]`, four values.
    let load = |values: &[f64; 4]| -> __m256d { unsafe { _mm256_loadu_pd(values.as_ptr()) } };
    let unload = |vector: __m256d| -> [f64; 4] {
        let mut values = [0.0; 4];
        unsafe { _mm256_storeu_pd(values.as_mut_ptr(), vector) };
        values
    };
    let [(sin_0, cos_0), (sin_1, cos_1)] = chains;
    let (step_sin_0, step_cos_0) = (_mm256_set1_pd(sin_0[3]), _mm256_set1_pd(cos_0[3]));
    let (step_sin_1, step_cos_1) = (_mm256_set1_pd(sin_1[3]), _mm256_set1_pd(cos_1[3]));
    let (mut s0, mut c0, mut s1, mut c1) = (load(&sin_0), load(&cos_0), load(&sin_1), load(&cos_1));
    for (t0, t1) in first.iter_mut().zip(second.iter_mut()) {
        unsafe {
            _mm256_storeu_pd(t0.as_mut_ptr(), s0);
            _mm256_storeu_pd(t1.as_mut_ptr(), s1);
        }
        (s0, c0) = (
            _mm256_add_pd(_mm256_mul_pd(s0, step_cos_0), _mm256_mul_pd(c0, step_sin_0)),
            _mm256_sub_pd(_mm256_mul_pd(c0, step_cos_0), _mm256_mul_pd(s0, step_sin_0)),
        );
        (s1, c1) = (
            _mm256_add_pd(_mm256_mul_pd(s1, step_cos_1), _mm256_mul_pd(c1, step_sin_1)),
            _mm256_sub_pd(_mm256_mul_pd(c1, step_cos_1), _mm256_mul_pd(s1, step_sin_1)),
        );
    }
    [(unload(s0), unload(c0)), (unload(s1), unload(c1))]
}

/// One step as a kernel of `simd` (built for AVX2 and FMA where the CPU has both).
struct ExponentialStep<'a, S> {
    stepper: &'a mut ExponentialStepper,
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
            stepper,
            system,
            propagators,
            time,
            next,
            state,
        } = self;
        exponential_step(stepper, system, propagators, time, next, state);
    }
}

/// Blocks per vector of the matrix–vector products: one AVX2 register, so that the columns of
/// a 12-state block (K = 4N) stay in its sixteen registers (eight spilled them: 7 % slower).
const LANES: usize = 4;

/// `out[i][b] (+)= Σ_j matrix[i][j][b]·x[j][b]` for `rows × cols` matrices, `stride` blocks (a
/// multiple of `LANES`). `out` and `x` are `[row][block]`; `matrix` is stored per group of
/// `LANES` blocks, `[lane group][i][j][lane]` (`store`), so that the products stream through it
/// once, in order. For each group of `LANES` blocks a row is summed in the order j = 0, 1, …,
/// by fused multiply–adds, so every code path gives the same bits.
#[inline(always)]
fn multiply(
    out: &mut [f64],
    matrix: &[f64],
    x: &[f64],
    rows: usize,
    cols: usize,
    stride: usize,
    init: Init,
) {
    multiply_terms(out, [matrix], [x], rows, cols, stride, init);
}

/// What the sums of `multiply` start from.
#[derive(Clone, Copy)]
enum Init<'a> {
    Zero,
    /// `out` itself (`out += matrix·x`).
    Accumulate,
    /// Another vector of the layout of `out` (`out = base + matrix·x`).
    From(&'a [f64]),
}

/// `out (+)= Σ_t matrices[t]·xs[t]`, the `T` products of `multiply` in one pass over the
/// blocks: each row summed over the terms in order, then over their columns, so the same bits
/// as `multiply` term after term (each partial row is what that would store and reload).
///
/// The usual block shapes run with the column count known at compile time (the columns of a
/// group of blocks then stay in registers) and without a bounds check per row (`operands_fit`
/// checks every length once; a check per row cost a fifth of the step at K = N). Any other
/// shape, or operands that do not fit (never, by construction), take the checked general loop.
#[inline(always)]
fn multiply_terms<const T: usize>(
    out: &mut [f64],
    matrices: [&[f64]; T],
    xs: [&[f64]; T],
    rows: usize,
    cols: usize,
    stride: usize,
    init: Init,
) {
    if !operands_fit(out, rows, &matrices, &xs, (rows, cols), stride, init) {
        return multiply_general(out, matrices, xs, rows, cols, stride, init);
    }
    // SAFETY: `operands_fit` holds, the precondition of `multiply_fixed`.
    #[allow(unsafe_code)] // unchecked indexing, the lengths checked above
    unsafe {
        match cols {
            1 => multiply_fixed::<T, 1>(out, matrices, xs, rows, stride, init),
            2 => multiply_fixed::<T, 2>(out, matrices, xs, rows, stride, init),
            3 => multiply_fixed::<T, 3>(out, matrices, xs, rows, stride, init),
            4 => multiply_fixed::<T, 4>(out, matrices, xs, rows, stride, init),
            // Every state of a block (the full propagator, 2(r + 2) columns) or more than four
            // rail modes (r columns), for every r up to 8 (K ≤ 8N).
            5 => multiply_by_terms::<T, 5>(out, matrices, xs, rows, stride, init),
            6 => multiply_by_terms::<T, 6>(out, matrices, xs, rows, stride, init),
            7 => multiply_by_terms::<T, 7>(out, matrices, xs, rows, stride, init),
            8 => multiply_by_terms::<T, 8>(out, matrices, xs, rows, stride, init),
            10 => multiply_by_terms::<T, 10>(out, matrices, xs, rows, stride, init),
            12 => multiply_by_terms::<T, 12>(out, matrices, xs, rows, stride, init),
            14 => multiply_by_terms::<T, 14>(out, matrices, xs, rows, stride, init),
            16 => multiply_by_terms::<T, 16>(out, matrices, xs, rows, stride, init),
            18 => multiply_by_terms::<T, 18>(out, matrices, xs, rows, stride, init),
            20 => multiply_by_terms::<T, 20>(out, matrices, xs, rows, stride, init),
            _ => multiply_general(out, matrices, xs, rows, cols, stride, init),
        }
    }
}

/// Whether the operands of a block product (`multiply_terms`, `update`) hold what its loops
/// read and write: `out` (and a `From` base) `out_rows × stride` values, each input
/// `cols × stride`, each matrix `rows × cols × stride`, `stride` a multiple of `LANES`.
#[inline(always)]
fn operands_fit(
    out: &[f64],
    out_rows: usize,
    matrices: &[&[f64]],
    xs: &[&[f64]],
    (rows, cols): (usize, usize),
    stride: usize,
    init: Init,
) -> bool {
    let (Some(vector), Some(input), Some(matrix)) = (
        out_rows.checked_mul(stride),
        cols.checked_mul(stride),
        rows.checked_mul(cols)
            .and_then(|entries| entries.checked_mul(stride)),
    ) else {
        return false;
    };
    let base_fits = match init {
        Init::From(base) => base.len() >= vector,
        Init::Zero | Init::Accumulate => true,
    };
    stride.is_multiple_of(LANES)
        && out.len() >= vector
        && base_fits
        && xs.iter().all(|x| x.len() >= input)
        && matrices.iter().all(|m| m.len() >= matrix)
}

/// `multiply_terms` for `COLS` columns per term.
///
/// # Safety
/// `operands_fit(out, rows, &matrices, &xs, (rows, COLS), stride, init)` holds.
#[inline(always)]
#[allow(unsafe_code)] // unchecked indexing within the lengths `operands_fit` checked
unsafe fn multiply_fixed<const T: usize, const COLS: usize>(
    out: &mut [f64],
    matrices: [&[f64]; T],
    xs: [&[f64]; T],
    rows: usize,
    stride: usize,
    init: Init,
) {
    let size = rows * COLS * LANES;
    let target_start = out.as_mut_ptr();
    // SAFETY: every `at + LANES` is within its operand (the caller's precondition).
    let lanes = |start: *const f64, at: usize| unsafe { read_lanes(start, at) };
    for lane_group in 0..stride / LANES {
        let lane = lane_group * LANES;
        let mut columns = [[[0.0; LANES]; COLS]; T];
        for (term, x) in columns.iter_mut().zip(&xs) {
            for (j, column) in term.iter_mut().enumerate() {
                *column = lanes(x.as_ptr(), j * stride + lane);
            }
        }
        for i in 0..rows {
            let at = i * stride + lane;
            let mut sum = match init {
                Init::Zero => [0.0; LANES],
                Init::Accumulate => lanes(target_start, at),
                Init::From(base) => lanes(base.as_ptr(), at),
            };
            for (matrix, term) in matrices.iter().zip(&columns) {
                let row = lane_group * size + i * COLS * LANES;
                for (j, column) in term.iter().enumerate() {
                    let entry = lanes(matrix.as_ptr(), row + j * LANES);
                    for l in 0..LANES {
                        sum[l] = entry[l].mul_add(column[l], sum[l]);
                    }
                }
            }
            // SAFETY: `at + LANES ≤ rows × stride ≤ out.len()` (the caller's precondition).
            unsafe { write_lanes(target_start, at, sum) };
        }
    }
}

/// `multiply_terms` for `COLS` > 4 columns: term after term (the columns of several terms
/// would not stay in registers), so the same bits.
///
/// # Safety
/// As `multiply_fixed`.
#[inline(always)]
#[allow(unsafe_code)] // unchecked indexing within the lengths `operands_fit` checked
unsafe fn multiply_by_terms<const T: usize, const COLS: usize>(
    out: &mut [f64],
    matrices: [&[f64]; T],
    xs: [&[f64]; T],
    rows: usize,
    stride: usize,
    init: Init,
) {
    for (term, (matrix, x)) in matrices.into_iter().zip(xs).enumerate() {
        let init = if term == 0 { init } else { Init::Accumulate };
        // SAFETY: each term's operands are among those the caller's precondition covers.
        unsafe { multiply_fixed::<1, COLS>(out, [matrix], [x], rows, stride, init) };
    }
}

/// `multiply_terms` for any shape, term after term, with checked indexing.
#[inline(always)]
fn multiply_general<const T: usize>(
    out: &mut [f64],
    matrices: [&[f64]; T],
    xs: [&[f64]; T],
    rows: usize,
    cols: usize,
    stride: usize,
    init: Init,
) {
    let size = rows * cols * LANES;
    if size == 0 {
        // No rows or no columns: nothing to sum (and no chunks to split the matrix into).
        return;
    }
    for (term, (matrix, x)) in matrices.iter().zip(&xs).enumerate() {
        let init = if term == 0 { init } else { Init::Accumulate };
        for (lane_group, block_matrix) in matrix.chunks_exact(size).enumerate() {
            let lane = lane_group * LANES;
            for (i, row_matrix) in block_matrix.chunks_exact(cols * LANES).enumerate() {
                let at = i * stride + lane;
                let target = &mut out[at..at + LANES];
                let mut sum = [0.0; LANES];
                match init {
                    Init::Zero => {}
                    Init::Accumulate => sum.copy_from_slice(target),
                    Init::From(base) => sum.copy_from_slice(&base[at..at + LANES]),
                }
                for (j, entry) in row_matrix.chunks_exact(LANES).enumerate() {
                    let value = &x[j * stride + lane..j * stride + lane + LANES];
                    for l in 0..LANES {
                        sum[l] = entry[l].mul_add(value[l], sum[l]);
                    }
                }
                target.copy_from_slice(&sum);
            }
        }
    }
}

/// The update's weights `(w1, w2, w3)` of `h·φ_k(hL)·B` (k = 1, 2, 3) from the loads of
/// stages 1, 4 and 5: `Σ_i b_i g_i = φ1·g1 + φ2·(4(g5 − g1) + (g1 − g4)) + φ3·4((g1 − g5) +
/// (g4 − g5))` (module docs). w2 and w3 are sums of differences, exactly zero for equal loads,
/// so a constant load stays exact.
#[inline(always)]
fn phi_weights(g1: f64, g4: f64, g5: f64) -> [f64; 3] {
    [
        g1,
        4.0 * (g5 - g1) + (g1 - g4),
        4.0 * ((g1 - g5) + (g4 - g5)),
    ]
}

/// `z⁺ = e^{hL} z + h Σ_i b_i(hL)·B g_i` (i = 1, 4, 5) of one group: `out` from `init`
/// (`e^{hL} z`) plus the inputs in φ-form `[D1, D2, D3, hV1]` (`GroupPropagators::inputs`)
/// times the weights `[w1, w2, w3]` (`phi_weights`, each r × blocks):
///
/// ```text
/// displacement row i:  out_i     = init_i     + D1_i·w1 + D2_i·w2 + D3_i·w3
/// rate row i:          out_{d+i} = init_{d+i} + (hV1_i·w1 + D1_i·w2 + D2_i·w3) / h
/// ```
///
/// The loads act on the rates only and the displacements' rate is the rates, so the rate rows
/// of `h·φ_{k+1}(hL)·B` are the displacement rows of `h·φ_k(hL)·B` divided by h (integration
/// by parts of `φ_k(Z) = ∫₀¹ e^{(1−θ)Z} θ^{k−1}/(k−1)! dθ`): four d × r matrices hold what
/// three s × r would, and both rows of `i` are summed in one pass, which reads D1 and D2 once.
/// Each row sums its terms in the order written, each over its columns in order, by fused
/// multiply–adds, so every code path gives the same bits.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn update(
    out: &mut [f64],
    inputs: [&[f64]; 4],
    weights: [&[f64]; 3],
    rails: usize,
    states: usize,
    stride: usize,
    inverse_step: f64,
    init: Init,
) {
    let rows = states / 2;
    let fits = operands_fit(out, states, &inputs, &weights, (rows, rails), stride, init);
    if !fits || 2 * rows != states {
        return update_general(
            out,
            inputs,
            weights,
            rows,
            rails,
            stride,
            inverse_step,
            init,
        );
    }
    // SAFETY: `operands_fit` holds, the precondition of `update_fixed`.
    #[allow(unsafe_code)] // unchecked indexing, the lengths checked above
    unsafe {
        match rails {
            1 => update_fixed::<1>(out, inputs, weights, rows, stride, inverse_step, init),
            2 => update_fixed::<2>(out, inputs, weights, rows, stride, inverse_step, init),
            3 => update_fixed::<3>(out, inputs, weights, rows, stride, inverse_step, init),
            4 => update_fixed::<4>(out, inputs, weights, rows, stride, inverse_step, init),
            5 => update_fixed::<5>(out, inputs, weights, rows, stride, inverse_step, init),
            6 => update_fixed::<6>(out, inputs, weights, rows, stride, inverse_step, init),
            7 => update_fixed::<7>(out, inputs, weights, rows, stride, inverse_step, init),
            8 => update_fixed::<8>(out, inputs, weights, rows, stride, inverse_step, init),
            _ => update_general(
                out,
                inputs,
                weights,
                rows,
                rails,
                stride,
                inverse_step,
                init,
            ),
        }
    }
}

/// `update` for `COLS` rail modes per block (the weights of a group of `LANES` blocks stay in
/// registers).
///
/// # Safety
/// `operands_fit(out, 2·rows, &inputs, &weights, (rows, COLS), stride, init)` holds.
#[inline(always)]
#[allow(unsafe_code)] // unchecked indexing within the lengths `operands_fit` checked
unsafe fn update_fixed<const COLS: usize>(
    out: &mut [f64],
    inputs: [&[f64]; 4],
    weights: [&[f64]; 3],
    rows: usize,
    stride: usize,
    inverse_step: f64,
    init: Init,
) {
    let size = rows * COLS * LANES;
    let target_start = out.as_mut_ptr();
    // SAFETY: every `at + LANES` is within its operand (the caller's precondition).
    let lanes = |start: *const f64, at: usize| unsafe { read_lanes(start, at) };
    let [d1, d2, d3, v1] = inputs.map(|m| m.as_ptr());
    for lane_group in 0..stride / LANES {
        let lane = lane_group * LANES;
        // SAFETY: each weight holds `COLS × stride` values (the precondition).
        let columns = unsafe { weight_columns::<COLS>(weights, stride, lane) };
        for i in 0..rows {
            let row = lane_group * size + i * COLS * LANES;
            let (at_displacement, at_rate) = (i * stride + lane, (rows + i) * stride + lane);
            let base = |at: usize| match init {
                Init::Zero => [0.0; LANES],
                Init::Accumulate => lanes(target_start, at),
                Init::From(base) => lanes(base.as_ptr(), at),
            };
            let bases = [base(at_displacement), base(at_rate)];
            // SAFETY: `row + COLS·LANES ≤ rows × COLS × stride`, the length of each input, and
            // both `at + LANES ≤ 2·rows × stride ≤ out.len()` (the precondition).
            unsafe {
                let [displacement, rate] =
                    update_row(bases, [d1, d2, d3, v1], &columns, row, inverse_step);
                write_lanes(target_start, at_displacement, displacement);
                write_lanes(target_start, at_rate, rate);
            }
        }
    }
}

/// The weights `[w1, w2, w3]` of `COLS` rail modes of the `LANES` blocks from `lane`.
///
/// # Safety
/// Each weight holds `COLS × stride` values and `lane + LANES ≤ stride`.
#[inline(always)]
#[allow(unsafe_code)] // unchecked reads within the lengths the caller checked
unsafe fn weight_columns<const COLS: usize>(
    weights: [&[f64]; 3],
    stride: usize,
    lane: usize,
) -> [[[f64; LANES]; COLS]; 3] {
    let mut columns = [[[0.0; LANES]; COLS]; 3];
    for (term, weight) in columns.iter_mut().zip(weights) {
        for (j, column) in term.iter_mut().enumerate() {
            // SAFETY: within the weight (the caller's precondition).
            *column = unsafe { read_lanes(weight.as_ptr(), j * stride + lane) };
        }
    }
    columns
}

/// One degree of freedom of `update` for `LANES` blocks: its displacement and rate rows from
/// `bases` (those of `e^{hL} z`), `D1·w1 + D2·w2 + D3·w3` and `(hV1·w1 + D1·w2 + D2·w3) / h`
/// added, the inputs `[D1, D2, D3, hV1]` read at `row`.
///
/// # Safety
/// Each input holds `row + COLS·LANES` values.
#[inline(always)]
#[allow(unsafe_code)] // unchecked reads within the lengths the caller checked
unsafe fn update_row<const COLS: usize>(
    bases: [[f64; LANES]; 2],
    [d1, d2, d3, v1]: [*const f64; 4],
    columns: &[[[f64; LANES]; COLS]; 3],
    row: usize,
    inverse_step: f64,
) -> [[f64; LANES]; 2] {
    let [displacement, mut rate] = bases;
    // SAFETY (both): within each input (the caller's precondition).
    let displacement = unsafe { add_terms(displacement, [d1, d2, d3], columns, row) };
    let rate_sum = unsafe { add_terms([0.0; LANES], [v1, d1, d2], columns, row) };
    for l in 0..LANES {
        rate[l] = rate_sum[l].mul_add(inverse_step, rate[l]);
    }
    [displacement, rate]
}

/// `source[at..at + LANES]`.
///
/// # Safety
/// `source` is valid for reads of `at + LANES` values.
#[inline(always)]
#[allow(unsafe_code)] // an unchecked read within the length the caller checked
unsafe fn read_lanes(source: *const f64, at: usize) -> [f64; LANES] {
    // SAFETY: within the source (the caller's precondition); `[f64; LANES]` has the
    // alignment of `f64`.
    unsafe { source.add(at).cast::<[f64; LANES]>().read() }
}

/// `target[at..at + LANES] = value`.
///
/// # Safety
/// `target` is valid for writes of `at + LANES` values.
#[inline(always)]
#[allow(unsafe_code)] // an unchecked write within the length the caller checked
unsafe fn write_lanes(target: *mut f64, at: usize, value: [f64; LANES]) {
    // SAFETY: within the target (the caller's precondition); `[f64; LANES]` has the
    // alignment of `f64`.
    unsafe { target.add(at).cast::<[f64; LANES]>().write(value) };
}

/// `sum + Σ_t Σ_j matrices[t][row + j·LANES]·weights[t][j]`, term after term, each over its
/// columns in order (fused multiply–adds).
///
/// # Safety
/// Each matrix holds `row + COLS·LANES` values.
#[inline(always)]
#[allow(unsafe_code)] // unchecked reads within the lengths the caller checked
unsafe fn add_terms<const COLS: usize>(
    mut sum: [f64; LANES],
    matrices: [*const f64; 3],
    weights: &[[[f64; LANES]; COLS]; 3],
    row: usize,
) -> [f64; LANES] {
    for (matrix, weight) in matrices.into_iter().zip(weights) {
        for (j, weight) in weight.iter().enumerate() {
            // SAFETY: within the matrix (the caller's precondition).
            let entry = unsafe { read_lanes(matrix, row + j * LANES) };
            for l in 0..LANES {
                sum[l] = entry[l].mul_add(weight[l], sum[l]);
            }
        }
    }
    sum
}

/// `update` for any shape, with checked indexing (the same sums).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn update_general(
    out: &mut [f64],
    inputs: [&[f64]; 4],
    weights: [&[f64]; 3],
    rows: usize,
    cols: usize,
    stride: usize,
    inverse_step: f64,
    init: Init,
) {
    let size = rows * cols * LANES;
    let [d1, d2, d3, v1] = inputs;
    for lane_group in 0..stride / LANES {
        let lane = lane_group * LANES;
        let weight = |w: usize, j: usize, l: usize| weights[w][j * stride + lane + l];
        for i in 0..rows {
            let row = lane_group * size + i * cols * LANES;
            let (at_displacement, at_rate) = (i * stride + lane, (rows + i) * stride + lane);
            let base = |out: &[f64], at: usize| {
                let mut sum = [0.0; LANES];
                match init {
                    Init::Zero => {}
                    Init::Accumulate => sum.copy_from_slice(&out[at..at + LANES]),
                    Init::From(base) => sum.copy_from_slice(&base[at..at + LANES]),
                }
                sum
            };
            let mut displacement = base(out, at_displacement);
            let mut rate_sum = [0.0; LANES];
            for (sum, matrices) in [
                (&mut displacement, [d1, d2, d3]),
                (&mut rate_sum, [v1, d1, d2]),
            ] {
                for (w, matrix) in matrices.into_iter().enumerate() {
                    for j in 0..cols {
                        for (l, s) in sum.iter_mut().enumerate() {
                            *s = matrix[row + j * LANES + l].mul_add(weight(w, j, l), *s);
                        }
                    }
                }
            }
            let mut rate = base(out, at_rate);
            for (r, s) in rate.iter_mut().zip(rate_sum) {
                *r = s.mul_add(inverse_step, *r);
            }
            out[at_displacement..at_displacement + LANES].copy_from_slice(&displacement);
            out[at_rate..at_rate + LANES].copy_from_slice(&rate);
        }
    }
}

/// What the update adds to a group's state besides the state itself (`propagate_update`).
#[derive(Clone, Copy)]
struct UpdateOperands<'a> {
    /// The early rows of `e^{hL} z` (`early_rows`, computed before the stages).
    early_rows: &'a [f64],
    /// The other rows of `e^{hL}` (`GroupPropagators::propagation`).
    propagation: &'a [f64],
    /// `[D1, D2, D3, hV1]` and the weights `[w1, w2, w3]` of `update`.
    inputs: [&'a [f64]; 4],
    weights: [&'a [f64]; 3],
}

/// Whether `propagate_update` sums the propagation and the update in one pass for blocks of
/// `rails` rail modes and `states` states: K = N (one rail mode and its sleeper mode, and a
/// rail mode alone) and two rail modes per sleeper mode, whose state columns and weights stay
/// in the sixteen AVX2 registers. Wider blocks (K ≥ 3N), whose step is bound by reading their
/// matrices rather than their vectors, keep the two passes.
fn fused_update(rails: usize, states: usize) -> bool {
    matches!((rails, states), (1, 2) | (1, 6) | (2, 8))
}

/// The rows of `e^{hL} z` the step sums before the stages: the rail rows, which stage 4
/// starts from, where the update sums the others (`fused_update`); otherwise all of them.
fn early_rows(rails: usize, states: usize) -> usize {
    if fused_update(rails, states) {
        rails
    } else {
        states
    }
}

/// `z⁺ = e^{hL} z + h Σ_i b_i(hL)·B g_i` of one group, written over `z` (`[row][block]`,
/// `shape` = (r, s, stride)), for the shapes of `fused_update`: the early product gave the rail
/// rows of `e^{hL} z` and the others are summed here, in one pass per group of `LANES` blocks
/// that reads their state, sums each row of `e^{hL} z` and adds the update to it. The state is
/// read once and the other rows of `e^{hL} z` are never stored, so that at K = N more of the
/// step's vectors stay in the first-level cache beside its matrices (cachegrind: a quarter
/// fewer write misses, a tenth fewer instructions per step). The bits of `multiply` then
/// `update`: the same sums in the same order. Other shapes, whose early product gave all of
/// `e^{hL} z` (the step adds their update to it where it is), and operands that do not fit
/// (never, by construction) take the two checked passes.
#[inline(always)]
fn propagate_update(
    z: &mut [f64],
    operands: UpdateOperands,
    (rails, states, stride): (usize, usize, usize),
    inverse_step: f64,
) {
    let UpdateOperands {
        early_rows,
        propagation,
        inputs,
        weights,
    } = operands;
    // What the two passes would read and write: the other rows of e^{hL} z from `z`, then
    // the update of every row of `z`.
    let fits = fused_update(rails, states)
        && operands_fit(
            early_rows,
            rails,
            &[propagation],
            &[&*z],
            (states - rails, states),
            stride,
            Init::Zero,
        )
        && operands_fit(
            z,
            states,
            &inputs,
            &weights,
            (states / 2, rails),
            stride,
            Init::Zero,
        );
    if fits {
        // SAFETY: both `operands_fit` hold, the precondition of `propagate_update_fixed`.
        #[allow(unsafe_code)] // unchecked indexing, the lengths checked above
        unsafe {
            match (rails, states) {
                (1, 2) => return propagate_update_fixed::<1, 2>(z, operands, stride, inverse_step),
                (1, 6) => return propagate_update_fixed::<1, 6>(z, operands, stride, inverse_step),
                (2, 8) => return propagate_update_fixed::<2, 8>(z, operands, stride, inverse_step),
                _ => {}
            }
        }
    }
    propagate_update_two_pass(z, operands, (rails, states, stride), inverse_step);
}

/// `propagate_update` for any shape in two passes with checked indexing: `e^{hL} z` into a
/// vector of its own (the early rows, then the others), then `update` from it (the same sums).
fn propagate_update_two_pass(
    z: &mut [f64],
    operands: UpdateOperands,
    (rails, states, stride): (usize, usize, usize),
    inverse_step: f64,
) {
    let early = early_rows(rails, states).min(states);
    let mut full = vec![0.0; states * stride];
    let (early_part, other_part) = full.split_at_mut(early * stride);
    let given = early_part.len().min(operands.early_rows.len());
    early_part[..given].copy_from_slice(&operands.early_rows[..given]);
    multiply(
        other_part,
        operands.propagation,
        z,
        states - early,
        states,
        stride,
        Init::Zero,
    );
    update(
        z,
        operands.inputs,
        operands.weights,
        rails,
        states,
        stride,
        inverse_step,
        Init::From(&full),
    );
}

/// `propagate_update` in one pass for blocks of `R` rail modes and `S` states.
///
/// # Safety
/// `z` holds `S × stride` values, `early_rows` and each weight `R × stride`, `propagation`
/// `(S − R) × S × stride`, each input `S/2 × R × stride`, `stride` a multiple of `LANES`.
#[inline(always)]
#[allow(unsafe_code)] // unchecked indexing within the lengths the caller checked
unsafe fn propagate_update_fixed<const R: usize, const S: usize>(
    z: &mut [f64],
    operands: UpdateOperands,
    stride: usize,
    inverse_step: f64,
) {
    let rows = S / 2;
    let (matrix_size, input_size) = ((S - R) * S * LANES, rows * R * LANES);
    let target = z.as_mut_ptr();
    // SAFETY: every `at + LANES` is within its operand (the caller's precondition).
    let lanes = |start: *const f64, at: usize| unsafe { read_lanes(start, at) };
    let UpdateOperands {
        early_rows,
        propagation,
        inputs,
        weights,
    } = operands;
    let [d1, d2, d3, v1] = inputs.map(|m| m.as_ptr());
    for lane_group in 0..stride / LANES {
        let lane = lane_group * LANES;
        // The whole state of these blocks, read before any of it is written.
        let mut state = [[0.0; LANES]; S];
        for (j, column) in state.iter_mut().enumerate() {
            *column = lanes(target, j * stride + lane);
        }
        // SAFETY: each weight holds `R × stride` values (the precondition).
        let columns = unsafe { weight_columns::<R>(weights, stride, lane) };
        // Where row R + k of e^{hL} is: `at(k) + S·LANES ≤ (S − R) × S × stride`, the length of
        // `propagation` (the precondition), for every k < S − R.
        let at = |k: usize| lane_group * matrix_size + k * S * LANES;
        let matrix = propagation.as_ptr();
        for i in 0..rows {
            let row = lane_group * input_size + i * R * LANES;
            let (at_displacement, at_rate) = (i * stride + lane, (rows + i) * stride + lane);
            // SAFETY (both products): i − R and S/2 + i − R are below S − R (above).
            let displacement_base = if i < R {
                lanes(early_rows.as_ptr(), at_displacement)
            } else {
                unsafe { row_product(matrix, at(i - R), &state) }
            };
            let rate_base = unsafe { row_product(matrix, at(rows + i - R), &state) };
            // `update_fixed`'s sums. SAFETY: `row + R·LANES ≤ S/2 × R × stride`, the length of
            // each input, and both `at + LANES ≤ S × stride ≤ z.len()` (the precondition).
            unsafe {
                let bases = [displacement_base, rate_base];
                let [displacement, rate] =
                    update_row(bases, [d1, d2, d3, v1], &columns, row, inverse_step);
                write_lanes(target, at_displacement, displacement);
                write_lanes(target, at_rate, rate);
            }
        }
    }
}

/// `Σ_j matrix[row + j·LANES]·state[j]`, summed over j in order from zero by fused
/// multiply–adds: `multiply_fixed`'s sum for one row. A function, not a closure, so that it is
/// compiled for the caller's code path wherever it is inlined.
///
/// # Safety
/// `matrix` holds `row + S·LANES` values.
#[inline(always)]
#[allow(unsafe_code)] // unchecked reads within the length the caller checked
unsafe fn row_product<const S: usize>(
    matrix: *const f64,
    row: usize,
    state: &[[f64; LANES]; S],
) -> [f64; LANES] {
    let mut sum = [0.0; LANES];
    for (j, column) in state.iter().enumerate() {
        // SAFETY: within the matrix (the caller's precondition).
        let entry = unsafe { read_lanes(matrix, row + j * LANES) };
        for l in 0..LANES {
            sum[l] = entry[l].mul_add(column[l], sum[l]);
        }
    }
    sum
}

/// Where the rail-mode displacements of a stage are.
#[derive(Clone, Copy)]
enum Rails<'a> {
    /// The first rows of the gathered state (the stage at t).
    State,
    /// The first rows of the track state itself (the stage at t; one group in the track's
    /// layout, `ExponentialStepper::in_place`).
    Track(&'a [f64]),
    /// The stage rows computed for stage 3, 4 or 5.
    Stage,
    /// Stage 2's rows.
    Second,
}

/// The two wheels' mode shapes at `slot` in a group's layout: the group's own `shapes`, or (one
/// group in the mode order, `ExponentialStepper::in_place`) the shapes in mode order `modal`.
#[inline(always)]
fn wheel_shapes<'a>(
    shapes: &'a [[Vec<f64>; 3]; 2],
    modal: Option<&'a [Vec<f64>]>,
    slot: usize,
) -> [&'a [f64]; 2] {
    match modal {
        Some(modal) => [&modal[slot], &modal[3 + slot]],
        None => [&shapes[0][slot], &shapes[1][slot]],
    }
}

/// `Σ_groups shape · q` for each wheel: the rail displacement under it (`dot` stops at the
/// shorter slice, the rail rows); on the AVX2 path both wheels in one pass (`dot_pair_avx2`).
#[inline(always)]
fn rail_under(
    work: &[GroupWork],
    modal: Option<&[Vec<f64>]>,
    rails: Rails,
    slot: usize,
    path: CodePath,
) -> [f64; 2] {
    let mut total = [-0.0; 2];
    for w in work {
        let q = match rails {
            Rails::State => &w.state,
            Rails::Track(state) => state,
            Rails::Stage => &w.stage_rail,
            Rails::Second => &w.second_rail,
        };
        let shapes = wheel_shapes(&w.shapes, modal, slot);
        #[cfg(target_arch = "x86_64")]
        let under = if path.has_avx2_fma() {
            // SAFETY: the path has AVX2 only where the CPU was found to have it.
            #[allow(unsafe_code)] // SIMD: callable only where the CPU has AVX2
            unsafe {
                dot_pair_avx2(shapes, q)
            }
        } else {
            shapes.map(|shape| dot(shape, q))
        };
        #[cfg(not(target_arch = "x86_64"))]
        let under = shapes.map(|shape| dot(shape, q));
        for (sum, under) in total.iter_mut().zip(under) {
            *sum += under;
        }
    }
    total
}

/// `[dot(a[0], b), dot(a[1], b)]` in one pass over `b` in AVX2 registers: `dot`'s eight
/// partial sums, each a multiplication then an addition as there, and its final sums, so the
/// same bits. In portable code LLVM pairs the two shapes' lanes and shuffles them (more
/// instructions than two `dot`s); the two `dot`s read `b` twice.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[allow(unsafe_code)] // SIMD: callable only where the CPU has AVX2
unsafe fn dot_pair_avx2(a: [&[f64]; 2], b: &[f64]) -> [f64; 2] {
    use std::arch::x86_64::{
        __m256d, _mm256_add_pd, _mm256_loadu_pd, _mm256_mul_pd, _mm256_setzero_pd, _mm256_storeu_pd,
    };
    const LANES: usize = 8;
    let len = a[0].len().min(b.len());
    if a[1].len().min(b.len()) != len {
        // Shapes of different lengths (not a case the step has): `dot` each.
        return a.map(|shape| dot(shape, b));
    }
    let (a0, a1, b) = (&a[0][..len], &a[1][..len], &b[..len]);
    let (a0_chunks, a0_tail) = a0.as_chunks::<LANES>();
    let (a1_chunks, a1_tail) = a1.as_chunks::<LANES>();
    let (b_chunks, b_tail) = b.as_chunks::<LANES>();
    // SAFETY (loads and stores): every pointer is that of a `[f64; 8]`, at lane 0 or 4.
    let halves = |values: &[f64; LANES]| -> [__m256d; 2] {
        let at = values.as_ptr();
        unsafe { [_mm256_loadu_pd(at), _mm256_loadu_pd(at.add(4))] }
    };
    let unload = |vectors: [__m256d; 2]| -> [f64; LANES] {
        let mut values = [0.0; LANES];
        let at = values.as_mut_ptr();
        unsafe {
            _mm256_storeu_pd(at, vectors[0]);
            _mm256_storeu_pd(at.add(4), vectors[1]);
        }
        values
    };
    let mut partial_0 = [_mm256_setzero_pd(); 2];
    let mut partial_1 = [_mm256_setzero_pd(); 2];
    for ((x0, x1), y) in a0_chunks.iter().zip(a1_chunks).zip(b_chunks) {
        let (x0, x1, y) = (halves(x0), halves(x1), halves(y));
        for half in 0..2 {
            partial_0[half] = _mm256_add_pd(partial_0[half], _mm256_mul_pd(x0[half], y[half]));
            partial_1[half] = _mm256_add_pd(partial_1[half], _mm256_mul_pd(x1[half], y[half]));
        }
    }
    // `dot`'s final sums.
    let tail = |x: &[f64]| -> f64 { x.iter().zip(b_tail).map(|(x, y)| x * y).sum() };
    [
        unload(partial_0).iter().sum::<f64>() + tail(a0_tail),
        unload(partial_1).iter().sum::<f64>() + tail(a1_tail),
    ]
}

/// `g_i = P_1·shape_1 + P_2·shape_2` of stage `stage + 1` (shapes at `slot`), and in the same
/// pass what later stages read of it: after g2 `g2 − g1` (stage 3), after g3 the sum `g2 + g3`
/// (stages 4 and 5), after g4 `¼(g4 − g1)` and `(g2 + g3) − g1 − g4` (stage 5), after g5 the
/// update's weights of φ2 and φ3 (`phi_weights`). Each combination is zero for equal loads, so
/// a constant load stays exact.
#[inline(always)]
fn set_loads(
    work: &mut [GroupWork],
    modal: Option<&[Vec<f64>]>,
    stage: usize,
    slot: usize,
    forces: [f64; 2],
) {
    let load = |s1: &f64, s2: &f64| forces[0] * s1 + forces[1] * s2;
    for w in work {
        let GroupWork { loads, shapes, .. } = w;
        let shapes = wheel_shapes(shapes, modal, slot);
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

/// `y = y0 + Σ weight·k` over the explicit states (the classical tableau of the scheme).
#[inline(always)]
fn explicit_stage(stage: &mut [f64], start: &[f64], rates: &[Vec<f64>], weights: &[f64]) {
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
fn stage_rails(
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
fn exponential_step<S: ContactForcing>(
    stepper: &mut ExponentialStepper,
    system: &mut S,
    propagators: &Propagators,
    time: f64,
    next: f64,
    state: &mut [f64],
) {
    // `next` is `time + h` up to round-off (exactly the end of the call on its last step).
    let step = propagators.step;
    let (half, inverse_step) = (0.5 * step, 1.0 / step);
    stepper.update_shapes(system, [time, time + half, next]);
    let path = stepper.path;
    let ExponentialStepper {
        groups,
        work,
        explicit_len,
        in_place,
        modal_shapes,
        explicit_rates: rates,
        explicit_stage: stage,
        ..
    } = stepper;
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
    let rail = rail_under(work, modal, start, 0, path);
    let forces = system.contact_forces(time, explicit, rail, &mut rates[0]);
    set_loads(work, modal, 0, 0, forces);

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
    let rail = rail_under(work, modal, Rails::Second, 1, path);
    explicit_stage(stage, explicit, &rates[..1], &[half]);
    let forces = system.contact_forces(time + half, stage, rail, &mut rates[1]);
    set_loads(work, modal, 1, 1, forces);

    // Stage 3 at t + h/2.
    stage_rails(
        groups,
        work,
        propagators,
        Start::Second,
        &[(HALF_PHI2, COMBINATION)],
    );
    let rail = rail_under(work, modal, Rails::Stage, 1, path);
    explicit_stage(stage, explicit, &rates[..2], &[0.0, half]);
    let forces = system.contact_forces(time + half, stage, rail, &mut rates[2]);
    set_loads(work, modal, 2, 1, forces);

    // Stage 4 at t + h (a43 = a42).
    stage_rails(
        groups,
        work,
        propagators,
        Start::Full,
        &[(A41, 0), (A42, SUM_2_3)],
    );
    let rail = rail_under(work, modal, Rails::Stage, 2, path);
    explicit_stage(stage, explicit, &rates[..3], &[0.0, half, half]);
    let forces = system.contact_forces(next, stage, rail, &mut rates[3]);
    set_loads(work, modal, 3, 2, forces);

    // Stage 5 at t + h/2 (a53 = a52).
    stage_rails(
        groups,
        work,
        propagators,
        Start::Second,
        &[(HALF_PHI2, COMBINATION), (A52, SECOND_COMBINATION)],
    );
    let rail = rail_under(work, modal, Rails::Stage, 1, path);
    explicit_stage(
        stage,
        explicit,
        &rates[..4],
        &[0.25 * step, 0.125 * step, 0.125 * step, 0.0],
    );
    let forces = system.contact_forces(time + half, stage, rail, &mut rates[4]);
    set_loads(work, modal, 4, 1, forces);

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

/// Row-major `rows × cols` entries of `matrix` into the layout of `multiply`
/// (`[lane group][i][j][lane]`) at `block`.
fn store(
    target: &mut [f64],
    matrix: &DMatrix<f64>,
    rows: usize,
    cols: usize,
    block: usize,
    blocks: usize,
) {
    debug_assert_eq!(target.len(), rows * cols * blocks);
    let base = (block / LANES) * rows * cols * LANES + block % LANES;
    for i in 0..rows {
        for j in 0..cols {
            target[base + (i * cols + j) * LANES] = matrix[(i, j)];
        }
    }
}

/// The propagators of every block of `group` for `step`.
fn group_propagators(group: &Group, step: f64) -> Result<GroupPropagators, String> {
    let (r, s, n) = (group.rails, group.states, group.stride);
    let mut out = GroupPropagators {
        early_propagation: vec![0.0; (early_rows(r, s) + r) * s * n],
        propagation: vec![0.0; (s - early_rows(r, s)) * s * n],
        stage: std::array::from_fn(|_| vec![0.0; r * r * n]),
        inputs: std::array::from_fn(|_| vec![0.0; s / 2 * r * n]),
    };
    for (b, block) in group.members.iter().enumerate() {
        let full = BlockFunctions::new(block, step)?;
        let half = BlockFunctions::new(block, 0.5 * step)?;
        let early = early_rows(r, s);
        let early_propagation = DMatrix::from_fn(early + r, s, |i, j| {
            if i < early {
                full.exponential[(i, j)]
            } else {
                half.exponential[(i - early, j)]
            }
        });
        store(
            &mut out.early_propagation,
            &early_propagation,
            early + r,
            s,
            b,
            n,
        );
        let propagation = full.exponential.rows(early, s - early).into_owned();
        store(&mut out.propagation, &propagation, s - early, s, b, n);
        let StageCoefficients {
            a21,
            a32,
            a41,
            a42,
            a52,
        } = StageCoefficients::new(&half, &full);
        // In the order of `A21`, `HALF_PHI2` (= a32), `A52`, `A41`, `A42`.
        for (target, matrix) in out.stage.iter_mut().zip([a21, a32, a52, a41, a42]) {
            store(target, &matrix, r, r, b, n);
        }
        // In the order of `update`: D1, D2, D3, then h·V1.
        let [q1, q2, q3] = &full.phi;
        let d = s / 2;
        for (target, phi) in out.inputs.iter_mut().zip([q1, q2, q3]) {
            store(target, &phi.rows(0, d).into_owned(), d, r, b, n);
        }
        store(&mut out.inputs[3], &(q1.rows(d, d) * step), d, r, b, n);
    }
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
    if !(finite(&out.early_propagation)
        && finite(&out.propagation)
        && out.stage.iter().all(|m| finite(m))
        && out.inputs.iter().all(|m| finite(m)))
    {
        return Err(format!(
            "the track's exact propagators over {step} s are not finite (track parameters \
             beyond any physical range)"
        ));
    }
    Ok(out)
}

/// The stage coefficients `h·a_ij(hL)·B` of one block (module docs) that the step stores, from
/// its functions over `h/2` and `h`; the others follow from them.
struct StageCoefficients {
    /// `½h·φ1(hL/2)·B`.
    a21: DMatrix<f64>,
    /// `h·φ2(hL/2)·B`.
    a32: DMatrix<f64>,
    /// `h(φ1(hL) − 2φ2(hL))·B`.
    a41: DMatrix<f64>,
    /// `h·φ2(hL)·B` (= a43).
    a42: DMatrix<f64>,
    /// `h(½φ2(hL/2) − φ3(hL) + ¼φ2(hL) − ½φ3(hL/2))·B` (= a53).
    a52: DMatrix<f64>,
}

impl StageCoefficients {
    fn new(half: &BlockFunctions, full: &BlockFunctions) -> Self {
        // P_k = h·φ_k(hL/2)·B, Q_k = h·φ_k(hL)·B.
        let [p1, p2, p3] = half.phi.clone().map(|m| m * 2.0);
        let [q1, q2, q3] = &full.phi;
        StageCoefficients {
            a21: &p1 * 0.5,
            a41: q1 - q2 * 2.0,
            a42: q2.clone(),
            a52: &p2 * 0.5 - q3 + q2 * 0.25 - &p3 * 0.5,
            a32: p2,
        }
    }

    /// `a31 = ½φ1(hL/2) − φ2(hL/2)`.
    #[cfg(test)]
    fn a31(&self) -> DMatrix<f64> {
        &self.a21 - &self.a32
    }

    /// `a54 = ¼φ2(hL/2) − a52`.
    #[cfg(test)]
    fn a54(&self) -> DMatrix<f64> {
        &self.a32 * 0.25 - &self.a52
    }

    /// `a51 = ½φ1(hL/2) − 2·a52 − a54`.
    #[cfg(test)]
    fn a51(&self) -> DMatrix<f64> {
        &self.a21 - &self.a52 * 2.0 - self.a54()
    }
}

/// `e^{τL}` and `φ_k(τL)·τB` (k = 1, 2, 3; only the columns of the rail-mode loads) of one
/// block, in the block's state order (displacements, then rates).
struct BlockFunctions {
    exponential: DMatrix<f64>,
    phi: [DMatrix<f64>; 3],
}

impl BlockFunctions {
    fn new(block: &TrackBlock, tau: f64) -> Result<Self, String> {
        let dof = block.dof();
        let rails = block.rail_modes.len();
        let states = 2 * dof;
        let mass = DMatrix::from_row_slice(dof, dof, &block.mass);
        let damping = DMatrix::from_row_slice(dof, dof, &block.damping);
        let stiffness = DMatrix::from_row_slice(dof, dof, &block.stiffness);
        let inverse_mass = mass
            .try_inverse()
            .ok_or_else(|| "a track block has a singular mass matrix".to_owned())?;
        // Each rate scaled by its degree of freedom's natural frequency: ẋ = ω ṽ.
        let frequency: Vec<f64> = (0..dof)
            .map(|i| {
                let omega = (block.stiffness[i * dof + i] / block.mass[i * dof + i]).sqrt();
                if omega.is_finite() && omega > 1.0 {
                    omega
                } else {
                    1.0
                }
            })
            .collect();
        let size = states + 3 * rails;
        let mut augmented = DMatrix::<f64>::zeros(size, size);
        let minus_ks = -(&inverse_mass * &stiffness);
        let minus_cs = -(&inverse_mass * &damping);
        for i in 0..dof {
            // d x_i/dt = ω_i ṽ_i
            augmented[(i, dof + i)] = tau * frequency[i];
            for j in 0..dof {
                // d ṽ_i/dt = (−M⁻¹K x − M⁻¹C ω ṽ)_i / ω_i
                augmented[(dof + i, j)] = tau * minus_ks[(i, j)] / frequency[i];
                augmented[(dof + i, dof + j)] =
                    tau * minus_cs[(i, j)] * frequency[j] / frequency[i];
            }
        }
        for slot in 0..rails {
            // τB: the generalized load of rail slot `slot` on its rail-mode equation.
            let mut load = vec![0.0; dof];
            load[slot] = block.load_factor;
            let load = &inverse_mass * nalgebra::DVector::from_vec(load);
            for i in 0..dof {
                augmented[(dof + i, states + slot)] = tau * load[i] / frequency[i];
            }
            // The chain that makes φ2 and φ3 appear in the next column blocks.
            augmented[(states + slot, states + rails + slot)] = 1.0;
            augmented[(states + rails + slot, states + 2 * rails + slot)] = 1.0;
        }
        let exponential = augmented.exp();
        // Undo the scaling: rows of rates times ω, columns of rates divided by ω.
        let scale_row = |i: usize| if i >= dof { frequency[i - dof] } else { 1.0 };
        let mut propagator = DMatrix::<f64>::zeros(states, states);
        for i in 0..states {
            for j in 0..states {
                propagator[(i, j)] = exponential[(i, j)] * scale_row(i) / scale_row(j);
            }
        }
        let phi = [0, 1, 2].map(|k| {
            let mut matrix = DMatrix::<f64>::zeros(states, rails);
            for i in 0..states {
                for slot in 0..rails {
                    matrix[(i, slot)] = exponential[(i, states + k * rails + slot)] * scale_row(i);
                }
            }
            matrix
        });
        Ok(BlockFunctions {
            exponential: propagator,
            phi,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::test_values::values;

    /// The unchecked loops of `multiply_terms` give the bits of the checked general loop for
    /// every column count they are compiled for, every start and one to three terms; operands
    /// that do not fit take the general loop.
    #[test]
    fn unchecked_products_give_the_bits_of_the_checked_loop() {
        let stride = 3 * LANES;
        for (rows, cols) in [
            (1, 1),
            (2, 2),
            (3, 3),
            (4, 4),
            (6, 6),
            (4, 12),
            (12, 4),
            (20, 20),
            (14, 14),
            (5, 14),
            (14, 5),
            (18, 18),
            (7, 18),
            (18, 7),
            (5, 9),
        ] {
            let matrices: Vec<Vec<f64>> = (0..3)
                .map(|t| values(rows * cols * stride, 10 + t))
                .collect();
            let xs: Vec<Vec<f64>> = (0..3).map(|t| values(cols * stride, 20 + t)).collect();
            let base = values(rows * stride, 30);
            let start = values(rows * stride, 40);
            for init in [Init::Zero, Init::Accumulate, Init::From(&base)] {
                let mut fast = [start.clone(), start.clone(), start.clone()];
                let mut checked = fast.clone();
                multiply(&mut fast[0], &matrices[0], &xs[0], rows, cols, stride, init);
                multiply_general(
                    &mut checked[0],
                    [&matrices[0]],
                    [&xs[0]],
                    rows,
                    cols,
                    stride,
                    init,
                );
                let (m, x) = ([&matrices[0][..], &matrices[1]], [&xs[0][..], &xs[1]]);
                multiply_terms(&mut fast[1], m, x, rows, cols, stride, init);
                multiply_general(&mut checked[1], m, x, rows, cols, stride, init);
                let (m, x) = (
                    [&matrices[0][..], &matrices[1], &matrices[2]],
                    [&xs[0][..], &xs[1], &xs[2]],
                );
                multiply_terms(&mut fast[2], m, x, rows, cols, stride, init);
                multiply_general(&mut checked[2], m, x, rows, cols, stride, init);
                for (terms, (f, c)) in fast.iter().zip(&checked).enumerate() {
                    let same = f.iter().zip(c).all(|(a, b)| a.to_bits() == b.to_bits());
                    assert!(same, "{rows} × {cols}, {} terms", terms + 1);
                    assert!(f.iter().zip(&start).any(|(a, b)| a != b), "{rows} × {cols}");
                }
            }
            // No rows, or no columns: nothing changes (and nothing panics).
            for (no_rows, no_cols) in [(0, cols), (rows, 0)] {
                let mut untouched = start.clone();
                let (m, x) = ([&matrices[0][..]], [&xs[0][..]]);
                multiply_terms(&mut untouched, m, x, no_rows, no_cols, stride, Init::Zero);
                assert_eq!(untouched, start, "{no_rows} × {no_cols}");
            }
            // One input too short: `multiply_terms` does not take the unchecked loops for it.
            let short = &xs[0][..cols * stride - 1];
            let (m, shape) = ([&matrices[0][..]], (rows, cols));
            assert!(!operands_fit(
                &start,
                rows,
                &m,
                &[short],
                shape,
                stride,
                Init::Zero
            ));
            assert!(operands_fit(
                &start,
                rows,
                &m,
                &[&xs[0][..]],
                shape,
                stride,
                Init::Zero
            ));
        }
    }

    /// A stepper over a track of one to four rail modes per bay (and bays without a sleeper
    /// mode: N = 7, K = 29, groups of several shapes), with its propagators at 78 µs and the mode
    /// shapes at the three instants close to each other, as in a step (the load combinations
    /// are differences), and its mode count.
    fn stepper_with_near_shapes() -> (ExponentialStepper, Arc<Propagators>, usize) {
        let mut track_params = crate::model::scenarios::Scenario::S1.parameters().track;
        track_params.sleeper_count = 7;
        track_params.mode_count = 29;
        let track = Track::new(&track_params);
        let step = 78e-6;
        let mut stepper =
            ExponentialStepper::new(&track, 3, step).unwrap_or_else(|e| panic!("{e}"));
        let propagators = stepper.propagators(step).unwrap_or_else(|e| panic!("{e}"));
        assert!(stepper.groups.len() >= 3, "groups of several shapes");
        let groups = stepper.groups.clone();
        for (g, w) in groups.iter().zip(stepper.work.iter_mut()) {
            let len = g.rails * g.stride;
            for (wheel, shapes) in w.shapes.iter_mut().enumerate() {
                for (slot, shape) in shapes.iter_mut().enumerate() {
                    let near = values(len, 10 + 3 * wheel as u64 + slot as u64);
                    let base = values(len, 2 + wheel as u64);
                    *shape = base.iter().zip(near).map(|(b, n)| b + 1e-3 * n).collect();
                }
            }
        }
        (stepper, propagators, track_params.mode_count)
    }

    /// The update's unchecked loop gives the bits of its checked loop for every rail count it
    /// is compiled for (and one beyond, which takes the checked loop), from either start.
    #[test]
    fn update_gives_the_bits_of_the_checked_loop() {
        let stride = 3 * LANES;
        let inverse_step = 1.0 / 78e-6;
        for (rows, cols) in [
            (1, 1),
            (3, 1),
            (4, 2),
            (5, 3),
            (6, 4),
            (7, 5),
            (8, 6),
            (9, 7),
            (10, 8),
            (11, 9),
        ] {
            let inputs: Vec<Vec<f64>> = (0..4)
                .map(|t| values(rows * cols * stride, 10 + t))
                .collect();
            let inputs = [&inputs[0][..], &inputs[1], &inputs[2], &inputs[3]];
            let weights: Vec<Vec<f64>> = (0..3).map(|t| values(cols * stride, 20 + t)).collect();
            let weights = [&weights[0][..], &weights[1], &weights[2]];
            let base = values(2 * rows * stride, 30);
            let start = values(2 * rows * stride, 40);
            for init in [Init::Zero, Init::Accumulate, Init::From(&base)] {
                let (mut fast, mut checked) = (start.clone(), start.clone());
                let states = 2 * rows;
                update(
                    &mut fast,
                    inputs,
                    weights,
                    cols,
                    states,
                    stride,
                    inverse_step,
                    init,
                );
                update_general(
                    &mut checked,
                    inputs,
                    weights,
                    rows,
                    cols,
                    stride,
                    inverse_step,
                    init,
                );
                let same = fast
                    .iter()
                    .zip(&checked)
                    .all(|(a, b)| a.to_bits() == b.to_bits());
                assert!(same, "{rows} × {cols}");
                // Every displacement and rate row changed.
                for (row, (f, s)) in fast.chunks(stride).zip(start.chunks(stride)).enumerate() {
                    assert!(
                        f.iter().zip(s).all(|(a, b)| a != b),
                        "{rows} × {cols}, row {row}"
                    );
                }
            }
            let short = [weights[0], weights[1], &weights[2][..cols * stride - 1]];
            let (states, shape) = (2 * rows, (rows, cols));
            assert!(!operands_fit(
                &start,
                states,
                &inputs,
                &short,
                shape,
                stride,
                Init::Zero
            ));
            assert!(operands_fit(
                &start,
                states,
                &inputs,
                &weights,
                shape,
                stride,
                Init::Zero
            ));
        }
    }

    /// The update that sums the rows of `e^{hL} z` the early product left out gives the bits
    /// of `e^{hL} z` in one product followed by `update` from it, for every block shape the
    /// step has at K ≤ 4N (one pass or two, `fused_update`), and so does its checked form.
    #[test]
    fn propagate_update_gives_the_bits_of_multiply_then_update() {
        let stride = 3 * LANES;
        let inverse_step = 1.0 / 78e-6;
        let mut fused = 0;
        for (rails, states) in [(1, 2), (1, 6), (2, 8), (3, 10), (4, 12)] {
            let matrix = values(states * states * stride, 60);
            // Rows `from..to` of each lane group's matrix (the layout of `store`).
            let rows = |from: usize, to: usize| -> Vec<f64> {
                let size = states * states * LANES;
                matrix
                    .chunks_exact(size)
                    .flat_map(|m| m[from * states * LANES..to * states * LANES].to_vec())
                    .collect()
            };
            let z = values(states * stride, 61);
            let inputs: Vec<Vec<f64>> = (0..4)
                .map(|t| values(states / 2 * rails * stride, 62 + t))
                .collect();
            let inputs = [&inputs[0][..], &inputs[1], &inputs[2], &inputs[3]];
            let weights: Vec<Vec<f64>> = (0..3).map(|t| values(rails * stride, 70 + t)).collect();
            let weights = [&weights[0][..], &weights[1], &weights[2]];
            let mut propagated = vec![0.0; states * stride];
            multiply(
                &mut propagated,
                &matrix,
                &z,
                states,
                states,
                stride,
                Init::Zero,
            );
            let mut expected = vec![0.0; states * stride];
            update(
                &mut expected,
                inputs,
                weights,
                rails,
                states,
                stride,
                inverse_step,
                Init::From(&propagated),
            );
            let early = early_rows(rails, states);
            let mut early_values = vec![0.0; early * stride];
            let early_matrix = rows(0, early);
            multiply(
                &mut early_values,
                &early_matrix,
                &z,
                early,
                states,
                stride,
                Init::Zero,
            );
            let rest = rows(early, states);
            let operands = UpdateOperands {
                early_rows: &early_values,
                propagation: &rest,
                inputs,
                weights,
            };
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            let mut got = z.clone();
            propagate_update(&mut got, operands, (rails, states, stride), inverse_step);
            assert_eq!(bits(&got), bits(&expected), "r = {rails}, s = {states}");
            assert!(expected.iter().all(|x| x.is_finite() && *x != 0.0));
            let mut checked = z.clone();
            let shape = (rails, states, stride);
            propagate_update_two_pass(&mut checked, operands, shape, inverse_step);
            assert_eq!(bits(&checked), bits(&expected), "checked, r = {rails}");
            if fused_update(rails, states) {
                fused += 1;
                assert_eq!(early, rails);
            } else {
                assert_eq!(early, states);
            }
        }
        assert_eq!(fused, 3);
    }

    /// The update in φ-form is the scheme's `h(b1 g1 + b4 g4 + b5 g5)B` (module docs, with the
    /// b_i from the φ functions of the whole state), to round-off, in every group; and the rate
    /// rows of `h·φ_{k+1}(hL)·B` are those of the displacements of `h·φ_k(hL)·B` over h.
    #[test]
    fn phi_form_update_is_the_schemes_sum() {
        let (mut stepper, propagators, modes) = stepper_with_near_shapes();
        // The step the propagators are for (`canonical_step`).
        let step = propagators.step;
        let groups = stepper.groups.clone();
        let work = &mut stepper.work;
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
        let (mut stepper, propagators, modes) = stepper_with_near_shapes();
        // The step the propagators are for (`canonical_step`).
        let step = propagators.step;
        let groups = stepper.groups.clone();
        // The rail rows of e^{hL/2} z of the size of the stage terms (so that the comparison
        // sees them).
        for (g, w) in groups.iter().zip(stepper.work.iter_mut()) {
            let half_rail = &mut w.propagated[early_rows(g.rails, g.states) * g.stride..];
            for (value, v) in half_rail.iter_mut().zip(values(g.rails * g.stride, 1)) {
                *value = 1e-9 * v;
            }
        }
        let force = |stage: usize| [1.0e5 + 37.0 * stage as f64, 0.6e5 - 11.0 * stage as f64];
        let work = &mut stepper.work;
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

    /// The step works in place exactly where the one group's layout is the track state's
    /// (K = N, N a multiple of `LANES`); that it gives the gathered step's bits is shown by
    /// the S4 pin at K = N (`tests/model_exponential.rs`, pinned with the gathered step).
    #[test]
    fn the_step_works_in_place_only_in_the_track_layout() {
        let params = crate::model::scenarios::Scenario::S1.parameters();
        for (sleepers, modes, in_place) in [
            (100, 100, true),
            (8, 8, true),
            (100, 200, false),
            (100, 400, false),
            (37, 37, false),
        ] {
            let mut track_params = params.track.clone();
            track_params.sleeper_count = sleepers;
            track_params.mode_count = modes;
            let track = Track::new(&track_params);
            let stepper = ExponentialStepper::new(&track, 3, 78e-6);
            let stepper = stepper.unwrap_or_else(|e| panic!("N {sleepers} K {modes}: {e}"));
            assert_eq!(stepper.in_place, in_place, "N {sleepers} K {modes}");
        }
    }

    /// The AVX2 rotation chains give the mode shapes of the portable loop bit for bit, at many
    /// positions and for mode counts with and without a remainder of four.
    #[test]
    fn avx2_rotation_gives_the_bits_of_the_portable_chains() {
        let Some(rotation) = Avx2Rotation::on(CodePath::detected()) else {
            eprintln!("no AVX2 on this CPU: nothing to compare");
            return;
        };
        let params = crate::model::scenarios::Scenario::S1.parameters();
        for modes in [1, 3, 4, 7, 100, 398, 400, 801] {
            let mut track_params = params.track.clone();
            track_params.mode_count = modes;
            let track = Track::new(&track_params);
            let length = track.rail_length();
            let xs = [0.013 * length, 0.37 * length, 0.5 * length, 0.9871 * length];
            let (mut portable, mut vector) = (vec![vec![0.0; modes]; 4], vec![vec![0.0; modes]; 4]);
            let [a, b, c, d] = &mut portable[..] else {
                unreachable!()
            };
            track.mode_shapes(xs, [a, b, c, d]);
            let [a, b, c, d] = &mut vector[..] else {
                unreachable!()
            };
            track.mode_shapes_by(&rotation, xs, [a, b, c, d]);
            for (p, v) in portable.iter().zip(&vector) {
                let same = p.iter().zip(v).all(|(p, v)| p.to_bits() == v.to_bits());
                assert!(same, "K = {modes}");
                // Not a trivially equal pair: the shape has values of both signs.
                assert!(modes < 100 || (p.iter().any(|&v| v > 0.1) && p.iter().any(|&v| v < -0.1)));
            }
        }
    }

    /// The AVX2 rail sums give the bits of two `dot`s, for lengths around whole chunks of
    /// eight and a state longer than the shapes (the stage at t: all rows of the block).
    #[test]
    fn avx2_rail_sums_give_the_bits_of_two_dots() {
        if !CodePath::detected().has_avx2_fma() {
            eprintln!("no AVX2 on this CPU: nothing to compare");
            return;
        }
        // Values of one magnitude (as shapes and states are): a different rounding shows.
        let values = |count, seed| -> Vec<f64> {
            values(count, seed)
                .iter()
                .map(|v| (1e3 * v).sin())
                .collect()
        };
        for len in 0..=41 {
            let (first, second, state) = (values(len, 1), values(len, 2), values(3 * len + 1, 3));
            let expected = [dot(&first, &state), dot(&second, &state)];
            #[cfg(target_arch = "x86_64")]
            #[allow(unsafe_code)] // SIMD: AVX2 was detected above
            {
                // SAFETY: AVX2 was detected (`CodePath::detected`).
                let pair = unsafe { dot_pair_avx2([&first, &second], &state) };
                assert_eq!(pair.map(f64::to_bits), expected.map(f64::to_bits), "{len}");
                if len > 8 {
                    // Unequal shapes take two `dot`s.
                    let short = &second[..len - 3];
                    let pair = unsafe { dot_pair_avx2([&first, short], &state) };
                    let expected = [expected[0], dot(short, &state)];
                    assert_eq!(pair.map(f64::to_bits), expected.map(f64::to_bits), "{len}");
                }
            }
        }
    }
}
