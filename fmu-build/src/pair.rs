//! The split pair: Vehicle.fmu and Track.fmu loaded, initialized from one another and wired,
//! with the value references of their coupling variables and the recording of the outputs
//! VehicleTrack.fmu has, in its datum. How the pair exchanges its coupling variables at a
//! step is `coupling`'s.

use std::path::Path;

use fmi_rs::model_description::fmi2::Causality;
use railvti::fmi::{Causality as VariableCausality, FmuAdapter, FmuDescription};
use railvti::model::contact::hertz_compression;

use crate::importer::CsFmu;
use crate::settings::RunSettings;

/// The model description of VehicleTrack.fmu, the reference both kinds of run record.
pub fn vehicle_track_description() -> &'static FmuDescription {
    railvti::fmus::vehicle_track::VehicleTrack.description()
}

/// The recorded columns: every Real output of `vehicle_track`, in its order, so that a run of
/// VehicleTrack.fmu and one of the split pair record the same columns.
pub fn recorded_outputs(vehicle_track: &FmuDescription) -> Vec<String> {
    vehicle_track
        .variables
        .iter()
        .filter(|v| v.causality == VariableCausality::Output && v.is_real())
        .map(|v| v.name.clone())
        .collect()
}

pub(crate) fn wheel_names(field: &str) -> Vec<String> {
    (1..=2).map(|j| format!("wheel[{j}].{field}")).collect()
}

/// The split pair, initialized and coupled, ready to step.
pub struct SplitPair {
    pub vehicle: CsFmu,
    pub track: CsFmu,
    pub(crate) vehicle_contact: Vec<u32>,
    pub(crate) vehicle_tread: Vec<u32>,
    pub(crate) vehicle_position: Vec<u32>,
    pub(crate) vehicle_speed: [u32; 1],
    pub(crate) track_tread: Vec<u32>,
    pub(crate) track_position: Vec<u32>,
    pub(crate) track_speed: [u32; 1],
    pub(crate) track_contact: Vec<u32>,
    /// The vehicle's static wheel loads (N): the scale of the iterative scheme's tolerance.
    pub(crate) static_loads: [f64; 2],
    /// The recorded outputs (those of VehicleTrack.fmu) and for each: true if Track gives
    /// it, and its value reference there.
    names: Vec<String>,
    recorded: Vec<(bool, u32)>,
    /// Added to each recorded column: Vehicle.fmu measures its displacements from its own
    /// static equilibrium with the wheels at rest at zero, VehicleTrack.fmu from the unloaded
    /// track (MODEL.md). The recording uses the latter, so both kinds of run compare directly.
    datum: Vec<f64>,
    pub(crate) tread_offset: f64,
}

impl SplitPair {
    /// Loads and initializes both FMUs: Vehicle first (its static equilibrium gives the static
    /// loads and the initial tread and positions), then Track with those as its inputs.
    pub fn new(
        vehicle_fmu: &Path,
        track_fmu: &Path,
        settings: &RunSettings,
    ) -> Result<SplitPair, String> {
        let vehicle = CsFmu::load(vehicle_fmu, "vehicle")?;
        let track = CsFmu::load(track_fmu, "track")?;
        let values = settings.start_values();
        let vehicle_contact = vehicle.vrs(&wheel_names("contactForce"))?;
        let vehicle_tread = vehicle.vrs(&wheel_names("treadDisplacement"))?;
        let vehicle_position = vehicle.vrs(&wheel_names("position"))?;
        let track_tread = track.vrs(&wheel_names("treadDisplacement"))?;
        let track_position = track.vrs(&wheel_names("position"))?;
        let track_contact = track.vrs(&wheel_names("contactForce"))?;
        let track_outputs = track.names(Causality::Output);
        let names = recorded_outputs(vehicle_track_description());
        let mut recorded = Vec::new();
        for name in &names {
            let from_track = track_outputs.iter().any(|n| n == name);
            let vr = if from_track {
                track.vr(name)?
            } else {
                vehicle.vr(name)?
            };
            recorded.push((from_track, vr));
        }

        // The vehicle first: its static equilibrium gives the static loads Track needs.
        vehicle.setup_experiment(settings.stop)?;
        vehicle.set_start_values(&values)?;
        vehicle.enter_initialization()?;
        vehicle.exit_initialization()?;
        let loads = vehicle.get_reals(&vehicle.vrs(&wheel_names("staticLoad"))?)?;
        let tread = vehicle.get_reals(&vehicle_tread)?;
        let positions = vehicle.get_reals(&vehicle_position)?;

        track.setup_experiment(settings.stop)?;
        track.set_start_values(&values)?;
        track.set_reals(&track.vrs(&wheel_names("staticLoad"))?, &loads)?;
        // The tread values at ExitInitializationMode are Track's datum.
        let offset = settings.tread_offset;
        track.set_reals(&track_tread, &[tread[0] + offset, tread[1] + offset])?;
        track.set_reals(&track_position, &positions)?;
        let track_speed = [track.vr("speed")?];
        track.set_reals(&track_speed, &[settings.speed.initial])?;
        track.enter_initialization()?;
        track.exit_initialization()?;
        let forces = track.get_reals(&track_contact)?;
        vehicle.set_reals(&vehicle_contact, &forces)?;

        // Absolute static wheel centre: rail under the wheel + Hertz compression + flat depth.
        let rail = track.get_reals(&track.vrs(&wheel_names("railDisplacement"))?)?;
        let depth = vehicle.get_reals(&vehicle.vrs(&wheel_names("flatDepth"))?)?;
        let hertz = settings.params.contact.hertz_coefficient;
        let wheel: Vec<f64> = (0..2)
            .map(|j| rail[j] + hertz_compression(hertz, forces[j]) + depth[j])
            .collect();
        // Lifting the wheel supports by wheel[j] moves the bogie and car body rigidly, with no
        // change of any suspension force (the vehicle is linear).
        let (lf, lr) = (
            settings.params.vehicle.front_wheel_distance,
            settings.params.vehicle.rear_wheel_distance,
        );
        let bogie = (lr * wheel[0] + lf * wheel[1]) / (lf + lr);
        let datum = names
            .iter()
            .map(|name| match name.as_str() {
                "wheel[1].displacement" => wheel[0],
                "wheel[2].displacement" => wheel[1],
                "bogie.displacement" | "carBody.displacement" => bogie,
                "bogie.pitch" => (wheel[0] - wheel[1]) / (lf + lr),
                _ => 0.0,
            })
            .collect();

        Ok(SplitPair {
            vehicle_speed: [vehicle.vr("speed")?],
            vehicle,
            track,
            vehicle_contact,
            vehicle_tread,
            vehicle_position,
            track_tread,
            track_position,
            track_speed,
            track_contact,
            names,
            recorded,
            datum,
            tread_offset: offset,
            static_loads: [loads[0], loads[1]],
        })
    }

    /// The names of the recorded outputs, in the order of `outputs`.
    pub fn recorded_names(&self) -> &[String] {
        &self.names
    }

    /// The recorded outputs at the current communication point.
    pub fn outputs(&self) -> Result<Vec<f64>, String> {
        let pick = |from_track: bool| -> Vec<u32> {
            self.recorded
                .iter()
                .filter(|r| r.0 == from_track)
                .map(|r| r.1)
                .collect()
        };
        let from_track = self.track.get_reals(&pick(true))?;
        let from_vehicle = self.vehicle.get_reals(&pick(false))?;
        let (mut t, mut v) = (from_track.into_iter(), from_vehicle.into_iter());
        self.recorded
            .iter()
            .zip(&self.datum)
            .map(|(r, datum)| {
                let value = if r.0 { t.next() } else { v.next() };
                value
                    .map(|x| x + datum)
                    .ok_or_else(|| "recorded output missing".to_owned())
            })
            .collect()
    }

    pub(crate) fn shifted(&self, tread: &[f64]) -> Vec<f64> {
        tread.iter().map(|u| u + self.tread_offset).collect()
    }

    pub fn terminate(&self) -> Result<(), String> {
        self.vehicle.terminate()?;
        self.track.terminate()
    }
}
