//! The monolithic FMU of a vehicle made of cars (MODEL.md "Wagons and trains"): WagonTrack.fmu
//! (one wagon, four wheels) and the FMU of any consist, with the variables of VehicleTrack.fmu
//! for every wheel. One adapter serves them all: its variable table is generated from the
//! consist it is built for (wheels, cars and bogies numbered front to rear).

use std::sync::OnceLock;

use super::detector::{self, DetectorOutputs, DetectorSite};
use super::documentation;
use super::parameters::{
    self, CONTACT, INITIAL_POSITION, SOLVER, TRACK, VEHICLE, WAGON_BODY, WAGON_BODY_MASS,
};
use super::real_track;
use super::vehicle_track::WHEEL_OUTPUTS;
use super::{input_signal, Monitor, Output, OutputBlock, Place, Table};
use super::{ACCELERATION, MONITOR, SLIP_VELOCITY, SPEED};
use crate::fmi::{
    Causality, DomainEnd, FmuAdapter, FmuDescription, Inputs, Simulation, Values, Variability,
    Variable,
};
use crate::model::{
    BogieOutputs, CarOutputs, ConsistMotion, ConsistParameters, Monolithic, Parameters,
    SleeperResponse, WagonScenario, WheelOutputs,
};

/// Each car body's outputs (`carBody.*`, `car[k].carBody.*` in a consist of several cars).
const CAR_OUTPUTS: &[Output<CarOutputs>] = &[
    Output {
        name: "carBody.displacement",
        description: "Car body displacement w_c at its centre (downward){which}",
        unit: "m",
        display_unit: Some("mm"),
        value: |c| c.car_body_displacement,
        rate: None,
        depends_on: &[],
    },
    Output {
        name: "carBody.pitch",
        description: "Car body pitch angle beta (positive lowers the front){which}",
        unit: "rad",
        display_unit: None,
        value: |c| c.car_body_pitch,
        rate: None,
        depends_on: &[],
    },
];

/// Each bogie's outputs (`bogie[i].*`, numbered over the consist).
const BOGIE_OUTPUTS: &[Output<BogieOutputs>] = &[
    Output {
        name: "displacement",
        description: "Displacement w_t of bogie {j} (downward), {which}",
        unit: "m",
        display_unit: Some("mm"),
        value: |b| b.bogie_displacement,
        rate: None,
        depends_on: &[],
    },
    Output {
        name: "pitch",
        description: "Pitch angle psi of bogie {j} (positive lowers the front), {which}",
        unit: "rad",
        display_unit: None,
        value: |b| b.bogie_pitch,
        rate: None,
        depends_on: &[],
    },
];

/// Where the inputs and outputs sit in the table (value references).
#[derive(Clone)]
struct Layout {
    static_load: Vec<usize>,
    speed: usize,
    acceleration: usize,
    slip: Vec<usize>,
    wheels: Vec<OutputBlock<WheelOutputs>>,
    cars: Vec<OutputBlock<CarOutputs>>,
    bogies: Vec<OutputBlock<BogieOutputs>>,
    monitor: OutputBlock<SleeperResponse>,
    rail_profile: Vec<OutputBlock<WheelOutputs>>,
    detector: DetectorOutputs,
}

/// The FMU of one consist on the track.
pub struct ConsistTrack {
    description: FmuDescription,
    layout: Layout,
    /// The consist and the start values of every variable.
    defaults: ConsistParameters,
}

/// `Parameters` holding car `car`'s vehicle and the consist's track, contact, motion and
/// solver: what the shared parameter tables (`VEHICLE`, `TRACK`, …) read and write.
pub(super) fn car_parameters(params: &ConsistParameters, car: usize) -> Parameters {
    let mut vehicle = params
        .consist
        .cars
        .get(car)
        .map(|car| car.vehicle.clone())
        .unwrap_or_default();
    vehicle.initial_position = params.initial_position;
    Parameters {
        vehicle,
        track: params.track.clone(),
        contact: params.contact.clone(),
        wheel_flats: [Vec::new(), Vec::new()],
        wheel_polygons: Default::default(),
        speed: params.speed,
        acceleration: params.acceleration,
        slip: [0.0; 2],
        solver: params.solver.clone(),
    }
}

/// Which wheel, bogie or car a variable belongs to, for its description.
struct Naming<'a> {
    params: &'a ConsistParameters,
}

impl Naming<'_> {
    fn several_cars(&self) -> bool {
        self.params.consist.cars.len() > 1
    }

    /// `car k ` in a consist of several cars, empty for one car.
    fn car(&self, car: usize) -> String {
        if self.several_cars() {
            format!("car {} ", car + 1)
        } else {
            String::new()
        }
    }

    /// Wheel `j` (1-based): `bogie 1 leading`, `car 2 bogie 2 trailing`, or `front`/`rear`
    /// for a quarter car.
    fn wheel(&self, j: usize) -> String {
        let cars = self.params.consist.wheel_cars();
        let Some(&(car, in_car)) = cars.get(j.saturating_sub(1)) else {
            return String::new();
        };
        let quarter_car = self.params.consist.cars[car].wagon.is_none();
        let end = if in_car % 2 == 0 {
            "leading"
        } else {
            "trailing"
        };
        if quarter_car {
            return if in_car == 0 { "front" } else { "rear" }.to_owned();
        }
        format!("{}bogie {} {end}", self.car(car), in_car / 2 + 1)
    }

    /// Bogie `i` (1-based over the consist): `the leading bogie`, `car 3's trailing bogie`.
    fn bogie(&self, i: usize) -> String {
        let mut first = 0;
        for (k, car) in self.params.consist.cars.iter().enumerate() {
            let count = car.bogie_count();
            if i > first && i <= first + count {
                let which = if i == first + 1 {
                    "leading"
                } else {
                    "trailing"
                };
                return if self.several_cars() {
                    format!("car {}'s {which} bogie", k + 1)
                } else {
                    format!("the {which} bogie")
                };
            }
            first += count;
        }
        String::new()
    }

    /// The name of `vehicle.X` for car `car` (0-based).
    fn car_parameter(&self, car: usize, name: &str) -> String {
        self.params.consist.car_parameter(car, name)
    }
}

impl ConsistTrack {
    /// The FMU `model_identifier` of the consist of `defaults`, whose values are the start
    /// values of its variables.
    pub fn new(
        model_identifier: &str,
        description: &str,
        documentation: String,
        defaults: ConsistParameters,
    ) -> ConsistTrack {
        let naming = Naming { params: &defaults };
        let consist = &defaults.consist;
        let mut table = Table::default();
        table.extend(car_variables(&defaults));
        let globals = car_parameters(&defaults, 0);
        table.extend(parameters::real_variables_named(
            CONTACT,
            &globals,
            str::to_owned,
        ));
        table.extend(parameters::real_variables_named(
            TRACK,
            &globals,
            str::to_owned,
        ));
        table.extend(track_integer_variables(&defaults));
        table.extend(flat_variables(&defaults));
        table.push(parameters::monitor_variable());
        table.extend(parameters::real_variables_named(
            SOLVER,
            &globals,
            str::to_owned,
        ));
        table.push(parameters::solver_method_variable());
        let wheel_count = consist.wheel_count();
        let static_load = (1..=wheel_count)
            .map(|j| {
                table.push(
                    Variable::real(
                        super::wheel_name(j, "staticLoad"),
                        format!(
                            "Static wheel load of wheel {j}, {} (M_w g + its bearing force at \
                             rest)",
                            naming.wheel(j)
                        ),
                        Causality::CalculatedParameter,
                        Variability::Fixed,
                    )
                    .unit("N", Some("kN")),
                )
            })
            .collect();
        let speed = table.input(&SPEED, None, defaults.speed);
        let acceleration = table.input(&ACCELERATION, None, defaults.acceleration);
        let slips = defaults.wheel_slips();
        let slip = (1..=wheel_count)
            .map(|j| {
                let place = Place::wheel(j, naming.wheel(j));
                table.input_at(&SLIP_VELOCITY, &place, slips[j - 1])
            })
            .collect();
        let wheels = (1..=wheel_count)
            .map(|j| table.outputs_at(WHEEL_OUTPUTS, &Place::wheel(j, naming.wheel(j))))
            .collect();
        let (cars, bogies) = body_outputs(&mut table, &defaults, "");
        let monitor = table.outputs(MONITOR, None);
        // The real track (MODEL.md "Real track", "Support defects"), after every earlier
        // variable.
        table.extend(real_track::profile_variables());
        table.extend(real_track::defect_variables());
        table.extend(real_track::polygon_variables(wheel_count, |j| {
            naming.wheel(j)
        }));
        let rail_profile = (1..=wheel_count)
            .map(|j| {
                let place = Place::wheel(j, naming.wheel(j));
                table.outputs_at(real_track::RAIL_PROFILE_OUTPUTS, &place)
            })
            .collect();
        let detector = detector::push_variables(&mut table);
        let mut fmu = super::fmu_description(
            model_identifier,
            description,
            table.into_variables(),
            0,
            documentation,
        );
        fmu.default_experiment.stop_time = WagonScenario::W1.duration();
        ConsistTrack {
            description: fmu,
            layout: Layout {
                static_load,
                speed,
                acceleration,
                slip,
                wheels,
                cars,
                bogies,
                monitor,
                rail_profile,
                detector,
            },
            defaults,
        }
    }

    /// The parameters the host set, in the consist's structure.
    fn read(&self, values: &Values) -> Result<ConsistParameters, String> {
        let mut params = self.defaults.clone();
        read_cars(&self.defaults, values, &mut params)?;
        let mut globals = car_parameters(&self.defaults, 0);
        parameters::read_reals(CONTACT, values, &mut globals)?;
        parameters::read_reals(TRACK, values, &mut globals)?;
        parameters::read_reals(SOLVER, values, &mut globals)?;
        parameters::read_track_integers(values, &mut globals)?;
        parameters::read_solver_method(values, &mut globals)?;
        real_track::read_profile(values, &mut globals.track.profile)?;
        globals.track.defects = real_track::read_defects(values)?;
        params.track = globals.track;
        params.contact = globals.contact;
        params.solver = globals.solver;
        let layout = &self.layout;
        params.speed = values.real_at(layout.speed)?;
        // The acceleration at initialization is a constant one the equilibrium holds.
        params.acceleration = values.real_at(layout.acceleration)?;
        params.slip = layout
            .slip
            .iter()
            .map(|&index| values.real_at(index))
            .collect::<Result<_, _>>()?;
        Ok(params)
    }
}

/// Every car's `vehicle.*` parameters (`car[k].vehicle.*` in a consist of several cars), then
/// `vehicle.initialPosition`, the front wheel's, started at `defaults`.
pub(super) fn car_variables(defaults: &ConsistParameters) -> Vec<Variable> {
    let naming = Naming { params: defaults };
    let mut all = Vec::new();
    for (k, car) in defaults.consist.cars.iter().enumerate() {
        let name = |field: &str| naming.car_parameter(k, field);
        let own = VEHICLE.iter().filter(|p| p.name != INITIAL_POSITION);
        let mut variables =
            parameters::real_variables_named(own, &car_parameters(defaults, k), name);
        if let Some(body) = &car.wagon {
            let mass = naming.car_parameter(k, "vehicle.carBodyMass");
            for variable in variables.iter_mut().filter(|v| v.name == mass) {
                variable.description = WAGON_BODY_MASS.to_owned();
            }
            variables.extend(parameters::real_variables_named(WAGON_BODY, body, name));
        }
        all.extend(variables);
    }
    let initial_position = VEHICLE.iter().filter(|p| p.name == INITIAL_POSITION);
    all.extend(parameters::real_variables_named(
        initial_position,
        &car_parameters(defaults, 0),
        str::to_owned,
    ));
    all
}

/// Every wheel's `wheel[j].flat[m].*`, started at `defaults`.
pub(super) fn flat_variables(defaults: &ConsistParameters) -> Vec<Variable> {
    let naming = Naming { params: defaults };
    parameters::wheel_flat_variables(&defaults.consist.wheel_flats(), |j| naming.wheel(j))
}

/// Reads what `car_variables` and `flat_variables` declare into `params`' consist and
/// initial position (`defaults` gives the consist's structure).
pub(super) fn read_cars(
    defaults: &ConsistParameters,
    values: &Values,
    params: &mut ConsistParameters,
) -> Result<(), String> {
    let naming = Naming { params: defaults };
    for (k, car) in params.consist.cars.iter_mut().enumerate() {
        let name = |field: &str| naming.car_parameter(k, field);
        let mut own = car_parameters(defaults, k);
        let group = VEHICLE.iter().filter(|p| p.name != INITIAL_POSITION);
        parameters::read_reals_named(group, values, &mut own, name)?;
        car.vehicle = own.vehicle;
        if let Some(body) = &mut car.wagon {
            parameters::read_reals_named(WAGON_BODY, values, body, name)?;
        }
    }
    params.initial_position = values.real(INITIAL_POSITION)?;
    let flats = parameters::read_wheel_flats(values, defaults.consist.wheel_count())?;
    for car in &mut params.consist.cars {
        car.wheel_flats.clear();
    }
    let owners = params.consist.wheel_cars();
    for ((car, _), flats) in owners.iter().zip(flats) {
        if let Some(car) = params.consist.cars.get_mut(*car) {
            car.wheel_flats.push(flats);
        }
    }
    // The polygons of every wheel (MODEL.md "Real track"), the variables after every earlier.
    let polygons = real_track::read_polygons(values, defaults.consist.wheel_count())?;
    for car in &mut params.consist.cars {
        car.wheel_polygons.clear();
    }
    for ((car, _), polygons) in owners.into_iter().zip(polygons) {
        if let Some(car) = params.consist.cars.get_mut(car) {
            car.wheel_polygons.push(polygons);
        }
    }
    Ok(())
}

/// Which wheel `j` (1-based) of `defaults`' consist is, for descriptions.
pub(super) fn wheel_words(defaults: &ConsistParameters, j: usize) -> String {
    Naming { params: defaults }.wheel(j)
}

/// The car body outputs of every car, then the outputs of every bogie; `datum` follows
/// "(downward)" in the displacements' descriptions.
pub(super) fn body_outputs(
    table: &mut Table,
    defaults: &ConsistParameters,
    datum: &str,
) -> (Vec<OutputBlock<CarOutputs>>, Vec<OutputBlock<BogieOutputs>>) {
    let naming = Naming { params: defaults };
    let cars = (0..defaults.consist.cars.len())
        .map(|k| {
            let place = if naming.several_cars() {
                Place {
                    prefix: format!("car[{}].", k + 1),
                    number: k + 1,
                    which: format!(", car {}", k + 1),
                }
            } else {
                Place::global()
            };
            table.outputs_at(CAR_OUTPUTS, &place)
        })
        .collect();
    let bogies = (1..=defaults.consist.bogie_count())
        .map(|i| {
            let place = Place {
                prefix: format!("bogie[{i}]."),
                number: i,
                which: naming.bogie(i),
            };
            table.outputs_at(BOGIE_OUTPUTS, &place)
        })
        .collect();
    if !datum.is_empty() {
        table.amend_descriptions(|variable| {
            let bogie = variable.name.starts_with("bogie[");
            if variable.name.ends_with("carBody.displacement")
                || (bogie && variable.name.ends_with(".displacement"))
            {
                variable.description = format!("{}{datum}", variable.description);
            }
        });
    }
    (cars, bogies)
}

/// `track.sleeperCount`, `track.modeCount`, `track.travelling` started at the consist's.
pub(super) fn track_integer_variables(defaults: &ConsistParameters) -> Vec<Variable> {
    let mut variables = parameters::track_integer_variables();
    let counts = [
        ("track.sleeperCount", defaults.track.sleeper_count),
        ("track.modeCount", defaults.track.mode_count),
    ];
    for variable in &mut variables {
        if let Some(&(_, count)) = counts.iter().find(|(name, _)| *name == variable.name) {
            let start = i32::try_from(count).unwrap_or(i32::MAX);
            *variable = variable.clone().start_integer(start);
        } else if variable.name == "track.travelling" {
            *variable = variable.clone().start_boolean(defaults.track.travelling);
        }
    }
    variables
}

impl FmuAdapter for ConsistTrack {
    fn description(&self) -> &FmuDescription {
        &self.description
    }

    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String> {
        let params = self.read(values)?;
        let mut model = Monolithic::with_consist(&params).map_err(|e| e.to_string())?;
        let monitor = Monitor::new(values, self.layout.monitor, |sleeper| {
            model.sleeper_probe(sleeper)
        })?;
        let mut detector = DetectorSite::new(values, self.layout.detector, |site| {
            model.detector_probe(site)
        })?;
        detector.update(|probe| model.detector_readings(probe));
        Ok(Box::new(ConsistTrackSimulation {
            static_loads: model.consist_static_loads(),
            model,
            monitor,
            detector,
            start_time,
            layout: self.layout.clone(),
            stopped: None,
        }))
    }
}

#[derive(Clone)]
struct ConsistTrackSimulation {
    model: Monolithic,
    monitor: Monitor,
    detector: DetectorSite,
    /// Every wheel's load at rest (the calculated parameters).
    static_loads: Vec<f64>,
    /// The model's clock starts at 0 at the FMU's start time.
    start_time: f64,
    layout: Layout,
    /// Where the last step stopped short (the end of a fixed rail).
    stopped: Option<DomainEnd>,
}

impl Simulation for ConsistTrackSimulation {
    fn do_step(&mut self, inputs: &Inputs, time: f64, step: f64) -> Result<(), String> {
        let l = &self.layout;
        let motion = ConsistMotion {
            speed: input_signal(inputs, l.speed)?,
            acceleration: input_signal(inputs, l.acceleration)?,
            slip: l
                .slip
                .iter()
                .map(|&index| input_signal(inputs, index))
                .collect::<Result<_, _>>()?,
        };
        let end = time + step - self.start_time;
        let advanced = self
            .model
            .advance_consist(end, &motion)
            .map_err(|e| e.to_string())?;
        self.model.refresh_probe(self.monitor.probe_mut());
        self.detector
            .update(|probe| self.model.detector_readings(probe));
        self.stopped = advanced.stop_reason().map(|reason| DomainEnd {
            time: self.model.time() + self.start_time,
            reason,
        });
        Ok(())
    }

    fn domain_end(&self) -> Option<DomainEnd> {
        self.stopped.clone()
    }

    fn clone_box(&self) -> Box<dyn Simulation> {
        Box::new(self.clone())
    }

    fn dynamic_state(&self) -> Vec<f64> {
        self.model.dynamic_state()
    }

    fn restore_dynamic_state(&mut self, state: &[f64]) -> Result<(), String> {
        self.model
            .restore_dynamic_state(state)
            .map_err(|e| e.to_string())?;
        self.model.refresh_probe(self.monitor.probe_mut());
        self.detector
            .update(|probe| self.model.detector_readings(probe));
        Ok(())
    }

    fn write_outputs(&self, values: &mut Values) {
        let outputs = self.model.consist_outputs();
        let l = &self.layout;
        for (block, wheel) in l.wheels.iter().zip(&outputs.wheels) {
            block.write(values, wheel);
        }
        for (block, wheel) in l.rail_profile.iter().zip(&outputs.wheels) {
            block.write(values, wheel);
        }
        for (block, car) in l.cars.iter().zip(&outputs.cars) {
            block.write(values, car);
        }
        for (block, bogie) in l.bogies.iter().zip(&outputs.bogies) {
            block.write(values, bogie);
        }
        for (&index, &load) in l.static_load.iter().zip(&self.static_loads) {
            let _ = values.set_real_at(index, load);
        }
        let response = self.model.sleeper_response(self.monitor.probe());
        self.monitor.write(values, &response);
        self.detector.write(values);
    }
}

/// WagonTrack.fmu: one wagon of MODEL.md's defaults on the track, started at check value W1's
/// setup on a travelling window.
pub struct WagonTrack;

fn wagon_track() -> &'static ConsistTrack {
    static FMU: OnceLock<ConsistTrack> = OnceLock::new();
    FMU.get_or_init(|| {
        ConsistTrack::new(
            "WagonTrack",
            "Freight wagon (10-DOF pitch-plane car body on two bogies, four wheels) on a \
             ballasted track with wheel flats: vehicle, track and Hertz contact in one FMU",
            documentation::wagon_track(),
            ConsistParameters::default(),
        )
    })
}

impl FmuAdapter for WagonTrack {
    fn description(&self) -> &FmuDescription {
        wagon_track().description()
    }

    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String> {
        wagon_track().initialize(values, start_time)
    }
}
