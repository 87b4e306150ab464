//! What a wheel impact load detector's crib circuits read on the modal rail
//! (docs/design/detector.md).
//!
//! A crib is a bay of the line between two sleepers; its two shear gauges sit at `a` and `b`,
//! `g·l_s` from each sleeper. A shear-bridge circuit reads the difference of the rail's shear
//! force `V = −EI ∂³w_r/∂x³` between its gauges, `R = V(a) − V(b)`. The rail's equation of
//! motion, `m_r ẅ_r + EI w_r'''' = Σ_j P_j δ(x − x_j) − Σ_i F_p,i δ(x − x_i)`, integrated over
//! `[a, b]` gives the same quantity as an equilibrium of the rail between the gauges:
//!
//! `R = Σ_{x_j ∈ (a,b)} P_j − Σ_{x_i ∈ (a,b)} F_p,i − m_r ∫_a^b ẅ_r dx`,
//!
//! and no pad lies between the gauges of a crib (the pads act at the sleepers), so a crib
//! reads the wheel loads between its gauges less the inertia of that piece of rail.
//!
//! Two ways to evaluate `R` from the modal state, `w_r = Σ_k q_k sin(κ_k x)`, `κ_k = kπ/l`:
//! - the series: `R = Σ_k EI κ_k³ (cos κ_k a − cos κ_k b) q_k`, the third derivative of the
//!   truncated sine series. The shear jumps at every point load, so this converges like the
//!   Fourier series of a step (error ∝ 1/(K·distance to the nearest load));
//! - the equilibrium: `R = Σ_{x_j ∈ (a,b)} P_j − Σ_k m_r (cos κ_k a − cos κ_k b)/κ_k · q̈_k`
//!   with `q̈_k` from the right-hand side. Exact at rest for every `K` (the inertia is 0 and the
//!   loads are counted where they are); its only series is the rail's acceleration, smooth
//!   between the loads.
//!
//! With the rail's modal equation the two differ by exactly
//! `Σ_j P_j (χ(x_j) − χ_K(x_j)) + Σ_i F_p,i χ_K(x_i)`, `χ` the indicator of `(a, b)` and `χ_K`
//! its `K`-term sine series: the equilibrium is the series with the Gibbs error of every point
//! load taken out.

use super::equations::Track;
use crate::model::params::Detector;
use std::f64::consts::PI;

/// How a crib's reading is computed from the modal state (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ShearMethod {
    /// The equilibrium of the rail between the gauges: the loads between them less the rail's
    /// inertia there (what the outputs use).
    #[default]
    Equilibrium,
    /// The third derivative of the truncated sine series at both gauges.
    Series,
}

/// What is needed to read a detector's cribs quickly at every output instant, and the work
/// space of a reading (nothing is allocated per reading).
#[derive(Debug, Clone, PartialEq)]
pub struct DetectorProbe {
    /// The line sleeper at which the first crib starts.
    pub first_sleeper: i64,
    /// Each gauge's distance from its sleeper (m).
    pub gauge_offset: f64,
    /// The window offset `o` the weights were made for.
    pub offset: i64,
    /// Whether the window holds crib c (both its sleepers or supports); a crib outside reads 0.
    pub inside: Vec<bool>,
    /// The gauges `(a, b)` of each crib in the window's coordinate at `offset` (m).
    pub gauges: Vec<(f64, f64)>,
    /// Row c: `EI κ_k³ (cos κ_k a − cos κ_k b)`, k = 1..K.
    series: Vec<f64>,
    /// Row c: `m_r ∫_a^b sin κ_k x dx = m_r (cos κ_k a − cos κ_k b)/κ_k`, k = 1..K.
    zone: Vec<f64>,
    /// The readings of the last call (N), crib by crib.
    pub(crate) readings: Vec<f64>,
    /// Work space of the caller: a state-sized rate vector.
    pub(crate) rate: Vec<f64>,
    spacing: f64,
    modes: usize,
}

impl DetectorProbe {
    /// Number of cribs.
    pub fn crib_count(&self) -> usize {
        self.inside.len()
    }

    /// The readings of the last call, crib by crib (N).
    pub fn readings(&self) -> &[f64] {
        &self.readings
    }

    /// The gauges `(a, b)` of crib `crib` (0-based) on the line (m).
    pub fn line_gauges(&self, crib: usize) -> (f64, f64) {
        let start = (self.first_sleeper + crib as i64) as f64 * self.spacing;
        (
            start + self.gauge_offset,
            start + self.spacing - self.gauge_offset,
        )
    }
}

impl Track {
    /// A probe for `detector` (validated) on the window at offset `offset`, with a work vector
    /// of `state_len` values for the caller.
    pub fn detector_probe(
        &self,
        detector: &Detector,
        offset: i64,
        state_len: usize,
    ) -> DetectorProbe {
        let spacing = self.params.sleeper_spacing;
        let cribs = detector.crib_count;
        let mut probe = DetectorProbe {
            first_sleeper: detector.first_sleeper(spacing),
            gauge_offset: detector.gauge_offset * spacing,
            offset,
            inside: vec![false; cribs],
            gauges: vec![(0.0, 0.0); cribs],
            series: vec![0.0; cribs * self.modes],
            zone: vec![0.0; cribs * self.modes],
            readings: vec![0.0; cribs],
            rate: vec![0.0; state_len],
            spacing,
            modes: self.modes,
        };
        self.fit_detector(&mut probe, offset);
        probe
    }

    /// Makes `probe`'s weights fit the window at offset `offset`, in place.
    pub fn fit_detector(&self, probe: &mut DetectorProbe, offset: i64) {
        let spacing = self.params.sleeper_spacing;
        let (ei, mass) = (
            self.params.rail_bending_stiffness,
            self.params.rail_mass_per_length,
        );
        let wavenumber = PI / self.rail_length;
        let modes = self.modes;
        probe.offset = offset;
        for c in 0..probe.inside.len() {
            // Bay `bay` of the window runs from its sleeper (or support) `bay` to `bay + 1`.
            let bay = (probe.first_sleeper + c as i64).checked_sub(offset);
            let inside = bay.is_some_and(|bay| (0..=self.sleepers as i64).contains(&bay));
            probe.inside[c] = inside;
            let series = &mut probe.series[c * modes..(c + 1) * modes];
            let zone = &mut probe.zone[c * modes..(c + 1) * modes];
            let Some(bay) = bay.filter(|_| inside) else {
                probe.gauges[c] = (f64::NAN, f64::NAN);
                series.fill(0.0);
                zone.fill(0.0);
                continue;
            };
            let start = bay as f64 * spacing;
            let (a, b) = (
                start + probe.gauge_offset,
                start + spacing - probe.gauge_offset,
            );
            probe.gauges[c] = (a, b);
            let step_a = (wavenumber * a).sin_cos();
            let step_b = (wavenumber * b).sin_cos();
            let (mut sin_a, mut cos_a) = step_a;
            let (mut sin_b, mut cos_b) = step_b;
            for k in 0..modes {
                let kappa = (k as f64 + 1.0) * wavenumber;
                let difference = cos_a - cos_b;
                series[k] = ei * kappa * kappa * kappa * difference;
                zone[k] = mass * difference / kappa;
                (sin_a, cos_a) = (
                    sin_a * step_a.1 + cos_a * step_a.0,
                    cos_a * step_a.1 - sin_a * step_a.0,
                );
                (sin_b, cos_b) = (
                    sin_b * step_b.1 + cos_b * step_b.0,
                    cos_b * step_b.1 - sin_b * step_b.0,
                );
            }
        }
    }

    /// The series readings `Σ_k EI κ_k³ (cos κ_k a − cos κ_k b) q_k` into the probe (0 for a
    /// crib outside the window); `state` is the track state.
    pub fn detector_series_readings(&self, state: &[f64], probe: &mut DetectorProbe) {
        let q = &state[..self.modes];
        for c in 0..probe.readings.len() {
            let row = &probe.series[c * probe.modes..(c + 1) * probe.modes];
            probe.readings[c] = if probe.inside[c] {
                super::modes::dot(q, row)
            } else {
                0.0
            };
        }
    }

    /// The equilibrium readings into the probe: the loads `forces` at `positions` (window
    /// coordinates) between each crib's gauges (a load exactly on a gauge counts half, the
    /// mean of the shear either side) less `Σ_k m_r ∫_a^b sin κ_k x dx · q̈_k`, with the rail's
    /// modal accelerations `q̈_k` in `rate` (the track's rate of change, rates after positions).
    pub fn detector_equilibrium_readings(
        &self,
        rate: &[f64],
        positions: &[f64],
        forces: &[f64],
        probe: &mut DetectorProbe,
    ) {
        let accelerations = &rate[self.positions_len()..self.positions_len() + self.modes];
        for c in 0..probe.readings.len() {
            if !probe.inside[c] {
                probe.readings[c] = 0.0;
                continue;
            }
            let (a, b) = probe.gauges[c];
            let loads: f64 = positions
                .iter()
                .zip(forces)
                .map(|(&x, &force)| {
                    if x > a && x < b {
                        force
                    } else if x == a || x == b {
                        0.5 * force
                    } else {
                        0.0
                    }
                })
                .sum();
            let row = &probe.zone[c * probe.modes..(c + 1) * probe.modes];
            probe.readings[c] = loads - super::modes::dot(accelerations, row);
        }
    }
}
