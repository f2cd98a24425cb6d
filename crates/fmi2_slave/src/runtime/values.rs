//! fmi2Get* and fmi2Set* of variable values.

use super::*;

/// Shared body of the four fmi2Get* functions.
///
/// # Safety
/// `vr` and `value` null or arrays of `n` elements.
unsafe fn get_values<M: Model, T>(
    c: fmi2Component,
    function: &str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut T,
    get: impl Fn(&mut Instance<M>, ValueRef) -> Result<T, ModelError>,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, function, Call::GetValue, |inst| {
            if n == 0 {
                return fmi2Status_fmi2OK;
            }
            if vr.is_null() || value.is_null() {
                return inst.error(function, "vr or value is a null pointer");
            }
            for i in 0..n {
                let r = *vr.add(i);
                if inst.variable_index(r, ty).is_none() {
                    return inst.error(
                        function,
                        &format!(
                            "unknown value reference {r} (no {} variable has it)",
                            ty.xml_name()
                        ),
                    );
                }
                match get(inst, r) {
                    Ok(x) => value.add(i).write(x),
                    Err(e) => return inst.error(function, &e.message),
                }
            }
            fmi2Status_fmi2OK
        })
    }
}

/// Shared body of the four fmi2Set* functions.
///
/// # Safety
/// `vr` and `value` null or arrays of `n` elements.
unsafe fn set_values<M: Model, T: Copy>(
    c: fmi2Component,
    function: &str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
    set: impl Fn(&mut Instance<M>, ValueRef, T) -> Result<(), ModelError>,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, function, Call::SetValue, |inst| {
            if n == 0 {
                return fmi2Status_fmi2OK;
            }
            if vr.is_null() || value.is_null() {
                return inst.error(function, "vr or value is a null pointer");
            }
            for i in 0..n {
                let r = *vr.add(i);
                if let Err(s) = inst.set_check(function, r, ty) {
                    return s;
                }
                if let Err(e) = set(inst, r, *value.add(i)) {
                    return inst.error(function, &e.message);
                }
            }
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2GetReal`.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values::<M, f64>(c, "fmi2GetReal", VarType::Real, vr, n, value, |i, r| {
            let x = i.model.get_real(r)?;
            if x.is_finite() {
                Ok(x)
            } else {
                Err(ModelError::new(format!(
                    "variable with vr {r} is not finite ({x})"
                )))
            }
        })
    }
}

/// `fmi2GetInteger`.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values::<M, i32>(
            c,
            "fmi2GetInteger",
            VarType::Integer,
            vr,
            n,
            value,
            |i, r| i.model.get_integer(r),
        )
    }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values::<M, fmi2Boolean>(
            c,
            "fmi2GetBoolean",
            VarType::Boolean,
            vr,
            n,
            value,
            |i, r| i.model.get_boolean(r).map(|b| b as fmi2Boolean),
        )
    }
}

/// `fmi2GetString`: the returned pointers stay valid until the next fmi2GetString call.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        if !c.is_null() && (*(c as *mut Instance<M>)).magic == INSTANCE_MAGIC {
            (*(c as *mut Instance<M>)).strings.clear();
        }
        get_values::<M, fmi2String>(c, "fmi2GetString", VarType::String, vr, n, value, |i, r| {
            let s = to_cstring(&i.model.get_string(r)?);
            let p = s.as_ptr();
            i.strings.push(s);
            Ok(p)
        })
    }
}

/// `fmi2SetReal`.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, f64>(c, "fmi2SetReal", VarType::Real, vr, n, value, |i, r, x| {
            if !x.is_finite() {
                return Err(ModelError::new(format!(
                    "value {x} for vr {r} is not finite"
                )));
            }
            i.model.set_real(r, x)
        })
    }
}

/// `fmi2SetInteger`.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, i32>(
            c,
            "fmi2SetInteger",
            VarType::Integer,
            vr,
            n,
            value,
            |i, r, x| i.model.set_integer(r, x),
        )
    }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, fmi2Boolean>(
            c,
            "fmi2SetBoolean",
            VarType::Boolean,
            vr,
            n,
            value,
            |i, r, x| i.model.set_boolean(r, x != 0),
        )
    }
}

/// `fmi2SetString`.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, fmi2String>(
            c,
            "fmi2SetString",
            VarType::String,
            vr,
            n,
            value,
            |i, r, s| match c_str(s) {
                Some(s) => i.model.set_string(r, s),
                None => Err(ModelError::new(format!(
                    "string for vr {r} is null or not UTF-8"
                ))),
            },
        )
    }
}
