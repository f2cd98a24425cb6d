//! Stepping, input derivatives, status queries, and the functions not provided.

use super::*;

/// `fmi2GetDirectionalDerivative`: `dv_unknown = (d unknowns / d knowns) dv_known` for the step
/// just taken, from [`Model::directional_derivative`], when the description declares
/// `providesDirectionalDerivative`; otherwise an error, as before. Unknowns must be Real outputs,
/// knowns Real inputs, the seed finite; a non-finite answer is an error, never passed on.
///
/// # Safety
/// `c` as for [`free_instance`]; `unknown` and `dv_unknown` arrays of `n_unknown` elements,
/// `known` and `dv_known` of `n_known`, or null when the count is 0.
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: usize,
    known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetDirectionalDerivative, |inst| {
            if !inst.desc.provides_directional_derivative {
                return inst.error(F, "directional derivatives are not provided by this FMU");
            }
            if n_unknown == 0 {
                return fmi2Status_fmi2OK;
            }
            if unknown.is_null()
                || dv_unknown.is_null()
                || (n_known > 0 && (known.is_null() || dv_known.is_null()))
            {
                return inst.error(F, "a value reference or value array is a null pointer");
            }
            let unknowns = std::slice::from_raw_parts(unknown, n_unknown);
            let (knowns, seed): (&[fmi2ValueReference], &[fmi2Real]) = if n_known == 0 {
                (&[], &[])
            } else {
                (
                    std::slice::from_raw_parts(known, n_known),
                    std::slice::from_raw_parts(dv_known, n_known),
                )
            };
            for &r in unknowns {
                match inst.variable_index(r, VarType::Real) {
                    Some(k) if inst.desc.variables[k].causality == Causality::Output => {}
                    _ => {
                        return inst.error(F, &format!("value reference {r} is not a Real output"))
                    }
                }
            }
            for (&r, &x) in knowns.iter().zip(seed) {
                match inst.variable_index(r, VarType::Real) {
                    Some(k) if inst.desc.variables[k].causality == Causality::Input => {}
                    _ => return inst.error(F, &format!("value reference {r} is not a Real input")),
                }
                if !x.is_finite() {
                    return inst.error(F, &format!("the seed of {r} is {x}: must be finite"));
                }
            }
            let mut out = vec![0.0; n_unknown];
            if let Err(e) = inst
                .model
                .directional_derivative(unknowns, knowns, seed, &mut out)
            {
                return inst.error(F, &e.message);
            }
            if let Some(i) = out.iter().position(|x| !x.is_finite()) {
                return inst.error(
                    F,
                    &format!(
                        "the derivative of value reference {} is {}",
                        unknowns[i], out[i]
                    ),
                );
            }
            std::slice::from_raw_parts_mut(dv_unknown, n_unknown).copy_from_slice(&out);
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2SetRealInputDerivatives`.
///
/// # Safety
/// Arrays of `n` elements or null.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::SetRealInputDerivatives, |inst| {
            if !inst.desc.can_interpolate_inputs {
                return inst.error(F, "this FMU does not declare canInterpolateInputs");
            }
            if n == 0 {
                return fmi2Status_fmi2OK;
            }
            if vr.is_null() || order.is_null() || value.is_null() {
                return inst.error(F, "vr, order or value is a null pointer");
            }
            for i in 0..n {
                let (r, o, x) = (*vr.add(i), *order.add(i), *value.add(i));
                match inst.variable_index(r, VarType::Real) {
                    Some(k) if inst.desc.variables[k].causality == Causality::Input => {}
                    _ => return inst.error(F, &format!("value reference {r} is not a Real input")),
                }
                if o < 1 || !x.is_finite() {
                    return inst.error(
                        F,
                        &format!("order {o} must be >= 1 and the value finite (got {x})"),
                    );
                }
                if let Err(e) = inst.model.set_real_input_derivative(r, o, x) {
                    return inst.error(F, &e.message);
                }
            }
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2GetRealOutputDerivatives`: maxOutputDerivativeOrder is 0.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn get_real_output_derivatives<M: Model>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2GetRealOutputDerivatives";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetRealOutputDerivatives, |inst| {
            inst.error(
                F,
                "output derivatives are not provided (maxOutputDerivativeOrder = 0)",
            )
        })
    }
}

/// `fmi2DoStep`.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2DoStep";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::DoStep, |inst| {
            if h.is_nan() || h <= 0.0 || !h.is_finite() {
                return inst.error(
                    F,
                    &format!("communicationStepSize {h} must be > 0 and finite"),
                );
            }
            let now = inst.model.time();
            let tol = (1e-9 * t.abs()).max(1e-6 * h).max(1e-12);
            if !t.is_finite() || (t - now).abs() > tol {
                return inst.error(
                    F,
                    &format!("currentCommunicationPoint {t} does not match the FMU time {now} (tolerance {tol:.3e})"),
                );
            }
            // A state that went non-finite is no successful state at any time: the last one was
            // the step's start (`non_finite` tells FMI 3.0 that this is no early return).
            let mut non_finite = false;
            let outcome = inst.model.do_step(t, h, &inst.logger).map(|o| match o {
                StepOutcome::Complete => match inst.first_non_finite() {
                    Some(bad) => {
                        non_finite = true;
                        StepOutcome::Discard {
                            last_time: t,
                            reason: format!("{bad}: the state became non-finite"),
                        }
                    }
                    None => StepOutcome::Complete,
                },
                discard => discard,
            });
            inst.last_step_non_finite = non_finite;
            let status = match outcome {
                Ok(StepOutcome::Complete) => {
                    inst.last_successful_time = t + h;
                    fmi2Status_fmi2OK
                }
                Ok(StepOutcome::Discard { last_time, reason }) => {
                    inst.state = MachineState::StepFailed;
                    inst.terminated = true;
                    inst.last_successful_time = last_time;
                    // FMI 3.0's early return (fmi3::runtime::do_step) answers fmi3OK: its
                    // message is not a discard's status either
                    let early = !non_finite
                        && last_time >= t
                        && inst.fmi3().is_some_and(|p| p.early_return_allowed);
                    inst.logger.send(
                        if early {
                            fmi2Status_fmi2OK
                        } else {
                            fmi2Status_fmi2Discard
                        },
                        "logStatusDiscard",
                        &format!(
                            "{}: step from {t} by {h} discarded at t = {last_time}: {reason}",
                            inst.shown(F)
                        ),
                    );
                    fmi2Status_fmi2Discard
                }
                Err(e) => inst.model_error(F, e),
            };
            inst.last_step_status = status;
            status
        })
    }
}

/// `fmi2CancelStep`: steps are synchronous, so this is always an illegal call (fmi2Error).
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, "fmi2CancelStep", Call::CancelStep, |_| {
            fmi2Status_fmi2Error
        })
    }
}

/// `fmi2GetStatus`.
///
/// # Safety
/// `value` null or valid.
pub unsafe fn get_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    const F: &str = "fmi2GetStatus";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetStatus, |inst| {
            if value.is_null() {
                return inst.error(F, "value is a null pointer");
            }
            if kind == fmi2StatusKind_fmi2DoStepStatus {
                *value = inst.last_step_status;
                fmi2Status_fmi2OK
            } else {
                inst.error(
                    F,
                    &format!("status kind {kind} has no fmi2Status value (steps are synchronous)"),
                )
            }
        })
    }
}

/// `fmi2GetRealStatus`: fmi2LastSuccessfulTime.
///
/// # Safety
/// `value` null or valid.
pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetStatus, |inst| {
            if value.is_null() {
                return inst.error(F, "value is a null pointer");
            }
            if kind == fmi2StatusKind_fmi2LastSuccessfulTime {
                *value = inst.last_successful_time;
                fmi2Status_fmi2OK
            } else {
                inst.error(F, &format!("status kind {kind} is not a Real status"))
            }
        })
    }
}

/// `fmi2GetIntegerStatus`: no Integer status kinds exist in FMI 2.0 CS.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn get_integer_status<M: Model>(c: fmi2Component, kind: fmi2StatusKind) -> fmi2Status {
    const F: &str = "fmi2GetIntegerStatus";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetStatus, |inst| {
            inst.error(F, &format!("status kind {kind} is not an Integer status"))
        })
    }
}

/// `fmi2GetBooleanStatus`: fmi2Terminated (true after a discarded step).
///
/// # Safety
/// `value` null or valid.
pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetStatus, |inst| {
            if value.is_null() {
                return inst.error(F, "value is a null pointer");
            }
            if kind == fmi2StatusKind_fmi2Terminated {
                *value = inst.terminated as fmi2Boolean;
                fmi2Status_fmi2OK
            } else {
                inst.error(F, &format!("status kind {kind} is not a Boolean status"))
            }
        })
    }
}

/// `fmi2GetStringStatus`: no pending steps, so no status string.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn get_string_status<M: Model>(c: fmi2Component, kind: fmi2StatusKind) -> fmi2Status {
    const F: &str = "fmi2GetStringStatus";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetStatus, |inst| {
            inst.error(
                F,
                &format!("status kind {kind}: no pending step, no status string"),
            )
        })
    }
}

/// Any Model-Exchange function: this FMU is Co-Simulation only.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn model_exchange_only<M: Model>(c: fmi2Component, function: &str) -> fmi2Status {
    if c.is_null() {
        return fmi2Status_fmi2Error;
    }
    // SAFETY: forwarded contract.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    if inst.magic != INSTANCE_MAGIC {
        return fmi2Status_fmi2Error;
    }
    inst.error(
        function,
        "Model Exchange is not supported: this FMU implements Co-Simulation only",
    )
}
