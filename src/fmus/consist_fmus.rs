//! The FMUs of a consist file (`consist_file`): the monolithic `<name>.fmu` and its split pair
//! `<name>Vehicle.fmu` + `<name>Track.fmu`, built by the adapters of WagonTrack.fmu, Wagon.fmu
//! and Track4.fmu for the file's consist. The packager writes them (`fmu-build package
//! --consist`); the binary builds them again at `fmi2Instantiate` from the file the archive
//! carries in `resources/` (`consist_fmus`, the registry's `ResourceFactory`), so one binary
//! serves every consist.

use std::path::Path;
use std::sync::Arc;

use super::consist_file::{model_identifiers, ConsistFile, CONSIST_FILE};
use super::consist_track::ConsistTrack;
use super::consist_vehicle::ConsistVehicle;
use super::documentation::documentation;
use super::ported_track::PortedTrack;
use crate::fmi::{FmuAdapter, FmuDescription, Simulation, Values};

/// An adapter of a consist file's FMU: the adapter itself and the file its archive carries.
struct FromConsistFile<A> {
    adapter: A,
    file: Arc<str>,
}

impl<A: FmuAdapter> FmuAdapter for FromConsistFile<A> {
    fn description(&self) -> &FmuDescription {
        self.adapter.description()
    }

    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String> {
        self.adapter.initialize(values, start_time)
    }

    fn resources(&self) -> Vec<(String, Vec<u8>)> {
        vec![(CONSIST_FILE.to_owned(), self.file.as_bytes().to_vec())]
    }
}

/// `3 wagons (12 wheels)` of `file`'s consist.
fn size(file: &ConsistFile) -> String {
    let consist = &file.parameters.consist;
    let cars = consist.cars.len();
    format!(
        "{cars} wagon{} ({} wheels)",
        if cars == 1 { "" } else { "s" },
        consist.wheel_count()
    )
}

/// The three FMUs of `file`: monolithic, vehicle side, track side. Their descriptions carry
/// the consist's fingerprint, so their GUIDs hash the consist as well as the interface.
pub fn consist_adapters(file: &ConsistFile) -> Vec<Arc<dyn FmuAdapter>> {
    let [whole, vehicle, track] = model_identifiers(&file.name);
    let own = file
        .description
        .as_deref()
        .map_or_else(String::new, |text| format!("{}: ", text.trim()));
    let size = size(file);
    let fingerprint = format!("consist file {CONSIST_FILE} {}", file.fingerprint());
    let text: Arc<str> = Arc::from(file.text.as_str());
    let defaults = file.parameters.clone();
    let whole_fmu = ConsistTrack::new(
        &whole,
        &format!(
            "{own}{size} on a ballasted track with wheel flats: vehicle, track and Hertz \
             contact in one FMU, built from {fingerprint}"
        ),
        documentation(
            "WagonTrack",
            &format!(
                "A consist of {size} on the track in one FMU, packaged from the consist file in \
                 its `resources/{CONSIST_FILE}`: wheels numbered front to rear over the consist \
                 (`wheel[1..]`), each with the variables VehicleTrack.fmu has for its two; \
                 `car[k].vehicle.*` are the parameters of car k. Its split pair is \
                 {vehicle}.fmu + {track}.fmu."
            ),
        ),
        defaults.clone(),
    );
    let vehicle_fmu = ConsistVehicle::new(
        &vehicle,
        &format!(
            "{own}{size} on their own: takes contact forces and speed, gives tread \
             displacements and wheel positions; {whole}.fmu's vehicle side, built from \
             {fingerprint}"
        ),
        documentation(
            "Wagon",
            &format!(
                "{whole}.fmu's vehicle side: the consist of {size} on its own, to be coupled to \
                 {track}.fmu or to another track model. It takes every wheel's contact force and \
                 gives the wheels' tread displacements and positions, as Vehicle.fmu does for \
                 two."
            ),
        ),
        defaults.clone(),
    );
    let track_fmu = PortedTrack::new(
        &track,
        &format!(
            "Ballasted track and Hertz contact with {} wheel ports for {own}{size}: takes \
             tread displacements and wheel positions, gives contact forces; {whole}.fmu's \
             track side, built from {fingerprint}",
            defaults.consist.wheel_count()
        ),
        documentation(
            "Track4",
            &format!(
                "{whole}.fmu's track side: the track and the wheel-rail contact with one port \
                 per wheel of the consist ({size}), to be coupled to {vehicle}.fmu or to \
                 another vehicle with as many wheels. It takes the wheels' tread displacements \
                 and positions and gives the contact forces, as Track.fmu does for two."
            ),
        ),
        defaults,
    );
    vec![
        Arc::new(FromConsistFile {
            adapter: whole_fmu,
            file: Arc::clone(&text),
        }),
        Arc::new(FromConsistFile {
            adapter: vehicle_fmu,
            file: Arc::clone(&text),
        }),
        Arc::new(FromConsistFile {
            adapter: track_fmu,
            file: text,
        }),
    ]
}

/// The registry's `ResourceFactory`: the FMUs of `resources/consist.toml`. Called only for a
/// GUID that no compiled-in FMU has, so a missing file is an error too (the archive's
/// description belongs to no model this binary can build); every error names the file.
pub fn consist_fmus(resources: &Path) -> Result<Vec<Arc<dyn FmuAdapter>>, String> {
    let path = resources.join(CONSIST_FILE);
    if !path.is_file() {
        return Err(format!(
            "{} is missing: the resources hold no consist file to build an FMU from",
            path.display()
        ));
    }
    let file = ConsistFile::read(&path)?;
    Ok(consist_adapters(&file))
}

#[cfg(test)]
mod tests {
    use super::*;

    const THREE: &str = include_str!("../../examples/consists/three_wagons.toml");

    #[test]
    fn a_consist_gives_three_fmus_whose_guids_hash_the_consist() {
        let file = ConsistFile::parse(THREE).unwrap();
        let fmus = consist_adapters(&file);
        let ids: Vec<&str> = fmus
            .iter()
            .map(|a| a.description().model_identifier.as_str())
            .collect();
        assert_eq!(
            ids,
            ["ThreeWagons", "ThreeWagonsVehicle", "ThreeWagonsTrack"]
        );
        for fmu in &fmus {
            assert_eq!(fmu.description().problems(), Vec::<String>::new());
            assert_eq!(
                fmu.resources(),
                vec![(CONSIST_FILE.to_owned(), THREE.as_bytes().to_vec())]
            );
        }
        let whole = fmus[0].description();
        assert!(whole.index_of("wheel[12].contactForce").is_some());
        assert!(whole.index_of("wheel[7].flat[1].depth").is_some());
        assert!(whole.index_of("car[3].vehicle.carLength").is_some());
        assert!(fmus[2]
            .description()
            .index_of("wheel[12].position")
            .is_some());
        // Another consist: other GUIDs, the same again: the same GUIDs.
        let again: Vec<String> = consist_adapters(&ConsistFile::parse(THREE).unwrap())
            .iter()
            .map(|a| a.description().guid())
            .collect();
        let other = THREE.replace("depth = 0.4e-3", "depth = 0.5e-3");
        let other: Vec<String> = consist_adapters(&ConsistFile::parse(&other).unwrap())
            .iter()
            .map(|a| a.description().guid())
            .collect();
        for (k, fmu) in fmus.iter().enumerate() {
            assert_eq!(fmu.description().guid(), again[k]);
            assert_ne!(fmu.description().guid(), other[k]);
        }
    }

    #[test]
    fn the_factory_names_the_file_and_the_reason() {
        let dir = std::env::temp_dir().join(format!("railvti-consist-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let error = consist_fmus(&dir).err().unwrap();
        assert!(error.contains("consist.toml is missing"), "{error}");
        std::fs::write(dir.join(CONSIST_FILE), "name = \"X\"\n[[cars]\n").unwrap();
        let error = consist_fmus(&dir).err().unwrap();
        assert!(error.contains("consist.toml: line 2"), "{error}");
        std::fs::write(dir.join(CONSIST_FILE), THREE).unwrap();
        assert_eq!(consist_fmus(&dir).unwrap().len(), 3);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
