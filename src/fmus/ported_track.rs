//! The track side of a consist's split pair: Track4.fmu (four wheel ports, WagonTrack.fmu's
//! other half) and the track of any consist. As Track.fmu, with one port per wheel: inputs
//! tread displacements, wheel positions and speed; outputs contact forces (reacting to the
//! inputs at once), rail displacements under the wheels and the monitored sleeper.

use std::sync::OnceLock;

use super::consist_track::{car_parameters, track_integer_variables};
use super::detector::{self, DetectorOutputs, DetectorSite};
use super::documentation;
use super::parameters::{self, CONTACT, SOLVER, TRACK};
use super::real_track::{self, PORT_RAIL_PROFILE};
use super::track::{CONTACT_FORCE, POSITION, RAIL_DISPLACEMENT, TREAD_DISPLACEMENT};
use super::{Monitor, OutputBlock, Place, Table, MONITOR, SPEED};
use crate::fmi::{
    Causality, DomainEnd, FmuAdapter, FmuDescription, Inputs, Simulation, Values, Variability,
    Variable,
};
use crate::model::consist::ConsistVehicle;
use crate::model::split::TrackSubsystem;
use crate::model::{ConsistParameters, InputSignal, SleeperResponse, WagonScenario};

/// Where the parameters, inputs and outputs sit in the table (value references), per port.
#[derive(Clone)]
struct Layout {
    static_load: Vec<usize>,
    tread: Vec<usize>,
    position: Vec<usize>,
    speed: usize,
    contact_force: Vec<usize>,
    rail_displacement: Vec<usize>,
    monitor: OutputBlock<SleeperResponse>,
    rail_profile: Vec<usize>,
    detector: DetectorOutputs,
}

/// The track-side FMU with one port per wheel of a consist.
pub struct PortedTrack {
    description: FmuDescription,
    layout: Layout,
    defaults: ConsistParameters,
}

impl PortedTrack {
    /// The track for the wheels of `defaults`' consist: its static loads, wheel positions,
    /// track, contact and solver are the start values.
    pub fn new(
        model_identifier: &str,
        description: &str,
        documentation: String,
        defaults: ConsistParameters,
    ) -> PortedTrack {
        let ports = defaults.consist.wheel_count();
        let loads = ConsistVehicle::new(&defaults.consist).static_wheel_loads(0.0);
        let starts: Vec<f64> = defaults
            .consist
            .wheel_offsets()
            .iter()
            .map(|offset| defaults.initial_position - offset)
            .collect();
        let globals = car_parameters(&defaults, 0);
        let mut table = Table::default();
        table.extend(parameters::real_variables_named(
            TRACK,
            &globals,
            str::to_owned,
        ));
        table.extend(track_integer_variables(&defaults));
        table.extend(parameters::real_variables_named(
            CONTACT,
            &globals,
            str::to_owned,
        ));
        let static_load = (1..=ports)
            .map(|j| {
                table.push(
                    Variable::real(
                        super::wheel_name(j, "staticLoad"),
                        format!(
                            "Static load of wheel {j}: the track starts in equilibrium under it"
                        ),
                        Causality::Parameter,
                        Variability::Fixed,
                    )
                    .unit("N", Some("kN"))
                    .start(loads[j - 1]),
                )
            })
            .collect();
        table.push(parameters::monitor_variable());
        table.extend(parameters::real_variables_named(
            SOLVER,
            &globals,
            str::to_owned,
        ));
        table.push(parameters::solver_method_variable());
        let place = |j: usize| Place::wheel(j, format!("wheel {j}"));
        let mut tread = Vec::with_capacity(ports);
        let mut position = Vec::with_capacity(ports);
        for j in 1..=ports {
            tread.push(table.input_at(&TREAD_DISPLACEMENT, &place(j), 0.0));
            position.push(table.input_at(&POSITION, &place(j), starts[j - 1]));
        }
        let speed = table.input(&SPEED, None, defaults.speed);
        let mut contact_force = Vec::with_capacity(ports);
        let mut rail_displacement = Vec::with_capacity(ports);
        for j in 1..=ports {
            contact_force.push(table.output_at(&CONTACT_FORCE, &place(j)));
            rail_displacement.push(table.output_at(&RAIL_DISPLACEMENT, &place(j)));
        }
        let monitor = table.outputs(MONITOR, None);
        // The real track (MODEL.md "Real track", "Support defects"), after every earlier
        // variable; the polygons are the wheels', in the tread displacement inputs.
        table.extend(real_track::profile_variables());
        table.extend(real_track::defect_variables());
        let rail_profile = (1..=ports)
            .map(|j| table.output_at(&PORT_RAIL_PROFILE, &place(j)))
            .collect();
        let detector = detector::push_variables(&mut table);
        let mut fmu = super::fmu_description(
            model_identifier,
            description,
            table.into_variables(),
            1,
            documentation,
        );
        fmu.default_experiment.stop_time = WagonScenario::W1.duration();
        PortedTrack {
            description: fmu,
            layout: Layout {
                static_load,
                tread,
                position,
                speed,
                contact_force,
                rail_displacement,
                monitor,
                rail_profile,
                detector,
            },
            defaults,
        }
    }
}

impl FmuAdapter for PortedTrack {
    fn description(&self) -> &FmuDescription {
        &self.description
    }

    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String> {
        let layout = &self.layout;
        let mut params = car_parameters(&self.defaults, 0);
        parameters::read_reals(TRACK, values, &mut params)?;
        parameters::read_reals(CONTACT, values, &mut params)?;
        parameters::read_reals(SOLVER, values, &mut params)?;
        parameters::read_track_integers(values, &mut params)?;
        parameters::read_solver_method(values, &mut params)?;
        real_track::read_profile(values, &mut params.track.profile)?;
        params.track.defects = real_track::read_defects(values)?;
        let read = |indices: &[usize]| -> Result<Vec<f64>, String> {
            indices.iter().map(|&index| values.real_at(index)).collect()
        };
        let static_loads = read(&layout.static_load)?;
        let positions = read(&layout.position)?;
        let datum = read(&layout.tread)?;
        let speed = values.real_at(layout.speed)?;
        let mut model = TrackSubsystem::with_ports(
            &params.track,
            &params.contact,
            &params.solver,
            &static_loads,
            &positions,
            speed,
            Some(datum.as_slice()),
        )
        .map_err(|e| e.to_string())?;
        let monitor = Monitor::new(values, layout.monitor, |sleeper| {
            model.sleeper_probe(sleeper)
        })?;
        let mut detector =
            DetectorSite::new(values, layout.detector, |site| model.detector_probe(site))?;
        detector.update(|probe| model.detector_readings(probe));
        Ok(Box::new(PortedTrackSimulation {
            tread_rates: vec![0.0; layout.tread.len()],
            model,
            monitor,
            detector,
            start_time,
            layout: layout.clone(),
            speed_now: speed,
            stopped: None,
        }))
    }
}

#[derive(Clone)]
struct PortedTrackSimulation {
    model: TrackSubsystem,
    monitor: Monitor,
    detector: DetectorSite,
    start_time: f64,
    layout: Layout,
    /// Tread rates and speed at the end of the last step (Taylor polynomial of the inputs),
    /// for the contact-force rate.
    tread_rates: Vec<f64>,
    speed_now: f64,
    /// Where the last step stopped short (the end of a fixed rail).
    stopped: Option<DomainEnd>,
}

impl PortedTrackSimulation {
    fn now(&self, values: &Values) -> Result<(Vec<f64>, Vec<f64>), String> {
        let read = |indices: &[usize]| -> Result<Vec<f64>, String> {
            indices.iter().map(|&index| values.real_at(index)).collect()
        };
        Ok((read(&self.layout.tread)?, read(&self.layout.position)?))
    }
}

impl Simulation for PortedTrackSimulation {
    fn do_step(&mut self, inputs: &Inputs, time: f64, step: f64) -> Result<(), String> {
        let l = &self.layout;
        let tread = l
            .tread
            .iter()
            .map(|&index| super::input_signal(inputs, index))
            .collect::<Result<Vec<_>, _>>()?;
        let speed = super::input_signal(inputs, l.speed)?;
        // The wheels advance with the speed inside the step: x_j(τ) = x_j + ∫ v dτ.
        let positions = l
            .position
            .iter()
            .map(|&index| {
                Ok(InputSignal {
                    value: inputs.real_at(index)?,
                    first: speed.value,
                    second: speed.first,
                })
            })
            .collect::<Result<Vec<_>, String>>()?;
        let advanced = self
            .model
            .advance(time + step - self.start_time, &tread, &positions)
            .map_err(|e| e.to_string())?;
        self.model.refresh_probe(self.monitor.probe_mut());
        self.detector
            .update(|probe| self.model.detector_readings(probe));
        let reached = self.model.time() + self.start_time - time;
        self.tread_rates = tread.iter().map(|u| u.rate_at(reached)).collect();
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

    /// The wheels moved with `speed` inside the step: their positions at the step's end are
    /// the model's.
    fn write_step_end_inputs(&self, values: &mut Values) {
        for (&index, &x) in self.layout.position.iter().zip(self.model.port_positions()) {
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
        let ports = self.tread_rates.len();
        let Some(split) = state.len().checked_sub(ports + 1) else {
            return Err("a saved track state is too short".into());
        };
        let (model, adapter) = state.split_at(split);
        if !adapter.iter().all(|v| v.is_finite()) {
            return Err("a saved track state holds a NaN or infinite value".into());
        }
        self.model
            .restore_dynamic_state(model)
            .map_err(|e| e.to_string())?;
        self.tread_rates = adapter[..ports].to_vec();
        self.speed_now = adapter[ports];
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
        let l = &self.layout;
        let Some(j) = (0..l.tread.len()).find(|&j| {
            output == l.contact_force[j]
                || output == l.rail_displacement[j]
                || output == l.rail_profile[j]
        }) else {
            return Ok(0.0);
        };
        let (tread, positions) = self.now(values)?;
        if input == l.tread[j] && output == l.contact_force[j] {
            return Ok(self.model.port_contact_stiffness_at(&tread, &positions)[j]);
        }
        if input == l.position[j] {
            let slope = self.model.port_rail_slopes_at(&positions)[j];
            let profile_slope = self.model.rail_profile_slopes_at(&positions)[j];
            if output == l.rail_displacement[j] {
                return Ok(slope);
            }
            if output == l.rail_profile[j] {
                return Ok(profile_slope);
            }
            let stiffness = self.model.port_contact_stiffness_at(&tread, &positions)[j];
            return Ok(-stiffness * (slope + profile_slope));
        }
        Ok(0.0)
    }

    fn write_outputs(&self, values: &mut Values) {
        // The contact forces react to the inputs as they are now (direct feedthrough).
        let read = |indices: &[usize]| -> Vec<f64> {
            indices
                .iter()
                .map(|&index| values.real_at(index).unwrap_or(f64::NAN))
                .collect()
        };
        let tread = read(&self.layout.tread);
        let positions = read(&self.layout.position);
        let contacts = self.model.port_contact_outputs_at(&tread, &positions);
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
            .port_contact_force_rates(&self.tread_rates, self.speed_now);
        for (&output, rate) in self.layout.contact_force.iter().zip(rates) {
            if index == output {
                return Ok(rate + 0.0);
            }
        }
        Err("a derivative is provided for wheel[j].contactForce only".into())
    }
}

/// Track4.fmu: the track side of WagonTrack.fmu's split pair, four wheel ports started where
/// the wagon of Wagon.fmu stands and under its static loads.
pub struct Track4;

fn track4() -> &'static PortedTrack {
    static FMU: OnceLock<PortedTrack> = OnceLock::new();
    FMU.get_or_init(|| {
        PortedTrack::new(
            "Track4",
            "Ballasted track (modal rail on pads, sleepers, ballast with shear coupling, \
             subgrade) with Hertz contact for four wheels: takes tread displacements and wheel \
             positions, gives contact forces",
            documentation::track4(),
            ConsistParameters::default(),
        )
    })
}

impl FmuAdapter for Track4 {
    fn description(&self) -> &FmuDescription {
        track4().description()
    }

    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String> {
        track4().initialize(values, start_time)
    }
}
