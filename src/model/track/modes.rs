//! The rail's mode shapes by rotation chains, and the sums they feed.

/// Four rotation chains (`Track::mode_shapes`) one step on: `sin((k+4)θ) = sin(kθ)cos 4θ +
/// cos(kθ)sin 4θ`, `cos((k+4)θ) = cos(kθ)cos 4θ − sin(kθ)sin 4θ`.
#[inline(always)]
pub(super) fn rotate_chains(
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
