//! Vehicle.fmu: the 5-DOF vehicle on its own. Inputs: contact forces and speed; outputs: tread
//! displacements (from the vehicle's static equilibrium), wheel positions and the vehicle's
//! motion. No output reacts to an input in the same instant.

use std::sync::OnceLock;

use super::documentation;
use super::parameters::{self, SOLVER, VEHICLE};
use super::real_track;
use super::{Input, Output, OutputBlock, Table, ACCELERATION, SLIP_VELOCITY, SPEED};
use crate::fmi::{
    Causality, FmuAdapter, FmuDescription, Inputs, Simulation, Values, Variability, Variable,
};
use crate::model::defects::consist_wheel_profiles;
use crate::model::params::Consist;
use crate::model::split::VehicleSubsystem;
use crate::model::vehicle::Vehicle as VehicleEquations;
use crate::model::{BodyOutputs, ConsistMotion, Motion, Parameters, VehicleWheelOutputs};

pub struct Vehicle;

/// `wheel[j].contactForce`, the input from the track.
pub(super) const CONTACT_FORCE: Input = Input {
    name: "contactForce",
    description: "Total wheel-rail contact force on wheel {j}, static part included",
    unit: "N",
    display_unit: Some("kN"),
    min: None,
};

/// Per-wheel outputs (`wheel[j].*`); the tread displacement and the position have a rate.
pub(super) const WHEEL_OUTPUTS: &[Output<VehicleWheelOutputs>] = &[
    Output {
        name: "treadDisplacement",
        description: "Tread displacement: wheel centre minus defect depth at the contact point \
                      (downward), 0 in the static equilibrium at t = 0, {which} wheel",
        unit: "m",
        display_unit: Some("mm"),
        value: |w| w.tread_displacement,
        rate: Some(|w| w.tread_velocity),
        depends_on: &[],
    },
    Output {
        name: "position",
        description: "Position of the wheel along the rail x_j, {which} wheel",
        unit: "m",
        display_unit: None,
        value: |w| w.position,
        rate: Some(|w| w.speed),
        depends_on: &[],
    },
    Output {
        name: "displacement",
        description: "Wheel centre displacement (downward), in the vehicle datum where the \
                      treads are 0 in the static equilibrium at t = 0, {which} wheel",
        unit: "m",
        display_unit: Some("mm"),
        value: |w| w.displacement,
        rate: None,
        depends_on: &[],
    },
    Output {
        name: "flatDepth",
        description: "Defect depth at the contact point r_j(s), {which} wheel",
        unit: "m",
        display_unit: Some("mm"),
        value: |w| w.flat_depth,
        rate: None,
        depends_on: &[],
    },
    Output {
        name: "bearingForce",
        description: "Primary suspension (bearing) force, compression positive, {which} wheel",
        unit: "N",
        display_unit: Some("kN"),
        value: |w| w.bearing_force,
        rate: None,
        depends_on: &[],
    },
    Output {
        name: "rolledDistance",
        description: "Rolled distance s_j of the wheel (the integral of speed - slipVelocity), \
                      {which} wheel",
        unit: "m",
        display_unit: None,
        value: |w| w.rolled_distance,
        rate: None,
        depends_on: &[],
    },
];

/// Where the inputs and outputs sit in the table (value references).
#[derive(Clone, Copy)]
struct Layout {
    static_load: [usize; 2],
    contact: [usize; 2],
    speed: usize,
    acceleration: usize,
    slip: [usize; 2],
    wheels: [OutputBlock<VehicleWheelOutputs>; 2],
    body: OutputBlock<BodyOutputs>,
}

fn build() -> (FmuDescription, Layout) {
    let defaults = Parameters::default();
    let loads = VehicleEquations::new(&defaults.vehicle).static_wheel_loads(0.0);
    let mut table = Table::default();
    table.extend(parameters::real_variables(VEHICLE));
    table.extend(parameters::flat_variables());
    table.extend(parameters::real_variables(SOLVER));
    let static_load = [1, 2].map(|wheel| {
        table.push(
            Variable::real(
                super::wheel_name(wheel, "staticLoad"),
                format!("Static wheel load of wheel {wheel} (M_w g + its bearing force at rest)"),
                Causality::CalculatedParameter,
                Variability::Fixed,
            )
            .unit("N", Some("kN")),
        )
    });
    let contact = table.wheel_inputs(&CONTACT_FORCE, loads);
    let speed = table.input(&SPEED, None, defaults.speed);
    let acceleration = table.input(&ACCELERATION, None, defaults.acceleration);
    let slip = table.wheel_inputs(&SLIP_VELOCITY, defaults.slip);
    let wheels = table.wheel_outputs(WHEEL_OUTPUTS);
    let body = table.body_outputs(", in the vehicle datum");
    // Out-of-round wheels (MODEL.md "Real track"), after every earlier variable: a wheel's
    // polygons are in its tread displacement, as its flats are.
    table.extend(real_track::polygon_variables(2, |wheel| {
        if wheel == 1 { "front" } else { "rear" }.to_owned()
    }));
    let description = super::fmu_description(
        "Vehicle",
        "Freight car, 5-DOF pitch-plane quarter car with wheel flats: takes contact \
                      forces and speed, gives tread displacements and wheel positions",
        table.into_variables(),
        1,
        documentation::vehicle(),
    );
    let layout = Layout {
        static_load,
        contact,
        speed,
        acceleration,
        slip,
        wheels,
        body,
    };
    (description, layout)
}

static DESCRIPTION: OnceLock<(FmuDescription, Layout)> = OnceLock::new();

fn described() -> &'static (FmuDescription, Layout) {
    DESCRIPTION.get_or_init(build)
}

impl FmuAdapter for Vehicle {
    fn description(&self) -> &FmuDescription {
        &described().0
    }

    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String> {
        let layout = described().1;
        let mut params = Parameters::default();
        parameters::read_reals(VEHICLE, values, &mut params)?;
        parameters::read_reals(SOLVER, values, &mut params)?;
        parameters::read_flats(values, &mut params)?;
        // The acceleration at initialization is a constant one the equilibrium holds.
        let motion = Motion::held([
            values.real_at(layout.speed)?,
            values.real_at(layout.acceleration)?,
            values.real_at(layout.slip[0])?,
            values.real_at(layout.slip[1])?,
        ]);
        let polygons = real_track::read_polygons(values, 2)?;
        let polygons = [0, 1].map(|j| polygons.get(j).cloned().unwrap_or_default());
        let consist =
            Consist::quarter_car(&params.vehicle, &params.wheel_flats).with_polygons(&polygons);
        // Datum: the static equilibrium with the treads at 0, i.e. the wheel centres at the
        // defect depth (flats and polygons) under them at t = 0.
        let centres: Vec<f64> = consist_wheel_profiles(&consist)
            .map_err(|e| e.to_string())?
            .iter()
            .map(|profile| profile.depth(0.0))
            .collect();
        let model = if polygons.iter().all(Vec::is_empty) {
            VehicleSubsystem::with_motion(
                &params.vehicle,
                &params.wheel_flats,
                motion,
                params.solver.max_step,
                [centres[0], centres[1]],
                [0.0; 2],
            )
        } else {
            VehicleSubsystem::with_consist(
                &consist,
                params.vehicle.initial_position,
                &ConsistMotion::from(motion),
                params.solver.max_step,
                &centres,
                &[0.0; 2],
            )
        }
        .map_err(|e| e.to_string())?;
        Ok(Box::new(VehicleSimulation {
            model,
            start_time,
            layout,
        }))
    }
}

#[derive(Clone)]
struct VehicleSimulation {
    model: VehicleSubsystem,
    start_time: f64,
    layout: Layout,
}

impl Simulation for VehicleSimulation {
    fn do_step(&mut self, inputs: &Inputs, time: f64, step: f64) -> Result<(), String> {
        let contact = [
            super::input_signal(inputs, self.layout.contact[0])?,
            super::input_signal(inputs, self.layout.contact[1])?,
        ];
        let l = &self.layout;
        let motion = super::motion_signal(inputs, l.speed, l.acceleration, l.slip)?;
        self.model
            .advance_with(time + step - self.start_time, contact, motion)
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
        let wheels = self.model.wheel_outputs();
        let loads = self.model.static_wheel_loads();
        for j in 0..2 {
            self.layout.wheels[j].write(values, &wheels[j]);
            super::publish(values, self.layout.static_load[j], loads[j]);
        }
        self.layout.body.write(values, &self.model.body());
    }

    /// Tread velocity `ẇ_wj − v·dr_j/ds` and wheel speed.
    fn output_derivative(&self, index: usize, order: i32) -> Result<f64, String> {
        let wheels = self.model.wheel_outputs();
        super::output_rate(
            &self.layout.wheels,
            |j| wheels[j],
            index,
            order,
            "wheel[j].treadDisplacement and wheel[j].position",
        )
    }
}
