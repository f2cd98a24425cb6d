//! fmi3Get* and fmi3Set*: an array's value reference expanded into its FMI 2.0 scalars and the
//! shared getters and setters of [`crate::runtime`] called on them; the sizes (UInt64
//! structural parameters) and `time` answered here; the types without variables refused.

use super::view::{Kind, Var};
use crate::model::{Model, ValueRef, VarType};
use crate::runtime::{self as rt, with_instance};
use crate::state_machine::Call;
use fmi_sys::fmi2::{fmi2Boolean, fmi2Status, fmi2Status_fmi2Error, fmi2Status_fmi2OK};
use fmi_sys::fmi3::*;

const OK: fmi3Status = fmi2Status_fmi2OK;
const ERROR: fmi3Status = fmi2Status_fmi2Error;

/// The base types of fmi3Get*/fmi3Set*, as far as the variables have them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ty {
    /// Float64: Real variables and `time`.
    Float64,
    /// Int32: Integer variables.
    Int32,
    /// UInt64: the sizes.
    UInt64,
    /// Boolean variables.
    Boolean,
    /// String variables.
    String,
    /// A type no variable has (Float32, Int8, .., Binary, Clock), by its name.
    None(&'static str),
}

impl Ty {
    fn name(self) -> &'static str {
        match self {
            Ty::Float64 => "Float64",
            Ty::Int32 => "Int32",
            Ty::UInt64 => "UInt64",
            Ty::Boolean => "Boolean",
            Ty::String => "String",
            Ty::None(n) => n,
        }
    }

    fn matches(self, inst_var: &Var, ty: Option<VarType>) -> bool {
        match (self, inst_var.kind) {
            (Ty::Float64, Kind::Time) => true,
            (Ty::UInt64, Kind::Size { .. }) => true,
            (Ty::Float64, _) => ty == Some(VarType::Real),
            (Ty::Int32, _) => ty == Some(VarType::Integer),
            (Ty::Boolean, _) => ty == Some(VarType::Boolean),
            (Ty::String, _) => ty == Some(VarType::String),
            _ => false,
        }
    }
}

/// One variable of a value call: what it is and where its values start in the host's array.
#[derive(Debug, Clone, Copy)]
pub(super) struct Part {
    kind: Kind,
    vr: ValueRef,
    len: usize,
    offset: usize,
}

/// The variables of a value call, checked: known value references of type `ty` whose values
/// add up to `n_values` (an array moves all its elements).
///
/// # Safety
/// `c` as for `part`; `vrs` null or an array of `nvr` value references.
pub(super) unsafe fn resolve<M: Model>(
    c: fmi3Instance,
    function: &str,
    ty: Ty,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    has_values: bool,
    n_values: usize,
) -> Result<Vec<Part>, fmi3Status> {
    let mut parts = Vec::with_capacity(nvr);
    // SAFETY: forwarded contract.
    let status = unsafe {
        with_instance::<M>(c, function, Call::GetStructural, |inst| {
            let Some(p) = inst.fmi3() else {
                return ERROR;
            };
            if nvr > 0 && (vrs.is_null() || !has_values) {
                return inst.error(function, "valueReferences or values is a null pointer");
            }
            let mut offset = 0;
            for i in 0..nvr {
                let r = *vrs.add(i);
                let var = match p.view.find(r) {
                    Some(v) if ty.matches(v, p.view.var_type(&inst.desc, v)) => v,
                    _ => {
                        return inst.error(
                            function,
                            &format!(
                                "unknown value reference {r} (no {} variable has it)",
                                ty.name()
                            ),
                        )
                    }
                };
                parts.push(Part {
                    kind: var.kind,
                    vr: var.vr,
                    len: var.len(),
                    offset,
                });
                offset += var.len();
            }
            if offset != n_values {
                return inst.error(
                    function,
                    &format!(
                        "nValues is {n_values}, but the {nvr} variables hold {offset} values \
                         (an array moves all its elements)"
                    ),
                );
            }
            OK
        })
    };
    if status == OK {
        Ok(parts)
    } else {
        Err(status)
    }
}

/// The FMI 2.0 scalars of an array or scalar variable.
pub(super) fn scalars(p: &Part) -> Vec<ValueRef> {
    (0..p.len as ValueRef).map(|k| p.vr + k).collect()
}

/// Shared body of fmi3Get* of the types with FMI 2.0 scalars: the shared getter `get` of type
/// `T` per variable, converted to the host's `U`.
///
/// # Safety
/// `c` as for `part`; `vrs` and `values` arrays of `nvr` and `n_values` elements or null.
#[allow(clippy::too_many_arguments)]
unsafe fn get_values<M: Model, T: Copy + Default, U>(
    c: fmi3Instance,
    function: &str,
    ty: Ty,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *mut U,
    n_values: usize,
    get: unsafe fn(fmi3Instance, *const ValueRef, usize, *mut T) -> fmi2Status,
    convert: fn(T) -> U,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        let parts = match resolve::<M>(c, function, ty, vrs, nvr, !values.is_null(), n_values) {
            Ok(p) => p,
            Err(s) => return s,
        };
        for p in &parts {
            let out = values.add(p.offset);
            match p.kind {
                Kind::Time => {
                    let s = with_instance::<M>(c, function, Call::GetValue, |inst| {
                        *(out as *mut f64) = inst.model.time();
                        OK
                    });
                    if s != OK {
                        return s;
                    }
                }
                Kind::Size { len, .. } => *(out as *mut u64) = len as u64,
                Kind::Scalar | Kind::Array { .. } => {
                    let vr = scalars(p);
                    let mut buf = vec![T::default(); p.len];
                    let s = get(c, vr.as_ptr(), vr.len(), buf.as_mut_ptr());
                    if s != OK {
                        return s;
                    }
                    for (k, x) in buf.into_iter().enumerate() {
                        out.add(k).write(convert(x));
                    }
                }
            }
        }
        OK
    }
}

/// Shared body of fmi3Set* of the types with FMI 2.0 scalars.
///
/// # Safety
/// As for [`get_values`].
#[allow(clippy::too_many_arguments)]
unsafe fn set_values<M: Model, T: Copy, U: Copy>(
    c: fmi3Instance,
    function: &str,
    ty: Ty,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *const U,
    n_values: usize,
    set: unsafe fn(fmi3Instance, *const ValueRef, usize, *const T) -> fmi2Status,
    convert: fn(U) -> T,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        let parts = match resolve::<M>(c, function, ty, vrs, nvr, !values.is_null(), n_values) {
            Ok(p) => p,
            Err(s) => return s,
        };
        for p in &parts {
            let input = values.add(p.offset);
            let s = match p.kind {
                Kind::Time => with_instance::<M>(c, function, Call::SetValue, |inst| {
                    inst.error(
                        function,
                        "time is the independent variable: it cannot be set",
                    )
                }),
                Kind::Size { len, .. } => {
                    let x = *(input as *const u64);
                    with_instance::<M>(c, function, Call::SetStructuralParameter, |inst| {
                        if x == len as u64 {
                            OK
                        } else {
                            inst.error(
                                function,
                                &format!(
                                    "structural parameter {} (vr {}) is {len}, fixed by the \
                                     embedded scene (resources/scene.toml): it cannot be {x}; \
                                     pack an FMU of a scene with that mesh",
                                    inst.fmi3()
                                        .and_then(|f| f.view.find(p.vr))
                                        .map(|v| v.name.as_str())
                                        .unwrap_or("?"),
                                    p.vr
                                ),
                            )
                        }
                    })
                }
                Kind::Scalar | Kind::Array { .. } => {
                    let vr = scalars(p);
                    let buf: Vec<T> = (0..p.len).map(|k| convert(*input.add(k))).collect();
                    set(c, vr.as_ptr(), vr.len(), buf.as_ptr())
                }
            };
            if s != OK {
                return s;
            }
        }
        OK
    }
}

/// `fmi3GetFloat64`.
///
/// # Safety
/// FMI 3.0 pointer contract.
pub unsafe fn get_float64<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *mut f64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values::<M, f64, f64>(
            c,
            "fmi3GetFloat64",
            Ty::Float64,
            vrs,
            nvr,
            values,
            n_values,
            |c, v, n, x| rt::get_real::<M>(c, v, n, x),
            |x| x,
        )
    }
}

/// `fmi3SetFloat64`.
///
/// # Safety
/// FMI 3.0 pointer contract.
pub unsafe fn set_float64<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *const f64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, f64, f64>(
            c,
            "fmi3SetFloat64",
            Ty::Float64,
            vrs,
            nvr,
            values,
            n_values,
            |c, v, n, x| rt::set_real::<M>(c, v, n, x),
            |x| x,
        )
    }
}

/// `fmi3GetInt32`.
///
/// # Safety
/// FMI 3.0 pointer contract.
pub unsafe fn get_int32<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *mut i32,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values::<M, i32, i32>(
            c,
            "fmi3GetInt32",
            Ty::Int32,
            vrs,
            nvr,
            values,
            n_values,
            |c, v, n, x| rt::get_integer::<M>(c, v, n, x),
            |x| x,
        )
    }
}

/// `fmi3SetInt32`.
///
/// # Safety
/// FMI 3.0 pointer contract.
pub unsafe fn set_int32<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *const i32,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, i32, i32>(
            c,
            "fmi3SetInt32",
            Ty::Int32,
            vrs,
            nvr,
            values,
            n_values,
            |c, v, n, x| rt::set_integer::<M>(c, v, n, x),
            |x| x,
        )
    }
}

/// `fmi3GetBoolean`.
///
/// # Safety
/// FMI 3.0 pointer contract.
pub unsafe fn get_boolean<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *mut bool,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values::<M, fmi2Boolean, bool>(
            c,
            "fmi3GetBoolean",
            Ty::Boolean,
            vrs,
            nvr,
            values,
            n_values,
            |c, v, n, x| rt::get_boolean::<M>(c, v, n, x),
            |x| x != 0,
        )
    }
}

/// `fmi3SetBoolean`.
///
/// # Safety
/// FMI 3.0 pointer contract.
pub unsafe fn set_boolean<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *const bool,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, fmi2Boolean, bool>(
            c,
            "fmi3SetBoolean",
            Ty::Boolean,
            vrs,
            nvr,
            values,
            n_values,
            |c, v, n, x| rt::set_boolean::<M>(c, v, n, x),
            fmi2Boolean::from,
        )
    }
}

/// `fmi3GetString`.
///
/// # Safety
/// FMI 3.0 pointer contract.
pub unsafe fn get_string<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values::<M, fmi3String, fmi3String>(
            c,
            "fmi3GetString",
            Ty::String,
            vrs,
            nvr,
            values,
            n_values,
            |c, v, n, x| rt::get_string::<M>(c, v, n, x),
            |x| x,
        )
    }
}

/// `fmi3SetString`.
///
/// # Safety
/// FMI 3.0 pointer contract.
pub unsafe fn set_string<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, fmi3String, fmi3String>(
            c,
            "fmi3SetString",
            Ty::String,
            vrs,
            nvr,
            values,
            n_values,
            |c, v, n, x| rt::set_string::<M>(c, v, n, x),
            |x| x,
        )
    }
}

/// `fmi3GetUInt64`: the sizes (structural parameters).
///
/// # Safety
/// FMI 3.0 pointer contract.
pub unsafe fn get_uint64<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *mut u64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract; sizes never reach the shared getter.
    unsafe {
        get_values::<M, u64, u64>(
            c,
            "fmi3GetUInt64",
            Ty::UInt64,
            vrs,
            nvr,
            values,
            n_values,
            |_, _, _, _| ERROR,
            |x| x,
        )
    }
}

/// `fmi3SetUInt64`: the sizes, to their own value only.
///
/// # Safety
/// FMI 3.0 pointer contract.
pub unsafe fn set_uint64<M: Model>(
    c: fmi3Instance,
    vrs: *const fmi3ValueReference,
    nvr: usize,
    values: *const u64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract; sizes never reach the shared setter.
    unsafe {
        set_values::<M, u64, u64>(
            c,
            "fmi3SetUInt64",
            Ty::UInt64,
            vrs,
            nvr,
            values,
            n_values,
            |_, _, _, _| ERROR,
            |x| x,
        )
    }
}

/// fmi3Get*/fmi3Set* of a type no variable has (Float32, Int8, .., UInt32, Int64, Binary,
/// Clock): nothing to move, or an unknown value reference.
///
/// # Safety
/// `c` as for `part`; `vrs` null or an array of `nvr` value references.
pub unsafe fn no_such_type<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    type_name: &'static str,
    vrs: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        match resolve::<M>(c, function, Ty::None(type_name), vrs, nvr, true, 0) {
            Ok(_) => OK,
            Err(s) => s,
        }
    }
}
