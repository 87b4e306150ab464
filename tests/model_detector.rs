//! A wheel impact load detector on the modal rail (docs/design/detector.md): what each crib's
//! shear-bridge circuit reads, `R = V(a) − V(b)` between its gauges, by the equilibrium of the
//! rail between them (the outputs) and by the third derivative of the sine series.

use railvti::model::params::{Detector, MAX_CRIBS};
use railvti::model::split::TrackSubsystem;
use railvti::model::{
    Car, Consist, ConsistParameters, DetectorProbe, InputSignal, ModelError, Monolithic,
    Parameters, Scenario, ShearMethod,
};
use std::f64::consts::PI;

const KMH: f64 = 1.0 / 3.6;

/// The perfect quarter car of Table 1 at `speed_kmh`, front wheel at 10 m, on N = 100 sleepers
/// and `modes` rail modes.
fn quarter_car(speed_kmh: f64, modes: usize) -> Parameters {
    let mut params = Scenario::S4.parameters();
    params.wheel_flats = [vec![], vec![]];
    params.speed = speed_kmh * KMH;
    params.track.mode_count = modes;
    params
}

/// Everything sampled along a run: time, wheel positions on the line and contact forces, and
/// each crib's reading by both methods.
#[derive(Default)]
struct Record {
    time: Vec<f64>,
    positions: Vec<Vec<f64>>,
    forces: Vec<Vec<f64>>,
    equilibrium: Vec<Vec<f64>>,
    series: Vec<Vec<f64>>,
    offsets: Vec<i64>,
}

fn sample(model: &mut Monolithic, probe: &mut DetectorProbe, out: &mut Record) {
    let outputs = model.consist_outputs();
    out.time.push(model.time());
    out.positions
        .push(outputs.wheels.iter().map(|w| w.position).collect());
    out.forces
        .push(outputs.wheels.iter().map(|w| w.contact_force).collect());
    out.equilibrium
        .push(model.detector_readings(probe).to_vec());
    out.series.push(
        model
            .detector_readings_by(probe, ShearMethod::Series)
            .to_vec(),
    );
    out.offsets.push(model.window().offset());
}

/// Samples every `every` seconds for `duration` at the model's speed.
fn record(model: &mut Monolithic, detector: &Detector, duration: f64, every: f64) -> Record {
    let mut probe = model.detector_probe(detector).expect("a valid detector");
    let speed = InputSignal::held(model.speed());
    let mut out = Record::default();
    sample(model, &mut probe, &mut out);
    let steps = (duration / every).round() as usize;
    for n in 1..=steps {
        model.advance(n as f64 * every, speed).expect("runs");
        sample(model, &mut probe, &mut out);
    }
    out
}

/// Where wheel at `x` is relative to crib `crib`'s gauges `(a, b)`: `Some(true)` between them
/// (at least `margin` inside), `Some(false)` outside the crib's bay, `None` in between.
fn between(x: f64, (a, b): (f64, f64), margin: f64, spacing: f64) -> Option<bool> {
    let bay = (a / spacing).floor() * spacing;
    if x > a + margin && x < b - margin {
        Some(true)
    } else if x < bay || x > bay + spacing {
        Some(false)
    } else {
        None
    }
}

fn load(params: &Parameters) -> f64 {
    Monolithic::new(params).expect("valid").static_wheel_loads()[0]
}

/// A perfect wheel at 5 km/h reads its load: while one wheel is between a crib's gauges the
/// crib reads it within 1 % of the static load W (the reading is P − m_r ∫ẅ dx, and at 5 km/h
/// both P − W and the inertia are small); while no wheel is in the bay the crib reads only the
/// rail's inertia between the gauges, `−m_r ∫_a^b ẅ_r dx` (no pad lies between the gauges, so
/// there is no pad share): below 0.2 % of W.
#[test]
fn a_perfect_wheel_at_5_kmh_reads_its_static_load() {
    let params = quarter_car(5.0, 100);
    let w = load(&params);
    let detector = Detector {
        position: 10.8,
        crib_count: 3,
        ..Detector::default()
    };
    let mut model = Monolithic::new(&params).expect("valid");
    let probe = model.detector_probe(&detector).expect("valid");
    let gauges: Vec<_> = (0..3).map(|c| probe.line_gauges(c)).collect();
    let out = record(&mut model, &detector, 2.8, 1e-3);
    let spacing = params.track.sleeper_spacing;
    let (mut worst_in, mut worst_out, mut worst_series) = (0.0f64, 0.0f64, 0.0f64);
    let (mut count_in, mut count_out) = (0, 0);
    for n in 0..out.time.len() {
        for (c, &g) in gauges.iter().enumerate() {
            let states: Vec<_> = out.positions[n]
                .iter()
                .map(|&x| between(x, g, 0.0, spacing))
                .collect();
            let inside = states.iter().filter(|s| **s == Some(true)).count();
            let outside = states.iter().filter(|s| **s == Some(false)).count();
            let r = out.equilibrium[n][c];
            if inside == 1 && outside == 1 {
                worst_in = worst_in.max((r - w).abs() / w);
                worst_series = worst_series.max((out.series[n][c] - w).abs() / w);
                count_in += 1;
            } else if outside == 2 {
                worst_out = worst_out.max(r.abs() / w);
                count_out += 1;
            }
        }
    }
    eprintln!(
        "5 km/h: between the gauges |R − W| ≤ {:.4} % of W ({count_in} samples; series {:.3} %), \
         empty crib |R| ≤ {:.5} % of W ({count_out} samples)",
        100.0 * worst_in,
        100.0 * worst_series,
        100.0 * worst_out
    );
    assert!(
        count_in > 1000 && count_out > 1000,
        "{count_in} / {count_out}"
    );
    assert!(worst_in < 0.01, "between the gauges {worst_in}");
    assert!(worst_out < 0.002, "empty crib {worst_out}");
}

/// `χ_K(x)`: the `K`-term sine series of the indicator of `(a, b)` on a rail of length `l`.
fn indicator_series(x: f64, (a, b): (f64, f64), modes: usize, l: f64) -> f64 {
    (1..=modes)
        .map(|k| {
            let kappa = k as f64 * PI / l;
            2.0 / l * ((kappa * a).cos() - (kappa * b).cos()) / kappa * (kappa * x).sin()
        })
        .sum()
}

/// The two methods against each other, term by term, during S4's impact: with the rail's
/// modal equation, equilibrium − series = `Σ_j P_j (χ(x_j) − χ_K(x_j)) + Σ_i F_p,i χ_K(x_i)`
/// (docs/design/detector.md), here with the pad forces of every sleeper from the sleeper
/// probes and `χ_K` summed directly: the two implementations and the right-hand side agree.
#[test]
fn equilibrium_is_the_series_with_the_gibbs_error_of_every_load_taken_out() {
    for modes in [100, 150] {
        let mut params = Scenario::S4.parameters();
        params.track.mode_count = modes;
        let detector = Detector {
            position: 9.0,
            crib_count: 3,
            ..Detector::default()
        };
        let mut model = Monolithic::new(&params).expect("valid");
        let speed = InputSignal::held(model.speed());
        model.advance(0.0727, speed).expect("runs");
        let mut probe = model.detector_probe(&detector).expect("valid");
        let equilibrium = model.detector_readings(&mut probe).to_vec();
        let series = model
            .detector_readings_by(&mut probe, ShearMethod::Series)
            .to_vec();
        let l = model.track().rail_length();
        let n = params.track.sleeper_count;
        let spacing = params.track.sleeper_spacing;
        let pads: Vec<(f64, f64)> = (1..=n as i64)
            .map(|i| {
                let sleeper = model.sleeper_probe(i).expect("on the rail");
                (
                    i as f64 * spacing,
                    model.sleeper_response(&sleeper).pad_force,
                )
            })
            .collect();
        let wheels = model.consist_outputs().wheels;
        for c in 0..3 {
            let g = probe.line_gauges(c);
            let mut expected = 0.0;
            for w in &wheels {
                let inside = if w.position > g.0 && w.position < g.1 {
                    1.0
                } else {
                    0.0
                };
                expected += w.contact_force * (inside - indicator_series(w.position, g, modes, l));
            }
            for &(x, force) in &pads {
                expected += force * indicator_series(x, g, modes, l);
            }
            let difference = equilibrium[c] - series[c];
            eprintln!(
                "K = {modes}, crib {c}: equilibrium {:.1} N, series {:.1} N, difference {:.3} N \
                 against {:.3} N",
                equilibrium[c], series[c], difference, expected
            );
            assert!(
                (difference - expected).abs() < 1e-6 * 1e5,
                "crib {c}: {difference} against {expected}"
            );
        }
    }
}

/// S4's impact (Table 1, 27 km/h, 1 mm × 52.8 mm flat on the front wheel, the peak at
/// x ≈ 10.545 m, between the gauges of the crib 10.2–10.8 m): while the wheel is between the
/// gauges the crib reads `R = P_1 − m_r ∫_a^b ẅ_r dx`, the contact force less the inertia of
/// the rail between the gauges. The inertia is checked here independently of the right-hand
/// side, as the central difference in time of the momentum `m_r ∫_a^b ẇ_r dx` of the state's
/// modal rates.
#[test]
fn on_an_impact_the_crib_reads_the_contact_force_less_the_rails_inertia() {
    let params = Scenario::S4.parameters();
    let w = load(&params);
    let detector = Detector {
        position: 9.6,
        crib_count: 2,
        ..Detector::default()
    };
    let mut model = Monolithic::new(&params).expect("valid");
    let mut probe = model.detector_probe(&detector).expect("valid");
    let g = probe.line_gauges(1);
    let (modes, l, mass) = (
        params.track.mode_count,
        model.track().rail_length(),
        params.track.rail_mass_per_length,
    );
    let rates_at =
        model.state().len() - model.track().state_len() + model.track().positions_count();
    let momentum = |model: &Monolithic| -> f64 {
        let q_rate = &model.state()[rates_at..rates_at + modes];
        (1..=modes)
            .map(|k| {
                let kappa = k as f64 * PI / l;
                mass * ((kappa * g.0).cos() - (kappa * g.1).cos()) / kappa * q_rate[k - 1]
            })
            .sum()
    };
    let h = params.solver.max_step;
    let speed = InputSignal::held(model.speed());
    let (mut readings, mut forces, mut momenta, mut positions) = (vec![], vec![], vec![], vec![]);
    for n in 0..=(0.09 / h).round() as usize {
        if n > 0 {
            model.advance(n as f64 * h, speed).expect("runs");
        }
        readings.push(model.detector_readings(&mut probe)[1]);
        let wheel = &model.consist_outputs().wheels[0];
        forces.push(wheel.contact_force);
        positions.push(wheel.position);
        momenta.push(momentum(&model));
    }
    let (mut worst, mut peak_reading, mut peak_force, mut inertia_at_peak) =
        (0.0f64, 0.0f64, 0.0f64, 0.0);
    for n in 1..readings.len() - 1 {
        if !(positions[n] > g.0 + 1e-3 && positions[n] < g.1 - 1e-3) {
            continue;
        }
        let inertia = (momenta[n + 1] - momenta[n - 1]) / (2.0 * h);
        worst = worst.max((readings[n] - (forces[n] - inertia)).abs());
        if forces[n] > peak_force {
            peak_force = forces[n];
            inertia_at_peak = inertia;
        }
        peak_reading = peak_reading.max(readings[n]);
    }
    eprintln!(
        "S4: peak P_1 {:.2} kN, peak reading {:.2} kN ({:+.2} %), inertia at the peak of P_1 \
         {:.2} kN; |R − (P_1 − m_r∫ẅ)| ≤ {:.1} N",
        peak_force / 1e3,
        peak_reading / 1e3,
        100.0 * (peak_reading / peak_force - 1.0),
        inertia_at_peak / 1e3,
        worst
    );
    assert!(
        peak_force > 2.1e5,
        "the impact is in the crib: peak P_1 {peak_force}"
    );
    // The residual is the central difference's (h = 78 µs across the flat's sharp edges).
    assert!(worst < 5e-3 * w, "relation off by {worst} N");
    // At the peak of P_1 the rail between the gauges is decelerating (m_r∫ẅ < 0): the crib
    // reads a few per cent above the contact force.
    assert!(
        inertia_at_peak < 0.0,
        "inertia at the peak {inertia_at_peak}"
    );
    assert!(
        peak_reading > peak_force && peak_reading < 1.05 * peak_force,
        "peak reading {peak_reading} against peak P_1 {peak_force}"
    );
}

/// The peak reading of crib 2 (10.2–10.8 m) on S4 by both methods and the peak of P_1, for
/// `modes` rail modes and step `h`; and the static reading of every crib of a detector at 9 m
/// (wheels at 10.5 m and 9.25 m, each in the middle of a crib's gauges) at rest.
fn peaks_and_statics(modes: usize, h: f64) -> ([f64; 3], Vec<[f64; 2]>) {
    let mut params = Scenario::S4.parameters();
    params.track.mode_count = modes;
    params.solver.max_step = h;
    let mut model = Monolithic::new(&params).expect("valid");
    let out = record(
        &mut model,
        &Detector {
            position: 9.6,
            crib_count: 2,
            ..Detector::default()
        },
        0.085,
        h,
    );
    let peak = |values: &mut dyn Iterator<Item = f64>| values.fold(f64::MIN, f64::max);
    let peaks = [
        peak(&mut out.equilibrium.iter().map(|r| r[1])),
        peak(&mut out.series.iter().map(|r| r[1])),
        peak(&mut out.forces.iter().map(|f| f[0])),
    ];
    let mut rest = quarter_car(0.0, modes);
    rest.vehicle.initial_position = 10.5;
    rest.solver.max_step = h;
    let mut model = Monolithic::new(&rest).expect("valid");
    let mut probe = model
        .detector_probe(&Detector {
            position: 9.0,
            crib_count: 3,
            ..Detector::default()
        })
        .expect("valid");
    let equilibrium = model.detector_readings(&mut probe).to_vec();
    let series = model
        .detector_readings_by(&mut probe, ShearMethod::Series)
        .to_vec();
    (
        peaks,
        equilibrium
            .into_iter()
            .zip(series)
            .map(|(e, s)| [e, s])
            .collect(),
    )
}

/// Convergence in the mode count, K = N, 2N, 4N (N = 100; RK4 at 15.6 µs, stable for 4N). At
/// rest the equilibrium reads every wheel's load exactly at every K (and 0 in the empty crib),
/// while the series is far off at K = N (its shortest wave is two bays, the weighing zone half
/// a bay) and still some 20 % off at 4N (the envelope of a step's series error falls only like
/// 1/(K·distance), and every gauge is a quarter bay from a pad). On S4's impact the equilibrium's peak changes by less than
/// the contact force's own truncation error from K = N on; the series' does not settle.
#[test]
fn the_equilibrium_converges_in_the_mode_count_and_the_series_slowly() {
    let w = load(&quarter_car(0.0, 100));
    let h = 78e-6 / 5.0;
    let results: Vec<_> = [100, 200, 400]
        .iter()
        .map(|&k| (k, peaks_and_statics(k, h)))
        .collect();
    let expected = [w, 0.0, w];
    let reference = results[2].1 .0;
    for (k, (peaks, statics)) in &results {
        let static_error = |m: usize| -> f64 {
            statics
                .iter()
                .zip(expected)
                .map(|(r, e)| (r[m] - e).abs() / w)
                .fold(0.0, f64::max)
        };
        eprintln!(
            "K = {k}: at rest worst |R − expected| / W: equilibrium {:.2e}, series {:.2} %; \
             S4 peak: equilibrium {:.2} kN ({:+.3} % of 4N), series {:.2} kN ({:+.3} %), \
             P_1 {:.2} kN ({:+.3} %)",
            static_error(0),
            100.0 * static_error(1),
            peaks[0] / 1e3,
            100.0 * (peaks[0] / reference[0] - 1.0),
            peaks[1] / 1e3,
            100.0 * (peaks[1] / reference[0] - 1.0),
            peaks[2] / 1e3,
            100.0 * (peaks[2] / reference[2] - 1.0),
        );
        assert!(static_error(0) < 1e-9, "K = {k}: equilibrium at rest");
        // The series is still far off at 4N, at rest and on the impact.
        assert!(static_error(1) > 0.1, "K = {k}: series at rest");
        assert!(
            (peaks[1] / reference[0] - 1.0).abs() > 0.1,
            "K = {k}: series peak"
        );
        // The equilibrium's peak moves with K no more than the contact force's own peak.
        let moved = (peaks[0] / reference[0] - 1.0).abs();
        let contact_moved = (peaks[2] / reference[2] - 1.0).abs();
        assert!(
            moved <= 1.2 * contact_moved + 1e-4,
            "K = {k}: equilibrium peak moved {moved}"
        );
    }
}

/// The detector while the window moves: the quarter car at 70 km/h from x = 40 m on the
/// travelling window of N = K = 100 (it starts to move after 0.3 m and moves by some 11
/// bays) against a fixed rail of N = K = 250, with a detector of 4 cribs from 42 m: every
/// reading within the window tests' tolerances (3·10⁻³ W at every instant, RMS 5·10⁻⁴ W). A
/// detector the window leaves behind, and one far ahead, read exactly 0 while outside.
#[test]
fn the_readings_are_right_while_the_window_moves() {
    let mut window_params = quarter_car(70.0, 100);
    window_params.vehicle.initial_position = 40.0;
    let mut fixed_params = window_params.clone();
    fixed_params.track.travelling = false;
    fixed_params.track.sleeper_count = 250;
    fixed_params.track.mode_count = 250;
    let w = load(&window_params);
    let detector = Detector {
        position: 42.0,
        crib_count: 4,
        ..Detector::default()
    };
    let (duration, h) = (0.35, window_params.solver.max_step);
    let window = record(
        &mut Monolithic::new(&window_params).expect("valid"),
        &detector,
        duration,
        h,
    );
    let fixed = record(
        &mut Monolithic::new(&fixed_params).expect("valid"),
        &detector,
        duration,
        h,
    );
    let (mut worst, mut sum_sq, mut count, mut peak) = (0.0f64, 0.0, 0usize, 0.0f64);
    for (a, b) in window.equilibrium.iter().zip(&fixed.equilibrium) {
        for (x, y) in a.iter().zip(b) {
            worst = worst.max((x - y).abs());
            sum_sq += (x - y) * (x - y);
            count += 1;
            peak = peak.max(*y);
        }
    }
    let rms = (sum_sq / count as f64).sqrt();
    let moved = *window.offsets.last().expect("samples");
    eprintln!(
        "window vs fixed: {moved} bays moved, largest reading {:.2} kN, max |dR| {:.4} % of W, \
         RMS {:.5} % of W",
        peak / 1e3,
        100.0 * worst / w,
        100.0 * rms / w
    );
    assert!(moved >= 8, "the window moved {moved} bays");
    assert!(
        peak > 0.98 * w,
        "every crib was passed: largest reading {peak}"
    );
    assert!(worst < 3e-3 * w, "max difference {worst} N");
    assert!(rms < 5e-4 * w, "RMS difference {rms} N");

    let mut model = Monolithic::new(&window_params).expect("valid");
    let behind = Detector {
        position: 3.0,
        crib_count: MAX_CRIBS,
        ..Detector::default()
    };
    let ahead = Detector {
        position: 200.0,
        ..Detector::default()
    };
    let mut behind_probe = model.detector_probe(&behind).expect("valid");
    let mut ahead_probe = model.detector_probe(&ahead).expect("valid");
    assert!(behind_probe.inside.iter().all(|&i| i));
    let speed = InputSignal::held(model.speed());
    model.advance(duration, speed).expect("runs");
    let left = model.window().offset() - behind_probe.first_sleeper;
    let behind_readings = model.detector_readings(&mut behind_probe).to_vec();
    for (c, r) in behind_readings.iter().enumerate() {
        if (c as i64) < left {
            assert_eq!(*r, 0.0, "crib {c} left the window");
        } else {
            assert!(
                r.abs() < 1e-3 * w,
                "crib {c} is in the window, at rest: {r}"
            );
        }
    }
    assert!(left >= 1, "the window left {left} cribs behind");
    assert!(model
        .detector_readings(&mut ahead_probe)
        .iter()
        .all(|&r| r == 0.0));
}

/// A wagon (MODEL.md "Wagons and trains", defaults, perfect wheels) at 36 km/h over a crib:
/// its four wheels are read in turn, front to rear, each alone between the gauges and each
/// reading its static load (the crib reads `P_j − m_r ∫ẅ` of the wheel between its gauges).
#[test]
fn the_wheels_of_a_wagon_are_read_in_turn() {
    let mut params = ConsistParameters::default();
    params.consist = Consist::repeated(&Car::wagon(), 1);
    params.speed = 36.0 * KMH;
    let mut model = Monolithic::with_consist(&params).expect("valid");
    let w = model.consist_static_loads();
    let detector = Detector {
        position: 31.2,
        crib_count: 1,
        ..Detector::default()
    };
    let gauges = model
        .detector_probe(&detector)
        .expect("valid")
        .line_gauges(0);
    let out = record(&mut model, &detector, 1.6, 5e-4);
    let mut read_at: Vec<Vec<f64>> = vec![vec![]; 4];
    let (mut worst, mut worst_inertia) = (0.0f64, 0.0f64);
    for n in 0..out.time.len() {
        let inside: Vec<usize> = (0..4)
            .filter(|&j| out.positions[n][j] > gauges.0 && out.positions[n][j] < gauges.1)
            .collect();
        assert!(inside.len() <= 1, "two wheels between the gauges at once");
        if let [j] = inside[..] {
            let r = out.equilibrium[n][0];
            read_at[j].push(out.time[n]);
            worst = worst.max((r - w[j]).abs() / w[j]);
            worst_inertia = worst_inertia.max((r - out.forces[n][j]).abs() / w[j]);
        }
    }
    let mean = |t: &[f64]| t.iter().sum::<f64>() / t.len().max(1) as f64;
    eprintln!(
        "wagon at 36 km/h: wheels read at t = {:.3?} s ({:?} samples), |R − W| ≤ {:.3} %, \
         |R − P_j| ≤ {:.3} %",
        read_at.iter().map(|t| mean(t)).collect::<Vec<_>>(),
        read_at.iter().map(Vec::len).collect::<Vec<_>>(),
        100.0 * worst,
        100.0 * worst_inertia
    );
    for j in 0..4 {
        assert!(
            read_at[j].len() > 40,
            "wheel {} read {} times",
            j + 1,
            read_at[j].len()
        );
        if j > 0 {
            assert!(
                read_at[j][0] > *read_at[j - 1].last().expect("read"),
                "wheel {} out of turn",
                j + 1
            );
        }
    }
    assert!(worst < 0.01, "|R − W| {worst}");
}

/// Bad detectors are refused with the parameter named; the largest crib count is accepted.
#[test]
fn detector_parameters_are_validated() {
    let model = Monolithic::new(&quarter_car(5.0, 100)).expect("valid");
    let refused = |detector: Detector| match model.detector_probe(&detector) {
        Err(ModelError::Parameter(e)) => {
            eprintln!("{e}");
            e.parameter
        }
        other => panic!("{detector:?} accepted: {other:?}"),
    };
    let base = Detector::default();
    for crib_count in [0, MAX_CRIBS + 1] {
        assert_eq!(
            refused(Detector {
                crib_count,
                ..base.clone()
            }),
            "detector.cribCount"
        );
    }
    for position in [f64::NAN, f64::INFINITY, 1e12] {
        assert_eq!(
            refused(Detector {
                position,
                ..base.clone()
            }),
            "detector.position"
        );
    }
    for gauge_offset in [0.0, 0.5, -0.1, f64::NAN] {
        assert_eq!(
            refused(Detector {
                gauge_offset,
                ..base.clone()
            }),
            "detector.gaugeOffset"
        );
    }
    let largest = model
        .detector_probe(&Detector {
            crib_count: MAX_CRIBS,
            position: -1e3,
            ..base
        })
        .expect("accepted");
    assert_eq!(largest.crib_count(), MAX_CRIBS);
    assert!(largest.inside.iter().all(|&i| !i), "far behind the rail");
}

/// Reading the detector at every step changes nothing of the run (RK4 and the exponential
/// scheme): the same state bit for bit.
#[test]
fn reading_the_detector_does_not_disturb_the_run() {
    for method in railvti::model::params::SolverMethod::ALL {
        let mut params = Scenario::S4.parameters();
        params.solver.method = method;
        let mut flat = params.wheel_flats[0][0];
        flat.position = 0.2;
        params.wheel_flats[0] = vec![flat];
        let mut read = Monolithic::new(&params).expect("valid");
        let mut plain = read.clone();
        let mut probe = read.detector_probe(&Detector::default()).expect("valid");
        let speed = InputSignal::held(read.speed());
        let h = params.solver.max_step;
        for n in 1..=400 {
            read.advance(n as f64 * h, speed).expect("runs");
            read.detector_readings(&mut probe);
            plain.advance(n as f64 * h, speed).expect("runs");
        }
        assert_eq!(read.dynamic_state(), plain.dynamic_state(), "{method:?}");
    }
}

/// The track subsystem (the track side of a split pair) reads the same way: at rest under its
/// ports' loads each crib with a port between its gauges reads that load to round-off and an
/// empty crib 0; pressed 0.05 mm further it rings, and reading it at every step changes
/// nothing of its run.
#[test]
fn the_track_subsystem_reads_its_ports_loads() {
    let params = quarter_car(0.0, 100);
    let (loads, positions) = ([102_514.5, 90_000.0], [10.5, 9.25]);
    let (track, contact, solver) = (&params.track, &params.contact, &params.solver);
    let mut subsystem =
        TrackSubsystem::with_ports(track, contact, solver, &loads, &positions, 0.0, None)
            .expect("valid");
    let detector = Detector {
        position: 9.0,
        crib_count: 3,
        ..Detector::default()
    };
    let mut probe = subsystem.detector_probe(&detector).expect("valid");
    let readings = subsystem.detector_readings(&mut probe).to_vec();
    for (r, expected) in readings.iter().zip([loads[1], 0.0, loads[0]]) {
        assert!((r - expected).abs() < 1e-6, "{r} against {expected}");
    }
    let tread: Vec<InputSignal> = subsystem
        .port_static_tread()
        .iter()
        .map(|u| InputSignal::held(u + 5e-5))
        .collect();
    let held: Vec<InputSignal> = positions.iter().map(|&x| InputSignal::held(x)).collect();
    let mut plain = subsystem.clone();
    let (h, mut largest) = (solver.max_step, 0.0f64);
    for n in 1..=400 {
        let end = n as f64 * h;
        subsystem.advance(end, &tread, &held).expect("runs");
        largest = largest.max(subsystem.detector_readings(&mut probe)[2]);
        plain.advance(end, &tread, &held).expect("runs");
    }
    eprintln!(
        "track subsystem pressed 0.05 mm: crib 3 reads up to {:.1} kN",
        largest / 1e3
    );
    assert!(largest > 1.05 * loads[0], "the press is read: {largest}");
    assert_eq!(subsystem.dynamic_state(), plain.dynamic_state());
}
