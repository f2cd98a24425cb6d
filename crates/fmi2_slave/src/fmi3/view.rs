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
