//! Errors of a rail-top profile: a measured file that cannot be used (naming the file, the line
//! and the reason) or a parameter out of its range.

use std::fmt;
use std::path::PathBuf;

#[derive(Debug, Clone, PartialEq)]
pub enum ProfileError {
    /// A measured profile's file.
    File(ProfileFileError),
    /// A parameter of the profile (spectrum, band, scale).
    Parameter {
        name: &'static str,
        value: String,
        requirement: &'static str,
    },
}

impl ProfileError {
    pub(crate) fn parameter(
        name: &'static str,
        value: impl fmt::Display,
        requirement: &'static str,
    ) -> Self {
        ProfileError::Parameter {
            name,
            value: value.to_string(),
            requirement,
        }
    }
}

impl fmt::Display for ProfileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProfileError::File(e) => write!(f, "{e}"),
            ProfileError::Parameter {
                name,
                value,
                requirement,
            } => write!(f, "rail profile: {name} = {value}: {requirement}"),
        }
    }
}

impl std::error::Error for ProfileError {}

impl From<ProfileFileError> for ProfileError {
    fn from(e: ProfileFileError) -> Self {
        ProfileError::File(e)
    }
}

/// A measured profile's file that cannot be used.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileFileError {
    pub path: PathBuf,
    /// 1-based line of the file; `None` when the file as a whole is at fault.
    pub line: Option<usize>,
    pub problem: FileProblem,
}

/// What is wrong with a measured profile's file.
#[derive(Debug, Clone, PartialEq)]
pub enum FileProblem {
    /// It cannot be read (missing, a directory, no permission): the system's message.
    Unreadable(String),
    /// It is not UTF-8 text.
    NotText,
    /// It holds no header line.
    NoHeader,
    /// The header does not name the columns `x` and `eta` once each.
    BadHeader { found: String },
    /// A line has another number of fields than the header.
    FieldCount { expected: usize, found: usize },
    /// A field is not a number.
    BadNumber { column: &'static str, text: String },
    /// A field is NaN or infinite.
    NotFinite { column: &'static str, text: String },
    /// `x` does not grow strictly from one point to the next.
    NotIncreasing { previous: f64, x: f64 },
    /// Fewer than two points: no segment to interpolate on.
    TooFewPoints { found: usize },
}

impl fmt::Display for FileProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FileProblem::Unreadable(message) => write!(f, "cannot be read ({message})"),
            FileProblem::NotText => write!(f, "is not UTF-8 text"),
            FileProblem::NoHeader => {
                write!(
                    f,
                    "is empty; expected the header `x,eta` and at least two points"
                )
            }
            FileProblem::BadHeader { found } => write!(
                f,
                "the header must name the comma-separated columns `x` (m) and `eta` (m) once \
                 each, found `{found}`"
            ),
            FileProblem::FieldCount { expected, found } => {
                write!(f, "{found} fields where the header has {expected}")
            }
            FileProblem::BadNumber { column, text } => {
                write!(f, "`{text}` in column {column} is not a number")
            }
            FileProblem::NotFinite { column, text } => {
                write!(f, "`{text}` in column {column} is not finite")
            }
            FileProblem::NotIncreasing { previous, x } => write!(
                f,
                "x = {x} m does not exceed the previous point's x = {previous} m (x must grow \
                 strictly)"
            ),
            FileProblem::TooFewPoints { found } => {
                write!(f, "holds {found} point(s); a profile needs at least two")
            }
        }
    }
}

impl fmt::Display for ProfileFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(
                f,
                "rail profile file {}, line {line}: {}",
                self.path.display(),
                self.problem
            ),
            None => write!(
                f,
                "rail profile file {}: {}",
                self.path.display(),
                self.problem
            ),
        }
    }
}

impl std::error::Error for ProfileFileError {}
