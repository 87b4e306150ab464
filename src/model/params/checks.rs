//! Validation of a parameter: the error that names it, and the checks of a value's sign and
//! size that every parameter group uses.

use std::fmt;

/// A parameter that cannot be used, with the structured name of the offending parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterError {
    /// Structured name, as in the FMUs and in the JSON form (`vehicle.carBodyMass`).
    pub parameter: String,
    pub message: String,
}

impl fmt::Display for ParameterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.parameter, self.message)
    }
}

impl std::error::Error for ParameterError {}

pub(crate) fn reject(parameter: impl Into<String>, message: impl Into<String>) -> ParameterError {
    ParameterError {
        parameter: parameter.into(),
        message: message.into(),
    }
}

pub(crate) fn finite(name: &str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(reject(
            name,
            format!("must be a finite number, got {value}"),
        ))
    }
}

/// `value > 0` and finite.
pub(crate) fn positive(name: &str, value: f64) -> Result<(), ParameterError> {
    finite(name, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(reject(name, format!("must be positive, got {value}")))
    }
}

/// `value ≤ max` (after the sign check), with the limit and its unit in the message.
pub(crate) fn at_most(name: &str, value: f64, max: f64, unit: &str) -> Result<(), ParameterError> {
    if value <= max {
        Ok(())
    } else {
        Err(reject(
            name,
            format!(
                "{value} {unit} is beyond any railway vehicle or track (at most {max:e} {unit})"
            ),
        ))
    }
}

/// `0 < value ≤ max`.
pub(crate) fn positive_at_most(
    name: &str,
    value: f64,
    max: f64,
    unit: &str,
) -> Result<(), ParameterError> {
    positive(name, value)?;
    at_most(name, value, max, unit)
}

/// `0 ≤ value ≤ max`.
pub(crate) fn non_negative_at_most(
    name: &str,
    value: f64,
    max: f64,
    unit: &str,
) -> Result<(), ParameterError> {
    non_negative(name, value)?;
    at_most(name, value, max, unit)
}

/// `value ≥ 0` and finite.
pub(crate) fn non_negative(name: &str, value: f64) -> Result<(), ParameterError> {
    finite(name, value)?;
    if value >= 0.0 {
        Ok(())
    } else {
        Err(reject(name, format!("must not be negative, got {value}")))
    }
}
