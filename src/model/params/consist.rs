//! Wagons and consists (MODEL.md "Wagons and trains"): the parameters of a vehicle made of cars,
//! where each car is the paper's quarter car or a wagon (a car body with bounce and pitch on two
//! of the paper's bogies), and the parameters of the coupled model with such a vehicle.
//!
//! Wheels are numbered front to rear over the whole consist (car 1: wheels 1–4, car 2: 5–8, …;
//! the quarter car: 1 and 2). The front wheel of car k+1 is car k's `car_length` behind that of
//! car k.

use super::checks::{
    at_most, finite, non_negative_at_most, positive_at_most, reject, validate_acceleration,
    validate_on_track, ParameterError,
};
use super::contact::{validate_hertz_coefficient, ContactParams};
use super::flats::{validate_flats, Flat};
use super::polygons::{validate_polygons, Polygon};
use super::solver::SolverParams;
use super::track::TrackParams;
use super::vehicle::VehicleParams;
use serde::{Deserialize, Serialize};

/// Distance every wheel keeps from the window's rail supports when a window of
/// `Consist::smallest_sleeper_count` sleepers follows the consist (m): what the paper's bogie has
/// on the default window (100 sleepers of 0.6 m, wheelbase 1.25 m) when the window moves,
/// `(100·0.6 − 1.25)/2`. The window's accuracy (tests/model_window.rs) is tested with it.
pub const WINDOW_MARGIN: f64 = 29.375;

/// Largest car length, bogie centre distance (m): beyond any railway car.
const CAR_LENGTH_LIMIT: f64 = 100.0;

/// Largest car body pitch inertia (kg·m², the share on one rail).
const BODY_INERTIA_LIMIT: f64 = 1e9;

/// Most cars in one consist (the state and the cost grow with the wheels).
pub const MAX_CARS: usize = 200;

/// The car body of a wagon (MODEL.md "Wagons and trains"): what a wagon has beyond the
/// quarter car's parameters. The wagon's `VehicleParams::car_body_mass` is the whole body's
/// share on the rail (`M_c`, 38 800 kg by default: two of Table 1's quarter-car shares).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct WagonBody {
    /// `J_c`, the body's pitch inertia, its share on one rail (kg·m²).
    pub car_body_pitch_inertia: f64,
    /// `2 l_c`, the distance between the two bogie centres (m).
    pub bogie_centre_distance: f64,
    /// `L_car`, the car's length over couplers (m): the next car's front wheel is this far
    /// behind this car's front wheel.
    pub car_length: f64,
    /// `h_c`, the body's centre of mass above the axles (m): under an acceleration the body
    /// gets the pitch moment `M_β = −a M_c (h_c − h_p)`.
    #[serde(default)]
    pub centre_of_mass_height: f64,
}

impl Default for WagonBody {
    /// MODEL.md's defaults: `J_c = 8.28·10⁵ kg·m²` (a 16 m uniform body), `l_c = 6.1 m`,
    /// `L_car = 17.4 m`, `h_c = 0` (no load transfer).
    fn default() -> Self {
        WagonBody {
            car_body_pitch_inertia: 8.28e5,
            bogie_centre_distance: 12.2,
            car_length: 17.4,
            centre_of_mass_height: 0.0,
        }
    }
}

impl WagonBody {
    /// `l_c`: each bogie centre's distance from the body centre.
    pub fn half_bogie_distance(&self) -> f64 {
        0.5 * self.bogie_centre_distance
    }
}

/// One car of a consist: its bogie and body parameters, its kind and the flats of its wheels.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Car {
    /// The bogie(s), wheels and suspension, and the body's mass `M_c` (a quarter car's body
    /// share, or a wagon's whole body share on the rail). `initial_position` is not read: the
    /// consist places its cars (`ConsistParameters::initial_position`).
    pub vehicle: VehicleParams,
    /// `None`: the paper's quarter car (one bogie, two wheels); `Some`: a wagon with this body
    /// on two bogies (four wheels).
    #[serde(default)]
    pub wagon: Option<WagonBody>,
    /// Flats of each of the car's wheels, front to rear (fewer entries than wheels: the others
    /// are perfect).
    #[serde(default)]
    pub wheel_flats: Vec<Vec<Flat>>,
    /// Polygon orders of each of the car's wheels, front to rear (MODEL.md "Real track";
    /// fewer entries than wheels: the others are round).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub wheel_polygons: Vec<Vec<Polygon>>,
}

impl Car {
    /// The paper's quarter car.
    pub fn quarter_car(vehicle: VehicleParams) -> Self {
        Car {
            vehicle,
            wagon: None,
            wheel_flats: Vec::new(),
            wheel_polygons: Vec::new(),
        }
    }

    /// A wagon of MODEL.md's defaults: Table 1's bogies under a body of `M_c = 38 800 kg`,
    /// perfect wheels.
    pub fn wagon() -> Self {
        let vehicle = VehicleParams {
            car_body_mass: 38_800.0,
            ..VehicleParams::default()
        };
        Car {
            vehicle,
            wagon: Some(WagonBody::default()),
            wheel_flats: Vec::new(),
            wheel_polygons: Vec::new(),
        }
    }

    /// 2 for a quarter car, 4 for a wagon.
    pub fn wheel_count(&self) -> usize {
        2 * self.bogie_count()
    }

    /// 1 for a quarter car, 2 for a wagon.
    pub fn bogie_count(&self) -> usize {
        if self.wagon.is_some() {
            2
        } else {
            1
        }
    }

    /// Each wheel's distance behind the car's front wheel (m), front to rear.
    pub fn wheel_offsets(&self) -> Vec<f64> {
        let wheelbase = self.vehicle.wheelbase();
        match &self.wagon {
            None => vec![0.0, wheelbase],
            Some(body) => {
                let second = body.bogie_centre_distance;
                vec![0.0, wheelbase, second, second + wheelbase]
            }
        }
    }

    /// Distance from this car's front wheel to the next car's (m): the wagon's length over
    /// couplers (a quarter car has no next car).
    pub fn length(&self) -> f64 {
        self.wagon.as_ref().map_or(0.0, |body| body.car_length)
    }

    /// The flats of wheel `wheel` (0-based within the car).
    pub fn flats(&self, wheel: usize) -> &[Flat] {
        self.wheel_flats.get(wheel).map_or(&[], Vec::as_slice)
    }

    /// The polygon orders of wheel `wheel` (0-based within the car).
    pub fn polygons(&self, wheel: usize) -> &[Polygon] {
        self.wheel_polygons.get(wheel).map_or(&[], Vec::as_slice)
    }
}

/// A vehicle made of cars, front to rear (MODEL.md "Wagons and trains"). Either one quarter
/// car (the paper's model) or one or more wagons.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Consist {
    pub cars: Vec<Car>,
}

impl Consist {
    /// The paper's quarter car with flats on its front and rear wheel.
    pub fn quarter_car(vehicle: &VehicleParams, wheel_flats: &[Vec<Flat>; 2]) -> Self {
        let mut car = Car::quarter_car(vehicle.clone());
        car.wheel_flats = wheel_flats.to_vec();
        Consist { cars: vec![car] }
    }

    /// This consist with the quarter car's (or the first car's) wheels `0..2` out of round.
    pub fn with_polygons(mut self, wheel_polygons: &[Vec<Polygon>; 2]) -> Self {
        if let Some(car) = self.cars.first_mut() {
            if wheel_polygons.iter().any(|p| !p.is_empty()) {
                car.wheel_polygons = wheel_polygons.to_vec();
            }
        }
        self
    }

    /// `count` copies of `car`, one behind the other.
    pub fn repeated(car: &Car, count: usize) -> Self {
        Consist {
            cars: vec![car.clone(); count],
        }
    }

    /// Wheels over the whole consist.
    pub fn wheel_count(&self) -> usize {
        self.cars.iter().map(Car::wheel_count).sum()
    }

    /// Bogies over the whole consist.
    pub fn bogie_count(&self) -> usize {
        self.cars.iter().map(Car::bogie_count).sum()
    }

    /// Each wheel's distance behind the consist's front wheel (m), front to rear.
    pub fn wheel_offsets(&self) -> Vec<f64> {
        let mut offsets = Vec::with_capacity(self.wheel_count());
        let mut front = 0.0;
        for car in &self.cars {
            offsets.extend(car.wheel_offsets().into_iter().map(|d| front + d));
            front += car.length();
        }
        offsets
    }

    /// Distance from the first to the last wheel (m).
    pub fn span(&self) -> f64 {
        self.wheel_offsets().last().copied().unwrap_or(0.0)
    }

    /// The flats of every wheel, front to rear over the consist.
    pub fn wheel_flats(&self) -> Vec<Vec<Flat>> {
        self.cars
            .iter()
            .flat_map(|car| (0..car.wheel_count()).map(|j| car.flats(j).to_vec()))
            .collect()
    }

    /// The car of each wheel and the wheel's index within it.
    pub fn wheel_cars(&self) -> Vec<(usize, usize)> {
        self.cars
            .iter()
            .enumerate()
            .flat_map(|(k, car)| (0..car.wheel_count()).map(move |j| (k, j)))
            .collect()
    }

    /// The fewest sleepers of spacing `sleeper_spacing` (m) in a travelling window that holds
    /// every wheel with the margin the paper's bogie has on the default window
    /// (`WINDOW_MARGIN` from the outermost wheels to the rail supports when the window moves):
    /// `N·l_s ≥ span + 2·WINDOW_MARGIN`. 100 for the quarter car at 0.6 m.
    pub fn smallest_sleeper_count(&self, sleeper_spacing: f64) -> usize {
        let needed = (self.span() + 2.0 * WINDOW_MARGIN) / sleeper_spacing;
        // A count that is a whole number up to round-off is enough.
        (needed * (1.0 - 1e-12)).ceil().max(1.0) as usize
    }

    /// The name of parameter `name` of car `car` (0-based): `vehicle.X` for a consist of one
    /// car (the names of the FMUs of one car), `car[k].vehicle.X` otherwise.
    pub fn car_parameter(&self, car: usize, name: &str) -> String {
        if self.cars.len() == 1 {
            name.to_owned()
        } else {
            format!("car[{}].{name}", car + 1)
        }
    }

    /// Checks every car and the flats of every wheel (wheels numbered over the consist).
    pub fn validate(&self) -> Result<(), ParameterError> {
        if self.cars.is_empty() || self.cars.len() > MAX_CARS {
            return Err(reject(
                "consist.cars",
                format!(
                    "a consist has between 1 and {MAX_CARS} cars, got {}",
                    self.cars.len()
                ),
            ));
        }
        if self.cars.len() > 1 && self.cars.iter().any(|car| car.wagon.is_none()) {
            return Err(reject(
                "consist.cars",
                "a quarter car runs on its own: a consist of several cars is made of wagons",
            ));
        }
        let rename = |car: usize, error: ParameterError| ParameterError {
            parameter: self.car_parameter(car, &error.parameter),
            message: error.message,
        };
        let mut first_wheel = 0;
        for (k, car) in self.cars.iter().enumerate() {
            car.vehicle.validate().map_err(|e| rename(k, e))?;
            if let Some(body) = &car.wagon {
                validate_wagon_body(body, &car.vehicle).map_err(|e| rename(k, e))?;
            }
            if car.wheel_flats.len() > car.wheel_count() {
                return Err(reject(
                    self.car_parameter(k, "wheelFlats"),
                    format!(
                        "flats are given for {} wheels, the car has {}",
                        car.wheel_flats.len(),
                        car.wheel_count()
                    ),
                ));
            }
            if car.wheel_polygons.len() > car.wheel_count() {
                return Err(reject(
                    self.car_parameter(k, "wheelPolygons"),
                    format!(
                        "polygons are given for {} wheels, the car has {}",
                        car.wheel_polygons.len(),
                        car.wheel_count()
                    ),
                ));
            }
            let circumference = car.vehicle.wheel_circumference();
            for j in 0..car.wheel_count() {
                validate_flats(first_wheel + j + 1, car.flats(j), circumference)?;
                validate_polygons(
                    first_wheel + j + 1,
                    car.polygons(j),
                    car.vehicle.wheel_radius,
                )?;
            }
            first_wheel += car.wheel_count();
        }
        Ok(())
    }
}

/// A wagon's body against its bogies: plausible values, bogies that do not overlap, and a car
/// longer than its wheels.
fn validate_wagon_body(body: &WagonBody, vehicle: &VehicleParams) -> Result<(), ParameterError> {
    use super::limits::HEIGHT;
    positive_at_most(
        "vehicle.carBodyPitchInertia",
        body.car_body_pitch_inertia,
        BODY_INERTIA_LIMIT,
        "kg.m2",
    )?;
    positive_at_most(
        "vehicle.bogieCentreDistance",
        body.bogie_centre_distance,
        CAR_LENGTH_LIMIT,
        "m",
    )?;
    positive_at_most("vehicle.carLength", body.car_length, CAR_LENGTH_LIMIT, "m")?;
    non_negative_at_most(
        "vehicle.centreOfMassHeight",
        body.centre_of_mass_height,
        HEIGHT,
        "m",
    )?;
    let wheelbase = vehicle.wheelbase();
    if body.bogie_centre_distance <= wheelbase {
        return Err(reject(
            "vehicle.bogieCentreDistance",
            format!(
                "{} m between the bogie centres is not more than the wheelbase {wheelbase} m: \
                 the bogies would overlap",
                body.bogie_centre_distance
            ),
        ));
    }
    let wheels = body.bogie_centre_distance + wheelbase;
    if body.car_length <= wheels {
        return Err(reject(
            "vehicle.carLength",
            format!(
                "{} m is not more than the car's wheels span ({wheels} m from its first to its \
                 last wheel): the next car's front wheel would sit among this car's wheels",
                body.car_length
            ),
        ));
    }
    Ok(())
}

/// Everything the coupled model needs for a vehicle made of cars (MODEL.md "Wagons and
/// trains"). Its `Default` is check value W1's setup (one wagon of MODEL.md's defaults on
/// N = K = 150, front wheel at 30 m, 27 km/h, S4's flat on wheel 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct ConsistParameters {
    pub consist: Consist,
    /// `x_0`, the consist's front wheel (wheel 1) at t = 0 (m).
    pub initial_position: f64,
    pub track: TrackParams,
    pub contact: ContactParams,
    /// Speed at t = 0 (m/s), used for the quasi-static moving start.
    pub speed: f64,
    /// Forward acceleration at t = 0 (m/s²): the static equilibrium and the moving start hold
    /// the load transfer of a constant acceleration.
    #[serde(default)]
    pub acceleration: f64,
    /// Slip velocity `v − ω_j R` of each wheel at t = 0 (m/s), front to rear; empty: every
    /// wheel rolls.
    #[serde(default)]
    pub slip: Vec<f64>,
    pub solver: SolverParams,
}

impl ConsistParameters {
    /// The slip velocity of each wheel at t = 0 (zeros when `slip` is empty).
    pub fn wheel_slips(&self) -> Vec<f64> {
        if self.slip.is_empty() {
            vec![0.0; self.consist.wheel_count()]
        } else {
            self.slip.clone()
        }
    }

    /// Rejects any parameter set the model cannot run, naming the parameter: the consist, the
    /// track, the contact, the motion at t = 0, the solver, every wheel on the rail at t = 0,
    /// and a travelling window long enough to hold every wheel as it follows them.
    pub fn validate(&self) -> Result<(), ParameterError> {
        self.consist.validate()?;
        self.track.validate()?;
        validate_hertz_coefficient(self.contact.hertz_coefficient)?;
        finite("speed", self.speed)?;
        validate_acceleration(self.acceleration)?;
        let wheels = self.consist.wheel_count();
        if !self.slip.is_empty() && self.slip.len() != wheels {
            return Err(reject(
                "wheel.slipVelocity",
                format!(
                    "one slip velocity per wheel: the consist has {wheels} wheels, got {}",
                    self.slip.len()
                ),
            ));
        }
        for (j, slip) in self.slip.iter().enumerate() {
            let name = format!("wheel[{}].slipVelocity", j + 1);
            finite(&name, *slip)?;
            at_most(&name, slip.abs(), super::limits::SLIP_VELOCITY, "m/s")?;
        }
        self.solver.validate(&self.track)?;
        finite("vehicle.initialPosition", self.initial_position)?;
        let span = self.consist.span();
        self.validate_window(span)?;
        validate_on_track(
            "vehicle.initialPosition",
            self.initial_position,
            span,
            self.track.rail_length(),
        )
    }

    /// A travelling window follows the mean of the first and last wheel positions and moves by
    /// a bay when that is half a bay past its middle: it holds every wheel only if the wheels
    /// span less than `N·l_s`.
    fn validate_window(&self, span: f64) -> Result<(), ParameterError> {
        let track = &self.track;
        let length = track.sleeper_count as f64 * track.sleeper_spacing;
        if !track.travelling || span < length {
            return Ok(());
        }
        Err(reject(
            "track.sleeperCount",
            format!(
                "a travelling window of {} sleepers cannot hold this consist, whose wheels span \
                 {span} m: the window must be more than {span} m plus one bay long; use at \
                 least {} sleepers (the margins of the default window)",
                track.sleeper_count,
                self.consist.smallest_sleeper_count(track.sleeper_spacing)
            ),
        ))
    }
}
