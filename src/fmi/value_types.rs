//! The four variable types of FMI 2.0 §2.1.7 as `fmi2Get<T>` / `fmi2Set<T>` pass their
//! values across the C interface: one `VariableType` each, so that getting and setting
//! (`instance::access`) and the exports are written once for all four.

use super::types::{
    fmi2Boolean, fmi2False, fmi2Integer, fmi2Real, fmi2String, fmi2True, fmi2ValueReference,
};
use super::values::{Value, Values};
use super::variables::Variable;

/// One variable type of FMI 2.0 §2.1.7 as `fmi2Get<T>` / `fmi2Set<T>` pass its values.
pub trait VariableType {
    /// The element of the value array (`fmi2Real`, `fmi2Integer`, `fmi2Boolean`, `fmi2String`).
    type C: Copy;
    /// The `<T>` of the function names, as `VariableKind::access_type` says it.
    const NAME: &'static str;
    /// The value stored at `index` as the C interface passes it.
    fn read(values: &Values, index: usize) -> Result<Self::C, String>;
    /// `value` checked for `variable` (finite, within its bounds, an item of its
    /// enumeration) and turned into the value to store.
    fn accept(variable: &Variable, vr: fmi2ValueReference, value: Self::C)
        -> Result<Value, String>;
}

/// `fmi2Real`.
pub enum Real {}

/// `fmi2Integer`, enumerations included (§2.2.3: they are accessed as Integers).
pub enum Integer {}

/// `fmi2Boolean`, a C `int`: any non-zero value is true (§2.1.2).
pub enum Boolean {}

/// `fmi2String`. These FMUs have no String variable, so every value reference is refused by
/// its type check before a value is read or stored.
pub enum Text {}

impl VariableType for Real {
    type C = fmi2Real;
    const NAME: &'static str = "Real";

    fn read(values: &Values, index: usize) -> Result<fmi2Real, String> {
        values.real_at(index)
    }

    fn accept(
        variable: &Variable,
        vr: fmi2ValueReference,
        value: fmi2Real,
    ) -> Result<Value, String> {
        variable.check_real(vr, value)?;
        Ok(Value::Real(value))
    }
}

impl VariableType for Integer {
    type C = fmi2Integer;
    const NAME: &'static str = "Integer";

    fn read(values: &Values, index: usize) -> Result<fmi2Integer, String> {
        values.integer_at(index)
    }

    fn accept(
        variable: &Variable,
        vr: fmi2ValueReference,
        value: fmi2Integer,
    ) -> Result<Value, String> {
        variable.check_integer(vr, value)?;
        Ok(Value::Integer(value))
    }
}

impl VariableType for Boolean {
    type C = fmi2Boolean;
    const NAME: &'static str = "Boolean";

    fn read(values: &Values, index: usize) -> Result<fmi2Boolean, String> {
        Ok(if values.boolean_at(index)? {
            fmi2True
        } else {
            fmi2False
        })
    }

    fn accept(_: &Variable, _: fmi2ValueReference, value: fmi2Boolean) -> Result<Value, String> {
        Ok(Value::Boolean(value != fmi2False))
    }
}

impl VariableType for Text {
    type C = fmi2String;
    const NAME: &'static str = "String";

    fn read(_: &Values, index: usize) -> Result<fmi2String, String> {
        Err(format!("variable {index} is not a String"))
    }

    fn accept(variable: &Variable, vr: fmi2ValueReference, _: fmi2String) -> Result<Value, String> {
        Err(format!(
            "{} (value reference {vr}) is not a String",
            variable.name
        ))
    }
}
