//! The one-sided spectral densities of vertical track irregularity of MODEL.md "Real track":
//! `S(Ω)` in m²/(rad/m) of the spatial angular frequency `Ω = 2π/λ` (rad/m), with the band each
//! is defined over and its exact integral (the variance `σ² = ∫ S dΩ` of a band).

use std::f64::consts::PI;

/// `k` of the FRA spectra.
const FRA_K: f64 = 0.25;
/// `Ω_c` of the FRA spectra (rad/m).
const FRA_OMEGA_C: f64 = 0.8245;
/// `A_v` of FRA classes 1 … 6 (MODEL.md gives cm²·rad/m; here m²·rad/m).
const FRA_A_V: [f64; 6] = [
    1.2107e-4, 1.0181e-4, 0.6816e-4, 0.5376e-4, 0.2095e-4, 0.0339e-4,
];
/// Wavelength band of the FRA spectra (m): 5 ft to 1000 ft.
const FRA_BAND: (f64, f64) = (1.524, 304.8);
/// `Ω_c`, `Ω_r` of the German spectra (rad/m).
const GERMAN_OMEGA_C: f64 = 0.8246;
const GERMAN_OMEGA_R: f64 = 0.0206;
/// `A_v` of the German spectra (m·rad): low and high disturbance.
const GERMAN_A_V_LOW: f64 = 4.032e-7;
const GERMAN_A_V_HIGH: f64 = 1.080e-6;
/// Wavelength band of the German spectra (m).
const GERMAN_BAND: (f64, f64) = (3.0, 150.0);

/// A spectrum of MODEL.md. The index (`index`, `from_index`) is the order of MODEL.md's list:
/// 0 = none, FRA classes 1 … 6 = 1 … 6, German low = 7, German high = 8.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spectrum {
    Fra1,
    Fra2,
    Fra3,
    Fra4,
    Fra5,
    Fra6,
    GermanLow,
    GermanHigh,
}

/// The two families: their formulas differ, each spectrum is a family and an `A_v`.
enum Family {
    Fra { a_v: f64 },
    German { a_v: f64 },
}

impl Spectrum {
    pub const ALL: [Spectrum; 8] = [
        Spectrum::Fra1,
        Spectrum::Fra2,
        Spectrum::Fra3,
        Spectrum::Fra4,
        Spectrum::Fra5,
        Spectrum::Fra6,
        Spectrum::GermanLow,
        Spectrum::GermanHigh,
    ];

    /// `Ok(None)` for 0 (no generated profile), `Err(index)` outside 0 … 8.
    pub fn from_index(index: i64) -> Result<Option<Spectrum>, i64> {
        match index {
            0 => Ok(None),
            1..=8 => Ok(Some(Spectrum::ALL[(index - 1) as usize])),
            _ => Err(index),
        }
    }

    pub fn index(self) -> i64 {
        Spectrum::ALL
            .iter()
            .position(|&s| s == self)
            .map_or(0, |position| position as i64 + 1)
    }

    pub fn name(self) -> &'static str {
        match self {
            Spectrum::Fra1 => "fra1",
            Spectrum::Fra2 => "fra2",
            Spectrum::Fra3 => "fra3",
            Spectrum::Fra4 => "fra4",
            Spectrum::Fra5 => "fra5",
            Spectrum::Fra6 => "fra6",
            Spectrum::GermanLow => "germanLow",
            Spectrum::GermanHigh => "germanHigh",
        }
    }

    fn family(self) -> Family {
        match self {
            Spectrum::Fra1 => Family::Fra { a_v: FRA_A_V[0] },
            Spectrum::Fra2 => Family::Fra { a_v: FRA_A_V[1] },
            Spectrum::Fra3 => Family::Fra { a_v: FRA_A_V[2] },
            Spectrum::Fra4 => Family::Fra { a_v: FRA_A_V[3] },
            Spectrum::Fra5 => Family::Fra { a_v: FRA_A_V[4] },
            Spectrum::Fra6 => Family::Fra { a_v: FRA_A_V[5] },
            Spectrum::GermanLow => Family::German {
                a_v: GERMAN_A_V_LOW,
            },
            Spectrum::GermanHigh => Family::German {
                a_v: GERMAN_A_V_HIGH,
            },
        }
    }

    /// The wavelength band MODEL.md defines the spectrum over (shortest, longest), m.
    pub fn wavelength_band(self) -> (f64, f64) {
        match self.family() {
            Family::Fra { .. } => FRA_BAND,
            Family::German { .. } => GERMAN_BAND,
        }
    }

    /// `S(Ω)`, m²/(rad/m):
    /// FRA `k A_v Ω_c² / (Ω² (Ω² + Ω_c²))`, German `A_v Ω_c² / ((Ω² + Ω_r²)(Ω² + Ω_c²))`.
    pub fn density(self, omega: f64) -> f64 {
        let omega2 = omega * omega;
        match self.family() {
            Family::Fra { a_v } => {
                let c2 = FRA_OMEGA_C * FRA_OMEGA_C;
                FRA_K * a_v * c2 / (omega2 * (omega2 + c2))
            }
            Family::German { a_v } => {
                let c2 = GERMAN_OMEGA_C * GERMAN_OMEGA_C;
                let r2 = GERMAN_OMEGA_R * GERMAN_OMEGA_R;
                a_v * c2 / ((omega2 + r2) * (omega2 + c2))
            }
        }
    }

    /// `∫_a^b S dΩ` for `0 < a ≤ b` (rad/m), in closed form by partial fractions:
    /// FRA `k A_v [1/Ω² − 1/(Ω² + Ω_c²)]`, German
    /// `A_v Ω_c²/(Ω_c² − Ω_r²) [1/(Ω² + Ω_r²) − 1/(Ω² + Ω_c²)]`. The differences of `1/Ω`
    /// and of `atan` are written so that a narrow band loses no digits.
    pub fn integral(self, a: f64, b: f64) -> f64 {
        match self.family() {
            Family::Fra { a_v } => {
                FRA_K * a_v * ((b - a) / (a * b) - atan_difference(a, b, FRA_OMEGA_C) / FRA_OMEGA_C)
            }
            Family::German { a_v } => {
                let c = GERMAN_OMEGA_C;
                let r = GERMAN_OMEGA_R;
                a_v * c * c / (c * c - r * r)
                    * (atan_difference(a, b, r) / r - atan_difference(a, b, c) / c)
            }
        }
    }
}

/// `atan(b/c) − atan(a/c)` as `atan((b − a) c / (c² + a b))` (exact for `a, b ≥ 0`).
fn atan_difference(a: f64, b: f64, c: f64) -> f64 {
    ((b - a) * c / (c * c + a * b)).atan()
}

/// `Ω = 2π/λ`.
pub fn angular_frequency(wavelength: f64) -> f64 {
    2.0 * PI / wavelength
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Composite Simpson on a log grid, independent of the closed forms.
    fn simpson(spectrum: Spectrum, a: f64, b: f64) -> f64 {
        let n = 20_000;
        let (la, lb) = (a.ln(), b.ln());
        let h = (lb - la) / n as f64;
        // ∫ S dΩ = ∫ S(e^u) e^u du.
        let f = |u: f64| spectrum.density(u.exp()) * u.exp();
        let mut sum = f(la) + f(lb);
        for i in 1..n {
            let weight = if i % 2 == 1 { 4.0 } else { 2.0 };
            sum += weight * f(la + i as f64 * h);
        }
        sum * h / 3.0
    }

    #[test]
    fn profile_spectrum_integrals_match_quadrature() {
        for spectrum in Spectrum::ALL {
            let (short, long) = spectrum.wavelength_band();
            let (a, b) = (angular_frequency(long), angular_frequency(short));
            let exact = spectrum.integral(a, b);
            let numeric = simpson(spectrum, a, b);
            assert!(
                ((exact - numeric) / numeric).abs() < 1e-9,
                "{}: {exact} vs {numeric}",
                spectrum.name()
            );
            // A narrow band: the closed form against the midpoint rule.
            let (c, d) = (1.0, 1.0 + 1e-7);
            let midpoint = spectrum.density(0.5 * (c + d)) * (d - c);
            let narrow = spectrum.integral(c, d);
            assert!(((narrow - midpoint) / midpoint).abs() < 1e-9);
        }
    }

    /// σ of FRA class 4 over its band, by hand: k A_v [(1/Ω₁ − 1/Ω₂) − (atan(Ω₂/Ω_c) −
    /// atan(Ω₁/Ω_c))/Ω_c] with Ω₁ = 2π/304.8, Ω₂ = 2π/1.524: 1.344e-5 · 46.67 = 6.27e-4 m².
    #[test]
    fn profile_fra4_variance_by_hand() {
        let (a, b) = (angular_frequency(304.8), angular_frequency(1.524));
        let variance = Spectrum::Fra4.integral(a, b);
        let by_hand = 0.25
            * 0.5376e-4
            * ((1.0 / a - 1.0 / b) - ((b / 0.8245).atan() - (a / 0.8245).atan()) / 0.8245);
        assert!((variance / by_hand - 1.0).abs() < 1e-12);
        assert!(
            (variance.sqrt() - 0.02504).abs() < 1e-4,
            "σ = {}",
            variance.sqrt()
        );
    }

    #[test]
    fn profile_spectrum_indices_follow_model_md() {
        assert_eq!(Spectrum::from_index(0), Ok(None));
        assert_eq!(Spectrum::from_index(1), Ok(Some(Spectrum::Fra1)));
        assert_eq!(Spectrum::from_index(6), Ok(Some(Spectrum::Fra6)));
        assert_eq!(Spectrum::from_index(7), Ok(Some(Spectrum::GermanLow)));
        assert_eq!(Spectrum::from_index(8), Ok(Some(Spectrum::GermanHigh)));
        assert_eq!(Spectrum::from_index(9), Err(9));
        assert_eq!(Spectrum::from_index(-1), Err(-1));
        for (i, spectrum) in Spectrum::ALL.iter().enumerate() {
            assert_eq!(spectrum.index(), i as i64 + 1);
        }
        // Rougher class, smaller number: FRA class 6 is the best track.
        let omega = 0.5;
        for pair in Spectrum::ALL[..6].windows(2) {
            assert!(pair[0].density(omega) > pair[1].density(omega));
        }
        assert!(Spectrum::GermanHigh.density(omega) > Spectrum::GermanLow.density(omega));
    }
}
