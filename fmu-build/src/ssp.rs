//! SSP 1.0 packaging of the split pair: `VehicleTrack-split.ssp` holds `SystemStructureDescription`
//! `SystemStructure.ssd` wiring Vehicle.fmu and Track.fmu, and both FMUs under `resources/`, so
//! an SSP tool can run the pair without this project's master.

use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

/// (element, connector, kind, unit) of every component connector.
const COMPONENT_CONNECTORS: [(&str, &str, &str, &str); 14] = [
    ("Vehicle", "wheel[1].contactForce", "input", "N"),
    ("Vehicle", "wheel[2].contactForce", "input", "N"),
    ("Vehicle", "speed", "input", "m/s"),
    ("Vehicle", "wheel[1].treadDisplacement", "output", "m"),
    ("Vehicle", "wheel[2].treadDisplacement", "output", "m"),
    ("Vehicle", "wheel[1].position", "output", "m"),
    ("Vehicle", "wheel[2].position", "output", "m"),
    ("Track", "wheel[1].treadDisplacement", "input", "m"),
    ("Track", "wheel[2].treadDisplacement", "input", "m"),
    ("Track", "wheel[1].position", "input", "m"),
    ("Track", "wheel[2].position", "input", "m"),
    ("Track", "speed", "input", "m/s"),
    ("Track", "wheel[1].contactForce", "output", "N"),
    ("Track", "wheel[2].contactForce", "output", "N"),
];

/// (start element, start connector, end element, end connector); an empty element is the
/// system itself.
const CONNECTIONS: [(&str, &str, &str, &str); 8] = [
    (
        "Track",
        "wheel[1].contactForce",
        "Vehicle",
        "wheel[1].contactForce",
    ),
    (
        "Track",
        "wheel[2].contactForce",
        "Vehicle",
        "wheel[2].contactForce",
    ),
    (
        "Vehicle",
        "wheel[1].treadDisplacement",
        "Track",
        "wheel[1].treadDisplacement",
    ),
    (
        "Vehicle",
        "wheel[2].treadDisplacement",
        "Track",
        "wheel[2].treadDisplacement",
    ),
    ("Vehicle", "wheel[1].position", "Track", "wheel[1].position"),
    ("Vehicle", "wheel[2].position", "Track", "wheel[2].position"),
    ("", "speed", "Vehicle", "speed"),
    ("", "speed", "Track", "speed"),
];

fn connector(name: &str, kind: &str, unit: &str) -> String {
    format!(
        "          <ssd:Connector name=\"{name}\" kind=\"{kind}\">\n            <ssc:Real unit=\"{unit}\"/>\n          </ssd:Connector>\n"
    )
}

/// The SystemStructure.ssd text.
pub fn system_structure() -> String {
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
    text.push_str(&connector("speed", "input", "m/s").replace("          ", "      "));
    text.push_str("    </ssd:Connectors>\n    <ssd:Elements>\n");
    for (element, source) in [
        ("Vehicle", "resources/Vehicle.fmu"),
        ("Track", "resources/Track.fmu"),
    ] {
        text.push_str(&format!(
            "      <ssd:Component name=\"{element}\" type=\"application/x-fmu-sharedlibrary\" source=\"{source}\">\n        <ssd:Connectors>\n"
        ));
        for (_, name, kind, unit) in COMPONENT_CONNECTORS.iter().filter(|c| c.0 == element) {
            text.push_str(&connector(name, kind, unit));
        }
        text.push_str("        </ssd:Connectors>\n      </ssd:Component>\n");
    }
    text.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for (start_element, start, end_element, end) in CONNECTIONS {
        let start_element = if start_element.is_empty() {
            String::new()
        } else {
            format!("startElement=\"{start_element}\" ")
        };
        text.push_str(&format!(
            "      <ssd:Connection {start_element}startConnector=\"{start}\" endElement=\"{end_element}\" endConnector=\"{end}\"/>\n"
        ));
    }
    text.push_str(
        "    </ssd:Connections>\n  </ssd:System>\n  <ssd:Units>\n\
         \x20   <ssc:Unit name=\"N\">\n      <ssc:BaseUnit kg=\"1\" m=\"1\" s=\"-2\"/>\n    </ssc:Unit>\n\
         \x20   <ssc:Unit name=\"m\">\n      <ssc:BaseUnit m=\"1\"/>\n    </ssc:Unit>\n\
         \x20   <ssc:Unit name=\"m/s\">\n      <ssc:BaseUnit m=\"1\" s=\"-1\"/>\n    </ssc:Unit>\n\
         \x20 </ssd:Units>\n\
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
