//! Consists on the move (MODEL.md "Wagons and trains"): a consist of two different wagons
//! braked to standstill (stopping distance and the steady-braking wheel loads, derived here
//! from the body's and the bogies' moments), and the travelling window against a long fixed
//! rail for three wagons with the limits of the quarter car's comparison
//! (tests/model_window.rs).

use railvti::model::params::GRAVITY;
use railvti::model::window::Advanced;
use railvti::model::{
    Car, Consist, ConsistMotion, ConsistParameters, Flat, InputSignal, Monolithic, WagonScenario,
};

const KMH: f64 = 1.0 / 3.6;

/// The steady wheel loads of a wagon under a constant forward acceleration `a` (negative when
/// braking), from statics alone (each bogie on its two wheels and the body on its two bogies
/// are statically determinate, so the track's stiffness does not enter):
/// - the body's inertia `−a M_c` at `h_c`, taken at the pivots at `h_p`, leaves the body the
///   moment `M_β = −a M_c (h_c − h_p)`, balanced by the secondary forces
///   `l_c (F_2,1 − F_2,2) = M_β`, `F_2,1 + F_2,2 = M_c g`;
/// - each bogie carries `F_2,i` and its weight, and the moment
///   `M_a,i = −a (M_c h_p / 2 + M_t h_t)` of the pivot's and its own inertia, balanced by its
///   wheels `(P_front − P_rear) (l_f + l_r) / 2 = M_a,i` (`l_f = l_r`);
/// - a wheel adds its weight: `P = (F_2,i + M_t g)/2 + M_w g ± M_a,i / (l_f + l_r)`.
///
/// Their sum is `−a (M_c h_c + 2 M_t h_t)` of moment about the axles, as it must be.
fn braked_loads(car: &Car, a: f64) -> [f64; 4] {
    let v = &car.vehicle;
    let body = car.wagon.as_ref().expect("a wagon");
    let l_c = 0.5 * body.bogie_centre_distance;
    let body_moment = -a * v.car_body_mass * (body.centre_of_mass_height - v.pivot_height);
    let secondary = [
        0.5 * v.car_body_mass * GRAVITY + body_moment / (2.0 * l_c),
        0.5 * v.car_body_mass * GRAVITY - body_moment / (2.0 * l_c),
    ];
    let bogie_moment =
        -a * (0.5 * v.car_body_mass * v.pivot_height + v.bogie_mass * v.bogie_centre_height);
    let transfer = bogie_moment / (v.front_wheel_distance + v.rear_wheel_distance);
    let mut loads = [0.0; 4];
    for (i, f) in secondary.iter().enumerate() {
        let share = 0.5 * (f + v.bogie_mass * GRAVITY) + v.wheel_mass * GRAVITY;
        loads[2 * i] = share + transfer;
        loads[2 * i + 1] = share - transfer;
    }
    loads
}

/// Two different wagons with the load transfer's heights, on a travelling window of the
/// smallest sleeper count that holds them (N = K), perfect wheels, starting at `speed` under
/// the constant acceleration `a`.
fn braked_consist(speed: f64, a: f64) -> ConsistParameters {
    let mut first = Car::wagon();
    first.vehicle.pivot_height = 0.6;
    first.vehicle.bogie_centre_height = 0.05;
    first.wagon.as_mut().expect("a wagon").centre_of_mass_height = 1.8;
    let mut second = first.clone();
    second.vehicle.car_body_mass = 52_500.0;
    second.vehicle.bogie_mass = 610.0;
    second.vehicle.wheel_mass = 480.0;
    second.vehicle.pivot_height = 0.7;
    let body = second.wagon.as_mut().expect("a wagon");
    body.car_body_pitch_inertia = 1.1e6;
    body.centre_of_mass_height = 2.1;
    let mut params = WagonScenario::W1.parameters();
    params.consist = Consist {
        cars: vec![first, second],
    };
    params.track.travelling = true;
    let sleepers = params
        .consist
        .smallest_sleeper_count(params.track.sleeper_spacing);
    params.track.sleeper_count = sleepers;
    params.track.mode_count = sleepers;
    // The consist's centre in the middle of the window: it moves from the start on.
    params.initial_position = 0.5 * (params.track.rail_length() + params.consist.span());
    params.speed = speed;
    params.acceleration = a;
    params
}

/// A consist of two different wagons braked at 1 m/s² from 18 km/h to rest, then 1.5 s at
/// rest with the brake released (a = 0): it stops after `v₀²/(2|a|)` = 12.5 m (to 1 mm, every
/// wheel having rolled as far); from its steady braked start on and all through the braking
/// every wheel carries the analytic braked load (1e-6 at t = 0; while moving on average within
/// 0.01 %, and at every instant within the 0.5 % that tests/model_window.rs allows a
/// quasi-static ride on a perfect wheel: the sleeper-passing ripple, some 0.1 % here, which
/// the analytic statics do not hold), with the front bogie of each car and the front wheel of each
/// bogie the heavier and the bodies pitched nose down; 1.5 s after the stop every wheel is
/// back at its static load within 0.01 %.
#[test]
fn a_braked_consist_stops_at_the_analytic_distance_with_the_braked_loads() {
    let (v0, a) = (18.0 * KMH, -1.0);
    let params = braked_consist(v0, a);
    assert_eq!(params.track.sleeper_count, 150);
    let braked: Vec<f64> = params
        .consist
        .cars
        .iter()
        .flat_map(|car| braked_loads(car, a))
        .collect();
    let at_rest: Vec<f64> = params
        .consist
        .cars
        .iter()
        .flat_map(|car| braked_loads(car, 0.0))
        .collect();
    // The transfer is real: some 3 % between the bogies of a car.
    assert!(braked[0] - braked[2] > 0.02 * braked[0], "{braked:?}");
    let total: f64 = braked.iter().sum();
    let rest_total: f64 = at_rest.iter().sum();
    assert!(
        (total - rest_total).abs() < 1e-9 * total,
        "the weight is the same"
    );

    let mut model = Monolithic::with_consist(&params).expect("valid");
    let wheels = model.wheel_count();
    let contact = |m: &Monolithic| -> Vec<f64> {
        m.consist_outputs()
            .wheels
            .iter()
            .map(|w| w.contact_force)
            .collect()
    };
    let worst = |forces: &[f64], loads: &[f64]| {
        forces
            .iter()
            .zip(loads)
            .map(|(p, w)| (p - w).abs() / w)
            .fold(0.0, f64::max)
    };
    let start = worst(&contact(&model), &braked);
    eprintln!("t = 0: every wheel within {:.2e} of its braked load", start);
    assert!(start < 1e-6, "{start}");
    let first = model.consist_outputs();
    for car in &first.cars {
        assert!(car.car_body_pitch > 0.0, "braking lowers the front");
    }
    let x0 = first.wheels[0].position;

    let h = 1e-3;
    let stop = v0 / -a; // 5 s: a whole number of steps
    let steps = ((stop + 1.5) / h).round() as usize;
    let (mut moving, mut rest) = (0.0f64, 0.0f64);
    let (mut mean, mut samples) = (vec![0.0; wheels], 0usize);
    for n in 0..steps {
        let t = n as f64 * h;
        let braking = t < stop - 0.5 * h;
        let mut motion = if braking {
            ConsistMotion::rolling(InputSignal::linear(v0 + a * t, a), wheels)
        } else {
            ConsistMotion::rolling(InputSignal::held(0.0), wheels)
        };
        if braking {
            motion.acceleration = InputSignal::held(a);
        }
        let advanced = model
            .advance_consist((n + 1) as f64 * h, &motion)
            .unwrap_or_else(|e| panic!("t = {t}: {e}"));
        assert_eq!(advanced, Advanced::Completed);
        let forces = contact(&model);
        if braking {
            moving = moving.max(worst(&forces, &braked));
            for ((m, p), w) in mean.iter_mut().zip(&forces).zip(&braked) {
                *m += (p - w) / w;
            }
            samples += 1;
        } else if t + h > stop + 1.5 - 0.1 {
            rest = rest.max(worst(&forces, &at_rest));
        }
    }
    let mean = mean
        .iter()
        .map(|m| (m / samples as f64).abs())
        .fold(0.0, f64::max);
    let o = model.consist_outputs();
    let travelled = o.wheels[0].position - x0;
    let exact = v0 * v0 / (2.0 * -a);
    eprintln!(
        "braked: stopped after {travelled:.6} m (analytic {exact} m), window offset {}; \
         while braking every wheel within {:.4} % of its braked load, on average within \
         {:.5} %; at rest within {:.5} % of its static load",
        model.window().offset(),
        100.0 * moving,
        100.0 * mean,
        100.0 * rest
    );
    assert!(
        (travelled - exact).abs() < 1e-3,
        "{travelled} against {exact}"
    );
    for (j, wheel) in o.wheels.iter().enumerate() {
        assert!(
            (wheel.rolled_distance - travelled).abs() < 1e-9,
            "wheel {}: rolled {}",
            j + 1,
            wheel.rolled_distance
        );
    }
    assert!(model.window().offset() > 10, "the window followed");
    assert!(moving < 5e-3, "while braking: {moving}");
    assert!(mean < 1e-4, "on average while braking: {mean}");
    assert!(rest < 1e-4, "at rest: {rest}");
}

/// A run of the coupled model: every wheel's contact force at every sample and the response
/// of sleeper `sleeper` of the line.
struct Record {
    forces: Vec<Vec<f64>>,
    pad: Vec<f64>,
    ballast: Vec<f64>,
    shifts: usize,
}

fn record(params: &ConsistParameters, duration: f64, sleeper: i64) -> Record {
    let step = params.solver.max_step;
    let mut model = Monolithic::with_consist(params).expect("valid");
    let mut probe = model.sleeper_probe(sleeper).expect("a sleeper of the line");
    let steps = (duration / step).round() as usize;
    let mut out = Record {
        forces: Vec::with_capacity(steps + 1),
        pad: Vec::with_capacity(steps + 1),
        ballast: Vec::with_capacity(steps + 1),
        shifts: 0,
    };
    let speed = InputSignal::held(params.speed);
    let mut offset = model.window().offset();
    for n in 0..=steps {
        if n > 0 {
            let advanced = model.advance(n as f64 * step, speed).expect("runs");
            assert_eq!(advanced, Advanced::Completed);
            model.refresh_probe(&mut probe);
        }
        if model.window().offset() != offset {
            out.shifts += 1;
            offset = model.window().offset();
        }
        let o = model.consist_outputs();
        out.forces
            .push(o.wheels.iter().map(|w| w.contact_force).collect());
        let r = model.sleeper_response(&probe);
        out.pad.push(r.pad_force);
        out.ballast.push(r.ballast_force);
    }
    out
}

/// Local maxima above `threshold`, at least 100 samples apart.
fn peaks(v: &[f64], threshold: f64) -> Vec<(usize, f64)> {
    let mut found: Vec<(usize, f64)> = Vec::new();
    for i in 1..v.len() - 1 {
        if v[i] > threshold && v[i] >= v[i - 1] && v[i] > v[i + 1] {
            match found.last_mut() {
                Some(last) if i - last.0 < 100 => {
                    if v[i] > last.1 {
                        *last = (i, v[i]);
                    }
                }
                _ => found.push((i, v[i])),
            }
        }
    }
    found
}

/// W2's three wagons at 70 km/h for 3 s (58 m) with S1's flat on wheels 1, 7 and 12 (the
/// first, a middle and the last wheel: the outermost are nearest the window's ends): the
/// window of the smallest sleeper count (N = K = 179) against a fixed rail long enough for the
/// run (N = K = 280, 168 m, the same margins) with the limits of the quarter car's comparison
/// (tests/model_window.rs): every wheel's contact force within 0.3 % of the static load at
/// every instant, RMS within 0.05 %, every impact peak within 0.1 %; pad and ballast force at
/// sleeper 200 (120 m, passed by the first five wheels) within 0.5 % of their peak.
#[test]
fn window_matches_a_long_fixed_rail_for_three_wagons() {
    let duration = 3.0;
    let sleeper = 200;
    let mut window_params = WagonScenario::W2.parameters();
    let circumference = window_params.consist.cars[0].vehicle.wheel_circumference();
    let flat = |position: f64| Flat {
        depth: 0.4e-3,
        length: 0.052,
        position,
    };
    window_params.consist.cars[0].wheel_flats = vec![vec![flat(0.3)]];
    window_params.consist.cars[1].wheel_flats = vec![vec![], vec![], vec![flat(1.0)]];
    window_params.consist.cars[2].wheel_flats =
        vec![vec![], vec![], vec![], vec![flat(0.5 * circumference)]];
    window_params.track.travelling = true;
    let sleepers = window_params
        .consist
        .smallest_sleeper_count(window_params.track.sleeper_spacing);
    assert_eq!(sleepers, 179);
    window_params.track.sleeper_count = sleepers;
    window_params.track.mode_count = sleepers;
    window_params.speed = 70.0 * KMH;
    let mut fixed_params = window_params.clone();
    fixed_params.track.travelling = false;
    fixed_params.track.sleeper_count = 280;
    fixed_params.track.mode_count = 280;
    let window = record(&window_params, duration, sleeper);
    let fixed = record(&fixed_params, duration, sleeper);
    let load = 102_514.5;
    let wheels = window_params.consist.wheel_count();
    assert!(window.shifts > 90, "{} shifts", window.shifts);
    assert_eq!(fixed.shifts, 0);
    let (mut max_diff, mut sum_sq, mut count, mut at) = (0.0f64, 0.0, 0usize, (0, 0));
    for (n, (a, b)) in window.forces.iter().zip(&fixed.forces).enumerate() {
        for j in 0..wheels {
            let d = (a[j] - b[j]).abs();
            if d > max_diff {
                at = (n, j);
            }
            max_diff = max_diff.max(d);
            sum_sq += d * d;
            count += 1;
        }
    }
    let rms = (sum_sq / count as f64).sqrt();
    eprintln!(
        "3 wagons, window vs fixed, {duration} s: max |dP| {:.4} % of W (t = {:.5} s, wheel \
         {}), RMS {:.5} % of W, {} shifts",
        100.0 * max_diff / load,
        at.0 as f64 * window_params.solver.max_step,
        at.1 + 1,
        100.0 * rms / load,
        window.shifts
    );
    assert!(max_diff < 3e-3 * load, "max difference {max_diff} N");
    assert!(rms < 5e-4 * load, "RMS difference {rms} N");
    for j in [0, 6, 11] {
        let series = |r: &Record| r.forces.iter().map(|f| f[j]).collect::<Vec<_>>();
        let reference = peaks(&series(&fixed), 1.3 * load);
        let found = peaks(&series(&window), 1.3 * load);
        assert_eq!(reference.len(), found.len(), "wheel {}: impacts", j + 1);
        // The flat comes round every 2πR = 2.64 m: some 22 impacts in 58 m.
        assert!(reference.len() >= 20, "{} impacts", reference.len());
        let worst = reference
            .iter()
            .zip(&found)
            .map(|(r, f)| (r.1 - f.1).abs() / r.1)
            .fold(0.0, f64::max);
        eprintln!(
            "wheel {}: {} impacts, worst peak difference {:.4} %",
            j + 1,
            reference.len(),
            100.0 * worst
        );
        assert!(worst < 1e-3, "wheel {}: peak off by {worst}", j + 1);
    }
    for (name, a, b) in [
        ("pad", &window.pad, &fixed.pad),
        ("ballast", &window.ballast, &fixed.ballast),
    ] {
        let peak = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let worst = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        eprintln!(
            "sleeper {sleeper}: {name} peak {peak:.0} N, worst difference {:.4} % of it",
            100.0 * worst / peak
        );
        assert!(peak > 3e4, "{name} force at sleeper {sleeper}: peak {peak}");
        assert!(worst < 5e-3 * peak, "{name}: {worst} N against {peak} N");
        // Until the window reaches it the sleeper is at rest: exactly 0.
        assert_eq!(a[0], 0.0);
    }
}
