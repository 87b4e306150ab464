//! The variable table of an FMU (FMI 2.0 §2.2.7 `<ModelVariables>`) and the unit definitions
//! (§2.2.2 `<UnitDefinitions>`).
//!
//! The value reference of a variable is its 0-based position in the table and its
//! `<ModelStructure>` index the 1-based position: both are derived from the order of the
//! table, never typed by hand, so the XML and the code cannot drift apart.

/// `causality` (FMI 2.0 §2.2.7). `local` and `independent` are not exposed by these FMUs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// `variability` (FMI 2.0 §2.2.7). `constant` is not used.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// `initial` (FMI 2.0 §2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
    Approx,
}

impl Initial {
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
            Initial::Approx => "approx",
        }
    }
}

/// One `<Item>` of an enumeration type (FMI 2.0 §2.2.3): its name, its value (what
/// `fmi2GetInteger`/`fmi2SetInteger` exchange) and what it means.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EnumerationItem {
    pub name: &'static str,
    pub value: i32,
    pub description: &'static str,
}

/// A `<SimpleType>` holding an `<Enumeration>` (FMI 2.0 §2.2.3), written once under
/// `<TypeDefinitions>` and referred to by the `declaredType` of every variable of that type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EnumerationType {
    pub name: &'static str,
    pub description: &'static str,
    pub items: &'static [EnumerationItem],
}

impl EnumerationType {
    /// The item with this value, if there is one.
    pub fn item(&self, value: i32) -> Option<&'static EnumerationItem> {
        self.items.iter().find(|item| item.value == value)
    }

    /// The item with this name, if there is one.
    pub fn item_named(&self, name: &str) -> Option<&'static EnumerationItem> {
        self.items.iter().find(|item| item.name == name)
    }

    /// `rk4 = 1, exponential = 2`: the items for error messages and tables.
    pub fn items_text(&self) -> String {
        self.items
            .iter()
            .map(|item| format!("{} = {}", item.name, item.value))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// `Err` naming the variable and the legal items when `value` is none of them.
    pub fn check(&self, variable: &str, value: i32) -> Result<&'static EnumerationItem, String> {
        self.item(value).ok_or_else(|| {
            format!(
                "{variable}: {value} is not an item of the enumeration {} ({})",
                self.name,
                self.items_text()
            )
        })
    }
}

/// The type element of a `<ScalarVariable>` with its attributes.
#[derive(Clone, Debug, PartialEq)]
pub enum VariableKind {
    Real {
        start: Option<f64>,
        unit: Option<&'static str>,
        display_unit: Option<&'static str>,
        min: Option<f64>,
        max: Option<f64>,
    },
    Integer {
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
    /// An enumeration (FMI 2.0 §2.2.7 `<Enumeration declaredType=…>`); its values are the item
    /// values, read and written with `fmi2GetInteger`/`fmi2SetInteger` (§2.1.7).
    Enumeration {
        declared_type: &'static EnumerationType,
        start: Option<i32>,
    },
    Boolean {
        start: Option<bool>,
    },
}

impl VariableKind {
    /// The element name in modelDescription.xml.
    pub fn type_name(&self) -> &'static str {
        match self {
            VariableKind::Real { .. } => "Real",
            VariableKind::Integer { .. } => "Integer",
            VariableKind::Enumeration { .. } => "Enumeration",
            VariableKind::Boolean { .. } => "Boolean",
        }
    }

    /// The type of the `fmi2Get*`/`fmi2Set*` functions that access the variable (FMI 2.0
    /// §2.1.7: enumerations go through the Integer functions).
    pub fn access_type(&self) -> &'static str {
        match self {
            VariableKind::Real { .. } => "Real",
            VariableKind::Integer { .. } | VariableKind::Enumeration { .. } => "Integer",
            VariableKind::Boolean { .. } => "Boolean",
        }
    }
}

/// One `<ScalarVariable>`.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` = the default of FMI 2.0 Table 2.2.7 for this causality/variability.
    pub initial: Option<Initial>,
    pub kind: VariableKind,
    /// Outputs only: names of the inputs this output depends on directly (empty = none).
    pub dependencies: Vec<String>,
}

impl Variable {
    /// A variable of `kind` with no initial and no dependencies; the constructors below fill
    /// in the kind of each type.
    fn of_kind(
        name: impl Into<String>,
        description: impl Into<String>,
        causality: Causality,
        variability: Variability,
        kind: VariableKind,
    ) -> Variable {
        Variable {
            name: name.into(),
            description: description.into(),
            causality,
            variability,
            initial: None,
            kind,
            dependencies: Vec::new(),
        }
    }

    /// A Real variable without start, unit or bounds; refine it with the builder methods.
    pub fn real(
        name: impl Into<String>,
        description: impl Into<String>,
        causality: Causality,
        variability: Variability,
    ) -> Variable {
        Variable::of_kind(
            name,
            description,
            causality,
            variability,
            VariableKind::Real {
                start: None,
                unit: None,
                display_unit: None,
                min: None,
                max: None,
            },
        )
    }

    /// An Integer variable without start or bounds.
    pub fn integer(
        name: impl Into<String>,
        description: impl Into<String>,
        causality: Causality,
        variability: Variability,
    ) -> Variable {
        Variable::of_kind(
            name,
            description,
            causality,
            variability,
            VariableKind::Integer {
                start: None,
                min: None,
                max: None,
            },
        )
    }

    /// An enumeration variable of `declared_type` without start.
    pub fn enumeration(
        name: impl Into<String>,
        description: impl Into<String>,
        causality: Causality,
        variability: Variability,
        declared_type: &'static EnumerationType,
    ) -> Variable {
        Variable::of_kind(
            name,
            description,
            causality,
            variability,
            VariableKind::Enumeration {
                declared_type,
                start: None,
            },
        )
    }

    /// A Boolean variable without start.
    pub fn boolean(
        name: impl Into<String>,
        description: impl Into<String>,
        causality: Causality,
        variability: Variability,
    ) -> Variable {
        Variable::of_kind(
            name,
            description,
            causality,
            variability,
            VariableKind::Boolean { start: None },
        )
    }

    /// Start value of a Boolean variable (ignored on the other types).
    pub fn start_boolean(mut self, value: bool) -> Variable {
        if let VariableKind::Boolean { start } = &mut self.kind {
            *start = Some(value);
        }
        self
    }

    /// Start value of a Real variable (ignored on an Integer).
    pub fn start(mut self, value: f64) -> Variable {
        if let VariableKind::Real { start, .. } = &mut self.kind {
            *start = Some(value);
        }
        self
    }

    /// Start value of an Integer or Enumeration variable (ignored on a Real).
    pub fn start_integer(mut self, value: i32) -> Variable {
        match &mut self.kind {
            VariableKind::Integer { start, .. } | VariableKind::Enumeration { start, .. } => {
                *start = Some(value)
            }
            VariableKind::Real { .. } | VariableKind::Boolean { .. } => {}
        }
        self
    }

    /// Unit and display unit of a Real variable (ignored on an Integer).
    pub fn unit(mut self, name: &'static str, display: Option<&'static str>) -> Variable {
        if let VariableKind::Real {
            unit, display_unit, ..
        } = &mut self.kind
        {
            *unit = Some(name);
            *display_unit = display;
        }
        self
    }

    /// Bounds of a Real variable (ignored on an Integer).
    pub fn bounds(mut self, lower: Option<f64>, upper: Option<f64>) -> Variable {
        if let VariableKind::Real { min, max, .. } = &mut self.kind {
            *min = lower;
            *max = upper;
        }
        self
    }

    /// Bounds of an Integer variable (ignored on a Real).
    pub fn integer_bounds(mut self, lower: Option<i32>, upper: Option<i32>) -> Variable {
        if let VariableKind::Integer { min, max, .. } = &mut self.kind {
            *min = lower;
            *max = upper;
        }
        self
    }

    pub fn initial(mut self, initial: Initial) -> Variable {
        self.initial = Some(initial);
        self
    }

    /// Outputs: the inputs this output reacts to within the same communication point.
    pub fn depends_on(mut self, inputs: &[&str]) -> Variable {
        self.dependencies = inputs.iter().map(|name| (*name).to_owned()).collect();
        self
    }

    /// The `initial` in force: the declared one or the default of FMI 2.0 §2.2.7
    /// (parameter → exact, calculatedParameter and output → calculated, input → none).
    pub fn effective_initial(&self) -> Option<Initial> {
        match self.causality {
            Causality::Input => None,
            Causality::Parameter => Some(self.initial.unwrap_or(Initial::Exact)),
            Causality::CalculatedParameter | Causality::Output => {
                Some(self.initial.unwrap_or(Initial::Calculated))
            }
        }
    }

    /// Whether a `start` attribute may and must be written (FMI 2.0 §2.2.7: required for
    /// inputs and for initial exact/approx, forbidden for initial calculated).
    pub fn needs_start(&self) -> bool {
        match self.effective_initial() {
            None => true,
            Some(Initial::Exact) | Some(Initial::Approx) => true,
            Some(Initial::Calculated) => false,
        }
    }

    pub fn is_real(&self) -> bool {
        matches!(self.kind, VariableKind::Real { .. })
    }

    /// `unit (display unit)` for tables of variables ("" without a unit).
    pub fn unit_label(&self) -> String {
        match &self.kind {
            VariableKind::Real {
                unit: Some(unit),
                display_unit,
                ..
            } => match display_unit {
                Some(display) => format!("{unit} ({display})"),
                None => (*unit).to_owned(),
            },
            _ => String::new(),
        }
    }

    /// The one check of a Real value for this variable (set calls and restored FMU states
    /// alike): finite and within `[min, max]`. `vr` names the variable in the message.
    pub fn check_real(&self, vr: impl std::fmt::Display, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!(
                "{} (value reference {vr}): {value} is not a finite number",
                self.name
            ));
        }
        match self.kind {
            VariableKind::Real { min, max, .. } => self.within(vr, value, min, max),
            _ => Err(format!(
                "{} (value reference {vr}) is not a Real",
                self.name
            )),
        }
    }

    /// The one check of an Integer value for this variable: within `[min, max]`.
    pub fn check_integer(&self, vr: impl std::fmt::Display, value: i32) -> Result<(), String> {
        match self.kind {
            VariableKind::Integer { min, max, .. } => self.within(vr, value, min, max),
            // FMI 2.0 §2.2.3: an enumeration takes only the values of its items.
            VariableKind::Enumeration { declared_type, .. } => declared_type
                .check(&format!("{} (value reference {vr})", self.name), value)
                .map(|_| ()),
            _ => Err(format!(
                "{} (value reference {vr}) is not an Integer",
                self.name
            )),
        }
    }

    fn within<T: PartialOrd + std::fmt::Display>(
        &self,
        vr: impl std::fmt::Display,
        value: T,
        min: Option<T>,
        max: Option<T>,
    ) -> Result<(), String> {
        let below = min.as_ref().is_some_and(|lower| value < *lower);
        let above = max.as_ref().is_some_and(|upper| value > *upper);
        if !(below || above) {
            return Ok(());
        }
        Err(format!(
            "{} (value reference {vr}): {value} is outside [{}, {}]",
            self.name,
            min.map_or("-inf".to_owned(), |v| v.to_string()),
            max.map_or("inf".to_owned(), |v| v.to_string())
        ))
    }

    /// The start value as modelDescription.xml writes it, if it writes one.
    pub fn start_text(&self) -> Option<String> {
        if !self.needs_start() {
            return None;
        }
        match &self.kind {
            VariableKind::Real { start, .. } => start.map(super::xml::format_real),
            VariableKind::Integer { start, .. } | VariableKind::Enumeration { start, .. } => {
                start.map(|v| v.to_string())
            }
            VariableKind::Boolean { start } => start.map(|v| v.to_string()),
        }
    }
}

/// A display unit: `display = factor · value + offset` (FMI 2.0 §2.2.2).
#[derive(Clone, Debug, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// SI base-unit exponents of a unit (FMI 2.0 `<BaseUnit>`). Only integer exponents exist in
/// the schema, so a unit such as N/m^1.5 has none.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BaseUnit {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
}

/// One `<Unit>`.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitDefinition {
    pub name: &'static str,
    pub base: Option<BaseUnit>,
    pub display_units: Vec<DisplayUnit>,
}

impl UnitDefinition {
    /// A unit with its SI base-unit exponents and its display units `(name, factor)`.
    pub fn new(
        name: &'static str,
        base: Option<BaseUnit>,
        display: &[(&'static str, f64)],
    ) -> UnitDefinition {
        UnitDefinition {
            name,
            base,
            display_units: display
                .iter()
                .map(|&(name, factor)| DisplayUnit {
                    name,
                    factor,
                    offset: 0.0,
                })
                .collect(),
        }
    }
}
