//! The FMUs a binary serves, handed to this layer from outside (`export_fmus!` in the crate
//! root, see `exports`), so that the layer never names them: `fmi2Instantiate` picks the
//! adapter whose GUID the host passes.
//!
//! Two kinds of model: those compiled into the binary (a fixed list, each GUID computed once,
//! on the first instantiation), and those a `ResourceFactory` builds at instantiation from a
//! file in the FMU's unpacked `resources` folder (`fmuResourceLocation`, FMI 2.0 §2.1.5), so
//! that one binary serves models it was not compiled with. Such a model is accepted only when
//! the GUID the host read from `modelDescription.xml` is the one computed from the file: an
//! archive whose description and resources do not belong together is refused.

use std::path::Path;
use std::sync::{Arc, OnceLock};

use super::adapter::FmuAdapter;

/// The models a binary builds from an FMU's `resources` folder. `Ok(empty)`: the folder holds
/// no model description this factory reads; `Err`: it holds none or one that cannot be used
/// (missing, unreadable, malformed, refused parameters), the message naming the file and the
/// reason (the registry puts the GUID before it).
pub type ResourceFactory = fn(&Path) -> Result<Vec<Arc<dyn FmuAdapter>>, String>;

/// The adapters of a binary, with their GUIDs computed once, and the factory of the models it
/// builds from resources.
pub struct Registry {
    adapters: fn() -> &'static [&'static dyn FmuAdapter],
    factory: Option<ResourceFactory>,
    guids: OnceLock<Vec<String>>,
}

/// A model `fmi2Instantiate` may instantiate, with its GUID.
pub struct Found {
    pub adapter: Arc<dyn FmuAdapter>,
    pub guid: String,
}

/// A compiled-in adapter behind the `Arc` every instance holds.
struct Compiled(&'static dyn FmuAdapter);

impl FmuAdapter for Compiled {
    fn description(&self) -> &super::description::FmuDescription {
        self.0.description()
    }

    fn initialize(
        &self,
        values: &super::values::Values,
        start_time: f64,
    ) -> Result<Box<dyn super::adapter::Simulation>, String> {
        self.0.initialize(values, start_time)
    }

    fn resources(&self) -> Vec<(String, Vec<u8>)> {
        self.0.resources()
    }
}

impl Registry {
    /// The compiled-in adapters only.
    pub const fn new(adapters: fn() -> &'static [&'static dyn FmuAdapter]) -> Registry {
        Registry {
            adapters,
            factory: None,
            guids: OnceLock::new(),
        }
    }

    /// The compiled-in adapters and the models `factory` builds from resources.
    pub const fn with_factory(
        adapters: fn() -> &'static [&'static dyn FmuAdapter],
        factory: ResourceFactory,
    ) -> Registry {
        Registry {
            adapters,
            factory: Some(factory),
            guids: OnceLock::new(),
        }
    }

    /// The compiled-in adapter whose model has `guid`.
    fn compiled(&self, guid: &str) -> Option<Found> {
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
            .map(|(adapter, known)| Found {
                adapter: Arc::new(Compiled(*adapter)),
                guid: known.clone(),
            })
    }

    /// The model whose GUID is `guid`: a compiled-in one, else one the factory builds from
    /// `resources` (the FMU's unpacked resources folder, when the host gave one). `Err` says
    /// why none fits, for the log.
    pub fn find(&self, guid: &str, resources: Option<&Path>) -> Result<Found, String> {
        if let Some(found) = self.compiled(guid) {
            return Ok(found);
        }
        let no_match = format!(
            "fmuGUID {guid} matches no model of this binary: modelDescription.xml and the binary \
             do not belong together"
        );
        let Some(factory) = self.factory else {
            return Err(no_match);
        };
        let Some(resources) = resources else {
            return Err(format!(
                "{no_match} (no usable fmuResourceLocation was given, where a model this binary \
                 builds from its resources would be described)"
            ));
        };
        let built = factory(resources).map_err(|reason| {
            format!(
                "fmuGUID {guid} matches no model of this binary, and none can be built from its \
                 resources: {reason}"
            )
        })?;
        if built.is_empty() {
            return Err(no_match);
        }
        let guids: Vec<String> = built.iter().map(|a| a.description().guid()).collect();
        match built
            .into_iter()
            .zip(&guids)
            .find(|(_, known)| *known == guid)
        {
            Some((adapter, known)) => Ok(Found {
                adapter,
                guid: known.clone(),
            }),
            None => Err(format!(
                "fmuGUID {guid} is not the GUID of a model described in {} ({}): \
                 modelDescription.xml and the resources do not belong together",
                resources.display(),
                guids.join(", ")
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::adapter::Simulation;
    use crate::fmi::{Causality, DefaultExperiment, FmuDescription, Values, Variability, Variable};

    /// A model that is nothing but its interface, named `id`.
    struct Interface(FmuDescription);

    impl Interface {
        fn new(id: &str) -> Interface {
            Interface(FmuDescription {
                model_identifier: id.to_owned(),
                model_name: id.to_owned(),
                description: format!("{id}, a test interface"),
                identity: Default::default(),
                variables: vec![Variable::real(
                    "x",
                    "x",
                    Causality::Output,
                    Variability::Continuous,
                )],
                default_experiment: DefaultExperiment {
                    start_time: 0.0,
                    stop_time: 1.0,
                    step_size: 0.1,
                },
                can_interpolate_inputs: false,
                max_output_derivative_order: 0,
                units: vec![],
                documentation: None,
            })
        }
    }

    impl FmuAdapter for Interface {
        fn description(&self) -> &FmuDescription {
            &self.0
        }

        fn initialize(&self, _: &Values, _: f64) -> Result<Box<dyn Simulation>, String> {
            Err("an interface only".into())
        }
    }

    fn compiled() -> &'static [&'static dyn FmuAdapter] {
        static ADAPTERS: OnceLock<Vec<&'static dyn FmuAdapter>> = OnceLock::new();
        ADAPTERS.get_or_init(|| vec![Box::leak(Box::new(Interface::new("Compiled")))])
    }

    fn nothing(_: &Path) -> Result<Vec<Arc<dyn FmuAdapter>>, String> {
        Ok(vec![])
    }

    fn broken(resources: &Path) -> Result<Vec<Arc<dyn FmuAdapter>>, String> {
        Err(format!(
            "{}/model.json: line 3: expected a number",
            resources.display()
        ))
    }

    fn pair(_: &Path) -> Result<Vec<Arc<dyn FmuAdapter>>, String> {
        Ok(vec![
            Arc::new(Interface::new("First")),
            Arc::new(Interface::new("Second")),
        ])
    }

    fn guid_of(id: &str) -> String {
        Interface::new(id).0.guid()
    }

    #[test]
    fn a_compiled_model_is_found_by_its_guid_without_resources() {
        let registry = Registry::with_factory(compiled, broken);
        let found = registry.find(&guid_of("Compiled"), None).unwrap();
        assert_eq!(found.guid, guid_of("Compiled"));
        assert_eq!(found.adapter.description().model_identifier, "Compiled");
    }

    #[test]
    fn a_model_built_from_resources_is_the_one_whose_guid_the_host_passed() {
        let registry = Registry::with_factory(compiled, pair);
        let resources = Path::new("/tmp/unpacked/resources");
        for id in ["First", "Second"] {
            let found = registry.find(&guid_of(id), Some(resources)).unwrap();
            assert_eq!(found.adapter.description().model_identifier, id);
            assert_eq!(found.guid, guid_of(id));
        }
        // The resources describe other models than the host's description: refused, naming
        // what they describe.
        let error = registry
            .find(&guid_of("Third"), Some(resources))
            .err()
            .unwrap();
        assert!(error.contains(&guid_of("Third")), "{error}");
        assert!(error.contains(&guid_of("First")) && error.contains(&guid_of("Second")));
        assert!(error.contains("do not belong together"), "{error}");
    }

    #[test]
    fn refusals_say_why() {
        let resources = Path::new("/tmp/unpacked/resources");
        let unknown = guid_of("Unknown");
        let plain = Registry::new(compiled);
        let error = plain.find(&unknown, Some(resources)).err().unwrap();
        assert!(error.contains("matches no model of this binary"), "{error}");
        let error = Registry::with_factory(compiled, nothing)
            .find(&unknown, Some(resources))
            .err()
            .unwrap();
        assert!(error.contains("matches no model of this binary"), "{error}");
        let error = Registry::with_factory(compiled, pair)
            .find(&unknown, None)
            .err()
            .unwrap();
        assert!(error.contains("no usable fmuResourceLocation"), "{error}");
        let error = Registry::with_factory(compiled, broken)
            .find(&unknown, Some(resources))
            .err()
            .unwrap();
        assert!(error.contains(&unknown), "{error}");
        assert!(error.contains("matches no model of this binary"), "{error}");
        assert!(
            error.ends_with(": /tmp/unpacked/resources/model.json: line 3: expected a number"),
            "{error}"
        );
    }
}
