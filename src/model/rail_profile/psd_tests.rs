//! The spectrum of a generated profile, measured as a user would: η sampled along the track,
//! Welch's estimate of its one-sided PSD (Hann window, 50 % overlap), compared with MODEL.md's
//! formula in octave bands, and the variance of the samples against `∫ S dΩ`.

use super::*;
use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

fn profile(spectrum: Spectrum, seed: u64) -> GeneratedProfile {
    GeneratedProfile::new(SpectrumSettings::new(spectrum, seed)).unwrap()
}

/// Welch segments (7 of them at 50 % overlap over 4 segment lengths).
const SEGMENTS: usize = 7;

/// `(ΔΩ, S(Ω_k) for k = 0 … N/2)`: one-sided PSD in m²/(rad/m) of samples `h` apart, from
/// segments of `n` samples, each with its mean removed and a periodic Hann window.
fn welch(samples: &[f64], h: f64, n: usize) -> (f64, Vec<f64>) {
    let window: Vec<f64> = (0..n)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / n as f64).cos())
        .collect();
    let window_power: f64 = window.iter().map(|w| w * w).sum();
    let fft = FftPlanner::new().plan_fft_forward(n);
    let mut psd = vec![0.0; n / 2 + 1];
    let mut count = 0;
    let mut start = 0;
    while start + n <= samples.len() {
        let segment = &samples[start..start + n];
        let mean = segment.iter().sum::<f64>() / n as f64;
        let mut buffer: Vec<Complex<f64>> = segment
            .iter()
            .zip(&window)
            .map(|(v, w)| Complex::new((v - mean) * w, 0.0))
            .collect();
        fft.process(&mut buffer);
        for (k, value) in psd.iter_mut().enumerate() {
            // One-sided: the negative frequencies folded in, but at 0 and at Nyquist.
            let fold = if k == 0 || k == n / 2 { 1.0 } else { 2.0 };
            *value += fold * buffer[k].norm_sqr();
        }
        count += 1;
        start += n / 2;
    }
    assert_eq!(count, SEGMENTS);
    // Per cycle/m: |X|² h / Σw²; per rad/m: divided by 2π.
    let scale = h / (window_power * 2.0 * PI * count as f64);
    for value in &mut psd {
        *value *= scale;
    }
    (2.0 * PI / (n as f64 * h), psd)
}

/// η every `h` over `count` samples from x = 0, read as a runner would: the cache prepared a
/// kilometre at a time.
fn sample(p: &mut GeneratedProfile, h: f64, count: usize) -> Vec<f64> {
    let chunk = (1000.0 / h) as usize;
    let mut samples = Vec::with_capacity(count);
    for start in (0..count).step_by(chunk) {
        let end = (start + chunk).min(count);
        p.prepare(start as f64 * h, end as f64 * h);
        samples.extend((start..end).map(|i| p.eta(i as f64 * h)));
    }
    samples
}

#[test]
fn profile_generated_psd_matches_the_spectrum_in_octave_bands() {
    let mut report = String::new();
    for spectrum in Spectrum::ALL {
        let mut p = profile(spectrum, 2024 + spectrum.index() as u64);
        let (omega_min, omega_max) = p.band();
        let (short, long) = spectrum.wavelength_band();
        // Nyquist at four times the band's top; 32 longest waves per segment, so the lowest
        // octave spans 32 bins of the estimate and the Hann window's leakage at the band edge
        // is a small part of it.
        let h = short / 8.0;
        let n = ((32.0 * long / h) as usize).next_power_of_two();
        let total = n / 2 * (SEGMENTS + 1);
        let length = total as f64 * h;
        assert!(length >= 5000.0, "{length} m");
        let samples = sample(&mut p, h, total);
        let (d_omega, psd) = welch(&samples, h, n);

        let mut bands: Vec<(f64, f64)> = (0..)
            .map(|j| (omega_min * 2f64.powi(j), omega_min * 2f64.powi(j + 1)))
            .take_while(|&(_, high)| high <= omega_max)
            .collect();
        bands.push((0.5 * omega_max, omega_max));
        for (low, high) in bands {
            let measured: f64 = psd
                .iter()
                .enumerate()
                .filter(|(k, _)| (low..high).contains(&(*k as f64 * d_omega)))
                .map(|(_, s)| s * d_omega)
                .sum();
            let expected = spectrum.integral(low, high);
            let ratio = measured / expected;
            report += &format!(
                "{} {:.4}–{:.4} rad/m: {ratio:.4}\n",
                spectrum.name(),
                low,
                high
            );
            assert!(
                (ratio - 1.0).abs() <= 0.15,
                "{}: band {low:.4}–{high:.4} rad/m holds {ratio:.3} of ∫S",
                spectrum.name()
            );
        }

        let mean = samples.iter().sum::<f64>() / total as f64;
        let variance = samples.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / total as f64;
        let ratio = variance / p.variance();
        report += &format!(
            "{} over {:.1} km: variance {ratio:.4} of ∫S (σ = {:.3} mm)\n",
            spectrum.name(),
            length / 1000.0,
            p.variance().sqrt() * 1e3
        );
        // The sample variance of one realisation over ~130 longest waves: the slowest
        // sinusoids beat against each other over the run (1/(ΔΩ L) of a few per cent).
        assert!(
            (ratio - 1.0).abs() <= 0.05,
            "{}: variance {ratio}",
            spectrum.name()
        );
    }
    println!("{report}");
}
