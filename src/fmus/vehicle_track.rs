//! VehicleTrack.fmu: the monolithic model (vehicle, track and contact in one FMU).

use std::sync::OnceLock;

use super::detector::{self, DetectorOutputs, DetectorSite};
use super::documentation;
use super::parameters::{self, CONTACT, SOLVER, TRACK, VEHICLE};
use super::real_track;
use super::{Monitor, Output, OutputBlock, Table, ACCELERATION, MONITOR, SLIP_VELOCITY, SPEED};
use crate::fmi::{
    Causality, DomainEnd, FmuAdapter, FmuDescription, Inputs, Simulation, Values, Variability,
    Variable,
};
use crate::model::{BodyOutputs, Monolithic, Parameters, SleeperResponse, WheelOutputs};

pub struct VehicleTrack;

/// Per-wheel outputs (`wheel[j].*`).
pub(super) const WHEEL_OUTPUTS: &[Output<WheelOutputs>] = &[
    Output {
        name: "contactForce",
        description: "Wheel-rail contact force P_j (>= 0), {which} wheel",
        unit: "N",
        display_unit: Some("kN"),
        value: |w| w.contact_force,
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
        name: "displacement",
        description: "Wheel centre displacement w_wj (downward), {which} wheel",
        unit: "m",
        display_unit: Some("mm"),
        value: |w| w.displacement,
        rate: None,
        depends_on: &[],
    },
    Output {
        name: "railDisplacement",
        description: "Rail displacement under the wheel w_r(x_j) (downward), {which} wheel",
        unit: "m",
        display_unit: Some("mm"),
        value: |w| w.rail_displacement,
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
        name: "position",
        description: "Position of the wheel along the rail x_j, {which} wheel",
        unit: "m",
        display_unit: None,
        value: |w| w.position,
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
    speed: usize,
    acceleration: usize,
    slip: [usize; 2],
    wheels: [OutputBlock<WheelOutputs>; 2],
    body: OutputBlock<BodyOutputs>,
    monitor: OutputBlock<SleeperResponse>,
    rail_profile: [OutputBlock<WheelOutputs>; 2],
    detector: DetectorOutputs,
}

fn build() -> (FmuDescription, Layout) {
    let defaults = Parameters::default();
    let mut table = Table::default();
    table.extend(parameters::real_variables(VEHICLE));
    table.extend(parameters::real_variables(CONTACT));
    table.extend(parameters::real_variables(TRACK));
    table.extend(parameters::track_integer_variables());
    table.extend(parameters::flat_variables());
    table.push(parameters::monitor_variable());
    table.extend(parameters::real_variables(SOLVER));
    let static_load = [1, 2].map(|wheel| {
        table.push(
            Variable::real(
                super::wheel_name(wheel, "staticLoad"),
                format!(
                    "Static wheel load of wheel {wheel} (M_w g + its bearing force at rest); set \
                     a load W through vehicle.carBodyMass = 2 (W/g - M_w) - M_t"
                ),
                Causality::CalculatedParameter,
                Variability::Fixed,
            )
            .unit("N", Some("kN")),
        )
    });
    let speed = table.input(&SPEED, None, defaults.speed);
    let acceleration = table.input(&ACCELERATION, None, defaults.acceleration);
    let slip = table.wheel_inputs(&SLIP_VELOCITY, defaults.slip);
    let wheels = table.wheel_outputs(WHEEL_OUTPUTS);
    let body = table.body_outputs("");
    let monitor = table.outputs(MONITOR, None);
    // Last, so that adding it moved no value reference of the variables before it.
    table.push(parameters::solver_method_variable());
    // The real track (MODEL.md "Real track", "Support defects"), after every earlier variable.
    table.extend(real_track::profile_variables());
    table.extend(real_track::defect_variables());
    table.extend(real_track::polygon_variables(2, |wheel| {
        if wheel == 1 { "front" } else { "rear" }.to_owned()
    }));
    let rail_profile = table.wheel_outputs(real_track::RAIL_PROFILE_OUTPUTS);
    let detector = detector::push_variables(&mut table);
    let description = super::fmu_description(
        "VehicleTrack",
        "Freight car (5-DOF pitch-plane quarter car) on a ballasted track with \
                      wheel flats: vehicle, track and Hertz contact in one FMU",
        table.into_variables(),
        0,
        documentation::vehicle_track(),
    );
    let layout = Layout {
        static_load,
        speed,
        acceleration,
        slip,
        wheels,
        body,
        monitor,
        rail_profile,
        detector,
    };
    (description, layout)
}

static DESCRIPTION: OnceLock<(FmuDescription, Layout)> = OnceLock::new();

fn described() -> &'static (FmuDescription, Layout) {
    DESCRIPTION.get_or_init(build)
}

impl FmuAdapter for VehicleTrack {
    fn description(&self) -> &FmuDescription {
        &described().0
    }

    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String> {
        let layout = described().1;
        let mut params = Parameters::default();
        parameters::read_reals(VEHICLE, values, &mut params)?;
        parameters::read_reals(CONTACT, values, &mut params)?;
        parameters::read_reals(TRACK, values, &mut params)?;
        parameters::read_reals(SOLVER, values, &mut params)?;
        parameters::read_track_integers(values, &mut params)?;
        parameters::read_solver_method(values, &mut params)?;
        parameters::read_flats(values, &mut params)?;
        real_track::read_profile(values, &mut params.track.profile)?;
        params.track.defects = real_track::read_defects(values)?;
        let [front, rear] = <[Vec<_>; 2]>::try_from(real_track::read_polygons(values, 2)?)
            .map_err(|_| "two wheels' polygons".to_owned())?;
        params.wheel_polygons = [front, rear];
        params.speed = values.real_at(layout.speed)?;
        // The acceleration at initialization is a constant one the equilibrium holds.
        params.acceleration = values.real_at(layout.acceleration)?;
        params.slip = [
            values.real_at(layout.slip[0])?,
            values.real_at(layout.slip[1])?,
        ];
        let mut model = Monolithic::new(&params).map_err(|e| e.to_string())?;
        let monitor = Monitor::new(values, layout.monitor, |sleeper| {
            model.sleeper_probe(sleeper)
        })?;
        let mut detector =
            DetectorSite::new(values, layout.detector, |site| model.detector_probe(site))?;
        detector.update(|probe| model.detector_readings(probe));
        Ok(Box::new(VehicleTrackSimulation {
            model,
            monitor,
            detector,
            start_time,
            layout,
            stopped: None,
        }))
    }
}

#[derive(Clone)]
struct VehicleTrackSimulation {
    model: Monolithic,
    monitor: Monitor,
    detector: DetectorSite,
    /// The model's clock starts at 0 at the FMU's start time.
    start_time: f64,
    layout: Layout,
    /// Where the last step stopped short (the end of a fixed rail).
    stopped: Option<DomainEnd>,
}

impl Simulation for VehicleTrackSimulation {
    fn do_step(&mut self, inputs: &Inputs, time: f64, step: f64) -> Result<(), String> {
        let l = &self.layout;
        let motion = super::motion_signal(inputs, l.speed, l.acceleration, l.slip)?;
        let end = time + step - self.start_time;
        let advanced = self
            .model
            .advance_with(end, motion)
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
        let outputs = self.model.outputs();
        for (block, wheel) in self.layout.wheels.iter().zip(&outputs.wheels) {
            block.write(values, wheel);
        }
        for (block, wheel) in self.layout.rail_profile.iter().zip(&outputs.wheels) {
            block.write(values, wheel);
        }
        self.layout.body.write(values, &outputs.body);
        for (&index, load) in self
            .layout
            .static_load
            .iter()
            .zip(self.model.static_wheel_loads())
        {
            let _ = values.set_real_at(index, load);
        }
        let response = self.model.sleeper_response(self.monitor.probe());
        self.monitor.write(values, &response);
        self.detector.write(values);
    }
}
