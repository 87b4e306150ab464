//! Track.fmu: the track with the Hertz contact springs on its own. Inputs: tread displacements,
//! wheel positions and speed; outputs: contact forces (reacting to the inputs at once), rail
//! displacements under the wheels and the monitored sleeper.

use std::sync::OnceLock;

use super::detector::{self, DetectorOutputs, DetectorSite};
use super::documentation;
use super::parameters::{self, CONTACT, SOLVER, TRACK};
use super::real_track::{self, PORT_RAIL_PROFILE};
use super::{Input, Monitor, Output, OutputBlock, Table, MONITOR, SPEED};
use crate::fmi::{
    Causality, DomainEnd, FmuAdapter, FmuDescription, Inputs, Simulation, Values, Variability,
    Variable,
};
use crate::model::split::TrackSubsystem;
use crate::model::vehicle::Vehicle;
use crate::model::{ContactOutputs, InputSignal, Parameters, SleeperResponse};

pub struct Track;

/// `wheel[j].treadDisplacement`, the input from the vehicle.
pub(super) const TREAD_DISPLACEMENT: Input = Input {
    name: "treadDisplacement",
    description: "Tread displacement of wheel {j} (wheel centre minus defect depth, downward); \
                  its value at initialization is the equilibrium datum",
    unit: "m",
    display_unit: Some("mm"),
    min: None,
};

/// `wheel[j].position`, the input from the vehicle.
pub(super) const POSITION: Input = Input {
    name: "position",
    description: "Position of wheel {j} along the rail",
    unit: "m",
    display_unit: None,
    min: None,
};

/// `wheel[j].contactForce`: reacts at once to the same wheel's tread and position (its rate is
/// `output_derivative`'s, its partial derivatives `partial_derivative`'s).
pub(super) const CONTACT_FORCE: Output<ContactOutputs> = Output {
    name: "contactForce",
    description: "Wheel-rail contact force on wheel {j} (>= 0)",
    unit: "N",
    display_unit: Some("kN"),
    value: |c| c.contact_force,
    rate: None,
    depends_on: &["treadDisplacement", "position"],
};

/// `wheel[j].railDisplacement`: reacts at once to the same wheel's position.
pub(super) const RAIL_DISPLACEMENT: Output<ContactOutputs> = Output {
    name: "railDisplacement",
    description: "Rail displacement under wheel {j} (downward)",
    unit: "m",
    display_unit: Some("mm"),
    value: |c| c.rail_displacement,
    rate: None,
    depends_on: &["position"],
};

/// Where the parameters, inputs and outputs sit in the table (value references).
#[derive(Clone, Copy)]
struct Layout {
    static_load: [usize; 2],
    tread: [usize; 2],
    position: [usize; 2],
    speed: usize,
    contact_force: [usize; 2],
    rail_displacement: [usize; 2],
    monitor: OutputBlock<SleeperResponse>,
    rail_profile: [usize; 2],
    detector: DetectorOutputs,
}

fn build() -> (FmuDescription, Layout) {
    let defaults = Parameters::default();
    let loads = Vehicle::new(&defaults.vehicle).static_wheel_loads(0.0);
    let x0 = defaults.vehicle.initial_position;
    let start_positions = [x0, x0 - defaults.vehicle.wheelbase()];
    let mut table = Table::default();
    table.extend(parameters::real_variables(TRACK));
    table.extend(parameters::track_integer_variables());
    table.extend(parameters::real_variables(CONTACT));
    let static_load = [1, 2].map(|wheel| {
        table.push(
            Variable::real(
                super::wheel_name(wheel, "staticLoad"),
                format!("Static load of wheel {wheel}: the track starts in equilibrium under it"),
                Causality::Parameter,
                Variability::Fixed,
            )
            .unit("N", Some("kN"))
            .start(loads[wheel - 1]),
        )
    });
    table.push(parameters::monitor_variable());
    table.extend(parameters::real_variables(SOLVER));
    let mut tread = [0; 2];
    let mut position = [0; 2];
    for wheel in 1..=2 {
        tread[wheel - 1] = table.input(&TREAD_DISPLACEMENT, Some(wheel), 0.0);
        position[wheel - 1] = table.input(&POSITION, Some(wheel), start_positions[wheel - 1]);
    }
    let speed = table.input(&SPEED, None, defaults.speed);
    let mut contact_force = [0; 2];
    let mut rail_displacement = [0; 2];
    for wheel in 1..=2 {
        contact_force[wheel - 1] = table.output(&CONTACT_FORCE, Some(wheel));
        rail_displacement[wheel - 1] = table.output(&RAIL_DISPLACEMENT, Some(wheel));
    }
    let monitor = table.outputs(MONITOR, None);
    // Last, so that adding it moved no value reference of the variables before it.
    table.push(parameters::solver_method_variable());
    // The real track (MODEL.md "Real track", "Support defects"), after every earlier variable.
    // The polygons are the wheels' (Vehicle.fmu): they are in the tread displacement input.
    table.extend(real_track::profile_variables());
    table.extend(real_track::defect_variables());
    let rail_profile = [1, 2].map(|wheel| table.output(&PORT_RAIL_PROFILE, Some(wheel)));
    let detector = detector::push_variables(&mut table);
    let description = super::fmu_description(
        "Track",
        "Ballasted track (modal rail on pads, sleepers, ballast with shear coupling, \
                      subgrade) with Hertz wheel-rail contact: takes tread displacements and wheel \
                      positions, gives contact forces",
        table.into_variables(),
        1,
        documentation::track(),
    );
    let layout = Layout {
        static_load,
        tread,
        position,
        speed,
        contact_force,
        rail_displacement,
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

impl FmuAdapter for Track {
    fn description(&self) -> &FmuDescription {
        &described().0
    }

    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String> {
        let layout = described().1;
        let mut params = Parameters::default();
        parameters::read_reals(TRACK, values, &mut params)?;
        parameters::read_reals(CONTACT, values, &mut params)?;
        parameters::read_reals(SOLVER, values, &mut params)?;
        parameters::read_track_integers(values, &mut params)?;
        parameters::read_solver_method(values, &mut params)?;
        real_track::read_profile(values, &mut params.track.profile)?;
        params.track.defects = real_track::read_defects(values)?;
        let read = |indices: [usize; 2]| -> Result<[f64; 2], String> {
            Ok([values.real_at(indices[0])?, values.real_at(indices[1])?])
        };
        let static_loads = read(layout.static_load)?;
        let positions = read(layout.position)?;
        let datum = read(layout.tread)?;
        let speed = values.real_at(layout.speed)?;
        let mut model = TrackSubsystem::new(
            &params.track,
            &params.contact,
            &params.solver,
            static_loads,
            positions,
            speed,
            Some(datum),
        )
        .map_err(|e| e.to_string())?;
        let monitor = Monitor::new(values, layout.monitor, |sleeper| {
            model.sleeper_probe(sleeper)
        })?;
        let mut detector =
            DetectorSite::new(values, layout.detector, |site| model.detector_probe(site))?;
        detector.update(|probe| model.detector_readings(probe));
        Ok(Box::new(TrackSimulation {
            model,
            monitor,
            detector,
            start_time,
            layout,
            tread_rates: [0.0; 2],
            speed_now: speed,
            stopped: None,
        }))
    }
}

#[derive(Clone)]
struct TrackSimulation {
    model: TrackSubsystem,
    monitor: Monitor,
    detector: DetectorSite,
    start_time: f64,
    layout: Layout,
    /// Tread rates and speed at the end of the last step (Taylor polynomial of the inputs),
    /// for the contact-force rate.
    tread_rates: [f64; 2],
    speed_now: f64,
    /// Where the last step stopped short (the end of a fixed rail).
    stopped: Option<DomainEnd>,
}

impl Simulation for TrackSimulation {
    fn do_step(&mut self, inputs: &Inputs, time: f64, step: f64) -> Result<(), String> {
        let tread = [
            super::input_signal(inputs, self.layout.tread[0])?,
            super::input_signal(inputs, self.layout.tread[1])?,
        ];
        let speed = super::input_signal(inputs, self.layout.speed)?;
        // The wheels advance with the speed inside the step: x_j(τ) = x_j + ∫ v dτ.
        let positions = [0, 1].map(|j| -> Result<InputSignal, String> {
            Ok(InputSignal {
                value: inputs.real_at(self.layout.position[j])?,
                first: speed.value,
                second: speed.first,
            })
        });
        let positions = [positions[0].clone()?, positions[1].clone()?];
        let advanced = self
            .model
            .advance(time + step - self.start_time, tread, positions)
            .map_err(|e| e.to_string())?;
        self.model.refresh_probe(self.monitor.probe_mut());
        self.detector
            .update(|probe| self.model.detector_readings(probe));
        let reached = self.model.time() + self.start_time - time;
        self.tread_rates = [tread[0].rate_at(reached), tread[1].rate_at(reached)];
        self.speed_now = speed.at(reached);
        self.stopped = advanced.stop_reason().map(|reason| DomainEnd {
            time: self.model.time() + self.start_time,
            reason,
        });
        Ok(())
    }

    fn domain_end(&self) -> Option<DomainEnd> {
        self.stopped.clone()
    }

    /// The wheels moved with `speed` inside the step (the position inputs' own derivatives
    /// are accepted and not used): their positions at the step's end are the model's.
    fn write_step_end_inputs(&self, values: &mut Values) {
        for (&index, x) in self.layout.position.iter().zip(self.model.positions()) {
            let _ = values.set_real_at(index, x);
        }
    }

    fn clone_box(&self) -> Box<dyn Simulation> {
        Box::new(self.clone())
    }

    /// The subsystem's state, then the input rates and speed of the last step's end.
    fn dynamic_state(&self) -> Vec<f64> {
        let mut state = self.model.dynamic_state();
        state.extend_from_slice(&self.tread_rates);
        state.push(self.speed_now);
        state
    }

    fn restore_dynamic_state(&mut self, state: &[f64]) -> Result<(), String> {
        let Some((model, adapter)) = state.split_last_chunk::<3>() else {
            return Err("a saved Track state is too short".into());
        };
        if !adapter.iter().all(|v| v.is_finite()) {
            return Err("a saved Track state holds a NaN or infinite value".into());
        }
        self.model
            .restore_dynamic_state(model)
            .map_err(|e| e.to_string())?;
        self.tread_rates = [adapter[0], adapter[1]];
        self.speed_now = adapter[2];
        self.model.refresh_probe(self.monitor.probe_mut());
        self.detector
            .update(|probe| self.model.detector_readings(probe));
        Ok(())
    }

    /// Exact direct dependences: `∂P_j/∂u_j = k_H`, `∂P_j/∂x_j = −k_H (∂w_r/∂x + dη/dx)`,
    /// `∂w_r(x_j)/∂x_j = ∂w_r/∂x`, `∂η(x_j)/∂x_j = dη/dx`, at the state and the inputs as they
    /// are now.
    fn partial_derivative(
        &self,
        values: &Values,
        output: usize,
        input: usize,
    ) -> Result<f64, String> {
        let tread = [
            values.real_at(self.layout.tread[0])?,
            values.real_at(self.layout.tread[1])?,
        ];
        let positions = [
            values.real_at(self.layout.position[0])?,
            values.real_at(self.layout.position[1])?,
        ];
        for j in 0..2 {
            let (force, rail, profile) = (
                self.layout.contact_force[j],
                self.layout.rail_displacement[j],
                self.layout.rail_profile[j],
            );
            if output != force && output != rail && output != profile {
                continue;
            }
            if input == self.layout.tread[j] && output == force {
                return Ok(self.model.contact_stiffness_at(tread, positions)[j]);
            }
            if input == self.layout.position[j] {
                let slope = self.model.rail_slopes_at(positions)[j];
                let profile_slope = self.model.rail_profile_slopes_at(&positions)[j];
                if output == rail {
                    return Ok(slope);
                }
                if output == profile {
                    return Ok(profile_slope);
                }
                let stiffness = self.model.contact_stiffness_at(tread, positions)[j];
                return Ok(-stiffness * (slope + profile_slope));
            }
        }
        Ok(0.0)
    }

    fn write_outputs(&self, values: &mut Values) {
        // The contact forces react to the inputs as they are now (direct feedthrough).
        let read = |index: usize| values.real_at(index).unwrap_or(f64::NAN);
        let tread = [read(self.layout.tread[0]), read(self.layout.tread[1])];
        let positions = [read(self.layout.position[0]), read(self.layout.position[1])];
        let contacts = self.model.contact_outputs_at(tread, positions);
        for (j, contact) in contacts.iter().enumerate() {
            for (output, index) in [
                (&CONTACT_FORCE, self.layout.contact_force[j]),
                (&RAIL_DISPLACEMENT, self.layout.rail_displacement[j]),
                (&PORT_RAIL_PROFILE, self.layout.rail_profile[j]),
            ] {
                super::publish(values, index, (output.value)(contact));
            }
        }
        let response = self.model.sleeper_response(self.monitor.probe());
        self.monitor.write(values, &response);
        self.detector.write(values);
    }

    /// Contact-force rate `k_H (u̇ − ẇ_r − v ∂w_r/∂x)` with the inputs' rates at the end of the
    /// last step.
    fn output_derivative(&self, index: usize, order: i32) -> Result<f64, String> {
        if order != 1 {
            return Err(format!(
                "only first derivatives are provided, not order {order}"
            ));
        }
        let rates = self
            .model
            .contact_force_rates(self.tread_rates, self.speed_now);
        for (&output, rate) in self.layout.contact_force.iter().zip(rates) {
            if index == output {
                return Ok(rate + 0.0);
            }
        }
        Err("a derivative is provided for wheel[j].contactForce only".into())
    }
}
