//! The wheel impact load detector as FMU variables, in every FMU that holds a track
//! (docs/design/detector.md, docs/guide/wild.md): the parameters `detector.position`,
//! `detector.cribCount`, `detector.gaugeOffset` and the outputs `detector[c].load`,
//! c = 1..`MAX_CRIBS`, a fixed number so that the model description does not depend on a
//! parameter; the cribs beyond `detector.cribCount` read 0.
//!
//! The variables are pushed after every other variable of an FMU, so that adding them moved no
//! value reference of the variables before them.

use super::{publish, Table};
use crate::fmi::{Causality, Values, Variability, Variable};
use crate::model::params::{Detector, DEFAULT_GAUGE_OFFSET, MAX_CRIBS};
use crate::model::DetectorProbe;

const POSITION: &str = "detector.position";
const CRIB_COUNT: &str = "detector.cribCount";
const GAUGE_OFFSET: &str = "detector.gaugeOffset";

/// The name of crib `crib`'s (1-based) output.
pub(crate) fn load_name(crib: usize) -> String {
    format!("detector[{crib}].load")
}

/// Where the `detector[c].load` outputs sit: in a row from `first` (value references).
#[derive(Clone, Copy, Debug)]
pub(crate) struct DetectorOutputs {
    first: usize,
}

/// Pushes the detector's parameters and its `MAX_CRIBS` outputs into `table`.
pub(crate) fn push_variables(table: &mut Table) -> DetectorOutputs {
    let site = Detector::default();
    let max_cribs = i32::try_from(MAX_CRIBS).unwrap_or(i32::MAX);
    table.push(
        Variable::real(
            POSITION,
            "Where the detector's first crib starts on the line: at the sleeper nearest this \
             position (i = round(x / l_s)); crib c spans the bay from sleeper i + c - 1 to i + c",
            Causality::Parameter,
            Variability::Fixed,
        )
        .unit("m", None)
        .start(site.position),
    );
    table.push(
        Variable::integer(
            CRIB_COUNT,
            "Number of consecutive cribs (bays between two sleepers) of the wheel impact load \
             detector; 0 = no detector (all detector[c].load read 0 and nothing is computed)",
            Causality::Parameter,
            Variability::Fixed,
        )
        .integer_bounds(Some(0), Some(max_cribs))
        .start_integer(0),
    );
    table.push(
        Variable::real(
            GAUGE_OFFSET,
            "Distance of each of a crib's two shear gauges from its sleeper, as a fraction of \
             the sleeper spacing (strictly between 0 and 0.5)",
            Causality::Parameter,
            Variability::Fixed,
        )
        .bounds(Some(0.0), Some(0.5))
        .start(DEFAULT_GAUGE_OFFSET),
    );
    let first = table.push(load_output(1));
    for crib in 2..=MAX_CRIBS {
        table.push(load_output(crib));
    }
    DetectorOutputs { first }
}

fn load_output(crib: usize) -> Variable {
    Variable::real(
        load_name(crib),
        format!(
            "What crib {crib}'s shear-bridge circuit reads, R = V(a) - V(b) between its gauges: \
             the wheel loads between them less the inertia of the rail there; 0 while the track \
             window does not hold the crib or when detector.cribCount < {crib}"
        ),
        Causality::Output,
        Variability::Continuous,
    )
    .unit("N", Some("kN"))
}

/// The detector the parameters describe (`None` for `detector.cribCount` = 0); the model
/// validates it (`Detector::validate`, errors naming the variable).
fn read(values: &Values) -> Result<Option<Detector>, String> {
    let count = values.integer(CRIB_COUNT)?;
    let crib_count = usize::try_from(count)
        .map_err(|_| format!("{CRIB_COUNT}: must be 0 to {MAX_CRIBS} cribs, got {count}"))?;
    if crib_count == 0 {
        return Ok(None);
    }
    Ok(Some(Detector {
        position: values.real(POSITION)?,
        crib_count,
        gauge_offset: values.real(GAUGE_OFFSET)?,
    }))
}

/// The detector of a running FMU: its probe (none without a detector), the outputs it feeds
/// and its readings at the last communication point.
#[derive(Clone)]
pub(crate) struct DetectorSite {
    probe: Option<DetectorProbe>,
    outputs: DetectorOutputs,
    readings: [f64; MAX_CRIBS],
}

impl DetectorSite {
    /// The site the parameters in `values` describe, its probe from the model's `probe`.
    pub(crate) fn new<E: std::fmt::Display>(
        values: &Values,
        outputs: DetectorOutputs,
        probe: impl FnOnce(&Detector) -> Result<DetectorProbe, E>,
    ) -> Result<DetectorSite, String> {
        let probe = match read(values)? {
            Some(detector) => Some(probe(&detector).map_err(|e| e.to_string())?),
            None => None,
        };
        Ok(DetectorSite {
            probe,
            outputs,
            readings: [0.0; MAX_CRIBS],
        })
    }

    /// Takes the readings of the model's state now from `read` (the model's
    /// `detector_readings`, which refits the probe when the window has moved); nothing is
    /// computed without a detector.
    pub(crate) fn update(&mut self, read: impl FnOnce(&mut DetectorProbe) -> &[f64]) {
        if let Some(probe) = &mut self.probe {
            for (slot, &reading) in self.readings.iter_mut().zip(read(probe)) {
                *slot = reading;
            }
        }
    }

    /// Writes every `detector[c].load` (0 beyond `detector.cribCount`).
    pub(crate) fn write(&self, values: &mut Values) {
        for (offset, &reading) in self.readings.iter().enumerate() {
            publish(values, self.outputs.first + offset, reading);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::VariableKind;

    /// Every FMU that holds a track declares the detector last, in one row: its three
    /// parameters then `detector[1].load` .. `detector[MAX_CRIBS].load` (so that adding it
    /// moved no value reference), and no FMU without a track declares it.
    #[test]
    fn every_fmu_with_a_track_declares_the_detector_last() {
        let mut with_track = Vec::new();
        for adapter in super::super::adapters() {
            let description = adapter.description();
            let variables = &description.variables;
            let holds_track = variables.iter().any(|v| v.name == "track.modeCount");
            let detector: Vec<&str> = variables
                .iter()
                .map(|v| v.name.as_str())
                .filter(|name| name.starts_with("detector"))
                .collect();
            if !holds_track {
                assert!(detector.is_empty(), "{}", description.model_identifier);
                continue;
            }
            with_track.push(description.model_identifier.clone());
            let mut expected = vec![POSITION.to_owned(), CRIB_COUNT.into(), GAUGE_OFFSET.into()];
            expected.extend((1..=MAX_CRIBS).map(load_name));
            let tail: Vec<&str> = variables[variables.len() - expected.len()..]
                .iter()
                .map(|v| v.name.as_str())
                .collect();
            assert_eq!(tail, expected, "{}", description.model_identifier);
            assert_eq!(detector, expected, "{}", description.model_identifier);
            let count = variables
                .iter()
                .find(|v| v.name == CRIB_COUNT)
                .map(|v| v.kind.clone());
            assert!(
                matches!(
                    count,
                    Some(VariableKind::Integer { start: Some(0), min: Some(0), max: Some(m) })
                        if m as usize == MAX_CRIBS
                ),
                "{}: {count:?}",
                description.model_identifier
            );
        }
        assert_eq!(
            with_track,
            ["VehicleTrack", "Track", "WagonTrack", "Track4"],
            "the FMUs that hold a track"
        );
    }
}
