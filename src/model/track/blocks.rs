//! The track's independent linear blocks (MODEL.md "Structure worth knowing"), for the
//! exponential scheme's exact propagators.

use super::equations::Track;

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
