//! FMU states: get, set, free, serialise, deserialise.

use super::*;

/// `fmi2GetFMUstate`: a new snapshot, or the host's previous one overwritten in place.
///
/// # Safety
/// `state` null or a valid pointer to an fmi2FMUstate that is null or from this FMU.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetFmuState, |inst| {
            if state.is_null() {
                return inst.error(F, "FMUstate pointer is null");
            }
            let snap = Snapshot {
                magic: SNAPSHOT_MAGIC,
                model: inst.model.get_state(),
                machine: inst.state,
                last_successful_time: inst.last_successful_time,
                terminated: inst.terminated,
            };
            let existing = *state as *mut Snapshot<M::State>;
            if !existing.is_null() && (*existing).magic == SNAPSHOT_MAGIC {
                *existing = snap;
            } else {
                *state = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
            }
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// `state` null or from [`get_fmu_state`] / [`deserialize_fmu_state`] of this FMU.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::SetFmuState, |inst| {
            let snap = state as *const Snapshot<M::State>;
            if snap.is_null() || (*snap).magic != SNAPSHOT_MAGIC {
                return inst.error(F, "FMUstate is null or not a state of this FMU");
            }
            let s = &*snap;
            inst.model.set_state(&s.model);
            inst.state = s.machine;
            inst.last_successful_time = s.last_successful_time;
            inst.terminated = s.terminated;
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// `state` null, or pointing to null or to a state of this FMU.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::FreeFmuState, |inst| {
            if state.is_null() {
                return inst.error(F, "FMUstate pointer is null");
            }
            let snap = *state as *mut Snapshot<M::State>;
            if snap.is_null() {
                return fmi2Status_fmi2OK;
            }
            if (*snap).magic != SNAPSHOT_MAGIC {
                return inst.error(F, "not a state of this FMU");
            }
            (*snap).magic = 0;
            drop(Box::from_raw(snap));
            *state = std::ptr::null_mut();
            fmi2Status_fmi2OK
        })
    }
}

fn serialize<M: Model>(inst: &Instance<M>, s: &Snapshot<M::State>) -> Vec<u8> {
    let body = M::serialize_state(&s.model);
    let mut out = Vec::with_capacity(body.len() + 80);
    out.extend_from_slice(SERIAL_MAGIC);
    out.extend_from_slice(&SERIAL_RUNTIME_VERSION.to_le_bytes());
    out.extend_from_slice(&M::STATE_FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(inst.guid.len() as u32).to_le_bytes());
    out.extend_from_slice(inst.guid.as_bytes());
    out.push(machine_to_u8(s.machine));
    out.push(s.terminated as u8);
    out.extend_from_slice(&s.last_successful_time.to_le_bytes());
    out.extend_from_slice(&(body.len() as u64).to_le_bytes());
    out.extend_from_slice(&body);
    out
}

fn machine_to_u8(m: MachineState) -> u8 {
    match m {
        MachineState::Instantiated => 0,
        MachineState::InitializationMode => 1,
        MachineState::StepComplete => 2,
        MachineState::StepFailed => 3,
        MachineState::Terminated => 4,
        MachineState::Error => 5,
        MachineState::Fatal => 6,
    }
}

fn machine_from_u8(b: u8) -> Option<MachineState> {
    Some(match b {
        0 => MachineState::Instantiated,
        1 => MachineState::InitializationMode,
        2 => MachineState::StepComplete,
        3 => MachineState::StepFailed,
        4 => MachineState::Terminated,
        5 => MachineState::Error,
        _ => return None,
    })
}

fn deserialize<M: Model>(inst: &Instance<M>, b: &[u8]) -> Result<Snapshot<M::State>, String> {
    let mut r = crate::bytes::Reader::new(b);
    let magic = r.take(8)?;
    if magic != SERIAL_MAGIC {
        return Err("not a serialised state of a bubble-cosim FMU".into());
    }
    let rv = r.u32()?;
    if rv != SERIAL_RUNTIME_VERSION {
        return Err(format!(
            "runtime format version {rv}, expected {SERIAL_RUNTIME_VERSION}"
        ));
    }
    let mv = r.u32()?;
    if mv != M::STATE_FORMAT_VERSION {
        return Err(format!(
            "model state format version {mv}, expected {}",
            M::STATE_FORMAT_VERSION
        ));
    }
    let n = r.u32()? as usize;
    let guid = r.take(n)?;
    if guid != inst.guid.as_bytes() {
        return Err(format!(
            "state of another FMU (GUID {}), this one is {}",
            String::from_utf8_lossy(guid),
            inst.guid
        ));
    }
    let machine = machine_from_u8(r.u8()?).ok_or("bad machine state byte")?;
    let terminated = r.u8()? != 0;
    let last_successful_time = r.f64()?;
    let len = r.u64()? as usize;
    let body = r.take(len)?;
    r.finish()?;
    let model = M::deserialize_state(body).map_err(|e| e.message)?;
    Ok(Snapshot {
        magic: SNAPSHOT_MAGIC,
        model,
        machine,
        last_successful_time,
        terminated,
    })
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `state` from this FMU, `size` null or valid.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::SerializeFmuState, |inst| {
            let snap = state as *const Snapshot<M::State>;
            if snap.is_null() || (*snap).magic != SNAPSHOT_MAGIC || size.is_null() {
                return inst.error(F, "FMUstate is not a state of this FMU, or size is null");
            }
            *size = serialize(inst, &*snap).len();
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// `state` from this FMU, `bytes` null or an array of `size` bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::SerializeFmuState, |inst| {
            let snap = state as *const Snapshot<M::State>;
            if snap.is_null() || (*snap).magic != SNAPSHOT_MAGIC || bytes.is_null() {
                return inst.error(
                    F,
                    "FMUstate is not a state of this FMU, or the buffer is null",
                );
            }
            let data = serialize(inst, &*snap);
            if data.len() != size {
                return inst.error(
                    F,
                    &format!("buffer of {size} bytes, the state needs {}", data.len()),
                );
            }
            std::ptr::copy_nonoverlapping(data.as_ptr(), bytes as *mut u8, size);
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2DeSerializeFMUstate`.
///
/// # Safety
/// `bytes` an array of `size` bytes, `state` null or valid.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::DeSerializeFmuState, |inst| {
            if bytes.is_null() || state.is_null() {
                return inst.error(F, "bytes or FMUstate pointer is null");
            }
            let data = std::slice::from_raw_parts(bytes as *const u8, size);
            let snap = match deserialize(inst, data) {
                Ok(s) => s,
                Err(m) => return inst.error(F, &format!("cannot read the state: {m}")),
            };
            let existing = *state as *mut Snapshot<M::State>;
            if !existing.is_null() && (*existing).magic == SNAPSHOT_MAGIC {
                *existing = snap;
            } else {
                *state = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
            }
            fmi2Status_fmi2OK
        })
    }
}
