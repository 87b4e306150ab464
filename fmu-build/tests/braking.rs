//! fmu-build's brake model and braking master (`fmu_build::braking`) with our FMUs. Needs
//! `target/fmu/{Vehicle,Track,VehicleTrack}.fmu` (`cargo run --release -p fmu-build -- package`).

use fmu_build::braking::{run_braking, run_s5, BrakeModel, BrakeParams, VehicleSide};
use railvti::model::Parameters;

mod common;
use common::fmu_dir;

/// The brake model alone under constant contact forces: the analytic stop of a constant
/// demand behind the first-order lag (stopping time t_b + v0/a + τ).
#[test]
fn brake_model_matches_its_analytic_stop() {
    let params = BrakeParams::s5(&Parameters::default());
    let (t_stop, x_stop) = params.analytic_stop();
    let expected_time = params.brake_start + params.initial_speed + params.cylinder_time_constant;
    assert!((t_stop - expected_time).abs() < 1e-9, "{t_stop}");
    let mut brake = BrakeModel::new(params, [102514.5; 2]);
    let (mut t, h) = (0.0, 1e-3);
    while !brake.stopped() {
        brake.step(t, h);
        t += h;
        assert!(t < 30.0);
    }
    assert!(t - h < t_stop && t_stop <= t + 1e-9, "{t} {t_stop}");
    let error = (brake.distance() - x_stop).abs() / x_stop;
    assert!(error < 1e-9, "{} against {x_stop}", brake.distance());
}

/// A hard stop (some 40 m, the length of a fixed Table 1 rail) through VehicleTrack.fmu and through Vehicle.fmu +
/// Track.fmu: the front wheel's travel from the brake application to standstill within 0.5 %
/// of the analytic value, and the two couplings agree on every flat passage's peak.
#[test]
fn hard_stop_through_our_fmus() {
    let vehicle = Parameters::default();
    let mut brake_params = BrakeParams::s5(&vehicle);
    brake_params.demand_deceleration = 5.0;
    brake_params.cylinder_time_constant = 0.2;
    brake_params.brake_start = 0.1;
    brake_params.adhesion_coefficient = 0.6;
    let (t_stop, x_stop) = brake_params.analytic_stop();
    let analytic = x_stop - brake_params.initial_speed * brake_params.brake_start;
    let step = 78e-6;
    let mut peaks = Vec::new();
    for split in [false, true] {
        let side = if split {
            VehicleSide::split(&fmu_dir(), &vehicle, 10.0)
        } else {
            VehicleSide::monolithic(&fmu_dir().join("VehicleTrack.fmu"), &vehicle, 10.0)
        }
        .expect("FMUs");
        let mut brake = BrakeModel::new(brake_params.clone(), [0.0; 2]);
        let run = run_braking(&side, &mut brake, step, 10.0, 0.1).expect("run");
        let distance = run.stopping_distance().expect("standstill");
        println!(
            "split {split}: stop at {:.4} s (analytic {t_stop:.4} s), {distance:.4} m (analytic {analytic:.4} m)",
            run.stop_time.unwrap_or(f64::NAN)
        );
        assert!((distance - analytic).abs() < 5e-3 * analytic);
        peaks.push(run.passages(1));
    }
    assert_eq!(peaks[0].len(), peaks[1].len());
    assert!(peaks[0].len() >= 10, "{} passages", peaks[0].len());
    for (a, b) in peaks[0].iter().zip(&peaks[1]) {
        println!(
            "{:.2} km/h: {:.2} kN / {:.2} kN",
            a.speed * 3.6,
            a.peak * 1e-3,
            b.peak * 1e-3
        );
        assert!((a.peak - b.peak).abs() < 5e-3 * a.peak);
    }
}

/// Scenario S5 on the default track (N = K = 100), which travels with the vehicle over the whole
/// stop of some 200 m, through VehicleTrack.fmu at 78 µs: no error on the way or at rest, the
/// stopping distance within 0.05 % of the brake model's analytic value for rolling wheels, an
/// impact at every passage of the flat, and after 2 s at rest both contact forces back at the
/// static load (MODEL.md Table 1, 102514.5 N; no load transfer once the deceleration is 0).
#[test]
fn s5_stops_on_the_default_travelling_track() {
    let (run, params) = run_s5(&fmu_dir(), 78e-6, false).expect("S5 runs to its end");
    assert!(params.track.travelling);
    assert_eq!(
        (params.track.sleeper_count, params.track.mode_count),
        (100, 100)
    );
    let brake = BrakeParams::s5(&params);
    let (_, x_stop) = brake.analytic_stop();
    let analytic = x_stop - brake.initial_speed * brake.brake_start;
    let distance = run.stopping_distance().expect("standstill");
    println!("S5: stopping distance {distance:.3} m, analytic {analytic:.3} m");
    assert!(
        distance > 150.0,
        "the stop ran far past the fixed rail's 60 m"
    );
    assert!((distance - analytic).abs() < 5e-4 * analytic);
    let static_load = 102514.5;
    let passages = run.passages(1);
    assert!(passages.len() >= 70, "{} passages", passages.len());
    for p in passages.iter().filter(|p| p.speed > 5.0) {
        assert!(p.peak > 1.1 * static_load, "{p:?}");
    }
    let at_rest = run.contact_force.last().expect("samples");
    for force in at_rest {
        assert!(
            (force - static_load).abs() < 1e-3 * static_load,
            "{at_rest:?}"
        );
    }
}
