//! A rail-top profile generated from a spectrum of MODEL.md, by seed, for any distance.
//!
//! Method (docs/design/rail-profile.md): a sum of sinusoids,
//! `η(x) = Σ_c A_c sin(Ω_c x + φ_c)`, one per frequency bin, the bins log-spaced over the band
//! (`BINS_PER_OCTAVE`); in each bin a seeded uniform frequency `Ω_c` and phase `φ_c`, and the
//! amplitude `A_c = √(2 ∫_bin S dΩ)`, so that the variance `Σ A_c²/2` is `∫ S dΩ` over the band
//! exactly. The sum is sampled on the global grid `x_i = i·dx` (`dx` = the shortest wavelength /
//! `SAMPLES_PER_SHORTEST_WAVELENGTH`) in blocks of `BLOCK` samples, and a uniform cubic B-spline
//! (C2) joins the samples; each amplitude is divided by the spline's gain at its frequency
//! before sampling, so the spline carries every sinusoid at its own amplitude.
//!
//! A block is a function of the seed and its index only: each sinusoid's phasor is set from
//! `sin_cos` at the block's first sample and turned by its per-sample rotation through the block.
//! So `η(x)` is the same bits whatever was evaluated before, in which order, or whether the
//! samples came from the cache or were made on the spot.

use super::bspline;
use super::error::ProfileError;
use super::spectrum::{angular_frequency, Spectrum};
use super::splitmix::SplitMix64;
use std::f64::consts::PI;
use std::sync::Arc;

/// Frequency bins (sinusoids) per octave of the band.
pub const BINS_PER_OCTAVE: f64 = 32.0;
/// Grid samples per shortest wavelength of the band: `Ω_max dx = π/8`, where the spline's largest
/// image is `(1/15)⁴ = 2·10⁻⁵` of the sinusoid (slope `3·10⁻⁴`, curvature `4·10⁻³`).
pub const SAMPLES_PER_SHORTEST_WAVELENGTH: f64 = 16.0;
/// Samples per block: the unit of generation and caching.
pub const BLOCK: usize = 64;
/// The cache never holds more samples than this (8 MiB), whatever interval is prepared.
pub const MAX_CACHED_SAMPLES: usize = 1 << 20;
/// The wavelengths a band may span (m): below a centimetre the contact patch filters a profile
/// anyway (and the grid would get very fine); above 10 km a wave is a gradient, not a profile.
pub const WAVELENGTH_LIMITS: (f64, f64) = (0.01, 10_000.0);
/// |x| beyond which η is NaN (m): the grid phases `Ω_c x` lose digits beyond it (at 10⁸ m
/// their rounding is 10⁻⁷ rad on FRA's band, 10⁻⁵ rad for a 1 cm shortest wavelength).
pub const MAX_POSITION: f64 = 1e8;
/// Sinusoids are summed in this many interleaved partial sums (vector lanes), in a fixed order.
const LANES: usize = 4;

/// The parameters of a generated profile.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpectrumSettings {
    pub spectrum: Spectrum,
    pub seed: u64,
    /// Shortest and longest wavelength (m); 0 takes the spectrum's band edge of MODEL.md.
    pub min_wavelength: f64,
    pub max_wavelength: f64,
}

impl SpectrumSettings {
    /// The spectrum over its own band.
    pub fn new(spectrum: Spectrum, seed: u64) -> Self {
        SpectrumSettings {
            spectrum,
            seed,
            min_wavelength: 0.0,
            max_wavelength: 0.0,
        }
    }

    /// `(shortest, longest)` wavelength after the defaults, checked.
    pub fn wavelength_band(&self) -> Result<(f64, f64), ProfileError> {
        let (default_min, default_max) = self.spectrum.wavelength_band();
        let pick = |name, given: f64, default| {
            if given == 0.0 {
                Ok(default)
            } else if given.is_finite()
                && (WAVELENGTH_LIMITS.0..=WAVELENGTH_LIMITS.1).contains(&given)
            {
                Ok(given)
            } else {
                Err(ProfileError::parameter(
                    name,
                    given,
                    "must be 0 (the spectrum's band) or between 0.01 m and 10 km",
                ))
            }
        };
        let shortest = pick("minWavelength", self.min_wavelength, default_min)?;
        let longest = pick("maxWavelength", self.max_wavelength, default_max)?;
        if shortest >= longest {
            return Err(ProfileError::parameter(
                "minWavelength",
                format!("{shortest} m with maxWavelength = {longest} m"),
                "the shortest wavelength must be shorter than the longest",
            ));
        }
        Ok((shortest, longest))
    }
}

/// The sinusoids, structure of arrays, padded to a whole number of lanes with silent ones.
#[derive(Debug, PartialEq)]
struct Sinusoids {
    /// `Ω_c dx`: phase advance per grid step (rad).
    step: Vec<f64>,
    /// `cos`, `sin` of the step: the per-sample rotation of the phasor.
    turn_cos: Vec<f64>,
    turn_sin: Vec<f64>,
    phase: Vec<f64>,
    /// Control-point amplitude `A_c / gain(Ω_c dx)` (m).
    amplitude: Vec<f64>,
    /// Number of real sinusoids (the rest is padding).
    count: usize,
}

/// A generated profile with its cache of grid samples.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneratedProfile {
    settings: SpectrumSettings,
    /// `(Ω_min, Ω_max)` (rad/m).
    band: (f64, f64),
    variance: f64,
    dx: f64,
    inv_dx: f64,
    sinusoids: Arc<Sinusoids>,
    cache: Cache,
    /// Reused buffers: the next cache while it is built, and the phasors of a block.
    spare: Cache,
    phasor_re: Vec<f64>,
    phasor_im: Vec<f64>,
}

/// Whole blocks of grid samples from `first_sample` (a multiple of BLOCK), and the polynomial
/// of every cell they hold all four control points of: cells `first_sample + 1 …`.
#[derive(Debug, Clone, PartialEq)]
struct Cache {
    samples: Vec<f64>,
    cells: Vec<[f64; 4]>,
    first_sample: i64,
    /// `first_sample + 1`: the cell of `cells[0]`.
    first_cell: i64,
    /// The grid coordinates `t = x/dx` whose cells are held: `covered.0 ≤ t < covered.1`.
    covered: (f64, f64),
}

impl Cache {
    fn empty() -> Cache {
        Cache {
            samples: Vec::new(),
            cells: Vec::new(),
            first_sample: 0,
            first_cell: 1,
            covered: (f64::INFINITY, f64::NEG_INFINITY),
        }
    }

    fn first_block(&self) -> i64 {
        self.first_sample / BLOCK as i64
    }

    fn end_block(&self) -> i64 {
        self.first_block() + (self.samples.len() / BLOCK) as i64
    }
}

impl GeneratedProfile {
    pub fn new(settings: SpectrumSettings) -> Result<Self, ProfileError> {
        let (shortest, longest) = settings.wavelength_band()?;
        let band = (angular_frequency(longest), angular_frequency(shortest));
        let dx = shortest / SAMPLES_PER_SHORTEST_WAVELENGTH;
        let sinusoids = Sinusoids::draw(settings.spectrum, settings.seed, band, dx);
        let padded = sinusoids.step.len();
        Ok(GeneratedProfile {
            settings,
            band,
            variance: settings.spectrum.integral(band.0, band.1),
            dx,
            inv_dx: 1.0 / dx,
            sinusoids: Arc::new(sinusoids),
            cache: Cache::empty(),
            spare: Cache::empty(),
            phasor_re: vec![0.0; padded],
            phasor_im: vec![0.0; padded],
        })
    }

    pub fn settings(&self) -> &SpectrumSettings {
        &self.settings
    }

    /// `(Ω_min, Ω_max)` (rad/m).
    pub fn band(&self) -> (f64, f64) {
        self.band
    }

    /// `σ² = ∫ S dΩ` over the band (m²).
    pub fn variance(&self) -> f64 {
        self.variance
    }

    /// The grid spacing `dx` (m).
    pub fn grid_spacing(&self) -> f64 {
        self.dx
    }

    /// Number of sinusoids summed.
    pub fn sinusoid_count(&self) -> usize {
        self.sinusoids.count
    }

    /// Samples held in the cache now.
    pub fn cached_samples(&self) -> usize {
        self.cache.samples.len()
    }

    /// Whether `eta` and `eta_and_slope` read every `x` of `[x_min, x_max]` from the cache.
    #[inline]
    pub fn covers(&self, x_min: f64, x_max: f64) -> bool {
        // ⌊t⌋ ≥ n ⇔ t ≥ n and ⌊t⌋ < n ⇔ t < n for an integer n.
        let (low, high) = self.cache.covered;
        x_min * self.inv_dx >= low && x_max * self.inv_dx < high
    }

    /// Makes sure the cache holds the samples for every `x` of `[x_min, x_max]` (the runner
    /// calls it between steps with the interval the wheels will cover). On a miss it caches the
    /// interval with a margin either side of a quarter of it (at least a block), and nothing
    /// else: memory follows the interval, not the distance run, and the cost of moving the
    /// cache is spread over a quarter of the interval's travel. An interval needing more than
    /// `MAX_CACHED_SAMPLES` is cached from its start; its end is then evaluated without the
    /// cache (the same values, slower). Non-finite bounds, or bounds beyond `MAX_POSITION`,
    /// leave the cache as it is.
    pub fn prepare(&mut self, x_min: f64, x_max: f64) {
        let (x_min, x_max) = (x_min.min(x_max), x_min.max(x_max));
        if self.covers(x_min, x_max) || !(x_min >= -MAX_POSITION && x_max <= MAX_POSITION) {
            return;
        }
        // The control points the interval's cells read.
        let first = floor_index(x_min * self.inv_dx) - 1;
        let last = floor_index(x_max * self.inv_dx) + 2;
        let block = BLOCK as i64;
        let (needed_first, needed_last) = (first.div_euclid(block), last.div_euclid(block));
        let needed = needed_last - needed_first + 1;
        let margin = (needed / 4).max(1);
        let max_blocks = (MAX_CACHED_SAMPLES / BLOCK) as i64;
        let (first_block, last_block) = if needed + 2 * margin <= max_blocks {
            (needed_first - margin, needed_last + margin)
        } else {
            (needed_first - 1, needed_first + max_blocks - 2)
        };
        let old = &self.cache;
        if first_block == old.first_block() && last_block + 1 == old.end_block() {
            return;
        }
        let mut next = std::mem::replace(&mut self.spare, Cache::empty());
        next.samples.clear();
        next.cells.clear();
        next.first_sample = first_block * block;
        for k in first_block..=last_block {
            let start = next.samples.len();
            if (old.first_block()..old.end_block()).contains(&k) {
                let offset = (k * block - old.first_sample) as usize;
                next.samples
                    .extend_from_slice(&old.samples[offset..offset + BLOCK]);
            } else {
                next.samples.resize(start + BLOCK, 0.0);
                self.sinusoids.generate(
                    k,
                    &mut next.samples[start..],
                    &mut self.phasor_re,
                    &mut self.phasor_im,
                );
            }
        }
        // A cell's polynomial is a function of its four samples, which are the same bits in
        // both caches: copied where the old cache held it, computed where not.
        next.first_cell = next.first_sample + 1;
        for m in 0..next.samples.len() - 3 {
            let cell = next.first_cell + m as i64;
            let old_index = cell.wrapping_sub(old.first_cell) as usize;
            let polynomial = match old.cells.get(old_index) {
                Some(&polynomial) => polynomial,
                None => bspline::cell_polynomial([
                    next.samples[m],
                    next.samples[m + 1],
                    next.samples[m + 2],
                    next.samples[m + 3],
                ]),
            };
            next.cells.push(polynomial);
        }
        next.covered = (
            next.first_cell as f64,
            (next.first_sample + next.samples.len() as i64 - 2) as f64,
        );
        self.spare = std::mem::replace(&mut self.cache, next);
    }

    /// `η(x)` (m).
    #[inline]
    pub fn eta(&self, x: f64) -> f64 {
        let t = x * self.inv_dx;
        let cell = floor_index(t);
        let u = t - cell as f64;
        match self
            .cache
            .cells
            .get(cell.wrapping_sub(self.cache.first_cell) as usize)
        {
            Some(&polynomial) => bspline::value(polynomial, u),
            None => bspline::value(self.uncached(x, cell), u),
        }
    }

    /// `η(x)` (m) and `dη/dx`. Read from the cache where `prepare` put the samples (a few tens
    /// of instructions); elsewhere the samples are made on the spot (the same values, about a
    /// block's generation each). NaN for a non-finite `x`, and outside the cache for `|x|`
    /// beyond `MAX_POSITION`.
    #[inline]
    pub fn eta_and_slope(&self, x: f64) -> (f64, f64) {
        let t = x * self.inv_dx;
        let cell = floor_index(t);
        let u = t - cell as f64;
        let (value, derivative) = match self
            .cache
            .cells
            .get(cell.wrapping_sub(self.cache.first_cell) as usize)
        {
            Some(&polynomial) => bspline::value_and_derivative(polynomial, u),
            None => bspline::value_and_derivative(self.uncached(x, cell), u),
        };
        (value, derivative * self.inv_dx)
    }

    /// The polynomial of a cell the cache does not hold, from samples made on the spot (cold).
    #[cold]
    #[inline(never)]
    fn uncached(&self, x: f64, cell: i64) -> [f64; 4] {
        if x.is_nan() || x.abs() > MAX_POSITION {
            return [f64::NAN; 4];
        }
        let first = cell - 1;
        let padded = self.sinusoids.step.len();
        let (mut re, mut im) = (vec![0.0; padded], vec![0.0; padded]);
        let mut block = [0.0; BLOCK];
        let mut made: Option<i64> = None;
        let mut control = [0.0; 4];
        for (m, value) in control.iter_mut().enumerate() {
            let i = first + m as i64;
            let k = i.div_euclid(BLOCK as i64);
            let j = i.rem_euclid(BLOCK as i64) as usize;
            if made != Some(k) {
                // Up to the last of the four in this block: the prefix of the same block.
                let end = (first + 3 - k * BLOCK as i64).min(BLOCK as i64 - 1) as usize;
                self.sinusoids
                    .generate(k, &mut block[..=end], &mut re, &mut im);
                made = Some(k);
            }
            *value = block[j];
        }
        bspline::cell_polynomial(control)
    }

    /// `Σ A_c sin(Ω_c x + φ_c)` summed directly, the function the spline represents.
    #[cfg(test)]
    pub(crate) fn direct(&self, x: f64) -> (f64, f64) {
        let s = &self.sinusoids;
        let t = x * self.inv_dx;
        let mut value = 0.0;
        let mut slope = 0.0;
        for c in 0..s.count {
            let amplitude = s.amplitude[c] * bspline::gain(s.step[c]);
            let angle = s.step[c] * t + s.phase[c];
            value += amplitude * angle.sin();
            slope += amplitude * s.step[c] * self.inv_dx * angle.cos();
        }
        (value, slope)
    }

    /// `Σ A_c²/2`: the variance the sinusoids carry.
    #[cfg(test)]
    pub(crate) fn sinusoid_variance(&self) -> f64 {
        let s = &self.sinusoids;
        (0..s.count)
            .map(|c| 0.5 * (s.amplitude[c] * bspline::gain(s.step[c])).powi(2))
            .sum()
    }

    /// The sinusoids' frequencies (rad/m).
    #[cfg(test)]
    pub(crate) fn frequencies(&self) -> Vec<f64> {
        let s = &self.sinusoids;
        s.step[..s.count]
            .iter()
            .map(|step| step * self.inv_dx)
            .collect()
    }
}

/// `⌊t⌋` for `|t|` within `MAX_POSITION / dx`: a truncation and a correction below zero,
/// without the library call `f64::floor` is on a baseline x86-64 (no SSE4.1 `roundsd`).
#[inline(always)]
fn floor_index(t: f64) -> i64 {
    let truncated = t as i64;
    truncated.wrapping_sub(i64::from((truncated as f64) > t))
}

impl Sinusoids {
    /// One sinusoid per log-spaced bin of `band`, drawn from the seed: the frequency uniform in
    /// the bin, then the phase uniform in [0, 2π).
    fn draw(spectrum: Spectrum, seed: u64, band: (f64, f64), dx: f64) -> Sinusoids {
        let (omega_min, omega_max) = band;
        let octaves = (omega_max / omega_min).log2();
        let bins = ((octaves * BINS_PER_OCTAVE).ceil() as usize).max(1);
        let ratio = (omega_max / omega_min).powf(1.0 / bins as f64);
        let edge = |b: usize| {
            if b == bins {
                omega_max
            } else {
                omega_min * ratio.powi(b as i32)
            }
        };
        let padded = bins.div_ceil(LANES) * LANES;
        let mut s = Sinusoids {
            step: Vec::with_capacity(padded),
            turn_cos: Vec::with_capacity(padded),
            turn_sin: Vec::with_capacity(padded),
            phase: Vec::with_capacity(padded),
            amplitude: Vec::with_capacity(padded),
            count: bins,
        };
        let mut rng = SplitMix64::new(seed);
        for b in 0..bins {
            let (low, high) = (edge(b), edge(b + 1));
            let omega = low + rng.next_unit() * (high - low);
            let phase = 2.0 * PI * rng.next_unit();
            let step = omega * dx;
            let amplitude = (2.0 * spectrum.integral(low, high)).sqrt() / bspline::gain(step);
            s.push(step, phase, amplitude);
        }
        while s.step.len() < padded {
            s.push(0.0, 0.0, 0.0);
        }
        s
    }

    fn push(&mut self, step: f64, phase: f64, amplitude: f64) {
        let (sin, cos) = step.sin_cos();
        self.step.push(step);
        self.turn_cos.push(cos);
        self.turn_sin.push(sin);
        self.phase.push(phase);
        self.amplitude.push(amplitude);
    }

    /// Samples `k·BLOCK … k·BLOCK + out.len() − 1` into `out` (at most a block). The phasor
    /// `A (cos θ, sin θ)` starts at `θ = Ω dx · kBLOCK + φ` and turns by `Ω dx` per sample; the
    /// sample is the sum of the imaginary parts, in lanes of a fixed order.
    fn generate(&self, k: i64, out: &mut [f64], re: &mut [f64], im: &mut [f64]) {
        let start = (k * BLOCK as i64) as f64;
        for c in 0..self.step.len() {
            let (sin, cos) = (self.step[c] * start + self.phase[c]).sin_cos();
            re[c] = self.amplitude[c] * cos;
            im[c] = self.amplitude[c] * sin;
        }
        for value in out.iter_mut() {
            let mut sums = [0.0; LANES];
            for (((re, im), cos), sin) in re
                .chunks_exact_mut(LANES)
                .zip(im.chunks_exact_mut(LANES))
                .zip(self.turn_cos.chunks_exact(LANES))
                .zip(self.turn_sin.chunks_exact(LANES))
            {
                for lane in 0..LANES {
                    sums[lane] += im[lane];
                    let turned_re = re[lane] * cos[lane] - im[lane] * sin[lane];
                    im[lane] = re[lane] * sin[lane] + im[lane] * cos[lane];
                    re[lane] = turned_re;
                }
            }
            *value = (sums[0] + sums[1]) + (sums[2] + sums[3]);
        }
    }
}

#[cfg(test)]
#[path = "generated_tests.rs"]
mod tests;

#[cfg(test)]
#[path = "psd_tests.rs"]
mod psd_tests;
