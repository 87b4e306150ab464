//! VehicleTrack.fmu: the monolithic model (vehicle, track and contact in one FMU).

use std::sync::OnceLock;

use super::documentation;
use super::parameters::{self, CONTACT, SOLVER, TRACK, VEHICLE};
use crate::fmi::{
    Causality, FmuAdapter, FmuDescription, Inputs, Simulation, Values, Variability, Variable,
};
use crate::model::{Monolithic, Parameters, SleeperProbe};

pub struct VehicleTrack;

/// Per-wheel outputs, in the order of `WheelOutputs`.
const WHEEL_OUTPUTS: [(&str, &str, &str, Option<&str>); 6] = [
    (
        "contactForce",
        "Wheel-rail contact force P_j (>= 0)",
        "N",
        Some("kN"),
    ),
    (
        "bearingForce",
        "Primary suspension (bearing) force, compression positive",
        "N",
        Some("kN"),
    ),
    (
        "displacement",
        "Wheel centre displacement w_wj (downward)",
        "m",
        Some("mm"),
    ),
    (
        "railDisplacement",
        "Rail displacement under the wheel w_r(x_j) (downward)",
        "m",
        Some("mm"),
    ),
    (
        "flatDepth",
        "Defect depth at the contact point r_j(s)",
        "m",
        Some("mm"),
    ),
    (
        "position",
        "Position of the wheel along the rail x_j",
        "m",
        None,
    ),
];

const BODY_OUTPUTS: [(&str, &str, &str, Option<&str>); 3] = [
    (
        "carBody.displacement",
        "Car body displacement w_c (downward)",
        "m",
        Some("mm"),
    ),
    (
        "bogie.displacement",
        "Bogie displacement w_t (downward)",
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

/// Sleeper outputs, in the order of `SleeperResponse`.
pub(crate) const MONITOR_OUTPUTS: [(&str, &str, &str, Option<&str>); 5] = [
    (
        "monitor.padForce",
        "Rail pad force at the monitored sleeper (MODEL.md eq. 7)",
        "N",
        Some("kN"),
    ),
    (
        "monitor.ballastForce",
        "Ballast force F_b + S at the monitored sleeper (MODEL.md eq. 10)",
        "N",
        Some("kN"),
    ),
    (
        "monitor.railDisplacement",
        "Rail displacement above the monitored sleeper",
        "m",
        Some("mm"),
    ),
    (
        "monitor.sleeperDisplacement",
        "Displacement of the monitored sleeper",
        "m",
        Some("mm"),
    ),
    (
        "monitor.ballastDisplacement",
        "Displacement of the ballast block under the monitored sleeper",
        "m",
        Some("mm"),
    ),
];

pub(crate) fn output(
    name: &str,
    description: &str,
    unit: &'static str,
    display: Option<&'static str>,
) -> Variable {
    Variable::real(
        name,
        description,
        Causality::Output,
        Variability::Continuous,
    )
    .unit(unit, display)
}

pub(crate) fn wheel_output_name(wheel: usize, field: &str) -> String {
    format!("wheel[{wheel}].{field}")
}

pub(crate) fn speed_input(start: f64) -> Variable {
    Variable::real(
        "speed",
        "Vehicle speed along the rail (pure rolling); >= 0",
        Causality::Input,
        Variability::Continuous,
    )
    .unit("m/s", Some("km/h"))
    .bounds(Some(0.0), None)
    .start(start)
}

fn build() -> FmuDescription {
    let defaults = Parameters::default();
    let mut variables = Vec::new();
    variables.extend(parameters::real_variables(VEHICLE));
    variables.extend(parameters::real_variables(CONTACT));
    variables.extend(parameters::real_variables(TRACK));
    variables.extend(parameters::track_integer_variables());
    variables.extend(parameters::flat_variables());
    variables.push(parameters::monitor_variable());
    variables.extend(parameters::real_variables(SOLVER));
    variables.push(speed_input(defaults.speed));
    for wheel in 1..=2 {
        for (field, description, unit, display) in WHEEL_OUTPUTS {
            let which = if wheel == 1 { "front" } else { "rear" };
            variables.push(output(
                &wheel_output_name(wheel, field),
                &format!("{description}, {which} wheel"),
                unit,
                display,
            ));
        }
    }
    for (name, description, unit, display) in BODY_OUTPUTS.into_iter().chain(MONITOR_OUTPUTS) {
        variables.push(output(name, description, unit, display));
    }
    super::fmu_description(
        "VehicleTrack",
        "Freight car (5-DOF pitch-plane quarter car) on a ballasted track with \
                      wheel flats: vehicle, track and Hertz contact in one FMU",
        variables,
        0,
        documentation::vehicle_track(),
    )
}

static DESCRIPTION: OnceLock<FmuDescription> = OnceLock::new();

impl FmuAdapter for VehicleTrack {
    fn description(&self) -> &FmuDescription {
        DESCRIPTION.get_or_init(build)
    }

    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String> {
        let mut params = Parameters::default();
        parameters::read_reals(VEHICLE, values, &mut params)?;
        parameters::read_reals(CONTACT, values, &mut params)?;
        parameters::read_reals(TRACK, values, &mut params)?;
        parameters::read_reals(SOLVER, values, &mut params)?;
        parameters::read_track_integers(values, &mut params)?;
        parameters::read_flats(values, &mut params)?;
        params.speed = values.real("speed")?;
        let model = Monolithic::new(&params).map_err(|e| e.to_string())?;
        let sleeper = parameters::read_monitor(values)?;
        let probe = model
            .sleeper_probe(sleeper)
            .map_err(|e| format!("monitor.sleeper: {e}"))?;
        let mut wheel_outputs = [[0; 6]; 2];
        for (wheel, indices) in wheel_outputs.iter_mut().enumerate() {
            for (slot, (field, ..)) in indices.iter_mut().zip(WHEEL_OUTPUTS) {
                *slot = values.index_of(&wheel_output_name(wheel + 1, field))?;
            }
        }
        let mut body_outputs = [0; 3];
        for (slot, (name, ..)) in body_outputs.iter_mut().zip(BODY_OUTPUTS) {
            *slot = values.index_of(name)?;
        }
        let mut monitor_outputs = [0; 5];
        for (slot, (name, ..)) in monitor_outputs.iter_mut().zip(MONITOR_OUTPUTS) {
            *slot = values.index_of(name)?;
        }
        Ok(Box::new(VehicleTrackSimulation {
            model,
            probe,
            start_time,
            speed: values.index_of("speed")?,
            wheel_outputs,
            body_outputs,
            monitor_outputs,
        }))
    }
}

#[derive(Clone)]
struct VehicleTrackSimulation {
    model: Monolithic,
    probe: SleeperProbe,
    /// The model's clock starts at 0 at the FMU's start time.
    start_time: f64,
    speed: usize,
    wheel_outputs: [[usize; 6]; 2],
    body_outputs: [usize; 3],
    monitor_outputs: [usize; 5],
}

impl Simulation for VehicleTrackSimulation {
    fn do_step(&mut self, inputs: &Inputs, time: f64, step: f64) -> Result<(), String> {
        let speed = super::input_signal(inputs, self.speed)?;
        let end = time + step - self.start_time;
        self.model.advance(end, speed).map_err(|e| e.to_string())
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
        let o = self.model.outputs();
        for (wheel, indices) in o.wheels.iter().zip(&self.wheel_outputs) {
            let fields = [
                wheel.contact_force,
                wheel.bearing_force,
                wheel.displacement,
                wheel.rail_displacement,
                wheel.flat_depth,
                wheel.position,
            ];
            for (&index, value) in indices.iter().zip(fields) {
                let _ = values.set_real_at(index, value);
            }
        }
        let body = [
            o.body.car_body_displacement,
            o.body.bogie_displacement,
            o.body.bogie_pitch,
        ];
        for (&index, value) in self.body_outputs.iter().zip(body) {
            let _ = values.set_real_at(index, value);
        }
        let r = self.model.sleeper_response(&self.probe);
        let monitor = [
            r.pad_force,
            r.ballast_force,
            r.rail_displacement,
            r.sleeper_displacement,
            r.ballast_displacement,
        ];
        for (&index, value) in self.monitor_outputs.iter().zip(monitor) {
            let _ = values.set_real_at(index, value);
        }
    }
}
