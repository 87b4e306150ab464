//! SSP 1.0 packaging of the split pair: `VehicleTrack-split.ssp` holds `SystemStructureDescription`
//! `SystemStructure.ssd` wiring Vehicle.fmu and Track.fmu, and both FMUs under `resources/`, so
//! an SSP tool can run the pair without this project's master. Connectors, connections and units
//! come from the two FMUs' model descriptions.

use std::io::Write;
use std::path::{Path, PathBuf};

use railvti::fmi::xml::escape_xml;
use railvti::fmi::{Causality, FmuAdapter, FmuDescription, Variable, VariableKind};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

/// The two components, each with its model description, as `resources/<name>.fmu`.
fn components() -> [(&'static str, &'static FmuDescription); 2] {
    [
        ("Vehicle", railvti::fmus::vehicle::Vehicle.description()),
        ("Track", railvti::fmus::track::Track.description()),
    ]
}

/// A Real variable's unit ("" without one).
fn unit_of(variable: &Variable) -> &'static str {
    match variable.kind {
        VariableKind::Real { unit, .. } => unit.unwrap_or(""),
        _ => "",
    }
}

fn is_real_with(variable: &Variable, causality: Causality) -> bool {
    variable.causality == causality && variable.is_real()
}

/// The wiring derived from the two model descriptions: each component's Real inputs and the
/// outputs the other component takes as inputs are its connectors; an output feeds the input
/// of the same name of the other component; an input neither component gives is an input of
/// the system, wired to every component that takes it.
struct Wiring<'a> {
    /// (element, connector, kind, unit).
    connectors: Vec<(&'a str, &'a str, &'static str, &'static str)>,
    /// (start element or "" for the system, start connector, end element, end connector).
    connections: Vec<(&'a str, &'a str, &'a str, &'a str)>,
    /// (name, unit) of the system's input connectors.
    system_inputs: Vec<(&'a str, &'static str)>,
}

fn wiring<'a>(components: &[(&'a str, &'a FmuDescription)]) -> Wiring<'a> {
    let inputs_of = |description: &'a FmuDescription| {
        description
            .variables
            .iter()
            .filter(|v| is_real_with(v, Causality::Input))
    };
    let gives = |element: &str, name: &str| {
        components.iter().any(|(other, description)| {
            *other != element
                && description
                    .variables
                    .iter()
                    .any(|v| v.name == name && is_real_with(v, Causality::Output))
        })
    };
    let mut wiring = Wiring {
        connectors: Vec::new(),
        connections: Vec::new(),
        system_inputs: Vec::new(),
    };
    for &(element, description) in components {
        for input in inputs_of(description) {
            wiring
                .connectors
                .push((element, &input.name, "input", unit_of(input)));
            if !gives(element, &input.name)
                && !wiring.system_inputs.iter().any(|(n, _)| *n == input.name)
            {
                wiring.system_inputs.push((&input.name, unit_of(input)));
            }
        }
        for output in description
            .variables
            .iter()
            .filter(|v| is_real_with(v, Causality::Output))
        {
            for &(other, other_description) in components {
                if other != element && inputs_of(other_description).any(|i| i.name == output.name) {
                    wiring
                        .connectors
                        .push((element, &output.name, "output", unit_of(output)));
                    wiring
                        .connections
                        .push((element, &output.name, other, &output.name));
                }
            }
        }
    }
    for &(name, _) in &wiring.system_inputs {
        for &(element, description) in components {
            if inputs_of(description).any(|i| i.name == name) {
                wiring.connections.push(("", name, element, name));
            }
        }
    }
    wiring
}

fn connector(name: &str, kind: &str, unit: &str) -> String {
    format!(
        "          <ssd:Connector name=\"{}\" kind=\"{kind}\">\n            <ssc:Real unit=\"{}\"/>\n          </ssd:Connector>\n",
        escape_xml(name),
        escape_xml(unit)
    )
}

/// `<ssc:Unit>` of `name` from the units a component defines (SI base-unit exponents).
fn unit_definition(name: &str, components: &[(&str, &FmuDescription)]) -> String {
    let base = components
        .iter()
        .flat_map(|(_, description)| &description.units)
        .find(|unit| unit.name == name)
        .and_then(|unit| unit.base);
    let mut text = format!(
        "    <ssc:Unit name=\"{}\">\n      <ssc:BaseUnit",
        escape_xml(name)
    );
    if let Some(base) = base {
        for (symbol, exponent) in [
            ("kg", base.kg),
            ("m", base.m),
            ("s", base.s),
            ("A", base.a),
            ("K", base.k),
            ("mol", base.mol),
            ("cd", base.cd),
            ("rad", base.rad),
        ] {
            if exponent != 0 {
                text.push_str(&format!(" {symbol}=\"{exponent}\""));
            }
        }
    }
    text.push_str("/>\n    </ssc:Unit>\n");
    text
}

/// The SystemStructure.ssd text for the shipped Vehicle.fmu and Track.fmu.
pub fn system_structure() -> String {
    system_structure_of(&components())
}

/// The SystemStructure.ssd text for `components` (name, model description), each packaged as
/// `resources/<name>.fmu`.
pub fn system_structure_of(components: &[(&str, &FmuDescription)]) -> String {
    let wiring = wiring(components);
    let mut text = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <ssd:SystemStructureDescription version=\"1.0\" name=\"VehicleTrack-split\"\n\
         \x20   xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\"\n\
         \x20   xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\">\n\
         \x20 <ssd:System name=\"VehicleTrack\" description=\"Freight car on ballasted track, \
         coupled through the wheel-rail contact: Track gives the contact forces, Vehicle the \
         tread displacements and wheel positions; the speed is an input of the system\">\n\
         \x20   <ssd:Connectors>\n",
    );
    for (name, unit) in &wiring.system_inputs {
        text.push_str(&connector(name, "input", unit).replace("          ", "      "));
    }
    text.push_str("    </ssd:Connectors>\n    <ssd:Elements>\n");
    for (element, _) in components {
        text.push_str(&format!(
            "      <ssd:Component name=\"{element}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{element}.fmu\">\n        <ssd:Connectors>\n"
        ));
        for (_, name, kind, unit) in wiring.connectors.iter().filter(|c| c.0 == *element) {
            text.push_str(&connector(name, kind, unit));
        }
        text.push_str("        </ssd:Connectors>\n      </ssd:Component>\n");
    }
    text.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for (start_element, start, end_element, end) in &wiring.connections {
        let start_element = if start_element.is_empty() {
            String::new()
        } else {
            format!("startElement=\"{start_element}\" ")
        };
        text.push_str(&format!(
            "      <ssd:Connection {start_element}startConnector=\"{}\" endElement=\"{end_element}\" endConnector=\"{}\"/>\n",
            escape_xml(start),
            escape_xml(end)
        ));
    }
    text.push_str("    </ssd:Connections>\n  </ssd:System>\n  <ssd:Units>\n");
    let mut units: Vec<&str> = Vec::new();
    for (_, _, _, unit) in &wiring.connectors {
        if !unit.is_empty() && !units.contains(unit) {
            units.push(unit);
        }
    }
    for unit in units {
        text.push_str(&unit_definition(unit, components));
    }
    text.push_str(
        "  </ssd:Units>\n\
         \x20 <ssd:DefaultExperiment startTime=\"0\" stopTime=\"0.25\"/>\n\
         </ssd:SystemStructureDescription>\n",
    );
    text
}

/// Writes the .ssp at `out` from `fmu_dir/{Vehicle,Track}.fmu`.
pub fn write_ssp(fmu_dir: &Path, out: &Path) -> Result<PathBuf, String> {
    let mut fmus = Vec::new();
    for name in ["Vehicle.fmu", "Track.fmu"] {
        let path = fmu_dir.join(name);
        let bytes = std::fs::read(&path).map_err(|e| {
            format!(
                "{}: {e} (run `cargo run --release -p fmu-build -- package` first)",
                path.display()
            )
        })?;
        fmus.push((format!("resources/{name}"), bytes));
    }
    let zip_error = |e: zip::result::ZipError| format!("{}: {e}", out.display());
    let file = std::fs::File::create(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut archive = ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    archive
        .start_file("SystemStructure.ssd", options)
        .map_err(zip_error)?;
    archive
        .write_all(system_structure().as_bytes())
        .map_err(|e| format!("{}: {e}", out.display()))?;
    // The FMUs are zip archives already: stored, not deflated again.
    let stored = options.compression_method(CompressionMethod::Stored);
    for (name, bytes) in fmus {
        archive.start_file(name, stored).map_err(zip_error)?;
        archive
            .write_all(&bytes)
            .map_err(|e| format!("{}: {e}", out.display()))?;
    }
    archive.finish().map_err(zip_error)?;
    Ok(out.to_path_buf())
}
