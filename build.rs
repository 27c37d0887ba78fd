//! Reads modelDescription/modelDescription.xml (the single source of truth for
//! the FMU interface) and generates the value-reference table and GUID used by
//! the Rust code, so the two cannot drift. It also checks what fmpy's validator
//! would reject later: unique value references, every output listed in
//! <ModelStructure>, and units declared.

use serde::Deserialize;
use std::collections::{BTreeSet, HashSet};
use std::fmt::Write as _;

#[derive(Deserialize)]
struct ModelDescription {
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "CoSimulation")]
    co_simulation: Interface,
    #[serde(rename = "UnitDefinitions")]
    units: UnitDefinitions,
    #[serde(rename = "ModelVariables")]
    variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    structure: ModelStructure,
}

#[derive(Deserialize)]
struct Interface {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: String,
}

#[derive(Deserialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    units: Vec<Named>,
}

#[derive(Deserialize)]
struct Named {
    #[serde(rename = "@name")]
    name: String,
}

#[derive(Deserialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    variables: Vec<ScalarVariable>,
}

#[derive(Deserialize)]
struct TypeElement {
    #[serde(rename = "@unit")]
    unit: Option<String>,
    #[serde(rename = "@start")]
    start: Option<String>,
    #[serde(rename = "@min")]
    min: Option<String>,
    #[serde(rename = "@max")]
    max: Option<String>,
    /// 1-based index of the state this variable is the derivative of.
    #[serde(rename = "@derivative")]
    derivative: Option<usize>,
}

#[derive(Deserialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@causality")]
    causality: String,
    #[serde(rename = "@variability")]
    variability: Option<String>,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "Real")]
    real: Option<TypeElement>,
    #[serde(rename = "Integer")]
    integer: Option<TypeElement>,
    #[serde(rename = "Boolean")]
    boolean: Option<TypeElement>,
    #[serde(rename = "String")]
    string: Option<TypeElement>,
}

#[derive(Deserialize)]
struct ModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Option<Unknowns>,
    #[serde(rename = "Derivatives")]
    derivatives: Option<Unknowns>,
}

#[derive(Deserialize)]
struct Unknowns {
    #[serde(rename = "Unknown", default)]
    unknowns: Vec<Unknown>,
}

#[derive(Deserialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
}

/// `left.probe_ux` → `LEFT_PROBE_UX`, `cover.E_p` → `COVER_E_P`; a one-letter
/// lower-case component keeps its case apart: `left.polyp.c` → `LEFT_POLYP_C_LOWER`
/// (beside `left.polyp.C` → `LEFT_POLYP_C`).
fn const_name(name: &str) -> String {
    name.split('.')
        .map(|part| {
            let upper: String = part
                .chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() {
                        c.to_ascii_uppercase()
                    } else {
                        '_'
                    }
                })
                .collect();
            if part.len() == 1 && part.chars().all(|c| c.is_ascii_lowercase()) {
                upper + "_LOWER"
            } else {
                upper
            }
        })
        .collect::<Vec<_>>()
        .join("_")
}

/// The generated items of one modelDescription: GUID, names, `vr`, `VARIABLES`.
fn generate(path: &str) -> String {
    println!("cargo:rerun-if-changed={path}");
    let xml = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("read {path}: {e}"));
    let md: ModelDescription =
        quick_xml::de::from_str(&xml).unwrap_or_else(|e| panic!("parse {path}: {e}"));

    let units: HashSet<&str> = md.units.units.iter().map(|u| u.name.as_str()).collect();
    let mut seen_vr = HashSet::new();
    let mut seen_name = HashSet::new();
    let mut outputs = BTreeSet::new();
    let mut table = String::new();
    let mut consts = String::new();
    for (i, v) in md.variables.variables.iter().enumerate() {
        let (ty, elem) = match (&v.real, &v.integer, &v.boolean, &v.string) {
            (Some(e), None, None, None) => ("Real", e),
            (None, Some(e), None, None) => ("Integer", e),
            (None, None, Some(e), None) => ("Boolean", e),
            (None, None, None, Some(e)) => ("String", e),
            _ => panic!("variable {} must have exactly one type element", v.name),
        };
        assert!(
            seen_vr.insert(v.value_reference),
            "value reference {} used twice",
            v.value_reference
        );
        assert!(
            seen_name.insert(v.name.clone()),
            "variable name {} used twice",
            v.name
        );
        if let Some(u) = &elem.unit {
            assert!(
                units.contains(u.as_str()),
                "unit {u} of {} is not in UnitDefinitions",
                v.name
            );
        }
        if v.causality == "output" {
            outputs.insert(i + 1);
        }
        if matches!(v.causality.as_str(), "input" | "parameter") {
            assert!(
                elem.start.is_some(),
                "{} ({}) needs a start value",
                v.name,
                v.causality
            );
        }
        let num = |s: &Option<String>| {
            s.as_ref().map(|x| {
                x.parse::<f64>()
                    .unwrap_or_else(|_| panic!("{}: {x} is not a number", v.name))
            })
        };
        let (min, max) = (num(&elem.min), num(&elem.max));
        if let (Some(lo), Some(hi)) = (min, max) {
            assert!(lo <= hi, "{}: min {lo} > max {hi}", v.name);
        }
        if ty == "Real" || ty == "Integer" {
            if let Some(start) = num(&elem.start) {
                assert!(
                    min.is_none_or(|lo| start >= lo) && max.is_none_or(|hi| start <= hi),
                    "{}: start {start} outside [{min:?}, {max:?}]",
                    v.name
                );
            }
        }
        let desc = v.description.clone().unwrap_or_default();
        assert!(!desc.is_empty(), "{} has no description", v.name);
        let _ = writeln!(
            consts,
            "    pub const {}: u32 = {};",
            const_name(&v.name),
            v.value_reference
        );
        let _ = writeln!(
            table,
            "    Variable {{ name: {:?}, vr: {}, ty: VarType::{ty}, causality: Causality::{}, variability: {:?}, start: {:?}, min: {:?}, max: {:?}, unit: {:?}, description: {:?} }},",
            v.name,
            v.value_reference,
            match v.causality.as_str() {
                "input" => "Input",
                "output" => "Output",
                "parameter" => "Parameter",
                "calculatedParameter" => "CalculatedParameter",
                "local" => "Local",
                other => panic!("causality {other} of {} is not supported", v.name),
            },
            v.variability.clone().unwrap_or_else(|| "continuous".into()),
            elem.start,
            min,
            max,
            elem.unit.clone().unwrap_or_default(),
            desc,
        );
    }
    // Model Exchange: the states in the order of <Derivatives>, and their derivatives.
    let vars = &md.variables.variables;
    let mut states = String::new();
    let mut derivatives = String::new();
    let mut declared = BTreeSet::new();
    for (i, v) in vars.iter().enumerate() {
        if v.real.as_ref().and_then(|r| r.derivative).is_some() {
            declared.insert(i + 1);
        }
    }
    let listed_derivatives: Vec<usize> = md
        .structure
        .derivatives
        .as_ref()
        .map(|d| d.unknowns.iter().map(|u| u.index).collect())
        .unwrap_or_default();
    assert_eq!(
        listed_derivatives.iter().copied().collect::<BTreeSet<_>>(),
        declared,
        "{path}: <ModelStructure><Derivatives> must list exactly the variables with a derivative attribute"
    );
    for &d in &listed_derivatives {
        let der = &vars[d - 1];
        let state = der
            .real
            .as_ref()
            .and_then(|r| r.derivative)
            .expect("declared");
        let _ = write!(states, "{}, ", vars[state - 1].value_reference);
        let _ = write!(derivatives, "{}, ", der.value_reference);
    }
    let listed: BTreeSet<usize> = md
        .structure
        .outputs
        .map(|o| o.unknowns.iter().map(|u| u.index).collect())
        .unwrap_or_default();
    assert_eq!(
        listed, outputs,
        "{path}: <ModelStructure><Outputs> must list exactly the outputs (1-based indices)"
    );

    let mut out = String::new();
    let _ = writeln!(
        out,
        "/// GUID of the modelDescription; fmi2Instantiate finds the model by it."
    );
    let _ = writeln!(out, "pub const GUID: &str = {:?};", md.guid);
    let _ = writeln!(out, "pub const MODEL_NAME: &str = {:?};", md.model_name);
    let _ = writeln!(out, "/// The shared library's file name inside the FMU.");
    let _ = writeln!(
        out,
        "pub const MODEL_IDENTIFIER: &str = {:?};",
        md.co_simulation.model_identifier
    );
    let _ = writeln!(
        out,
        "/// The XML packaged into the FMU, byte for byte the source file.\npub const XML: &str = include_str!(concat!(env!(\"CARGO_MANIFEST_DIR\"), \"/{path}\"));"
    );
    let _ = writeln!(
        out,
        "/// Value references, named after the variables.\npub mod vr {{\n{consts}}}"
    );
    let _ = writeln!(
        out,
        "/// Model Exchange: value references of the continuous states, in the order of\n/// <Derivatives>, and of their derivatives (empty without Model Exchange).\npub const STATES: &[u32] = &[{states}];\npub const DERIVATIVES: &[u32] = &[{derivatives}];"
    );
    let _ = writeln!(
        out,
        "/// Every variable of the modelDescription, in document order."
    );
    let _ = writeln!(out, "pub static VARIABLES: &[Variable] = &[\n{table}];");
    out
}

fn main() {
    let mut out = generate("modelDescription/modelDescription.xml");
    for (module, path) in [
        ("vocal_tract", "modelDescription/VocalTract.xml"),
        ("lungs", "modelDescription/Lungs.xml"),
    ] {
        let items = generate(path);
        let _ = writeln!(out, "pub mod {module} {{\n    use super::*;\n{items}}}");
    }
    let dest =
        std::path::Path::new(&std::env::var("OUT_DIR").unwrap()).join("model_description.rs");
    std::fs::write(dest, out).expect("write generated table");
}
