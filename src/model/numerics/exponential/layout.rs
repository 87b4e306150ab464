//! How the step lays out the track's blocks: blocks of one shape form a group, a group's
//! vectors are stored `[row][block]` (the blocks innermost, in whole `LANES`), and the step's
//! work space is kept per group.

use std::sync::Arc;

use crate::model::simd::CodePath;
use crate::model::track::{Track, TrackBlock};

/// Blocks per vector of the matrix–vector products: one AVX2 register, so that the columns of
/// a 12-state block (K = 4N) stay in its sixteen registers.
pub(super) const LANES: usize = 4;

/// Mode shapes held per wheel and step: at three instants.
pub(super) const SHAPE_SLOTS: usize = 3;

/// Blocks of one shape.
#[derive(Debug, Clone)]
pub(super) struct Group {
    /// Rail modes per block `r` and states per block `s` (`2(r + 2)` with a sleeper mode,
    /// `2r` without).
    pub(super) rails: usize,
    pub(super) states: usize,
    pub(super) blocks: usize,
    /// Length of one row of a `[entry][block]` array: `blocks` rounded up to whole `LANES`
    /// (the blocks beyond `blocks` hold zeros and are never gathered or scattered).
    pub(super) stride: usize,
    /// `[row][block]`: index of each state row of each block in the track state.
    pub(super) state_index: Vec<usize>,
    /// `[slot][block]`: the 0-based rail mode of each rail slot.
    pub(super) rail_mode: Vec<usize>,
    /// How each row of `state_index` and of `rail_mode` runs through the track state.
    pub(super) state_runs: Vec<Run>,
    pub(super) rail_runs: Vec<Run>,
    /// The blocks, for computing propagators of further step sizes.
    pub(super) members: Vec<TrackBlock>,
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
pub(super) enum Run {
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
    pub(super) fn gather(self, row: &mut [f64], indices: &[usize], source: &[f64]) {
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
    pub(super) fn scatter(self, row: &[f64], indices: &[usize], target: &mut [f64]) {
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

/// Work space of one group.
#[derive(Debug, Clone)]
pub(super) struct GroupWork {
    pub(super) state: Vec<f64>,
    /// The early rows of `e^{hL} z` (`early_rows`, the rail rows first), then the rail rows of
    /// `e^{hL/2} z` (r rows).
    pub(super) propagated: Vec<f64>,
    pub(super) stage_rail: Vec<f64>,
    /// Stage 2's rail rows, from which stages 3 and 5 start.
    pub(super) second_rail: Vec<f64>,
    /// Generalized loads of stages 1–5, then the sum of stages 2 and 3 and two combinations
    /// (r × blocks each; `SUM_2_3`, `COMBINATION`, `SECOND_COMBINATION`).
    pub(super) loads: [Vec<f64>; 8],
    /// Mode shapes `[wheel][t, t + h/2, t + h]` in the group's rail layout.
    pub(super) shapes: Vec<[Vec<f64>; SHAPE_SLOTS]>,
}

/// Indices into `GroupWork::loads` after those of stages 1–5: the sum of stages 2 and 3, and
/// two combinations of the loads that a stage product reads (made just before it); after
/// stage 5 the two are the update's weights of φ2 and φ3 (`phi_weights`).
pub(super) const SUM_2_3: usize = 5;
pub(super) const COMBINATION: usize = 6;
pub(super) const SECOND_COMBINATION: usize = 7;

/// Whether `propagate_update` sums the propagation and the update in one pass for blocks of
/// `rails` rail modes and `states` states: K = N (one rail mode and its sleeper mode, and a
/// rail mode alone) and two rail modes per sleeper mode, whose state columns and weights stay
/// in the sixteen AVX2 registers. Wider blocks (K ≥ 3N), whose step is bound by reading their
/// matrices rather than their vectors, keep the two passes.
pub(super) fn fused_update(rails: usize, states: usize) -> bool {
    matches!((rails, states), (1, 2) | (1, 6) | (2, 8))
}

/// The rows of `e^{hL} z` the step sums before the stages: the rail rows, which stage 4
/// starts from, where the update sums the others (`fused_update`); otherwise all of them.
pub(super) fn early_rows(rails: usize, states: usize) -> usize {
    if fused_update(rails, states) {
        rails
    } else {
        states
    }
}

/// What a step reads and writes besides the propagators: the groups of blocks, their work
/// space, the mode shapes of the step's instants and the explicit states' stages.
#[derive(Debug, Clone)]
pub(super) struct Workspace {
    pub(super) groups: Arc<Vec<Group>>,
    pub(super) work: Vec<GroupWork>,
    /// Offset of the track in the whole state (the explicit states come first).
    pub(super) explicit_len: usize,
    /// The track, for its mode shapes (the same values as the right-hand side uses).
    pub(super) track: Track,
    /// Positions of the shapes held in `work.shapes`, per wheel.
    pub(super) shape_positions: Vec<[f64; SHAPE_SLOTS]>,
    /// The same shapes in mode order, `[wheel][slot]` flattened (the system may keep the last
    /// ones, `ContactForcing::keep_mode_shape`).
    pub(super) modal_shapes: Vec<Vec<f64>>,
    /// Work space per wheel: its positions at the three instants, the rail displacement under
    /// it and its contact force at a stage, and which shapes a step copies (from an earlier
    /// slot) or computes.
    pub(super) positions: [Vec<f64>; SHAPE_SLOTS],
    pub(super) rail: Vec<f64>,
    pub(super) forces: Vec<f64>,
    pub(super) copies: Vec<Option<usize>>,
    pub(super) computed: Vec<usize>,
    /// Whether the one group's `[row][block]` layout is the track state's own and its rail
    /// layout the mode order (K = N with N a multiple of `LANES`): the step then reads the state
    /// and the mode shapes where they are and writes the new state there, without gathering and
    /// scattering (the same sums, so the same bits). The group's own state and shapes are then
    /// unused.
    pub(super) in_place: bool,
    /// Explicit-state stages: rates 1–5 and the stage state.
    pub(super) explicit_rates: [Vec<f64>; 5],
    pub(super) explicit_stage: Vec<f64>,
    /// The code path the step is built for: AVX2 and FMA where the CPU has both. Its block
    /// products are fused multiply–adds (`f64::mul_add`), done in hardware there and in
    /// software on the baseline path, with the same bits.
    pub(super) path: CodePath,
}

impl Workspace {
    /// The blocks of `track` in groups of one shape, for a state of `explicit_len` explicit
    /// states followed by the track's and two contact forces, on the code path `path`.
    #[cfg(test)]
    pub(super) fn new(track: &Track, explicit_len: usize, path: CodePath) -> Self {
        Self::with_wheels(track, explicit_len, 2, path)
    }

    /// As `new`, for `wheels` contact forces.
    pub(super) fn with_wheels(
        track: &Track,
        explicit_len: usize,
        wheels: usize,
        path: CodePath,
    ) -> Self {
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
                    shapes: (0..wheels).map(|_| [rail(), rail(), rail()]).collect(),
                }
            })
            .collect();
        let in_place = match groups.as_slice() {
            [group] => group.is_track_layout(2 * positions, track.mode_count()),
            _ => false,
        };
        Workspace {
            in_place,
            groups: Arc::new(groups),
            work,
            explicit_len,
            track: track.clone(),
            shape_positions: vec![[f64::NAN; SHAPE_SLOTS]; wheels],
            modal_shapes: vec![vec![0.0; track.mode_count()]; SHAPE_SLOTS * wheels],
            positions: std::array::from_fn(|_| vec![0.0; wheels]),
            rail: vec![0.0; wheels],
            forces: vec![0.0; wheels],
            copies: vec![None; SHAPE_SLOTS * wheels],
            computed: vec![0; SHAPE_SLOTS * wheels],
            explicit_rates: std::array::from_fn(|_| vec![0.0; explicit_len]),
            explicit_stage: vec![0.0; explicit_len],
            path,
        }
    }
}

impl Workspace {
    /// Number of wheels the work space is sized for.
    pub(super) fn wheel_count(&self) -> usize {
        self.shape_positions.len()
    }

    /// Sizes the per-wheel work space for `wheels` wheels (once: a system steps with the wheel
    /// count it was built with), every shape to be computed afresh.
    pub(super) fn set_wheel_count(&mut self, wheels: usize) {
        let modes = self.track.mode_count();
        for (group, work) in self.groups.iter().zip(&mut self.work) {
            let rail = || vec![0.0; group.rails * group.stride];
            work.shapes.resize_with(wheels, || [rail(), rail(), rail()]);
        }
        self.shape_positions = vec![[f64::NAN; SHAPE_SLOTS]; wheels];
        self.modal_shapes
            .resize_with(SHAPE_SLOTS * wheels, || vec![0.0; modes]);
        for positions in &mut self.positions {
            positions.resize(wheels, 0.0);
        }
        self.rail.resize(wheels, 0.0);
        self.forces.resize(wheels, 0.0);
        self.copies.resize(SHAPE_SLOTS * wheels, None);
        self.computed.resize(SHAPE_SLOTS * wheels, 0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::scenarios::Scenario;

    /// The step works in place exactly where the one group's layout is the track state's
    /// (K = N, N a multiple of `LANES`); that it gives the gathered step's bits is shown by
    /// the S4 pin at K = N (`tests/model_exponential.rs`, pinned with the gathered step).
    #[test]
    fn the_step_works_in_place_only_in_the_track_layout() {
        let params = Scenario::S1.parameters();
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
            let workspace = Workspace::new(&track, 3, CodePath::detected());
            assert_eq!(workspace.in_place, in_place, "N {sleepers} K {modes}");
        }
    }
}
