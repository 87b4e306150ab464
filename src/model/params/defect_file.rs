//! A file of support defects (`track.defect.file`): a CSV with a header and one sleeper per
//! line, for any number of them (a transition zone, a random stiffness field along a
//! kilometre).
//!
//! The header names the columns, comma-separated, each once, in any order (case, `_` and
//! spaces ignored): `sleeper` (required, a whole number: the sleeper of the line), `gap` (m,
//! default 0), `padStiffnessFactor`, `padDampingFactor`, `ballastStiffnessFactor`,
//! `ballastDampingFactor` (default 1). Blank lines and lines starting with `#` are skipped; a
//! UTF-8 byte-order mark is allowed. A missing file, another column, a field that is not a
//! number, NaN or inf, a negative value, a sleeper listed twice: an error naming the file, the
//! line and the reason.

use super::checks::ParameterError;
use super::supports::SupportDefect;
use super::track::check_defect;
use super::track::TrackParams;
use std::collections::HashMap;
use std::fmt;
use std::path::{Path, PathBuf};

/// The columns of a defect file, in the order of `SupportDefect`'s fields.
pub const DEFECT_COLUMNS: [&str; 6] = [
    "sleeper",
    "gap",
    "padStiffnessFactor",
    "padDampingFactor",
    "ballastStiffnessFactor",
    "ballastDampingFactor",
];

/// A defect file that cannot be used.
#[derive(Debug, Clone, PartialEq)]
pub struct DefectFileError {
    pub path: PathBuf,
    /// 1-based line of the file; `None` when the file as a whole is at fault.
    pub line: Option<usize>,
    pub problem: DefectFileProblem,
}

/// What is wrong with a defect file.
#[derive(Debug, Clone, PartialEq)]
pub enum DefectFileProblem {
    /// It cannot be read (missing, a directory, no permission): the system's message.
    Unreadable(String),
    /// It is not UTF-8 text.
    NotText,
    /// It holds no header line.
    NoHeader,
    /// A column of the header is not one of `DEFECT_COLUMNS`, or is there twice, or
    /// `sleeper` is missing.
    BadHeader { found: String, reason: String },
    /// A line has another number of fields than the header.
    FieldCount { expected: usize, found: usize },
    /// A field is not a number (or the sleeper not a whole number).
    BadNumber { column: &'static str, text: String },
    /// A field is NaN or infinite.
    NotFinite { column: &'static str, text: String },
    /// A gap or a factor is negative.
    Negative { column: &'static str, value: f64 },
    /// The sleeper was listed before, on line `first`.
    Duplicate { sleeper: i64, first: usize },
    /// The defect is not possible on this track (`check_defect`).
    Invalid {
        column: &'static str,
        message: String,
    },
}

impl fmt::Display for DefectFileProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DefectFileProblem::Unreadable(message) => write!(f, "cannot be read ({message})"),
            DefectFileProblem::NotText => write!(f, "is not UTF-8 text"),
            DefectFileProblem::NoHeader => write!(
                f,
                "is empty; expected a header naming the columns (sleeper, gap and the four \
                 factors)"
            ),
            DefectFileProblem::BadHeader { found, reason } => write!(
                f,
                "the header `{found}` {reason}; the columns are {} (sleeper required, the others \
                 default to gap 0 and factors 1)",
                DEFECT_COLUMNS.join(", ")
            ),
            DefectFileProblem::FieldCount { expected, found } => {
                write!(f, "{found} fields where the header has {expected}")
            }
            DefectFileProblem::BadNumber { column, text } => {
                if *column == "sleeper" {
                    write!(f, "`{text}` in column sleeper is not a whole number")
                } else {
                    write!(f, "`{text}` in column {column} is not a number")
                }
            }
            DefectFileProblem::NotFinite { column, text } => {
                write!(f, "`{text}` in column {column} is not finite")
            }
            DefectFileProblem::Negative { column, value } => {
                write!(f, "{value} in column {column} is negative")
            }
            DefectFileProblem::Duplicate { sleeper, first } => write!(
                f,
                "sleeper {sleeper} is listed twice (first on line {first})"
            ),
            DefectFileProblem::Invalid { column, message } => write!(f, "{column}: {message}"),
        }
    }
}

impl fmt::Display for DefectFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(
                f,
                "track defect file {}, line {line}: {}",
                self.path.display(),
                self.problem
            ),
            None => write!(
                f,
                "track defect file {}: {}",
                self.path.display(),
                self.problem
            ),
        }
    }
}

impl std::error::Error for DefectFileError {}

/// As a parameter error of `track.defect.file` (the message names the file and the line).
impl From<DefectFileError> for ParameterError {
    fn from(error: DefectFileError) -> Self {
        ParameterError {
            parameter: "track.defect.file".into(),
            message: error.to_string(),
        }
    }
}

/// The defects of a file, each with the line it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct DefectFile {
    pub path: PathBuf,
    pub defects: Vec<SupportDefect>,
    /// 1-based line of each defect.
    pub lines: Vec<usize>,
}

impl DefectFile {
    /// Reads and parses the file at `path` (already resolved by the caller).
    pub fn load(path: &Path) -> Result<Self, DefectFileError> {
        let error = |line, problem| DefectFileError {
            path: path.to_path_buf(),
            line,
            problem,
        };
        let bytes = std::fs::read(path)
            .map_err(|e| error(None, DefectFileProblem::Unreadable(e.to_string())))?;
        let text = std::str::from_utf8(&bytes).map_err(|e| {
            let line = bytes[..e.valid_up_to()]
                .iter()
                .filter(|&&b| b == b'\n')
                .count()
                + 1;
            error(Some(line), DefectFileProblem::NotText)
        })?;
        Self::parse(text, path)
    }

    /// Parses the text of a defect file; `source` names it in errors.
    pub fn parse(text: &str, source: &Path) -> Result<Self, DefectFileError> {
        let error = |line: usize, problem| DefectFileError {
            path: source.to_path_buf(),
            line: Some(line),
            problem,
        };
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l))
            .filter(|(_, l)| {
                let l = l.trim();
                !l.is_empty() && !l.starts_with('#')
            });
        let Some((header_line, header)) = lines.next() else {
            return Err(DefectFileError {
                path: source.to_path_buf(),
                line: None,
                problem: DefectFileProblem::NoHeader,
            });
        };
        let columns = header_columns(header).map_err(|reason| {
            error(
                header_line,
                DefectFileProblem::BadHeader {
                    found: header.trim().to_string(),
                    reason,
                },
            )
        })?;
        let mut file = DefectFile {
            path: source.to_path_buf(),
            defects: Vec::new(),
            lines: Vec::new(),
        };
        let mut first_line: HashMap<i64, usize> = HashMap::new();
        for (line, content) in lines {
            let fields: Vec<&str> = content.split(',').map(str::trim).collect();
            if fields.len() != columns.len() {
                return Err(error(
                    line,
                    DefectFileProblem::FieldCount {
                        expected: columns.len(),
                        found: fields.len(),
                    },
                ));
            }
            let defect = parse_row(&columns, &fields).map_err(|p| error(line, p))?;
            if let Some(first) = first_line.insert(defect.sleeper, line) {
                return Err(error(
                    line,
                    DefectFileProblem::Duplicate {
                        sleeper: defect.sleeper,
                        first,
                    },
                ));
            }
            file.defects.push(defect);
            file.lines.push(line);
        }
        Ok(file)
    }

    /// Checks every defect against `track` (`check_defect`), naming the line at fault.
    pub fn check(&self, track: &TrackParams) -> Result<(), DefectFileError> {
        for (defect, &line) in self.defects.iter().zip(&self.lines) {
            check_defect(defect, track).map_err(|p| DefectFileError {
                path: self.path.clone(),
                line: Some(line),
                problem: DefectFileProblem::Invalid {
                    column: p.field,
                    message: p.message,
                },
            })?;
        }
        Ok(())
    }
}

/// `DEFECT_COLUMNS` index of each column of the header.
fn header_columns(header: &str) -> Result<Vec<usize>, String> {
    let key = |name: &str| -> String {
        name.chars()
            .filter(|c| !c.is_whitespace() && *c != '_')
            .flat_map(char::to_lowercase)
            .collect()
    };
    let mut columns = Vec::new();
    for field in header.split(',') {
        let found = key(field);
        let Some(index) = DEFECT_COLUMNS.iter().position(|c| key(c) == found) else {
            return Err(format!("names an unknown column `{}`", field.trim()));
        };
        if columns.contains(&index) {
            return Err(format!("names column {} twice", DEFECT_COLUMNS[index]));
        }
        columns.push(index);
    }
    if !columns.contains(&0) {
        return Err("has no column sleeper".into());
    }
    Ok(columns)
}

/// One line's defect from its fields (`columns` as `header_columns` gave them).
fn parse_row(columns: &[usize], fields: &[&str]) -> Result<SupportDefect, DefectFileProblem> {
    let mut values = [0.0, 0.0, 1.0, 1.0, 1.0, 1.0];
    let mut sleeper = 0i64;
    for (&column, &text) in columns.iter().zip(fields) {
        let name = DEFECT_COLUMNS[column];
        if column == 0 {
            sleeper = text.parse().map_err(|_| DefectFileProblem::BadNumber {
                column: name,
                text: text.to_string(),
            })?;
            continue;
        }
        let value: f64 = text.parse().map_err(|_| DefectFileProblem::BadNumber {
            column: name,
            text: text.to_string(),
        })?;
        if !value.is_finite() {
            return Err(DefectFileProblem::NotFinite {
                column: name,
                text: text.to_string(),
            });
        }
        if value < 0.0 {
            return Err(DefectFileProblem::Negative {
                column: name,
                value,
            });
        }
        values[column] = value;
    }
    Ok(SupportDefect {
        sleeper,
        gap: values[1],
        pad_stiffness_factor: values[2],
        pad_damping_factor: values[3],
        ballast_stiffness_factor: values[4],
        ballast_damping_factor: values[5],
    })
}
