//! Parameter validation: every rule of `Parameters::validate` rejects a bad value with the
//! structured name of the offending parameter (the FMU variable and the JSON key), the defaults
//! and the scenarios pass, and the JSON form round-trips under those names.

use railvti::model::params::{Flat, Parameters, MAX_MODES, MAX_RK4_OMEGA_STEP, MAX_SLEEPERS};
use railvti::model::{ModelError, Monolithic, Scenario};

/// A mutable view of one real parameter, so one table drives every value a rule rejects.
type Field = fn(&mut Parameters) -> &mut f64;

/// Must be `> 0`: masses, inertia, stiffnesses, rail properties, lengths, radius, contact
/// coefficient and step.
const POSITIVE: &[(&str, Field)] = &[
    ("vehicle.carBodyMass", |p| &mut p.vehicle.car_body_mass),
    ("vehicle.bogieMass", |p| &mut p.vehicle.bogie_mass),
    ("vehicle.wheelMass", |p| &mut p.vehicle.wheel_mass),
    ("vehicle.bogiePitchInertia", |p| {
        &mut p.vehicle.bogie_pitch_inertia
    }),
    ("vehicle.primaryStiffness", |p| {
        &mut p.vehicle.primary_stiffness
    }),
    ("vehicle.secondaryStiffness", |p| {
        &mut p.vehicle.secondary_stiffness
    }),
    ("vehicle.frontWheelDistance", |p| {
        &mut p.vehicle.front_wheel_distance
    }),
    ("vehicle.rearWheelDistance", |p| {
        &mut p.vehicle.rear_wheel_distance
    }),
    ("vehicle.wheelRadius", |p| &mut p.vehicle.wheel_radius),
    ("track.railMassPerLength", |p| {
        &mut p.track.rail_mass_per_length
    }),
    ("track.railBendingStiffness", |p| {
        &mut p.track.rail_bending_stiffness
    }),
    ("track.sleeperMass", |p| &mut p.track.sleeper_mass),
    ("track.ballastMass", |p| &mut p.track.ballast_mass),
    ("track.padStiffness", |p| &mut p.track.pad_stiffness),
    ("track.ballastStiffness", |p| &mut p.track.ballast_stiffness),
    ("track.ballastShearStiffness", |p| {
        &mut p.track.ballast_shear_stiffness
    }),
    ("track.subgradeStiffness", |p| {
        &mut p.track.subgrade_stiffness
    }),
    ("track.sleeperSpacing", |p| &mut p.track.sleeper_spacing),
    ("contact.hertzCoefficient", |p| {
        &mut p.contact.hertz_coefficient
    }),
    ("solver.maxStep", |p| &mut p.solver.max_step),
];

/// Must be `≥ 0`: dampings (an undamped element is legitimate) and the speed.
const NON_NEGATIVE: &[(&str, Field)] = &[
    ("vehicle.primaryDamping", |p| &mut p.vehicle.primary_damping),
    ("vehicle.secondaryDamping", |p| {
        &mut p.vehicle.secondary_damping
    }),
    ("track.padDamping", |p| &mut p.track.pad_damping),
    ("track.ballastDamping", |p| &mut p.track.ballast_damping),
    ("track.ballastShearDamping", |p| {
        &mut p.track.ballast_shear_damping
    }),
    ("track.subgradeDamping", |p| &mut p.track.subgrade_damping),
];

/// Any finite value: positions and the speed (standstill and running backwards are fine).
/// The flat fields are those of S1's rear-wheel flat.
const FINITE_ONLY: &[(&str, Field)] = &[
    ("speed", |p| &mut p.speed),
    ("vehicle.initialPosition", |p| {
        &mut p.vehicle.initial_position
    }),
    ("wheel[2].flat[1].depth", |p| &mut p.wheel_flats[1][0].depth),
    ("wheel[2].flat[1].length", |p| {
        &mut p.wheel_flats[1][0].length
    }),
    ("wheel[2].flat[1].position", |p| {
        &mut p.wheel_flats[1][0].position
    }),
];

/// A change that breaks one parameter.
type Mutation = fn(&mut Parameters);

/// S1: Table 1 with one flat on the rear wheel, so the flat fields exist.
fn base() -> Parameters {
    Scenario::S1.parameters()
}

/// Asserts that `params` is rejected naming `parameter`, with a message containing `what`.
#[track_caller]
fn assert_rejected(params: &Parameters, parameter: &str, what: &str, case: &str) {
    let err = match params.validate() {
        Err(err) => err,
        Ok(()) => panic!("{case}: accepted, expected a rejection naming {parameter}"),
    };
    assert_eq!(err.parameter, parameter, "{case}: wrong parameter in {err}");
    let text = err.to_string();
    assert!(
        text.contains(parameter),
        "{case}: message {text:?} does not name {parameter}"
    );
    assert!(
        err.message.contains(what),
        "{case}: message {:?} does not say {what:?}",
        err.message
    );
}

#[track_caller]
fn assert_valid(params: &Parameters, case: &str) {
    if let Err(err) = params.validate() {
        panic!("{case}: rejected: {err}");
    }
}

fn with(mutate: impl FnOnce(&mut Parameters)) -> Parameters {
    let mut p = base();
    mutate(&mut p);
    p
}

fn flat(depth: f64, length: f64, position: f64) -> Flat {
    Flat {
        depth,
        length,
        position,
    }
}

#[test]
fn defaults_and_scenarios_validate() {
    assert_valid(&Parameters::default(), "Parameters::default()");
    for scenario in Scenario::ALL {
        assert_valid(&scenario.parameters(), scenario.name());
    }
}

#[test]
fn non_positive_values_are_rejected() {
    for &(name, field) in POSITIVE {
        for value in [0.0, -0.0, -1.0, -1e-300] {
            let p = with(|p| *field(p) = value);
            assert_rejected(&p, name, "must be positive", &format!("{name} = {value}"));
        }
    }
}

#[test]
fn negative_dampings_and_speed_are_rejected() {
    for &(name, field) in NON_NEGATIVE {
        for value in [-1.0, -1e-300] {
            let p = with(|p| *field(p) = value);
            assert_rejected(
                &p,
                name,
                "must not be negative",
                &format!("{name} = {value}"),
            );
        }
    }
}

#[test]
fn zero_dampings_and_speed_are_accepted() {
    for &(name, field) in NON_NEGATIVE {
        let p = with(|p| *field(p) = 0.0);
        assert_valid(&p, &format!("{name} = 0"));
    }
    // All of them at once: an undamped vehicle on an undamped track standing still.
    let mut p = base();
    for &(_, field) in NON_NEGATIVE {
        *field(&mut p) = 0.0;
    }
    assert_valid(&p, "every damping and the speed 0");
}

#[test]
fn non_finite_reals_are_rejected() {
    let every_real = POSITIVE.iter().chain(NON_NEGATIVE).chain(FINITE_ONLY);
    for &(name, field) in every_real {
        for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let p = with(|p| *field(p) = value);
            assert_rejected(&p, name, "finite", &format!("{name} = {value}"));
        }
    }
}

#[test]
fn non_finite_reals_of_an_empty_flat_slot_are_rejected() {
    // A depth-0 slot is ignored by the physics, but a NaN there is still a broken input.
    for (field, value) in [("length", f64::NAN), ("position", f64::INFINITY)] {
        let mut slot = flat(0.0, 0.0, 0.0);
        match field {
            "length" => slot.length = value,
            _ => slot.position = value,
        }
        let p = with(|p| p.wheel_flats[0] = vec![slot]);
        let name = format!("wheel[1].flat[1].{field}");
        assert_rejected(&p, &name, "finite", &name);
    }
}

#[test]
fn sleeper_count_out_of_range_is_rejected() {
    for count in [0, MAX_SLEEPERS + 1, usize::MAX] {
        let p = with(|p| p.track.sleeper_count = count);
        assert_rejected(
            &p,
            "track.sleeperCount",
            &format!("between 1 and {MAX_SLEEPERS}"),
            &format!("sleeperCount = {count}"),
        );
    }
    assert_valid(
        &with(|p| {
            p.track.sleeper_count = MAX_SLEEPERS;
            p.track.mode_count = MAX_SLEEPERS;
        }),
        "sleeperCount = modeCount = MAX_SLEEPERS",
    );
}

/// Fewer rail modes than sleepers cannot resolve the rail between the pads (N = 350, K = 100
/// gives S1's rear peak 395 kN instead of 181.7 kN): refused, naming both parameters and why.
#[test]
fn fewer_modes_than_sleepers_are_refused_by_name() {
    for (sleepers, modes) in [(350, 100), (101, 100), (2, 1)] {
        let p = with(|p| {
            p.track.sleeper_count = sleepers;
            p.track.mode_count = modes;
        });
        let error = p.validate().expect_err("K < N must be refused");
        assert_eq!(error.parameter, "track.modeCount");
        for needle in [
            "track.sleeperCount",
            "fewer rail modes than sleepers",
            "deflection",
            &format!("{modes} rail modes"),
            &format!("{sleepers} sleepers"),
        ] {
            assert!(error.message.contains(needle), "{needle}: {error}");
        }
        // One sentence for a host's log: no line breaks or runs of blanks from the source.
        assert!(
            !error.message.contains("  ") && !error.message.contains('\n'),
            "{error:?}"
        );
    }
    for (sleepers, modes) in [(100, 100), (100, 101), (350, 350), (50, 90)] {
        assert_valid(
            &with(|p| {
                p.track.sleeper_count = sleepers;
                p.track.mode_count = modes;
            }),
            &format!("N = {sleepers}, K = {modes}"),
        );
    }
}

#[test]
fn mode_count_out_of_range_is_rejected() {
    for count in [0, MAX_MODES + 1, usize::MAX] {
        let p = with(|p| p.track.mode_count = count);
        assert_rejected(
            &p,
            "track.modeCount",
            &format!("between 1 and {MAX_MODES}"),
            &format!("modeCount = {count}"),
        );
    }
    // The upper limit itself is usable on a long track with a small enough step.
    let p = with(|p| {
        p.track.sleeper_count = MAX_SLEEPERS;
        p.track.mode_count = MAX_MODES;
        p.solver.max_step = 1e-5;
    });
    assert_valid(&p, "modeCount = MAX_MODES, N = MAX_SLEEPERS, h = 10 µs");
}

#[test]
fn mode_count_unstable_for_rk4_is_rejected() {
    let p = base();
    let h = p.solver.max_step;
    // The last stable mode count at the default track and step, found from the same bound.
    let stable = (1..=MAX_MODES)
        .take_while(|&k| p.track.rail_mode_frequency(k) * h <= MAX_RK4_OMEGA_STEP)
        .last()
        .expect("mode 1 is stable");
    assert!(
        stable >= p.track.mode_count,
        "the default K = {} must itself be stable (limit {stable})",
        p.track.mode_count
    );
    assert_valid(&with(|p| p.track.mode_count = stable), "largest stable K");
    for count in [stable + 1, 2 * stable] {
        let p = with(|p| p.track.mode_count = count);
        assert_rejected(
            &p,
            "track.modeCount",
            "too fast for RK4",
            &format!("modeCount = {count} at h = {h}"),
        );
    }
    // The same mode count passes with a step small enough for it (ω·h scales with h).
    let p = with(|p| {
        p.track.mode_count = stable + 1;
        p.solver.max_step = h / 2.0;
    });
    assert_valid(&p, "K just above the limit at half the step");
    // A larger step makes the default K unstable; the mode count is blamed, not the step.
    let p = with(|p| p.solver.max_step = 1e-3);
    assert_rejected(&p, "track.modeCount", "solver.maxStep", "h = 1 ms");
}

#[test]
fn vehicle_not_fully_on_the_track_is_rejected() {
    let p = base();
    let wheelbase = p.vehicle.wheelbase();
    let rail_length = p.track.rail_length();
    let cases = [
        ("rear wheel at the left support", wheelbase),
        ("rear wheel left of the track", wheelbase - 0.1),
        ("front wheel left of the track", -1.0),
        ("front wheel at the right support", rail_length),
        ("front wheel beyond the track", rail_length + 1.0),
        ("far beyond the track", 1e6),
    ];
    for (case, x0) in cases {
        let p = with(|p| p.vehicle.initial_position = x0);
        assert_rejected(
            &p,
            "vehicle.initialPosition",
            "not fully on the track",
            &format!("{case} (x0 = {x0})"),
        );
    }
    // Just inside at either end is fine.
    assert_valid(
        &with(|p| p.vehicle.initial_position = wheelbase + 0.01),
        "rear wheel just right of x = 0",
    );
    assert_valid(
        &with(|p| p.vehicle.initial_position = rail_length - 0.01),
        "front wheel just left of the rail end",
    );
    // A shorter track moves the right end: x0 = 10 m does not fit on 10 sleepers (6.6 m).
    // (Ten modes, as a hundred would be too stiff for RK4 on so short a rail.)
    let p = with(|p| {
        p.track.sleeper_count = 10;
        p.track.mode_count = 10;
    });
    assert_rejected(
        &p,
        "vehicle.initialPosition",
        "not fully on the track",
        "10 sleepers",
    );
}

#[test]
fn flat_longer_than_the_circumference_is_rejected() {
    let p = base();
    let circumference = p.vehicle.wheel_circumference();
    let p = with(|p| p.wheel_flats[1][0].length = circumference * 1.001);
    assert_rejected(
        &p,
        "wheel[2].flat[1].length",
        "longer than the wheel circumference",
        "L > 2πR",
    );
    // A smaller wheel makes the same flat too long.
    let p = with(|p| {
        p.vehicle.wheel_radius = 0.008;
        p.vehicle.initial_position = 10.0;
    });
    assert_rejected(
        &p,
        "wheel[2].flat[1].length",
        "longer than the wheel circumference",
        "R = 8 mm",
    );
}

#[test]
fn zero_length_of_a_real_flat_is_rejected() {
    let p = with(|p| p.wheel_flats[1][0].length = 0.0);
    assert_rejected(&p, "wheel[2].flat[1].length", "must be positive", "L = 0");
}

#[test]
fn negative_flat_depth_is_rejected() {
    for depth in [-1e-4, -1e-300] {
        let p = with(|p| p.wheel_flats[1][0].depth = depth);
        assert_rejected(
            &p,
            "wheel[2].flat[1].depth",
            "must not be negative",
            &format!("D = {depth}"),
        );
    }
}

#[test]
fn flat_deeper_than_long_is_rejected() {
    let p = with(|p| p.wheel_flats[1][0].depth = 0.06);
    assert_rejected(&p, "wheel[2].flat[1].depth", "not a flat", "D > L");
}

#[test]
fn more_than_three_flats_per_wheel_are_rejected() {
    let four: Vec<Flat> = (0..4).map(|m| flat(0.3e-3, 0.05, 0.5 * m as f64)).collect();
    assert_valid(&with(|p| p.wheel_flats[0] = four[..3].to_vec()), "3 flats");
    for wheel in 0..2 {
        let p = with(|p| p.wheel_flats[wheel] = four.clone());
        let name = format!("wheel[{}].flat", wheel + 1);
        assert_rejected(&p, &name, "at most 3 flats", &format!("4 flats on {name}"));
    }
}

#[test]
fn overlapping_flats_are_rejected() {
    let circumference = base().vehicle.wheel_circumference();
    let length = 0.052;
    let cases = [
        ("second starts inside the first", 0.5, 0.52),
        ("first starts inside the second", 0.52, 0.5),
        ("same position", 0.5, 0.5),
        // Positions are taken modulo 2πR: one turn later is the same place on the wheel.
        ("one turn apart", 0.5, 0.5 + circumference),
        // The first flat runs past s = 2πR and wraps onto the start of the second.
        ("first wraps onto the second", circumference - 0.02, 0.01),
        ("second wraps onto the first", 0.01, circumference - 0.02),
        ("negative position wrapping", -0.02, 0.01),
    ];
    for (case, first, second) in cases {
        for wheel in 0..2 {
            let p = with(|p| {
                p.wheel_flats[wheel] =
                    vec![flat(0.4e-3, length, first), flat(0.4e-3, length, second)]
            });
            let name = format!("wheel[{}].flat[2].position", wheel + 1);
            assert_rejected(
                &p,
                &name,
                "overlaps flat 1",
                &format!("{case} on wheel {wheel}"),
            );
        }
    }
    // The third flat overlapping the first: it is the one named.
    let p = with(|p| {
        p.wheel_flats[0] = vec![
            flat(0.4e-3, length, 0.0),
            flat(0.4e-3, length, 1.0),
            flat(0.4e-3, length, 0.03),
        ]
    });
    assert_rejected(
        &p,
        "wheel[1].flat[3].position",
        "overlaps flat 1",
        "third on first",
    );
}

#[test]
fn non_overlapping_flats_on_one_wheel_validate() {
    let circumference = base().vehicle.wheel_circumference();
    let length = 0.052;
    let cases = [
        ("well apart", 0.1, 1.2),
        ("reversed order", 1.2, 0.1),
        // A micrometre between the arcs [s0, s0 + L) is enough (exact touching is left to
        // round-off, so it is not pinned down here).
        ("nearly edge to edge", 0.5, 0.5 + length + 1e-6),
        (
            "nearly edge to edge across the wrap",
            circumference - length - 1e-6,
            0.0,
        ),
        ("apart across the wrap", circumference - 0.06, 0.0),
    ];
    for (case, first, second) in cases {
        for wheel in 0..2 {
            let p = with(|p| {
                p.wheel_flats[wheel] = vec![flat(0.4e-3, length, first), flat(1e-3, length, second)]
            });
            assert_valid(&p, &format!("{case} on wheel {}", wheel + 1));
        }
    }
    // The same on both wheels at once, and through the model.
    let p = with(|p| {
        p.wheel_flats = [
            vec![flat(0.4e-3, length, 0.1), flat(1e-3, length, 1.2)],
            vec![flat(0.4e-3, length, 0.3), flat(1e-3, length, 2.0)],
        ]
    });
    assert_valid(&p, "two flats on each wheel");
    Monolithic::new(&p).expect("two flats on each wheel run");
}

#[test]
fn depth_zero_flat_slot_is_ignored() {
    let circumference = base().vehicle.wheel_circumference();
    // An empty slot with whatever length and position: too long, zero, negative, overlapping.
    let slots = [
        flat(0.0, 0.0, 0.0),
        flat(0.0, -1.0, -5.0),
        flat(0.0, 10.0 * circumference, 0.0),
    ];
    for slot in slots {
        let p = with(|p| p.wheel_flats[1].push(slot));
        assert_valid(&p, &format!("S1 plus empty slot {slot:?}"));
        // It sits on top of S1's flat and still does not count as overlapping.
        let mut on_top = slot;
        on_top.position = p.wheel_flats[1][0].position;
        assert_valid(
            &with(|p| p.wheel_flats[1].push(on_top)),
            &format!("empty slot on top of S1's flat {on_top:?}"),
        );
        assert_valid(
            &with(|p| p.wheel_flats[0] = vec![slot, slot, slot]),
            &format!("three empty slots {slot:?}"),
        );
    }
    // The model runs with an empty slot and behaves as without it.
    let mut p = base();
    let plain = Monolithic::new(&p).expect("S1 runs").outputs();
    p.wheel_flats[0] = vec![flat(0.0, 0.0, 0.0)];
    let with_slot = Monolithic::new(&p)
        .expect("S1 with an empty slot runs")
        .outputs();
    assert_eq!(plain, with_slot);
}

#[test]
fn monolithic_new_reports_a_parameter_error() {
    let cases: [(&str, Mutation); 4] = [
        ("vehicle.carBodyMass", |p| p.vehicle.car_body_mass = -1.0),
        ("track.sleeperCount", |p| p.track.sleeper_count = 0),
        ("wheel[2].flat[1].length", |p| {
            p.wheel_flats[1][0].length = 10.0
        }),
        ("vehicle.initialPosition", |p| {
            p.vehicle.initial_position = 0.5
        }),
    ];
    for (name, mutate) in cases {
        let p = with(mutate);
        match Monolithic::new(&p) {
            Err(ModelError::Parameter(err)) => {
                assert_eq!(err.parameter, name);
                let text = ModelError::Parameter(err).to_string();
                assert!(text.contains(name), "{text:?} does not name {name}");
            }
            Err(other) => panic!("{name}: expected ModelError::Parameter, got {other:?}"),
            Ok(_) => panic!("{name}: accepted"),
        }
    }
}

#[test]
fn json_round_trip_uses_structured_names() {
    let params = Parameters::default();
    let json = serde_json::to_string(&params).expect("serialises");
    let back: Parameters = serde_json::from_str(&json).expect("deserialises");
    assert_eq!(back, params);

    let value: serde_json::Value = serde_json::from_str(&json).expect("is JSON");
    let vehicle = value.get("vehicle").expect("a \"vehicle\" object");
    assert!(
        vehicle.get("carBodyMass").is_some(),
        "no \"carBodyMass\" under \"vehicle\": {json}"
    );
    assert_eq!(vehicle["carBodyMass"], params.vehicle.car_body_mass);
    // The other structured names that validation messages use are JSON keys as well.
    for (group, key) in [
        ("vehicle", "initialPosition"),
        ("track", "sleeperCount"),
        ("track", "modeCount"),
        ("contact", "hertzCoefficient"),
        ("solver", "maxStep"),
    ] {
        assert!(
            value[group].get(key).is_some(),
            "no {key:?} under {group:?}: {json}"
        );
    }
    assert!(value.get("speed").is_some(), "no \"speed\": {json}");
    // Snake-case Rust names do not leak into the JSON.
    assert!(!json.contains("car_body_mass"), "{json}");

    // Every scenario round-trips too (S4 carries a front-wheel flat).
    for scenario in Scenario::ALL {
        let p = scenario.parameters();
        let back: Parameters = serde_json::from_str(&serde_json::to_string(&p).unwrap()).unwrap();
        assert_eq!(back, p, "{}", scenario.name());
    }
}

#[test]
fn json_with_unknown_or_snake_case_keys_is_refused() {
    let json = serde_json::to_string(&Parameters::default()).unwrap();
    let snake = json.replace("carBodyMass", "car_body_mass");
    assert!(serde_json::from_str::<Parameters>(&snake).is_err());
}

/// A vanishing `solver.maxStep` would make every step take forever: refused at validation.
#[test]
fn tiny_max_step_is_rejected() {
    let mut params = Parameters::default();
    params.solver.max_step = 1e-300;
    let error = params.validate().expect_err("refused");
    assert_eq!(error.parameter, "solver.maxStep");
    assert!(error.to_string().contains("solver.maxStep"));
    params.solver.max_step = railvti::model::params::MIN_MAX_STEP;
    params.validate().expect("the bound itself is accepted");
}

/// Values far beyond any railway vehicle or track are refused by name, before they can make
/// the run diverge.
#[test]
fn implausibly_large_values_are_rejected() {
    type Mutation = fn(&mut Parameters);
    let cases: [(&str, Mutation); 5] = [
        ("vehicle.carBodyMass", |p| p.vehicle.car_body_mass = 1e300),
        ("vehicle.primaryStiffness", |p| {
            p.vehicle.primary_stiffness = 1e15
        }),
        ("track.padDamping", |p| p.track.pad_damping = 1e12),
        ("track.railBendingStiffness", |p| {
            p.track.rail_bending_stiffness = 1e20
        }),
        ("contact.hertzCoefficient", |p| {
            p.contact.hertz_coefficient = 1e17
        }),
    ];
    for (name, mutate) in cases {
        let mut params = Parameters::default();
        mutate(&mut params);
        let error = params.validate().expect_err(name);
        assert_eq!(error.parameter, name);
        assert!(error.to_string().contains("beyond any railway"), "{error}");
    }
}
