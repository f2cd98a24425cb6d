//! The model's variables as FMI 3.0 sees them, derived from the one [`ModelDescription`]:
//! the scalars `base[1]..base[n]` with consecutive value references become one array variable
//! `base` (its value reference is the first element's), each named size
//! ([`ModelDescription::declare_size`]) a UInt64 structural parameter the arrays' `<Dimension>`
//! refers to, and the independent variable `time` is added (FMI 3.0 requires one).
//!
//! Value references keep their FMI 2.0 numbers, so a scalar is the same variable in both
//! standards and an array variable's elements are the FMI 2.0 scalars `vr .. vr + n`; the
//! runtime ([`super::runtime`]) expands an array's value reference into those and calls the
//! shared FMI 2.0 code. FMI 3.0 requires value references unique across types: [`View::new`]
//! refuses a description where they are not.

use crate::model::{Causality, ModelDescription, ModelError, ValueRef, VarType};

/// Value reference of the independent variable `time` in FMI 3.0.
pub const TIME_VR: ValueRef = 3900;
/// Value reference of the first named size; the k-th has `SIZE_VR_BASE + k`.
pub const SIZE_VR_BASE: ValueRef = 3901;

/// The dimension of an array variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dim {
    /// Sized by the structural parameter with this value reference.
    Size(ValueRef),
    /// A fixed size, written as `<Dimension start="n"/>`.
    Fixed(usize),
}

/// What one FMI 3.0 variable is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A scalar: the FMI 2.0 variable `first` of the description.
    Scalar,
    /// An array of `len` elements: the FMI 2.0 variables `first .. first + len`.
    Array {
        /// Number of elements.
        len: usize,
        /// How its size is declared.
        dim: Dim,
    },
    /// A structural parameter (UInt64) with this value, the k-th of [`ModelDescription::sizes`].
    Size {
        /// Its value.
        len: usize,
        /// Its position in [`ModelDescription::sizes`].
        k: usize,
    },
    /// The independent variable `time`.
    Time,
}

/// One FMI 3.0 variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Var {
    /// Its name (an array: the base name).
    pub name: String,
    /// Its value reference.
    pub vr: ValueRef,
    /// Index in [`ModelDescription::variables`] of the scalar or the array's first element
    /// (unused for sizes and time).
    pub first: usize,
    /// What it is.
    pub kind: Kind,
}

impl Var {
    /// Number of values a get or set of this variable moves.
    pub fn len(&self) -> usize {
        match self.kind {
            Kind::Array { len, .. } => len,
            _ => 1,
        }
    }

    /// Does a get or set move no value (an empty array)?
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Every FMI 3.0 variable of a description, in modelDescription order, with a lookup by value
/// reference.
#[derive(Debug, Clone, PartialEq)]
pub struct View {
    /// The variables: time first, then the description's (arrays grouped), each size before the
    /// first array it sizes.
    pub vars: Vec<Var>,
    by_vr: Vec<(ValueRef, usize)>,
}

/// `("p", 3)` for the name `p[3]`.
fn split_index(name: &str) -> Option<(&str, usize)> {
    let open = name.rfind('[')?;
    let inner = name[open + 1..].strip_suffix(']')?;
    Some((&name[..open], inner.parse().ok()?))
}

impl View {
    /// The FMI 3.0 variables of `desc`; an error names a description FMI 3.0 cannot express
    /// (a value reference used twice across types or taken by `time` or a size, an array whose
    /// elements are not consecutive, a declared size that does not match its arrays).
    pub fn new(desc: &ModelDescription) -> Result<Self, ModelError> {
        let mut vars = vec![Var {
            name: "time".into(),
            vr: TIME_VR,
            first: 0,
            kind: Kind::Time,
        }];
        let size_of = |base: &str| {
            desc.sizes
                .iter()
                .position(|s| s.arrays.iter().any(|a| a == base))
        };
        let mut sized = vec![false; desc.sizes.len()];
        let v = &desc.variables;
        let mut i = 0;
        while i < v.len() {
            let Some((base, 1)) = split_index(&v[i].name) else {
                vars.push(Var {
                    name: v[i].name.clone(),
                    vr: v[i].vr,
                    first: i,
                    kind: Kind::Scalar,
                });
                i += 1;
                continue;
            };
            let mut n = 1;
            while i + n < v.len()
                && split_index(&v[i + n].name) == Some((base, n + 1))
                && v[i + n].vr == v[i].vr + n as ValueRef
                && v[i + n].ty == v[i].ty
                && v[i + n].causality == v[i].causality
            {
                n += 1;
            }
            let dim = match size_of(base) {
                Some(k) => {
                    let s = &desc.sizes[k];
                    if s.len != n {
                        return Err(ModelError::new(format!(
                            "array {base} has {n} consecutive elements, but its size {} is {}",
                            s.name, s.len
                        )));
                    }
                    if !sized[k] {
                        sized[k] = true;
                        vars.push(Var {
                            name: s.name.clone(),
                            vr: SIZE_VR_BASE + k as ValueRef,
                            first: 0,
                            kind: Kind::Size { len: s.len, k },
                        });
                    }
                    Dim::Size(SIZE_VR_BASE + k as ValueRef)
                }
                None => Dim::Fixed(n),
            };
            vars.push(Var {
                name: base.to_owned(),
                vr: v[i].vr,
                first: i,
                kind: Kind::Array { len: n, dim },
            });
            i += n;
        }
        // A size whose arrays are all empty (a scene without an interface) sizes nothing: FMI 2.0
        // has no variables for it, and FMI 3.0 declares none either.
        for (k, s) in desc.sizes.iter().enumerate() {
            if !sized[k] && s.len > 0 {
                return Err(ModelError::new(format!(
                    "size {} ({}) names arrays {:?} of which none was found",
                    s.name, s.len, s.arrays
                )));
            }
        }
        let mut by_vr: Vec<(ValueRef, usize)> =
            vars.iter().enumerate().map(|(k, x)| (x.vr, k)).collect();
        by_vr.sort_unstable();
        if let Some(w) = by_vr.windows(2).find(|w| w[0].0 == w[1].0) {
            return Err(ModelError::new(format!(
                "value reference {} is used by {} and {}: FMI 3.0 needs them unique across types",
                w[0].0, vars[w[0].1].name, vars[w[1].1].name
            )));
        }
        // An element of an array is no FMI 3.0 variable: its value reference must not be
        // another variable's either (it is not, since elements are consecutive FMI 2.0 scalars
        // whose value references are unique per type, and the check above covers the rest).
        Ok(View { vars, by_vr })
    }

    /// The variable with value reference `vr`.
    pub fn find(&self, vr: ValueRef) -> Option<&Var> {
        self.by_vr
            .binary_search_by_key(&vr, |e| e.0)
            .ok()
            .map(|k| &self.vars[self.by_vr[k].1])
    }

    /// The FMI 3.0 base type of a variable (`Float64`, `Int32`, `Boolean`, `String`, `UInt64`).
    pub fn type_name(&self, desc: &ModelDescription, var: &Var) -> &'static str {
        match var.kind {
            Kind::Time => "Float64",
            Kind::Size { .. } => "UInt64",
            _ => xml_type(desc.variables[var.first].ty),
        }
    }

    /// The FMI 2.0 base type of a scalar or array variable (`None` for time and sizes).
    pub fn var_type(&self, desc: &ModelDescription, var: &Var) -> Option<VarType> {
        match var.kind {
            Kind::Scalar | Kind::Array { .. } => Some(desc.variables[var.first].ty),
            _ => None,
        }
    }

    /// Is `var` an output (the variables FMI 3.0 lists as `<Output>`)?
    pub fn is_output(&self, desc: &ModelDescription, var: &Var) -> bool {
        matches!(var.kind, Kind::Scalar | Kind::Array { .. })
            && desc.variables[var.first].causality == Causality::Output
    }
}

/// The FMI 3.0 element name of an FMI 2.0 base type.
pub fn xml_type(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{DefaultExperiment, Value, Variable};

    fn description(vars: Vec<Variable>) -> ModelDescription {
        ModelDescription {
            model_name: "m".into(),
            model_identifier: "m".into(),
            description: String::new(),
            generation_tool: "test".into(),
            version: "1".into(),
            can_interpolate_inputs: false,
            provides_directional_derivative: false,
            log_categories: Vec::new(),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                step_size: 0.1,
                tolerance: None,
            },
            variables: vars,
            resources_identity: String::new(),
            sizes: Vec::new(),
        }
    }

    fn array(base: &str, vr: ValueRef, n: usize) -> Vec<Variable> {
        (0..n)
            .map(|i| {
                Variable::input(
                    &format!("{base}[{}]", i + 1),
                    vr + i as ValueRef,
                    Value::Real(0.0),
                )
            })
            .collect()
    }

    /// Consecutive `x[1]..x[n]` become one array with the first element's value reference, sized
    /// by the declared size (declared once, before its first array) or, undeclared, fixed; time
    /// comes first; scalars stay scalars.
    #[test]
    fn arrays_group_their_elements_and_refer_to_their_size() {
        let mut vars = vec![Variable::parameter(
            "rho",
            1,
            Value::Real(1.0),
            crate::model::Variability::Fixed,
        )];
        vars.extend(array("vn", 100, 3));
        vars.extend(array("p", 200, 3));
        vars.extend(array("u", 300, 2));
        let mut d = description(vars);
        d.declare_size("n_interface", "nodes", 3, &["vn", "p"]);
        let v = View::new(&d).unwrap();
        let names: Vec<&str> = v.vars.iter().map(|x| x.name.as_str()).collect();
        assert_eq!(names, ["time", "rho", "n_interface", "vn", "p", "u"]);
        let size = v.find(SIZE_VR_BASE).unwrap();
        assert_eq!(size.kind, Kind::Size { len: 3, k: 0 });
        let p = v.find(200).unwrap();
        assert_eq!(
            p.kind,
            Kind::Array {
                len: 3,
                dim: Dim::Size(SIZE_VR_BASE)
            }
        );
        assert_eq!(
            v.find(300).unwrap().kind,
            Kind::Array {
                len: 2,
                dim: Dim::Fixed(2)
            }
        );
        assert!(v.find(201).is_none(), "an element is no FMI 3.0 variable");
        assert_eq!(v.find(TIME_VR).unwrap().kind, Kind::Time);
        let xml = crate::fmi3::xml::to_xml(&d).unwrap();
        assert!(
            xml.contains(r#"<UInt64 name="n_interface" valueReference="3901""#),
            "{xml}"
        );
        assert!(xml.contains(r#"<Dimension valueReference="3901"/>"#));
        assert!(xml.contains(r#"<Dimension start="2"/>"#));
        assert!(xml.contains(r#"start="0.0 0.0 0.0""#));
        assert!(xml.contains(&format!(r#"instantiationToken="{}""#, d.guid())));
    }

    /// What FMI 3.0 cannot express is refused with the reason: a size that does not match its
    /// array, a size naming no array, a value reference twice across types.
    #[test]
    fn a_description_fmi3_cannot_express_is_refused() {
        let mut d = description(array("p", 200, 3));
        d.declare_size("n", "", 4, &["p"]);
        assert!(View::new(&d).unwrap_err().message.contains("array p has 3"));
        let mut d = description(array("p", 200, 3));
        d.declare_size("n", "", 3, &["q"]);
        assert!(View::new(&d)
            .unwrap_err()
            .message
            .contains("none was found"));
        let mut vars = array("p", 200, 1);
        vars.push(Variable::output("flag", 200, VarType::Boolean));
        let e = View::new(&description(vars)).unwrap_err().message;
        assert!(e.contains("unique across types"), "{e}");
        let vars = vec![Variable::output("x", TIME_VR, VarType::Real)];
        assert!(
            View::new(&description(vars)).is_err(),
            "time's value reference taken"
        );
    }
}
