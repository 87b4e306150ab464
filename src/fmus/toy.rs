//! A damped oscillator FMU that exercises the FMI layer in tests: fixed, tunable and
//! Integer parameters, a calculated parameter, an input with derivatives, outputs with and
//! without direct feedthrough, output derivatives and a step that can fail or panic.
//! Only compiled for tests and with the `toy-fmu` feature; never shipped.

use std::sync::OnceLock;

use crate::fmi::{
    Causality, DefaultExperiment, FmuAdapter, FmuDescription, Inputs, Simulation, Values,
    Variability, Variable,
};

pub struct ToyOscillator;

/// An input value that makes `do_step` fail, and one that makes it panic.
pub const FAILING_FORCE: f64 = 666.0;
pub const PANICKING_FORCE: f64 = 999.0;

fn build() -> FmuDescription {
    use Causality::*;
    use Variability::*;
    FmuDescription {
        model_identifier: "ToyOscillator".into(),
        model_name: "ToyOscillator".into(),
        description: "Damped mass-spring oscillator m x'' + c x' + k x = F (test FMU) <&>".into(),
        identity: Default::default(),
        variables: vec![
            Variable::real("toy.mass", "Mass m", Parameter, Fixed)
                .unit("kg", None)
                .bounds(Some(1e-6), Some(1e6))
                .start(1.0),
            Variable::real("toy.stiffness", "Spring stiffness k", Parameter, Tunable)
                .unit("N/m", Some("MN/m"))
                .bounds(Some(0.0), None)
                .start(100.0),
            Variable::real("toy.damping", "Damping coefficient c", Parameter, Fixed)
                .unit("N.s/m", Some("kN.s/m"))
                .bounds(Some(0.0), None)
                .start(1.0),
            Variable::integer(
                "toy.substeps",
                "Integration substeps per communication step",
                Parameter,
                Fixed,
            )
            .integer_bounds(Some(1), Some(1000))
            .start_integer(10),
            Variable::real("toy.x0", "Initial position", Parameter, Fixed)
                .unit("m", Some("mm"))
                .start(0.01),
            Variable::real(
                "toy.period",
                "Undamped period 2 pi sqrt(m/k)",
                CalculatedParameter,
                Fixed,
            )
            .unit("s", None),
            Variable::real("force", "External force F", Input, Continuous)
                .unit("N", Some("kN"))
                .start(0.0),
            Variable::real("position", "Position x (positive down)", Output, Continuous)
                .unit("m", Some("mm")),
            Variable::real("velocity", "Velocity x'", Output, Continuous).unit("m/s", Some("km/h")),
            Variable::real(
                "springForce",
                "Force in the spring and damper k x + c x' + F",
                Output,
                Continuous,
            )
            .unit("N", Some("kN"))
            .depends_on(&["force"]),
        ],
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            step_size: 1e-3,
        },
        can_interpolate_inputs: true,
        max_output_derivative_order: 1,
        units: super::standard_units(),
        documentation: Some("A test oscillator: `m x'' + c x' + k x = F`.".into()),
    }
}

#[derive(Clone)]
struct Indices {
    stiffness: usize,
    force: usize,
    period: usize,
    position: usize,
    velocity: usize,
    spring_force: usize,
}

static DESCRIPTION: OnceLock<FmuDescription> = OnceLock::new();

impl FmuAdapter for ToyOscillator {
    fn description(&self) -> &FmuDescription {
        DESCRIPTION.get_or_init(build)
    }

    fn initialize(&self, values: &Values, _start_time: f64) -> Result<Box<dyn Simulation>, String> {
        let indices = Indices {
            stiffness: values.index_of("toy.stiffness")?,
            force: values.index_of("force")?,
            period: values.index_of("toy.period")?,
            position: values.index_of("position")?,
            velocity: values.index_of("velocity")?,
            spring_force: values.index_of("springForce")?,
        };
        let stiffness = values.real_at(indices.stiffness)?;
        if stiffness <= 0.0 {
            return Err(format!("toy.stiffness must be > 0, got {stiffness}"));
        }
        Ok(Box::new(Oscillator {
            mass: values.real("toy.mass")?,
            stiffness,
            damping: values.real("toy.damping")?,
            substeps: values.integer("toy.substeps")?,
            position: values.real("toy.x0")?,
            velocity: 0.0,
            force: values.real_at(indices.force)?,
            indices,
        }))
    }
}

#[derive(Clone)]
struct Oscillator {
    mass: f64,
    stiffness: f64,
    damping: f64,
    substeps: i32,
    position: f64,
    velocity: f64,
    force: f64,
    indices: Indices,
}

impl Simulation for Oscillator {
    fn do_step(&mut self, inputs: &Inputs, _time: f64, step: f64) -> Result<(), String> {
        let force = inputs.real_at(self.indices.force)?;
        if force == FAILING_FORCE {
            return Err(format!("force = {force} N is refused by the toy"));
        }
        if force == PANICKING_FORCE {
            panic!("the toy panics on purpose (force = {force}, %s%n)");
        }
        // A tunable parameter may have been changed since the last step.
        self.stiffness = inputs.real_at(self.indices.stiffness)?;
        let slope = inputs.derivative_at(self.indices.force, 1);
        let curvature = inputs.derivative_at(self.indices.force, 2);
        let n = self.substeps.max(1);
        let h = step / f64::from(n);
        for k in 0..n {
            let t = h * f64::from(k);
            let f = force + slope * t + 0.5 * curvature * t * t;
            // Semi-implicit Euler.
            let acceleration =
                (f - self.stiffness * self.position - self.damping * self.velocity) / self.mass;
            self.velocity += h * acceleration;
            self.position += h * self.velocity;
        }
        self.force = force + slope * step + 0.5 * curvature * step * step;
        Ok(())
    }

    fn write_outputs(&self, values: &mut Values) {
        let i = &self.indices;
        let period = 2.0 * std::f64::consts::PI * (self.mass / self.stiffness).sqrt();
        let spring = self.stiffness * self.position + self.damping * self.velocity + self.force;
        for (index, value) in [
            (i.period, period),
            (i.position, self.position),
            (i.velocity, self.velocity),
            (i.spring_force, spring),
        ] {
            let _ = values.set_real_at(index, value);
        }
    }

    fn clone_box(&self) -> Box<dyn Simulation> {
        Box::new(self.clone())
    }

    fn dynamic_state(&self) -> Vec<f64> {
        vec![self.stiffness, self.position, self.velocity, self.force]
    }

    fn restore_dynamic_state(&mut self, state: &[f64]) -> Result<(), String> {
        match state {
            [stiffness, position, velocity, force] if state.iter().all(|v| v.is_finite()) => {
                (self.stiffness, self.position, self.velocity, self.force) =
                    (*stiffness, *position, *velocity, *force);
                Ok(())
            }
            _ => Err(format!("a toy state holds 4 finite values, got {state:?}")),
        }
    }

    /// `springForce = k x + c x' + F` reacts to `force` with slope 1.
    fn partial_derivative(
        &self,
        _values: &Values,
        output: usize,
        input: usize,
    ) -> Result<f64, String> {
        Ok(
            if output == self.indices.spring_force && input == self.indices.force {
                1.0
            } else {
                0.0
            },
        )
    }

    fn output_derivative(&self, index: usize, order: i32) -> Result<f64, String> {
        match (index == self.indices.position, order) {
            (true, 1) => Ok(self.velocity),
            _ => Err(format!(
                "no derivative of order {order} for variable {index}"
            )),
        }
    }
}
