//! The values of a model's variables addressed by value reference, checked
//! against its modelDescription table (causality, fixed parameters after
//! initialization, `min`/`max`): what the small airway models use instead of
//! hand-written parameter structs.

use crate::model_description::{Causality, VarType, Variable};

#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    Str(String),
}

impl Value {
    /// The XML start value of `v`, typed (None if it has none).
    pub fn start_of(v: &Variable) -> Option<Value> {
        let start = v.start?;
        Some(match v.ty {
            VarType::Real => Value::Real(start.parse().expect("numeric start")),
            VarType::Integer => Value::Integer(start.parse().expect("integer start")),
            VarType::Boolean => Value::Boolean(start == "true" || start == "1"),
            VarType::String => Value::Str(start.to_string()),
        })
    }
}

#[derive(Debug, Clone)]
pub struct VarStore {
    vars: &'static [Variable],
    /// The value of each settable variable (inputs and parameters), by table index.
    values: Vec<Option<Value>>,
}

impl VarStore {
    /// Inputs and parameters at their XML start values.
    pub fn new(vars: &'static [Variable]) -> Self {
        let values = vars.iter().map(Value::start_of).collect();
        Self { vars, values }
    }

    fn index(&self, vr: u32, ty: VarType) -> Result<usize, String> {
        self.vars
            .iter()
            .position(|v| v.vr == vr && v.ty == ty)
            .ok_or_else(|| format!("value reference {vr} is not a {ty:?} variable"))
    }

    /// Checks that variable `i` may be set now.
    fn settable(&self, i: usize, initialized: bool) -> Result<(), String> {
        let v = &self.vars[i];
        match v.causality {
            Causality::Input => Ok(()),
            Causality::Parameter if !initialized || v.variability == "tunable" => Ok(()),
            Causality::Parameter => Err(format!(
                "{} is a fixed parameter; it cannot change after initialization",
                v.name
            )),
            _ => Err(format!("{} ({:?}) cannot be set", v.name, v.causality)),
        }
    }

    pub fn set(&mut self, vr: u32, value: Value, initialized: bool) -> Result<(), String> {
        let ty = match value {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
            Value::Str(_) => VarType::String,
        };
        let i = self.index(vr, ty)?;
        self.settable(i, initialized)?;
        match value {
            Value::Real(x) => self.vars[i].check_range(x)?,
            Value::Integer(x) => self.vars[i].check_range(x as f64)?,
            _ => {}
        }
        self.values[i] = Some(value);
        Ok(())
    }

    fn get(&self, vr: u32, ty: VarType) -> Option<&Value> {
        let i = self.index(vr, ty).ok()?;
        self.values[i].as_ref()
    }

    pub fn real(&self, vr: u32) -> f64 {
        match self.get(vr, VarType::Real) {
            Some(Value::Real(x)) => *x,
            _ => panic!("value reference {vr} is not a stored Real"),
        }
    }

    pub fn integer(&self, vr: u32) -> i32 {
        match self.get(vr, VarType::Integer) {
            Some(Value::Integer(x)) => *x,
            _ => panic!("value reference {vr} is not a stored Integer"),
        }
    }

    pub fn boolean(&self, vr: u32) -> bool {
        match self.get(vr, VarType::Boolean) {
            Some(Value::Boolean(x)) => *x,
            _ => panic!("value reference {vr} is not a stored Boolean"),
        }
    }

    pub fn string(&self, vr: u32) -> &str {
        match self.get(vr, VarType::String) {
            Some(Value::Str(x)) => x,
            _ => panic!("value reference {vr} is not a stored String"),
        }
    }

    /// Every stored value (inputs and parameters) with its value reference.
    pub fn stored(&self) -> Vec<(u32, Value)> {
        self.vars
            .iter()
            .zip(&self.values)
            .filter_map(|(v, x)| x.clone().map(|x| (v.vr, x)))
            .collect()
    }

    /// The stored value of a settable variable, if `vr` is one of type `ty`.
    pub fn try_get(&self, vr: u32, ty: VarType) -> Option<Value> {
        self.get(vr, ty).cloned()
    }
}
