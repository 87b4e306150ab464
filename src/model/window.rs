//! The travelling window (MODEL.md "Running any distance: the line and the travelling
//! window"): the line is unbounded, sleeper `i` at `x_i = i·l_s` for every integer `i`; the
//! model holds the `N` sleepers `o+1 … o+N` with the rail simply supported at `o·l_s` and
//! `(o+N+1)·l_s`. The window starts at `o = 0` (MODEL.md's finite track) and moves by whole
//! bays with the bogie centre.
//!
//! Positions outside this module are positions on the line (m); the track's equations work in
//! the window's own coordinate `ξ = x − o·l_s`. With `o = 0` that subtraction is exact, so
//! a run in which the window never moves (S1–S4) is bit-identical to the fixed rail.

use super::error::ModelError;
use super::params::TrackParams;
use super::track::{Shift, Track};

/// Largest window offset accepted (sleepers): 10⁹ bays is some 600 000 km, far beyond any
/// run, and keeps positions on the line resolved to better than a micrometre.
pub const MAX_OFFSET: f64 = 1e9;

/// Which sleepers the model holds, and when it moves.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackWindow {
    /// `false`: the paper's fixed finite rail (`o = 0` for ever; the run ends at its supports).
    travelling: bool,
    /// `o`: sleepers `o+1 … o+N` are modelled.
    offset: i64,
    spacing: f64,
    sleepers: usize,
    rail_length: f64,
    /// The window moves forward when the bogie centre, measured from the window's left support,
    /// passes `max(c₀, l/2) + l_s/2`, and back when it falls below `min(c₀, l/2) − l_s/2`.
    forward_limit: f64,
    backward_limit: f64,
    /// The bogie centre at t = 0 on the line, and the offset the window started with.
    initial_centre: f64,
    start_offset: i64,
}

/// What `TrackWindow::follow` did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Moved {
    /// Bays moved (positive: forward).
    pub bays: i64,
}

impl TrackWindow {
    /// The window at `o = 0` for a bogie centre at `initial_centre` (on the line, m).
    pub fn new(params: &TrackParams, initial_centre: f64) -> Self {
        Self::starting_at(params, 0, initial_centre)
    }

    /// The window at its start for wheels at `positions` (on the line): `o = 0` (MODEL.md)
    /// when that window holds every wheel or the rail is fixed; otherwise, on the line, the
    /// window centred on the mean of the first and the last wheel (a track subsystem may be
    /// started anywhere).
    pub fn around(params: &TrackParams, positions: &[f64]) -> Self {
        let (first, last) = match positions {
            [] => (0.0, 0.0),
            [only] => (*only, *only),
            [first, .., last] => (*first, *last),
        };
        let centre = 0.5 * (first + last);
        let start = Self::new(params, centre);
        if !params.travelling || positions.iter().all(|&x| start.holds(x)) {
            return start;
        }
        let offset = ((centre - 0.5 * start.rail_length) / start.spacing).round();
        if !offset.is_finite() || offset.abs() > MAX_OFFSET {
            return start;
        }
        Self::starting_at(params, offset as i64, centre)
    }

    fn starting_at(params: &TrackParams, offset: i64, initial_centre: f64) -> Self {
        let rail_length = params.rail_length();
        let half = 0.5 * rail_length;
        let margin = 0.5 * params.sleeper_spacing;
        let c0 = initial_centre - offset as f64 * params.sleeper_spacing;
        TrackWindow {
            travelling: params.travelling,
            offset,
            spacing: params.sleeper_spacing,
            sleepers: params.sleeper_count,
            rail_length,
            forward_limit: c0.max(half) + margin,
            backward_limit: c0.min(half) - margin,
            initial_centre,
            start_offset: offset,
        }
    }

    /// Where the window started, `(o at t = 0, bogie centre at t = 0)`: what sets where it
    /// moves (saved with the state).
    pub fn start(&self) -> (f64, f64) {
        (self.start_offset as f64, self.initial_centre)
    }

    /// Restores a saved window: its offset `o` now and its `start()`.
    pub fn restore(&mut self, offset: f64, start: (f64, f64)) -> Result<(), ModelError> {
        let (start_offset, initial_centre) = start;
        if !initial_centre.is_finite() {
            return Err(ModelError::Input(format!(
                "a saved bogie start position must be finite, got {initial_centre}"
            )));
        }
        let mut check = self.clone();
        check.set_offset(start_offset)?;
        check.set_offset(offset)?;
        let spacing = self.spacing;
        let half = 0.5 * self.rail_length;
        let c0 = initial_centre - start_offset * spacing;
        self.forward_limit = c0.max(half) + 0.5 * spacing;
        self.backward_limit = c0.min(half) - 0.5 * spacing;
        self.initial_centre = initial_centre;
        self.start_offset = start_offset as i64;
        self.offset = offset as i64;
        Ok(())
    }

    pub fn is_travelling(&self) -> bool {
        self.travelling
    }

    /// `o`.
    pub fn offset(&self) -> i64 {
        self.offset
    }

    /// Position of the window's left support on the line, `o·l_s`.
    #[inline(always)]
    pub fn origin(&self) -> f64 {
        self.offset as f64 * self.spacing
    }

    /// The window coordinate `ξ = x − o·l_s` of a point `x` of the line.
    #[inline(always)]
    pub fn local(&self, x: f64) -> f64 {
        x - self.origin()
    }

    /// Whether the line position `x` lies on the modelled rail (between its supports).
    pub fn holds(&self, x: f64) -> bool {
        let local = self.local(x);
        local > 0.0 && local < self.rail_length
    }

    pub fn rail_length(&self) -> f64 {
        self.rail_length
    }

    /// The window index (1..=N) of sleeper `sleeper` of the line, if the window holds it.
    pub fn local_sleeper(&self, sleeper: i64) -> Option<usize> {
        let local = sleeper.checked_sub(self.offset)?;
        usize::try_from(local)
            .ok()
            .filter(|&i| (1..=self.sleepers).contains(&i))
    }

    /// Moves the window with the bogie centre at `centre` (on the line), shifting
    /// `track_state` bay by bay (MODEL.md: between integration steps, an exact change of the
    /// state). A move by more than the window's length leaves nothing of the old track in the
    /// window: the track is then at rest, which is set at once instead of bay by bay.
    pub fn follow(&mut self, track: &mut Track, track_state: &mut [f64], centre: f64) -> Moved {
        if !self.travelling {
            return Moved::default();
        }
        let mut bays = 0i64;
        let whole = self.sleepers as i64 + 1;
        // A jump lands inside the limits and at most one more bay follows; the bound only
        // guards against a centre so far out that round-off defeats the limits.
        for _ in 0..8 {
            let c = self.local(centre);
            let shift = if c > self.forward_limit {
                Shift::Forward
            } else if c < self.backward_limit {
                Shift::Backward
            } else {
                return Moved { bays };
            };
            let step = if shift == Shift::Forward { 1 } else { -1 };
            // How many bays a jump needs, to move the whole track at rest when it is more than
            // the window: `c − k·l_s` back inside the limits.
            let needed = if shift == Shift::Forward {
                ((c - self.forward_limit) / self.spacing).ceil()
            } else {
                ((self.backward_limit - c) / self.spacing).ceil()
            };
            if !(needed.is_finite() && (self.offset as f64).abs() + needed <= MAX_OFFSET) {
                // Beyond the line this model resolves: the window stays (the wheels are then
                // off it and see the track at rest).
                return Moved { bays };
            }
            if needed >= whole as f64 {
                track_state.iter_mut().for_each(|v| *v = 0.0);
                let jump = needed as i64 * step;
                self.offset += jump;
                bays += jump;
                continue;
            }
            track.shift_window(track_state, shift);
            self.offset += step;
            bays += step;
        }
        Moved { bays }
    }

    /// Whether `follow` would move the window for a bogie centre at `centre` (on the line).
    pub fn would_move(&self, centre: f64) -> bool {
        let c = self.local(centre);
        self.travelling && (c > self.forward_limit || c < self.backward_limit)
    }

    /// Sets `o` (restoring a saved state).
    pub fn set_offset(&mut self, offset: f64) -> Result<(), ModelError> {
        if !(offset.is_finite() && offset.fract() == 0.0 && offset.abs() <= MAX_OFFSET) {
            return Err(ModelError::Input(format!(
                "a saved window offset must be a whole number of sleepers within \
                 ±{MAX_OFFSET:e}, got {offset}"
            )));
        }
        if offset != 0.0 && !self.travelling {
            return Err(ModelError::Input(format!(
                "a saved window offset of {offset} sleepers does not fit a fixed rail \
                 (track.travelling = false)"
            )));
        }
        self.offset = offset as i64;
        Ok(())
    }
}

impl TrackWindow {
    /// A probe for sleeper `sleeper` of the line, for the window as it is now.
    pub fn probe(&self, track: &Track, sleeper: i64) -> super::track::SleeperProbe {
        track.line_probe(sleeper, self.offset, self.local_sleeper(sleeper))
    }

    /// On a fixed rail only sleepers 1..N exist; on the line every integer names a sleeper.
    pub fn check_sleeper(&self, sleeper: i64) -> Result<(), ModelError> {
        if self.travelling || (1..=self.sleepers as i64).contains(&sleeper) {
            return Ok(());
        }
        Err(ModelError::Input(format!(
            "sleeper {sleeper} does not exist (the fixed rail, track.travelling = false, has \
             sleepers 1 to {})",
            self.sleepers
        )))
    }

    /// On a fixed rail: the first instant `τ ∈ [0, span]` (from now) at which a wheel reaches
    /// a rail support, with that wheel and its position, when the `wheels` wheels at
    /// `position(τ, j)` (wheel `j`, on the line) get there within the span. The returned `τ` is
    /// the last instant found with every wheel strictly on the rail (bisection to round-off),
    /// so integrating up to it stays in the model's domain. `None` on a travelling window or
    /// when the span is clear.
    pub fn rail_end_within(
        &self,
        span: f64,
        max_step: f64,
        wheels: usize,
        position: impl Fn(f64, usize) -> f64,
    ) -> Option<RailEnd> {
        if self.travelling {
            return None;
        }
        let on_rail = |tau: f64| (0..wheels).all(|j| self.holds(position(tau, j)));
        let leaving = |tau: f64| {
            let wheel = (0..wheels)
                .find(|&j| !self.holds(position(tau, j)))
                .unwrap_or(0);
            RailEnd {
                tau,
                wheel: wheel + 1,
                position: position(tau, wheel),
            }
        };
        if !on_rail(0.0) {
            return Some(leaving(0.0));
        }
        // Sample at every integration step (over one step the cubic wheel path is close to a
        // straight line), then bisect the first interval that leaves.
        let samples = (span / max_step).ceil().max(1.0) as u64;
        let mut inside = 0.0;
        for i in 1..=samples {
            let tau = if i == samples {
                span
            } else {
                span * (i as f64 / samples as f64)
            };
            if on_rail(tau) {
                inside = tau;
                continue;
            }
            let mut outside = tau;
            for _ in 0..200 {
                let middle = 0.5 * (inside + outside);
                if middle <= inside || middle >= outside {
                    break;
                }
                if on_rail(middle) {
                    inside = middle;
                } else {
                    outside = middle;
                }
            }
            let mut end = leaving(outside);
            end.tau = inside;
            return Some(end);
        }
        None
    }
}

/// Where a run on a fixed rail ends: after `tau` (s from the start of the step) wheel `wheel`
/// (1-based: 1 front, 2 rear for the quarter car) reaches a rail support at `position` (on the line, m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailEnd {
    pub tau: f64,
    pub wheel: usize,
    pub position: f64,
}

/// How far a call of `advance` got.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Advanced {
    /// To the requested end.
    Completed,
    /// On a fixed rail (`track.travelling = false`) wheel `wheel` reached a rail support: the
    /// run stopped at `time` (model time), as far as the rail allows, and cannot go on.
    RailEnd {
        time: f64,
        wheel: usize,
        position: f64,
        rail_length: f64,
    },
}

impl Advanced {
    /// Why the run stopped, for a log line; `None` when it completed.
    pub fn stop_reason(&self) -> Option<String> {
        match *self {
            Advanced::Completed => None,
            Advanced::RailEnd {
                time,
                wheel,
                position,
                rail_length,
            } => Some(format!(
                "at t = {time:.6} s wheel {wheel} reached x = {position:.4} m, the end of the \
                 fixed rail (0 to {rail_length} m, track.travelling = false); set \
                 track.travelling = true to run any distance"
            )),
        }
    }
}
