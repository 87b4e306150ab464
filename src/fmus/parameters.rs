//! The model parameters as FMU variables: one table binds each structured name to its field of
//! `model::Parameters`, its unit and its description. The start values are read from
//! `Parameters::default()` (Table 1 and scenario S1), so the XML, the FMU and the library share
//! one source for names and defaults.

use crate::fmi::{Causality, EnumerationItem, EnumerationType, Values, Variability, Variable};
use crate::model::params::{
    Flat, Parameters, SolverMethod, WagonBody, MAX_FLATS_PER_WHEEL, MAX_MODES, MAX_SLEEPERS,
};

/// A Real parameter bound to a field of `P` (`Parameters`, or a wagon's `WagonBody`).
pub struct RealParameter<P: 'static = Parameters> {
    pub name: &'static str,
    pub description: &'static str,
    pub unit: &'static str,
    pub display_unit: Option<&'static str>,
    pub field: fn(&mut P) -> &mut f64,
}

macro_rules! real {
    ($name:literal, $desc:literal, $unit:literal, $display:expr, |$p:ident| $field:expr) => {
        real!($name, $desc, $unit, $display, |$p: Parameters| $field)
    };
    ($name:literal, $desc:literal, $unit:literal, $display:expr, |$p:ident: $ty:ty| $field:expr) => {
        RealParameter {
            name: $name,
            description: $desc,
            unit: $unit,
            display_unit: $display,
            field: |$p: &mut $ty| &mut $field,
        }
    };
}

/// `vehicle.*` (MODEL.md "Vehicle", Table 1).
pub const VEHICLE: &[RealParameter] = &[
    real!(
        "vehicle.carBodyMass",
        "Car body mass of the quarter car M_c",
        "kg",
        None,
        |p| p.vehicle.car_body_mass
    ),
    real!(
        "vehicle.bogieMass",
        "Bogie (side frame) mass M_t",
        "kg",
        None,
        |p| p.vehicle.bogie_mass
    ),
    real!("vehicle.wheelMass", "Wheel mass M_w", "kg", None, |p| p
        .vehicle
        .wheel_mass),
    real!(
        "vehicle.bogiePitchInertia",
        "Bogie pitch inertia J_t",
        "kg.m2",
        None,
        |p| p.vehicle.bogie_pitch_inertia
    ),
    real!(
        "vehicle.primaryStiffness",
        "Primary suspension stiffness K_s1",
        "N/m",
        Some("MN/m"),
        |p| p.vehicle.primary_stiffness
    ),
    real!(
        "vehicle.primaryDamping",
        "Primary suspension damping C_s1",
        "N.s/m",
        Some("kN.s/m"),
        |p| p.vehicle.primary_damping
    ),
    real!(
        "vehicle.secondaryStiffness",
        "Secondary suspension stiffness K_s2",
        "N/m",
        Some("MN/m"),
        |p| p.vehicle.secondary_stiffness
    ),
    real!(
        "vehicle.secondaryDamping",
        "Secondary suspension damping C_s2",
        "N.s/m",
        Some("kN.s/m"),
        |p| p.vehicle.secondary_damping
    ),
    real!(
        "vehicle.frontWheelDistance",
        "Distance l_f of the front wheel ahead of the bogie centre",
        "m",
        None,
        |p| p.vehicle.front_wheel_distance
    ),
    real!(
        "vehicle.rearWheelDistance",
        "Distance l_r of the rear wheel behind the bogie centre",
        "m",
        None,
        |p| p.vehicle.rear_wheel_distance
    ),
    real!(
        "vehicle.wheelRadius",
        "Wheel radius R",
        "m",
        Some("mm"),
        |p| p.vehicle.wheel_radius
    ),
    real!(
        "vehicle.initialPosition",
        "Position x_0 of the front wheel along the rail at t = 0",
        "m",
        None,
        |p| p.vehicle.initial_position
    ),
    real!(
        "vehicle.pivotHeight",
        "Height h_p of the car body's pivot on the bogie above the axles (longitudinal load \
         transfer; 0 = none)",
        "m",
        None,
        |p| p.vehicle.pivot_height
    ),
    real!(
        "vehicle.bogieCentreHeight",
        "Height h_t of the bogie's centre of mass above the axles (longitudinal load transfer)",
        "m",
        None,
        |p| p.vehicle.bogie_centre_height
    ),
];

/// The name of the front wheel's position among `VEHICLE`: one per vehicle, not per car.
pub const INITIAL_POSITION: &str = "vehicle.initialPosition";

/// What a wagon has beyond `VEHICLE` (MODEL.md "Wagons and trains"), bound to its `WagonBody`.
pub const WAGON_BODY: &[RealParameter<WagonBody>] = &[
    real!(
        "vehicle.carBodyPitchInertia",
        "Car body pitch inertia J_c (the whole body's share on the rail)",
        "kg.m2",
        None,
        |b: WagonBody| b.car_body_pitch_inertia
    ),
    real!(
        "vehicle.bogieCentreDistance",
        "Distance 2 l_c between the two bogie centres",
        "m",
        None,
        |b: WagonBody| b.bogie_centre_distance
    ),
    real!(
        "vehicle.carLength",
        "Car length L_car over couplers: the next car's front wheel is this far behind this \
         car's",
        "m",
        None,
        |b: WagonBody| b.car_length
    ),
    real!(
        "vehicle.centreOfMassHeight",
        "Height h_c of the car body's centre of mass above the axles (its pitch moment under \
         an acceleration, -a M_c (h_c - h_p))",
        "m",
        None,
        |b: WagonBody| b.centre_of_mass_height
    ),
];

/// The description of a wagon's `vehicle.carBodyMass` (`VEHICLE` describes the quarter car's).
pub const WAGON_BODY_MASS: &str = "Car body mass M_c of the wagon, the whole body's share on \
                                   the rail (two quarter-car shares by default); each wheel \
                                   carries (M_c/4 + M_t/2 + M_w) g at rest";

/// `contact.*`.
pub const CONTACT: &[RealParameter] = &[real!(
    "contact.hertzCoefficient",
    "Hertz contact coefficient C_H in P = C_H max(0, compression)^1.5",
    "N/m1.5",
    None,
    |p| p.contact.hertz_coefficient
)];

/// `track.*` Real parameters (MODEL.md "Track", Table 1).
pub const TRACK: &[RealParameter] = &[
    real!(
        "track.railMassPerLength",
        "Rail mass per length m_r",
        "kg/m",
        None,
        |p| p.track.rail_mass_per_length
    ),
    real!(
        "track.railBendingStiffness",
        "Rail bending stiffness EI",
        "N.m2",
        None,
        |p| p.track.rail_bending_stiffness
    ),
    real!(
        "track.sleeperMass",
        "Half sleeper mass M_s",
        "kg",
        None,
        |p| p.track.sleeper_mass
    ),
    real!(
        "track.ballastMass",
        "Ballast block mass M_b",
        "kg",
        None,
        |p| p.track.ballast_mass
    ),
    real!(
        "track.padStiffness",
        "Rail pad stiffness K_p",
        "N/m",
        Some("MN/m"),
        |p| p.track.pad_stiffness
    ),
    real!(
        "track.padDamping",
        "Rail pad damping C_p",
        "N.s/m",
        Some("kN.s/m"),
        |p| p.track.pad_damping
    ),
    real!(
        "track.ballastStiffness",
        "Ballast stiffness K_b",
        "N/m",
        Some("MN/m"),
        |p| p.track.ballast_stiffness
    ),
    real!(
        "track.ballastDamping",
        "Ballast damping C_b",
        "N.s/m",
        Some("kN.s/m"),
        |p| p.track.ballast_damping
    ),
    real!(
        "track.ballastShearStiffness",
        "Ballast shear stiffness K_w between neighbouring blocks",
        "N/m",
        Some("MN/m"),
        |p| p.track.ballast_shear_stiffness
    ),
    real!(
        "track.ballastShearDamping",
        "Ballast shear damping C_w between neighbouring blocks",
        "N.s/m",
        Some("kN.s/m"),
        |p| p.track.ballast_shear_damping
    ),
    real!(
        "track.subgradeStiffness",
        "Subgrade stiffness K_f",
        "N/m",
        Some("MN/m"),
        |p| p.track.subgrade_stiffness
    ),
    real!(
        "track.subgradeDamping",
        "Subgrade damping C_f",
        "N.s/m",
        Some("kN.s/m"),
        |p| p.track.subgrade_damping
    ),
    real!(
        "track.sleeperSpacing",
        "Sleeper spacing l_s (sleeper i at x = i l_s)",
        "m",
        None,
        |p| p.track.sleeper_spacing
    ),
];

/// `solver.maxStep`.
pub const SOLVER: &[RealParameter] = &[real!(
    "solver.maxStep",
    "Largest integration step inside a communication step",
    "s",
    None,
    |p| p.solver.max_step
)];

/// The FMI enumeration of `solver.method`; item names and values come from `SolverMethod`.
pub static SOLVER_METHOD_TYPE: EnumerationType = EnumerationType {
    name: "SolverMethod",
    description: "Integration scheme of the equations of motion",
    items: &[
        EnumerationItem {
            name: SolverMethod::Rk4.name(),
            value: SolverMethod::Rk4.value(),
            description: "Classical fourth-order Runge-Kutta on the whole state (the paper's \
                          scheme); the stiffest rail mode bounds solver.maxStep",
        },
        EnumerationItem {
            name: SolverMethod::Exponential.name(),
            value: SolverMethod::Exponential.value(),
            description: "Fourth-order exponential Runge-Kutta: each linear track block is \
                          propagated exactly, so any track.modeCount runs at any solver.maxStep",
        },
    ],
};

/// `solver.method` (FMUs that hold the track).
pub fn solver_method_variable() -> Variable {
    Variable::enumeration(
        "solver.method",
        "Integration scheme: rk4 (1) classical Runge-Kutta, its step bounded by the stiffest \
         rail mode; exponential (2) exact propagation of the linear track, any mode count at \
         any step",
        Causality::Parameter,
        Variability::Fixed,
        &SOLVER_METHOD_TYPE,
    )
    .start_integer(Parameters::default().solver.method.value())
}

pub fn read_solver_method(values: &Values, params: &mut Parameters) -> Result<(), String> {
    let value = values.integer("solver.method")?;
    params.solver.method = SolverMethod::from_value(value).ok_or_else(|| {
        format!(
            "solver.method: {value} is not an item of {} ({})",
            SOLVER_METHOD_TYPE.name,
            SOLVER_METHOD_TYPE.items_text()
        )
    })?;
    Ok(())
}

/// Variables for a group of Real parameters, started at the library defaults.
pub fn real_variables(group: &[RealParameter]) -> Vec<Variable> {
    real_variables_named(group, &Parameters::default(), str::to_owned)
}

/// Variables for Real parameters, started at their values in `defaults`, each named
/// `name(p.name)` (a car's prefix in a consist).
pub fn real_variables_named<'a, P: Clone + 'static>(
    group: impl IntoIterator<Item = &'a RealParameter<P>>,
    defaults: &P,
    name: impl Fn(&str) -> String,
) -> Vec<Variable> {
    let mut defaults = defaults.clone();
    group
        .into_iter()
        .map(|p| {
            let start = *(p.field)(&mut defaults);
            Variable::real(
                name(p.name),
                p.description,
                Causality::Parameter,
                Variability::Fixed,
            )
            .unit(p.unit, p.display_unit)
            .start(start)
        })
        .collect()
}

/// Reads a group of Real parameters from the FMU values into `params`.
pub fn read_reals(
    group: &[RealParameter],
    values: &Values,
    params: &mut Parameters,
) -> Result<(), String> {
    read_reals_named(group, values, params, str::to_owned)
}

/// Reads Real parameters named `name(p.name)` from the FMU values into `target`.
pub fn read_reals_named<'a, P: 'static>(
    group: impl IntoIterator<Item = &'a RealParameter<P>>,
    values: &Values,
    target: &mut P,
    name: impl Fn(&str) -> String,
) -> Result<(), String> {
    for p in group {
        *(p.field)(target) = values.real(&name(p.name))?;
    }
    Ok(())
}

/// `track.sleeperCount` and `track.modeCount`, bounded so that absurd values are refused by the
/// set call itself, before anything is allocated, and `track.travelling`.
pub fn track_integer_variables() -> Vec<Variable> {
    let defaults = Parameters::default();
    let max_sleepers = i32::try_from(MAX_SLEEPERS).unwrap_or(i32::MAX);
    let max_modes = i32::try_from(MAX_MODES).unwrap_or(i32::MAX);
    vec![
        Variable::integer(
            "track.sleeperCount",
            "Number N of sleepers; the rail is (N + 1) l_s long, simply supported at both ends",
            Causality::Parameter,
            Variability::Fixed,
        )
        .integer_bounds(Some(1), Some(max_sleepers))
        .start_integer(i32::try_from(defaults.track.sleeper_count).unwrap_or(100)),
        Variable::integer(
            "track.modeCount",
            "Number K of rail sine modes",
            Causality::Parameter,
            Variability::Fixed,
        )
        .integer_bounds(Some(1), Some(max_modes))
        .start_integer(i32::try_from(defaults.track.mode_count).unwrap_or(100)),
        Variable::boolean(
            "track.travelling",
            "true: a window of N sleepers travels with the vehicle along an unbounded line \
             (any distance, standstill, reversing); false: the fixed rail of N sleepers, the \
             run ends where a wheel reaches a rail support",
            Causality::Parameter,
            Variability::Fixed,
        )
        .start_boolean(defaults.track.travelling),
    ]
}

/// `track.sleeperCount`, `track.modeCount` and `track.travelling`.
pub fn read_track_integers(values: &Values, params: &mut Parameters) -> Result<(), String> {
    params.track.sleeper_count = count(values, "track.sleeperCount")?;
    params.track.mode_count = count(values, "track.modeCount")?;
    params.track.travelling = values.boolean("track.travelling")?;
    Ok(())
}

fn count(values: &Values, name: &str) -> Result<usize, String> {
    let value = values.integer(name)?;
    usize::try_from(value).map_err(|_| format!("{name} must be positive, got {value}"))
}

/// `monitor.sleeper`: the sleeper whose pad and ballast forces are reported, any sleeper of
/// the line (MODEL.md "Running any distance"); on a fixed rail one of 1..N.
pub fn monitor_variable() -> Variable {
    Variable::integer(
        "monitor.sleeper",
        "Sleeper i of the line (at x = i l_s, any integer) reported by the monitor.* outputs; \
         they are 0 while the travelling window does not hold it (on a fixed rail: 1..N)",
        Causality::Parameter,
        Variability::Fixed,
    )
    .start_integer(22)
}

pub fn read_monitor(values: &Values) -> Result<i64, String> {
    values.integer("monitor.sleeper").map(i64::from)
}

fn flat_name(wheel: usize, slot: usize, field: &str) -> String {
    format!("wheel[{wheel}].flat[{slot}].{field}")
}

/// A wheel's unused flat slot: depth 0 (no flat).
const NO_FLAT: Flat = Flat {
    depth: 0.0,
    length: 0.05,
    position: 0.0,
};

/// `wheel[j].flat[m].{depth,length,position}` for j = 1, 2 and m = 1..3 (depth 0 = no flat).
pub fn flat_variables() -> Vec<Variable> {
    let defaults = Parameters::default();
    wheel_flat_variables(&defaults.wheel_flats, |wheel| {
        if wheel == 1 { "front" } else { "rear" }.to_owned()
    })
}

/// `wheel[j].flat[m].{depth,length,position}` for each wheel of `wheel_flats` (their start
/// values) and m = 1..3; `which(j)` says which wheel j is in the descriptions.
pub fn wheel_flat_variables(
    wheel_flats: &[Vec<Flat>],
    which: impl Fn(usize) -> String,
) -> Vec<Variable> {
    let mut variables = Vec::new();
    for (index, flats) in wheel_flats.iter().enumerate() {
        let wheel = index + 1;
        let which = which(wheel);
        for slot in 1..=MAX_FLATS_PER_WHEEL {
            let flat = flats.get(slot - 1).copied().unwrap_or(NO_FLAT);
            variables.push(
                Variable::real(
                    flat_name(wheel, slot, "depth"),
                    format!("Depth D of flat {slot} on the {which} wheel (0 = no flat)"),
                    Causality::Parameter,
                    Variability::Fixed,
                )
                .unit("m", Some("mm"))
                .start(flat.depth),
            );
            variables.push(
                Variable::real(
                    flat_name(wheel, slot, "length"),
                    format!("Length L of flat {slot} on the {which} wheel"),
                    Causality::Parameter,
                    Variability::Fixed,
                )
                .unit("m", Some("mm"))
                .start(flat.length),
            );
            variables.push(
                Variable::real(
                    flat_name(wheel, slot, "position"),
                    format!(
                        "Rolled distance s_0 at which the leading edge of flat {slot} on the \
                         {which} wheel first reaches the rail (it returns every 2 pi R)"
                    ),
                    Causality::Parameter,
                    Variability::Fixed,
                )
                .unit("m", None)
                .start(flat.position),
            );
        }
    }
    variables
}

pub fn read_flats(values: &Values, params: &mut Parameters) -> Result<(), String> {
    let flats = read_wheel_flats(values, 2)?;
    for (target, flats) in params.wheel_flats.iter_mut().zip(flats) {
        *target = flats;
    }
    Ok(())
}

/// The flats of wheels 1..=`wheels` (every slot, depth 0 where there is none).
pub fn read_wheel_flats(values: &Values, wheels: usize) -> Result<Vec<Vec<Flat>>, String> {
    (1..=wheels)
        .map(|wheel| {
            (1..=MAX_FLATS_PER_WHEEL)
                .map(|slot| {
                    Ok(Flat {
                        depth: values.real(&flat_name(wheel, slot, "depth"))?,
                        length: values.real(&flat_name(wheel, slot, "length"))?,
                        position: values.real(&flat_name(wheel, slot, "position"))?,
                    })
                })
                .collect()
        })
        .collect()
}

/// A value to give an FMU variable before initialization.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StartValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// Every parameter of `params` (and the `speed` input) under its FMU name, for hosts that set
/// up a scenario on an FMU; an FMU ignores the names it does not have.
pub fn start_values(params: &Parameters) -> Vec<(String, StartValue)> {
    let mut params = params.clone();
    let mut values = Vec::new();
    for group in [VEHICLE, CONTACT, TRACK, SOLVER] {
        for p in group {
            values.push((p.name.to_owned(), StartValue::Real(*(p.field)(&mut params))));
        }
    }
    for (name, count) in [
        ("track.sleeperCount", params.track.sleeper_count),
        ("track.modeCount", params.track.mode_count),
    ] {
        values.push((
            name.to_owned(),
            StartValue::Integer(i32::try_from(count).unwrap_or(i32::MAX)),
        ));
    }
    values.push((
        "solver.method".to_owned(),
        StartValue::Integer(params.solver.method.value()),
    ));
    values.push((
        "track.travelling".to_owned(),
        StartValue::Boolean(params.track.travelling),
    ));
    for wheel in 1..=2 {
        let flats = params
            .wheel_flats
            .get(wheel - 1)
            .cloned()
            .unwrap_or_default();
        for slot in 1..=MAX_FLATS_PER_WHEEL {
            let flat = flats.get(slot - 1).copied().unwrap_or(NO_FLAT);
            for (field, value) in [
                ("depth", flat.depth),
                ("length", flat.length),
                ("position", flat.position),
            ] {
                values.push((flat_name(wheel, slot, field), StartValue::Real(value)));
            }
        }
    }
    values.push(("speed".to_owned(), StartValue::Real(params.speed)));
    values
}
