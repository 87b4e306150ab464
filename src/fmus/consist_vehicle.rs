//! The vehicle side of a consist's split pair: Wagon.fmu (one wagon, four wheels) and the
//! vehicle of any consist, on its own. Inputs: every wheel's contact force, the speed, the
//! acceleration and the slip velocities; outputs: tread displacements (from the vehicle's
//! static equilibrium), wheel positions and the bodies' motion. No output reacts to an input in
//! the same instant, as for Vehicle.fmu.

use std::sync::OnceLock;

use super::consist_track::{body_outputs, car_variables, flat_variables, read_cars, wheel_words};
use super::documentation;
use super::parameters::{self, SOLVER};
use super::vehicle::{CONTACT_FORCE, WHEEL_OUTPUTS};
use super::{input_signal, OutputBlock, Place, Table, ACCELERATION, SLIP_VELOCITY, SPEED};
use crate::fmi::{
    Causality, FmuAdapter, FmuDescription, Inputs, Simulation, Values, Variability, Variable,
};
use crate::model::consist::ConsistVehicle as ConsistEquations;
use crate::model::defects::WheelProfile;
use crate::model::split::VehicleSubsystem;
use crate::model::{
    BogieOutputs, CarOutputs, ConsistMotion, ConsistParameters, VehicleWheelOutputs, WagonScenario,
};

/// Where the inputs and outputs sit in the table (value references).
#[derive(Clone)]
struct Layout {
    static_load: Vec<usize>,
    contact: Vec<usize>,
    speed: usize,
    acceleration: usize,
    slip: Vec<usize>,
    wheels: Vec<OutputBlock<VehicleWheelOutputs>>,
    cars: Vec<OutputBlock<CarOutputs>>,
    bogies: Vec<OutputBlock<BogieOutputs>>,
}

/// The vehicle-side FMU of one consist.
pub struct ConsistVehicle {
    description: FmuDescription,
    layout: Layout,
    defaults: ConsistParameters,
}

impl ConsistVehicle {
    pub fn new(
        model_identifier: &str,
        description: &str,
        documentation: String,
        defaults: ConsistParameters,
    ) -> ConsistVehicle {
        let wheel_count = defaults.consist.wheel_count();
        let loads = ConsistEquations::new(&defaults.consist).static_wheel_loads(0.0);
        let mut table = Table::default();
        table.extend(car_variables(&defaults));
        table.extend(flat_variables(&defaults));
        let solver = super::consist_track::car_parameters(&defaults, 0);
        table.extend(parameters::real_variables_named(
            SOLVER,
            &solver,
            str::to_owned,
        ));
        let static_load = (1..=wheel_count)
            .map(|j| {
                table.push(
                    Variable::real(
                        super::wheel_name(j, "staticLoad"),
                        format!(
                            "Static wheel load of wheel {j}, {} (M_w g + its bearing force at \
                             rest)",
                            wheel_words(&defaults, j)
                        ),
                        Causality::CalculatedParameter,
                        Variability::Fixed,
                    )
                    .unit("N", Some("kN")),
                )
            })
            .collect();
        let place = |j: usize| Place::wheel(j, wheel_words(&defaults, j));
        let contact = (1..=wheel_count)
            .map(|j| table.input_at(&CONTACT_FORCE, &place(j), loads[j - 1]))
            .collect();
        let speed = table.input(&SPEED, None, defaults.speed);
        let acceleration = table.input(&ACCELERATION, None, defaults.acceleration);
        let slips = defaults.wheel_slips();
        let slip = (1..=wheel_count)
            .map(|j| table.input_at(&SLIP_VELOCITY, &place(j), slips[j - 1]))
            .collect();
        let wheels = (1..=wheel_count)
            .map(|j| table.outputs_at(WHEEL_OUTPUTS, &place(j)))
            .collect();
        let (cars, bogies) = body_outputs(&mut table, &defaults, ", in the vehicle datum");
        let mut fmu = super::fmu_description(
            model_identifier,
            description,
            table.into_variables(),
            1,
            documentation,
        );
        fmu.default_experiment.stop_time = WagonScenario::W1.duration();
        ConsistVehicle {
            description: fmu,
            layout: Layout {
                static_load,
                contact,
                speed,
                acceleration,
                slip,
                wheels,
                cars,
                bogies,
            },
            defaults,
        }
    }
}

impl FmuAdapter for ConsistVehicle {
    fn description(&self) -> &FmuDescription {
        &self.description
    }

    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String> {
        let mut params = self.defaults.clone();
        read_cars(&self.defaults, values, &mut params)?;
        let mut solver = super::consist_track::car_parameters(&params, 0);
        parameters::read_reals(SOLVER, values, &mut solver)?;
        let layout = &self.layout;
        let slips = layout
            .slip
            .iter()
            .map(|&index| values.real_at(index))
            .collect::<Result<Vec<_>, _>>()?;
        // The acceleration at initialization is a constant one the equilibrium holds.
        let motion = ConsistMotion::held(
            values.real_at(layout.speed)?,
            values.real_at(layout.acceleration)?,
            &slips,
        );
        // Datum: the static equilibrium with the treads at 0, i.e. the wheel centres at the
        // defect depth under them at t = 0.
        let consist = &params.consist;
        let centres: Vec<f64> = consist
            .wheel_cars()
            .into_iter()
            .map(|(car, j)| {
                let car = &consist.cars[car];
                WheelProfile::new(car.flats(j), car.vehicle.wheel_radius).depth(0.0)
            })
            .collect();
        let model = VehicleSubsystem::with_consist(
            consist,
            params.initial_position,
            &motion,
            solver.solver.max_step,
            &centres,
            &vec![0.0; centres.len()],
        )
        .map_err(|e| e.to_string())?;
        Ok(Box::new(ConsistVehicleSimulation {
            model,
            start_time,
            layout: layout.clone(),
        }))
    }
}

#[derive(Clone)]
struct ConsistVehicleSimulation {
    model: VehicleSubsystem,
    start_time: f64,
    layout: Layout,
}

impl Simulation for ConsistVehicleSimulation {
    fn do_step(&mut self, inputs: &Inputs, time: f64, step: f64) -> Result<(), String> {
        let l = &self.layout;
        let signals = |indices: &[usize]| {
            indices
                .iter()
                .map(|&index| input_signal(inputs, index))
                .collect::<Result<Vec<_>, _>>()
        };
        let contact = signals(&l.contact)?;
        let motion = ConsistMotion {
            speed: input_signal(inputs, l.speed)?,
            acceleration: input_signal(inputs, l.acceleration)?,
            slip: signals(&l.slip)?,
        };
        self.model
            .advance_consist(time + step - self.start_time, contact, &motion)
            .map_err(|e| e.to_string())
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
            .map_err(|e| e.to_string())
    }

    fn write_outputs(&self, values: &mut Values) {
        let outputs = self.model.consist_outputs();
        let l = &self.layout;
        for (block, wheel) in l.wheels.iter().zip(&outputs.wheels) {
            block.write(values, wheel);
        }
        for (block, car) in l.cars.iter().zip(&outputs.cars) {
            block.write(values, car);
        }
        for (block, bogie) in l.bogies.iter().zip(&outputs.bogies) {
            block.write(values, bogie);
        }
        for (&index, &load) in l.static_load.iter().zip(self.model.consist_static_loads()) {
            super::publish(values, index, load);
        }
    }

    /// Tread velocity `ẇ_wj − v·dr_j/ds` and wheel speed.
    fn output_derivative(&self, index: usize, order: i32) -> Result<f64, String> {
        let wheels = self.model.consist_wheel_outputs();
        super::output_rate(
            &self.layout.wheels,
            |j| wheels.get(j).copied().unwrap_or_default(),
            index,
            order,
            "wheel[j].treadDisplacement and wheel[j].position",
        )
    }
}

/// Wagon.fmu: the vehicle side of WagonTrack.fmu's split pair (one wagon of MODEL.md's
/// defaults), to be coupled to Track4.fmu or to another track model.
pub struct Wagon;

fn wagon() -> &'static ConsistVehicle {
    static FMU: OnceLock<ConsistVehicle> = OnceLock::new();
    FMU.get_or_init(|| {
        ConsistVehicle::new(
            "Wagon",
            "Freight wagon (10-DOF pitch-plane car body on two bogies, four wheels) with wheel \
             flats on its own: takes contact forces and speed, gives tread displacements and \
             wheel positions",
            documentation::wagon(),
            ConsistParameters::default(),
        )
    })
}

impl FmuAdapter for Wagon {
    fn description(&self) -> &FmuDescription {
        wagon().description()
    }

    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String> {
        wagon().initialize(values, start_time)
    }
}
