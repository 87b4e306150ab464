//! MODEL.md check value R3: the quarter car (Table 1, perfect wheels and rail, 70 km/h,
//! x_0 = 10 m, N = K = 100, 0.7 s) over sleeper 30 hanging above a gap.

use railvti::model::params::{Parameters, SolverMethod, SupportDefect};
use railvti::model::{InputSignal, Monolithic, Scenario};

/// The quantities R3 names, in N.
#[derive(Debug)]
struct Peaks {
    /// Peak pad force at sleepers 29, 30, 31.
    pads: [f64; 3],
    /// Smallest and largest front-wheel contact force.
    contact: (f64, f64),
}

fn run(gap: Option<f64>, method: SolverMethod, step: f64) -> Peaks {
    let mut p: Parameters = Scenario::S1.parameters();
    p.wheel_flats = [vec![], vec![]];
    p.solver.method = method;
    p.solver.max_step = step;
    if let Some(g) = gap {
        p.track.defects = vec![SupportDefect::hanging(30, g)];
    }
    let mut model = Monolithic::new(&p).expect("valid");
    let mut probes: Vec<_> = [29, 30, 31]
        .iter()
        .map(|&s| model.sleeper_probe(s).expect("a sleeper of the line"))
        .collect();
    let mut pads = [f64::MIN; 3];
    let mut contact = (f64::MAX, f64::MIN);
    // Sampled at 78 µs whatever the step (the exponential scheme takes longer steps).
    let sample = 78e-6;
    let samples = (0.7f64 / sample).round() as usize;
    for i in 1..=samples {
        model
            .advance(i as f64 * sample, InputSignal::held(p.speed))
            .expect("runs");
        let force = model.outputs().wheels[0].contact_force;
        contact = (contact.0.min(force), contact.1.max(force));
        for (peak, probe) in pads.iter_mut().zip(probes.iter_mut()) {
            model.refresh_probe(probe);
            *peak = peak.max(model.sleeper_response(probe).pad_force);
        }
    }
    let peaks = Peaks { pads, contact };
    println!(
        "gap {gap:?}, {method:?} at {step:e} s: pads {:.3} / {:.3} / {:.3} kN, \
         P_1 {:.3} .. {:.3} kN",
        pads[0] / 1e3,
        pads[1] / 1e3,
        pads[2] / 1e3,
        contact.0 / 1e3,
        contact.1 / 1e3
    );
    peaks
}

/// `value` (N) within `tolerance` (N) of MODEL.md's `expected_kn`.
fn assert_near(name: &str, value: f64, expected_kn: f64, tolerance: f64) {
    assert!(
        (value - expected_kn * 1e3).abs() <= tolerance,
        "{name}: {:.3} kN, MODEL.md {expected_kn} kN (±{tolerance} N)",
        value / 1e3
    );
}

/// R3's values, given to 10 N: within 15 N (their rounding and our step) for RK4 at the
/// paper's 78 µs; `tolerance` for other schemes.
fn check_r3(method: SolverMethod, step: f64, tolerance: f64) {
    let nominal = run(None, method, step);
    for (k, pad) in nominal.pads.iter().enumerate() {
        assert_near(&format!("nominal pad {}", 29 + k), *pad, 50.50, tolerance);
    }
    let wide = run(Some(2e-3), method, step);
    // The sleeper hangs in the air: its pad carries (almost) nothing.
    assert!(
        wide.pads[1] <= 0.07e3 + tolerance,
        "2 mm: pad 30 {:.3} kN",
        wide.pads[1] / 1e3
    );
    assert!(wide.pads[1] > 0.0, "pad 30 carries the sleeper's weight");
    assert_near("2 mm: pad 29", wide.pads[0], 73.43, tolerance);
    assert_near("2 mm: pad 31", wide.pads[2], 73.59, tolerance);
    assert_near("2 mm: min P_1", wide.contact.0, 101.54, tolerance);
    assert_near("2 mm: max P_1", wide.contact.1, 103.94, tolerance);
    let narrow = run(Some(0.2e-3), method, step);
    assert_near("0.2 mm: pad 29", narrow.pads[0], 53.87, tolerance);
    assert_near("0.2 mm: pad 30", narrow.pads[1], 43.16, tolerance);
    assert_near("0.2 mm: pad 31", narrow.pads[2], 53.97, tolerance);
}

#[test]
fn r3_with_rk4_at_78_us() {
    check_r3(SolverMethod::Rk4, 78e-6, 15.0);
}
