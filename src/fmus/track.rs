//! Track.fmu: the track with the Hertz contact springs on its own. Inputs: tread displacements,
//! wheel positions and speed; outputs: contact forces (reacting to the inputs at once), rail
//! displacements under the wheels and the monitored sleeper.

use std::sync::OnceLock;

use super::documentation;
use super::parameters::{self, CONTACT, SOLVER, TRACK};
use super::vehicle_track::{output, speed_input, wheel_output_name, MONITOR_OUTPUTS};
use crate::fmi::{
    Causality, FmuAdapter, FmuDescription, Inputs, Simulation, Values, Variability, Variable,
};
use crate::model::split::TrackSubsystem;
use crate::model::vehicle::Vehicle;
use crate::model::{InputSignal, Parameters, SleeperProbe};

pub struct Track;

fn build() -> FmuDescription {
    let defaults = Parameters::default();
    let loads = Vehicle::new(&defaults.vehicle).static_wheel_loads();
    let x0 = defaults.vehicle.initial_position;
    let start_positions = [x0, x0 - defaults.vehicle.wheelbase()];
    let mut variables = Vec::new();
    variables.extend(parameters::real_variables(TRACK));
    variables.extend(parameters::track_integer_variables());
    variables.extend(parameters::real_variables(CONTACT));
    for wheel in 1..=2 {
        variables.push(
            Variable::real(
                wheel_output_name(wheel, "staticLoad"),
                format!("Static load of wheel {wheel}: the track starts in equilibrium under it"),
                Causality::Parameter,
                Variability::Fixed,
            )
            .unit("N", Some("kN"))
            .start(loads[wheel - 1]),
        );
    }
    variables.push(parameters::monitor_variable());
    variables.extend(parameters::real_variables(SOLVER));
    for wheel in 1..=2 {
        variables.push(
            Variable::real(
                wheel_output_name(wheel, "treadDisplacement"),
                format!(
                    "Tread displacement of wheel {wheel} (wheel centre minus defect depth, \
                     downward); its value at initialization is the equilibrium datum"
                ),
                Causality::Input,
                Variability::Continuous,
            )
            .unit("m", Some("mm"))
            .start(0.0),
        );
        variables.push(
            Variable::real(
                wheel_output_name(wheel, "position"),
                format!("Position of wheel {wheel} along the rail"),
                Causality::Input,
                Variability::Continuous,
            )
            .unit("m", None)
            .start(start_positions[wheel - 1]),
        );
    }
    variables.push(speed_input(defaults.speed));
    for wheel in 1..=2 {
        let tread = wheel_output_name(wheel, "treadDisplacement");
        let position = wheel_output_name(wheel, "position");
        variables.push(
            output(
                &wheel_output_name(wheel, "contactForce"),
                &format!("Wheel-rail contact force on wheel {wheel} (>= 0)"),
                "N",
                Some("kN"),
            )
            .depends_on(&[tread.as_str(), position.as_str()]),
        );
        variables.push(
            output(
                &wheel_output_name(wheel, "railDisplacement"),
                &format!("Rail displacement under wheel {wheel} (downward)"),
                "m",
                Some("mm"),
            )
            .depends_on(&[position.as_str()]),
        );
    }
    for (name, description, unit, display) in MONITOR_OUTPUTS {
        variables.push(output(name, description, unit, display));
    }
    super::fmu_description(
        "Track",
        "Ballasted track (modal rail on pads, sleepers, ballast with shear coupling, \
                      subgrade) with Hertz wheel-rail contact: takes tread displacements and wheel \
                      positions, gives contact forces",
        variables,
        1,
        documentation::track(),
    )
}

static DESCRIPTION: OnceLock<FmuDescription> = OnceLock::new();

impl FmuAdapter for Track {
    fn description(&self) -> &FmuDescription {
        DESCRIPTION.get_or_init(build)
    }

    fn initialize(&self, values: &Values, start_time: f64) -> Result<Box<dyn Simulation>, String> {
        let mut params = Parameters::default();
        parameters::read_reals(TRACK, values, &mut params)?;
        parameters::read_reals(CONTACT, values, &mut params)?;
        parameters::read_reals(SOLVER, values, &mut params)?;
        parameters::read_track_integers(values, &mut params)?;
        let index = |name: String| values.index_of(&name);
        let tread = [
            index(wheel_output_name(1, "treadDisplacement"))?,
            index(wheel_output_name(2, "treadDisplacement"))?,
        ];
        let position = [
            index(wheel_output_name(1, "position"))?,
            index(wheel_output_name(2, "position"))?,
        ];
        let speed = values.index_of("speed")?;
        let static_loads = [
            values.real(&wheel_output_name(1, "staticLoad"))?,
            values.real(&wheel_output_name(2, "staticLoad"))?,
        ];
        let positions = [values.real_at(position[0])?, values.real_at(position[1])?];
        let datum = [values.real_at(tread[0])?, values.real_at(tread[1])?];
        let model = TrackSubsystem::new(
            &params.track,
            &params.contact,
            params.solver.max_step,
            static_loads,
            positions,
            values.real_at(speed)?,
            Some(datum),
        )
        .map_err(|e| e.to_string())?;
        let sleeper = parameters::read_monitor(values)?;
        let probe = model
            .sleeper_probe(sleeper)
            .map_err(|e| format!("monitor.sleeper: {e}"))?;
        let mut monitor_outputs = [0; 5];
        for (slot, (name, ..)) in monitor_outputs.iter_mut().zip(MONITOR_OUTPUTS) {
            *slot = values.index_of(name)?;
        }
        Ok(Box::new(TrackSimulation {
            model,
            probe,
            start_time,
            tread,
            position,
            speed,
            contact_force: [
                index(wheel_output_name(1, "contactForce"))?,
                index(wheel_output_name(2, "contactForce"))?,
            ],
            rail_displacement: [
                index(wheel_output_name(1, "railDisplacement"))?,
                index(wheel_output_name(2, "railDisplacement"))?,
            ],
            monitor_outputs,
            tread_rates: [0.0; 2],
            speed_now: values.real_at(speed)?,
        }))
    }
}

#[derive(Clone)]
struct TrackSimulation {
    model: TrackSubsystem,
    probe: SleeperProbe,
    start_time: f64,
    tread: [usize; 2],
    position: [usize; 2],
    speed: usize,
    contact_force: [usize; 2],
    rail_displacement: [usize; 2],
    monitor_outputs: [usize; 5],
    /// Tread rates and speed at the end of the last step (Taylor polynomial of the inputs),
    /// for the contact-force rate.
    tread_rates: [f64; 2],
    speed_now: f64,
}

impl Simulation for TrackSimulation {
    fn do_step(&mut self, inputs: &Inputs, time: f64, step: f64) -> Result<(), String> {
        let tread = [
            super::input_signal(inputs, self.tread[0])?,
            super::input_signal(inputs, self.tread[1])?,
        ];
        let speed = super::input_signal(inputs, self.speed)?;
        // The wheels advance with the speed inside the step: x_j(τ) = x_j + ∫ v dτ.
        let positions = [0, 1].map(|j| -> Result<InputSignal, String> {
            Ok(InputSignal {
                value: inputs.real_at(self.position[j])?,
                first: speed.value,
                second: speed.first,
            })
        });
        let positions = [positions[0].clone()?, positions[1].clone()?];
        self.model
            .advance(time + step - self.start_time, tread, positions)
            .map_err(|e| e.to_string())?;
        self.tread_rates = [tread[0].rate_at(step), tread[1].rate_at(step)];
        self.speed_now = speed.at(step);
        Ok(())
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
        Ok(())
    }

    /// Exact direct dependences: `∂P_j/∂u_j = k_H`, `∂P_j/∂x_j = −k_H ∂w_r/∂x`,
    /// `∂w_r(x_j)/∂x_j = ∂w_r/∂x`, at the state and the inputs as they are now.
    fn partial_derivative(
        &self,
        values: &Values,
        output: usize,
        input: usize,
    ) -> Result<f64, String> {
        let tread = [
            values.real_at(self.tread[0])?,
            values.real_at(self.tread[1])?,
        ];
        let positions = [
            values.real_at(self.position[0])?,
            values.real_at(self.position[1])?,
        ];
        for j in 0..2 {
            let (force, rail) = (self.contact_force[j], self.rail_displacement[j]);
            if output != force && output != rail {
                continue;
            }
            if input == self.tread[j] && output == force {
                return Ok(self.model.contact_stiffness_at(tread, positions)[j]);
            }
            if input == self.position[j] {
                let slope = self.model.rail_slopes_at(positions)[j];
                if output == rail {
                    return Ok(slope);
                }
                return Ok(-self.model.contact_stiffness_at(tread, positions)[j] * slope);
            }
        }
        Ok(0.0)
    }

    fn write_outputs(&self, values: &mut Values) {
        // The contact forces react to the inputs as they are now (direct feedthrough).
        let read = |index: usize| values.real_at(index).unwrap_or(f64::NAN);
        let tread = [read(self.tread[0]), read(self.tread[1])];
        let positions = [read(self.position[0]), read(self.position[1])];
        let forces = self.model.contact_forces_at(tread, positions);
        let rail = self.model.rail_displacements_at(positions);
        for j in 0..2 {
            let _ = values.set_real_at(self.contact_force[j], forces[j]);
            let _ = values.set_real_at(self.rail_displacement[j], rail[j]);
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
        for (&output, rate) in self.contact_force.iter().zip(rates) {
            if index == output {
                return Ok(rate);
            }
        }
        Err("a derivative is provided for wheel[j].contactForce only".into())
    }
}
