// raw C calls into the FMUs under test
#![allow(unsafe_code)]
//! Property test of the FMI status contract (docs/RELIABILITY.md section 6): random call sequences
//! with random inputs and parameters (NaN, infinities, 1e300, tiny and ordinary values), FMU states
//! saved, restored, serialised and corrupted, driven through the raw binding into the oscillator
//! test FMU and the product FMUs (fluid, FE structure, membrane). For every call:
//!
//! - the host process survives and no call answers fmi2Fatal, fmi2Warning or fmi2Pending;
//! - a call the FMI state table forbids in the current state answers fmi2Error;
//! - the machine state follows the table (tracked here independently of the FMU);
//! - after a step that answered fmi2OK every output can be read and is finite (fmi2GetReal
//!   refuses non-finite values), i.e. no state goes non-finite behind fmi2OK.
//!
//! Bounded: a fixed number of cases per FMU (a few seconds each in the optimised test profile),
//! no persisted failure files.

use fmi_host::fmi2::*;
use fmi_host::fuzz::{check, expect, refs, run, sequences, Op, St, Target};
use fmi_host::{pack_oscillator, pack_scene, take_log, FmiVersion, FmuState, Instance, Library};
use proptest::test_runner::TestCaseError;
use std::path::PathBuf;

/// A saved FMU state with the machine state, time and experiment start it was taken in (a state
/// restored in Initialization Mode exits it at its own start time).
struct Saved {
    s: FmuState,
    st: St,
    t: f64,
    start: f64,
}

struct Host<'l> {
    inst: Instance<'l>,
    st: St,
    /// The FMU's time as the host tracks it (start time, then + h per completed step).
    t: f64,
    start: f64,
    saved: Vec<Saved>,
    /// Steps answered fmi2OK, fmi2Discard, fmi2Error.
    stats: [usize; 3],
}

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERR: fmi2Status = fmi2Status_fmi2Error;
const DISCARD: fmi2Status = fmi2Status_fmi2Discard;

impl Host<'_> {
    fn apply(&mut self, tg: &Target, op: &Op) -> Result<(), TestCaseError> {
        use St::*;
        let s = self.st;
        let inst = &self.inst;
        match *op {
            Op::Setup(start) => {
                let status = inst.setup(start);
                expect(op, status, s == Instantiated, &[OK, ERR])?;
                check(status != OK || start.is_finite(), || {
                    "NaN start accepted".into()
                })?;
                if status == OK {
                    self.start = start;
                    self.t = start;
                }
            }
            Op::EnterInit => {
                let status = inst.enter_init();
                expect(op, status, s == Instantiated, &[OK, ERR])?;
                self.st = match status {
                    OK => Init,
                    _ if s == Instantiated => Error,
                    _ => s,
                };
            }
            Op::ExitInit => {
                let status = inst.exit_init();
                expect(op, status, s == Init, &[OK, ERR])?;
                if s == Init {
                    self.st = if status == OK { StepComplete } else { Error };
                    self.t = self.start;
                }
                if status == OK {
                    self.outputs_finite(tg, op)?;
                }
            }
            Op::DoStep { h, skew } => {
                let t = self.t + skew;
                let status = inst.do_step(t, h);
                let args_ok = h.is_finite() && h > 0.0 && skew == 0.0;
                let legal = s == StepComplete;
                expect(op, status, legal, &[OK, ERR, DISCARD])?;
                self.stats[match status {
                    OK => 0,
                    DISCARD => 1,
                    _ => 2,
                }] += 1;
                if legal && !args_ok {
                    check(status == ERR, || format!("{op:?}: bad arguments accepted"))?;
                } else if legal {
                    match status {
                        OK => {
                            self.t += h;
                            self.outputs_finite(tg, op)?;
                            check(inst.terminated() == Ok(false), || {
                                "terminated after OK".into()
                            })?;
                        }
                        DISCARD => {
                            self.st = StepFailed;
                            check(inst.terminated() == Ok(true), || {
                                "fmi2Discard without fmi2Terminated".into()
                            })?;
                        }
                        _ => self.st = Error,
                    }
                }
            }
            Op::SetInput(..) | Op::SetParam(..) => {
                let Some((var, fixed, x)) = tg.target_of(op) else {
                    return Ok(());
                };
                let status = inst.set_real(&[var.vr], &[x]);
                let legal = if fixed {
                    matches!(s, Instantiated | Init)
                } else {
                    matches!(s, Instantiated | Init | StepComplete)
                };
                expect(op, status, legal, &[OK, ERR])?;
                check(status != OK || x.is_finite(), || {
                    format!("{op:?}: non-finite accepted")
                })?;
            }
            Op::SetAllInputs(x) => {
                if tg.inputs.is_empty() {
                    return Ok(());
                }
                let (vr, n) = refs(&tg.inputs);
                let status = inst.set_real(&vr, &vec![x; n]);
                let legal = matches!(s, Instantiated | Init | StepComplete);
                expect(op, status, legal, &[OK, ERR])?;
                check(status != OK || x.is_finite(), || {
                    format!("{op:?}: non-finite accepted")
                })?;
            }
            Op::GetOutputs => {
                let r = inst.get_real(&refs(&tg.outputs).0);
                let legal = !matches!(s, Instantiated);
                let status = r.as_ref().err().copied().unwrap_or(OK);
                expect(op, status, legal, &[OK, ERR])?;
                if let Ok(v) = r {
                    check(v.iter().all(|x| x.is_finite()), || {
                        "non-finite output read".into()
                    })?;
                }
            }
            Op::GetState => {
                if self.saved.len() < 8 {
                    let st = inst.get_state();
                    self.saved.push(Saved {
                        s: st,
                        st: s,
                        t: self.t,
                        start: self.start,
                    });
                }
            }
            Op::SetState(k) => {
                if self.saved.is_empty() {
                    return Ok(());
                }
                let sv = &self.saved[k % self.saved.len()];
                let status = inst.set_state(sv.s);
                expect(op, status, true, &[OK])?;
                self.st = sv.st;
                self.t = sv.t;
                self.start = sv.start;
            }
            Op::RoundTrip { k, at, flip } => {
                if self.saved.is_empty() {
                    return Ok(());
                }
                let sv = &self.saved[k % self.saved.len()];
                let mut bytes = inst.serialize(sv.s);
                let i = at % bytes.len();
                bytes[i] ^= flip;
                let (sst, st_t, st_start) = (sv.st, sv.t, sv.start);
                match inst.deserialize(&bytes) {
                    Ok(d) => {
                        check(flip == 0, || {
                            format!("{op:?}: a corrupted state was accepted")
                        })?;
                        let status = inst.set_state(d);
                        inst.free_state(d);
                        expect(op, status, true, &[OK])?;
                        self.st = sst;
                        self.t = st_t;
                        self.start = st_start;
                    }
                    Err(status) => {
                        expect(op, status, true, &[ERR])?;
                        check(flip != 0, || format!("{op:?}: an intact state was refused"))?;
                    }
                }
            }
            Op::Terminate => {
                let status = inst.terminate();
                let legal = matches!(s, StepComplete | StepFailed | Error);
                expect(op, status, legal, &[OK])?;
                if status == OK {
                    self.st = Terminated;
                }
            }
            Op::Reset => {
                let status = inst.reset();
                expect(op, status, true, &[OK])?;
                self.st = Instantiated;
                self.start = 0.0;
                self.t = 0.0;
            }
            Op::CancelStep => {
                // SAFETY: a valid instance.
                let status = unsafe { inst.lib.b.fmi2CancelStep(inst.c) };
                expect(op, status, false, &[])?;
            }
            Op::Status => {
                let r = inst.last_successful_time();
                let legal = matches!(s, StepComplete | StepFailed | Terminated);
                let status = r.err().unwrap_or(OK);
                expect(op, status, legal, &[OK])?;
            }
            Op::EnterInitAt(_)
            | Op::EnterConfig
            | Op::ExitConfig
            | Op::GetOutputsShort
            | Op::SetSize(..)
            | Op::GetTime
            | Op::SetTime(_)
            | Op::NotProvided => unreachable!("{op:?}: an FMI 3.0 call"),
        }
        let _ = tg.label;
        take_log();
        Ok(())
    }

    fn outputs_finite(&self, tg: &Target, op: &Op) -> Result<(), TestCaseError> {
        let r = self.inst.get_real(&refs(&tg.outputs).0);
        check(
            r.as_ref().is_ok_and(|v| v.iter().all(|x| x.is_finite())),
            || format!("{op:?} answered fmi2OK but the outputs are {r:?}"),
        )
    }
}

fn fuzz(tg: &Target, cases: u32, max_ops: usize) {
    let lib = Library::load(&tg.unpacked, &tg.id);
    run(tg.label, cases, sequences(FmiVersion::V2, max_ops), |ops| {
        let mut h = Host {
            inst: lib.instance(tg.label),
            st: St::Instantiated,
            t: 0.0,
            start: 0.0,
            saved: Vec::new(),
            stats: [0; 3],
        };
        for op in &ops {
            h.apply(tg, op)?;
        }
        for sv in h.saved.drain(..) {
            h.inst.free_state(sv.s);
        }
        Ok((ops.len(), h.stats))
    });
}

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("bcosim-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn oscillator_keeps_the_status_contract_under_random_calls() {
    let tg = Target::oscillator("oscillator", pack_oscillator(&dir()));
    fuzz(&tg, 1000, 40);
}

#[test]
fn product_fmus_keep_the_status_contract_under_random_calls() {
    let d = dir();
    let coarse = ["bubble.panels=12"];
    let fe = pack_scene(&d, "fe", "membrane_dz", &coarse);
    let mem = pack_scene(
        &d,
        "membrane",
        "membrane_dz",
        &["bubble.panels=12", "structure.model=membrane"],
    );
    for tg in [
        Target::product("fluid (membrane_dz)", &fe[0]),
        Target::product("FE structure (membrane_dz)", &fe[1]),
        Target::product("membrane (membrane_dz)", &mem[1]),
    ] {
        fuzz(&tg, 256, 40);
    }
}
