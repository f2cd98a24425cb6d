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
                owner: owner_of(&inst.guid),
                model: inst.model.get_state(),
                machine: inst.state,
                last_successful_time: inst.last_successful_time,
                terminated: inst.terminated,
            };
            let existing = *state as *mut Snapshot<M::State>;
            if ours(inst, existing) {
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
            if !ours(inst, snap) {
                let msg = format!(
                    "FMUstate is null or not a state of this FMU (another FMU's or another scene's); this instance is the FMU with {}",
                    identity(inst)
                );
                return inst.error(F, &msg);
            }
            let s = &*snap;
            if let Err(e) = inst.model.restore_state(&s.model) {
                return inst.error(F, &format!("the state is refused: {e}"));
            }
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
            if !ours(inst, snap) {
                return inst.error(F, "not a state of this FMU");
            }
            (*snap).magic = 0;
            drop(Box::from_raw(snap));
            *state = std::ptr::null_mut();
            fmi2Status_fmi2OK
        })
    }
}

/// Is `snap` a live snapshot made by an instance of this FMU (same GUID)? Reads only the
/// `repr(C)` prefix that snapshots of every model share.
///
/// # Safety
/// `snap` null or pointing to at least the prefix of a [`Snapshot`] (of any model).
unsafe fn ours<M: Model, S>(inst: &Instance<M>, snap: *const Snapshot<S>) -> bool {
    // SAFETY: per the contract; magic and owner are the first two fields of every Snapshot.
    !snap.is_null()
        && unsafe { (*snap).magic == SNAPSHOT_MAGIC && (*snap).owner == owner_of(&inst.guid) }
}

/// The identity sealed into a serialised state: the GUID, and the modelName, which names the model
/// and its scene for the refusal message. Comparing it compares GUIDs: the modelName is part of
/// the modelDescription that the GUID hashes.
fn identity<M: Model>(inst: &Instance<M>) -> String {
    format!("GUID {} (modelName '{}')", inst.guid, inst.desc.model_name)
}

/// The serialised form: a sealed envelope ([`crate::bytes::seal`]) with the FMU's [`identity`]
/// (another FMU, or the same FMU of another scene, has another GUID), the runtime's
/// version and a checksum over every byte; its body holds the model's format version, the
/// machine state, the terminated flag, the last successful time and the model's own bytes.
fn serialize<M: Model>(inst: &Instance<M>, s: &Snapshot<M::State>) -> Vec<u8> {
    let mut w = crate::bytes::Writer::new();
    w.u32(M::STATE_FORMAT_VERSION)
        .u8(machine_to_u8(s.machine))
        .put(&s.terminated)
        .f64(s.last_successful_time)
        .blob(&M::serialize_state(&s.model));
    crate::bytes::seal(&identity(inst), SERIAL_RUNTIME_VERSION, &w.buf)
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
        MachineState::ConfigurationMode => 7,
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
        7 => MachineState::ConfigurationMode,
        _ => return None,
    })
}

fn deserialize<M: Model>(inst: &Instance<M>, b: &[u8]) -> Result<Snapshot<M::State>, String> {
    let ours = identity(inst);
    let body = crate::bytes::open(&ours, SERIAL_RUNTIME_VERSION, b).map_err(|e| {
        // the checksum held, the identity differs: name both FMUs
        match crate::bytes::sealed_identity(b) {
            Some(theirs) if e.starts_with("a state of model") => format!(
                "this state was saved by the FMU with {theirs}, this instance is the FMU with {ours}: a state of another FMU or of another scene is refused"
            ),
            _ => e,
        }
    })?;
    let mut r = crate::bytes::Reader::new(body);
    let mv = r.u32()?;
    if mv != M::STATE_FORMAT_VERSION {
        return Err(format!(
            "model state format version {mv}, expected {}",
            M::STATE_FORMAT_VERSION
        ));
    }
    let m = r.u8()?;
    let machine = machine_from_u8(m).ok_or_else(|| format!("bad machine state byte {m}"))?;
    let terminated = r.get::<bool>()?;
    let last_successful_time = r.f64()?;
    if !last_successful_time.is_finite() {
        return Err(format!(
            "last successful time {last_successful_time} is not finite"
        ));
    }
    let model_bytes = r.blob()?;
    r.finish()?;
    let model = M::deserialize_state(model_bytes).map_err(|e| e.message)?;
    inst.model.check_state(&model).map_err(|e| e.message)?;
    Ok(Snapshot {
        magic: SNAPSHOT_MAGIC,
        owner: owner_of(&inst.guid),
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
            if !ours(inst, snap) || size.is_null() {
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
            if !ours(inst, snap) || bytes.is_null() {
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
            if ours(inst, existing) {
                *existing = snap;
            } else {
                *state = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
            }
            fmi2Status_fmi2OK
        })
    }
}
