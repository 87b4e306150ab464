//! The rail-top profile `η(x)` as the runners use it (MODEL.md "Real track"): made from
//! `track.profile`, read on the line coordinate `x` (never the window's, so η stays where it is
//! on the line when the window shifts), and prepared between steps for the interval the wheels
//! will cover in the next one, so that the right-hand side only reads it (no allocation).

use super::error::ModelError;
use super::params::{ParameterError, TrackProfile};
use super::rail_profile::{ProfileError, ProfileNotice, RailProfile, Spectrum, SpectrumSettings};

/// The rail-top profile of a runner: `None` for the perfect rail, which then reads exactly 0
/// (so a run without a profile keeps its bits: `w − r − 0.0` is `w − r`).
#[derive(Debug, Clone, Default)]
pub(crate) struct RailTop {
    profile: Option<RailProfile>,
    /// What the profile asked to be told once (a measured file not covering the wheels).
    notice: Option<ProfileNotice>,
}

impl RailTop {
    /// Loads the measured file and makes the generated profile of `params` (validated), naming
    /// `track.profile.*` in an error (a file's error names the file, the line and the reason).
    pub(crate) fn new(params: &TrackProfile) -> Result<Self, ModelError> {
        params.validate()?;
        if params.is_flat() {
            return Ok(RailTop::default());
        }
        let spectrum = match Spectrum::from_index(params.spectrum.index()) {
            Ok(spectrum) => spectrum,
            Err(index) => {
                return Err(ModelError::Parameter(ParameterError {
                    parameter: "track.profile.spectrum".into(),
                    message: format!("{index} is not a spectrum (0 … 8)"),
                }))
            }
        };
        let settings = spectrum.map(|spectrum| SpectrumSettings {
            spectrum,
            seed: params.seed,
            min_wavelength: params.min_wavelength,
            max_wavelength: params.max_wavelength,
        });
        let profile = RailProfile::from_settings(params.file.as_deref(), settings, params.scale)
            .map_err(|error| {
                let parameter = match &error {
                    ProfileError::File(_) => "track.profile.file".to_owned(),
                    ProfileError::Parameter { name, .. } => format!("track.profile.{name}"),
                };
                ModelError::Parameter(ParameterError {
                    parameter,
                    message: error.to_string(),
                })
            })?;
        Ok(RailTop {
            profile: Some(profile),
            notice: None,
        })
    }

    /// η = 0 everywhere.
    pub(crate) fn is_flat(&self) -> bool {
        self.profile.as_ref().is_none_or(RailProfile::is_flat)
    }

    /// `η(x)` (m, positive down) at the line position `x`.
    #[inline(always)]
    pub(crate) fn eta(&self, x: f64) -> f64 {
        match &self.profile {
            Some(profile) => profile.eta(x),
            None => 0.0,
        }
    }

    /// `dη/dx` at the line position `x` (the rate `v dη/dx` of the gap).
    pub(crate) fn slope(&self, x: f64) -> f64 {
        match &self.profile {
            Some(profile) => profile.eta_and_slope(x).1,
            None => 0.0,
        }
    }

    /// Readies the profile for line positions between `x_min` and `x_max` (either order).
    pub(crate) fn prepare(&mut self, x_min: f64, x_max: f64) {
        let Some(profile) = &mut self.profile else {
            return;
        };
        if !(x_min.is_finite() && x_max.is_finite()) {
            return;
        }
        if let Some(notice) = profile.prepare(x_min.min(x_max), x_min.max(x_max)) {
            self.notice = Some(notice);
        }
    }

    /// The notice the profile gave since the last call, once (for the caller's log).
    pub(crate) fn take_notice(&mut self) -> Option<ProfileNotice> {
        self.notice.take()
    }
}
