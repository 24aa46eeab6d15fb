//! Declaration of a model's variables: the one source of the modelDescription,
//! of value-reference dispatch and of start values.

use crate::units::Quantity;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// A value of one of the four FMI 2.0 base types.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Real(_) => "Real",
            Value::Integer(_) => "Integer",
            Value::Boolean(_) => "Boolean",
            Value::String(_) => "String",
        }
    }
}

/// What an output (or initial unknown) depends on directly, by value reference.
#[derive(Clone, Debug, PartialEq)]
pub enum Dependencies {
    /// The standard's default: depends on all knowns (attribute omitted).
    All,
    /// Exactly these knowns (an empty list means: on none of them, only on the state).
    On(Vec<u32>),
}

/// One scalar variable.
#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    /// Initial value of the variable (for outputs: the type's zero, not written).
    pub start: Value,
    pub quantity: Option<Quantity>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Direct dependencies of an output on inputs at a communication point.
    pub output_dependencies: Dependencies,
    /// Dependencies of an initial unknown on the knowns of Initialization Mode.
    pub initial_dependencies: Dependencies,
}

impl Variable {
    fn new(vr: impl Into<u32>, name: impl Into<String>, start: Value) -> Self {
        Variable {
            name: name.into(),
            value_reference: vr.into(),
            description: "",
            causality: Causality::Local,
            variability: Variability::Continuous,
            start,
            quantity: None,
            min: None,
            max: None,
            output_dependencies: Dependencies::All,
            initial_dependencies: Dependencies::All,
        }
    }

    pub fn real(vr: impl Into<u32>, name: impl Into<String>, start: f64) -> Self {
        Self::new(vr, name, Value::Real(start))
    }
    pub fn integer(vr: impl Into<u32>, name: impl Into<String>, start: i32) -> Self {
        Self::new(vr, name, Value::Integer(start))
    }
    pub fn boolean(vr: impl Into<u32>, name: impl Into<String>, start: bool) -> Self {
        Self::new(vr, name, Value::Boolean(start))
    }
    pub fn string(vr: impl Into<u32>, name: impl Into<String>, start: &str) -> Self {
        Self::new(vr, name, Value::String(start.to_owned()))
    }

    /// A fixed parameter (set before initialization, constant afterwards).
    pub fn parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self
    }
    /// A parameter that may also be changed between communication steps.
    pub fn tunable(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Tunable;
        self
    }
    /// A value the model computes from the parameters during initialization.
    pub fn calculated_parameter(mut self) -> Self {
        self.causality = Causality::CalculatedParameter;
        self.variability = Variability::Fixed;
        self
    }
    pub fn input(mut self) -> Self {
        self.causality = Causality::Input;
        self.variability = self.time_varying();
        self
    }
    pub fn output(mut self) -> Self {
        self.causality = Causality::Output;
        self.variability = self.time_varying();
        self
    }
    /// Only Reals may be continuous (FMI 2.0 §2.2.7); other types change discretely.
    fn time_varying(&self) -> Variability {
        if matches!(self.start, Value::Real(_)) {
            Variability::Continuous
        } else {
            Variability::Discrete
        }
    }
    pub fn describe(mut self, text: &'static str) -> Self {
        self.description = text;
        self
    }
    pub fn quantity(mut self, q: Quantity) -> Self {
        self.quantity = Some(q);
        self
    }
    pub fn min(mut self, v: f64) -> Self {
        self.min = Some(v);
        self
    }
    pub fn max(mut self, v: f64) -> Self {
        self.max = Some(v);
        self
    }
    /// Direct feed-through: the output depends on these inputs at the same instant.
    pub fn depends_on<V: Into<u32> + Copy>(mut self, inputs: &[V]) -> Self {
        self.output_dependencies = Dependencies::On(inputs.iter().map(|&v| v.into()).collect());
        self
    }
    /// In Initialization Mode the unknown depends on exactly these knowns.
    pub fn initially_depends_on<V: Into<u32> + Copy>(mut self, knowns: &[V]) -> Self {
        self.initial_dependencies = Dependencies::On(knowns.iter().map(|&v| v.into()).collect());
        self
    }

    /// The `initial` attribute the standard implies for this causality/variability.
    pub fn initial(&self) -> Option<Initial> {
        match self.causality {
            Causality::Parameter => Some(Initial::Exact),
            Causality::CalculatedParameter | Causality::Output => Some(Initial::Calculated),
            Causality::Input => None,
            Causality::Local => Some(Initial::Calculated),
        }
    }

    /// Whether the variable has a start value in the modelDescription.
    pub fn has_start(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }

    /// Checks a value against the variable's type and declared range.
    pub fn check(&self, value: &Value) -> Result<(), String> {
        if std::mem::discriminant(value) != std::mem::discriminant(&self.start) {
            return Err(format!("variable '{}' is of type {}, not {}", self.name, self.start.type_name(), value.type_name()));
        }
        if let Value::Integer(i) = value {
            let x = *i as f64;
            if self.min.is_some_and(|m| x < m) || self.max.is_some_and(|m| x > m) {
                let bound = |b: Option<f64>| b.map_or("-".to_string(), |b| b.to_string());
                return Err(format!("'{}' = {} lies outside its range [{}, {}]", self.name, i, bound(self.min), bound(self.max)));
            }
        }
        if let Value::Real(x) = value {
            let unit = self.quantity.map(|q| q.unit().name).unwrap_or("");
            if !x.is_finite() {
                return Err(format!("'{}' = {} is not a finite number", self.name, x));
            }
            if let Some(min) = self.min {
                if *x < min {
                    return Err(format!("'{}' = {} {} is below its minimum {} {}", self.name, x, unit, min, unit));
                }
            }
            if let Some(max) = self.max {
                if *x > max {
                    return Err(format!("'{}' = {} {} is above its maximum {} {}", self.name, x, unit, max, unit));
                }
            }
        }
        Ok(())
    }
}

/// A model's variable list under construction: each variable takes the next value
/// reference, so that repeated parts are declared once in a loop with their index in
/// the name (`wheelset[2].left.N`) and the model keeps the references it was given.
#[derive(Clone, Debug, Default)]
pub struct Declarations {
    vars: Vec<Variable>,
}

impl Declarations {
    /// Adds the variable that `make` builds for the next value reference; returns it.
    pub fn add(&mut self, make: impl FnOnce(u32) -> Variable) -> u32 {
        let vr = self.vars.len() as u32;
        self.vars.push(make(vr));
        vr
    }

    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    pub fn into_variables(self) -> Vec<Variable> {
        self.vars
    }
}
