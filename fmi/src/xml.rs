//! Generation of `modelDescription.xml` (FMI 2.0, co-simulation) from a [`ModelInfo`].

use crate::description::ModelInfo;
use crate::guid::{fnv1a_128, format_guid};
use crate::units::Quantity;
use crate::variable::{Causality, Dependencies, Initial, Value, Variability, Variable};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use std::collections::BTreeMap;

/// Log categories every railfmu FMU declares (`fmi2SetDebugLogging`).
pub const LOG_CATEGORIES: [(&str, &str); 6] = [
    ("logEvents", "Events: initialization, terminations, discarded steps, state restores"),
    ("logStatusWarning", "Messages with status fmi2Warning"),
    ("logStatusDiscard", "Messages with status fmi2Discard"),
    ("logStatusError", "Messages with status fmi2Error (always logged)"),
    ("logStatusFatal", "Messages with status fmi2Fatal (always logged)"),
    ("logAll", "All messages, including every FMI call"),
];

const GENERATION_TOOL: &str = concat!("railfmu ", env!("CARGO_PKG_VERSION"));

/// `generationDateAndTime`: the release date of the generator's version, not the
/// time of the build. A build time would change the description, and with it the
/// GUID (a hash of the description), at every build, so that the committed
/// modelDescription/ would always be stale and two builds of the same source would
/// be different FMUs (reproducible builds, the idea behind SOURCE_DATE_EPOCH). The
/// test `release_date_follows_the_version` makes a version change update it.
const RELEASE: (&str, &str) = ("0.1.0", "2026-12-22T00:00:00Z");

fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// Formats a real so that it reads back to the same `f64`.
pub fn fmt_real(x: f64) -> String {
    let s = format!("{x:?}");
    s.strip_suffix(".0").map(str::to_owned).unwrap_or(s)
}

fn quantities(info: &ModelInfo) -> Vec<Quantity> {
    let mut q: Vec<Quantity> = info.variables.iter().filter_map(|v| v.quantity).collect();
    q.sort();
    q.dedup();
    q
}

/// The GUID of a model: a hash of its description with an empty GUID attribute.
pub fn guid(info: &ModelInfo) -> String {
    format_guid(fnv1a_128(render(info, "").as_bytes()))
}

/// The complete modelDescription.xml.
pub fn model_description(info: &ModelInfo) -> String {
    render(info, &guid(info))
}

fn dependency_list(deps: &[u32]) -> (String, String) {
    let mut idx: Vec<u32> = deps.iter().map(|vr| vr + 1).collect();
    idx.sort();
    idx.dedup();
    let list = idx.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(" ");
    let kinds = idx.iter().map(|_| "dependent").collect::<Vec<_>>().join(" ");
    (list, kinds)
}

fn render(info: &ModelInfo, guid: &str) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let mut emit = |e: Event| w.write_event(e).expect("writing XML to memory cannot fail");

    emit(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
    let mut root = BytesStart::new("fmiModelDescription");
    root.push_attribute(("fmiVersion", "2.0"));
    root.push_attribute(("modelName", info.identifier));
    root.push_attribute(("guid", guid));
    root.push_attribute(("description", info.description));
    root.push_attribute(("author", info.author));
    root.push_attribute(("version", info.version));
    root.push_attribute(("generationTool", GENERATION_TOOL));
    root.push_attribute(("generationDateAndTime", RELEASE.1));
    root.push_attribute(("variableNamingConvention", "structured"));
    root.push_attribute(("numberOfEventIndicators", "0"));
    emit(Event::Start(root));

    let mut cs = BytesStart::new("CoSimulation");
    let flag = |b: bool| if b { "true" } else { "false" };
    let caps = info.capabilities;
    for (k, v) in [
        ("modelIdentifier", info.identifier),
        ("needsExecutionTool", "false"),
        ("canHandleVariableCommunicationStepSize", flag(caps.variable_step_size)),
        ("canInterpolateInputs", "false"),
        ("maxOutputDerivativeOrder", "0"),
        ("canRunAsynchronuously", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", flag(caps.get_set_state)),
        ("canSerializeFMUstate", flag(caps.serialize_state)),
        ("providesDirectionalDerivative", "false"),
    ] {
        cs.push_attribute((k, v));
    }
    emit(Event::Empty(cs));

    // Units: one per distinct SI unit, with the union of its display units.
    let qs = quantities(info);
    let mut units: BTreeMap<&str, (crate::units::Unit, Vec<crate::units::DisplayUnit>)> = BTreeMap::new();
    for q in &qs {
        let u = q.unit();
        let entry = units.entry(u.name).or_insert((u, Vec::new()));
        for d in u.display {
            if !entry.1.iter().any(|e| e.name == d.name) {
                entry.1.push(*d);
            }
        }
    }
    emit(Event::Start(BytesStart::new("UnitDefinitions")));
    for (name, (u, displays)) in &units {
        let mut ue = BytesStart::new("Unit");
        ue.push_attribute(("name", *name));
        emit(Event::Start(ue));
        let mut be = BytesStart::new("BaseUnit");
        for (k, e) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)] {
            if e != 0 {
                be.push_attribute((k, e.to_string().as_str()));
            }
        }
        emit(Event::Empty(be));
        for d in displays {
            let mut de = BytesStart::new("DisplayUnit");
            de.push_attribute(("name", d.name));
            de.push_attribute(("factor", fmt_real(d.factor).as_str()));
            if d.offset != 0.0 {
                de.push_attribute(("offset", fmt_real(d.offset).as_str()));
            }
            emit(Event::Empty(de));
        }
        emit(Event::End(BytesEnd::new("Unit")));
    }
    emit(Event::End(BytesEnd::new("UnitDefinitions")));

    emit(Event::Start(BytesStart::new("TypeDefinitions")));
    for q in &qs {
        let mut st = BytesStart::new("SimpleType");
        st.push_attribute(("name", q.name()));
        emit(Event::Start(st));
        let mut re = BytesStart::new("Real");
        re.push_attribute(("quantity", q.name()));
        re.push_attribute(("unit", q.unit().name));
        if let Some(d) = q.display_unit() {
            re.push_attribute(("displayUnit", d));
        }
        emit(Event::Empty(re));
        emit(Event::End(BytesEnd::new("SimpleType")));
    }
    emit(Event::End(BytesEnd::new("TypeDefinitions")));

    emit(Event::Start(BytesStart::new("LogCategories")));
    for (name, desc) in LOG_CATEGORIES {
        let mut c = BytesStart::new("Category");
        c.push_attribute(("name", name));
        c.push_attribute(("description", desc));
        emit(Event::Empty(c));
    }
    emit(Event::End(BytesEnd::new("LogCategories")));

    let de = &info.default_experiment;
    let mut dx = BytesStart::new("DefaultExperiment");
    dx.push_attribute(("startTime", fmt_real(de.start_time).as_str()));
    dx.push_attribute(("stopTime", fmt_real(de.stop_time).as_str()));
    dx.push_attribute(("tolerance", fmt_real(de.tolerance).as_str()));
    dx.push_attribute(("stepSize", fmt_real(de.step_size).as_str()));
    emit(Event::Empty(dx));

    emit(Event::Start(BytesStart::new("ModelVariables")));
    for (i, v) in info.variables.iter().enumerate() {
        emit(Event::Comment(quick_xml::events::BytesText::new(&format!(" index {} ", i + 1))));
        scalar_variable(&mut emit, v);
    }
    emit(Event::End(BytesEnd::new("ModelVariables")));

    emit(Event::Start(BytesStart::new("ModelStructure")));
    let outputs: Vec<(usize, &Variable)> = info.variables.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect();
    if !outputs.is_empty() {
        emit(Event::Start(BytesStart::new("Outputs")));
        for (i, v) in &outputs {
            unknown(&mut emit, *i, &v.output_dependencies);
        }
        emit(Event::End(BytesEnd::new("Outputs")));
    }
    // FMI 2.0 §2.2.8: outputs with initial approx/calculated and all calculated
    // parameters, in ascending index order.
    let initial: Vec<(usize, &Variable)> = info
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::CalculatedParameter || (v.causality == Causality::Output && v.initial() != Some(Initial::Exact)))
        .collect();
    if !initial.is_empty() {
        emit(Event::Start(BytesStart::new("InitialUnknowns")));
        for (i, v) in &initial {
            unknown(&mut emit, *i, &v.initial_dependencies);
        }
        emit(Event::End(BytesEnd::new("InitialUnknowns")));
    }
    emit(Event::End(BytesEnd::new("ModelStructure")));
    emit(Event::End(BytesEnd::new("fmiModelDescription")));

    let mut s = String::from_utf8(w.into_inner()).expect("XML is UTF-8");
    s.push('\n');
    s
}

fn unknown(emit: &mut impl FnMut(Event), index: usize, deps: &Dependencies) {
    let mut u = BytesStart::new("Unknown");
    u.push_attribute(("index", (index + 1).to_string().as_str()));
    if let Dependencies::On(list) = deps {
        let (l, k) = dependency_list(list);
        u.push_attribute(("dependencies", l.as_str()));
        u.push_attribute(("dependenciesKind", k.as_str()));
    }
    emit(Event::Empty(u));
}

fn scalar_variable(emit: &mut impl FnMut(Event), v: &Variable) {
    let mut sv = BytesStart::new("ScalarVariable");
    sv.push_attribute(("name", v.name.as_str()));
    sv.push_attribute(("valueReference", v.value_reference.to_string().as_str()));
    if !v.description.is_empty() {
        sv.push_attribute(("description", v.description));
    }
    sv.push_attribute(("causality", causality_name(v.causality)));
    sv.push_attribute(("variability", variability_name(v.variability)));
    if let Some(i) = v.initial() {
        sv.push_attribute(("initial", initial_name(i)));
    }
    emit(Event::Start(sv));
    let (tag, start) = match &v.start {
        Value::Real(x) => ("Real", fmt_real(*x)),
        Value::Integer(x) => ("Integer", x.to_string()),
        Value::Boolean(x) => ("Boolean", x.to_string()),
        Value::String(x) => ("String", x.clone()),
    };
    let mut t = BytesStart::new(tag);
    if let Some(q) = v.quantity {
        t.push_attribute(("declaredType", q.name()));
        t.push_attribute(("unit", q.unit().name));
        if let Some(d) = q.display_unit() {
            t.push_attribute(("displayUnit", d));
        }
    }
    if let Some(m) = v.min {
        t.push_attribute(("min", fmt_real(m).as_str()));
    }
    if let Some(m) = v.max {
        t.push_attribute(("max", fmt_real(m).as_str()));
    }
    if v.has_start() {
        t.push_attribute(("start", start.as_str()));
    }
    emit(Event::Empty(t));
    emit(Event::End(BytesEnd::new("ScalarVariable")));
}

#[cfg(test)]
mod tests {
    use super::{fmt_real, model_description};
    use crate::description::{Capabilities, DefaultExperiment, ModelInfo};
    use crate::variable::Variable;

    /// Each model's capability flags reach its modelDescription.
    #[test]
    fn capabilities_are_declared_per_model() {
        let info = |capabilities| ModelInfo {
            identifier: "M",
            description: "",
            version: "0",
            author: "",
            variables: vec![Variable::real(0u32, "x", 0.0).output()],
            default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, tolerance: 1e-6, step_size: 1e-3 },
            documentation: "",
            resources: vec![],
            capabilities,
        };
        let all = model_description(&info(Capabilities::default()));
        assert!(all.contains(r#"canHandleVariableCommunicationStepSize="true""#) && all.contains(r#"canGetAndSetFMUstate="true""#));
        let none = model_description(&info(Capabilities { variable_step_size: false, get_set_state: false, serialize_state: false }));
        for flag in ["canHandleVariableCommunicationStepSize", "canGetAndSetFMUstate", "canSerializeFMUstate"] {
            assert!(none.contains(&format!(r#"{flag}="false""#)), "{flag}");
        }
    }

    #[test]
    fn release_date_follows_the_version() {
        assert_eq!(super::RELEASE.0, env!("CARGO_PKG_VERSION"), "a new version needs its release date in RELEASE");
        let d = super::RELEASE.1.as_bytes();
        // xs:dateTime in UTC: YYYY-MM-DDThh:mm:ssZ.
        assert!(d.len() == 20 && d[4] == b'-' && d[7] == b'-' && d[10] == b'T' && d[19] == b'Z', "{}", super::RELEASE.1);
    }

    #[test]
    fn reals_round_trip() {
        for x in [0.0, 1.0, 0.05, 31391000.0, 2.1e11, 1e-6, -0.75, 1.0 / 3.0] {
            assert_eq!(fmt_real(x).parse::<f64>().unwrap(), x);
        }
    }
}
