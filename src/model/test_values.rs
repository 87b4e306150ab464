//! Reproducible test inputs for the bit-for-bit comparisons of the vectorised loops.

/// Reproducible values of every magnitude and sign (a linear congruential sequence).
pub(crate) fn values(count: usize, seed: u64) -> Vec<f64> {
    let mut state = seed;
    (0..count)
        .map(|_| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 10f64.powi((state % 7) as i32 - 3)
        })
        .collect()
}
