//! The variable table: an adapter declares each variable (or array of variables) once, with a key
//! of its own choosing; the modelDescription ([`Table::variables`]) and the get/set dispatch
//! ([`Table::find`]) both derive from it (as the Reference-FMUs' `config.h` + `model.c` do).
//!
//! Arrays are `name[1]..name[n]` with the value references `vr .. vr + n`; a lookup answers the
//! key and the 0-based position in the array (0 for a scalar).

use crate::model::{Value, ValueRef, VarType, Variability, Variable};

/// One declaration: a scalar (`len == None`) or an array of `len` scalars.
#[derive(Debug, Clone, PartialEq)]
pub struct Decl<K> {
    /// The adapter's key for this declaration (what [`Table::find`] answers).
    pub key: K,
    /// Number of elements of an array, `None` for a scalar.
    pub len: Option<usize>,
    /// The variable (for an array: its first element, named by the base name).
    pub var: Variable,
}

impl<K> Decl<K> {
    /// Set the unit (overrides the table's default unit of Reals).
    pub fn unit(&mut self, u: &str) -> &mut Self {
        self.var.unit = Some(u.to_owned());
        self
    }
}

/// The variable table of one model, in modelDescription order.
#[derive(Debug, Clone, PartialEq)]
pub struct Table<K> {
    decls: Vec<Decl<K>>,
    real_unit: Option<String>,
    /// `(type, first value reference, declaration)` of every declaration, sorted: [`Table::find`]
    /// by binary search (it answers every fmi2Get/Set value and the runtime's check of the
    /// outputs after each step). The ranges of one type do not overlap: a description with a
    /// value reference twice for one type is refused ([`crate::ModelDescription::check`]).
    by_vr: Vec<(u8, ValueRef, usize)>,
}

/// The order of the types in [`Table::by_vr`].
fn type_code(ty: VarType) -> u8 {
    match ty {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
        VarType::String => 3,
    }
}

impl<K: Copy> Table<K> {
    /// An empty table; every Real declared gets `real_unit` unless its declaration says otherwise.
    pub fn new(real_unit: Option<&str>) -> Self {
        Table {
            decls: Vec::new(),
            real_unit: real_unit.map(str::to_owned),
            by_vr: Vec::new(),
        }
    }

    fn push(&mut self, key: K, len: Option<usize>, var: Variable, desc: &str) -> &mut Decl<K> {
        let mut var = var.with_description(desc);
        if var.ty == VarType::Real {
            var.unit.clone_from(&self.real_unit);
        }
        let entry = (type_code(var.ty), var.vr, self.decls.len());
        let at = self
            .by_vr
            .partition_point(|e| (e.0, e.1) < (entry.0, entry.1));
        self.by_vr.insert(at, entry);
        self.decls.push(Decl { key, len, var });
        self.decls.last_mut().expect("just pushed")
    }

    /// A fixed Real parameter with its start value.
    pub fn parameter(
        &mut self,
        key: K,
        name: &str,
        vr: ValueRef,
        start: f64,
        desc: &str,
    ) -> &mut Decl<K> {
        let v = Variable::parameter(name, vr, Value::Real(start), Variability::Fixed);
        self.push(key, None, v, desc)
    }

    /// An array of `n` fixed Real parameters, all starting at `start`.
    pub fn parameter_array(
        &mut self,
        key: K,
        name: &str,
        vr: ValueRef,
        n: usize,
        start: f64,
        desc: &str,
    ) -> &mut Decl<K> {
        let v = Variable::parameter(name, vr, Value::Real(start), Variability::Fixed);
        self.push(key, Some(n), v, desc)
    }

    /// An array of `n` continuous Real inputs, all starting at `start`.
    pub fn input_array(
        &mut self,
        key: K,
        name: &str,
        vr: ValueRef,
        n: usize,
        start: f64,
        desc: &str,
    ) -> &mut Decl<K> {
        self.push(
            key,
            Some(n),
            Variable::input(name, vr, Value::Real(start)),
            desc,
        )
    }

    /// A scalar output of type `ty`.
    pub fn output(
        &mut self,
        key: K,
        name: &str,
        vr: ValueRef,
        ty: VarType,
        desc: &str,
    ) -> &mut Decl<K> {
        self.push(key, None, Variable::output(name, vr, ty), desc)
    }

    /// An array of `n` Real outputs.
    pub fn output_array(
        &mut self,
        key: K,
        name: &str,
        vr: ValueRef,
        n: usize,
        desc: &str,
    ) -> &mut Decl<K> {
        let v = Variable::output(name, vr, VarType::Real);
        self.push(key, Some(n), v, desc)
    }

    /// An array of `n` Real calculated parameters.
    pub fn calculated_array(
        &mut self,
        key: K,
        name: &str,
        vr: ValueRef,
        n: usize,
        desc: &str,
    ) -> &mut Decl<K> {
        let v = Variable::calculated_parameter(name, vr, VarType::Real);
        self.push(key, Some(n), v, desc)
    }

    /// The declarations, in order.
    pub fn decls(&self) -> &[Decl<K>] {
        &self.decls
    }

    /// The scalar variables of the modelDescription: declarations in order, arrays expanded to
    /// `name[1]..name[n]`.
    pub fn variables(&self) -> Vec<Variable> {
        let mut out = Vec::new();
        for d in &self.decls {
            match d.len {
                None => out.push(d.var.clone()),
                Some(n) => out.extend((0..n).map(|i| {
                    let mut v = d.var.clone();
                    v.name = format!("{}[{}]", d.var.name, i + 1);
                    v.vr = d.var.vr + i as ValueRef;
                    v
                })),
            }
        }
        out
    }

    /// The key and array position of the variable of type `ty` with value reference `vr`.
    pub fn find(&self, vr: ValueRef, ty: VarType) -> Option<(K, usize)> {
        let code = type_code(ty);
        // the last declaration of this type that starts at or before vr
        let at = self.by_vr.partition_point(|e| (e.0, e.1) <= (code, vr));
        let &(c, _, k) = self.by_vr.get(at.checked_sub(1)?)?;
        if c != code {
            return None;
        }
        let d = &self.decls[k];
        let i = (vr - d.var.vr) as usize;
        (i < d.len.unwrap_or(1)).then_some((d.key, i))
    }
}

/// The FMI name of an output variant: `ZNorth` -> `z_north`, `REq` -> `r_eq` (snake case).
pub fn snake_name(variant: &str) -> String {
    let mut out = String::with_capacity(variant.len() + 4);
    for (k, c) in variant.chars().enumerate() {
        if c.is_ascii_uppercase() && k > 0 {
            out.push('_');
        }
        out.push(c.to_ascii_lowercase());
    }
    out
}

/// Declare an enum of scalar outputs once: each variant's one-line doc comment is its
/// description in the modelDescription and its name in snake case ([`snake_name`]) its FMI
/// name. The macro adds `ALL` (every variant, in value-reference order), `index()` (the position
/// in `ALL`), `name()` and `description()`, so that one declaration serves the variable table and
/// the master's typed diagnostics.
#[macro_export]
macro_rules! outputs {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident {
            $( #[doc = $desc:literal] $variant:ident, )+
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        $vis enum $name {
            $( #[doc = $desc] $variant, )+
        }

        impl $name {
            /// Every output, in value-reference order.
            pub const ALL: &'static [$name] = &[$($name::$variant),+];

            /// Position in `ALL`.
            pub fn index(self) -> usize {
                self as usize
            }

            /// The variable name of the FMU contract.
            pub fn name(self) -> String {
                match self {
                    $($name::$variant => $crate::table::snake_name(stringify!($variant)),)+
                }
            }

            /// The description in the modelDescription.
            pub fn description(self) -> &'static str {
                match self {
                    $($name::$variant => $desc.trim(),)+
                }
            }

            /// Declare every output as a Real output of `table`, with the value references
            /// `vr, vr + 1, ...` and the keys `key(output)`.
            pub fn declare<K: Copy>(
                table: &mut $crate::Table<K>,
                vr: $crate::ValueRef,
                key: impl Fn($name) -> K,
            ) {
                for (k, &o) in Self::ALL.iter().enumerate() {
                    let vr = vr + k as $crate::ValueRef;
                    table.output(key(o), &o.name(), vr, $crate::VarType::Real, o.description());
                }
            }
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Causality;

    #[test]
    fn arrays_expand_and_lookups_answer_key_and_position() {
        #[derive(Debug, Clone, Copy, PartialEq)]
        enum K {
            A,
            B,
            C,
        }
        let mut t = Table::new(Some("1"));
        t.parameter(K::A, "a", 1, 2.0, "a scalar");
        t.input_array(K::B, "b", 100, 3, 0.0, "an array");
        t.output(K::C, "c", 7, VarType::Boolean, "a flag");
        let v = t.variables();
        let names: Vec<_> = v.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["a", "b[1]", "b[2]", "b[3]", "c"]);
        assert_eq!(v[3].vr, 102);
        assert_eq!(v[1].causality, Causality::Input);
        assert_eq!(v[0].unit.as_deref(), Some("1"));
        assert_eq!(v[4].unit, None);
        assert_eq!(t.find(1, VarType::Real), Some((K::A, 0)));
        assert_eq!(t.find(102, VarType::Real), Some((K::B, 2)));
        assert_eq!(t.find(103, VarType::Real), None);
        assert_eq!(t.find(7, VarType::Boolean), Some((K::C, 0)));
        assert_eq!(t.find(7, VarType::Real), None);
    }

    /// The binary search answers what the definition does (the first declaration of the type
    /// whose range holds the value reference) for every reference around every range, with the
    /// declarations out of value-reference order and several types sharing references.
    #[test]
    fn lookup_by_search_agrees_with_the_definition() {
        let mut t = Table::new(None);
        t.output_array(0usize, "x", 500, 4, "");
        t.parameter(1, "a", 3, 0.0, "");
        t.output(2, "f", 3, VarType::Boolean, "");
        t.input_array(3, "v", 100, 2, 0.0, "");
        t.output(4, "g", 501, VarType::Boolean, "");
        t.parameter_array(5, "m", 102, 1, 0.0, "");
        t.output(6, "n", 0, VarType::Integer, "");
        let linear = |vr: ValueRef, ty: VarType| {
            t.decls().iter().find_map(|d| {
                if d.var.ty != ty || vr < d.var.vr {
                    return None;
                }
                let i = (vr - d.var.vr) as usize;
                (i < d.len.unwrap_or(1)).then_some((d.key, i))
            })
        };
        let mut found = 0;
        for ty in [
            VarType::Real,
            VarType::Integer,
            VarType::Boolean,
            VarType::String,
        ] {
            for vr in (0..10).chain(95..110).chain(495..510) {
                assert_eq!(t.find(vr, ty), linear(vr, ty), "vr {vr} {ty:?}");
                found += usize::from(t.find(vr, ty).is_some());
            }
        }
        // 4 + 1 + 2 + 1 Reals, 2 Booleans, 1 Integer
        assert_eq!(found, 11);
    }

    #[test]
    fn snake_names() {
        assert_eq!(snake_name("ZNorth"), "z_north");
        assert_eq!(snake_name("REq"), "r_eq");
        assert_eq!(snake_name("UnPreloadNorth"), "un_preload_north");
    }
}
