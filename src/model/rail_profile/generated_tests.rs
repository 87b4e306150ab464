use super::*;

fn profile(spectrum: Spectrum, seed: u64) -> GeneratedProfile {
    GeneratedProfile::new(SpectrumSettings::new(spectrum, seed)).unwrap()
}

/// A deterministic scatter of positions (SplitMix64 again, so the test needs no crate).
fn scatter(count: usize, low: f64, high: f64, seed: u64) -> Vec<f64> {
    let mut rng = SplitMix64::new(seed);
    (0..count)
        .map(|_| low + rng.next_unit() * (high - low))
        .collect()
}

#[test]
fn profile_generated_sinusoids_carry_the_spectrum_variance_exactly() {
    for spectrum in Spectrum::ALL {
        let p = profile(spectrum, 7);
        let (short, long) = spectrum.wavelength_band();
        assert_eq!(p.band(), (2.0 * PI / long, 2.0 * PI / short));
        assert_eq!(p.grid_spacing(), short / 16.0);
        let relative = p.sinusoid_variance() / p.variance() - 1.0;
        assert!(relative.abs() < 1e-12, "{}: {relative}", spectrum.name());
        // 32 bins per octave: FRA spans 7.64 octaves, German 5.64.
        let octaves = (long / short).log2();
        assert_eq!(p.sinusoid_count(), (octaves * 32.0).ceil() as usize);
        let frequencies = p.frequencies();
        assert!(frequencies.windows(2).all(|w| w[0] < w[1]));
        assert!(frequencies[0] >= p.band().0 && frequencies[frequencies.len() - 1] <= p.band().1);
    }
}

/// The spline through the cached samples is the sum of sinusoids up to the spline's images,
/// bounded sinusoid by sinusoid from `bspline::image_ratio`.
#[test]
fn profile_generated_spline_follows_the_sum_of_sinusoids() {
    for spectrum in [Spectrum::Fra4, Spectrum::GermanHigh] {
        let mut p = profile(spectrum, 11);
        let s = p.sinusoids.clone();
        let (mut value_bound, mut slope_bound) = (0.0, 0.0);
        for c in 0..s.count {
            let amplitude = s.amplitude[c] * bspline::gain(s.step[c]);
            let below = bspline::image_ratio(s.step[c]);
            let above = s.step[c] / (2.0 * PI + s.step[c]);
            value_bound += amplitude * (below.powi(4) + above.powi(4));
            slope_bound += amplitude * s.step[c] * p.inv_dx * (below.powi(3) + above.powi(3));
        }
        // Images of m ≥ 2 and round-off.
        let (value_bound, slope_bound) = (1.1 * value_bound + 1e-15, 1.1 * slope_bound + 1e-13);
        p.prepare(1000.0, 1100.0);
        for x in scatter(5000, 1000.0, 1100.0, 3) {
            let (eta, slope) = p.eta_and_slope(x);
            let (exact, exact_slope) = p.direct(x);
            assert!(
                (eta - exact).abs() <= value_bound,
                "x = {x}: {eta} vs {exact}"
            );
            assert!((slope - exact_slope).abs() <= slope_bound, "x = {x}: slope");
        }
        // The images are a small part of the profile: σ is mm, the bound a fraction of a µm.
        assert!(value_bound < 1e-4 * p.variance().sqrt(), "{value_bound}");
    }
}

#[test]
fn profile_generated_same_x_same_bits_whatever_the_order() {
    let spectrum = Spectrum::Fra4;
    let positions = scatter(400, -50.0, 250.0, 5);
    let reference: Vec<(f64, f64)> = {
        let mut p = profile(spectrum, 42);
        positions
            .iter()
            .map(|&x| {
                p.prepare(x - 0.01, x + 0.01);
                assert!(p.covers(x, x));
                p.eta_and_slope(x)
            })
            .collect()
    };
    let bits = |(a, b): (f64, f64)| (a.to_bits(), b.to_bits());
    // Without any cache (every evaluation makes its own samples).
    let cold = profile(spectrum, 42);
    for (&x, &expected) in positions.iter().zip(&reference) {
        assert!(!cold.covers(x, x));
        assert_eq!(bits(cold.eta_and_slope(x)), bits(expected), "cold, x = {x}");
    }
    // Forward and backward runs with a moving window, as a vehicle in either direction.
    let mut sorted: Vec<(f64, (f64, f64))> =
        positions.iter().copied().zip(reference.clone()).collect();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    for direction in [1.0, -1.0] {
        let mut p = profile(spectrum, 42);
        let mut ordered = sorted.clone();
        if direction < 0.0 {
            ordered.reverse();
        }
        for (x, expected) in ordered {
            p.prepare(x - 1.25, x + 0.05);
            assert!(p.covers(x, x));
            assert_eq!(
                bits(p.eta_and_slope(x)),
                bits(expected),
                "run {direction}, x = {x}"
            );
        }
    }
    // One object prepared over the whole span, and a clone of it (a saved state).
    let mut wide = profile(spectrum, 42);
    wide.prepare(-60.0, 260.0);
    let saved = wide.clone();
    for (&x, &expected) in positions.iter().zip(&reference) {
        assert_eq!(bits(wide.eta_and_slope(x)), bits(expected));
        assert_eq!(bits(saved.eta_and_slope(x)), bits(expected));
        assert_eq!(wide.eta(x).to_bits(), expected.0.to_bits());
    }
}

/// Another seed is another track: over 30 km (a hundred of the longest waves) two seeds are
/// hardly correlated, and the same seed again is the same track.
#[test]
fn profile_generated_seeds_give_other_tracks() {
    let positions = scatter(3000, 0.0, 30_000.0, 8);
    let a = profile(Spectrum::Fra4, 42);
    let again = profile(Spectrum::Fra4, 42);
    let b = profile(Spectrum::Fra4, 43);
    let (mut cross, mut norm_a, mut norm_b) = (0.0, 0.0, 0.0);
    for &x in &positions {
        let (u, v) = (a.eta(x), b.eta(x));
        assert_eq!(u.to_bits(), again.eta(x).to_bits());
        assert_ne!(u, v);
        cross += u * v;
        norm_a += u * u;
        norm_b += v * v;
    }
    let correlation = cross / (norm_a * norm_b).sqrt();
    assert!(correlation.abs() < 0.3, "correlation {correlation}");
}

/// C1 and C2 across grid nodes: the slope just left and right of a node differs by the
/// curvature times the gap, nothing more.
#[test]
fn profile_generated_slope_is_continuous_across_grid_nodes() {
    for spectrum in [Spectrum::Fra1, Spectrum::GermanLow] {
        let mut p = profile(spectrum, 9);
        let s = p.sinusoids.clone();
        let frequency = |c: usize| s.step[c] * p.inv_dx;
        let amplitude = |c: usize| s.amplitude[c] * bspline::gain(s.step[c]);
        let max_slope: f64 = (0..s.count).map(|c| amplitude(c) * frequency(c)).sum();
        let max_curvature: f64 = (0..s.count)
            .map(|c| amplitude(c) * frequency(c).powi(2))
            .sum();
        let dx = p.grid_spacing();
        p.prepare(0.0, 200.0 * dx);
        let gap = 1e-7 * dx;
        let mut largest_jump: f64 = 0.0;
        for i in 1..200 {
            let node = i as f64 * dx;
            let (left, left_slope) = p.eta_and_slope(node - gap);
            let (right, right_slope) = p.eta_and_slope(node + gap);
            assert!((right - left).abs() <= 2.0 * gap * max_slope * 1.01 + 1e-17);
            let jump = (right_slope - left_slope).abs();
            largest_jump = largest_jump.max(jump);
            assert!(
                jump <= 2.0 * gap * max_curvature * 1.01 + 1e-12 * max_slope,
                "node {i}: slope {left_slope} → {right_slope}"
            );
        }
        // For scale: a kink of the same size as a linear interpolation's would be ~dx·η''.
        assert!(largest_jump < 1e-5 * dx * max_curvature, "{largest_jump}");
    }
}

/// 100 km forward in steps of 5 cm with the window of a two-wheel bogie: the cache stays the
/// same small size and keeps giving the same values as a cold evaluation.
#[test]
fn profile_generated_cache_is_bounded_over_100_km() {
    let mut p = profile(Spectrum::Fra4, 1);
    let cold = profile(Spectrum::Fra4, 1);
    let wheelbase = 1.25;
    let dx = p.grid_spacing();
    // The interval's samples, plus a block of margin either side and block rounding.
    let bound = ((wheelbase + 0.1) / dx) as usize + 4 + 4 * BLOCK;
    let mut largest = 0;
    let mut largest_capacity = 0;
    let steps = 2_000_000;
    for n in 0..=steps {
        let front = 10.0 + n as f64 * 0.05;
        p.prepare(front - wheelbase - 0.05, front + 0.05);
        largest = largest.max(p.cached_samples());
        largest_capacity = largest_capacity.max(
            p.cache.samples.capacity()
                + p.spare.samples.capacity()
                + 4 * (p.cache.cells.capacity() + p.spare.cells.capacity()),
        );
        if n % 200_000 == 0 {
            for x in [front, front - wheelbase] {
                assert!(p.covers(x, x));
                assert_eq!(p.eta(x).to_bits(), cold.eta(x).to_bits(), "x = {x}");
            }
        }
    }
    assert!(largest <= bound, "{largest} samples cached, bound {bound}");
    // Two caches (the live one and the spare), a sample and a polynomial (4) per sample, and
    // the vectors' doubling.
    assert!(
        largest_capacity <= 2 * 5 * 2 * bound,
        "capacity {largest_capacity}"
    );
    // The far end of the run is the same track as a fresh profile's.
    assert!(p.cache.first_sample as f64 * dx > 99_000.0);
}

#[test]
fn profile_generated_cache_is_capped_and_positions_are_checked() {
    let mut p = profile(Spectrum::Fra4, 2);
    let reach = MAX_CACHED_SAMPLES as f64 * p.grid_spacing();
    // Twice the cap: the start is cached, the end is still evaluated (without the cache).
    p.prepare(0.0, 2.0 * reach);
    assert_eq!(p.cached_samples(), MAX_CACHED_SAMPLES);
    assert!(p.covers(0.0, 0.5 * reach) && !p.covers(1.5 * reach, 1.5 * reach));
    let cold = profile(Spectrum::Fra4, 2);
    let x = 1.5 * reach;
    assert_eq!(p.eta(x).to_bits(), cold.eta(x).to_bits());
    // Positions that are not on the line.
    for x in [f64::NAN, f64::INFINITY, -f64::INFINITY, 2.0 * MAX_POSITION] {
        assert!(p.eta(x).is_nan());
        let (value, slope) = p.eta_and_slope(x);
        assert!(value.is_nan() && slope.is_nan());
        p.prepare(x, x);
    }
    assert!(!p.eta(-MAX_POSITION).is_nan());
}

#[test]
fn profile_generated_band_parameters_are_checked() {
    let band = |min, max| {
        SpectrumSettings {
            min_wavelength: min,
            max_wavelength: max,
            ..SpectrumSettings::new(Spectrum::GermanLow, 0)
        }
        .wavelength_band()
    };
    assert_eq!(band(0.0, 0.0), Ok((3.0, 150.0)));
    assert_eq!(band(1.0, 0.0), Ok((1.0, 150.0)));
    assert_eq!(band(0.0, 500.0), Ok((3.0, 500.0)));
    for (min, max) in [
        (-1.0, 0.0),
        (f64::NAN, 0.0),
        (0.0, f64::INFINITY),
        (0.001, 0.0),
        (0.0, 20_000.0),
        (200.0, 0.0),
        (5.0, 5.0),
    ] {
        let error = band(min, max).unwrap_err();
        assert!(
            matches!(error, ProfileError::Parameter { .. }),
            "{min}, {max}"
        );
        assert!(error.to_string().contains("Wavelength"), "{error}");
        assert!(GeneratedProfile::new(SpectrumSettings {
            min_wavelength: min,
            max_wavelength: max,
            ..SpectrumSettings::new(Spectrum::GermanLow, 0)
        })
        .is_err());
    }
    // A narrower band: fewer sinusoids, finer grid, a smaller variance.
    let narrow = GeneratedProfile::new(SpectrumSettings {
        min_wavelength: 0.5,
        max_wavelength: 50.0,
        ..SpectrumSettings::new(Spectrum::Fra4, 0)
    })
    .unwrap();
    assert_eq!(narrow.grid_spacing(), 0.5 / 16.0);
    assert!(narrow.variance() < profile(Spectrum::Fra4, 0).variance());
}
