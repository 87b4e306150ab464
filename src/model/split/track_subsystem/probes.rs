//! What the track subsystem shows beyond its ports: the monitored sleeper's response and the
//! wheel impact load detector's crib readings (docs/design/detector.md), each through a probe
//! made once and refitted when the window moves.

use super::TrackSubsystem;
use crate::model::error::ModelError;
use crate::model::params::Detector;
use crate::model::track::{DetectorProbe, ShearMethod, SleeperProbe, SleeperResponse};

impl TrackSubsystem {
    /// A probe for sleeper `sleeper` of the line (on a fixed rail only 1..N exist).
    pub fn sleeper_probe(&self, sleeper: i64) -> Result<SleeperProbe, ModelError> {
        let eq = &self.equations;
        eq.window.check_sleeper(sleeper)?;
        Ok(eq.window.probe(&eq.track, sleeper))
    }

    /// Makes `probe` fit the window as it is now (after the window moved).
    pub fn refresh_probe(&self, probe: &mut SleeperProbe) {
        let eq = &self.equations;
        if probe.offset != eq.window.offset() {
            *probe = eq.window.probe(&eq.track, probe.line_sleeper);
        }
    }

    /// A probe for `detector` on the line (validated; a crib the window does not hold reads
    /// 0), with the work space of its readings.
    pub fn detector_probe(&self, detector: &Detector) -> Result<DetectorProbe, ModelError> {
        let eq = &self.equations;
        detector.validate(eq.track.params().sleeper_spacing)?;
        Ok(eq
            .track
            .detector_probe(detector, eq.window.offset(), self.trajectory.state().len()))
    }

    /// What each crib of the probed detector reads now under the inputs of the current
    /// instant (N): the equilibrium of the rail between its gauges (docs/design/detector.md),
    /// 0 for a crib the window does not hold. Nothing is allocated.
    pub fn detector_readings<'p>(&mut self, probe: &'p mut DetectorProbe) -> &'p [f64] {
        self.detector_readings_by(probe, ShearMethod::Equilibrium)
    }

    /// `detector_readings` by the method `method`; the equilibrium takes the contact forces
    /// and the rail's modal accelerations from one evaluation of the right-hand side at the
    /// current state and inputs (which changes nothing of the run).
    pub fn detector_readings_by<'p>(
        &mut self,
        probe: &'p mut DetectorProbe,
        method: ShearMethod,
    ) -> &'p [f64] {
        let eq = &mut self.equations;
        let offset = eq.window.offset();
        if probe.offset != offset {
            eq.track.fit_detector(probe, offset);
        }
        let state = self.trajectory.state();
        match method {
            ShearMethod::Series => eq.track.detector_series_readings(state, probe),
            ShearMethod::Equilibrium => {
                for j in 0..eq.local.len() {
                    eq.local[j] = eq.window.local(self.positions_now[j]);
                    eq.absolute_tread[j] = self.tread_now[j] + eq.tread_offset[j];
                }
                let mut rate = std::mem::take(&mut probe.rate);
                rate.resize(state.len(), 0.0);
                eq.contacts.track_derivative(
                    &mut eq.track,
                    state,
                    &eq.local,
                    &eq.absolute_tread,
                    &mut eq.forces,
                    &mut rate,
                );
                eq.track
                    .detector_equilibrium_readings(&rate, &eq.local, &eq.forces, probe);
                probe.rate = rate;
            }
        }
        probe.readings()
    }

    /// The response at the probed sleeper (0 while the window does not hold it).
    pub fn sleeper_response(&self, probe: &SleeperProbe) -> SleeperResponse {
        let eq = &self.equations;
        if probe.offset == eq.window.offset() {
            eq.track.sleeper_response(self.trajectory.state(), probe)
        } else {
            let fresh = eq.window.probe(&eq.track, probe.line_sleeper);
            eq.track.sleeper_response(self.trajectory.state(), &fresh)
        }
    }
}
