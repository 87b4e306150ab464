//! Exponential time integration: every linear track block is propagated exactly over a step,
//! only the contact forces (and the states outside the track, the vehicle's) are integrated
//! by quadrature, so the step is set by the contact and the flat, not by the stiffest rail mode.
//!
//! # The scheme
//! The track obeys `ż = L z + B g(t)` with `L` block diagonal (`Track::blocks`, MODEL.md
//! "Structure worth knowing") and `g` the generalized loads of the two contact forces, the only
//! non-linear term. The step is the five-stage exponential Runge–Kutta scheme of Hochbruck and
//! Ostermann (SIAM J. Numer. Anal. 43, 2005, eq. 5.19), of order 4 also when `hL` is large,
//! where the Cox–Matthews ETDRK4 scheme and Krogstad's four-stage scheme lose order. With
//! `φ_{k,i} = φ_k(c_i hL)`, `c = (0, ½, ½, 1, ½)`:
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
//! (`a31 = a21 − φ_{2,3}`, `a51 = a21 − ¼φ_{2,5} − a52`, `a54 = ¼φ_{2,5} − a52`), so that
//! five r × r matrices hold all the stage coefficients' rail rows and a stage reads at most two
//! of them: at K ≥ 4N the stage products are bound by reading their matrices. The update is summed in φ-form, `z⁺ = e^{hL} z + h(φ1 w1 + φ2 w2 +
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

mod checked;
mod forcing;
mod kernels;
mod layout;
mod propagators;
mod shapes;
mod stages;
mod stepper;

pub use forcing::ContactForcing;
pub use stepper::ExponentialStepper;
