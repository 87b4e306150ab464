//! `FmuDescription`: everything `modelDescription.xml` says (FMI 2.0 §2.2), the writer of
//! that file and the GUID derived from it.

use std::fmt::Write as _;

use super::hash::{fnv1a64, fnv1a64_from};
use super::logging::LOG_CATEGORIES;
use super::variables::{
    Causality, EnumerationType, UnitDefinition, Variability, Variable, VariableKind,
};
use super::xml::{escape_xml, format_real};

/// `<DefaultExperiment>` (FMI 2.0 §2.2.5); `step_size` is the preferred communication step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// Who made an FMU, which version, under what terms (FMI 2.0 §2.2.1 attributes of
/// `<fmiModelDescription>`): importers show them. An empty field is not written. The date must
/// be fixed (it is part of the interface the GUID hashes), e.g. the release date.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Identity {
    pub author: String,
    pub version: String,
    pub copyright: String,
    pub license: String,
    pub generation_tool: String,
    /// `xs:dateTime`, e.g. `2026-12-16T00:00:00Z`.
    pub generation_date_and_time: String,
}

/// The interface of one FMU.
#[derive(Clone, Debug, PartialEq)]
pub struct FmuDescription {
    /// `modelIdentifier`: the name of the binary and of the archive.
    pub model_identifier: String,
    pub model_name: String,
    pub description: String,
    pub identity: Identity,
    /// Value reference = position in this table.
    pub variables: Vec<Variable>,
    pub default_experiment: DefaultExperiment,
    /// `canInterpolateInputs`: whether `fmi2SetRealInputDerivatives` is accepted.
    pub can_interpolate_inputs: bool,
    /// `maxOutputDerivativeOrder`: the highest order `fmi2GetRealOutputDerivatives` serves.
    pub max_output_derivative_order: u32,
    pub units: Vec<UnitDefinition>,
    /// Hook for the FMU's own prose (conventions, equations) in `documentation/index.html`:
    /// Markdown (CommonMark, raw HTML passes through) that the packager renders between the
    /// description and the variable table.
    pub documentation: Option<String>,
}

/// FMI 2.0 §2.2.7 Table: the legal (causality, variability, initial) combinations for the
/// causalities used here. Returns a reason when the combination is illegal.
fn combination_problem(variable: &Variable) -> Option<String> {
    use super::variables::Initial::*;
    let initial = variable.effective_initial();
    let legal = match variable.causality {
        Causality::Parameter => {
            matches!(
                variable.variability,
                Variability::Fixed | Variability::Tunable
            ) && initial == Some(Exact)
        }
        Causality::CalculatedParameter => {
            matches!(
                variable.variability,
                Variability::Fixed | Variability::Tunable
            ) && matches!(initial, Some(Calculated) | Some(Approx))
        }
        Causality::Input => {
            matches!(
                variable.variability,
                Variability::Discrete | Variability::Continuous
            ) && variable.initial.is_none()
        }
        Causality::Output => {
            matches!(
                variable.variability,
                Variability::Discrete | Variability::Continuous
            )
        }
    };
    (!legal).then(|| {
        format!(
            "{}: causality {} with variability {} and initial {:?} is not allowed (FMI 2.0 §2.2.7)",
            variable.name,
            variable.causality.as_str(),
            variable.variability.as_str(),
            initial.map(|i| i.as_str()),
        )
    })
}

/// A start value present where FMI 2.0 Table 2.2.7 forbids one, or missing where it requires
/// one, for the variable's causality and initial.
fn start_problem(variable: &Variable, has_start: bool) -> Option<String> {
    (variable.needs_start() != has_start).then(|| {
        let verdict = if has_start { "forbidden" } else { "required" };
        format!(
            "{}: start is {verdict} for causality {}",
            variable.name,
            variable.causality.as_str()
        )
    })
}

/// `min ≤ max` and `start` within them, for a Real or an Integer variable.
fn bound_problems<T: PartialOrd>(
    name: &str,
    start: Option<T>,
    min: Option<T>,
    max: Option<T>,
) -> Vec<String> {
    let mut problems = Vec::new();
    if let (Some(lower), Some(upper)) = (&min, &max) {
        if lower > upper {
            problems.push(format!("{name}: min > max"));
        }
    }
    if let Some(start) = &start {
        if min.as_ref().is_some_and(|lower| start < lower)
            || max.as_ref().is_some_and(|upper| start > upper)
        {
            problems.push(format!("{name}: start outside [min, max]"));
        }
    }
    problems
}

impl FmuDescription {
    /// Position of the variable named `name` in the table.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.variables
            .iter()
            .position(|variable| variable.name == name)
    }

    /// Deterministic GUID: 128 bits from two FNV-1a 64 hashes (the standard offset basis and a
    /// second seed) of the model description written without a GUID. Any change to the
    /// interface changes it, so a host can never pair an archive with a stale binary.
    pub fn guid(&self) -> String {
        let canonical = self.write_xml(None);
        let high = fnv1a64(canonical.as_bytes());
        let low = fnv1a64_from(0x6c62_272e_07bb_0142, canonical.as_bytes());
        let hex = format!("{high:016x}{low:016x}");
        format!(
            "{{{}-{}-{}-{}-{}}}",
            hex.get(0..8).unwrap_or_default(),
            hex.get(8..12).unwrap_or_default(),
            hex.get(12..16).unwrap_or_default(),
            hex.get(16..20).unwrap_or_default(),
            hex.get(20..32).unwrap_or_default()
        )
    }

    /// The complete FMI 2.0 `modelDescription.xml`.
    pub fn model_description_xml(&self) -> String {
        let guid = self.guid();
        self.write_xml(Some(&guid))
    }

    /// Checks what the schema cannot: legal variable combinations, start values where FMI 2.0
    /// requires them, defined units, min ≤ start ≤ max, dependencies naming inputs, unique
    /// names. Empty = consistent.
    pub fn problems(&self) -> Vec<String> {
        let mut problems = Vec::new();
        for (index, variable) in self.variables.iter().enumerate() {
            if variable.name.is_empty() {
                problems.push(format!("variable {index} has no name"));
            }
            if self.index_of(&variable.name) != Some(index) {
                problems.push(format!("{}: name used twice", variable.name));
            }
            if variable.description.trim().is_empty() {
                problems.push(format!("{}: no description", variable.name));
            }
            problems.extend(combination_problem(variable));
            match &variable.kind {
                VariableKind::Real {
                    start,
                    unit,
                    display_unit,
                    min,
                    max,
                } => {
                    if let Some(problem) = start_problem(variable, start.is_some()) {
                        let initial = variable.effective_initial().map(|i| i.as_str());
                        problems.push(format!("{problem} / initial {initial:?}"));
                    }
                    for value in [start, min, max].into_iter().flatten() {
                        if !value.is_finite() {
                            problems.push(format!("{}: non-finite start or bound", variable.name));
                        }
                    }
                    problems.extend(bound_problems(&variable.name, *start, *min, *max));
                    match (unit, display_unit) {
                        (None, Some(_)) => {
                            problems.push(format!("{}: displayUnit without unit", variable.name))
                        }
                        (Some(unit), display) => {
                            match self.units.iter().find(|u| u.name == *unit) {
                                None => problems.push(format!(
                                    "{}: unit \"{unit}\" is not in the unit definitions",
                                    variable.name
                                )),
                                Some(definition) => {
                                    if let Some(display) = display {
                                        if !definition
                                            .display_units
                                            .iter()
                                            .any(|d| d.name == *display)
                                        {
                                            problems.push(format!(
                                            "{}: display unit \"{display}\" is not defined for \"{unit}\"",
                                            variable.name
                                        ));
                                        }
                                    }
                                }
                            }
                        }
                        (None, None) => {}
                    }
                }
                VariableKind::Integer { start, min, max } => {
                    problems.extend(start_problem(variable, start.is_some()));
                    problems.extend(bound_problems(&variable.name, *start, *min, *max));
                }
                VariableKind::Enumeration {
                    declared_type,
                    start,
                } => {
                    problems.extend(start_problem(variable, start.is_some()));
                    if let Some(start) = start {
                        if let Err(problem) = declared_type.check(&variable.name, *start) {
                            problems.push(problem);
                        }
                    }
                }
                VariableKind::Boolean { start } => {
                    problems.extend(start_problem(variable, start.is_some()));
                }
            }
            if !variable.dependencies.is_empty() && !matches!(variable.causality, Causality::Output)
            {
                problems.push(format!(
                    "{}: only outputs declare dependencies",
                    variable.name
                ));
            }
            for dependency in &variable.dependencies {
                match self
                    .index_of(dependency)
                    .and_then(|i| self.variables.get(i))
                {
                    Some(input) if input.causality == Causality::Input => {}
                    _ => problems.push(format!(
                        "{}: dependency \"{dependency}\" is not an input",
                        variable.name
                    )),
                }
            }
        }
        let types = self.enumeration_types();
        for (position, declared) in types.iter().enumerate() {
            if types
                .iter()
                .skip(position + 1)
                .any(|other| other.name == declared.name)
            {
                problems.push(format!(
                    "two different enumeration types are named \"{}\"",
                    declared.name
                ));
            }
            if declared.items.is_empty() {
                problems.push(format!("enumeration {} has no items", declared.name));
            }
            for (index, item) in declared.items.iter().enumerate() {
                if declared
                    .items
                    .iter()
                    .skip(index + 1)
                    .any(|other| other.name == item.name || other.value == item.value)
                {
                    problems.push(format!(
                        "enumeration {}: item name or value of \"{}\" used twice",
                        declared.name, item.name
                    ));
                }
                if item.name.is_empty() {
                    problems.push(format!(
                        "enumeration {}: an item has no name",
                        declared.name
                    ));
                }
            }
        }
        for unit in &self.units {
            if self.units.iter().filter(|u| u.name == unit.name).count() > 1 {
                problems.push(format!("unit \"{}\" defined twice", unit.name));
            }
        }
        let experiment = &self.default_experiment;
        if !(experiment.step_size > 0.0 && experiment.stop_time > experiment.start_time) {
            problems.push("DefaultExperiment: need stepSize > 0 and stopTime > startTime".into());
        }
        if self.model_identifier.is_empty()
            || !self
                .model_identifier
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_')
        {
            problems.push(format!(
                "modelIdentifier \"{}\" must be a non-empty C identifier",
                self.model_identifier
            ));
        }
        problems
    }

    /// The enumeration types the variables declare, each once (the first use decides the
    /// order), for `<TypeDefinitions>` (FMI 2.0 §2.2.3).
    pub fn enumeration_types(&self) -> Vec<&'static EnumerationType> {
        let mut types: Vec<&'static EnumerationType> = Vec::new();
        for variable in &self.variables {
            if let VariableKind::Enumeration { declared_type, .. } = variable.kind {
                if !types.contains(&declared_type) {
                    types.push(declared_type);
                }
            }
        }
        types
    }

    /// The 1-based `<ModelStructure>` indices of an output's input dependencies.
    fn dependency_indices(&self, variable: &Variable) -> String {
        let mut indices: Vec<usize> = variable
            .dependencies
            .iter()
            .filter_map(|name| self.index_of(name))
            .map(|index| index + 1)
            .collect();
        indices.sort_unstable();
        indices.dedup();
        indices
            .iter()
            .map(|index| index.to_string())
            .collect::<Vec<_>>()
            .join(" ")
    }

    fn write_xml(&self, guid: Option<&str>) -> String {
        let mut xml = String::new();
        // `write!` into a String cannot fail; the results are ignored deliberately.
        let _ = writeln!(xml, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
        let _ = write!(
            xml,
            r#"<fmiModelDescription fmiVersion="2.0" modelName="{}""#,
            escape_xml(&self.model_name)
        );
        if let Some(guid) = guid {
            let _ = write!(xml, r#" guid="{}""#, escape_xml(guid));
        }
        let _ = write!(xml, r#" description="{}""#, escape_xml(&self.description));
        let identity = &self.identity;
        for (attribute, value) in [
            ("author", &identity.author),
            ("version", &identity.version),
            ("copyright", &identity.copyright),
            ("license", &identity.license),
            ("generationTool", &identity.generation_tool),
            ("generationDateAndTime", &identity.generation_date_and_time),
        ] {
            if !value.is_empty() {
                let _ = write!(xml, r#" {attribute}="{}""#, escape_xml(value));
            }
        }
        let _ = writeln!(
            xml,
            r#" variableNamingConvention="structured" numberOfEventIndicators="0">"#
        );
        let _ = writeln!(
            xml,
            r#"  <CoSimulation modelIdentifier="{}" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="{}" maxOutputDerivativeOrder="{}" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true"/>"#,
            escape_xml(&self.model_identifier),
            self.can_interpolate_inputs,
            self.max_output_derivative_order
        );
        if !self.units.is_empty() {
            let _ = writeln!(xml, "  <UnitDefinitions>");
            for unit in &self.units {
                let _ = writeln!(xml, r#"    <Unit name="{}">"#, escape_xml(unit.name));
                if let Some(base) = unit.base {
                    let _ = write!(xml, "      <BaseUnit");
                    for (name, exponent) in [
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
                            let _ = write!(xml, r#" {name}="{exponent}""#);
                        }
                    }
                    let _ = writeln!(xml, "/>");
                }
                for display in &unit.display_units {
                    let _ = write!(
                        xml,
                        r#"      <DisplayUnit name="{}" factor="{}""#,
                        escape_xml(display.name),
                        format_real(display.factor)
                    );
                    if display.offset != 0.0 {
                        let _ = write!(xml, r#" offset="{}""#, format_real(display.offset));
                    }
                    let _ = writeln!(xml, "/>");
                }
                let _ = writeln!(xml, "    </Unit>");
            }
            let _ = writeln!(xml, "  </UnitDefinitions>");
        }
        // §2.2.3: after the units, before the log categories.
        let types = self.enumeration_types();
        if !types.is_empty() {
            let _ = writeln!(xml, "  <TypeDefinitions>");
            for declared in types {
                let _ = writeln!(
                    xml,
                    r#"    <SimpleType name="{}" description="{}">"#,
                    escape_xml(declared.name),
                    escape_xml(declared.description)
                );
                let _ = writeln!(xml, "      <Enumeration>");
                for item in declared.items {
                    let _ = writeln!(
                        xml,
                        r#"        <Item name="{}" value="{}" description="{}"/>"#,
                        escape_xml(item.name),
                        item.value,
                        escape_xml(item.description)
                    );
                }
                let _ = writeln!(xml, "      </Enumeration>");
                let _ = writeln!(xml, "    </SimpleType>");
            }
            let _ = writeln!(xml, "  </TypeDefinitions>");
        }
        let _ = writeln!(xml, "  <LogCategories>");
        for (name, description) in LOG_CATEGORIES {
            let _ = writeln!(
                xml,
                r#"    <Category name="{}" description="{}"/>"#,
                escape_xml(name),
                escape_xml(description)
            );
        }
        let _ = writeln!(xml, "  </LogCategories>");
        let experiment = &self.default_experiment;
        let _ = writeln!(
            xml,
            r#"  <DefaultExperiment startTime="{}" stopTime="{}" stepSize="{}"/>"#,
            format_real(experiment.start_time),
            format_real(experiment.stop_time),
            format_real(experiment.step_size)
        );
        let _ = writeln!(xml, "  <ModelVariables>");
        for (index, variable) in self.variables.iter().enumerate() {
            let _ = write!(
                xml,
                r#"    <!-- {} -->
    <ScalarVariable name="{}" valueReference="{index}" description="{}" causality="{}" variability="{}""#,
                index + 1,
                escape_xml(&variable.name),
                escape_xml(&variable.description),
                variable.causality.as_str(),
                variable.variability.as_str()
            );
            if let Some(initial) = variable.effective_initial() {
                let _ = write!(xml, r#" initial="{}""#, initial.as_str());
            }
            let _ = writeln!(xml, ">");
            let needs_start = variable.needs_start();
            match &variable.kind {
                VariableKind::Real {
                    start,
                    unit,
                    display_unit,
                    min,
                    max,
                } => {
                    let _ = write!(xml, "      <Real");
                    if let Some(unit) = unit {
                        let _ = write!(xml, r#" unit="{}""#, escape_xml(unit));
                    }
                    if let Some(display_unit) = display_unit {
                        let _ = write!(xml, r#" displayUnit="{}""#, escape_xml(display_unit));
                    }
                    if let Some(min) = min {
                        let _ = write!(xml, r#" min="{}""#, format_real(*min));
                    }
                    if let Some(max) = max {
                        let _ = write!(xml, r#" max="{}""#, format_real(*max));
                    }
                    if let (true, Some(start)) = (needs_start, start) {
                        let _ = write!(xml, r#" start="{}""#, format_real(*start));
                    }
                    let _ = writeln!(xml, "/>");
                }
                VariableKind::Integer { start, min, max } => {
                    let _ = write!(xml, "      <Integer");
                    if let Some(min) = min {
                        let _ = write!(xml, r#" min="{min}""#);
                    }
                    if let Some(max) = max {
                        let _ = write!(xml, r#" max="{max}""#);
                    }
                    if let (true, Some(start)) = (needs_start, start) {
                        let _ = write!(xml, r#" start="{start}""#);
                    }
                    let _ = writeln!(xml, "/>");
                }
                VariableKind::Enumeration {
                    declared_type,
                    start,
                } => {
                    let _ = write!(
                        xml,
                        r#"      <Enumeration declaredType="{}""#,
                        escape_xml(declared_type.name)
                    );
                    if let (true, Some(start)) = (needs_start, start) {
                        let _ = write!(xml, r#" start="{start}""#);
                    }
                    let _ = writeln!(xml, "/>");
                }
                VariableKind::Boolean { start } => {
                    let _ = write!(xml, "      <Boolean");
                    if let (true, Some(start)) = (needs_start, start) {
                        let _ = write!(xml, r#" start="{start}""#);
                    }
                    let _ = writeln!(xml, "/>");
                }
            }
            let _ = writeln!(xml, "    </ScalarVariable>");
        }
        let _ = writeln!(xml, "  </ModelVariables>");
        let _ = writeln!(xml, "  <ModelStructure>");
        let outputs: Vec<(usize, &Variable)> = self
            .variables
            .iter()
            .enumerate()
            .filter(|(_, variable)| variable.causality == Causality::Output)
            .collect();
        // §2.2.8: every output; `dependencies=""` states that the output does not react to
        // any input in the same instant (omitting it would mean "depends on all").
        self.write_unknowns(&mut xml, "Outputs", &outputs);
        // §2.2.8: exactly the outputs with initial calculated/approx and all calculated
        // parameters, sorted by index. Parameters do not count as dependencies there; the
        // inputs an output reacts to do.
        let initial_unknowns: Vec<(usize, &Variable)> = self
            .variables
            .iter()
            .enumerate()
            .filter(|(_, variable)| match variable.causality {
                Causality::CalculatedParameter => true,
                Causality::Output => {
                    variable.effective_initial() != Some(super::variables::Initial::Exact)
                }
                _ => false,
            })
            .collect();
        self.write_unknowns(&mut xml, "InitialUnknowns", &initial_unknowns);
        let _ = writeln!(xml, "  </ModelStructure>");
        let _ = writeln!(xml, "</fmiModelDescription>");
        xml
    }

    /// One `<ModelStructure>` list (`Outputs`, `InitialUnknowns`) with 1-based indices and the
    /// inputs each unknown depends on; nothing when the list is empty.
    fn write_unknowns(&self, xml: &mut String, element: &str, unknowns: &[(usize, &Variable)]) {
        if unknowns.is_empty() {
            return;
        }
        let _ = writeln!(xml, "    <{element}>");
        for (index, variable) in unknowns {
            let _ = writeln!(
                xml,
                r#"      <Unknown index="{}" dependencies="{}"/>"#,
                index + 1,
                self.dependency_indices(variable)
            );
        }
        let _ = writeln!(xml, "    </{element}>");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_round_trip_through_their_text() {
        for value in [
            0.0,
            1.0,
            -2.5,
            1e-4,
            1e-12,
            2.1e11,
            6.4e6,
            1e16,
            3.6,
            0.1 + 0.2,
        ] {
            let text = format_real(value);
            assert_eq!(text.parse::<f64>(), Ok(value), "{text}");
        }
        assert_eq!(format_real(1e-12), "1e-12");
        assert_eq!(format_real(0.001), "0.001");
    }

    #[test]
    fn escapes_markup() {
        assert_eq!(escape_xml(r#"a<b>&"c'"#), "a&lt;b&gt;&amp;&quot;c&apos;");
    }
}
