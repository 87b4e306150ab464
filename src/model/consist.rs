//! A vehicle made of cars (MODEL.md "Wagons and trains"): the paper's quarter car on its own,
//! or wagons one behind the other, as one set of equations over every wheel.
//!
//! State layout: the cars front to rear, each its own block of displacements then rates (the
//! quarter car's 10 values of `vehicle`, a wagon's 20 of `wagon`). Wheels are numbered front to
//! rear over the consist; sums over wheels run in that order.

use std::borrow::Cow;

use super::guards::Watched;
use super::outputs::{BodyOutputs, BogieOutputs, CarOutputs};
use super::params::{Consist, VehicleParams};
use super::vehicle::{self, Vehicle, VEHICLE_STATES};
use super::wagon::{self, Wagon, WAGON_RATES, WAGON_STATES};

/// The equations of one car.
#[derive(Debug, Clone, PartialEq)]
pub enum CarEquations {
    QuarterCar(Vehicle),
    Wagon(Wagon),
}

impl CarEquations {
    fn state_len(&self) -> usize {
        match self {
            CarEquations::QuarterCar(_) => VEHICLE_STATES,
            CarEquations::Wagon(_) => WAGON_STATES,
        }
    }

    fn wheel_count(&self) -> usize {
        match self {
            CarEquations::QuarterCar(_) => 2,
            CarEquations::Wagon(_) => 4,
        }
    }

    /// The car's parameters of its bogies, wheels and suspension.
    pub fn params(&self) -> &VehicleParams {
        match self {
            CarEquations::QuarterCar(v) => &v.params,
            CarEquations::Wagon(w) => &w.params,
        }
    }

    /// Index of the car's wheel `j` in its own state (displacement).
    fn wheel_index(&self, j: usize) -> usize {
        match self {
            CarEquations::QuarterCar(_) => vehicle::WHEEL[j],
            CarEquations::Wagon(_) => wagon::WHEEL[j],
        }
    }
}

/// Every car of a consist and where its values sit in the vehicle state.
#[derive(Debug, Clone, PartialEq)]
pub struct ConsistVehicle {
    cars: Vec<CarEquations>,
    /// Where each car's block starts in the vehicle state (the blocks of the moving start).
    car_start: Vec<usize>,
    /// The first wheel of each car (over the consist).
    first_wheel: Vec<usize>,
    /// Index of each wheel's displacement in the vehicle state.
    wheel_index: Vec<usize>,
    /// Index of each wheel's rate in the vehicle state.
    wheel_rate_index: Vec<usize>,
    state_len: usize,
}

impl ConsistVehicle {
    /// The equations of `consist` (which must have passed `Consist::validate`).
    pub fn new(consist: &Consist) -> Self {
        let cars: Vec<CarEquations> = consist
            .cars
            .iter()
            .map(|car| match &car.wagon {
                None => CarEquations::QuarterCar(Vehicle::new(&car.vehicle)),
                Some(body) => CarEquations::Wagon(Wagon::new(&car.vehicle, body)),
            })
            .collect();
        let (mut car_start, mut first_wheel) = (Vec::new(), Vec::new());
        let (mut wheel_index, mut wheel_rate_index) = (Vec::new(), Vec::new());
        let (mut start, mut wheel) = (0, 0);
        for car in &cars {
            car_start.push(start);
            first_wheel.push(wheel);
            let half = car.state_len() / 2;
            for j in 0..car.wheel_count() {
                wheel_index.push(start + car.wheel_index(j));
                wheel_rate_index.push(start + half + car.wheel_index(j));
            }
            start += car.state_len();
            wheel += car.wheel_count();
        }
        ConsistVehicle {
            cars,
            car_start,
            first_wheel,
            wheel_index,
            wheel_rate_index,
            state_len: start,
        }
    }

    pub fn cars(&self) -> &[CarEquations] {
        &self.cars
    }

    /// Number of vehicle state values.
    pub fn state_len(&self) -> usize {
        self.state_len
    }

    pub fn wheel_count(&self) -> usize {
        self.wheel_index.len()
    }

    /// Where each car's block of displacements and rates starts in the vehicle state.
    pub fn car_starts(&self) -> &[usize] {
        &self.car_start
    }

    /// Index of wheel `j`'s displacement `w_wj` in the vehicle state.
    #[inline(always)]
    pub fn wheel_index(&self, wheel: usize) -> usize {
        self.wheel_index[wheel]
    }

    /// Index of wheel `j`'s rate in the vehicle state.
    pub fn wheel_rate_index(&self, wheel: usize) -> usize {
        self.wheel_rate_index[wheel]
    }

    /// Time derivative of the vehicle state under the contact forces `contact` (every wheel,
    /// front to rear) and a forward acceleration `acceleration` (m/s²).
    #[inline(always)]
    pub fn derivative(&self, state: &[f64], contact: &[f64], acceleration: f64, rate: &mut [f64]) {
        for (k, car) in self.cars.iter().enumerate() {
            let start = self.car_start[k];
            let len = car.state_len();
            let wheel = self.first_wheel[k];
            let (state, rate) = (&state[start..start + len], &mut rate[start..start + len]);
            match car {
                CarEquations::QuarterCar(v) => {
                    let forces = [contact[wheel], contact[wheel + 1]];
                    v.derivative(state, forces, v.pitch_moment(acceleration), rate);
                }
                CarEquations::Wagon(w) => {
                    w.derivative(state, &contact[wheel..wheel + 4], acceleration, rate)
                }
            }
        }
    }

    /// The primary suspension (bearing) force of every wheel into `bearing`.
    pub fn bearing_forces(&self, state: &[f64], bearing: &mut [f64]) {
        for (k, car) in self.cars.iter().enumerate() {
            let start = self.car_start[k];
            let wheel = self.first_wheel[k];
            let state = &state[start..start + car.state_len()];
            match car {
                CarEquations::QuarterCar(v) => {
                    let f = v.suspension_forces(state).bearing;
                    bearing[wheel..wheel + 2].copy_from_slice(&f);
                }
                CarEquations::Wagon(w) => {
                    let f = w.suspension_forces(state).bearing;
                    bearing[wheel..wheel + 4].copy_from_slice(&f);
                }
            }
        }
    }

    /// Static wheel loads of every wheel under a constant forward acceleration (m/s²).
    pub fn static_wheel_loads(&self, acceleration: f64) -> Vec<f64> {
        let mut loads = Vec::with_capacity(self.wheel_count());
        for car in &self.cars {
            match car {
                CarEquations::QuarterCar(v) => {
                    loads.extend_from_slice(&v.static_wheel_loads(acceleration))
                }
                CarEquations::Wagon(w) => {
                    loads.extend_from_slice(&w.static_wheel_loads(acceleration))
                }
            }
        }
        loads
    }

    /// Static vehicle state with the wheel centres at `wheel_centres` (every wheel) under a
    /// constant forward acceleration.
    pub fn static_state(&self, wheel_centres: &[f64], acceleration: f64) -> Vec<f64> {
        let mut state = Vec::with_capacity(self.state_len);
        for (k, car) in self.cars.iter().enumerate() {
            let wheel = self.first_wheel[k];
            match car {
                CarEquations::QuarterCar(v) => {
                    let centres = [wheel_centres[wheel], wheel_centres[wheel + 1]];
                    state.extend_from_slice(&v.static_state(centres, acceleration));
                }
                CarEquations::Wagon(w) => state.extend_from_slice(
                    &w.static_state(&wheel_centres[wheel..wheel + 4], acceleration),
                ),
            }
        }
        state
    }

    /// Sets the rates of a quasi-static start of the vehicle alone: the wheels move at
    /// `wheel_rates`, every bogie follows its wheels rigidly and every body its bogies.
    pub fn set_rigid_rates(&self, state: &mut [f64], wheel_rates: &[f64]) {
        for (k, car) in self.cars.iter().enumerate() {
            let start = self.car_start[k];
            let wheel = self.first_wheel[k];
            let p = car.params();
            let (lf, lr) = (p.front_wheel_distance, p.rear_wheel_distance);
            let bogie = |front: f64, rear: f64| {
                let pitch_rate = (front - rear) / (lf + lr);
                (front - lf * pitch_rate, pitch_rate)
            };
            match car {
                CarEquations::QuarterCar(_) => {
                    let rates = &mut state[start + vehicle::RATES..start + VEHICLE_STATES];
                    rates[vehicle::WHEEL[0]] = wheel_rates[wheel];
                    rates[vehicle::WHEEL[1]] = wheel_rates[wheel + 1];
                    let (bounce, pitch) = bogie(wheel_rates[wheel], wheel_rates[wheel + 1]);
                    rates[vehicle::PITCH] = pitch;
                    rates[vehicle::BOGIE] = bounce;
                    rates[vehicle::CAR_BODY] = bounce;
                }
                CarEquations::Wagon(w) => {
                    let rates = &mut state[start + WAGON_RATES..start + WAGON_STATES];
                    let mut pivots = [0.0; 2];
                    for i in 0..2 {
                        let (front, rear) =
                            (wheel_rates[wheel + 2 * i], wheel_rates[wheel + 2 * i + 1]);
                        rates[wagon::WHEEL[2 * i]] = front;
                        rates[wagon::WHEEL[2 * i + 1]] = rear;
                        let (bounce, pitch) = bogie(front, rear);
                        rates[wagon::BOGIE[i]] = bounce;
                        rates[wagon::PITCH[i]] = pitch;
                        pivots[i] = bounce;
                    }
                    rates[wagon::CAR_BODY_PITCH] =
                        (pivots[0] - pivots[1]) / w.body.bogie_centre_distance;
                    rates[wagon::CAR_BODY] = 0.5 * (pivots[0] + pivots[1]);
                }
            }
        }
    }

    /// The car bodies and bogies of a vehicle state, front to rear.
    pub fn body_outputs(&self, state: &[f64]) -> (Vec<CarOutputs>, Vec<BogieOutputs>) {
        let mut cars = Vec::with_capacity(self.cars.len());
        let mut bogies = Vec::with_capacity(2 * self.cars.len());
        for (k, car) in self.cars.iter().enumerate() {
            let state = &state[self.car_start[k]..];
            match car {
                CarEquations::QuarterCar(_) => {
                    let body = vehicle::body_outputs(state);
                    cars.push(CarOutputs {
                        car_body_displacement: body.car_body_displacement,
                        car_body_pitch: 0.0,
                    });
                    bogies.push(BogieOutputs {
                        bogie_displacement: body.bogie_displacement,
                        bogie_pitch: body.bogie_pitch,
                    });
                }
                CarEquations::Wagon(_) => {
                    cars.push(CarOutputs {
                        car_body_displacement: state[wagon::CAR_BODY],
                        car_body_pitch: state[wagon::CAR_BODY_PITCH],
                    });
                    for i in 0..2 {
                        bogies.push(BogieOutputs {
                            bogie_displacement: state[wagon::BOGIE[i]],
                            bogie_pitch: state[wagon::PITCH[i]],
                        });
                    }
                }
            }
        }
        (cars, bogies)
    }

    /// The first car's body and leading bogie (the quarter car's whole body).
    pub fn leading_body(&self, state: &[f64]) -> BodyOutputs {
        match self.cars.first() {
            Some(CarEquations::Wagon(_)) => BodyOutputs {
                car_body_displacement: state[wagon::CAR_BODY],
                bogie_displacement: state[wagon::BOGIE[0]],
                bogie_pitch: state[wagon::PITCH[0]],
            },
            _ => vehicle::body_outputs(state),
        }
    }

    /// The values watched for divergence: every wheel's displacement (the quarter car's with
    /// the names it always had).
    pub fn watched(&self) -> Vec<Watched<Cow<'static, str>>> {
        if let [CarEquations::QuarterCar(_)] = self.cars.as_slice() {
            return vehicle::WATCHED_WHEELS
                .iter()
                .map(|w| Watched {
                    index: w.index,
                    name: Cow::Borrowed(w.name),
                })
                .collect();
        }
        self.wheel_index
            .iter()
            .enumerate()
            .map(|(j, &index)| Watched {
                index,
                name: Cow::Owned(format!("wheel {}'s displacement", j + 1)),
            })
            .collect()
    }
}
