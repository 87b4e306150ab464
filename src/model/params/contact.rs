//! The wheel–rail contact's parameter (MODEL.md "Wheel–rail contact").

use super::checks::{positive_at_most, ParameterError};
use super::limits;
use serde::{Deserialize, Serialize};

/// Wheel–rail contact (MODEL.md "Wheel–rail contact").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct ContactParams {
    /// `C_H` (N/m^1.5).
    pub hertz_coefficient: f64,
}

impl Default for ContactParams {
    fn default() -> Self {
        ContactParams {
            hertz_coefficient: 87e9,
        }
    }
}

/// `contact.hertzCoefficient`: positive and plausible.
pub fn validate_hertz_coefficient(value: f64) -> Result<(), ParameterError> {
    positive_at_most(
        "contact.hertzCoefficient",
        value,
        limits::HERTZ_COEFFICIENT,
        "N/m1.5",
    )
}
