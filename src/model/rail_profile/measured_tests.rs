use super::*;
use std::f64::consts::PI;
use std::fmt::Write as _;

fn source() -> PathBuf {
    PathBuf::from("/profiles/test.csv")
}

fn parse(text: &str) -> Result<MeasuredProfile, ProfileFileError> {
    MeasuredProfile::parse(text, &source())
}

/// MODEL.md R1's dip: `η = 0.25 mm (1 − cos(2π(x − 20)/0.6))` for 20 ≤ x ≤ 20.6 m.
fn r1_dip(x: f64) -> f64 {
    if (20.0..=20.6).contains(&x) {
        0.25e-3 * (1.0 - (2.0 * PI * (x - 20.0) / 0.6).cos())
    } else {
        0.0
    }
}

/// The dip as a file of points 1 mm apart, as MODEL.md R1 gives it.
fn r1_file() -> String {
    let mut text = String::from("x,eta\n");
    for i in 0..=600 {
        let x = 20.0 + i as f64 * 1e-3;
        writeln!(text, "{x:.3},{:e}", r1_dip(x)).unwrap();
    }
    text
}

#[test]
fn profile_measured_r1_dip_reproduces_the_formula() {
    let mut profile = parse(&r1_file()).unwrap();
    assert_eq!(profile.len(), 601);
    assert_eq!(profile.range(), (20.0, 20.6));
    // Linear interpolation: |error| ≤ h²/8 · max|η''| with max|η''| = 0.25 mm (2π/0.6)².
    let curvature = 0.25e-3 * (2.0 * PI / 0.6).powi(2);
    let value_bound = 1e-6 / 8.0 * curvature + 1e-15;
    let slope_bound = 1e-3 / 2.0 * curvature + 1e-12;
    profile.prepare(19.0, 21.0);
    let mut worst: f64 = 0.0;
    for k in 0..=20_000 {
        let x = 19.9 + k as f64 * 0.8 / 20_000.0 + 1.3e-5;
        let (eta, slope) = profile.eta_and_slope(x);
        let error = (eta - r1_dip(x)).abs();
        worst = worst.max(error);
        assert!(error <= value_bound, "x = {x}: η {eta} vs {}", r1_dip(x));
        if (20.0..20.6).contains(&x) {
            let exact = 0.25e-3 * 2.0 * PI / 0.6 * (2.0 * PI * (x - 20.0) / 0.6).sin();
            assert!(
                (slope - exact).abs() <= slope_bound,
                "x = {x}: slope {slope}"
            );
        } else {
            assert_eq!((eta, slope), (0.0, 0.0), "outside the range, x = {x}");
        }
    }
    // The bound is met with little to spare: the test sees the interpolation error.
    assert!(
        worst > 0.3 * value_bound,
        "worst {worst} vs bound {value_bound}"
    );
    assert_eq!(profile.eta(20.3), 0.5e-3);
}

/// The segment search from the prepared bracket and over the whole file finds the same
/// segment, so η is the same bits whatever was prepared, at the points and between them.
#[test]
fn profile_measured_value_does_not_depend_on_the_prepared_interval() {
    // Unevenly spaced points, so the interpolated guess is often wrong.
    let mut text = String::from("x,eta\n");
    let mut x = -3.0;
    for i in 0..2000 {
        writeln!(text, "{x},{}", 1e-4 * (0.37 * i as f64).sin()).unwrap();
        x += 0.01 + 0.02 * ((i * 7919) % 13) as f64 / 13.0;
    }
    let fresh = parse(&text).unwrap();
    let points = fresh.points.x.clone();
    let mut prepared = fresh.clone();
    let mut probes: Vec<f64> = points.clone();
    probes.extend(points.windows(2).map(|w| 0.3 * w[0] + 0.7 * w[1]));
    probes.extend([-5.0, points[0], points[points.len() - 1], 1e9]);
    for window in [
        (-3.0, -2.0),
        (0.0, 1.25),
        (10.0, 11.3),
        (-10.0, 100.0),
        (5.0, 5.0),
    ] {
        prepared.prepare(window.0, window.1);
        for &x in &probes {
            let a = prepared.eta_and_slope(x);
            let b = fresh.eta_and_slope(x);
            assert_eq!(a.0.to_bits(), b.0.to_bits(), "x = {x}, window {window:?}");
            assert_eq!(a.1.to_bits(), b.1.to_bits(), "x = {x}, window {window:?}");
        }
    }
    // At a point, η is that point's value.
    for (i, &x) in points.iter().enumerate().step_by(97) {
        assert!((fresh.eta(x) - fresh.points.eta[i]).abs() < 1e-18);
    }
    assert!(fresh.eta(f64::NAN).is_nan());
}

#[test]
fn profile_measured_header_columns_in_any_order_and_extra_columns() {
    let a = parse("\u{feff}eta , X,comment\r\n0.001,1.0,start\r\n\r\n0.003,2.0,end\r\n").unwrap();
    assert_eq!(a.range(), (1.0, 2.0));
    assert!((a.eta(1.5) - 0.002).abs() < 1e-15);
    assert_eq!(a.end_values(), (0.001, 0.003));
    assert_eq!(a.source(), source().as_path());
}

/// One bad file of each kind: its own problem, at its own line.
#[test]
fn profile_measured_bad_files_name_the_line_and_the_reason() {
    let cases: [(&str, Option<usize>, FileProblem); 13] = [
        ("", None, FileProblem::NoHeader),
        ("\n  \n", None, FileProblem::NoHeader),
        (
            "0,0\n1,0\n",
            Some(1),
            FileProblem::BadHeader {
                found: "0,0".into(),
            },
        ),
        (
            "\nx,x\n",
            Some(2),
            FileProblem::BadHeader {
                found: "x,x".into(),
            },
        ),
        (
            "x;eta\n0;0\n",
            Some(1),
            FileProblem::BadHeader {
                found: "x;eta".into(),
            },
        ),
        (
            "x,eta\n0,0\n1,0,5\n",
            Some(3),
            FileProblem::FieldCount {
                expected: 2,
                found: 3,
            },
        ),
        (
            "x,eta\n0,0\n\n1\n",
            Some(4),
            FileProblem::FieldCount {
                expected: 2,
                found: 1,
            },
        ),
        (
            "x,eta\n0,0\n1,0.2mm\n",
            Some(3),
            FileProblem::BadNumber {
                column: "eta",
                text: "0.2mm".into(),
            },
        ),
        (
            "x,eta\n0,0\n,0\n",
            Some(3),
            FileProblem::BadNumber {
                column: "x",
                text: "".into(),
            },
        ),
        (
            "x,eta\n0,NaN\n",
            Some(2),
            FileProblem::NotFinite {
                column: "eta",
                text: "NaN".into(),
            },
        ),
        (
            "x,eta\n0,0\n1e400,0\n",
            Some(3),
            FileProblem::NotFinite {
                column: "x",
                text: "1e400".into(),
            },
        ),
        (
            "x,eta\n0,0\n1,0\n1,0\n",
            Some(4),
            FileProblem::NotIncreasing {
                previous: 1.0,
                x: 1.0,
            },
        ),
        ("x,eta\n0,0\n", None, FileProblem::TooFewPoints { found: 1 }),
    ];
    for (text, line, problem) in cases {
        let error = parse(text).expect_err(text);
        assert_eq!(error.line, line, "{text:?}: {error}");
        assert_eq!(error.problem, problem, "{text:?}: {error}");
        let message = error.to_string();
        assert!(message.contains("/profiles/test.csv"), "{message}");
        if let Some(line) = line {
            assert!(message.contains(&format!("line {line}:")), "{message}");
        }
    }
    let decreasing = parse("x,eta\n0,0\n2,0\n1.5,0\n").unwrap_err();
    assert_eq!(
        (decreasing.line, decreasing.problem),
        (
            Some(4),
            FileProblem::NotIncreasing {
                previous: 2.0,
                x: 1.5
            }
        )
    );
    let infinite = parse("x,eta\n0,-inf\n1,0\n").unwrap_err();
    assert!(matches!(
        infinite.problem,
        FileProblem::NotFinite { column: "eta", .. }
    ));
}

#[test]
fn profile_measured_missing_and_binary_files() {
    let missing = Path::new("/nonexistent/railvti/profile.csv");
    let error = MeasuredProfile::load(missing).unwrap_err();
    assert_eq!(error.line, None);
    assert!(matches!(error.problem, FileProblem::Unreadable(_)));
    assert!(error
        .to_string()
        .contains("/nonexistent/railvti/profile.csv"));

    let directory = std::env::temp_dir().join(format!("railvti-profile-{}", std::process::id()));
    std::fs::create_dir_all(&directory).unwrap();
    let binary = directory.join("binary.csv");
    std::fs::write(&binary, b"x,eta\n0,0\n1,\xff\n").unwrap();
    let error = MeasuredProfile::load(&binary).unwrap_err();
    assert_eq!((error.line, error.problem), (Some(3), FileProblem::NotText));
    let good = directory.join("good.csv");
    std::fs::write(&good, r1_file()).unwrap();
    let loaded = MeasuredProfile::load(&good).unwrap();
    assert_eq!(loaded.len(), 601);
    assert_eq!(loaded.source(), good.as_path());
    std::fs::remove_dir_all(&directory).unwrap();
}

#[test]
fn profile_measured_lines_are_split_as_str_lines() {
    for text in [
        "",
        "\n",
        "a",
        "a\n",
        "a\r\nb\r\n",
        "a\n\n b\nc",
        "x,eta\r\n0,0\n\r\n1,1",
        "é,ü\nß",
    ] {
        let ours: Vec<(usize, &str)> = numbered_lines(text).collect();
        let std: Vec<(usize, &str)> = text.lines().enumerate().map(|(i, l)| (i + 1, l)).collect();
        assert_eq!(ours, std, "{text:?}");
    }
    let columns = Columns::of_header("a, X ,eta").unwrap();
    assert_eq!(columns.fields("1,2,3"), Ok(("2", "3")));
    assert_eq!(columns.fields("1,2"), Err(2));
    assert_eq!(columns.fields(",,"), Ok(("", "")));
    assert_eq!(columns.fields("1,2,3,4"), Err(4));
}
