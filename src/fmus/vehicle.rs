//! Vehicle.fmu: the 5-DOF vehicle on its own. Inputs: contact forces and speed; outputs: tread
//! displacements (from the vehicle's static equilibrium), wheel positions and the vehicle's
//! motion. No output reacts to an input in the same instant.

use std::sync::OnceLock;

use super::documentation;
use super::parameters::{self, SOLVER, VEHICLE};
use super::vehicle_track::{output, speed_input, wheel_output_name};
use crate::fmi::{
    Causality, FmuAdapter, FmuDescription, Inputs, Simulation, Values, Variability, Variable,
};
use crate::model::defects::WheelProfile;
use crate::model::split::VehicleSubsystem;
use crate::model::vehicle::Vehicle as VehicleEquations;
use crate::model::Parameters;

pub struct Vehicle;

const WHEEL_OUTPUTS: [(&str, &str, &str, Option<&str>); 5] = [
    ("treadDisplacement", "Tread displacement: wheel centre minus defect depth at the contact point (downward), 0 in the static equilibrium at t = 0", "m", Some("mm")),
    ("position", "Position of the wheel along the rail x_j", "m", None),
    ("displacement", "Wheel centre displacement (downward), in the vehicle datum where the treads are 0 in the static equilibrium at t = 0", "m", Some("mm")),
    ("flatDepth", "Defect depth at the contact point r_j(s)", "m", Some("mm")),
    ("bearingForce", "Primary suspension (bearing) force, compression positive", "N", Some("kN")),
];

const BODY_OUTPUTS: [(&str, &str, &str, Option<&str>); 3] = [
    (
        "carBody.displacement",
        "Car body displacement w_c (downward), in the vehicle datum",
        "m",
        Some("mm"),
    ),
    (
        "bogie.displacement",
        "Bogie displacement w_t (downward), in the vehicle datum",
        "m",
        Some("mm"),
    ),
    (
        "bogie.pitch",
        "Bogie pitch angle psi (positive lowers the front)",
        "rad",
        None,
    ),
];

fn build() -> FmuDescription {
    let defaults = Parameters::default();
    let loads = VehicleEquations::new(&defaults.vehicle).static_wheel_loads();
    let mut variables = Vec::new();
    variables.extend(parameters::real_variables(VEHICLE));
    variables.extend(parameters::flat_variables());
    variables.extend(parameters::real_variables(SOLVER));
    for wheel in 1..=2 {
        variables.push(
            Variable::real(
                wheel_output_name(wheel, "staticLoad"),
                format!("Static wheel load of wheel {wheel} (M_w g + its bearing force at rest)"),
                Causality::CalculatedParameter,
                Variability::Fixed,
            )
            .unit("N", Some("kN")),
        );
    }
    for wheel in 1..=2 {
        variables.push(
            Variable::real(
                wheel_output_name(wheel, "contactForce"),
                format!("Total wheel-rail contact force on wheel {wheel}, static part included"),
                Causality::Input,
                Variability::Continuous,
            )
            .unit("N", Some("kN"))
            .start(loads[wheel - 1]),
        );
    }
    variables.push(speed_input(defaults.speed));
    for wheel in 1..=2 {
        let which = if wheel == 1 { "front" } else { "rear" };
        for (field, description, unit, display) in WHEEL_OUTPUTS {
            variables.push(output(
                &wheel_output_name(wheel, field),
                &format!("{description}, {which} wheel"),
                unit,
                display,
            ));
        }
    }
    for (name, description, unit, display) in BODY_OUTPUTS {
        variables.push(output(name, description, unit, display));
    }
    super::fmu_description(
        "Vehicle",
        "Freight car, 5-DOF pitch-plane quarter car with wheel flats: takes contact \
                      forces and speed, gives tread displacements and wheel positions",
        variables,
        1,
        documentation::vehicle(),
    )
}

static DESCRIPTION: OnceLock<FmuDescription> = OnceLock::new();

impl FmuAdapter for Vehicle {
    fn description(&self) -> &FmuDescription {
        DESCRIPTION.get_or_init(build)
    }

    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String> {
        let mut params = Parameters::default();
        parameters::read_reals(VEHICLE, values, &mut params)?;
        parameters::read_reals(SOLVER, values, &mut params)?;
        parameters::read_flats(values, &mut params)?;
        let speed = values.real("speed")?;
        // Datum: the static equilibrium with the treads at 0, i.e. the wheel centres at the
        // defect depth under them at t = 0.
        let centres = [0, 1].map(|j| {
            WheelProfile::new(&params.wheel_flats[j], params.vehicle.wheel_radius).depth(0.0)
        });
        let model = VehicleSubsystem::new(
            &params.vehicle,
            &params.wheel_flats,
            speed,
            params.solver.max_step,
            centres,
            [0.0; 2],
        )
        .map_err(|e| e.to_string())?;
        let mut wheel_outputs = [[0; 5]; 2];
        for (wheel, indices) in wheel_outputs.iter_mut().enumerate() {
            for (slot, (field, ..)) in indices.iter_mut().zip(WHEEL_OUTPUTS) {
                *slot = values.index_of(&wheel_output_name(wheel + 1, field))?;
            }
        }
        let mut body_outputs = [0; 3];
        for (slot, (name, ..)) in body_outputs.iter_mut().zip(BODY_OUTPUTS) {
            *slot = values.index_of(name)?;
        }
        Ok(Box::new(VehicleSimulation {
            model,
            start_time,
            contact: [
                values.index_of("wheel[1].contactForce")?,
                values.index_of("wheel[2].contactForce")?,
            ],
            speed: values.index_of("speed")?,
            static_load: [
                values.index_of("wheel[1].staticLoad")?,
                values.index_of("wheel[2].staticLoad")?,
            ],
            wheel_outputs,
            body_outputs,
        }))
    }
}

#[derive(Clone)]
struct VehicleSimulation {
    model: VehicleSubsystem,
    start_time: f64,
    contact: [usize; 2],
    speed: usize,
    static_load: [usize; 2],
    wheel_outputs: [[usize; 5]; 2],
    body_outputs: [usize; 3],
}

impl Simulation for VehicleSimulation {
    fn do_step(&mut self, inputs: &Inputs, time: f64, step: f64) -> Result<(), String> {
        let contact = [
            super::input_signal(inputs, self.contact[0])?,
            super::input_signal(inputs, self.contact[1])?,
        ];
        let speed = super::input_signal(inputs, self.speed)?;
        self.model
            .advance(time + step - self.start_time, contact, speed)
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
        let tread = self.model.tread_displacements();
        let positions = self.model.wheel_positions();
        let displacement = self.model.wheel_displacements();
        let depth = self.model.flat_depths();
        let bearing = self.model.bearing_forces();
        let loads = self.model.static_wheel_loads();
        for j in 0..2 {
            let fields = [
                tread[j],
                positions[j],
                displacement[j],
                depth[j],
                bearing[j],
            ];
            for (&index, value) in self.wheel_outputs[j].iter().zip(fields) {
                let _ = values.set_real_at(index, value);
            }
            let _ = values.set_real_at(self.static_load[j], loads[j]);
        }
        let body = self.model.body();
        let body = [
            body.car_body_displacement,
            body.bogie_displacement,
            body.bogie_pitch,
        ];
        for (&index, value) in self.body_outputs.iter().zip(body) {
            let _ = values.set_real_at(index, value);
        }
    }

    /// Tread velocity `ẇ_wj − v·dr_j/ds` and wheel speed.
    fn output_derivative(&self, index: usize, order: i32) -> Result<f64, String> {
        if order != 1 {
            return Err(format!(
                "only first derivatives are provided, not order {order}"
            ));
        }
        let tread_rates = self.model.tread_velocities();
        for (outputs, tread_rate) in self.wheel_outputs.iter().zip(tread_rates) {
            if index == outputs[0] {
                return Ok(tread_rate);
            }
            if index == outputs[1] {
                return Ok(self.model.speed());
            }
        }
        Err(
            "a derivative is provided for wheel[j].treadDisplacement and wheel[j].position only"
                .into(),
        )
    }
}
