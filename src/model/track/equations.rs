//! The track's equations of motion in the block-diagonal basis (module docs of `track`):
//! the right-hand side under moving point loads, the static deflection, the rail's mode shapes
//! at a point, and the window shift's change of state.

use super::modes::{dot, rotate_chains, ChainRotation, PortableRotation};
use crate::model::params::TrackParams;
use crate::model::shift::ShiftTables;
use std::f64::consts::PI;

/// Where rail mode `k` lands on the sleepers: `sin(kπx_i/l) = sign · S_i,m` for all `i`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Alias {
    /// 0-based sleeper mode, or `None` when `k` is a multiple of `N + 1` (a mode with nodes at
    /// every sleeper, which the pads do not feel).
    pub(super) sleeper_mode: Option<usize>,
    pub(super) sign: f64,
}

/// A contact force acting on the rail at a point whose mode shape `sin(kπx/l)` is `shape`.
#[derive(Debug, Clone, Copy)]
pub struct PointLoad<'a> {
    pub force: f64,
    pub shape: &'a [f64],
}

/// The loads of one right-hand side: point loads, or their generalized forces per rail mode.
#[derive(Clone, Copy)]
enum Loads<'a> {
    Points(&'a [PointLoad<'a>]),
    Generalized(&'a [f64]),
}

/// Track displacements and rates in physical coordinates (sleepers and ballast per sleeper).
#[derive(Debug, Clone, PartialEq)]
pub struct PhysicalTrackState {
    pub rail_modes: Vec<f64>,
    pub sleepers: Vec<f64>,
    pub ballast: Vec<f64>,
    pub rail_mode_rates: Vec<f64>,
    pub sleeper_rates: Vec<f64>,
    pub ballast_rates: Vec<f64>,
}

/// The track's equations of motion in the block-diagonal basis (see the module docs).
#[derive(Debug, Clone)]
pub struct Track {
    pub(super) params: TrackParams,
    pub(super) modes: usize,
    pub(super) sleepers: usize,
    pub(super) rail_length: f64,
    /// `(EI/m_r)(kπ/l)⁴`.
    pub(super) rail_stiffness_per_mass: Vec<f64>,
    pub(super) alias: Vec<Alias>,
    /// `K ≤ N`: mode `k` is sleeper mode `k` with sign +1 and the pad coupling is diagonal.
    pub(super) aliasing_is_identity: bool,
    /// `λ_m`, eigenvalues of the ballast shear operator.
    pub(super) shear_eigenvalue: Vec<f64>,
    /// `K_f + λ_m K_w` and `C_f + λ_m C_w`: what holds ballast mode `m` down.
    pub(super) ballast_support_stiffness: Vec<f64>,
    pub(super) ballast_support_damping: Vec<f64>,
    /// `2/(m_r l)`, the modal force factor of MODEL.md's rail equation.
    pub(super) modal_force_factor: f64,
    // Work space of `derivative`, kept to avoid allocation on the hot path.
    pub(super) rail_at_sleepers: Vec<f64>,
    pub(super) rail_rate_at_sleepers: Vec<f64>,
    pub(super) pad_force_modal: Vec<f64>,
    /// Tables of the window shift (MODEL.md "Running any distance"), see `shift_window`.
    pub(super) shift: ShiftTables,
}

/// Which way the window moves by one bay.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shift {
    /// `o → o + 1`: the window moves towards +x; sleeper 1 leaves, a new sleeper N enters.
    Forward,
    /// `o → o − 1`: the mirror image.
    Backward,
}

impl Track {
    /// Builds the track. `params` must have passed `TrackParams::validate`.
    pub fn new(params: &TrackParams) -> Self {
        let modes = params.mode_count;
        let sleepers = params.sleeper_count;
        let rail_length = params.rail_length();
        let period = 2 * (sleepers + 1);
        let alias: Vec<Alias> = (1..=modes)
            .map(|k| {
                let r = k % period;
                if r == 0 || r == sleepers + 1 {
                    Alias {
                        sleeper_mode: None,
                        sign: 0.0,
                    }
                } else if r <= sleepers {
                    Alias {
                        sleeper_mode: Some(r - 1),
                        sign: 1.0,
                    }
                } else {
                    Alias {
                        sleeper_mode: Some(period - r - 1),
                        sign: -1.0,
                    }
                }
            })
            .collect();
        let shear_eigenvalue: Vec<f64> = (1..=sleepers)
            .map(|m| 2.0 - 2.0 * (m as f64 * PI / (sleepers as f64 + 1.0)).cos())
            .collect();
        Track {
            modes,
            sleepers,
            rail_length,
            rail_stiffness_per_mass: (1..=modes)
                .map(|k| params.rail_mode_frequency(k).powi(2))
                .collect(),
            aliasing_is_identity: modes <= sleepers,
            alias,
            ballast_support_stiffness: shear_eigenvalue
                .iter()
                .map(|l| params.subgrade_stiffness + l * params.ballast_shear_stiffness)
                .collect(),
            ballast_support_damping: shear_eigenvalue
                .iter()
                .map(|l| params.subgrade_damping + l * params.ballast_shear_damping)
                .collect(),
            shear_eigenvalue,
            modal_force_factor: 2.0 / (params.rail_mass_per_length * rail_length),
            rail_at_sleepers: vec![0.0; sleepers],
            rail_rate_at_sleepers: vec![0.0; sleepers],
            pad_force_modal: vec![0.0; sleepers],
            shift: ShiftTables::new(modes, sleepers),
            params: params.clone(),
        }
    }

    pub fn params(&self) -> &TrackParams {
        &self.params
    }

    pub fn mode_count(&self) -> usize {
        self.modes
    }

    pub fn sleeper_count(&self) -> usize {
        self.sleepers
    }

    pub fn rail_length(&self) -> f64 {
        self.rail_length
    }

    /// Number of state values: `2(K + 2N)`.
    pub fn state_len(&self) -> usize {
        2 * (self.modes + 2 * self.sleepers)
    }

    pub(super) fn positions_len(&self) -> usize {
        self.modes + 2 * self.sleepers
    }

    /// `sin(kπx/l)` for k = 1..K into `shape`, by rotation: four interleaved chains
    /// `sin((k+4)θ) = sin(kθ)cos 4θ + cos(kθ)sin 4θ` (independent, so they pipeline), seeded
    /// with exact values; the rounding error grows only linearly along a chain.
    #[inline(always)]
    pub fn mode_shape(&self, x: f64, shape: &mut [f64]) {
        self.mode_shapes([x], [shape]);
    }

    /// `mode_shape` at `M` positions at once: the same arithmetic for each (the same bits), the
    /// `M` sets of chains interleaved so that they keep the floating-point units busy.
    #[inline(always)]
    pub fn mode_shapes<const M: usize>(&self, xs: [f64; M], shapes: [&mut [f64]; M]) {
        self.mode_shapes_by(&PortableRotation, xs, shapes);
    }

    /// `mode_shapes` with the chains of two positions run by `rotation` (a vector build of the
    /// same arithmetic gives the same bits).
    #[inline(always)]
    pub(crate) fn mode_shapes_by<const M: usize, R: ChainRotation>(
        &self,
        rotation: &R,
        xs: [f64; M],
        shapes: [&mut [f64]; M],
    ) {
        const LANES: usize = 4;
        let mut sin = [[0.0; LANES]; M];
        let mut cos = [[0.0; LANES]; M];
        for (m, &x) in xs.iter().enumerate() {
            let theta = PI * x / self.rail_length;
            let (sin_1, cos_1) = theta.sin_cos();
            let (sin_2, cos_2) = (2.0 * sin_1 * cos_1, cos_1 * cos_1 - sin_1 * sin_1);
            sin[m] = [
                sin_1,
                sin_2,
                sin_2 * cos_1 + cos_2 * sin_1,
                2.0 * sin_2 * cos_2,
            ];
            cos[m] = [
                cos_1,
                cos_2,
                cos_2 * cos_1 - sin_2 * sin_1,
                cos_2 * cos_2 - sin_2 * sin_2,
            ];
        }
        let modes = self.modes;
        let mut shapes = shapes.map(|shape| shape[..modes].as_chunks_mut::<LANES>());
        // Two sets of chains at a time, each set in locals (registers) and every chunk without
        // a bounds check (the same arithmetic, so the same bits).
        let mut m = 0;
        while m < M {
            if m + 1 < M {
                let (first, second) = shapes.split_at_mut(m + 1);
                let chains = [(sin[m], cos[m]), (sin[m + 1], cos[m + 1])];
                let [(s0, c0), (s1, c1)] =
                    rotation.rotate_pair(chains, &mut *first[m].0, &mut *second[0].0);
                (sin[m], cos[m], sin[m + 1], cos[m + 1]) = (s0, c0, s1, c1);
                m += 2;
            } else {
                let (mut s, mut c) = (sin[m], cos[m]);
                let (step_sin, step_cos) = (s[3], c[3]);
                for target in shapes[m].0.iter_mut() {
                    *target = s;
                    (s, c) = rotate_chains(s, c, step_sin, step_cos);
                }
                (sin[m], cos[m]) = (s, c);
                m += 1;
            }
        }
        for (m, (_, tail)) in shapes.iter_mut().enumerate() {
            for (value, s) in tail.iter_mut().zip(sin[m]) {
                *value = s;
            }
        }
    }

    /// `∂/∂x sin(kπx/l) = (kπ/l) cos(kπx/l)` for k = 1..K into `slope`.
    pub fn mode_slope(&self, x: f64, slope: &mut [f64]) {
        let (sin, cos) = (PI * x / self.rail_length).sin_cos();
        let (mut s, mut c) = (sin, cos);
        let wavenumber = PI / self.rail_length;
        for (k, value) in slope.iter_mut().take(self.modes).enumerate() {
            *value = (k as f64 + 1.0) * wavenumber * c;
            (s, c) = (s * cos + c * sin, c * cos - s * sin);
        }
    }

    /// A fresh mode-shape vector at `x`.
    pub fn mode_shape_at(&self, x: f64) -> Vec<f64> {
        let mut shape = vec![0.0; self.modes];
        self.mode_shape(x, &mut shape);
        shape
    }

    /// `w_r(x) = Σ_k sin(kπx/l) q_k` for the mode shape of `x`.
    #[inline(always)]
    pub fn rail_displacement(&self, state: &[f64], shape: &[f64]) -> f64 {
        dot(&state[..self.modes], shape)
    }

    /// `∂w_r/∂t` at a fixed point of mode shape `shape`.
    pub fn rail_velocity(&self, state: &[f64], shape: &[f64]) -> f64 {
        let rates = self.positions_len();
        dot(&state[rates..rates + self.modes], shape)
    }

    /// Time derivative of the track state under the point loads (MODEL.md "Track": the rail
    /// modal equation, eq. 7, the sleeper and the ballast equations), in the block basis.
    #[inline(always)]
    pub fn derivative(&mut self, state: &[f64], loads: &[PointLoad], rate: &mut [f64]) {
        self.derivative_under(state, Loads::Points(loads), rate);
    }

    /// `derivative` under loads given by their generalized forces `Σ_j P_j sin(kπx_j/l)`,
    /// k = 1..K (any number of wheels: summed by the caller in wheel order).
    #[inline(always)]
    pub fn derivative_generalized(&mut self, state: &[f64], generalized: &[f64], rate: &mut [f64]) {
        self.derivative_under(state, Loads::Generalized(generalized), rate);
    }

    #[inline(always)]
    fn derivative_under(&mut self, state: &[f64], loads: Loads, rate: &mut [f64]) {
        let (k_modes, n) = (self.modes, self.sleepers);
        let p = &self.params;
        let (positions, rates) = state.split_at(self.positions_len());
        let (q, rest) = positions.split_at(k_modes);
        let (a, b) = rest.split_at(n);
        let (q_rate, rest) = rates.split_at(k_modes);
        let (a_rate, b_rate) = rest.split_at(n);
        let (d_positions, d_rates) = rate.split_at_mut(self.positions_len());
        d_positions.copy_from_slice(rates);
        let (q_acc, rest) = d_rates.split_at_mut(k_modes);
        let (a_acc, b_acc) = rest.split_at_mut(n);

        // Rail displacement seen by the sleepers, per sleeper mode: Q_m, Q̇_m (for K = N these
        // are the rail modes themselves).
        let (rail_at_sleepers, rail_rate_at_sleepers): (&[f64], &[f64]) = if k_modes == n {
            (q, q_rate)
        } else {
            self.rail_at_sleepers.fill(0.0);
            self.rail_rate_at_sleepers.fill(0.0);
            for ((alias, qk), qk_rate) in self.alias.iter().zip(q).zip(q_rate) {
                if let Some(m) = alias.sleeper_mode {
                    self.rail_at_sleepers[m] += alias.sign * qk;
                    self.rail_rate_at_sleepers[m] += alias.sign * qk_rate;
                }
            }
            (&self.rail_at_sleepers, &self.rail_rate_at_sleepers)
        };

        // Sleeper and ballast modes (the sleeper and ballast-block equations, diagonalised).
        let (inv_ms, inv_mb) = (1.0 / p.sleeper_mass, 1.0 / p.ballast_mass);
        let (kp, cp, kb, cb) = (
            p.pad_stiffness,
            p.pad_damping,
            p.ballast_stiffness,
            p.ballast_damping,
        );
        let blocks = a_acc
            .iter_mut()
            .zip(b_acc.iter_mut())
            .zip(self.pad_force_modal.iter_mut())
            .zip(a.iter().zip(a_rate))
            .zip(b.iter().zip(b_rate))
            .zip(rail_at_sleepers.iter().zip(rail_rate_at_sleepers))
            .zip(
                self.ballast_support_stiffness
                    .iter()
                    .zip(&self.ballast_support_damping),
            );
        for (
            (((((a_acc, b_acc), pad_out), (a, a_rate)), (b, b_rate)), (rail, rail_rate)),
            (ks, cs),
        ) in blocks
        {
            let pad = kp * (rail - a) + cp * (rail_rate - a_rate);
            let ballast = kb * (a - b) + cb * (a_rate - b_rate);
            *a_acc = (pad - ballast) * inv_ms;
            *b_acc = (ballast - ks * b - cs * b_rate) * inv_mb;
            *pad_out = pad;
        }

        // Rail modes: q̈_k = −ω_k² q_k + 2/(m_r l)·[Σ_j P_j sin(kπx_j/l) − Σ_i F_p,i sin(kπx_i/l)].
        let pad_projection = 0.5 * (n as f64 + 1.0);
        let factor = self.modal_force_factor;
        let modal = q_acc.iter_mut().zip(q).zip(&self.rail_stiffness_per_mass);
        match loads {
            Loads::Points([front, rear]) if self.aliasing_is_identity => {
                let (front_shape, rear_shape) = (&front.shape[..k_modes], &rear.shape[..k_modes]);
                for ((((acc, qk), omega_sq), (fs, rs)), pad) in modal
                    .zip(front_shape.iter().zip(rear_shape))
                    .zip(&self.pad_force_modal)
                {
                    let generalized = front.force * fs + rear.force * rs;
                    *acc = -omega_sq * qk + factor * (generalized - pad_projection * pad);
                }
            }
            Loads::Generalized(generalized) if self.aliasing_is_identity => {
                let generalized = &generalized[..k_modes];
                for (((acc, qk), omega_sq), (generalized, pad)) in
                    modal.zip(generalized.iter().zip(&self.pad_force_modal))
                {
                    *acc = -omega_sq * qk + factor * (generalized - pad_projection * pad);
                }
            }
            Loads::Generalized(generalized) => {
                for (k, ((acc, qk), omega_sq)) in modal.enumerate() {
                    let alias = self.alias[k];
                    let pad = alias
                        .sleeper_mode
                        .map_or(0.0, |m| alias.sign * self.pad_force_modal[m]);
                    *acc = -omega_sq * qk + factor * (generalized[k] - pad_projection * pad);
                }
            }
            Loads::Points(loads) => {
                for (k, ((acc, qk), omega_sq)) in modal.enumerate() {
                    let generalized: f64 = loads.iter().map(|l| l.force * l.shape[k]).sum();
                    let alias = self.alias[k];
                    let pad = alias
                        .sleeper_mode
                        .map_or(0.0, |m| alias.sign * self.pad_force_modal[m]);
                    *acc = -omega_sq * qk + factor * (generalized - pad_projection * pad);
                }
            }
        }
    }

    /// Static deflection under point loads `(x, P)`: all rates zero, solved block by block in
    /// closed form (each block is a chain of springs under its modal loads).
    pub fn static_state(&self, loads: &[(f64, f64)]) -> Vec<f64> {
        let (k_modes, n) = (self.modes, self.sleepers);
        let p = &self.params;
        let mut generalized = vec![0.0; k_modes];
        let mut shape = vec![0.0; k_modes];
        for &(x, force) in loads {
            self.mode_shape(x, &mut shape);
            for (g, s) in generalized.iter_mut().zip(&shape) {
                *g += self.modal_force_factor * force * s;
            }
        }
        // Rail equation at rest: ω_k² q_k + β σ_k f_m = g_k, β = 2/(m_r l)·(N+1)/2.
        let beta = self.modal_force_factor * 0.5 * (n as f64 + 1.0);
        let mut free_rail = vec![0.0; n]; // Σ σ_k g_k/ω_k² over the modes of block m
        let mut rail_flexibility = vec![0.0; n]; // Σ 1/ω_k²
        for (k, alias) in self.alias.iter().enumerate() {
            if let Some(m) = alias.sleeper_mode {
                free_rail[m] += alias.sign * generalized[k] / self.rail_stiffness_per_mass[k];
                rail_flexibility[m] += 1.0 / self.rail_stiffness_per_mass[k];
            }
        }
        // Pad, ballast and support in series: Q_m = c_m f_m.
        let mut pad_force = vec![0.0; n];
        let mut state = vec![0.0; self.state_len()];
        for m in 0..n {
            let compliance = 1.0 / p.pad_stiffness
                + 1.0 / p.ballast_stiffness
                + 1.0 / self.ballast_support_stiffness[m];
            let rail = free_rail[m] / (1.0 + beta * rail_flexibility[m] / compliance);
            let force = rail / compliance;
            pad_force[m] = force;
            let ballast = force / self.ballast_support_stiffness[m];
            state[k_modes + m] = ballast + force / p.ballast_stiffness;
            state[k_modes + n + m] = ballast;
        }
        for (k, alias) in self.alias.iter().enumerate() {
            let pad = alias
                .sleeper_mode
                .map_or(0.0, |m| alias.sign * pad_force[m]);
            state[k] = (generalized[k] - beta * pad) / self.rail_stiffness_per_mass[k];
        }
        state
    }

    /// Moves the window by one bay (MODEL.md "Running any distance"): an exact change of the
    /// state between integration steps, not of the equations.
    ///
    /// - Sleepers and ballast blocks move by one sleeper in physical coordinates and the one
    ///   that enters is undeformed and at rest. In the DST-I basis this is `a' = U a` with
    ///   `U_mn = cos(nθ) δ_mn + sin(nθ)/(N+1)·[g(m+n) + g(m−n)]`, `θ = π/(N+1)`,
    ///   `g(p) = cot(pθ/2)` for odd `p` and 0 for even `p` (the sums
    ///   `(2/(N+1)) Σ_{i=1}^{N−1} S_im S_{i+1,n}` in closed form); backwards `a' = Uᵀ a`.
    /// - The rail displacement and velocity are re-projected onto the new window's modes, the
    ///   rail beyond the old end undeformed: `q' = T q` with
    ///   `T_kj = (2/l) ∫₀^{l−l_s} sin(jπ(ξ+l_s)/l) sin(kπξ/l) dξ`, in closed form
    ///   `T_kj = (1/π)[(σ sin θ_k − sin θ_j)/(j−k) + (σ sin θ_k + sin θ_j)/(j+k)]`,
    ///   `σ = (−1)^{j+k}`, `T_kk = (N/(N+1)) cos θ_k + sin θ_k/(kπ)`, `θ_k = kπ/(N+1)`;
    ///   backwards (the mirror image) `T_kj (−1)^{j+k}`.
    ///
    /// Cost O(K² + N²) per shift from O(K + N) tables (`shift::ShiftTables`): nothing grows
    /// with the distance run.
    pub fn shift_window(&mut self, state: &mut [f64], shift: Shift) {
        let positions = self.positions_len();
        self.shift.apply(state, positions, shift == Shift::Backward);
    }

    /// The state in physical coordinates (O(N²); for checks and exports, not the hot path).
    pub fn physical_state(&self, state: &[f64]) -> PhysicalTrackState {
        let (k_modes, n) = (self.modes, self.sleepers);
        let rates = self.positions_len();
        let synth = |modal: &[f64]| -> Vec<f64> {
            (1..=n)
                .map(|i| {
                    (1..=n)
                        .map(|m| modal[m - 1] * (PI * (m * i) as f64 / (n as f64 + 1.0)).sin())
                        .sum()
                })
                .collect()
        };
        PhysicalTrackState {
            rail_modes: state[..k_modes].to_vec(),
            sleepers: synth(&state[k_modes..k_modes + n]),
            ballast: synth(&state[k_modes + n..rates]),
            rail_mode_rates: state[rates..rates + k_modes].to_vec(),
            sleeper_rates: synth(&state[rates + k_modes..rates + k_modes + n]),
            ballast_rates: synth(&state[rates + k_modes + n..]),
        }
    }
}

impl Track {
    /// Number of displacement values in the state (`K + 2N`); the rates follow them.
    pub fn positions_count(&self) -> usize {
        self.positions_len()
    }
}
