//! The registry of the FMUs this binary serves. `fmi2Instantiate` picks the adapter whose
//! GUID the host passes, so one cdylib serves every FMU (copied into each archive under its
//! model identifier).

use crate::fmi::FmuAdapter;

pub mod consist_file;
pub mod consist_fmus;
pub mod consist_track;
pub mod consist_vehicle;
pub mod detector;
pub mod documentation;
pub mod parameters;
pub mod ported_track;
pub mod real_track;
#[cfg(any(test, feature = "toy-fmu"))]
pub mod toy;
pub mod track;
pub mod vehicle;
pub mod vehicle_track;

/// The release date of this version, the FMUs' `generationDateAndTime` (fixed, so that the
/// committed model descriptions and their GUIDs do not change from build to build).
pub const RELEASE_DATE: &str = "2026-12-16T00:00:00Z";

/// The source of the model, cited in every FMU's description.
pub const SOURCE: &str = "after Uzzal, Ahmed & Rakheja, \"Dynamic analysis of railway \
                          vehicle-track interactions due to wheel flat with a pitch-plane vehicle \
                          model\"";

/// Who made the railvti FMUs, which version, under what terms (FMI 2.0 §2.2.1).
pub fn identity() -> crate::fmi::Identity {
    crate::fmi::Identity {
        author: "The railvti authors".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        copyright: "Copyright (c) 2026 the railvti authors".into(),
        license: env!("CARGO_PKG_LICENSE").into(),
        generation_tool: format!("railvti {}", env!("CARGO_PKG_VERSION")),
        generation_date_and_time: RELEASE_DATE.into(),
    }
}

/// The parts every railvti FMU shares: its identity and the source of the model in its
/// description, SI units with display units, the S1 default experiment at the paper's 78 µs
/// step, interpolated inputs.
fn fmu_description(
    model_identifier: &str,
    description: &str,
    variables: Vec<crate::fmi::Variable>,
    max_output_derivative_order: u32,
    documentation: String,
) -> crate::fmi::FmuDescription {
    crate::fmi::FmuDescription {
        model_identifier: model_identifier.into(),
        model_name: model_identifier.into(),
        description: format!("{description} ({SOURCE})"),
        identity: identity(),
        variables,
        default_experiment: crate::fmi::DefaultExperiment {
            start_time: 0.0,
            stop_time: crate::model::Scenario::S1.duration(),
            step_size: crate::model::Parameters::default().solver.max_step,
        },
        can_interpolate_inputs: true,
        max_output_derivative_order,
        units: standard_units(),
        documentation: Some(documentation),
    }
}

/// An input over the coming step: its value and the derivatives the host set with
/// `fmi2SetRealInputDerivatives` (0 where none).
fn input_signal(
    inputs: &crate::fmi::Inputs,
    index: usize,
) -> Result<crate::model::InputSignal, String> {
    Ok(crate::model::InputSignal {
        value: inputs.real_at(index)?,
        first: inputs.derivative_at(index, 1),
        second: inputs.derivative_at(index, 2),
    })
}

/// A Real output bound to the model quantity it reports. Declared once, it gives the variable
/// of the table, its value reference (returned by the table build) and its value at every
/// communication point (`value` over the model's output struct `T`), and, where the FMU
/// provides one, its first derivative (`rate` over `R`, FMI 2.0 §4.2.1
/// `fmi2GetRealOutputDerivatives`).
///
/// A per-wheel output is named `wheel[j].<name>`; its description may say `{j}` (1 or 2)
/// and `{which}` (front or rear).
pub struct Output<T: 'static, R: 'static = T> {
    pub name: &'static str,
    pub description: &'static str,
    pub unit: &'static str,
    pub display_unit: Option<&'static str>,
    pub value: fn(&T) -> f64,
    pub rate: Option<fn(&R) -> f64>,
    /// Per-wheel outputs: the same wheel's inputs it reacts to in the same instant (direct
    /// feedthrough, `<ModelStructure>` dependencies).
    pub depends_on: &'static [&'static str],
}

/// A Real input. A per-wheel input is named `wheel[j].<name>` like a per-wheel output.
pub struct Input {
    pub name: &'static str,
    pub description: &'static str,
    pub unit: &'static str,
    pub display_unit: Option<&'static str>,
    pub min: Option<f64>,
}

/// The `speed` input every FMU has.
pub const SPEED: Input = Input {
    name: "speed",
    description: "Vehicle speed along the rail (pure rolling); 0 = standstill, negative = \
                  running backwards",
    unit: "m/s",
    display_unit: Some("km/h"),
    min: None,
};

/// `acceleration`: what the longitudinal load transfer follows (VehicleTrack.fmu, Vehicle.fmu).
pub const ACCELERATION: Input = Input {
    name: "acceleration",
    description: "Forward acceleration of the vehicle (negative when braking) for the \
                  longitudinal load transfer, pitch moment M_a = -a (M_c h_p + M_t h_t) on the \
                  bogie; a derivative of speed is never used in its place",
    unit: "m/s2",
    display_unit: None,
    min: None,
};

/// `wheel[j].slipVelocity`: the wheel's rotation (VehicleTrack.fmu, Vehicle.fmu).
pub const SLIP_VELOCITY: Input = Input {
    name: "slipVelocity",
    description: "Slip velocity v - omega_j R of wheel {j} (0 rolling, = speed locked): its flat \
                  turns through the rolled distance s_j, the integral of speed - slipVelocity",
    unit: "m/s",
    display_unit: None,
    min: None,
};

/// The motion over the coming step from the `speed`, `acceleration` and
/// `wheel[j].slipVelocity` inputs at `speed`, `acceleration`, `slip` (with their derivatives).
fn motion_signal(
    inputs: &crate::fmi::Inputs,
    speed: usize,
    acceleration: usize,
    slip: [usize; 2],
) -> Result<crate::model::Motion, String> {
    Ok(crate::model::Motion {
        speed: input_signal(inputs, speed)?,
        acceleration: input_signal(inputs, acceleration)?,
        slip: [
            input_signal(inputs, slip[0])?,
            input_signal(inputs, slip[1])?,
        ],
    })
}

/// The monitored sleeper (`monitor.sleeper`), reported by VehicleTrack.fmu and Track.fmu.
pub const MONITOR: &[Output<crate::model::SleeperResponse>] = &[
    Output {
        name: "monitor.padForce",
        description: "Rail pad force F_p,i at the monitored sleeper (eq. 7 of the documentation)",
        unit: "N",
        display_unit: Some("kN"),
        value: |r| r.pad_force,
        rate: None,
        depends_on: &[],
    },
    Output {
        name: "monitor.ballastForce",
        description: "Ballast force F_b + S at the monitored sleeper (eq. 10 of the documentation)",
        unit: "N",
        display_unit: Some("kN"),
        value: |r| r.ballast_force,
        rate: None,
        depends_on: &[],
    },
    Output {
        name: "monitor.railDisplacement",
        description: "Rail displacement above the monitored sleeper",
        unit: "m",
        display_unit: Some("mm"),
        value: |r| r.rail_displacement,
        rate: None,
        depends_on: &[],
    },
    Output {
        name: "monitor.sleeperDisplacement",
        description: "Displacement of the monitored sleeper",
        unit: "m",
        display_unit: Some("mm"),
        value: |r| r.sleeper_displacement,
        rate: None,
        depends_on: &[],
    },
    Output {
        name: "monitor.ballastDisplacement",
        description: "Displacement of the ballast block under the monitored sleeper",
        unit: "m",
        display_unit: Some("mm"),
        value: |r| r.ballast_displacement,
        rate: None,
        depends_on: &[],
    },
];

/// The car body and bogie outputs VehicleTrack.fmu and Vehicle.fmu share. `{datum}` in a
/// description says where the displacements are measured from (`Table::body_outputs`).
const BODY_OUTPUTS: &[Output<crate::model::BodyOutputs>] = &[
    Output {
        name: "carBody.displacement",
        description: "Car body displacement w_c (downward){datum}",
        unit: "m",
        display_unit: Some("mm"),
        value: |b| b.car_body_displacement,
        rate: None,
        depends_on: &[],
    },
    Output {
        name: "bogie.displacement",
        description: "Bogie displacement w_t (downward){datum}",
        unit: "m",
        display_unit: Some("mm"),
        value: |b| b.bogie_displacement,
        rate: None,
        depends_on: &[],
    },
    Output {
        name: "bogie.pitch",
        description: "Bogie pitch angle psi (positive lowers the front)",
        unit: "rad",
        display_unit: None,
        value: |b| b.bogie_pitch,
        rate: None,
        depends_on: &[],
    },
];

/// The name of a per-wheel variable (`wheel` 1-based).
pub(crate) fn wheel_name(wheel: usize, field: &str) -> String {
    format!("wheel[{wheel}].{field}")
}

/// Which of the quarter car's two wheels: `front` or `rear`.
fn front_or_rear(wheel: usize) -> &'static str {
    if wheel == 1 {
        "front"
    } else {
        "rear"
    }
}

/// A description template with `{j}` (the 1-based number) and `{which}` (the words that
/// say which one) filled in.
fn placed_description(template: &str, number: usize, which: &str) -> String {
    template
        .replace("{j}", &number.to_string())
        .replace("{which}", which)
}

/// Where a variable of a group sits: the prefix of its name (`wheel[3].`, `car[2].carBody.`,
/// empty for a global one), its 1-based number for `{j}` and the words for `{which}` in its
/// description. Its `depends_on` inputs get the same prefix.
pub(crate) struct Place {
    pub prefix: String,
    pub number: usize,
    pub which: String,
}

impl Place {
    /// A global variable: no prefix.
    pub(crate) fn global() -> Place {
        Place {
            prefix: String::new(),
            number: 0,
            which: String::new(),
        }
    }

    /// Wheel `j` (1-based), `which` saying which wheel it is.
    pub(crate) fn wheel(j: usize, which: impl Into<String>) -> Place {
        Place {
            prefix: wheel_name(j, ""),
            number: j,
            which: which.into(),
        }
    }

    fn name(&self, field: &str) -> String {
        format!("{}{field}", self.prefix)
    }

    fn description(&self, template: &str) -> String {
        placed_description(template, self.number, &self.which)
    }
}

/// Writes an output or calculated parameter. Adding +0 turns a -0 into +0 and leaves every
/// other value (NaN included) as it is: a zero is published without a sign.
pub(crate) fn publish(values: &mut crate::fmi::Values, index: usize, value: f64) {
    let _ = values.set_real_at(index, value + 0.0);
}

/// Outputs bound in a row of value references, written together.
pub struct OutputBlock<T: 'static, R: 'static = T> {
    first: usize,
    outputs: &'static [Output<T, R>],
}

impl<T, R> Clone for OutputBlock<T, R> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T, R> Copy for OutputBlock<T, R> {}

impl<T, R> OutputBlock<T, R> {
    /// Writes every output of the block from `source`.
    pub fn write(&self, values: &mut crate::fmi::Values, source: &T) {
        for (offset, output) in self.outputs.iter().enumerate() {
            publish(values, self.first + offset, (output.value)(source));
        }
    }

    /// The output at value reference `index`, if it is in this block.
    pub fn find(&self, index: usize) -> Option<&'static Output<T, R>> {
        index
            .checked_sub(self.first)
            .and_then(|offset| self.outputs.get(offset))
    }
}

/// The first derivative of the output at `index` among `blocks`, each with the rates of its
/// source; `what` names the outputs that have one, for the message of a refused request.
fn output_rate<T, R>(
    blocks: &[OutputBlock<T, R>],
    rates: impl Fn(usize) -> R,
    index: usize,
    order: i32,
    what: &str,
) -> Result<f64, String> {
    if order != 1 {
        return Err(format!(
            "only first derivatives are provided, not order {order}"
        ));
    }
    for (block_index, block) in blocks.iter().enumerate() {
        if let Some(rate) = block.find(index).and_then(|output| output.rate) {
            return Ok(rate(&rates(block_index)) + 0.0);
        }
    }
    Err(format!("a derivative is provided for {what} only"))
}

/// An FMU's variable table while it is built: each push returns the value reference of what
/// it pushed (its position in the table, FMI 2.0 §2.2.7), which the adapter keeps, so no
/// adapter ever looks a variable up by name.
#[derive(Default)]
pub(crate) struct Table {
    variables: Vec<crate::fmi::Variable>,
}

impl Table {
    pub(crate) fn push(&mut self, variable: crate::fmi::Variable) -> usize {
        self.variables.push(variable);
        self.variables.len() - 1
    }

    pub(crate) fn extend(&mut self, variables: impl IntoIterator<Item = crate::fmi::Variable>) {
        self.variables.extend(variables);
    }

    /// A Real input (`wheel`: `Some(j)` for `wheel[j].<name>`) starting at `start`.
    pub(crate) fn input(&mut self, input: &Input, wheel: Option<usize>, start: f64) -> usize {
        let place = match wheel {
            Some(j) => Place::wheel(j, front_or_rear(j)),
            None => Place::global(),
        };
        self.input_at(input, &place, start)
    }

    /// A Real input at `place`, starting at `start`.
    pub(crate) fn input_at(&mut self, input: &Input, place: &Place, start: f64) -> usize {
        self.push(
            crate::fmi::Variable::real(
                place.name(input.name),
                place.description(input.description),
                crate::fmi::Causality::Input,
                crate::fmi::Variability::Continuous,
            )
            .unit(input.unit, input.display_unit)
            .bounds(input.min, None)
            .start(start),
        )
    }

    /// The same input for wheel 1 and wheel 2.
    pub(crate) fn wheel_inputs(&mut self, input: &Input, start: [f64; 2]) -> [usize; 2] {
        [1, 2].map(|j| self.input(input, Some(j), start[j - 1]))
    }

    /// One output (`wheel` as for `input`).
    pub(crate) fn output<T, R>(&mut self, output: &Output<T, R>, wheel: Option<usize>) -> usize {
        let place = match wheel {
            Some(j) => Place::wheel(j, front_or_rear(j)),
            None => Place::global(),
        };
        self.output_at(output, &place)
    }

    /// One output at `place`.
    pub(crate) fn output_at<T, R>(&mut self, output: &Output<T, R>, place: &Place) -> usize {
        let mut variable = crate::fmi::Variable::real(
            place.name(output.name),
            place.description(output.description),
            crate::fmi::Causality::Output,
            crate::fmi::Variability::Continuous,
        )
        .unit(output.unit, output.display_unit);
        variable.dependencies = output
            .depends_on
            .iter()
            .map(|input| place.name(input))
            .collect();
        self.push(variable)
    }

    /// A block of outputs in a row at `place`.
    pub(crate) fn outputs_at<T, R>(
        &mut self,
        outputs: &'static [Output<T, R>],
        place: &Place,
    ) -> OutputBlock<T, R> {
        let first = self.variables.len();
        for output in outputs {
            self.output_at(output, place);
        }
        OutputBlock { first, outputs }
    }

    /// A block of outputs in a row (`wheel` as for `input`).
    pub(crate) fn outputs<T, R>(
        &mut self,
        outputs: &'static [Output<T, R>],
        wheel: Option<usize>,
    ) -> OutputBlock<T, R> {
        let place = match wheel {
            Some(j) => Place::wheel(j, front_or_rear(j)),
            None => Place::global(),
        };
        self.outputs_at(outputs, &place)
    }

    /// The car body and bogie outputs (`BODY_OUTPUTS`), their displacements measured from
    /// `datum` (what follows "(downward)" in their descriptions; empty for the track's datum).
    pub(crate) fn body_outputs(&mut self, datum: &str) -> OutputBlock<crate::model::BodyOutputs> {
        let block = self.outputs(BODY_OUTPUTS, None);
        for variable in &mut self.variables[block.first..] {
            variable.description = variable.description.replace("{datum}", datum);
        }
        block
    }

    /// The same block for wheel 1, then for wheel 2.
    pub(crate) fn wheel_outputs<T, R>(
        &mut self,
        outputs: &'static [Output<T, R>],
    ) -> [OutputBlock<T, R>; 2] {
        [1, 2].map(|j| self.outputs(outputs, Some(j)))
    }

    /// Lets `amend` change any variable pushed so far (a description that depends on the FMU).
    pub(crate) fn amend_descriptions(&mut self, amend: impl FnMut(&mut crate::fmi::Variable)) {
        self.variables.iter_mut().for_each(amend);
    }

    pub(crate) fn into_variables(self) -> Vec<crate::fmi::Variable> {
        self.variables
    }
}

/// The monitored sleeper: its probe and the `monitor.*` outputs it feeds.
#[derive(Clone)]
pub(crate) struct Monitor {
    probe: crate::model::SleeperProbe,
    outputs: OutputBlock<crate::model::SleeperResponse>,
}

impl Monitor {
    /// The probe of the sleeper `monitor.sleeper` names, from the model's `probe`.
    pub(crate) fn new<E: std::fmt::Display>(
        values: &crate::fmi::Values,
        outputs: OutputBlock<crate::model::SleeperResponse>,
        probe: impl FnOnce(i64) -> Result<crate::model::SleeperProbe, E>,
    ) -> Result<Monitor, String> {
        let sleeper = parameters::read_monitor(values)?;
        let probe = probe(sleeper).map_err(|e| format!("monitor.sleeper: {e}"))?;
        Ok(Monitor { probe, outputs })
    }

    pub(crate) fn probe(&self) -> &crate::model::SleeperProbe {
        &self.probe
    }

    /// The probe, for the model to make it fit the window after it moved.
    pub(crate) fn probe_mut(&mut self) -> &mut crate::model::SleeperProbe {
        &mut self.probe
    }

    pub(crate) fn write(
        &self,
        values: &mut crate::fmi::Values,
        response: &crate::model::SleeperResponse,
    ) {
        self.outputs.write(values, response);
    }
}

/// The units of the railvti FMUs, SI inside, with the display units engineers read.
pub fn standard_units() -> Vec<crate::fmi::UnitDefinition> {
    use crate::fmi::{BaseUnit, UnitDefinition};
    let unit = UnitDefinition::new;
    let b = |kg: i32, m: i32, s: i32| {
        Some(BaseUnit {
            kg,
            m,
            s,
            ..BaseUnit::default()
        })
    };
    vec![
        unit("N", b(1, 1, -2), &[("kN", 1e-3)]),
        unit("m", b(0, 1, 0), &[("mm", 1e3)]),
        unit("m/s", b(0, 1, -1), &[("km/h", 3.6)]),
        unit("m/s2", b(0, 1, -2), &[]),
        unit("kg", b(1, 0, 0), &[]),
        unit("kg.m2", b(1, 2, 0), &[]),
        unit("N/m", b(1, 0, -2), &[("MN/m", 1e-6)]),
        unit("N.s/m", b(1, 0, -1), &[("kN.s/m", 1e-3)]),
        // kg·m^-0.5·s^-2: not expressible with the integer exponents of <BaseUnit>.
        unit("N/m1.5", None, &[]),
        unit("kg/m", b(1, -1, 0), &[]),
        unit("N.m2", b(1, 3, -2), &[]),
        unit(
            "rad",
            Some(BaseUnit {
                rad: 1,
                ..BaseUnit::default()
            }),
            &[],
        ),
        unit("s", b(0, 0, 1), &[]),
    ]
}

/// The FMUs that are packaged and shipped.
pub fn adapters() -> &'static [&'static dyn FmuAdapter] {
    &[
        &vehicle_track::VehicleTrack,
        &vehicle::Vehicle,
        &track::Track,
        &consist_track::WagonTrack,
        &consist_vehicle::Wagon,
        &ported_track::Track4,
    ]
}

/// What `fmi2Instantiate` may instantiate: the shipped FMUs plus, in test builds or with the
/// `toy-fmu` feature (never in shipped binaries), the toy oscillator.
pub fn instantiable_adapters() -> &'static [&'static dyn FmuAdapter] {
    #[cfg(any(test, feature = "toy-fmu"))]
    {
        static ALL: std::sync::OnceLock<Vec<&'static dyn FmuAdapter>> = std::sync::OnceLock::new();
        ALL.get_or_init(|| {
            let mut all = adapters().to_vec();
            all.push(&toy::ToyOscillator);
            all
        })
    }
    #[cfg(not(any(test, feature = "toy-fmu")))]
    {
        adapters()
    }
}
