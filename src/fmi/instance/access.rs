//! Getting and setting variable values (FMI 2.0 §2.1.7): one body for the four types, which
//! differ only in how a value crosses the C interface (`VariableType`).

use super::Instance;
use crate::fmi::types::{fmi2Status, fmi2ValueReference};
use crate::fmi::value_types::VariableType;
use crate::fmi::variables::Causality;

impl Instance {
    /// `fmi2Get<T>`: `out` is written only when every value reference is one of a `T`.
    /// Before `fmi2ExitInitializationMode` outputs read as their start value (0 where none is
    /// declared).
    pub fn get<T: VariableType>(
        &self,
        vrs: &[fmi2ValueReference],
        out: &mut [T::C],
    ) -> Result<fmi2Status, String> {
        let mut read = Vec::with_capacity(vrs.len());
        for vr in vrs {
            let (index, _) = self.typed_variable(*vr, T::NAME)?;
            read.push(T::read(&self.values, index)?);
        }
        for (slot, value) in out.iter_mut().zip(read) {
            *slot = value;
        }
        Ok(fmi2Status::Ok)
    }

    /// `fmi2Set<T>`: every value is checked (its type, whether it may be set in this state
    /// (§4.2.4), its value) before any is stored, so a refused call changes nothing.
    pub fn set<T: VariableType>(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &[T::C],
    ) -> Result<fmi2Status, String> {
        let mut checked = Vec::with_capacity(vrs.len());
        for (vr, value) in vrs.iter().zip(values) {
            let (index, variable) = self.typed_variable(*vr, T::NAME)?;
            self.check_settable(*vr, variable)?;
            checked.push((index, T::accept(variable, *vr, *value)?));
        }
        let mut input_changed = false;
        for (index, value) in checked {
            self.values.set_at(index, value)?;
            input_changed |= self
                .description()
                .variables
                .get(index)
                .is_some_and(|variable| variable.causality == Causality::Input);
        }
        // Outputs with direct feedthrough react to new inputs at once (FMI 2.0 §4.2.2): read
        // after this call, they must already reflect them.
        if input_changed {
            if let Some(simulation) = &self.simulation {
                simulation.write_outputs(&mut self.values);
            }
        }
        Ok(fmi2Status::Ok)
    }
}
