//! A measured rail-top profile (MODEL.md "Real track"): points `(x, η)` read from a CSV file,
//! piecewise linear between them and zero outside their range.
//!
//! The file: a header naming the columns `x` (m) and `eta` (m, positive down) once each (any
//! order, case ignored, other columns allowed and ignored), then one comma-separated point per
//! line, `x` strictly increasing. Blank lines are skipped; a UTF-8 byte-order mark is allowed.
//! Anything else is an error naming the file, the line and the reason.

use super::error::{FileProblem, ProfileFileError};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Where the search for a point's segment starts from an interpolated guess, it walks at most
/// this many points before it bisects (a measured file is nearly evenly spaced, so the guess
/// is almost always right).
const GUESS_WALK: usize = 4;

/// The points, shared between clones (a saved model state does not copy a long file).
#[derive(Debug, PartialEq)]
struct Points {
    x: Vec<f64>,
    eta: Vec<f64>,
}

/// A measured profile, ready for evaluation at any `x`.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredProfile {
    points: Arc<Points>,
    source: PathBuf,
    /// The points `low ..= high` bracket the interval last given to `prepare`: the search for
    /// a segment inside it starts there. Only speeds the search; never changes a result.
    hint: Bracket,
    /// The bracket of all points.
    whole: Bracket,
}

/// Points `low ..= high` and `(high − low)/(x_high − x_low)`, which turns a position into a
/// guess of its point.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Bracket {
    low: usize,
    high: usize,
    points_per_metre: f64,
}

impl Bracket {
    fn new(xs: &[f64], low: usize, high: usize) -> Bracket {
        Bracket {
            low,
            high,
            points_per_metre: (high - low) as f64 / (xs[high] - xs[low]),
        }
    }
}

impl MeasuredProfile {
    /// Reads and checks the file at `path` (already resolved by the caller).
    pub fn load(path: &Path) -> Result<Self, ProfileFileError> {
        let error = |line, problem| ProfileFileError {
            path: path.to_path_buf(),
            line,
            problem,
        };
        let bytes =
            std::fs::read(path).map_err(|e| error(None, FileProblem::Unreadable(e.to_string())))?;
        let text = std::str::from_utf8(&bytes).map_err(|e| {
            let line = bytes[..e.valid_up_to()]
                .iter()
                .filter(|&&b| b == b'\n')
                .count()
                + 1;
            error(Some(line), FileProblem::NotText)
        })?;
        Self::parse(text, path)
    }

    /// Parses the text of a profile file; `source` names it in errors.
    pub fn parse(text: &str, source: &Path) -> Result<Self, ProfileFileError> {
        let error = |line: usize, problem| ProfileFileError {
            path: source.to_path_buf(),
            line: Some(line),
            problem,
        };
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut lines = numbered_lines(text).filter(|(_, line)| !line.trim_ascii().is_empty());
        let Some((header_line, header)) = lines.next() else {
            return Err(ProfileFileError {
                path: source.to_path_buf(),
                line: None,
                problem: FileProblem::NoHeader,
            });
        };
        let columns = Columns::of_header(header).ok_or_else(|| {
            error(
                header_line,
                FileProblem::BadHeader {
                    found: header.trim().to_string(),
                },
            )
        })?;
        // A first guess of the size saves the vectors' regrowth on long files.
        let estimate = text.len() / 16;
        let mut x = Vec::with_capacity(estimate);
        let mut eta = Vec::with_capacity(estimate);
        for (line, content) in lines {
            let (x_text, eta_text) = columns.fields(content).map_err(|found| {
                error(
                    line,
                    FileProblem::FieldCount {
                        expected: columns.count,
                        found,
                    },
                )
            })?;
            let x_value = number(x_text, "x").map_err(|p| error(line, p))?;
            let eta_value = number(eta_text, "eta").map_err(|p| error(line, p))?;
            if let Some(&previous) = x.last() {
                if x_value <= previous {
                    return Err(error(
                        line,
                        FileProblem::NotIncreasing {
                            previous,
                            x: x_value,
                        },
                    ));
                }
            }
            x.push(x_value);
            eta.push(eta_value);
        }
        if x.len() < 2 {
            return Err(ProfileFileError {
                path: source.to_path_buf(),
                line: None,
                problem: FileProblem::TooFewPoints { found: x.len() },
            });
        }
        x.shrink_to_fit();
        eta.shrink_to_fit();
        let whole = Bracket::new(&x, 0, x.len() - 1);
        Ok(MeasuredProfile {
            points: Arc::new(Points { x, eta }),
            source: source.to_path_buf(),
            hint: whole,
            whole,
        })
    }

    /// The file the points came from.
    pub fn source(&self) -> &Path {
        &self.source
    }

    pub fn len(&self) -> usize {
        self.points.x.len()
    }

    /// Never true: a profile holds at least two points.
    pub fn is_empty(&self) -> bool {
        self.points.x.is_empty()
    }

    /// `(x_first, x_last)`: η is zero outside.
    pub fn range(&self) -> (f64, f64) {
        (self.points.x[0], self.points.x[self.len() - 1])
    }

    /// `(η_first, η_last)`: where they are not zero, η steps at the ends of the range.
    pub fn end_values(&self) -> (f64, f64) {
        (self.points.eta[0], self.points.eta[self.len() - 1])
    }

    /// Remembers where `[x_min, x_max]` lies among the points, so that `eta` and
    /// `eta_and_slope` inside it search a few points instead of the whole file.
    pub fn prepare(&mut self, x_min: f64, x_max: f64) {
        if x_min.is_nan() || x_max.is_nan() || x_min > x_max {
            return;
        }
        let xs = &self.points.x;
        let last = xs.len() - 1;
        // From the last bracket: the wheels have moved a few points since.
        let below = partition_from(xs, self.hint.low + 1, |v| v <= x_min).saturating_sub(1);
        let above = partition_from(xs, self.hint.high, |v| v < x_max).min(last);
        let low = below.min(last - 1);
        self.hint = Bracket::new(xs, low, above.max(low + 1));
    }

    /// `η(x)` (m).
    #[inline]
    pub fn eta(&self, x: f64) -> f64 {
        self.eta_and_slope(x).0
    }

    /// `η(x)` (m) and `dη/dx`: linear on each segment `x_i ≤ x < x_{i+1}` (the last segment
    /// includes its end), zero outside the points' range, NaN for a NaN `x`.
    #[inline]
    pub fn eta_and_slope(&self, x: f64) -> (f64, f64) {
        let xs = &self.points.x;
        let etas = &self.points.eta;
        let last = xs.len() - 1;
        if !(x >= xs[0] && x <= xs[last]) {
            return if x.is_nan() { (x, x) } else { (0.0, 0.0) };
        }
        let i = self.segment(x);
        let slope = (etas[i + 1] - etas[i]) / (xs[i + 1] - xs[i]);
        (etas[i] + slope * (x - xs[i]), slope)
    }

    /// The segment `i` with `x_i ≤ x < x_{i+1}` (`i = n − 2` at `x = x_last`), for `x` in the
    /// points' range. Unique, so each way of finding it gives the same `η`.
    #[inline]
    fn segment(&self, x: f64) -> usize {
        let xs = &self.points.x;
        let last = xs.len() - 1;
        let hint = self.hint;
        // Inside the bracket unless at its upper point, whose segment lies beyond it (but for
        // the last point, which closes the last segment).
        let bracket = if xs[hint.low] <= x && (x < xs[hint.high] || hint.high == last) {
            hint
        } else {
            self.whole
        };
        let (low, high) = (bracket.low, bracket.high);
        // Interpolated guess, then a short walk; invariants: low ≤ guess < high.
        let offset = ((x - xs[low]) * bracket.points_per_metre) as usize;
        let mut guess = low + offset.min(high - low - 1);
        for _ in 0..GUESS_WALK {
            if xs[guess] > x {
                guess -= 1;
            } else if xs[guess + 1] <= x && guess + 1 < high {
                guess += 1;
            } else {
                return guess;
            }
        }
        bisect(xs, low, high, x)
    }
}

/// The segment of `x` in the bracket `low ..= high` by bisection: the number of points ≤ x,
/// less one (out of line: the walk from the guess almost always finds it first).
#[cold]
#[inline(never)]
fn bisect(xs: &[f64], low: usize, high: usize, x: f64) -> usize {
    let count = xs[low..=high].partition_point(|&v| v <= x);
    (low + count).saturating_sub(1).min(high - 1)
}

/// `xs.partition_point(predicate)` for a predicate true on a prefix of `xs`, found by walking
/// from `guess` (a few steps when the guess is close), else by bisection.
fn partition_from(xs: &[f64], guess: usize, predicate: impl Fn(f64) -> bool) -> usize {
    let mut point = guess.min(xs.len());
    for _ in 0..2 * GUESS_WALK {
        if point < xs.len() && predicate(xs[point]) {
            point += 1;
        } else if point > 0 && !predicate(xs[point - 1]) {
            point -= 1;
        } else {
            return point;
        }
    }
    xs.partition_point(|&v| predicate(v))
}

/// Where `x` and `eta` sit in a line.
struct Columns {
    x: usize,
    eta: usize,
    count: usize,
}

impl Columns {
    fn of_header(header: &str) -> Option<Columns> {
        let names: Vec<String> = header
            .split(',')
            .map(|name| name.trim().to_ascii_lowercase())
            .collect();
        let only = |wanted: &str| {
            let mut found = names.iter().enumerate().filter(|(_, n)| *n == wanted);
            match (found.next(), found.next()) {
                (Some((index, _)), None) => Some(index),
                _ => None,
            }
        };
        Some(Columns {
            x: only("x")?,
            eta: only("eta")?,
            count: names.len(),
        })
    }

    /// The `x` and `eta` fields of a line, or the number of fields it has when that is wrong.
    fn fields<'a>(&self, line: &'a str) -> Result<(&'a str, &'a str), usize> {
        let (mut x, mut eta, mut count) = ("", "", 0);
        // By bytes: `str::split` costs more than the numbers' parsing on long files.
        let mut start = 0;
        for (index, end) in line
            .bytes()
            .enumerate()
            .filter(|&(_, b)| b == b',')
            .map(|(at, _)| at)
            .chain(std::iter::once(line.len()))
            .enumerate()
        {
            let field = &line[start..end];
            if index == self.x {
                x = field;
            } else if index == self.eta {
                eta = field;
            }
            count = index + 1;
            start = end + 1;
        }
        if count == self.count {
            Ok((x, eta))
        } else {
            Err(count)
        }
    }
}

/// The lines of `text`, numbered from 1, without their `\n` or `\r\n` (as `str::lines`, by
/// bytes: a long file's lines are found at a few instructions per byte).
fn numbered_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    let bytes = text.as_bytes();
    let mut start = 0;
    std::iter::from_fn(move || {
        if start >= bytes.len() {
            return None;
        }
        let end = bytes[start..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(bytes.len(), |at| start + at);
        // Both ends sit at ASCII bytes (or the text's ends), so both are char boundaries.
        let line = &text[start..end];
        start = end + 1;
        Some(line.strip_suffix('\r').unwrap_or(line))
    })
    .enumerate()
    .map(|(index, line)| (index + 1, line))
}

/// A finite number.
fn number(text: &str, column: &'static str) -> Result<f64, FileProblem> {
    let text = text.trim_ascii();
    let value: f64 = text.parse().map_err(|_| FileProblem::BadNumber {
        column,
        text: text.to_string(),
    })?;
    if value.is_finite() {
        Ok(value)
    } else {
        Err(FileProblem::NotFinite {
            column,
            text: text.to_string(),
        })
    }
}

#[cfg(test)]
#[path = "measured_tests.rs"]
mod tests;
