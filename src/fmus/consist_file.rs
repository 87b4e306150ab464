//! The consist file (`fmu-build package --consist FILE.toml`, docs/guide/consists.md): a train
//! of wagons (MODEL.md "Wagons and trains") described in TOML, from which the packager writes
//! a monolithic FMU and its split pair, and which the binary reads again from the FMU's
//! `resources/` at `fmi2Instantiate` (`consist_fmus`).
//!
//! Every car starts from WagonTrack.fmu's wagon (MODEL.md's defaults) and overrides any field
//! of its `vehicle` and `wagon` tables; flats are given per wheel of the car. Track, contact
//! and solver start from the model's defaults, with a travelling window just long enough for
//! the consist (`Consist::smallest_sleeper_count`). Unknown keys are refused everywhere.

use serde::Deserialize;
use toml::{Spanned, Table};

use crate::model::params::{
    Car, Consist, ConsistParameters, ContactParams, Flat, SolverParams, TrackParams, VehicleParams,
    WagonBody,
};

/// The name of the consist file in an FMU's `resources/` folder.
pub const CONSIST_FILE: &str = "consist.toml";

/// Longest FMU name (model identifier) a consist may have, suffixes included: it names files
/// on every platform.
const MAX_NAME_LENGTH: usize = 64;

/// The suffixes of the split pair's model identifiers: `<name>Vehicle`, `<name>Track`.
pub const VEHICLE_SUFFIX: &str = "Vehicle";
pub const TRACK_SUFFIX: &str = "Track";

/// The file as written, before the defaults are filled in.
#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct FileFormat {
    name: Spanned<String>,
    #[serde(default)]
    description: Option<String>,
    cars: Vec<Spanned<CarFormat>>,
    #[serde(default)]
    initial_position: Option<f64>,
    #[serde(default)]
    speed: Option<f64>,
    #[serde(default)]
    track: Option<Spanned<Table>>,
    #[serde(default)]
    contact: Option<Spanned<Table>>,
    #[serde(default)]
    solver: Option<Spanned<Table>>,
}

/// One car: overrides of WagonTrack.fmu's wagon, and the flats of its wheels.
#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct CarFormat {
    #[serde(default)]
    vehicle: Option<Spanned<Table>>,
    #[serde(default)]
    wagon: Option<Spanned<Table>>,
    #[serde(default)]
    flats: Vec<Spanned<WheelFlat>>,
}

/// A flat on wheel `wheel` of its car (1–4, front to rear).
#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct WheelFlat {
    wheel: usize,
    depth: f64,
    length: f64,
    position: f64,
}

/// A consist read from its file: the FMUs' names and the start values of their variables.
#[derive(Debug, Clone, PartialEq)]
pub struct ConsistFile {
    /// The monolithic FMU's model identifier; the split pair's append `VEHICLE_SUFFIX`,
    /// `TRACK_SUFFIX`.
    pub name: String,
    /// The file's own words on the consist, if any.
    pub description: Option<String>,
    /// The consist, track, contact, motion and solver the FMUs start with.
    pub parameters: ConsistParameters,
    /// The file as read, stored in every FMU's `resources/`.
    pub text: String,
}

/// `line L, column C` of byte `at` of `text` (1-based).
fn line_column(text: &str, at: usize) -> String {
    let before = text.get(..at).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    format!("line {line}, column {column}")
}

/// `Err` at the line of `span` in `text`.
fn at_span<T>(text: &str, span: std::ops::Range<usize>, message: String) -> Result<T, String> {
    Err(format!("{}: {message}", line_column(text, span.start)))
}

/// `defaults` with the keys of `overrides` (a table of the file at `what`) replacing theirs,
/// read back as `T` (whose serde attributes refuse unknown keys and wrong types).
fn overlay<T>(
    text: &str,
    what: &str,
    defaults: &T,
    overrides: Option<&Spanned<Table>>,
) -> Result<T, String>
where
    T: serde::Serialize + for<'de> Deserialize<'de> + Clone,
{
    let Some(overrides) = overrides else {
        return Ok(defaults.clone());
    };
    let mut table = Table::try_from(defaults).map_err(|e| format!("{what}: {e}"))?;
    for (key, value) in overrides.get_ref() {
        table.insert(key.clone(), value.clone());
    }
    table.try_into().or_else(|e: toml::de::Error| {
        at_span(text, overrides.span(), format!("{what}: {}", e.message()))
    })
}

/// Whether `name` is a C identifier (FMI 2.0 §2.2.1: the model identifier names the binary's
/// functions' prefix and its files).
fn is_c_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The three model identifiers of consist `name`: monolithic, vehicle side, track side.
pub fn model_identifiers(name: &str) -> [String; 3] {
    [
        name.to_owned(),
        format!("{name}{VEHICLE_SUFFIX}"),
        format!("{name}{TRACK_SUFFIX}"),
    ]
}

/// Refuses a name that is no C identifier, is too long, or gives one of the FMUs compiled into
/// the binary (its own name or one of its pair's).
fn check_name(name: &str) -> Result<(), String> {
    if !is_c_identifier(name) {
        return Err(format!(
            "name \"{name}\" is not a C identifier (letters, digits and _, not starting with a \
             digit): it becomes the FMU's model identifier"
        ));
    }
    let identifiers = model_identifiers(name);
    if identifiers.iter().any(|id| id.len() > MAX_NAME_LENGTH) {
        return Err(format!(
            "name \"{name}\" is too long: {} has more than {MAX_NAME_LENGTH} characters",
            identifiers[1]
        ));
    }
    for id in &identifiers {
        if super::adapters()
            .iter()
            .any(|adapter| adapter.description().model_identifier == *id)
        {
            return Err(format!(
                "name \"{name}\" gives the FMU {id}, which is built into railvti: choose \
                 another name"
            ));
        }
    }
    Ok(())
}

/// Car `k` (0-based) of the file: WagonTrack.fmu's wagon with the file's overrides and flats.
fn read_car(text: &str, k: usize, car: &Spanned<CarFormat>) -> Result<Car, String> {
    let what = |table: &str| format!("cars[{}].{table}", k + 1);
    let mut wagon = Car::wagon();
    let format = car.get_ref();
    if let Some(vehicle) = &format.vehicle {
        if vehicle.get_ref().contains_key("initialPosition") {
            return at_span(
                text,
                vehicle.span(),
                format!(
                    "{}: initialPosition is the consist's (the front wheel's), given at the top \
                     of the file",
                    what("vehicle")
                ),
            );
        }
    }
    wagon.vehicle = overlay::<VehicleParams>(
        text,
        &what("vehicle"),
        &wagon.vehicle,
        format.vehicle.as_ref(),
    )?;
    let body = wagon.wagon.clone().unwrap_or_default();
    wagon.wagon = Some(overlay::<WagonBody>(
        text,
        &what("wagon"),
        &body,
        format.wagon.as_ref(),
    )?);
    let wheels = wagon.wheel_count();
    for flat in &format.flats {
        let f = flat.get_ref();
        if f.wheel == 0 || f.wheel > wheels {
            return at_span(
                text,
                flat.span(),
                format!(
                    "{}: wheel {} is not a wheel of the car (1 to {wheels}, front to rear)",
                    what("flats"),
                    f.wheel
                ),
            );
        }
        if wagon.wheel_flats.len() < f.wheel {
            wagon.wheel_flats.resize(f.wheel, Vec::new());
        }
        wagon.wheel_flats[f.wheel - 1].push(Flat {
            depth: f.depth,
            length: f.length,
            position: f.position,
        });
    }
    Ok(wagon)
}

impl ConsistFile {
    /// Reads a consist file's `text`. `Err` says where (line and column, or the table) and
    /// why; the caller adds the file's name.
    pub fn parse(text: &str) -> Result<ConsistFile, String> {
        let file: FileFormat = toml::from_str(text).map_err(|e| match e.span() {
            Some(span) => format!("{}: {}", line_column(text, span.start), e.message().trim()),
            None => e.message().trim().to_owned(),
        })?;
        let name = file.name.get_ref().clone();
        check_name(&name).or_else(|message| at_span(text, file.name.span(), message))?;
        if file.cars.is_empty() {
            return Err("cars: a consist has at least one car ([[cars]])".to_owned());
        }
        let cars = file
            .cars
            .iter()
            .enumerate()
            .map(|(k, car)| read_car(text, k, car))
            .collect::<Result<Vec<_>, _>>()?;
        let consist = Consist { cars };
        let base = ConsistParameters::default();
        let mut track_defaults = TrackParams {
            travelling: true,
            ..TrackParams::default()
        };
        let given = |key: &str| {
            file.track
                .as_ref()
                .is_some_and(|t| t.get_ref().contains_key(key))
        };
        let mut track = overlay(text, "track", &track_defaults, file.track.as_ref())?;
        // The window that holds every wheel with a bogie's margins, K = N (the paper's choice),
        // unless the file sets them.
        if !given("sleeperCount") {
            track_defaults.sleeper_count = consist.smallest_sleeper_count(track.sleeper_spacing);
            track.sleeper_count = track_defaults.sleeper_count;
        }
        if !given("modeCount") {
            track.mode_count = track.sleeper_count;
        }
        let contact =
            overlay::<ContactParams>(text, "contact", &base.contact, file.contact.as_ref())?;
        let solver = overlay::<SolverParams>(text, "solver", &base.solver, file.solver.as_ref())?;
        // By default the consist's centre sits at the rail's middle, so that a travelling
        // window moves from the start (the window follows the mean of the outermost wheels).
        let rail = track.sleeper_count as f64 * track.sleeper_spacing;
        let initial_position = file
            .initial_position
            .unwrap_or(0.5 * (rail + consist.span()));
        let parameters = ConsistParameters {
            consist,
            initial_position,
            track,
            contact,
            speed: file.speed.unwrap_or(base.speed),
            acceleration: 0.0,
            slip: Vec::new(),
            solver,
        };
        parameters
            .validate()
            .map_err(|e| format!("{}: {}", e.parameter, e.message))?;
        Ok(ConsistFile {
            name,
            description: file.description,
            parameters,
            text: text.to_owned(),
        })
    }

    /// Reads the consist file at `path`; `Err` names the file and the reason.
    pub fn read(path: &std::path::Path) -> Result<ConsistFile, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("{}: cannot be read: {e}", path.display()))?;
        ConsistFile::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// A fingerprint of the consist (FNV-1a 64 of its parameters, written canonically): part
    /// of the FMUs' descriptions, so that two different consists never share a GUID even
    /// where their variables' start values would not tell them apart.
    pub fn fingerprint(&self) -> String {
        let canonical = serde_json::to_string(&self.parameters).unwrap_or_default();
        format!("{:016x}", crate::fmi::hash::fnv1a64(canonical.as_bytes()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const THREE: &str = include_str!("../../examples/consists/three_wagons.toml");
    const FIVE: &str = include_str!("../../examples/consists/five_wagons.toml");

    #[test]
    fn three_wagons_is_check_value_w2() {
        let file = ConsistFile::parse(THREE).unwrap();
        assert_eq!(file.name, "ThreeWagons");
        let w2 = crate::model::WagonScenario::W2.parameters();
        assert_eq!(file.parameters, w2);
    }

    #[test]
    fn five_default_wagons_get_a_window_that_holds_them() {
        let file = ConsistFile::parse(FIVE).unwrap();
        let p = &file.parameters;
        assert_eq!(p.consist, Consist::repeated(&Car::wagon(), 5));
        assert!(p.track.travelling);
        // span 4·17.4 + 13.45 = 83.05 m; (83.05 + 58.75)/0.6 = 236.3 → 237 sleepers.
        assert_eq!(p.track.sleeper_count, 237);
        assert_eq!(p.track.mode_count, 237);
        let span = p.consist.span();
        assert!((span - 83.05).abs() < 1e-9, "{span}");
        assert!((p.initial_position - 0.5 * (237.0 * 0.6 + span)).abs() < 1e-9);
    }

    fn refused(text: &str) -> String {
        match ConsistFile::parse(text) {
            Ok(_) => panic!("accepted: {text}"),
            Err(error) => error,
        }
    }

    #[test]
    fn bad_files_are_refused_saying_where_and_why() {
        let error = refused("name = \"A\"\n[[cars]]\n[cars.vehicle]\ncarBodyMas = 1.0\n");
        assert!(
            error.contains("line 3") && error.contains("carBodyMas"),
            "{error}"
        );
        assert!(error.contains("cars[1].vehicle"), "{error}");
        let error = refused("name = \"A\"\n[[cars]]\n[cars.wagon]\ncarLength = \"long\"\n");
        assert!(
            error.contains("cars[1].wagon") && error.contains("line 3"),
            "{error}"
        );
        let error = refused("name = \"A\"\n[[cars]]\ncolour = \"red\"\n");
        assert!(error.contains("colour"), "{error}");
        let error = refused("name = \"A\"\ncars = [\n");
        assert!(error.starts_with("line "), "{error}");
        let error = refused("name = \"2fast\"\n[[cars]]\n");
        assert!(
            error.contains("not a C identifier") && error.contains("line 1"),
            "{error}"
        );
        let error = refused("name = \"Wagon\"\n[[cars]]\n");
        assert!(error.contains("built into railvti"), "{error}");
        // "Vehicle" would give VehicleTrack, a built-in FMU.
        let error = refused("name = \"Vehicle\"\n[[cars]]\n");
        assert!(error.contains("built into railvti"), "{error}");
        let error = refused("name = \"A\"\ncars = []\n");
        assert!(error.contains("at least one car"), "{error}");
        let error = refused("name = \"A\"\n[[cars]]\n[[cars]]\n[[cars.flats]]\nwheel = 5\ndepth = 1e-3\nlength = 0.05\nposition = 0\n");
        assert!(
            error.contains("cars[2].flats") && error.contains("wheel 5"),
            "{error}"
        );
        let error = refused("name = \"A\"\n[[cars]]\n[cars.vehicle]\ninitialPosition = 3.0\n");
        assert!(
            error.contains("initialPosition is the consist's"),
            "{error}"
        );
        // Parses, but the model refuses it, naming the parameter.
        let error = refused("name = \"A\"\n[[cars]]\n[[cars]]\n[cars.wagon]\ncarLength = -1\n");
        assert!(error.starts_with("car[2].vehicle.carLength"), "{error}");
        let error = refused("name = \"A\"\n[[cars]]\n[track]\nsleeperCount = 20\n");
        assert!(error.starts_with("track.sleeperCount"), "{error}");
    }

    #[test]
    fn a_field_overrides_its_default_and_keeps_the_others() {
        let file = ConsistFile::parse(
            "name = \"Heavy\"\nspeed = 10\n[[cars]]\n[cars.vehicle]\ncarBodyMass = 50000\n\
             [cars.wagon]\ncarLength = 20.0\n[[cars]]\n[solver]\nmethod = \"exponential\"\n",
        )
        .unwrap();
        let p = &file.parameters;
        let mut first = Car::wagon();
        first.vehicle.car_body_mass = 50_000.0;
        first.wagon.as_mut().unwrap().car_length = 20.0;
        assert_eq!(p.consist.cars, vec![first, Car::wagon()]);
        assert_eq!(p.speed, 10.0);
        assert_eq!(
            p.solver.method,
            crate::model::params::SolverMethod::Exponential
        );
        assert_eq!(p.solver.max_step, SolverParams::default().max_step);
    }

    #[test]
    fn different_consists_have_different_fingerprints() {
        let one = ConsistFile::parse("name = \"A\"\n[[cars]]\n").unwrap();
        let comment = ConsistFile::parse("# the same\nname = \"A\"\n[[cars]]\n").unwrap();
        let heavier =
            ConsistFile::parse("name = \"A\"\n[[cars]]\n[cars.vehicle]\nwheelMass = 501\n")
                .unwrap();
        assert_eq!(one.fingerprint(), comment.fingerprint());
        assert_ne!(one.fingerprint(), heavier.fingerprint());
    }
}
