//! The file of support defects (`track.defect.file`): what it accepts, and every way it can be
//! wrong, each naming the file, the line and the reason.

use railvti::model::params::{
    DefectFile, DefectFileProblem, ParameterError, SupportDefect, TrackParams,
};
use std::path::{Path, PathBuf};

/// A file of its own for each test under the system's temporary directory.
fn write(name: &str, contents: &[u8]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("railvti-defect-files-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary directory");
    let path = dir.join(name);
    std::fs::write(&path, contents).expect("written");
    path
}

#[test]
fn a_file_with_comments_defaults_and_any_column_order() {
    let text = "\u{feff}# a transition zone and a hanging sleeper\n\
                Sleeper, ballast_stiffness_factor, gap , padStiffnessFactor\n\
                \n\
                12, 0.5, 0, 1.2\n\
                13, 0.75, 0.0, 1.1\n\
                # the void\n\
                30, 1, 2e-3, 1\n\
                -4, 2, 0, 1\n";
    let path = write("good.csv", text.as_bytes());
    let file = DefectFile::load(&path).expect("a good file");
    assert_eq!(file.path, path);
    assert_eq!(file.lines, vec![4, 5, 7, 8]);
    assert_eq!(
        file.defects[0],
        SupportDefect {
            sleeper: 12,
            gap: 0.0,
            pad_stiffness_factor: 1.2,
            pad_damping_factor: 1.0,
            ballast_stiffness_factor: 0.5,
            ballast_damping_factor: 1.0,
        }
    );
    assert_eq!(file.defects[2], SupportDefect::hanging(30, 2e-3));
    assert_eq!(file.defects[3].sleeper, -4);
    file.check(&TrackParams::default()).expect("on the line");
}

#[test]
fn a_kilometre_of_random_stiffness() {
    let mut text = String::from("sleeper,gap,padStiffnessFactor,padDampingFactor,ballastStiffnessFactor,ballastDampingFactor\n");
    let mut seed = 7u64;
    for sleeper in 1..=1667 {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let factor = 0.5 + (seed >> 11) as f64 / (1u64 << 53) as f64;
        text.push_str(&format!("{sleeper},0,{factor},1,{factor},1\n"));
    }
    let file = DefectFile::parse(&text, Path::new("field.csv")).expect("parsed");
    assert_eq!(file.defects.len(), 1667);
    assert_eq!(file.lines[1666], 1668);
    file.check(&TrackParams::default())
        .expect("valid on the line");
}

/// The error of `text` as a file: its line and problem, and its message names the file.
fn error_of(text: &str) -> (Option<usize>, DefectFileProblem, String) {
    let path = write("bad.csv", text.as_bytes());
    let error = DefectFile::load(&path).expect_err("refused");
    let message = error.to_string();
    assert!(message.contains("bad.csv"), "{message}");
    assert_eq!(error.path, path);
    (error.line, error.problem, message)
}

#[test]
fn every_bad_file_names_the_line_and_the_reason() {
    let header = "sleeper,gap,padStiffnessFactor\n";
    let row = |r: &str| format!("{header}10,0,1\n{r}\n");
    let cases: Vec<(String, Option<usize>, &str)> = vec![
        (String::new(), None, "is empty"),
        ("# only a comment\n\n".into(), None, "is empty"),
        (
            "sleeper,stiffness\n".into(),
            Some(1),
            "unknown column `stiffness`",
        ),
        (
            "sleeper,gap,Gap\n".into(),
            Some(1),
            "names column gap twice",
        ),
        (
            "gap,padStiffnessFactor\n".into(),
            Some(1),
            "has no column sleeper",
        ),
        (row("11,0"), Some(3), "2 fields where the header has 3"),
        (row("11,0,1,1"), Some(3), "4 fields where the header has 3"),
        (
            row("11.5,0,1"),
            Some(3),
            "`11.5` in column sleeper is not a whole number",
        ),
        (
            row("eleven,0,1"),
            Some(3),
            "`eleven` in column sleeper is not a whole number",
        ),
        (
            row("11,2 mm,1"),
            Some(3),
            "`2 mm` in column gap is not a number",
        ),
        (row("11,,1"), Some(3), "`` in column gap is not a number"),
        (
            row("11,0,NaN"),
            Some(3),
            "`NaN` in column padStiffnessFactor is not finite",
        ),
        (
            row("11,inf,1"),
            Some(3),
            "`inf` in column gap is not finite",
        ),
        (row("11,0,-infinity"), Some(3), "not finite"),
        (
            row("11,-1e-3,1"),
            Some(3),
            "-0.001 in column gap is negative",
        ),
        (
            row("11,0,-0.5"),
            Some(3),
            "-0.5 in column padStiffnessFactor is negative",
        ),
        (
            format!("{header}10,0,1\n# a comment\n11,0,1\n10,1e-3,1\n"),
            Some(5),
            "sleeper 10 is listed twice (first on line 2)",
        ),
    ];
    for (text, line, reason) in cases {
        let (found_line, _, message) = error_of(&text);
        assert_eq!(found_line, line, "{text:?}: {message}");
        assert!(message.contains(reason), "{text:?}: {message}");
        if let Some(line) = line {
            assert!(message.contains(&format!("line {line}:")), "{message}");
        }
    }
}

#[test]
fn a_missing_or_binary_file_is_refused() {
    let missing = std::env::temp_dir().join("railvti-no-such-dir/defects.csv");
    let error = DefectFile::load(&missing).expect_err("missing");
    assert!(matches!(error.problem, DefectFileProblem::Unreadable(_)));
    assert_eq!(error.line, None);
    assert!(error.to_string().contains("defects.csv"), "{error}");
    let directory = std::env::temp_dir();
    let error = DefectFile::load(&directory).expect_err("a directory");
    assert!(matches!(error.problem, DefectFileProblem::Unreadable(_)));
    let path = write("binary.csv", b"sleeper,gap\n10,0\n\xff\xfe,1\n");
    let error = DefectFile::load(&path).expect_err("not text");
    assert_eq!(error.problem, DefectFileProblem::NotText);
    assert_eq!(error.line, Some(3));
}

#[test]
fn a_defect_impossible_on_the_track_names_its_line_and_the_parameter() {
    let text = "sleeper,gap,padStiffnessFactor\n10,0,1\n20,0.5,1\n";
    let file = DefectFile::parse(text, Path::new("far.csv")).expect("parsed");
    let error = file
        .check(&TrackParams::default())
        .expect_err("a 0.5 m gap");
    assert_eq!(error.line, Some(3));
    let as_parameter: ParameterError = error.into();
    assert_eq!(as_parameter.parameter, "track.defect.file");
    assert!(
        as_parameter.message.contains("far.csv, line 3: gap"),
        "{as_parameter}"
    );

    let fixed = TrackParams {
        travelling: false,
        ..TrackParams::default()
    };
    let text = "sleeper\n100\n101\n";
    let file = DefectFile::parse(text, Path::new("fixed.csv")).expect("parsed");
    let error = file.check(&fixed).expect_err("beyond the fixed rail");
    assert_eq!(error.line, Some(3));
    assert!(
        error.to_string().contains("sleeper 101 does not exist"),
        "{error}"
    );

    let text = "sleeper,gap,padStiffnessFactor\n30,1e-3,0\n";
    let file = DefectFile::parse(text, Path::new("loose.csv")).expect("parsed");
    let error = file.check(&TrackParams::default()).expect_err("no support");
    assert!(error.to_string().contains("no static support"), "{error}");
}
