//! MODEL.md "Check values": static equilibrium, Table 1, N = K = 100, x₀ = 10 m, no flat.

use railvti::model::{Monolithic, Parameters};

fn perfect_wheels() -> Parameters {
    let mut params = Parameters::default();
    params.wheel_flats = [vec![], vec![]];
    params.speed = 0.0;
    params
}

fn assert_rel(name: &str, actual: f64, expected: f64, tolerance: f64) {
    let error = (actual - expected).abs() / expected.abs();
    assert!(
        error <= tolerance,
        "{name}: {actual} against {expected} (relative error {error:.2e} > {tolerance:.0e})"
    );
}

/// Check values are quoted to 5–6 significant digits; 1e-4 relative is what the issue asks.
const TOL: f64 = 1e-4;

#[test]
fn static_wheel_and_vehicle_values() {
    let model = Monolithic::new(&perfect_wheels()).expect("valid");
    let o = model.outputs();
    for w in &o.wheels {
        assert_rel("contact force", w.contact_force, 102514.5, TOL);
        assert_rel("bearing force", w.bearing_force, 97609.5, TOL);
    }
    assert_rel("w_w1", o.wheels[0].displacement, 1.21798e-3, TOL);
    assert_rel("w_r(x_1)", o.wheels[0].rail_displacement, 1.10642e-3, TOL);
    assert_rel("w_t", o.body.bogie_displacement, 1.34177e-3, TOL);
    assert_rel("w_c", o.body.car_body_displacement, 32.4897e-3, TOL);
    // ψ is quoted as "≈ 1.2e-7 rad": two digits.
    assert_rel("psi", o.body.bogie_pitch, 1.2e-7, 0.05);
}

#[test]
fn static_sleeper_values() {
    let model = Monolithic::new(&perfect_wheels()).expect("valid");
    let pad = [11.727, 36.908, 50.347, 50.297, 42.787, 16.870];
    let ballast = [6.138, 44.579, 63.629, 62.782, 53.674, 13.559];
    for (offset, sleeper) in (13..=18).enumerate() {
        let r = model.sleeper_response(&model.sleeper_probe(sleeper).expect("exists"));
        // Quoted to 1 N: the tolerance is the larger of 1e-4 relative and the quoting step.
        let tol = |v: f64| TOL.max(0.5 / v);
        assert_rel(
            &format!("pad force {sleeper}"),
            r.pad_force * 1e-3,
            pad[offset],
            tol(pad[offset] * 1e3),
        );
        assert_rel(
            &format!("ballast force {sleeper}"),
            r.ballast_force * 1e-3,
            ballast[offset],
            tol(ballast[offset] * 1e3),
        );
    }
    let r = model.sleeper_response(&model.sleeper_probe(15).expect("exists"));
    assert_rel("rail at 15", r.rail_displacement, 1.16898e-3, TOL);
    assert_rel("sleeper at 15", r.sleeper_displacement, 0.74942e-3, TOL);
    assert_rel("ballast at 15", r.ballast_displacement, 0.47278e-3, TOL);
}

/// The initial state is an equilibrium to round-off: every acceleration of the coupled
/// right-hand side vanishes (against g for the vehicle, against the pad force scale for the track).
#[test]
fn static_state_has_zero_accelerations() {
    let mut model = Monolithic::new(&perfect_wheels()).expect("valid");
    let rate = model.derivative();
    let n = model.state().len();
    let track_len = model.track().state_len();
    // Vehicle accelerations: indices 5..10 of [vehicle(10), track].
    for (i, a) in rate[5..10].iter().enumerate() {
        assert!(a.abs() < 1e-9 * 9.81, "vehicle acceleration {i}: {a}");
    }
    // Track accelerations: the second half of the track state. A rail mode acceleration is
    // compared with 2/(m_r l)·P, the modal acceleration one wheel load alone would give.
    let p = Parameters::default();
    let scale = 2.0 / (p.track.rail_mass_per_length * p.track.rail_length()) * 102514.5;
    for (i, a) in rate[n - track_len / 2..].iter().enumerate() {
        assert!(a.abs() < 1e-9 * scale, "track acceleration {i}: {a}");
    }
}
