//! What the monolithic model shows beyond its wheels and bodies: the monitored sleeper's
//! response and the wheel impact load detector's crib readings (docs/design/detector.md), each
//! through a probe made once and refitted when the window moves.

use super::{Monolithic, OdeSystem};
use crate::model::error::ModelError;
use crate::model::params::Detector;
use crate::model::track::{DetectorProbe, ShearMethod, SleeperProbe, SleeperResponse};

impl Monolithic {
    /// A probe for sleeper `sleeper` of the line (sleeper `i` at `x = i·l_s`; on a fixed rail
    /// only 1..N exist).
    pub fn sleeper_probe(&self, sleeper: i64) -> Result<SleeperProbe, ModelError> {
        self.system.window.check_sleeper(sleeper)?;
        Ok(self.system.window.probe(&self.system.track, sleeper))
    }

    /// Makes `probe` fit the window as it is now (after the window moved).
    pub fn refresh_probe(&self, probe: &mut SleeperProbe) {
        if probe.offset != self.system.window.offset() {
            *probe = self
                .system
                .window
                .probe(&self.system.track, probe.line_sleeper);
        }
    }

    /// A probe for `detector` on the line (validated; a crib the window does not hold reads
    /// 0), with the work space of its readings.
    pub fn detector_probe(&self, detector: &Detector) -> Result<DetectorProbe, ModelError> {
        detector.validate(self.system.track.params().sleeper_spacing)?;
        Ok(self.system.track.detector_probe(
            detector,
            self.system.window.offset(),
            self.trajectory.state().len(),
        ))
    }

    /// What each crib of the probed detector reads now (N, front of the line first): the
    /// equilibrium of the rail between its gauges (`ShearMethod::Equilibrium`,
    /// docs/design/detector.md), 0 for a crib the window does not hold. The probe follows the
    /// window by itself; nothing is allocated.
    pub fn detector_readings<'p>(&mut self, probe: &'p mut DetectorProbe) -> &'p [f64] {
        self.detector_readings_by(probe, ShearMethod::Equilibrium)
    }

    /// `detector_readings` by the method `method`. The equilibrium takes the rail's modal
    /// accelerations and the contact forces from one evaluation of the right-hand side at the
    /// current state (which changes nothing of the run).
    pub fn detector_readings_by<'p>(
        &mut self,
        probe: &'p mut DetectorProbe,
        method: ShearMethod,
    ) -> &'p [f64] {
        let offset = self.system.window.offset();
        if probe.offset != offset {
            self.system.track.fit_detector(probe, offset);
        }
        let track_start = self.system.track_start;
        let state = self.trajectory.state();
        match method {
            ShearMethod::Series => self
                .system
                .track
                .detector_series_readings(&state[track_start..], probe),
            ShearMethod::Equilibrium => {
                let mut rate = std::mem::take(&mut probe.rate);
                rate.resize(state.len(), 0.0);
                self.system
                    .derivative(self.trajectory.time(), state, &mut rate);
                let sys = &self.system;
                sys.track.detector_equilibrium_readings(
                    &rate[track_start..],
                    &sys.positions,
                    &sys.forces,
                    probe,
                );
                probe.rate = rate;
            }
        }
        probe.readings()
    }

    /// Pad and ballast forces and displacements at the probed sleeper (0 while the window does
    /// not hold it: the track there is at rest).
    pub fn sleeper_response(&self, probe: &SleeperProbe) -> SleeperResponse {
        let state = &self.trajectory.state()[self.system.track_start..];
        let track = &self.system.track;
        if probe.offset == self.system.window.offset() {
            track.sleeper_response(state, probe)
        } else {
            let fresh = self.system.window.probe(track, probe.line_sleeper);
            track.sleeper_response(state, &fresh)
        }
    }
}
