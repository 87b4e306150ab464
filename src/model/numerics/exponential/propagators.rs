//! The exact propagators of the track blocks over a step (module docs, "The propagators"),
//! computed once per block and step size and kept for the last few step sizes.

use std::sync::Arc;

use nalgebra::DMatrix;

use super::layout::{early_rows, Group, LANES};
use crate::model::track::TrackBlock;

/// Low mantissa bits dropped from a step size before its propagators are looked up or
/// computed: the steps `span / count` of communication intervals that differ by round-off
/// (`t + h − t`) then map to one step size, and the propagators (so the results) depend on
/// the step size alone, never on which step sizes the instance met before (a restored FMU
/// state continues bit for bit in any instance). 32 significant bits leave the track's clock
/// off by less than 2.4e-10 of a step; the last step of a call lands exactly on its end.
pub(super) const DROPPED_STEP_BITS: u32 = 20;

/// `step` rounded to the nearest value with `52 − DROPPED_STEP_BITS` mantissa bits (`step` is
/// positive and finite).
pub(super) fn canonical_step(step: f64) -> f64 {
    let half = 1u64 << (DROPPED_STEP_BITS - 1);
    let mask = !((1u64 << DROPPED_STEP_BITS) - 1);
    f64::from_bits((step.to_bits() + half) & mask)
}

/// How many step sizes keep their propagators (a fixed communication step needs two at most:
/// the full and the last, shortened sub-step).
pub(super) const CACHED_STEPS: usize = 4;

/// A group's propagators for one step size (layout of `multiply`).
#[derive(Debug, Clone)]
pub(super) struct GroupPropagators {
    /// The rows of `e^{hL}` the step sums first (`early_rows`: the rail rows, or all of them)
    /// with the rail rows of `e^{hL/2}` (r × s) below them, as one matrix: one product gives
    /// what the stages read, reading each block's state once.
    pub(super) early_propagation: Vec<f64>,
    /// The other rows of `e^{hL}` ((s − r) × s, none where the early product has them all),
    /// which only the update reads: summed there, in the pass that writes the new state
    /// (`propagate_update`), they never pass through a vector of their own.
    pub(super) propagation: Vec<f64>,
    /// Rail rows (r × r) of the stage matrices (`A21` …): the coefficients `h·a_ij(hL)·B`
    /// that stages 2 and 4 use and the two from which stages 3 and 5 add to stage 2.
    pub(super) stage: [Vec<f64>; 5],
    /// The update's inputs in φ-form (`update`; d × r each, d = s/2 degrees of freedom): the
    /// displacement rows of `h·φ_k(hL)·B` (k = 1, 2, 3), and h times the rate rows of
    /// `h·φ1(hL)·B`.
    pub(super) inputs: [Vec<f64>; 4],
}

/// The stage matrices kept (rail rows, `GroupPropagators::stage`): `h·a21·B = ½h·φ1(hL/2)·B`,
/// `h·φ2(hL/2)·B`, `h·a52·B` (= `h·a53·B`), `h·a41·B` and `h·a42·B` (= `h·a43·B`).
pub(super) const A21: usize = 0;
pub(super) const HALF_PHI2: usize = 1;
pub(super) const A52: usize = 2;
pub(super) const A41: usize = 3;
pub(super) const A42: usize = 4;

/// The propagators of every group for one step size.
#[derive(Debug)]
pub(super) struct Propagators {
    pub(super) step: f64,
    pub(super) groups: Vec<GroupPropagators>,
}

/// The propagators of the last few step sizes, the most recently used first.
#[derive(Debug, Clone, Default)]
pub(super) struct PropagatorCache {
    entries: Vec<Arc<Propagators>>,
}

impl PropagatorCache {
    /// The propagators for `step`, from the cache or computed now.
    pub(super) fn get(&mut self, groups: &[Group], step: f64) -> Result<Arc<Propagators>, String> {
        let step = canonical_step(step);
        if let Some(position) = self
            .entries
            .iter()
            .position(|p| p.step.to_bits() == step.to_bits())
        {
            let found = self.entries.remove(position);
            self.entries.insert(0, found.clone());
            return Ok(found);
        }
        let groups = groups
            .iter()
            .map(|group| group_propagators(group, step))
            .collect::<Result<Vec<_>, _>>()?;
        let computed = Arc::new(Propagators { step, groups });
        self.entries.insert(0, computed.clone());
        self.entries.truncate(CACHED_STEPS);
        Ok(computed)
    }

    /// The propagators for a step of `step` (canonically rounded): those `Stepper::steps`
    /// made ready (the newest), else from the cache or computed now.
    pub(super) fn ready(
        &mut self,
        groups: &[Group],
        step: f64,
    ) -> Result<Arc<Propagators>, String> {
        let canonical = canonical_step(step);
        match self.entries.first() {
            Some(ready) if ready.step.to_bits() == canonical.to_bits() => Ok(ready.clone()),
            _ => self.get(groups, step),
        }
    }
}

/// Row-major `rows × cols` entries of `matrix` into the layout of `multiply`
/// (`[lane group][i][j][lane]`) at `block`.
pub(super) fn store(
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
pub(super) fn group_propagators(group: &Group, step: f64) -> Result<GroupPropagators, String> {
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
pub(super) struct StageCoefficients {
    /// `½h·φ1(hL/2)·B`.
    pub(super) a21: DMatrix<f64>,
    /// `h·φ2(hL/2)·B`.
    pub(super) a32: DMatrix<f64>,
    /// `h(φ1(hL) − 2φ2(hL))·B`.
    pub(super) a41: DMatrix<f64>,
    /// `h·φ2(hL)·B` (= a43).
    pub(super) a42: DMatrix<f64>,
    /// `h(½φ2(hL/2) − φ3(hL) + ¼φ2(hL) − ½φ3(hL/2))·B` (= a53).
    pub(super) a52: DMatrix<f64>,
}

impl StageCoefficients {
    pub(super) fn new(half: &BlockFunctions, full: &BlockFunctions) -> Self {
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
    pub(super) fn a31(&self) -> DMatrix<f64> {
        &self.a21 - &self.a32
    }

    /// `a54 = ¼φ2(hL/2) − a52`.
    #[cfg(test)]
    pub(super) fn a54(&self) -> DMatrix<f64> {
        &self.a32 * 0.25 - &self.a52
    }

    /// `a51 = ½φ1(hL/2) − 2·a52 − a54`.
    #[cfg(test)]
    pub(super) fn a51(&self) -> DMatrix<f64> {
        &self.a21 - &self.a52 * 2.0 - self.a54()
    }
}

/// `e^{τL}` and `φ_k(τL)·τB` (k = 1, 2, 3; only the columns of the rail-mode loads) of one
/// block, in the block's state order (displacements, then rates).
pub(super) struct BlockFunctions {
    pub(super) exponential: DMatrix<f64>,
    pub(super) phi: [DMatrix<f64>; 3],
}

impl BlockFunctions {
    pub(super) fn new(block: &TrackBlock, tau: f64) -> Result<Self, String> {
        let columns: Vec<Vec<f64>> = (0..block.rail_modes.len())
            .map(|slot| {
                // The generalized load of rail slot `slot` on its rail-mode equation.
                let mut load = vec![0.0; block.dof()];
                load[slot] = block.load_factor;
                load
            })
            .collect();
        Self::with_inputs(block, tau, &columns)
    }

    /// `e^{τL}` and `φ_k(τL)·τB` for the input columns `columns` of `B`, each the forces of one
    /// input on the block's degrees of freedom (`B` = `M⁻¹` times them, on the rates).
    pub(super) fn with_inputs(
        block: &TrackBlock,
        tau: f64,
        columns: &[Vec<f64>],
    ) -> Result<Self, String> {
        let dof = block.dof();
        let inputs = columns.len();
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
        let size = states + 3 * inputs;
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
        for (slot, column) in columns.iter().enumerate() {
            // τB: input `slot` on the rates.
            let load = &inverse_mass * nalgebra::DVector::from_column_slice(column);
            for i in 0..dof {
                augmented[(dof + i, states + slot)] = tau * load[i] / frequency[i];
            }
            // The chain that makes φ2 and φ3 appear in the next column blocks.
            augmented[(states + slot, states + inputs + slot)] = 1.0;
            augmented[(states + inputs + slot, states + 2 * inputs + slot)] = 1.0;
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
            let mut matrix = DMatrix::<f64>::zeros(states, inputs);
            for i in 0..states {
                for slot in 0..inputs {
                    matrix[(i, slot)] = exponential[(i, states + k * inputs + slot)] * scale_row(i);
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
