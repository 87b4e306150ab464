//! The scenarios of MODEL.md ("Scenarios"): parameters and run length.

use super::params::{
    Car, Consist, ConsistParameters, ContactParams, Flat, Parameters, SolverParams, TrackParams,
    VehicleParams, GRAVITY,
};
use serde::{Deserialize, Serialize};

/// A named scenario of MODEL.md.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Scenario {
    /// Table 1, 70 km/h, rear flat 0.4 mm × 52 mm centred above sleeper 22.
    S1,
    /// S1 with a static wheel load of 82 kN.
    S2,
    /// S1 with a static wheel load of 63 kN.
    S3,
    /// Table 1, 27 km/h, front flat 1 mm × 52.8 mm at s₀ = 0.5 m, 0.25 s.
    S4,
}

/// Car body mass giving a static wheel load `load` (MODEL.md Table 1 note):
/// `M_c = 2(W/g − M_w) − M_t`.
pub fn car_body_mass_for_wheel_load(load: f64, wheel_mass: f64, bogie_mass: f64) -> f64 {
    2.0 * (load / GRAVITY - wheel_mass) - bogie_mass
}

const KMH: f64 = 1.0 / 3.6;

impl Scenario {
    pub const ALL: [Scenario; 4] = [Scenario::S1, Scenario::S2, Scenario::S3, Scenario::S4];

    pub fn name(self) -> &'static str {
        match self {
            Scenario::S1 => "S1",
            Scenario::S2 => "S2",
            Scenario::S3 => "S3",
            Scenario::S4 => "S4",
        }
    }

    pub fn from_name(name: &str) -> Option<Scenario> {
        Scenario::ALL
            .into_iter()
            .find(|s| s.name().eq_ignore_ascii_case(name))
    }

    pub fn parameters(self) -> Parameters {
        let mut vehicle = VehicleParams::default();
        let track = TrackParams::default();
        match self {
            Scenario::S1 | Scenario::S2 | Scenario::S3 => {
                if let Some(load) = match self {
                    Scenario::S2 => Some(82e3),
                    Scenario::S3 => Some(63e3),
                    _ => None,
                } {
                    vehicle.car_body_mass =
                        car_body_mass_for_wheel_load(load, vehicle.wheel_mass, vehicle.bogie_mass);
                }
                let length = 0.052;
                let sleeper_22 = 22.0 * track.sleeper_spacing;
                let rear_start = vehicle.initial_position - vehicle.wheelbase();
                // The flat's centre meets the rail above sleeper 22.
                let position = (sleeper_22 - rear_start - length / 2.0)
                    .rem_euclid(vehicle.wheel_circumference());
                Parameters {
                    vehicle,
                    track,
                    contact: ContactParams::default(),
                    wheel_flats: [
                        vec![],
                        vec![Flat {
                            depth: 0.4e-3,
                            length,
                            position,
                        }],
                    ],
                    wheel_polygons: Default::default(),
                    speed: 70.0 * KMH,
                    acceleration: 0.0,
                    slip: [0.0; 2],
                    solver: SolverParams::default(),
                }
            }
            Scenario::S4 => Parameters {
                vehicle,
                track,
                contact: ContactParams::default(),
                wheel_flats: [
                    vec![Flat {
                        depth: 1e-3,
                        length: 0.0528,
                        position: 0.5,
                    }],
                    vec![],
                ],
                wheel_polygons: Default::default(),
                speed: 27.0 * KMH,
                acceleration: 0.0,
                slip: [0.0; 2],
                solver: SolverParams::default(),
            },
        }
    }

    /// Simulated time of the scenario (s).
    pub fn duration(self) -> f64 {
        match self {
            Scenario::S4 => 0.25,
            _ => {
                let p = self.parameters();
                // Until the rear wheel is 1.5 m past sleeper 22.
                let rear_end = 22.0 * p.track.sleeper_spacing + 1.5;
                let rear_start = p.vehicle.initial_position - p.vehicle.wheelbase();
                (rear_end - rear_start) / p.speed
            }
        }
    }
}

impl Default for Parameters {
    /// Table 1 with scenario S1.
    fn default() -> Self {
        Scenario::S1.parameters()
    }
}

/// The wagon check values of MODEL.md ("Wagons and real track", on a fixed rail).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum WagonScenario {
    /// One wagon, N = K = 150, front wheel at 30 m, 27 km/h, S4's flat on wheel 1, 0.25 s.
    W1,
    /// Three wagons, N = K = 200, front wheel at 80 m, 70 km/h, a 0.4 mm × 52 mm flat on
    /// wheel 7 at s₀ = 1.0 m, 0.3 s.
    W2,
}

impl WagonScenario {
    pub fn name(self) -> &'static str {
        match self {
            WagonScenario::W1 => "W1",
            WagonScenario::W2 => "W2",
        }
    }

    /// The parameters of MODEL.md's check value, on the fixed rail it was computed on.
    pub fn parameters(self) -> ConsistParameters {
        let mut track = TrackParams {
            travelling: false,
            ..TrackParams::default()
        };
        match self {
            WagonScenario::W1 => {
                track.sleeper_count = 150;
                track.mode_count = 150;
                let mut wagon = Car::wagon();
                let s4 = Scenario::S4.parameters();
                wagon.wheel_flats = vec![s4.wheel_flats[0].clone()];
                ConsistParameters {
                    consist: Consist { cars: vec![wagon] },
                    initial_position: 30.0,
                    track,
                    contact: ContactParams::default(),
                    speed: 27.0 * KMH,
                    acceleration: 0.0,
                    slip: Vec::new(),
                    solver: SolverParams::default(),
                }
            }
            WagonScenario::W2 => {
                track.sleeper_count = 200;
                track.mode_count = 200;
                let mut consist = Consist::repeated(&Car::wagon(), 3);
                // Wheel 7: car 2, its third wheel (bogie 2's leading wheel).
                consist.cars[1].wheel_flats = vec![
                    vec![],
                    vec![],
                    vec![Flat {
                        depth: 0.4e-3,
                        length: 0.052,
                        position: 1.0,
                    }],
                ];
                ConsistParameters {
                    consist,
                    initial_position: 80.0,
                    track,
                    contact: ContactParams::default(),
                    speed: 70.0 * KMH,
                    acceleration: 0.0,
                    slip: Vec::new(),
                    solver: SolverParams::default(),
                }
            }
        }
    }

    /// Simulated time of the check value (s).
    pub fn duration(self) -> f64 {
        match self {
            WagonScenario::W1 => 0.25,
            WagonScenario::W2 => 0.3,
        }
    }
}

impl Default for ConsistParameters {
    /// Check value W1's setup: one wagon of MODEL.md's defaults, its front wheel at 30 m on
    /// N = K = 150 (here a travelling window, the model's default), 27 km/h, S4's flat on
    /// wheel 1.
    fn default() -> Self {
        let mut params = WagonScenario::W1.parameters();
        params.track.travelling = true;
        params
    }
}
