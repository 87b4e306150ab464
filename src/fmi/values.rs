//! The per-instance store of every variable's value, and the view of it a step receives.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::description::FmuDescription;
use super::variables::VariableKind;

/// The value of one variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// Every variable's current value, indexed like the variable table (= value reference).
/// Parameters are read by name when the model is built; inputs and outputs by the index (value
/// reference) the adapter's table build returned.
#[derive(Clone, Debug)]
pub struct Values {
    slots: Vec<Value>,
    names: Arc<HashMap<String, usize>>,
    resource_dir: Option<PathBuf>,
}

impl Values {
    /// The start values of the table (0 where no start is declared, as for outputs with
    /// initial = calculated).
    pub fn new(description: &FmuDescription) -> Values {
        let slots = description
            .variables
            .iter()
            .map(|variable| match variable.kind {
                VariableKind::Real { start, .. } => Value::Real(start.unwrap_or(0.0)),
                VariableKind::Integer { start, .. } => Value::Integer(start.unwrap_or(0)),
                VariableKind::Enumeration {
                    start,
                    declared_type,
                } => Value::Integer(
                    start
                        .or_else(|| declared_type.items.first().map(|item| item.value))
                        .unwrap_or(0),
                ),
                VariableKind::Boolean { start } => Value::Boolean(start.unwrap_or(false)),
            })
            .collect();
        let names = description
            .variables
            .iter()
            .enumerate()
            .map(|(index, variable)| (variable.name.clone(), index))
            .collect();
        Values {
            slots,
            names: Arc::new(names),
            resource_dir: None,
        }
    }

    pub fn len(&self) -> usize {
        self.slots.len()
    }

    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }

    /// The FMU's unpacked `resources` directory, when the host passed a usable location.
    pub fn resource_dir(&self) -> Option<&Path> {
        self.resource_dir.as_deref()
    }

    pub(crate) fn set_resource_dir(&mut self, dir: Option<PathBuf>) {
        self.resource_dir = dir;
    }

    pub fn index_of(&self, name: &str) -> Result<usize, String> {
        self.names
            .get(name)
            .copied()
            .ok_or_else(|| format!("no variable named \"{name}\""))
    }

    pub fn get(&self, index: usize) -> Option<Value> {
        self.slots.get(index).copied()
    }

    pub fn real_at(&self, index: usize) -> Result<f64, String> {
        match self.slots.get(index) {
            Some(Value::Real(value)) => Ok(*value),
            Some(_) => Err(format!("variable {index} is not a Real")),
            None => Err(format!("no variable with index {index}")),
        }
    }

    pub fn integer_at(&self, index: usize) -> Result<i32, String> {
        match self.slots.get(index) {
            Some(Value::Integer(value)) => Ok(*value),
            Some(_) => Err(format!("variable {index} is not an Integer")),
            None => Err(format!("no variable with index {index}")),
        }
    }

    pub fn boolean_at(&self, index: usize) -> Result<bool, String> {
        match self.slots.get(index) {
            Some(Value::Boolean(value)) => Ok(*value),
            Some(_) => Err(format!("variable {index} is not a Boolean")),
            None => Err(format!("no variable with index {index}")),
        }
    }

    pub fn boolean(&self, name: &str) -> Result<bool, String> {
        self.boolean_at(self.index_of(name)?)
            .map_err(|_| format!("variable \"{name}\" is not a Boolean"))
    }

    pub fn set_boolean_at(&mut self, index: usize, value: bool) -> Result<(), String> {
        match self.slots.get_mut(index) {
            Some(Value::Boolean(slot)) => {
                *slot = value;
                Ok(())
            }
            Some(_) => Err(format!("variable {index} is not a Boolean")),
            None => Err(format!("no variable with index {index}")),
        }
    }

    pub fn real(&self, name: &str) -> Result<f64, String> {
        self.real_at(self.index_of(name)?)
            .map_err(|_| format!("variable \"{name}\" is not a Real"))
    }

    pub fn integer(&self, name: &str) -> Result<i32, String> {
        self.integer_at(self.index_of(name)?)
            .map_err(|_| format!("variable \"{name}\" is not an Integer"))
    }

    pub fn set_real_at(&mut self, index: usize, value: f64) -> Result<(), String> {
        match self.slots.get_mut(index) {
            Some(Value::Real(slot)) => {
                *slot = value;
                Ok(())
            }
            Some(_) => Err(format!("variable {index} is not a Real")),
            None => Err(format!("no variable with index {index}")),
        }
    }

    pub fn set_integer_at(&mut self, index: usize, value: i32) -> Result<(), String> {
        match self.slots.get_mut(index) {
            Some(Value::Integer(slot)) => {
                *slot = value;
                Ok(())
            }
            Some(_) => Err(format!("variable {index} is not an Integer")),
            None => Err(format!("no variable with index {index}")),
        }
    }

    /// Stores `value` at `index`, which must hold a value of the same type.
    pub fn set_at(&mut self, index: usize, value: Value) -> Result<(), String> {
        match value {
            Value::Real(value) => self.set_real_at(index, value),
            Value::Integer(value) => self.set_integer_at(index, value),
            Value::Boolean(value) => self.set_boolean_at(index, value),
        }
    }

    pub fn set_real(&mut self, name: &str, value: f64) -> Result<(), String> {
        let index = self.index_of(name)?;
        self.set_real_at(index, value)
            .map_err(|_| format!("variable \"{name}\" is not a Real"))
    }

    pub fn set_integer(&mut self, name: &str, value: i32) -> Result<(), String> {
        let index = self.index_of(name)?;
        self.set_integer_at(index, value)
            .map_err(|_| format!("variable \"{name}\" is not an Integer"))
    }
}

/// What `Simulation::do_step` sees: the current values (inputs, and tunable parameters the
/// host may have changed since the last step) and the input derivatives set by
/// `fmi2SetRealInputDerivatives` for this step (0 where none was set).
pub struct Inputs<'a> {
    values: &'a Values,
    derivatives: &'a [[f64; 2]],
}

impl<'a> Inputs<'a> {
    pub fn new(values: &'a Values, derivatives: &'a [[f64; 2]]) -> Inputs<'a> {
        Inputs {
            values,
            derivatives,
        }
    }

    pub fn real_at(&self, index: usize) -> Result<f64, String> {
        self.values.real_at(index)
    }

    /// d^order u / dt^order at the start of the step (order 1 or 2; 0 if not set).
    pub fn derivative_at(&self, index: usize, order: usize) -> f64 {
        order
            .checked_sub(1)
            .and_then(|slot| self.derivatives.get(index).and_then(|d| d.get(slot)))
            .copied()
            .unwrap_or(0.0)
    }
}
