//! The ballasted track: an Euler–Bernoulli rail in `K` sine modes on `N` discrete rail pads,
//! sleepers, ballast blocks with shear coupling and subgrade (MODEL.md "Track").
//!
//! # Coordinates
//! The rail is held in its modal coordinates `q_k` (MODEL.md). The sleeper and ballast
//! displacements are held in the discrete-sine (DST-I) basis of the sleepers,
//! `w_s,i = Σ_m S_im a_m`, `w_b,i = Σ_m S_im b_m` with `S_im = sin(mπi/(N+1))`
//! (MODEL.md "Structure worth knowing"). In that basis
//! - the rail displacement at the sleepers is `Σ_m S_im Q_m`, where `Q_m = Σ_k σ_k q_k` over
//!   the rail modes `k` that alias onto sleeper mode `m` (`k ≡ ±m mod 2(N+1)`, sign `σ_k`);
//! - the pad forces are `F_p,i = Σ_m S_im f_m` with `f_m = K_p(Q_m − a_m) + C_p(Q̇_m − ȧ_m)`;
//! - `Σ_i F_p,i sin(kπx_i/l) = σ_k (N+1)/2 · f_m(k)` because `Σ_i S_im S_in = (N+1)/2 δ_mn`;
//! - the shear operator is diagonal: `S_i = Σ_m S_im λ_m (K_w b_m + C_w ḃ_m)`,
//!   `λ_m = 2 − 2cos(mπ/(N+1))`.
//!
//! So the linear track splits into independent blocks (sleeper mode `m`, ballast mode `m` and
//! the rail modes aliasing onto `m`), coupled only by the moving contact forces, and one
//! right-hand side costs O(N + K) instead of the O(N·K) of the plain sums. This is the same
//! model as MODEL.md's equations for every `K ≥ 1` and `N ≥ 1`, not an approximation.
//!
//! State layout (`2(K + 2N)` values): `q (K), a (N), b (N)`, then their rates in the same order.

use super::params::TrackParams;
use super::shift::ShiftTables;
use std::f64::consts::PI;

/// Where rail mode `k` lands on the sleepers: `sin(kπx_i/l) = sign · S_i,m` for all `i`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Alias {
    /// 0-based sleeper mode, or `None` when `k` is a multiple of `N + 1` (a mode with nodes at
    /// every sleeper, which the pads do not feel).
    sleeper_mode: Option<usize>,
    sign: f64,
}

/// A contact force acting on the rail at a point whose mode shape `sin(kπx/l)` is `shape`.
#[derive(Debug, Clone, Copy)]
pub struct PointLoad<'a> {
    pub force: f64,
    pub shape: &'a [f64],
}

/// Response at one sleeper (MODEL.md eq. 7 and eq. 10).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SleeperResponse {
    /// Rail pad force `F_p,i` (N, compression positive).
    pub pad_force: f64,
    /// Ballast force `F_sb,i = F_b,i + S_i` (MODEL.md eq. 10).
    pub ballast_force: f64,
    /// Rail displacement above the sleeper `w_r(x_i)` (m).
    pub rail_displacement: f64,
    /// `w_s,i` (m).
    pub sleeper_displacement: f64,
    /// `w_b,i` (m).
    pub ballast_displacement: f64,
}

/// What is needed to evaluate one sleeper's response quickly at every output instant.
#[derive(Debug, Clone, PartialEq)]
pub struct SleeperProbe {
    /// Sleeper of the line (any integer: sleeper `i` sits at `x = i·l_s`).
    pub line_sleeper: i64,
    /// The window offset `o` this probe was made for.
    pub offset: i64,
    /// 1-based index in the window, `None` while the window does not hold the sleeper (it is
    /// then at rest and its response is 0).
    pub sleeper: Option<usize>,
    /// `sin(kπx_i/l)`, k = 1..K.
    rail_shape: Vec<f64>,
    /// `S_im = sin(mπi/(N+1))`, m = 1..N.
    sleeper_row: Vec<f64>,
    /// `S_im·λ_m`, m = 1..N, with `λ_m` the eigenvalues of the ballast shear operator: its row
    /// at sleeper i in the DST-I basis, so that `S_i` (MODEL.md, paper eq. 10) is two sums.
    shear_row: Vec<f64>,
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
    params: TrackParams,
    modes: usize,
    sleepers: usize,
    rail_length: f64,
    /// `(EI/m_r)(kπ/l)⁴`.
    rail_stiffness_per_mass: Vec<f64>,
    alias: Vec<Alias>,
    /// `K ≤ N`: mode `k` is sleeper mode `k` with sign +1 and the pad coupling is diagonal.
    aliasing_is_identity: bool,
    /// `λ_m`, eigenvalues of the ballast shear operator.
    shear_eigenvalue: Vec<f64>,
    /// `K_f + λ_m K_w` and `C_f + λ_m C_w`: what holds ballast mode `m` down.
    ballast_support_stiffness: Vec<f64>,
    ballast_support_damping: Vec<f64>,
    /// `2/(m_r l)`, the modal force factor of MODEL.md's rail equation.
    modal_force_factor: f64,
    // Work space of `derivative`, kept to avoid allocation on the hot path.
    rail_at_sleepers: Vec<f64>,
    rail_rate_at_sleepers: Vec<f64>,
    pad_force_modal: Vec<f64>,
    /// Tables of the window shift (MODEL.md "Running any distance"), see `shift_window`.
    shift: ShiftTables,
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

    fn positions_len(&self) -> usize {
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
        // Two sets of chains at a time, each set in locals and every chunk without a bounds
        // check: 1.4 k fewer instructions per exponential step at K = 4N than four sets
        // indexed in an array (the same arithmetic, so the same bits).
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
            [front, rear] if self.aliasing_is_identity => {
                let (front_shape, rear_shape) = (&front.shape[..k_modes], &rear.shape[..k_modes]);
                for ((((acc, qk), omega_sq), (fs, rs)), pad) in modal
                    .zip(front_shape.iter().zip(rear_shape))
                    .zip(&self.pad_force_modal)
                {
                    let generalized = front.force * fs + rear.force * rs;
                    *acc = -omega_sq * qk + factor * (generalized - pad_projection * pad);
                }
            }
            _ => {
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

    /// A probe for sleeper `sleeper` (1-based, `1 ≤ sleeper ≤ N`) of the window at `o = 0`.
    pub fn sleeper_probe(&self, sleeper: usize) -> Option<SleeperProbe> {
        if sleeper == 0 || sleeper > self.sleepers {
            return None;
        }
        Some(self.line_probe(sleeper as i64, 0, Some(sleeper)))
    }

    /// A probe for sleeper `line_sleeper` of the line, which is window sleeper `local` (or
    /// outside the window: `None`) while the window offset is `offset`.
    pub fn line_probe(&self, line_sleeper: i64, offset: i64, local: Option<usize>) -> SleeperProbe {
        let local = local.filter(|&i| (1..=self.sleepers).contains(&i));
        let n1 = self.sleepers as f64 + 1.0;
        let (rail_shape, sleeper_row) = match local {
            Some(i) => (
                self.mode_shape_at(i as f64 * self.params.sleeper_spacing),
                (1..=self.sleepers)
                    .map(|m| (PI * (m * i) as f64 / n1).sin())
                    .collect(),
            ),
            None => (Vec::new(), Vec::new()),
        };
        let shear_row = sleeper_row
            .iter()
            .zip(&self.shear_eigenvalue)
            .map(|(row, eigenvalue)| row * eigenvalue)
            .collect();
        SleeperProbe {
            line_sleeper,
            offset,
            sleeper: local,
            rail_shape,
            sleeper_row,
            shear_row,
        }
    }

    /// Pad force, ballast force (eq. 10) and displacements at the probed sleeper (all 0 for a
    /// sleeper outside the window, which is at rest).
    pub fn sleeper_response(&self, state: &[f64], probe: &SleeperProbe) -> SleeperResponse {
        if probe.sleeper.is_none() {
            return SleeperResponse::default();
        }
        let (k_modes, n) = (self.modes, self.sleepers);
        let p = &self.params;
        let rates = self.positions_len();
        let row = &probe.sleeper_row;
        let rail = dot(&state[..k_modes], &probe.rail_shape);
        let rail_rate = dot(&state[rates..rates + k_modes], &probe.rail_shape);
        let a = &state[k_modes..k_modes + n];
        let b = &state[k_modes + n..rates];
        let a_rate = &state[rates + k_modes..rates + k_modes + n];
        let b_rate = &state[rates + k_modes + n..];
        let sleeper = dot(a, row);
        let sleeper_rate = dot(a_rate, row);
        let ballast = dot(b, row);
        let ballast_rate = dot(b_rate, row);
        // S_i = Σ_m S_im λ_m (K_w b_m + C_w ḃ_m): two sums over the shear row (one serial
        // chain of N additions before, a quarter of these outputs' instructions).
        let shear = p.ballast_shear_stiffness * dot(b, &probe.shear_row)
            + p.ballast_shear_damping * dot(b_rate, &probe.shear_row);
        let ballast_spring = p.ballast_stiffness * (sleeper - ballast)
            + p.ballast_damping * (sleeper_rate - ballast_rate);
        SleeperResponse {
            pad_force: p.pad_stiffness * (rail - sleeper)
                + p.pad_damping * (rail_rate - sleeper_rate),
            ballast_force: ballast_spring + shear,
            rail_displacement: rail,
            sleeper_displacement: sleeper,
            ballast_displacement: ballast,
        }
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

/// One independent linear block of the track in the block basis (see the module docs): the
/// rail modes that alias onto one sleeper mode, that sleeper mode and its ballast mode, or a
/// rail mode the pads do not feel on its own. Its equations are
/// `mass·ẍ + damping·ẋ + stiffness·x = load_factor·g`, where `x` are the block's degrees of
/// freedom (its rail modes in the order of `rail_modes`, then the sleeper mode, then the ballast
/// mode) and `g` holds, for each rail mode `k` of the block, the generalized load of the point
/// loads `Σ_j P_j sin(kπx_j/l)` (the modal input vector of a point load is its mode shape).
#[derive(Debug, Clone, PartialEq)]
pub struct TrackBlock {
    /// 0-based rail modes `k − 1` of the block.
    pub rail_modes: Vec<usize>,
    /// 0-based sleeper mode `m − 1` (its sleeper and ballast coordinates `a_m`, `b_m`), or
    /// `None` for a rail mode with a node at every sleeper.
    pub sleeper_mode: Option<usize>,
    /// Where each degree of freedom sits in the position half of the track state (its rate
    /// sits `Track::positions_len()` further on).
    pub state_index: Vec<usize>,
    /// Row-major `dof × dof` matrices, `dof = rail_modes.len() + 2` (or `+ 0` without a
    /// sleeper mode).
    pub mass: Vec<f64>,
    pub damping: Vec<f64>,
    pub stiffness: Vec<f64>,
    /// `2/(m_r l)`: the force on a rail-mode equation per unit generalized load.
    pub load_factor: f64,
}

impl TrackBlock {
    pub fn dof(&self) -> usize {
        self.state_index.len()
    }
}

impl Track {
    /// Number of displacement values in the state (`K + 2N`); the rates follow them.
    pub fn positions_count(&self) -> usize {
        self.positions_len()
    }

    /// The track's independent linear blocks (MODEL.md "Structure worth knowing"): one per
    /// sleeper mode, with the rail modes that alias onto it, then one per rail mode that no
    /// sleeper mode sees. Together they hold every state value once, and
    /// `derivative` is exactly these blocks' equations plus the point loads.
    pub fn blocks(&self) -> Vec<TrackBlock> {
        let (k_modes, n) = (self.modes, self.sleepers);
        let p = &self.params;
        let factor = self.modal_force_factor;
        // The pad force of block m enters rail mode k as −factor·(N+1)/2·σ_k·f_m.
        let pad_gain = factor * 0.5 * (n as f64 + 1.0);
        let mut members: Vec<Vec<usize>> = vec![Vec::new(); n];
        let mut blocks = Vec::new();
        for (k, alias) in self.alias.iter().enumerate() {
            match alias.sleeper_mode {
                Some(m) => members[m].push(k),
                None => blocks.push(TrackBlock {
                    rail_modes: vec![k],
                    sleeper_mode: None,
                    state_index: vec![k],
                    mass: vec![1.0],
                    damping: vec![0.0],
                    stiffness: vec![self.rail_stiffness_per_mass[k]],
                    load_factor: factor,
                }),
            }
        }
        let mut sleeper_blocks = Vec::with_capacity(n);
        for (m, rails) in members.into_iter().enumerate() {
            let r = rails.len();
            let dof = r + 2;
            let (sleeper, ballast) = (r, r + 1);
            let mut mass = vec![0.0; dof * dof];
            let mut damping = vec![0.0; dof * dof];
            let mut stiffness = vec![0.0; dof * dof];
            let at = |row: usize, col: usize| row * dof + col;
            for (i, &k) in rails.iter().enumerate() {
                let sign_i = self.alias[k].sign;
                mass[at(i, i)] = 1.0;
                stiffness[at(i, i)] += self.rail_stiffness_per_mass[k];
                // f_m = K_p(Σ σ_l q_l − a) + C_p(Σ σ_l q̇_l − ȧ)
                for (l, &k_l) in rails.iter().enumerate() {
                    let sign_l = self.alias[k_l].sign;
                    stiffness[at(i, l)] += pad_gain * sign_i * sign_l * p.pad_stiffness;
                    damping[at(i, l)] += pad_gain * sign_i * sign_l * p.pad_damping;
                    // The sleeper feels the pad force f_m.
                    if i == 0 {
                        stiffness[at(sleeper, l)] -= sign_l * p.pad_stiffness;
                        damping[at(sleeper, l)] -= sign_l * p.pad_damping;
                    }
                }
                stiffness[at(i, sleeper)] -= pad_gain * sign_i * p.pad_stiffness;
                damping[at(i, sleeper)] -= pad_gain * sign_i * p.pad_damping;
            }
            // M_s ä = f_m − F_b,   M_b b̈ = F_b − (K_f + λ_m K_w) b − (C_f + λ_m C_w) ḃ
            mass[at(sleeper, sleeper)] = p.sleeper_mass;
            mass[at(ballast, ballast)] = p.ballast_mass;
            stiffness[at(sleeper, sleeper)] += p.pad_stiffness + p.ballast_stiffness;
            damping[at(sleeper, sleeper)] += p.pad_damping + p.ballast_damping;
            stiffness[at(sleeper, ballast)] -= p.ballast_stiffness;
            damping[at(sleeper, ballast)] -= p.ballast_damping;
            stiffness[at(ballast, sleeper)] -= p.ballast_stiffness;
            damping[at(ballast, sleeper)] -= p.ballast_damping;
            stiffness[at(ballast, ballast)] +=
                p.ballast_stiffness + self.ballast_support_stiffness[m];
            damping[at(ballast, ballast)] += p.ballast_damping + self.ballast_support_damping[m];
            let mut state_index = rails.clone();
            state_index.push(k_modes + m);
            state_index.push(k_modes + n + m);
            sleeper_blocks.push(TrackBlock {
                rail_modes: rails,
                sleeper_mode: Some(m),
                state_index,
                mass,
                damping,
                stiffness,
                load_factor: factor,
            });
        }
        sleeper_blocks.extend(blocks);
        sleeper_blocks
    }
}

/// Four rotation chains (`Track::mode_shapes`) one step on: `sin((k+4)θ) = sin(kθ)cos 4θ +
/// cos(kθ)sin 4θ`, `cos((k+4)θ) = cos(kθ)cos 4θ − sin(kθ)sin 4θ`.
#[inline(always)]
fn rotate_chains(
    sin: [f64; 4],
    cos: [f64; 4],
    step_sin: f64,
    step_cos: f64,
) -> ([f64; 4], [f64; 4]) {
    let mut next_sin = [0.0; 4];
    let mut next_cos = [0.0; 4];
    for lane in 0..4 {
        next_sin[lane] = sin[lane] * step_cos + cos[lane] * step_sin;
        next_cos[lane] = cos[lane] * step_cos - sin[lane] * step_sin;
    }
    (next_sin, next_cos)
}

/// Sets of four rotation chains `(sin, cos)` (`Track::mode_shapes`).
pub(crate) type Chains = ([f64; 4], [f64; 4]);

/// How `Track::mode_shapes` runs two sets of rotation chains through their chunks: each
/// chunk takes the sines of its set, then the set steps on by `rotate_chains` (the step's
/// sine and cosine are lane 3 of the set it starts from). Every implementation does the same
/// multiplications and additions in the same order, so gives the same bits.
pub(crate) trait ChainRotation {
    /// Returns the chains after the last chunk.
    fn rotate_pair(
        &self,
        chains: [Chains; 2],
        first: &mut [[f64; 4]],
        second: &mut [[f64; 4]],
    ) -> [Chains; 2];
}

/// `ChainRotation` in portable code.
pub(crate) struct PortableRotation;

impl ChainRotation for PortableRotation {
    #[inline(always)]
    fn rotate_pair(
        &self,
        chains: [Chains; 2],
        first: &mut [[f64; 4]],
        second: &mut [[f64; 4]],
    ) -> [Chains; 2] {
        rotate_chain_pair(chains, first, second)
    }
}

/// Two sets of rotation chains written into `first` and `second` side by side (independent,
/// so they pipeline); returns the chains after the last chunk.
#[inline(always)]
fn rotate_chain_pair(
    chains: [([f64; 4], [f64; 4]); 2],
    first: &mut [[f64; 4]],
    second: &mut [[f64; 4]],
) -> [([f64; 4], [f64; 4]); 2] {
    let [(mut s0, mut c0), (mut s1, mut c1)] = chains;
    let (step_sin_0, step_cos_0) = (s0[3], c0[3]);
    let (step_sin_1, step_cos_1) = (s1[3], c1[3]);
    for (t0, t1) in first.iter_mut().zip(second.iter_mut()) {
        *t0 = s0;
        *t1 = s1;
        (s0, c0) = rotate_chains(s0, c0, step_sin_0, step_cos_0);
        (s1, c1) = rotate_chains(s1, c1, step_sin_1, step_cos_1);
    }
    [(s0, c0), (s1, c1)]
}

/// `Σ a_i b_i` with independent partial sums, so it vectorises.
#[inline(always)]
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    const LANES: usize = 8;
    let len = a.len().min(b.len());
    let (a, b) = (&a[..len], &b[..len]);
    let mut partial = [0.0; LANES];
    let mut a_chunks = a.chunks_exact(LANES);
    let mut b_chunks = b.chunks_exact(LANES);
    for (x, y) in (&mut a_chunks).zip(&mut b_chunks) {
        for lane in 0..LANES {
            partial[lane] += x[lane] * y[lane];
        }
    }
    let tail: f64 = a_chunks
        .remainder()
        .iter()
        .zip(b_chunks.remainder())
        .map(|(x, y)| x * y)
        .sum();
    partial.iter().sum::<f64>() + tail
}
