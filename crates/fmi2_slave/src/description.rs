//! modelDescription.xml from a [`ModelDescription`], written with quick-xml in the element order of
//! the FMI 2.0 XSD (docs/FMI_NOTES.md, "modelDescription.xml"): UnitDefinitions, LogCategories,
//! DefaultExperiment, ModelVariables, ModelStructure; empty lists omitted.

use crate::model::{Causality, Initial, ModelDescription, Value};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

/// Format a Real so that it parses back to the same f64 (shortest round-trip form).
pub fn fmt_real(x: f64) -> String {
    let s = format!("{x:?}");
    // Debug prints "1.0", "1e-5", "-0.25": all valid xs:double.
    s
}

fn value_text(v: &Value) -> String {
    match v {
        Value::Real(x) => fmt_real(*x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::String(s) => s.clone(),
    }
}

/// The FMI version an FMU is packed for: one shared library serves both, the
/// modelDescription.xml and the binaries folder differ.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FmiVersion {
    /// FMI 2.0 Co-Simulation (scalar variables `name[i]`).
    #[default]
    V2,
    /// FMI 3.0 Co-Simulation (array variables, [`crate::fmi3`]).
    V3,
}

impl FmiVersion {
    /// The modelDescription.xml of `d` in this version.
    pub fn model_description(self, d: &ModelDescription) -> Result<String, crate::ModelError> {
        match self {
            FmiVersion::V2 => Ok(to_xml(d)),
            FmiVersion::V3 => crate::fmi3::xml::to_xml(d),
        }
    }

    /// The folder under `binaries/` of a 64-bit Linux library (FMI 2.0: `linux64`, FMI 3.0 the
    /// platform tuple `x86_64-linux`).
    pub fn linux_binaries(self) -> &'static str {
        match self {
            FmiVersion::V2 => "linux64",
            FmiVersion::V3 => "x86_64-linux",
        }
    }

    /// The `fmiVersion` attribute.
    pub fn attribute(self) -> &'static str {
        match self {
            FmiVersion::V2 => "2.0",
            FmiVersion::V3 => "3.0",
        }
    }
}

/// Write the modelDescription.xml text. `generation_date` is left out on purpose so that the golden
/// files in `crates/master/tests/golden/modelDescription/` are reproducible byte for byte.
pub fn to_xml(d: &ModelDescription) -> String {
    to_xml_with_guid(d, &d.guid())
}

/// [`to_xml`] with the given `guid` attribute ([`ModelDescription::guid`] hashes the text written
/// with an empty one).
pub fn to_xml_with_guid(d: &ModelDescription, guid: &str) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let io = |r: std::io::Result<()>| r.expect("writing to a Vec cannot fail");
    io(w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))));

    let mut root = BytesStart::new("fmiModelDescription");
    root.push_attribute(("fmiVersion", "2.0"));
    root.push_attribute(("modelName", d.model_name.as_str()));
    root.push_attribute(("guid", guid));
    root.push_attribute(("description", d.description.as_str()));
    root.push_attribute(("generationTool", d.generation_tool.as_str()));
    root.push_attribute(("version", d.version.as_str()));
    root.push_attribute(("variableNamingConvention", "structured"));
    root.push_attribute(("numberOfEventIndicators", "0"));
    io(w.write_event(Event::Start(root)));

    let mut cs = BytesStart::new("CoSimulation");
    cs.push_attribute(("modelIdentifier", d.model_identifier.as_str()));
    cs.push_attribute(("needsExecutionTool", "false"));
    cs.push_attribute(("canHandleVariableCommunicationStepSize", "true"));
    cs.push_attribute((
        "canInterpolateInputs",
        if d.can_interpolate_inputs {
            "true"
        } else {
            "false"
        },
    ));
    cs.push_attribute(("maxOutputDerivativeOrder", "0"));
    cs.push_attribute(("canRunAsynchronuously", "false"));
    cs.push_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"));
    cs.push_attribute(("canNotUseMemoryManagementFunctions", "true"));
    cs.push_attribute(("canGetAndSetFMUstate", "true"));
    cs.push_attribute(("canSerializeFMUstate", "true"));
    cs.push_attribute((
        "providesDirectionalDerivative",
        if d.provides_directional_derivative {
            "true"
        } else {
            "false"
        },
    ));
    io(w.write_event(Event::Empty(cs)));

    write_units_categories_experiment(&mut w, d);

    io(w.write_event(Event::Start(BytesStart::new("ModelVariables"))));
    for (i, v) in d.variables.iter().enumerate() {
        io(
            w.write_event(Event::Comment(quick_xml::events::BytesText::new(&format!(
                " index {} ",
                i + 1
            )))),
        );
        let mut sv = BytesStart::new("ScalarVariable");
        sv.push_attribute(("name", v.name.as_str()));
        let vr = v.vr.to_string();
        sv.push_attribute(("valueReference", vr.as_str()));
        if !v.description.is_empty() {
            sv.push_attribute(("description", v.description.as_str()));
        }
        sv.push_attribute(("causality", v.causality.xml_name()));
        sv.push_attribute(("variability", v.variability.xml_name()));
        if let Some(init) = v.written_initial() {
            sv.push_attribute(("initial", init.xml_name()));
        }
        io(w.write_event(Event::Start(sv)));
        let mut ty = BytesStart::new(v.ty.xml_name());
        if let Some(u) = &v.unit {
            ty.push_attribute(("unit", u.as_str()));
        }
        if let Some(s) = &v.start {
            let t = value_text(s);
            ty.push_attribute(("start", t.as_str()));
        }
        io(w.write_event(Event::Empty(ty)));
        io(w.write_event(Event::End(BytesEnd::new("ScalarVariable"))));
    }
    io(w.write_event(Event::End(BytesEnd::new("ModelVariables"))));

    io(w.write_event(Event::Start(BytesStart::new("ModelStructure"))));
    let index_of = |vr: u32, ty| {
        d.variables
            .iter()
            .position(|v| v.vr == vr && v.ty == ty)
            .map(|i| i + 1)
    };
    let outputs: Vec<usize> = d
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i)
        .collect();
    if !outputs.is_empty() {
        io(w.write_event(Event::Start(BytesStart::new("Outputs"))));
        for &i in &outputs {
            let v = &d.variables[i];
            let mut u = BytesStart::new("Unknown");
            let idx = (i + 1).to_string();
            u.push_attribute(("index", idx.as_str()));
            if let Some(deps) = &v.dependencies {
                let list: Vec<String> = deps
                    .iter()
                    .filter_map(|&vr| index_of(vr, crate::model::VarType::Real))
                    .map(|k| k.to_string())
                    .collect();
                let s = list.join(" ");
                u.push_attribute(("dependencies", s.as_str()));
            }
            io(w.write_event(Event::Empty(u)));
        }
        io(w.write_event(Event::End(BytesEnd::new("Outputs"))));
    }
    let initial_unknowns: Vec<usize> = d
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            (v.causality == Causality::Output
                && matches!(v.initial, Some(Initial::Calculated) | Some(Initial::Approx)))
                || v.causality == Causality::CalculatedParameter
        })
        .map(|(i, _)| i)
        .collect();
    if !initial_unknowns.is_empty() {
        io(w.write_event(Event::Start(BytesStart::new("InitialUnknowns"))));
        for &i in &initial_unknowns {
            let mut u = BytesStart::new("Unknown");
            let idx = (i + 1).to_string();
            u.push_attribute(("index", idx.as_str()));
            io(w.write_event(Event::Empty(u)));
        }
        io(w.write_event(Event::End(BytesEnd::new("InitialUnknowns"))));
    }
    io(w.write_event(Event::End(BytesEnd::new("ModelStructure"))));
    io(w.write_event(Event::End(BytesEnd::new("fmiModelDescription"))));
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    s
}

/// UnitDefinitions, LogCategories and DefaultExperiment, which FMI 2.0 and 3.0 write alike (in
/// this order, between the interface element and ModelVariables); also used by
/// [`crate::fmi3::xml`].
pub(crate) fn write_units_categories_experiment(w: &mut Writer<Vec<u8>>, d: &ModelDescription) {
    let io = |r: std::io::Result<()>| r.expect("writing to a Vec cannot fail");
    let units = d.units();
    if !units.is_empty() {
        io(w.write_event(Event::Start(BytesStart::new("UnitDefinitions"))));
        for u in &units {
            let mut e = BytesStart::new("Unit");
            e.push_attribute(("name", u.name.as_str()));
            io(w.write_event(Event::Empty(e)));
        }
        io(w.write_event(Event::End(BytesEnd::new("UnitDefinitions"))));
    }

    io(w.write_event(Event::Start(BytesStart::new("LogCategories"))));
    for (name, desc) in d.all_log_categories() {
        let mut e = BytesStart::new("Category");
        e.push_attribute(("name", name.as_str()));
        e.push_attribute(("description", desc.as_str()));
        io(w.write_event(Event::Empty(e)));
    }
    io(w.write_event(Event::End(BytesEnd::new("LogCategories"))));

    let de = &d.default_experiment;
    let mut e = BytesStart::new("DefaultExperiment");
    let (a, b, c) = (
        fmt_real(de.start_time),
        fmt_real(de.stop_time),
        fmt_real(de.step_size),
    );
    e.push_attribute(("startTime", a.as_str()));
    e.push_attribute(("stopTime", b.as_str()));
    if let Some(tol) = de.tolerance {
        let t = fmt_real(tol);
        e.push_attribute(("tolerance", t.as_str()));
    }
    e.push_attribute(("stepSize", c.as_str()));
    io(w.write_event(Event::Empty(e)));
}
