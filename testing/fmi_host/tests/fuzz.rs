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

use fmi2_slave::Causality;
use fmi_host::fmi2::*;
use fmi_host::{pack_oscillator, pack_scene, take_log, FmuState, Instance, Library, ProductFmu};
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence, TestCaseError, TestRunner};
use std::path::PathBuf;

/// The machine states of the FMI 2.0 Co-Simulation table as a host sees them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum St {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

/// One host call.
#[derive(Debug, Clone)]
enum Op {
    Setup(f64),
    EnterInit,
    ExitInit,
    /// A step from the FMU's time (or a wrong time, `skew != 0`) by `h`.
    DoStep {
        h: f64,
        skew: f64,
    },
    /// Set an input (index into the FMU's inputs) to a value.
    SetInput(usize, f64),
    /// Set every input to one value.
    SetAllInputs(f64),
    /// Set a parameter (index into the FMU's Real parameters) to a value, or (product FMUs) to
    /// its start value times a factor.
    SetParam(usize, f64, f64),
    GetOutputs,
    GetState,
    /// Restore saved state k (modulo the number saved).
    SetState(usize),
    /// Serialise saved state k, flip one byte (or none), deserialise, restore.
    RoundTrip {
        k: usize,
        at: usize,
        flip: u8,
    },
    Terminate,
    Reset,
    CancelStep,
    Status,
}

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -2.0..2.0f64,
        1 => Just(0.0),
        1 => Just(1.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(1e300),
        1 => Just(-1e300),
        1 => Just(1e-300),
        1 => Just(-1.0),
    ]
}

/// Factors of a product FMU's parameter start values: the extremes of a value (1e-300 for a
/// radius) are the scene validation's business (docs/RELIABILITY.md section 5), not the FMI
/// layer's.
fn factor() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.5),
        Just(2.0),
        Just(1.0),
        Just(-1.0),
        Just(0.0),
        Just(f64::NAN),
        Just(f64::INFINITY),
    ]
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        1 => prop_oneof![Just(0.0), Just(0.25), Just(f64::NAN)].prop_map(Op::Setup),
        2 => Just(Op::EnterInit),
        2 => Just(Op::ExitInit),
        8 => (
            prop_oneof![4 => Just(1e-3), 2 => Just(2.5e-4), 1 => Just(0.0), 1 => Just(-1e-3),
                        1 => Just(f64::NAN), 1 => Just(f64::INFINITY)],
            prop_oneof![6 => Just(0.0), 1 => Just(0.5), 1 => Just(-1e-3)],
        )
            .prop_map(|(h, skew)| Op::DoStep { h, skew }),
        3 => (0..64usize, value()).prop_map(|(i, x)| Op::SetInput(i, x)),
        2 => value().prop_map(Op::SetAllInputs),
        2 => (0..64usize, value(), factor()).prop_map(|(i, x, f)| Op::SetParam(i, x, f)),
        2 => Just(Op::GetOutputs),
        2 => Just(Op::GetState),
        2 => (0..8usize).prop_map(Op::SetState),
        2 => (0..8usize, any::<usize>(), prop_oneof![Just(0u8), Just(1u8), Just(0x80u8)])
            .prop_map(|(k, at, flip)| Op::RoundTrip { k, at, flip }),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        1 => Just(Op::CancelStep),
        1 => Just(Op::Status),
    ]
}

/// What the fuzzer knows of one FMU.
struct Target {
    label: &'static str,
    unpacked: PathBuf,
    id: String,
    inputs: Vec<u32>,
    /// (value reference, fixed?) of the Real parameters the fuzzer may set.
    params: Vec<(u32, bool)>,
    /// Their start values, for product FMUs (set as start times a factor).
    starts: Option<Vec<f64>>,
    outputs: Vec<u32>,
}

impl Target {
    fn product(label: &'static str, f: &ProductFmu) -> Target {
        let params: Vec<&fmi2_slave::Variable> = f
            .desc
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter && v.ty == fmi2_slave::VarType::Real)
            .collect();
        Target {
            label,
            unpacked: f.unpacked.clone(),
            id: f.id.clone(),
            inputs: f.reals(Causality::Input),
            params: params
                .iter()
                .map(|v| (v.vr, v.variability == fmi2_slave::Variability::Fixed))
                .collect(),
            starts: Some(
                params
                    .iter()
                    .map(|v| match v.start {
                        Some(fmi2_slave::Value::Real(x)) => x,
                        _ => 1.0,
                    })
                    .collect(),
            ),
            outputs: f.reals(Causality::Output),
        }
    }
}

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

fn check(ok: bool, what: impl FnOnce() -> String) -> Result<(), TestCaseError> {
    if ok {
        Ok(())
    } else {
        Err(TestCaseError::fail(format!(
            "{} (log: {:?})",
            what(),
            take_log()
        )))
    }
}

/// The status of a call the table forbids (error) or allows (`allowed`: the statuses it may give).
fn expect(
    op: &Op,
    status: fmi2Status,
    legal: bool,
    allowed: &[fmi2Status],
) -> Result<(), TestCaseError> {
    check(status != fmi2Status_fmi2Fatal, || {
        format!("{op:?}: fmi2Fatal")
    })?;
    if legal {
        check(allowed.contains(&status), || {
            format!("{op:?}: status {status}, expected one of {allowed:?}")
        })
    } else {
        check(status == fmi2Status_fmi2Error, || {
            format!("{op:?}: illegal in this state but answered {status}")
        })
    }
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
            Op::SetInput(i, x) | Op::SetParam(i, x, _) => {
                let is_input = matches!(op, Op::SetInput(..));
                let x = match (op, &tg.starts) {
                    (Op::SetParam(_, _, f), Some(starts)) if !starts.is_empty() => {
                        starts[i % starts.len()] * f
                    }
                    _ => x,
                };
                let (vr, fixed) = if is_input {
                    if tg.inputs.is_empty() {
                        return Ok(());
                    }
                    (tg.inputs[i % tg.inputs.len()], false)
                } else {
                    if tg.params.is_empty() {
                        return Ok(());
                    }
                    tg.params[i % tg.params.len()]
                };
                let status = inst.set_real(&[vr], &[x]);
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
                let status = inst.set_real(&tg.inputs, &vec![x; tg.inputs.len()]);
                let legal = matches!(s, Instantiated | Init | StepComplete);
                expect(op, status, legal, &[OK, ERR])?;
                check(status != OK || x.is_finite(), || {
                    format!("{op:?}: non-finite accepted")
                })?;
            }
            Op::GetOutputs => {
                let r = inst.get_real(&tg.outputs);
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
        }
        let _ = tg.label;
        take_log();
        Ok(())
    }

    fn outputs_finite(&self, tg: &Target, op: &Op) -> Result<(), TestCaseError> {
        let r = self.inst.get_real(&tg.outputs);
        check(
            r.as_ref().is_ok_and(|v| v.iter().all(|x| x.is_finite())),
            || format!("{op:?} answered fmi2OK but the outputs are {r:?}"),
        )
    }
}

fn fuzz(tg: &Target, cases: u32, max_ops: usize) {
    let lib = Library::load(&tg.unpacked, &tg.id);
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        max_shrink_iters: 64,
        // a fixed seed in CI (the same cases every run); PROPTEST_RNG_SEED=N explores others
        rng_seed: proptest::test_runner::RngSeed::Fixed(
            std::env::var("PROPTEST_RNG_SEED")
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or(0x00f0_5eed),
        ),
        ..Config::default()
    });
    let t0 = std::time::Instant::now();
    let calls = std::cell::Cell::new(0usize);
    let stats = std::cell::Cell::new([0usize; 3]);
    // Most sequences start the way a host does (setup, enter, exit), so that steps are reached.
    let init = [Op::Setup(0.0), Op::EnterInit, Op::ExitInit];
    let sequences = (
        proptest::bool::weighted(0.8),
        proptest::collection::vec(op(), 1..max_ops),
    )
        .prop_map(move |(prefix, ops)| {
            if prefix {
                init.iter().cloned().chain(ops).collect()
            } else {
                ops
            }
        });
    let result = runner.run(&sequences, |ops: Vec<Op>| {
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
        calls.set(calls.get() + ops.len());
        let mut s = stats.get();
        (0..3).for_each(|k| s[k] += h.stats[k]);
        stats.set(s);
        for sv in h.saved.drain(..) {
            h.inst.free_state(sv.s);
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{}: {e}", tg.label);
    }
    let [ok, discard, error] = stats.get();
    eprintln!(
        "{}: {cases} sequences, {} calls, steps: {ok} fmi2OK, {discard} fmi2Discard, {error} fmi2Error; {:.1} s",
        tg.label,
        calls.get(),
        t0.elapsed().as_secs_f64()
    );
}

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("bcosim-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn oscillator_keeps_the_status_contract_under_random_calls() {
    let unpacked = pack_oscillator(&dir());
    use oscillator::vr;
    let tg = Target {
        label: "oscillator",
        unpacked,
        id: "oscillator".into(),
        inputs: vec![vr::FORCE],
        // Not dt_internal: its sub-step count is h / dt_internal (a test model's choice).
        params: vec![
            (vr::MASS, false),
            (vr::STIFFNESS, false),
            (vr::DAMPING, false),
            (vr::X0, false),
            (vr::V0, false),
        ],
        outputs: vec![vr::X, vr::V, vr::ENERGY, vr::NATURAL_FREQUENCY],
        starts: None,
    };
    // The oscillator's parameters are tunable or fixed as its modelDescription says.
    let desc = <oscillator::Oscillator as fmi2_slave::Model>::describe(None).unwrap();
    let tg = Target {
        params: tg
            .params
            .iter()
            .map(|&(vr, _)| {
                let v = desc.variables.iter().find(|v| v.vr == vr).unwrap();
                (vr, v.variability == fmi2_slave::Variability::Fixed)
            })
            .collect(),
        ..tg
    };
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
