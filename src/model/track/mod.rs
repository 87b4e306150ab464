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
//!
//! Support defects (hanging sleepers, a sleeper's own pad and ballast) are local corrections
//! of these blocks: forces on the sleepers concerned, projected onto the blocks (`supports`).

mod blocks;
mod detector;
mod equations;
mod modes;
mod probe;
mod supported;
mod supported_statics;
mod supports;

pub use blocks::TrackBlock;
pub use detector::{DetectorProbe, ShearMethod};
pub use equations::{PhysicalTrackState, PointLoad, Shift, Track};
pub(crate) use modes::{dot, ChainRotation, Chains, PortableRotation};
pub use probe::{SleeperProbe, SleeperResponse};
pub use supports::{ModalElongations, SupportLaw};
