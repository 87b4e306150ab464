//! Vehicle.fmu + Track.fmu coupled by fmu-build's co-simulation master, against
//! VehicleTrack.fmu driven the same way. Needs `target/fmu/{Vehicle,Track,VehicleTrack}.fmu`
//! (`cargo run --release -p fmu-build -- package`).

use std::collections::BTreeSet;

use fmi_rs::model_description::fmi2::Causality;
use fmu_build::master::{
    compare, run_monolithic, run_split, run_split_counted, CsFmu, RunSettings, Scheme,
    SpeedProfile, SplitPair,
};
use fmu_build::simulate::Recording;
use railvti::fmus::parameters::start_values;
use railvti::model::{Parameters, Scenario};

mod common;
use common::fmu_dir;

fn column(recording: &Recording, name: &str) -> Vec<f64> {
    recording
        .column(name)
        .unwrap_or_else(|| panic!("{name} is not recorded"))
}

fn peak(recording: &Recording, name: &str) -> (f64, f64) {
    let values = column(recording, name);
    let (index, value) = values
        .iter()
        .copied()
        .enumerate()
        .fold(
            (0, f64::MIN),
            |best, (i, v)| if v > best.1 { (i, v) } else { best },
        );
    (recording.times[index], value)
}

fn recommended_matches_monolithic(scenario: Scenario) {
    let dir = fmu_dir();
    let settings = RunSettings::new(&scenario.parameters(), scenario.duration(), 78e-6);
    let split = run_split(&dir, &settings, Scheme::Recommended).expect("split run");
    let mono = run_monolithic(&dir.join("VehicleTrack.fmu"), &settings).expect("monolithic run");
    for name in ["wheel[1].contactForce", "wheel[2].contactForce"] {
        let (peak_error, rms) = compare(&split, &mono, name).expect("comparable");
        assert!(
            peak_error < 5e-3,
            "{} {name}: peak {:?} split against {:?} monolithic (relative error {peak_error:.2e})",
            scenario.name(),
            peak(&split, name),
            peak(&mono, name)
        );
        assert!(
            rms < 1e-2,
            "{} {name}: RMS difference {rms:.2e} of the peak",
            scenario.name()
        );
    }
}

#[test]
fn recommended_scheme_matches_vehicle_track_fmu_s1() {
    recommended_matches_monolithic(Scenario::S1);
}

#[test]
fn recommended_scheme_matches_vehicle_track_fmu_s4() {
    recommended_matches_monolithic(Scenario::S4);
}

#[test]
fn every_scheme_converges_with_the_communication_step() {
    let dir = fmu_dir();
    let params = Scenario::S4.parameters();
    // The front flat hits at 0.0727 s; the first 0.1 s hold the impact and its ring-down.
    let stop = 0.1;
    let steps = [312e-6, 156e-6, 78e-6, 39e-6];
    let references: Vec<Recording> = steps
        .iter()
        .map(|&h| {
            run_monolithic(
                &dir.join("VehicleTrack.fmu"),
                &RunSettings::new(&params, stop, h),
            )
            .expect("monolithic run")
        })
        .collect();
    // The iterative scheme's error at 78 and 39 us is at the level where the two integrations
    // differ in round-off (a few 1e-5), so a strict decrease is not its property; its own test
    // below bounds it.
    for scheme in Scheme::ALL.into_iter().filter(|&s| s != Scheme::Iterative) {
        let errors: Vec<f64> = steps
            .iter()
            .zip(&references)
            .map(|(&h, reference)| {
                let run = run_split(&dir, &RunSettings::new(&params, stop, h), scheme)
                    .expect("split run");
                compare(&run, reference, "wheel[1].contactForce")
                    .expect("comparable")
                    .0
            })
            .collect();
        for pair in errors.windows(2) {
            assert!(
                pair[1] < pair[0],
                "{}: peak errors {errors:?} at steps {steps:?} do not decrease",
                scheme.name()
            );
        }
    }
}

fn perfect_wheel_stays_static(tread_offset: f64) {
    let mut params = Parameters::default();
    params.wheel_flats = [vec![], vec![]];
    params.speed = 70.0 / 3.6;
    let mut settings = RunSettings::new(&params, 0.1, 78e-6);
    settings.tread_offset = tread_offset;
    let run = run_split(&fmu_dir(), &settings, Scheme::Recommended).expect("split run");
    let static_load = 102514.5;
    for name in ["wheel[1].contactForce", "wheel[2].contactForce"] {
        let worst = column(&run, name)
            .iter()
            .map(|p| (p - static_load).abs() / static_load)
            .fold(0.0, f64::max);
        assert!(
            worst < 5e-3,
            "{name} with the tread datum shifted by {tread_offset} m: {worst:.2e} off the static load"
        );
    }
}

#[test]
fn perfect_wheel_keeps_the_static_load() {
    perfect_wheel_stays_static(0.0);
}

#[test]
fn perfect_wheel_keeps_the_static_load_with_a_shifted_tread_datum() {
    perfect_wheel_stays_static(1e-3);
}

#[test]
fn varying_speed_moves_wheels_and_flats_alike() {
    let dir = fmu_dir();
    let scenario = Scenario::S1;
    let params = scenario.parameters();
    let stop = scenario.duration();
    let mut settings = RunSettings::new(&params, stop, 78e-6);
    // Linear deceleration from 70 to 30 km/h over the run.
    settings.speed = SpeedProfile {
        initial: 70.0 / 3.6,
        acceleration: (30.0 - 70.0) / 3.6 / stop,
    };
    let split = run_split(&dir, &settings, Scheme::Recommended).expect("split run");
    let mono = run_monolithic(&dir.join("VehicleTrack.fmu"), &settings).expect("monolithic run");
    let x0 = params.vehicle.initial_position;
    let expected_end =
        x0 + settings.speed.initial * stop + 0.5 * settings.speed.acceleration * stop * stop;
    for run in [&split, &mono] {
        let end = *column(run, "wheel[1].position").last().expect("non-empty");
        assert!(
            (end - expected_end).abs() < 1e-6,
            "front wheel ends at {end} m, the speed profile gives {expected_end} m"
        );
    }
    for name in ["wheel[1].position", "wheel[2].position"] {
        let worst = column(&split, name)
            .iter()
            .zip(column(&mono, name))
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            worst < 1e-9,
            "{name}: split and monolithic differ by {worst} m"
        );
    }
    // The rear flat passes the rail at the same instants in both runs.
    let depth_split = column(&split, "wheel[2].flatDepth");
    let depth_mono = column(&mono, "wheel[2].flatDepth");
    let worst = depth_split
        .iter()
        .zip(&depth_mono)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-9,
        "wheel[2].flatDepth: split and monolithic differ by {worst} m"
    );
    assert!(
        depth_mono.iter().copied().fold(0.0, f64::max) > 0.39e-3,
        "the flat never meets the rail in the decelerating run"
    );
    let (t_split, p_split) = peak(&split, "wheel[2].contactForce");
    let (t_mono, p_mono) = peak(&mono, "wheel[2].contactForce");
    assert!(
        (t_split - t_mono).abs() <= 2.0 * 78e-6,
        "rear contact-force peak at {t_split} s split, {t_mono} s monolithic"
    );
    assert!(
        (p_split - p_mono).abs() / p_mono < 5e-3,
        "rear contact-force peak {p_split} N split, {p_mono} N monolithic"
    );
    // The decelerating run meets the flat later than the constant-speed one.
    let constant = run_monolithic(
        &dir.join("VehicleTrack.fmu"),
        &RunSettings::new(&params, stop, 78e-6),
    )
    .expect("monolithic run");
    let first_contact = |run: &Recording| {
        let depth = column(run, "wheel[2].flatDepth");
        depth
            .iter()
            .position(|&d| d > 0.0)
            .map(|i| run.times[i])
            .expect("the flat meets the rail")
    };
    let (t_decelerating, t_constant) = (first_contact(&mono), first_contact(&constant));
    assert_eq!(first_contact(&split), t_decelerating);
    assert!(
        t_decelerating > t_constant + 1e-3,
        "the flat meets the rail at {t_decelerating} s decelerating, {t_constant} s at constant speed"
    );
}

/// Which outputs of `fmu` change at once when each input is perturbed (no step in between).
fn probed_dependencies(fmu: &CsFmu) -> BTreeSet<(String, String)> {
    let inputs = fmu.names(Causality::Input);
    let outputs = fmu.names(Causality::Output);
    let output_vrs = fmu.vrs(&outputs).expect("outputs");
    let before = fmu.get_reals(&output_vrs).expect("readable");
    let mut found = BTreeSet::new();
    for input in &inputs {
        let vr = [fmu.vr(input).expect("input")];
        let value = fmu.get_reals(&vr).expect("readable")[0];
        // Large enough to show in every output that reacts, small enough to keep contact.
        let delta = match input.rsplit('.').next() {
            Some("contactForce") => 1e3,
            Some("treadDisplacement") => 1e-6,
            Some("position") => 1e-2,
            _ => 0.5,
        };
        fmu.set_reals(&vr, &[value + delta]).expect("settable");
        let after = fmu.get_reals(&output_vrs).expect("readable");
        for (k, name) in outputs.iter().enumerate() {
            if (after[k] - before[k]).abs() > 1e-12 * before[k].abs().max(1e-9) {
                found.insert((name.clone(), input.clone()));
            }
        }
        fmu.set_reals(&vr, &[value]).expect("settable");
        let restored = fmu.get_reals(&output_vrs).expect("readable");
        assert_eq!(
            restored, before,
            "outputs do not return when {input} is restored"
        );
    }
    found
}

/// The `<Outputs>` dependencies of the model description as (output, input) names.
fn declared_dependencies(fmu: &CsFmu) -> BTreeSet<(String, String)> {
    let md = fmu.model_description();
    let name = |index: u32| md.modelVariables[index as usize - 1].name.clone();
    let mut declared = BTreeSet::new();
    for unknown in &md.outputs {
        let dependencies = unknown
            .dependencies
            .as_ref()
            .unwrap_or_else(|| panic!("{} declares no dependencies", name(unknown.index)));
        for &d in dependencies {
            declared.insert((name(unknown.index), name(d)));
        }
    }
    declared
}

#[test]
fn model_structure_dependencies_match_a_probe_through_fmi() {
    let dir = fmu_dir();
    let params = Scenario::S4.parameters();
    let settings = RunSettings::new(&params, 0.01, 78e-6);
    let pair = fmu_build::master::SplitPair::new(
        &dir.join("Vehicle.fmu"),
        &dir.join("Track.fmu"),
        &settings,
    )
    .expect("initializes");
    for n in 0..5 {
        pair.step(
            Scheme::Recommended,
            n as f64 * 78e-6,
            78e-6,
            (params.speed, 0.0),
        )
        .expect("steps");
    }
    let vehicle = probed_dependencies(&pair.vehicle);
    assert!(
        vehicle.is_empty(),
        "Vehicle outputs react at once to {vehicle:?}"
    );
    assert_eq!(vehicle, declared_dependencies(&pair.vehicle));

    let track = probed_dependencies(&pair.track);
    let expected: BTreeSet<(String, String)> = (1..=2)
        .flat_map(|j| {
            [
                ("contactForce", "treadDisplacement"),
                ("contactForce", "position"),
                ("railDisplacement", "position"),
            ]
            .map(|(o, i)| (format!("wheel[{j}].{o}"), format!("wheel[{j}].{i}")))
        })
        .collect();
    assert_eq!(track, expected, "Track's direct feedthrough");
    // The rail-top profile under a wheel, η(x_j), follows its position as declared, but the
    // probe runs on a perfect rail (η ≡ 0), where it cannot see that dependency.
    let mut declared = declared_dependencies(&pair.track);
    for j in 1..=2 {
        let profile = (
            format!("wheel[{j}].railProfile"),
            format!("wheel[{j}].position"),
        );
        assert!(declared.remove(&profile), "Track declares {profile:?}");
    }
    assert_eq!(track, declared, "Track's ModelStructure");
    // The start values cover every parameter both FMUs need.
    assert!(start_values(&params).iter().any(|(n, _)| n == "speed"));
}

#[test]
fn iterative_scheme_matches_vehicle_track_fmu() {
    let dir = fmu_dir();
    // (step, largest peak error allowed for either wheel)
    let cases = [(78e-6, 1e-3), (156e-6, 1e-2), (312e-6, 1e-2)];
    let mut table = String::from(
        "\niterative scheme, peak contact force against VehicleTrack.fmu at the same step\n\
         | scenario | step (us) | error P1 | error P2 | iterations mean / max | wall (s) |\n\
         |---|---:|---:|---:|---:|---:|\n",
    );
    let mut failures = Vec::new();
    for scenario in [Scenario::S1, Scenario::S4] {
        for (h, limit) in cases {
            let settings = RunSettings::new(&scenario.parameters(), scenario.duration(), h);
            let start = std::time::Instant::now();
            let (split, stats) =
                run_split_counted(&dir, &settings, Scheme::Iterative).expect("iterative run");
            let wall = start.elapsed().as_secs_f64();
            let stats = stats.expect("the iterative scheme counts its iterations");
            let mono =
                run_monolithic(&dir.join("VehicleTrack.fmu"), &settings).expect("monolithic run");
            assert_eq!(split.times, mono.times, "different communication points");
            assert_eq!(stats.steps, split.times.len() - 1, "one count per step");
            // S1's rear flat and S4's front flat make real impacts, far above the static load:
            // the peaks compared are those of the impacts.
            let impact = ["wheel[1].contactForce", "wheel[2].contactForce"]
                .map(|name| peak(&mono, name).1)
                .into_iter()
                .fold(0.0, f64::max);
            assert!(impact > 1.5 * 102514.5, "{}: no impact", scenario.name());
            let errors = ["wheel[1].contactForce", "wheel[2].contactForce"]
                .map(|name| compare(&split, &mono, name).expect("comparable").0);
            table.push_str(&format!(
                "| {} | {:.0} | {:.4} % | {:.4} % | {:.2} / {} | {wall:.2} |\n",
                scenario.name(),
                h * 1e6,
                100.0 * errors[0],
                100.0 * errors[1],
                stats.mean,
                stats.max
            ));
            for (name, error) in ["P1", "P2"].iter().zip(errors) {
                // Written so that a NaN error fails too.
                if error.is_nan() || error > limit {
                    failures.push(format!(
                        "{} at {:.0} us: peak {name} off by {:.4} % (limit {:.2} %)",
                        scenario.name(),
                        h * 1e6,
                        100.0 * error,
                        100.0 * limit
                    ));
                }
            }
            // The predictor plus one correction settle nearly every step; a scheme that needed
            // many iterations would cost more than halving the step of the explicit one.
            if stats.mean >= 4.0 || stats.max > 8 {
                failures.push(format!(
                    "{} at {:.0} us: {:.2} iterations per step on average, {} at most",
                    scenario.name(),
                    h * 1e6,
                    stats.mean,
                    stats.max
                ));
            }
        }
    }
    println!("{table}");
    assert!(failures.is_empty(), "{}\n{table}", failures.join("\n"));
}

#[test]
fn three_point_iterative_scheme_matches_vehicle_track_fmu() {
    // The literal scheme (the tread through three points too) against the one with the
    // vehicle's end tread rate: both tabulated at every step, only the three-point variant at
    // 78 us asserted here (the end-slope one is bounded by its own test above). At 312 us the
    // three-point tread does not resolve a flat's passage, so there it is reported, not held
    // to a bound.
    let dir = fmu_dir();
    let limit = 1e-3;
    let mut table = String::from(
        "\nboth iterative variants, peak contact force against VehicleTrack.fmu at the same step\n\
         | scenario | step (us) | scheme | error P1 | error P2 | iterations mean / max |\n\
         |---|---:|---|---:|---:|---:|\n",
    );
    let mut failures = Vec::new();
    for scenario in [Scenario::S1, Scenario::S4] {
        for h in [78e-6, 156e-6, 312e-6] {
            let settings = RunSettings::new(&scenario.parameters(), scenario.duration(), h);
            let mono =
                run_monolithic(&dir.join("VehicleTrack.fmu"), &settings).expect("monolithic run");
            for scheme in [Scheme::Iterative, Scheme::IterativeThreePoint] {
                let (split, stats) =
                    run_split_counted(&dir, &settings, scheme).expect("iterative run");
                let stats = stats.expect("the iterative schemes count their iterations");
                assert_eq!(split.times, mono.times, "different communication points");
                let errors = ["wheel[1].contactForce", "wheel[2].contactForce"]
                    .map(|name| compare(&split, &mono, name).expect("comparable").0);
                table.push_str(&format!(
                    "| {} | {:.0} | {} | {:.4} % | {:.4} % | {:.2} / {} |\n",
                    scenario.name(),
                    h * 1e6,
                    scheme.name(),
                    100.0 * errors[0],
                    100.0 * errors[1],
                    stats.mean,
                    stats.max
                ));
                if scheme != Scheme::IterativeThreePoint || h != 78e-6 {
                    continue;
                }
                for (name, error) in ["P1", "P2"].iter().zip(errors) {
                    // Written so that a NaN error fails too.
                    if error.is_nan() || error > limit {
                        failures.push(format!(
                            "{} at 78 us: peak {name} off by {:.4} % (limit {:.2} %)",
                            scenario.name(),
                            100.0 * error,
                            100.0 * limit
                        ));
                    }
                }
            }
        }
    }
    println!("{table}");
    assert!(failures.is_empty(), "{}\n{table}", failures.join("\n"));
}

#[test]
fn iterative_scheme_beats_the_explicit_one_at_a_coarse_step() {
    // At 312 us the recommended (explicit) scheme is several per cent off on S4's impact; the
    // iterative one must do far better, or its iterations would be for nothing.
    let dir = fmu_dir();
    let params = Scenario::S4.parameters();
    let settings = RunSettings::new(&params, 0.1, 312e-6);
    let mono = run_monolithic(&dir.join("VehicleTrack.fmu"), &settings).expect("monolithic run");
    let error = |scheme| {
        let run = run_split(&dir, &settings, scheme).expect("split run");
        compare(&run, &mono, "wheel[1].contactForce")
            .expect("comparable")
            .0
    };
    let (iterative, recommended) = (error(Scheme::Iterative), error(Scheme::Recommended));
    assert!(
        mono.column("wheel[1].contactForce")
            .expect("recorded")
            .into_iter()
            .fold(0.0, f64::max)
            > 2.0 * 102514.5,
        "S4's impact is not in the first 0.1 s"
    );
    assert!(
        iterative < recommended / 10.0,
        "peak error {iterative:.3e} iterative, {recommended:.3e} recommended"
    );
}

/// Every output of both FMUs, as bit patterns.
fn output_bits(pair: &SplitPair) -> Vec<u64> {
    let mut bits = Vec::new();
    for fmu in [&pair.vehicle, &pair.track] {
        let vrs = fmu.vrs(&fmu.names(Causality::Output)).expect("outputs");
        bits.extend(
            fmu.get_reals(&vrs)
                .expect("readable")
                .iter()
                .map(|v| v.to_bits()),
        );
    }
    bits
}

#[test]
fn restored_fmu_states_continue_bit_identically() {
    let dir = fmu_dir();
    let params = Scenario::S4.parameters();
    let h = 78e-6;
    let settings = RunSettings::new(&params, 0.1, h);
    let pair = SplitPair::new(&dir.join("Vehicle.fmu"), &dir.join("Track.fmu"), &settings)
        .expect("initializes");
    let step = |n: usize| {
        pair.step(Scheme::Recommended, n as f64 * h, h, (params.speed, 0.0))
            .expect("steps")
    };
    // N steps to just before S4's impact (0.0727 s), M steps through it: the continuation
    // leaves and regains contact, where any state left out would show.
    let (n_before, m) = (920, 40);
    for n in 0..n_before {
        step(n);
    }
    let vehicle_state = pair.vehicle.get_state(None).expect("vehicle state");
    let track_state = pair.track.get_state(None).expect("track state");
    let at_save = output_bits(&pair);
    let mut first = Vec::new();
    for n in n_before..n_before + m {
        step(n);
        first.push(output_bits(&pair));
    }
    assert_ne!(
        first.last(),
        Some(&at_save),
        "the continuation did not move"
    );
    // A state of one instance is refused by the other.
    assert!(pair.track.set_state(&vehicle_state).is_err());
    pair.vehicle
        .set_state(&vehicle_state)
        .expect("vehicle restores");
    pair.track.set_state(&track_state).expect("track restores");
    assert_eq!(
        output_bits(&pair),
        at_save,
        "outputs right after the restore"
    );
    for (k, n) in (n_before..n_before + m).enumerate() {
        step(n);
        let again = output_bits(&pair);
        assert!(
            again == first[k],
            "step {} after the restore differs from the first continuation",
            k + 1
        );
    }
    pair.vehicle.free_state(vehicle_state).expect("frees");
    pair.track.free_state(track_state).expect("frees");
}
