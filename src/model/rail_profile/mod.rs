//! The rail-top profile `η(x)` of MODEL.md "Real track" (m, positive down: a dip), which enters
//! the contact as `P_j = C_H max(0, w_wj − w_r(x_j) − η(x_j) − r_j(s_j))^{3/2}`:
//! a measured profile (`measured`: points from a file, piecewise linear, zero outside), a
//! profile generated from a spectrum by seed (`generated`, over `spectrum`), or both added,
//! times `scale`.
//!
//! Made for an integrator: `prepare(x_min, x_max)` (`&mut`, between steps) readies what the
//! wheels will need over the next step, and `eta` / `eta_and_slope` (`&self`, inside the
//! right-hand side) cost a few tens of instructions. The value at `x` depends on `x` and the
//! parameters alone, never on what was prepared or evaluated before. Method, cost and error:
//! docs/design/rail-profile.md.

pub mod bspline;
pub mod error;
pub mod generated;
pub mod measured;
pub mod spectrum;
pub mod splitmix;

pub use error::{FileProblem, ProfileError, ProfileFileError};
pub use generated::{GeneratedProfile, SpectrumSettings};
pub use measured::MeasuredProfile;
pub use spectrum::Spectrum;

use std::fmt;
use std::path::Path;

/// A rail-top profile: measured, generated, both or neither, and the factor on their sum.
#[derive(Debug, Clone, PartialEq)]
pub struct RailProfile {
    measured: Option<MeasuredProfile>,
    generated: Option<GeneratedProfile>,
    /// Multiplies η, the measured and the generated part alike (MODEL.md's
    /// `track.profile.scale`, "multiplies η"): one factor sweeps the severity of any profile.
    scale: f64,
    /// The first interval prepared partly outside a measured profile's range was reported.
    outside_reported: bool,
}

/// Something the caller should log once (η stays well defined).
#[derive(Debug, Clone, PartialEq)]
pub enum ProfileNotice {
    /// The wheels reach beyond a measured profile's points: η is zero there.
    OutsideMeasuredRange {
        source: std::path::PathBuf,
        range: (f64, f64),
        end_values: (f64, f64),
    },
}

impl fmt::Display for ProfileNotice {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProfileNotice::OutsideMeasuredRange {
                source,
                range,
                end_values,
            } => {
                write!(
                    f,
                    "rail profile file {} covers x = {} … {} m; η is zero outside that range",
                    source.display(),
                    range.0,
                    range.1
                )?;
                if end_values.0 != 0.0 || end_values.1 != 0.0 {
                    write!(
                        f,
                        " (η steps there from its end values {} m and {} m)",
                        end_values.0, end_values.1
                    )?;
                }
                Ok(())
            }
        }
    }
}

impl Default for RailProfile {
    /// The perfect rail: η = 0.
    fn default() -> Self {
        RailProfile {
            measured: None,
            generated: None,
            scale: 1.0,
            outside_reported: false,
        }
    }
}

impl RailProfile {
    /// `scale` must be finite and ≥ 0 (a negative factor would turn dips into bumps, most
    /// likely a typing error; 0 switches the profile off).
    pub fn new(
        measured: Option<MeasuredProfile>,
        generated: Option<GeneratedProfile>,
        scale: f64,
    ) -> Result<Self, ProfileError> {
        if !(scale.is_finite() && scale >= 0.0) {
            return Err(ProfileError::parameter(
                "scale",
                scale,
                "must be finite and at least 0",
            ));
        }
        Ok(RailProfile {
            measured,
            generated,
            scale,
            outside_reported: false,
        })
    }

    /// Loads the file (a path the caller resolved) and makes the spectrum's profile.
    pub fn from_settings(
        file: Option<&Path>,
        spectrum: Option<SpectrumSettings>,
        scale: f64,
    ) -> Result<Self, ProfileError> {
        let measured = file.map(MeasuredProfile::load).transpose()?;
        let generated = spectrum.map(GeneratedProfile::new).transpose()?;
        RailProfile::new(measured, generated, scale)
    }

    /// η is zero everywhere: the caller may skip the profile altogether.
    pub fn is_flat(&self) -> bool {
        self.scale == 0.0 || (self.measured.is_none() && self.generated.is_none())
    }

    pub fn scale(&self) -> f64 {
        self.scale
    }

    pub fn measured(&self) -> Option<&MeasuredProfile> {
        self.measured.as_ref()
    }

    pub fn generated(&self) -> Option<&GeneratedProfile> {
        self.generated.as_ref()
    }

    /// Readies evaluation over `[x_min, x_max]` (between steps: the interval every wheel will
    /// cover in the next step). Returns a notice, once per profile, when the interval reaches
    /// outside a measured profile's points.
    pub fn prepare(&mut self, x_min: f64, x_max: f64) -> Option<ProfileNotice> {
        if let Some(generated) = &mut self.generated {
            generated.prepare(x_min, x_max);
        }
        let measured = self.measured.as_mut()?;
        measured.prepare(x_min, x_max);
        let (first, last) = measured.range();
        if self.outside_reported || (x_min >= first && x_max <= last) {
            return None;
        }
        self.outside_reported = true;
        Some(ProfileNotice::OutsideMeasuredRange {
            source: measured.source().to_path_buf(),
            range: (first, last),
            end_values: measured.end_values(),
        })
    }

    /// `η(x)` (m, positive down).
    #[inline]
    pub fn eta(&self, x: f64) -> f64 {
        let mut eta = 0.0;
        if let Some(measured) = &self.measured {
            eta += measured.eta(x);
        }
        if let Some(generated) = &self.generated {
            eta += generated.eta(x);
        }
        self.scale * eta
    }

    /// `η(x)` (m) and `dη/dx` (the contact's rate term `v dη/dx`).
    #[inline]
    pub fn eta_and_slope(&self, x: f64) -> (f64, f64) {
        let (mut eta, mut slope) = (0.0, 0.0);
        if let Some(measured) = &self.measured {
            let (value, gradient) = measured.eta_and_slope(x);
            eta += value;
            slope += gradient;
        }
        if let Some(generated) = &self.generated {
            let (value, gradient) = generated.eta_and_slope(x);
            eta += value;
            slope += gradient;
        }
        (self.scale * eta, self.scale * slope)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn dip() -> MeasuredProfile {
        MeasuredProfile::parse(
            "x,eta\n20,0\n20.3,0.0005\n20.6,0\n",
            &PathBuf::from("dip.csv"),
        )
        .unwrap()
    }

    #[test]
    fn profile_file_and_spectrum_add_and_scale_multiplies_both() {
        let spectrum = SpectrumSettings::new(Spectrum::Fra5, 3);
        let generated = GeneratedProfile::new(spectrum).unwrap();
        let mut both = RailProfile::new(Some(dip()), Some(generated.clone()), 2.0).unwrap();
        both.prepare(19.0, 21.0);
        for x in [19.5, 20.1, 20.3, 20.45, 21.5] {
            let expected = 2.0 * (dip().eta(x) + generated.eta(x));
            assert!((both.eta(x) - expected).abs() <= 1e-15, "x = {x}");
            let (eta, slope) = both.eta_and_slope(x);
            assert_eq!(eta, both.eta(x));
            let expected_slope = 2.0 * (dip().eta_and_slope(x).1 + generated.eta_and_slope(x).1);
            assert!((slope - expected_slope).abs() <= 1e-12);
        }
        assert!((both.eta(20.3) - 2.0 * (0.5e-3 + generated.eta(20.3))).abs() < 1e-15);
        let flat = RailProfile::default();
        assert!(flat.is_flat() && !both.is_flat());
        assert_eq!(flat.eta_and_slope(20.3), (0.0, 0.0));
        assert!(RailProfile::new(Some(dip()), None, 0.0).unwrap().is_flat());
    }

    #[test]
    fn profile_outside_the_measured_range_is_reported_once() {
        let mut profile = RailProfile::new(Some(dip()), None, 1.0).unwrap();
        assert_eq!(profile.prepare(20.1, 20.5), None);
        let notice = profile.prepare(19.0, 20.2).expect("a notice");
        let message = notice.to_string();
        assert!(
            message.contains("dip.csv") && message.contains("20 … 20.6 m"),
            "{message}"
        );
        assert!(!message.contains("steps"), "{message}");
        assert_eq!(profile.prepare(25.0, 26.0), None);
        assert_eq!(profile.eta(25.5), 0.0);

        let step =
            MeasuredProfile::parse("x,eta\n0,0.001\n1,0\n", &PathBuf::from("s.csv")).unwrap();
        let mut stepped = RailProfile::new(Some(step), None, 1.0).unwrap();
        let message = stepped.prepare(-1.0, 0.5).unwrap().to_string();
        assert!(message.contains("steps"), "{message}");
    }

    #[test]
    fn profile_settings_are_checked() {
        for scale in [-1.0, f64::NAN, f64::INFINITY] {
            let error = RailProfile::new(None, None, scale).unwrap_err();
            assert!(error.to_string().contains("scale"), "{error}");
        }
        let missing =
            RailProfile::from_settings(Some(Path::new("/no/such/profile.csv")), None, 1.0);
        assert!(matches!(missing, Err(ProfileError::File(_))));
        let bad_band = SpectrumSettings {
            min_wavelength: -2.0,
            ..SpectrumSettings::new(Spectrum::Fra1, 0)
        };
        assert!(matches!(
            RailProfile::from_settings(None, Some(bad_band), 1.0),
            Err(ProfileError::Parameter {
                name: "minWavelength",
                ..
            })
        ));
        let good =
            RailProfile::from_settings(None, Some(SpectrumSettings::new(Spectrum::Fra1, 0)), 1.0);
        assert!(good.unwrap().generated().is_some());
    }
}
