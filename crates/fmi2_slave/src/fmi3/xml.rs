//! The FMI 3.0 modelDescription.xml of a [`ModelDescription`], from the same description as the
//! FMI 2.0 one ([`crate::description`]) through the [`View`]: element order of the FMI 3.0 XSD
//! (CoSimulation, UnitDefinitions, LogCategories, DefaultExperiment, ModelVariables,
//! ModelStructure), array variables with their `<Dimension>`, the sizes as structural
//! parameters, `time` as the independent variable.

use super::view::{Dim, Kind, View};
use crate::description::fmt_real;
use crate::model::{Causality, Initial, ModelDescription, ModelError, Value};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;

fn value_text(v: &Value) -> String {
    match v {
        Value::Real(x) => fmt_real(*x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::String(s) => s.clone(),
    }
}

fn flag(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

/// Write the FMI 3.0 modelDescription.xml text; its `instantiationToken` is the FMI 2.0 GUID
/// ([`ModelDescription::guid`]: the hash of the description and of the embedded scene, from
/// which this text is made).
pub fn to_xml(d: &ModelDescription) -> Result<String, ModelError> {
    let view = View::new(d)?;
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let io = |r: std::io::Result<()>| r.expect("writing to a Vec cannot fail");
    io(w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))));

    let guid = d.guid();
    let mut root = BytesStart::new("fmiModelDescription");
    root.push_attribute(("fmiVersion", "3.0"));
    root.push_attribute(("modelName", d.model_name.as_str()));
    root.push_attribute(("instantiationToken", guid.as_str()));
    root.push_attribute(("description", d.description.as_str()));
    root.push_attribute(("generationTool", d.generation_tool.as_str()));
    root.push_attribute(("version", d.version.as_str()));
    root.push_attribute(("variableNamingConvention", "structured"));
    io(w.write_event(Event::Start(root)));

    let mut cs = BytesStart::new("CoSimulation");
    cs.push_attribute(("modelIdentifier", d.model_identifier.as_str()));
    cs.push_attribute(("needsExecutionTool", "false"));
    cs.push_attribute(("canBeInstantiatedOnlyOncePerProcess", "false"));
    cs.push_attribute(("canGetAndSetFMUState", "true"));
    cs.push_attribute(("canSerializeFMUState", "true"));
    cs.push_attribute((
        "providesDirectionalDerivatives",
        flag(d.provides_directional_derivative),
    ));
    cs.push_attribute(("providesAdjointDerivatives", "false"));
    cs.push_attribute(("canHandleVariableCommunicationStepSize", "true"));
    cs.push_attribute(("maxOutputDerivativeOrder", "0"));
    cs.push_attribute(("providesIntermediateUpdate", "false"));
    // the collapse ends a step before its end: early return where the host allows it
    cs.push_attribute(("mightReturnEarlyFromDoStep", "true"));
    cs.push_attribute(("canReturnEarlyAfterIntermediateUpdate", "false"));
    cs.push_attribute(("hasEventMode", "false"));
    cs.push_attribute(("providesEvaluateDiscreteStates", "false"));
    io(w.write_event(Event::Empty(cs)));

    crate::description::write_units_categories_experiment(&mut w, d);

    io(w.write_event(Event::Start(BytesStart::new("ModelVariables"))));
    for var in &view.vars {
        let ty = view.type_name(d, var);
        let mut el = BytesStart::new(ty);
        el.push_attribute(("name", var.name.as_str()));
        let vr = var.vr.to_string();
        el.push_attribute(("valueReference", vr.as_str()));
        match var.kind {
            Kind::Time => {
                el.push_attribute(("description", "simulation time"));
                el.push_attribute(("causality", "independent"));
                el.push_attribute(("variability", "continuous"));
                io(w.write_event(Event::Empty(el)));
            }
            Kind::Size { len, k } => {
                let s = &d.sizes[k];
                el.push_attribute(("description", s.description.as_str()));
                el.push_attribute(("causality", "structuralParameter"));
                el.push_attribute(("variability", "fixed"));
                let n = len.to_string();
                el.push_attribute(("start", n.as_str()));
                io(w.write_event(Event::Empty(el)));
            }
            Kind::Scalar | Kind::Array { .. } => {
                let v = &d.variables[var.first];
                if !v.description.is_empty() {
                    el.push_attribute(("description", v.description.as_str()));
                }
                el.push_attribute(("causality", v.causality.xml_name()));
                el.push_attribute(("variability", v.variability.xml_name()));
                if let Some(init) = v.written_initial() {
                    el.push_attribute(("initial", init.xml_name()));
                }
                if let Some(u) = &v.unit {
                    el.push_attribute(("unit", u.as_str()));
                }
                let n = var.len();
                let starts: Vec<String> = d.variables[var.first..var.first + n]
                    .iter()
                    .filter_map(|e| e.start.as_ref().map(value_text))
                    .collect();
                // a String's start values are <Start value=".."/> children (fmi3Variable.xsd),
                // the other types' one attribute listing every element
                let string = v.ty == crate::model::VarType::String;
                if !starts.is_empty() && !string {
                    el.push_attribute(("start", starts.join(" ").as_str()));
                }
                let dim = match var.kind {
                    Kind::Array { dim, .. } => Some(dim),
                    _ => None,
                };
                if dim.is_none() && (!string || starts.is_empty()) {
                    io(w.write_event(Event::Empty(el)));
                } else {
                    io(w.write_event(Event::Start(el)));
                    if let Some(dim) = dim {
                        let mut dm = BytesStart::new("Dimension");
                        let text = match dim {
                            Dim::Size(r) => ("valueReference", r.to_string()),
                            Dim::Fixed(n) => ("start", n.to_string()),
                        };
                        dm.push_attribute((text.0, text.1.as_str()));
                        io(w.write_event(Event::Empty(dm)));
                    }
                    if string {
                        for x in &starts {
                            let mut st = BytesStart::new("Start");
                            st.push_attribute(("value", x.as_str()));
                            io(w.write_event(Event::Empty(st)));
                        }
                    }
                    io(w.write_event(Event::End(BytesEnd::new(ty))));
                }
            }
        }
    }
    io(w.write_event(Event::End(BytesEnd::new("ModelVariables"))));

    io(w.write_event(Event::Start(BytesStart::new("ModelStructure"))));
    io(w.write_event(Event::Comment(BytesText::new(
        " an input acts only through the next fmi3DoStep: no output depends on one directly ",
    ))));
    for var in view.vars.iter().filter(|v| view.is_output(d, v)) {
        let mut u = BytesStart::new("Output");
        let vr = var.vr.to_string();
        u.push_attribute(("valueReference", vr.as_str()));
        u.push_attribute(("dependencies", ""));
        io(w.write_event(Event::Empty(u)));
    }
    for var in &view.vars {
        let initial_unknown = matches!(var.kind, Kind::Scalar | Kind::Array { .. }) && {
            let v = &d.variables[var.first];
            (v.causality == Causality::Output
                && matches!(v.initial, Some(Initial::Calculated) | Some(Initial::Approx)))
                || v.causality == Causality::CalculatedParameter
        };
        if initial_unknown {
            // no dependencies attribute: initial values depend on the parameters
            let mut u = BytesStart::new("InitialUnknown");
            let vr = var.vr.to_string();
            u.push_attribute(("valueReference", vr.as_str()));
            io(w.write_event(Event::Empty(u)));
        }
    }
    io(w.write_event(Event::End(BytesEnd::new("ModelStructure"))));
    io(w.write_event(Event::End(BytesEnd::new("fmiModelDescription"))));
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    Ok(s)
}
