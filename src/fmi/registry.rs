//! The FMUs a binary serves, handed to this layer from outside (`export_fmus!` in the crate
//! root, see `exports`), so that the layer never names them: `fmi2Instantiate` picks the adapter whose GUID
//! the host passes. Each GUID is computed once, on the first instantiation.

use std::sync::OnceLock;

use super::adapter::FmuAdapter;

/// The adapters of a binary, with their GUIDs computed once.
pub struct Registry {
    adapters: fn() -> &'static [&'static dyn FmuAdapter],
    guids: OnceLock<Vec<String>>,
}

impl Registry {
    pub const fn new(adapters: fn() -> &'static [&'static dyn FmuAdapter]) -> Registry {
        Registry {
            adapters,
            guids: OnceLock::new(),
        }
    }

    /// The adapter whose model has `guid`, with its GUID.
    pub fn find(&self, guid: &str) -> Option<(&'static dyn FmuAdapter, &str)> {
        let adapters = (self.adapters)();
        let guids = self.guids.get_or_init(|| {
            adapters
                .iter()
                .map(|adapter| adapter.description().guid())
                .collect()
        });
        adapters
            .iter()
            .zip(guids)
            .find(|(_, known)| known.as_str() == guid)
            .map(|(adapter, known)| (*adapter, known.as_str()))
    }
}
