//! A wheel impact load detector on the modal rail (docs/design/detector.md): what each crib's
//! shear-bridge circuit reads, `R = V(a) − V(b)` between its gauges, by the equilibrium of the
//! rail between them (the outputs) and by the third derivative of the sine series.

use railvti::model::params::{Detector, MAX_CRIBS};
use railvti::model::{
    Car, Consist, ConsistParameters, DetectorProbe, Flat, InputSignal, ModelError, Monolithic,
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
