//! SplitMix64 (Steele, Lea & Flood, "Fast splittable pseudorandom number generators", 2014;
//! the reference `splitmix64.c` by S. Vigna), the seeded source of a generated profile's
//! frequencies and phases.
//!
//! Written here rather than taken from a crate: it is six lines, its output is fixed by the
//! published reference (checked below), and a generated track must stay the same track for a
//! given seed across releases. The `rand` family does not promise that for its distributions
//! (the float and range conversions changed between 0.8 and 0.9), so the bits would hang on a
//! dependency's version for no gain.

/// The generator: a 64-bit Weyl sequence through a mixing function.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// Every seed, 0 included, starts a full-period stream.
    pub fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1): the top 53 bits, exactly representable, so the value is the same on
    /// every platform.
    pub fn next_unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The first outputs of the reference `splitmix64.c` for this seed.
    #[test]
    fn splitmix_matches_the_reference_implementation() {
        let mut rng = SplitMix64::new(1_477_776_061_723_855_037);
        let expected: [u64; 6] = [
            1_985_237_415_132_408_290,
            2_979_275_885_539_914_483,
            13_511_426_838_097_143_398,
            8_488_337_342_461_049_707,
            15_141_737_807_933_549_159,
            17_093_170_987_380_407_015,
        ];
        for value in expected {
            assert_eq!(rng.next_u64(), value);
        }
    }

    #[test]
    fn splitmix_unit_values_lie_in_the_half_open_interval() {
        let mut rng = SplitMix64::new(0);
        let mut sum = 0.0;
        for _ in 0..10_000 {
            let u = rng.next_unit();
            assert!((0.0..1.0).contains(&u));
            sum += u;
        }
        // Mean of 10⁴ uniforms: 0.5 ± 0.0029 (one standard deviation); 5σ.
        assert!(
            (sum / 10_000.0 - 0.5).abs() < 0.015,
            "mean {}",
            sum / 10_000.0
        );
    }
}
