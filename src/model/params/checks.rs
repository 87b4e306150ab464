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

/// `acceleration`: finite and within what adhesion could ever give, either sign.
pub fn validate_acceleration(value: f64) -> Result<(), ParameterError> {
    finite("acceleration", value)?;
    at_most(
        "acceleration",
        value.abs(),
        super::limits::ACCELERATION,
        "m/s2",
    )
}

/// Both wheels strictly between the rail supports: the front wheel at `front` and the rear one
/// a wheelbase behind it on a rail of length `rail_length`.
pub fn validate_on_track(
    name: &str,
    front: f64,
    wheelbase: f64,
    rail_length: f64,
) -> Result<(), ParameterError> {
    let rear = front - wheelbase;
    if rear <= 0.0 || front >= rail_length {
        return Err(reject(
            name,
            format!(
                "the vehicle is not fully on the track: wheels at x = {rear} m and {front} m, \
                 the rail runs from 0 to {rail_length} m"
            ),
        ));
    }
    Ok(())
}
