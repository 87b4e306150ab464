//! The rail-top profile's parameters (MODEL.md "Real track"): a measured file, a spectrum to
//! generate from by seed, its band and the factor on η, and their checks. The profile itself
//! (loading, generating, evaluating) is `rail_profile`'s.

use super::checks::{finite, reject, ParameterError};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Largest `track.profile.scale` accepted: 100 times a measured or FRA class 1 profile is
/// already centimetres of irregularity, beyond any track a train runs on.
pub const MAX_PROFILE_SCALE: f64 = 100.0;

/// Wavelength limits of a generated profile's band (m), besides 0 = the spectrum's own band
/// (the same limits `rail_profile::generated` applies).
pub const PROFILE_WAVELENGTH_LIMITS: (f64, f64) = (0.01, 1.0e4);

/// The spectra of MODEL.md "Real track", in the order of `track.profile.spectrum`'s
/// enumeration: none = 0, FRA classes 1 … 6 = 1 … 6, German low = 7, German high = 8.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum ProfileSpectrum {
    #[default]
    None,
    Fra1,
    Fra2,
    Fra3,
    Fra4,
    Fra5,
    Fra6,
    GermanLow,
    GermanHigh,
}

impl ProfileSpectrum {
    pub const ALL: [ProfileSpectrum; 9] = [
        ProfileSpectrum::None,
        ProfileSpectrum::Fra1,
        ProfileSpectrum::Fra2,
        ProfileSpectrum::Fra3,
        ProfileSpectrum::Fra4,
        ProfileSpectrum::Fra5,
        ProfileSpectrum::Fra6,
        ProfileSpectrum::GermanLow,
        ProfileSpectrum::GermanHigh,
    ];

    /// The enumeration's value (0 … 8).
    pub fn index(self) -> i64 {
        ProfileSpectrum::ALL
            .iter()
            .position(|&s| s == self)
            .map_or(0, |position| position as i64)
    }

    /// The spectrum of enumeration value `index`, `None` outside 0 … 8.
    pub fn from_index(index: i64) -> Option<Self> {
        usize::try_from(index)
            .ok()
            .and_then(|i| ProfileSpectrum::ALL.get(i).copied())
    }
}

/// The rail-top profile `η(x)` of the line (MODEL.md "Real track"): a measured file and a
/// generated profile add, and `scale` multiplies their sum. The default is the perfect rail.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct TrackProfile {
    /// A measured profile (CSV: `x`, `eta`), a path the caller has already resolved (an FMU
    /// resolves a relative one in its resources folder); `None`: no measured part.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<PathBuf>,
    /// The spectrum a profile is generated from; `none`: no generated part.
    #[serde(default)]
    pub spectrum: ProfileSpectrum,
    /// The seed of the generated profile: η depends on `x` and the seed alone.
    #[serde(default)]
    pub seed: u64,
    /// Shortest and longest generated wavelength (m); 0 takes the spectrum's band of MODEL.md.
    #[serde(default)]
    pub min_wavelength: f64,
    #[serde(default)]
    pub max_wavelength: f64,
    /// Multiplies η, the measured and the generated part alike (MODEL.md "multiplies η").
    #[serde(default = "unit_scale")]
    pub scale: f64,
}

fn unit_scale() -> f64 {
    1.0
}

impl Default for TrackProfile {
    fn default() -> Self {
        TrackProfile {
            file: None,
            spectrum: ProfileSpectrum::None,
            seed: 0,
            min_wavelength: 0.0,
            max_wavelength: 0.0,
            scale: 1.0,
        }
    }
}

impl TrackProfile {
    /// No measured and no generated part, or a scale of 0: η = 0 everywhere.
    pub fn is_flat(&self) -> bool {
        self.scale == 0.0 || (self.file.is_none() && self.spectrum == ProfileSpectrum::None)
    }

    /// The default (the perfect rail, left out of a JSON form).
    pub fn is_default(&self) -> bool {
        *self == TrackProfile::default()
    }

    /// Checks the values on their own, naming `track.profile.*`. The file's content and the
    /// band's order after the spectrum's defaults are checked when the profile is made.
    pub fn validate(&self) -> Result<(), ParameterError> {
        finite("track.profile.scale", self.scale)?;
        if !(0.0..=MAX_PROFILE_SCALE).contains(&self.scale) {
            return Err(reject(
                "track.profile.scale",
                format!(
                    "must be between 0 (no profile) and {MAX_PROFILE_SCALE}, got {}",
                    self.scale
                ),
            ));
        }
        let (shortest, longest) = PROFILE_WAVELENGTH_LIMITS;
        for (name, value) in [
            ("track.profile.minWavelength", self.min_wavelength),
            ("track.profile.maxWavelength", self.max_wavelength),
        ] {
            finite(name, value)?;
            if value != 0.0 && !(shortest..=longest).contains(&value) {
                return Err(reject(
                    name,
                    format!(
                        "must be 0 (the spectrum's band) or between {shortest} m and {longest} \
                         m, got {value} m"
                    ),
                ));
            }
        }
        if self.min_wavelength != 0.0
            && self.max_wavelength != 0.0
            && self.min_wavelength >= self.max_wavelength
        {
            return Err(reject(
                "track.profile.minWavelength",
                format!(
                    "{} m is not shorter than track.profile.maxWavelength = {} m",
                    self.min_wavelength, self.max_wavelength
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spectrum_indices_follow_the_enumeration() {
        for (i, spectrum) in ProfileSpectrum::ALL.iter().enumerate() {
            assert_eq!(spectrum.index(), i as i64);
            assert_eq!(ProfileSpectrum::from_index(i as i64), Some(*spectrum));
        }
        assert_eq!(ProfileSpectrum::from_index(9), None);
        assert_eq!(ProfileSpectrum::from_index(-1), None);
        let json = serde_json::to_string(&ProfileSpectrum::GermanHigh).unwrap();
        assert_eq!(json, "\"germanHigh\"");
    }

    #[test]
    fn bad_profile_values_name_the_parameter() {
        let bad = [
            (
                TrackProfile {
                    scale: -1.0,
                    ..Default::default()
                },
                "track.profile.scale",
            ),
            (
                TrackProfile {
                    scale: f64::NAN,
                    ..Default::default()
                },
                "track.profile.scale",
            ),
            (
                TrackProfile {
                    min_wavelength: 0.001,
                    ..Default::default()
                },
                "track.profile.minWavelength",
            ),
            (
                TrackProfile {
                    max_wavelength: f64::INFINITY,
                    ..Default::default()
                },
                "track.profile.maxWavelength",
            ),
            (
                TrackProfile {
                    min_wavelength: 20.0,
                    max_wavelength: 10.0,
                    ..Default::default()
                },
                "track.profile.minWavelength",
            ),
        ];
        for (profile, name) in bad {
            assert_eq!(
                profile.validate().unwrap_err().parameter,
                name,
                "{profile:?}"
            );
        }
        assert!(TrackProfile::default().validate().is_ok());
        assert!(TrackProfile::default().is_flat());
        let fra = TrackProfile {
            spectrum: ProfileSpectrum::Fra4,
            ..Default::default()
        };
        assert!(!fra.is_flat() && fra.validate().is_ok());
    }
}
