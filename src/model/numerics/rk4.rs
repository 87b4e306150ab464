//! The classical fourth-order Runge–Kutta scheme (the paper's), for any `OdeSystem`.

use super::stepping::{OdeSystem, Stepper};
use crate::model::simd::{self, CodePath, Kernel};

/// Classical RK4 with its stage storage.
#[derive(Debug, Clone, Default)]
pub struct Rk4 {
    stage_rate: Vec<f64>,
    stage_state: Vec<f64>,
    increment: Vec<f64>,
    /// The code path the step is built for.
    path: CodePath,
}

impl Rk4 {
    /// RK4 for a state of `len` values, on the fastest code path this CPU has.
    pub fn new(len: usize) -> Self {
        Rk4::on(CodePath::detected(), len)
    }

    /// RK4 on the baseline code path only (to check that every path gives the same bits).
    pub fn baseline(len: usize) -> Self {
        Rk4::on(CodePath::baseline(), len)
    }

    fn on(path: CodePath, len: usize) -> Self {
        Rk4 {
            stage_rate: vec![0.0; len],
            stage_state: vec![0.0; len],
            increment: vec![0.0; len],
            path,
        }
    }
}

impl<S: OdeSystem + ?Sized> Stepper<S> for Rk4 {
    fn step(&mut self, system: &mut S, time: f64, state: &mut [f64], step: f64) {
        let path = self.path;
        simd::avx2(
            path,
            Rk4Step {
                rk4: self,
                system,
                time,
                state,
                step,
            },
        );
    }
}

/// One RK4 step as a kernel of `simd`: the AVX2 build has 4-wide vectors for the stage updates
/// and the track's block loops inlined into it, and rounds as the baseline build does.
struct Rk4Step<'a, S: ?Sized> {
    rk4: &'a mut Rk4,
    system: &'a mut S,
    time: f64,
    state: &'a mut [f64],
    step: f64,
}

impl<S: OdeSystem + ?Sized> Kernel for Rk4Step<'_, S> {
    type Output = ();

    #[inline(always)]
    fn run(self) {
        rk4_step(self.rk4, self.system, self.time, self.state, self.step);
    }
}

/// One classical RK4 step.
#[inline(always)]
fn rk4_step<S: OdeSystem + ?Sized>(
    rk4: &mut Rk4,
    system: &mut S,
    time: f64,
    state: &mut [f64],
    step: f64,
) {
    if rk4.stage_rate.len() != state.len() {
        // Keep the code path chosen for this stepper; only the storage changes.
        *rk4 = Rk4::on(rk4.path, state.len());
    }
    let half = 0.5 * step;
    let Rk4 {
        stage_rate: k,
        stage_state: y,
        increment: sum,
        ..
    } = rk4;
    // k1
    system.derivative(time, state, k);
    for (((sum, y), k), y0) in sum.iter_mut().zip(y.iter_mut()).zip(k.iter()).zip(&*state) {
        *sum = *k;
        *y = y0 + half * k;
    }
    // k2
    system.derivative(time + half, y, k);
    for (((sum, y), k), y0) in sum.iter_mut().zip(y.iter_mut()).zip(k.iter()).zip(&*state) {
        *sum += 2.0 * k;
        *y = y0 + half * k;
    }
    // k3
    system.derivative(time + half, y, k);
    for (((sum, y), k), y0) in sum.iter_mut().zip(y.iter_mut()).zip(k.iter()).zip(&*state) {
        *sum += 2.0 * k;
        *y = y0 + step * k;
    }
    // k4
    system.derivative(time + step, y, k);
    let sixth = step / 6.0;
    for ((y0, sum), k) in state.iter_mut().zip(sum.iter()).zip(k.iter()) {
        *y0 += sixth * (sum + k);
    }
}
