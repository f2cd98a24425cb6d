// raw C calls into the FMUs under test
#![allow(unsafe_code)]
//! The FMI 3.0 face of the export layer through the raw fmi3 binding (docs/RELIABILITY.md
//! sections 6 and 7; the design: `crates/fmi2_slave/src/fmi3/mod.rs`):
//!
//! - the status contract under random call sequences, as `tests/fuzz.rs` checks it for FMI 2.0
//!   (the same generators, `fmi_host::fuzz`), against an independent copy of the FMI 3.0
//!   Co-Simulation table: Instantiated -> (Configuration Mode) -> Initialization Mode -> Step
//!   Mode -> Terminated; no call answers fmi3Fatal, a forbidden call answers fmi3Error, after an
//!   fmi3OK step every output (arrays too) is finite, a step that ends the simulation says so
//!   with `terminateSimulation` (an early return where the host allows it, else fmi3Discard);
//! - FMU states serialised in one instance continue bit for bit in a fresh one;
//! - the rules of array variables, structural parameters and `time`, and the refusal of what
//!   the FMU does not provide (Event Mode, Model Exchange, other types);
//! - the end of the bubble as an early return or a discard.

use fmi2_slave::fmi3::view::{View, TIME_VR};
use fmi_host::fmi3::{FmuState3, Instance3, Library3, Options, DISCARD, ERROR as ERR, OK};
use fmi_host::fuzz::{check, expect, refs, run, sequences, Op, St, Target};
use fmi_host::{pack_oscillator_as, pack_scene_as, take_log, FmiVersion, ProductFmu};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::OnceLock;

/// Early returns seen by the fuzzer (both ends of a step must be exercised).
static EARLY_RETURNS: AtomicUsize = AtomicUsize::new(0);
/// Steps that ended with fmi3Discard where early return was allowed (a state gone non-finite).
static NON_FINITE_ENDS: AtomicUsize = AtomicUsize::new(0);

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("bcosim-fmi3-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

// ---------------------------------------------------------------------------------------------
// The status contract under random calls

/// A saved FMU state with the machine state, time and start it was taken in.
struct Saved {
    s: FmuState3,
    st: St,
    t: f64,
    start: f64,
}

struct Host<'l> {
    inst: Instance3<'l>,
    /// The earlyReturnAllowed the instance was made with.
    early: bool,
    st: St,
    /// The FMU's time as the host tracks it (start time, then + h per completed step).
    t: f64,
    start: f64,
    saved: Vec<Saved>,
    /// Steps answered fmi3OK, ended (early return or fmi3Discard), fmi3Error.
    stats: [usize; 3],
}

impl Host<'_> {
    fn apply(&mut self, tg: &Target, op: &Op) -> Result<(), TestCaseError> {
        use St::*;
        let s = self.st;
        let inst = &self.inst;
        match *op {
            Op::EnterInitAt(start) => {
                let status = inst.enter_init(start);
                let legal = s == Instantiated;
                expect(op, status, legal, &[OK, ERR])?;
                check(status != OK || start.is_finite(), || {
                    "a non-finite start time accepted".into()
                })?;
                if legal {
                    self.st = match status {
                        OK => Init,
                        // refused before anything happened: still Instantiated
                        _ if !start.is_finite() => Instantiated,
                        _ => Error,
                    };
                    if status == OK {
                        self.start = start;
                        self.t = start;
                    }
                }
            }
            Op::EnterConfig => {
                let status = inst.enter_configuration_mode();
                expect(op, status, s == Instantiated, &[OK])?;
                if status == OK {
                    self.st = ConfigurationMode;
                }
            }
            Op::ExitConfig => {
                let status = inst.exit_configuration_mode();
                expect(op, status, s == ConfigurationMode, &[OK])?;
                if status == OK {
                    self.st = Instantiated;
                }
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
                let r = inst.do_step(t, h);
                let status = r.status;
                let args_ok = h.is_finite() && h > 0.0 && skew == 0.0;
                let legal = s == StepComplete;
                expect(op, status, legal, &[OK, ERR, DISCARD])?;
                let ended = status == DISCARD || (status == OK && r.early_return);
                self.stats[if ended {
                    1
                } else if status == OK {
                    0
                } else {
                    2
                }] += 1;
                if legal && !args_ok {
                    check(status == ERR, || format!("{op:?}: bad arguments accepted"))?;
                } else if legal {
                    check(!r.event_handling_needed, || {
                        format!("{op:?}: eventHandlingNeeded without Event Mode")
                    })?;
                    match status {
                        OK if r.early_return => {
                            check(self.early, || {
                                format!("{op:?}: an early return the host did not allow")
                            })?;
                            check(r.terminate, || {
                                format!("{op:?}: early return without terminateSimulation")
                            })?;
                            // (< t + h at the end of the bubble, see
                            // `the_collapse_is_an_early_return_or_a_discard`; a state that
                            // went non-finite is a discard at t, see
                            // `a_non_finite_end_of_step_returns_before_the_end_of_the_step`)
                            check(r.last_time >= t && r.last_time <= t + h, || {
                                format!(
                                    "{op:?}: early return at {} of [{t}, {}]",
                                    r.last_time,
                                    t + h
                                )
                            })?;
                            self.st = StepFailed;
                            EARLY_RETURNS.fetch_add(1, Ordering::Relaxed);
                        }
                        OK => {
                            check(!r.terminate && r.last_time == t + h, || {
                                format!("{op:?}: fmi3OK with {r:?}")
                            })?;
                            self.t += h;
                            self.outputs_finite(tg, op)?;
                        }
                        DISCARD => {
                            // where early return is allowed, only a state gone non-finite is a
                            // discard (there is no valid state to return early to), and it
                            // reports the step's start
                            check(!self.early || r.last_time == t, || {
                                format!(
                                    "{op:?}: fmi3Discard at {} where early return is allowed",
                                    r.last_time
                                )
                            })?;
                            check(r.terminate && !r.early_return, || {
                                format!("{op:?}: fmi3Discard with {r:?}")
                            })?;
                            if self.early {
                                NON_FINITE_ENDS.fetch_add(1, Ordering::Relaxed);
                            }
                            check(r.last_time >= t && r.last_time <= t + h, || {
                                format!("{op:?}: discarded at {} of [{t}, {}]", r.last_time, t + h)
                            })?;
                            self.st = StepFailed;
                        }
                        _ => self.st = Error,
                    }
                }
            }
            Op::SetInput(..) | Op::SetParam(..) => {
                let Some((var, fixed, x)) = tg.target_of(op) else {
                    return Ok(());
                };
                let status = inst.set_float64(&[var.vr], &vec![x; var.len]);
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
                let status = inst.set_float64(&vr, &vec![x; n]);
                let legal = matches!(s, Instantiated | Init | StepComplete);
                expect(op, status, legal, &[OK, ERR])?;
                check(status != OK || x.is_finite(), || {
                    format!("{op:?}: non-finite accepted")
                })?;
            }
            Op::GetOutputs => {
                let (vr, n) = refs(&tg.outputs);
                let r = inst.get_float64_n(&vr, n);
                let legal = !matches!(s, Instantiated | ConfigurationMode);
                let status = r.as_ref().err().copied().unwrap_or(OK);
                expect(op, status, legal, &[OK, ERR])?;
                if let Ok(v) = r {
                    check(v.iter().all(|x| x.is_finite()), || {
                        "non-finite output read".into()
                    })?;
                }
            }
            Op::GetOutputsShort => {
                let (vr, n) = refs(&tg.outputs);
                if n == 0 {
                    return Ok(());
                }
                let status = inst.get_float64_n(&vr, n - 1).err().unwrap_or(OK);
                expect(op, status, false, &[])?;
            }
            Op::SetSize(k, d) => {
                if tg.sizes.is_empty() {
                    return Ok(());
                }
                let (vr, len) = tg.sizes[k % tg.sizes.len()];
                let got = inst.get_uint64(&[vr]);
                check(got == Ok(vec![len]), || format!("{op:?}: read {got:?}"))?;
                let status = inst.set_uint64(&[vr], &[len + d]);
                let legal = matches!(s, Instantiated | ConfigurationMode) && d == 0;
                expect(op, status, legal, &[OK])?;
            }
            Op::GetTime => {
                let r = inst.get_float64(&[TIME_VR]);
                let legal = !matches!(s, Instantiated | ConfigurationMode);
                let status = r.as_ref().err().copied().unwrap_or(OK);
                expect(op, status, legal, &[OK])?;
                if let (Ok(v), Init | StepComplete) = (&r, s) {
                    check(v[0] == self.t, || {
                        format!("{op:?}: time {} where the host is at {}", v[0], self.t)
                    })?;
                }
            }
            Op::SetTime(x) => {
                let status = inst.set_float64(&[TIME_VR], &[x]);
                expect(op, status, false, &[])?;
            }
            Op::GetState => {
                if self.saved.len() < 8 {
                    let r = inst.try_get_state();
                    let status = r.err().unwrap_or(OK);
                    expect(op, status, s != ConfigurationMode, &[OK])?;
                    if let Ok(st) = r {
                        self.saved.push(Saved {
                            s: st,
                            st: s,
                            t: self.t,
                            start: self.start,
                        });
                    }
                }
            }
            Op::SetState(k) => {
                if self.saved.is_empty() {
                    return Ok(());
                }
                let sv = &self.saved[k % self.saved.len()];
                let status = inst.set_state(sv.s);
                let legal = s != ConfigurationMode;
                expect(op, status, legal, &[OK])?;
                if legal {
                    self.st = sv.st;
                    self.t = sv.t;
                    self.start = sv.start;
                }
            }
            Op::RoundTrip { k, at, flip } => {
                // (no state function is legal in Configuration Mode: SetState checks that)
                if self.saved.is_empty() || s == ConfigurationMode {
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
            Op::NotProvided => {
                // SAFETY: a valid instance.
                let status = unsafe { inst.lib.b.fmi3EnterEventMode(inst.c) };
                expect(op, status, false, &[])?;
            }
            Op::Setup(_) | Op::EnterInit | Op::CancelStep | Op::Status => {
                unreachable!("{op:?}: an FMI 2.0 call")
            }
        }
        take_log();
        Ok(())
    }

    fn outputs_finite(&self, tg: &Target, op: &Op) -> Result<(), TestCaseError> {
        let (vr, n) = refs(&tg.outputs);
        let r = self.inst.get_float64_n(&vr, n);
        check(
            r.as_ref().is_ok_and(|v| v.iter().all(|x| x.is_finite())),
            || format!("{op:?} answered fmi3OK but the outputs are {r:?}"),
        )
    }
}

fn fuzz(tg: &Target, cases: u32, max_ops: usize) {
    let lib = Library3::load(&tg.unpacked, &tg.id);
    let cases_of = (any::<bool>(), sequences(FmiVersion::V3, max_ops));
    run(tg.label, cases, cases_of, |(early, ops)| {
        let o = Options {
            early_return_allowed: early,
            ..Options::default()
        };
        let mut h = Host {
            inst: lib.instance_with(tg.label, o),
            early,
            st: St::Instantiated,
            t: 0.0,
            start: 0.0,
            saved: Vec::new(),
            stats: [0; 3],
        };
        for op in &ops {
            h.apply(tg, op)?;
        }
        // (no state function is legal in Configuration Mode)
        if h.st == St::ConfigurationMode {
            assert_eq!(h.inst.exit_configuration_mode(), OK);
        }
        for sv in h.saved.drain(..) {
            h.inst.free_state(sv.s);
        }
        Ok((ops.len(), h.stats))
    });
}

#[test]
fn fmi3_oscillator_keeps_the_status_contract_under_random_calls() {
    let tg = Target::oscillator(
        "oscillator (FMI 3.0)",
        pack_oscillator_as(&dir(), FmiVersion::V3),
    );
    fuzz(&tg, 1000, 40);
    // The random cases end by a state gone non-finite (huge forces), which is a discard even
    // where early return is allowed; the model's own end as an early return is
    // `fmi3_an_ended_step_is_an_early_return_or_a_discard`.
    let (early, ends) = (
        EARLY_RETURNS.load(Ordering::Relaxed),
        NON_FINITE_ENDS.load(Ordering::Relaxed),
    );
    eprintln!("{early} early returns, {ends} non-finite ends where early return was allowed");
    assert!(
        ends > 0,
        "no case reached a non-finite end where early return was allowed"
    );
}

#[test]
fn fmi3_product_fmus_keep_the_status_contract_under_random_calls() {
    let d = dir();
    let coarse = ["bubble.panels=12"];
    let fe = pack_scene_as(&d, "fe", "membrane_dz", &coarse, FmiVersion::V3);
    let mem = pack_scene_as(
        &d,
        "membrane",
        "membrane_dz",
        &["bubble.panels=12", "structure.model=membrane"],
        FmiVersion::V3,
    );
    for tg in [
        Target::product("fluid (membrane_dz, FMI 3.0)", &fe[0]),
        Target::product("FE structure (membrane_dz, FMI 3.0)", &fe[1]),
        Target::product("membrane (membrane_dz, FMI 3.0)", &mem[1]),
    ] {
        assert!(
            !tg.sizes.is_empty() && tg.inputs.iter().any(|v| v.len > 1),
            "{}: the interface is an array with its size",
            tg.label
        );
        fuzz(&tg, 256, 40);
    }
}

// ---------------------------------------------------------------------------------------------
// States, arrays, what is not provided, the end of the bubble

/// The FMI 3.0 FMUs of compliant_sphere (fluid, FE structure), packed once per test process.
fn compliant_sphere() -> &'static [ProductFmu] {
    static P: OnceLock<Vec<ProductFmu>> = OnceLock::new();
    P.get_or_init(|| {
        let coarse = ["bubble.panels=16"];
        pack_scene_as(&dir(), "cs", "compliant_sphere", &coarse, FmiVersion::V3)
    })
}

const H: f64 = 1e-3;

/// The value reference of the array `base` (its first element's) and the input values of step
/// `k`: a structure gets a pressure above ambient that grows with k, a fluid a small normal
/// velocity of its interface.
fn inputs(fmu: &ProductFmu, k: usize) -> (u32, Vec<f64>) {
    let base = if fmu.id == "bubble_fluid" { "vn" } else { "p" };
    let el = fmu.array(base);
    let n = el.len();
    let v = (0..n)
        .map(|i| {
            if base == "vn" {
                1e-3 * (k as f64 + 1.0) * (1.0 + i as f64 / 10.0)
            } else {
                1.0 + 0.05 * (k as f64 + 1.0) * (1.0 - i as f64 / n as f64)
            }
        })
        .collect();
    (el[0], v)
}

/// Steps `from..to` (each one fmi3SetFloat64 of the input array and one fmi3DoStep); every
/// output (the arrays whole) after each step, as bit patterns.
fn steps(fmu: &ProductFmu, inst: &Instance3<'_>, from: usize, to: usize) -> Vec<Vec<u64>> {
    let (outs, n) = refs(&Target::product("", fmu).outputs);
    (from..to)
        .map(|k| {
            let (vr, v) = inputs(fmu, k);
            assert_eq!(inst.set_float64(&[vr], &v), OK, "{:?}", take_log());
            let r = inst.do_step(k as f64 * H, H);
            assert!(
                r.status == OK && !r.terminate && !r.early_return,
                "{} step {k}: {r:?} {:?}",
                fmu.id,
                take_log()
            );
            assert_eq!(r.last_time, (k + 1) as f64 * H);
            inst.get_float64_n(&outs, n)
                .unwrap()
                .iter()
                .map(|x| x.to_bits())
                .collect()
        })
        .collect()
}

#[test]
fn fmi3_a_state_serialised_into_a_fresh_instance_continues_bit_for_bit() {
    for fmu in compliant_sphere() {
        let lib = fmu.load3();
        let a = lib.instance("uninterrupted");
        a.initialise();
        steps(fmu, &a, 0, 3);
        let s = a.get_state();
        let bytes = a.serialize(s);
        a.free_state(s);
        let reference = steps(fmu, &a, 3, 6);
        // What fmusim --initial-fmu-state-file does: instantiate, deserialise, set, step.
        let b = lib.instance("restored");
        let s = b
            .deserialize(&bytes)
            .unwrap_or_else(|e| panic!("{}: deserialise: {e} {:?}", fmu.id, take_log()));
        assert_eq!(b.set_state(s), OK, "{}: {:?}", fmu.id, take_log());
        b.free_state(s);
        assert_eq!(b.get_float64(&[TIME_VR]), Ok(vec![3.0 * H]), "{}", fmu.id);
        let continued = steps(fmu, &b, 3, 6);
        assert!(
            continued == reference,
            "{}: the restored run differs",
            fmu.id
        );
        assert_eq!(
            a.get_float64(&[TIME_VR]),
            b.get_float64(&[TIME_VR]),
            "{}",
            fmu.id
        );
        // A corrupted state is refused with fmi3Error, and the fresh instance is unharmed.
        let mut bad = bytes.clone();
        let mid = bad.len() / 2;
        bad[mid] ^= 0x01;
        take_log();
        assert_eq!(b.deserialize(&bad).err(), Some(ERR), "{}", fmu.id);
        assert!(
            fmi_host::log_contains("fmi3DeserializeFMUState"),
            "{}: {:?}",
            fmu.id,
            take_log()
        );
        steps(fmu, &b, 6, 7);
    }
}

#[test]
fn fmi3_arrays_structural_parameters_and_time_follow_the_standard() {
    let fmu = &compliant_sphere()[0];
    let lib = fmu.load3();
    let view = View::new(&fmu.desc).unwrap();
    let (p, vn) = (fmu.array("p"), fmu.array("vn"));
    let n = p.len();
    assert!(n > 1 && vn.len() == n);
    let size = view
        .vars
        .iter()
        .find(|v| v.name == "n_interface")
        .expect("the structural parameter n_interface")
        .vr;
    let nn = n as u64;
    let a = lib.instance("arrays");
    let refused = |status: u32, says: &str| {
        assert_eq!(status, ERR, "expected fmi3Error: {says}");
        assert!(fmi_host::log_contains(says), "{says}: {:?}", take_log());
        take_log();
    };
    take_log();

    // A structural parameter: read (UInt64) in any state, set only to its own value, and only
    // in Instantiated or Configuration Mode.
    assert_eq!(a.get_uint64(&[size]), Ok(vec![nn]));
    assert_eq!(a.set_uint64(&[size], &[nn]), OK);
    refused(
        a.set_uint64(&[size], &[nn + 1]),
        &format!("structural parameter n_interface (vr {size}) is {n}"),
    );
    assert_eq!(a.enter_configuration_mode(), OK);
    assert_eq!(a.set_uint64(&[size], &[nn]), OK);
    refused(a.set_uint64(&[size], &[0]), "it cannot be 0");
    refused(
        a.set_float64(&[vn[0]], &vec![0.0; n]),
        "not allowed in state ConfigurationMode",
    );
    assert_eq!(a.exit_configuration_mode(), OK);
    a.initialise();
    refused(
        a.set_uint64(&[size], &[nn]),
        "not allowed in state StepComplete",
    );
    assert_eq!(a.get_uint64(&[size]), Ok(vec![nn]));

    // An array moves all its elements: nValues must count them.
    let all = a.get_float64_n(&[p[0]], n).unwrap();
    assert!(all.iter().all(|x| x.is_finite()));
    for bad in [0, 1, n - 1, n + 1] {
        refused(
            a.get_float64_n(&[p[0]], bad).err().unwrap_or(OK),
            &format!("fmi3GetFloat64: nValues is {bad}, but the 1 variables hold {n} values"),
        );
    }
    let both = a.get_float64_n(&[p[0], vn[0]], 2 * n).unwrap();
    assert_eq!(both[..n], all[..]);
    assert_eq!(both[n..], a.get_float64_n(&[vn[0]], n).unwrap()[..]);
    // An element's own value reference is no FMI 3.0 variable.
    refused(
        a.get_float64(&[p[1]]).err().unwrap_or(OK),
        &format!("unknown value reference {}", p[1]),
    );
    refused(
        a.set_float64(&[vn[0]], &vec![1e-3; n - 1]),
        &format!("nValues is {}", n - 1),
    );

    // Non-finite input values are refused (the element named by its FMI 2.0 scalar).
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut v = vec![1e-3; n];
        v[n / 2] = x;
        refused(
            a.set_float64(&[vn[0]], &v),
            &format!(
                "fmi3SetFloat64: value {x} for vr {} is not finite",
                vn[n / 2]
            ),
        );
    }

    // `time` is the model time and cannot be set.
    assert_eq!(a.get_float64(&[TIME_VR]), Ok(vec![0.0]));
    refused(a.set_float64(&[TIME_VR], &[1.0]), "it cannot be set");
    assert_eq!(a.set_float64(&[vn[0]], &vec![1e-3; n]), OK);
    assert_eq!(a.do_step(0.0, H).status, OK, "{:?}", take_log());
    assert_eq!(a.get_float64(&[TIME_VR]), Ok(vec![H]));

    // Unknown value references and other types.
    refused(
        a.get_float64(&[999_999]).err().unwrap_or(OK),
        "unknown value reference 999999 (no Float64 variable has it)",
    );
    refused(
        a.get_float32(&[p[0]]).err().unwrap_or(OK),
        &format!(
            "unknown value reference {} (no Float32 variable has it)",
            p[0]
        ),
    );
    refused(
        a.get_float64(&[size]).err().unwrap_or(OK),
        &format!("unknown value reference {size} (no Float64 variable has it)"),
    );
    refused(
        a.get_uint64(&[p[0]]).err().unwrap_or(OK),
        &format!(
            "unknown value reference {} (no UInt64 variable has it)",
            p[0]
        ),
    );
    // None of it harmed the instance.
    let r = a.do_step(H, H);
    assert!(r.status == OK && r.last_time == 2.0 * H, "{r:?}");
}

#[test]
fn fmi3_what_the_fmu_does_not_provide_is_refused() {
    let lib = Library3::load(&pack_oscillator_as(&dir(), FmiVersion::V3), "oscillator");
    take_log();
    // eventModeUsed = true: there is no Event Mode
    let c = lib.instantiate_raw(
        "event",
        &lib.token,
        Some(&lib.resource_path),
        Options {
            event_mode_used: true,
            ..Options::default()
        },
    );
    assert!(c.is_null());
    assert!(
        fmi_host::log_contains("eventModeUsed = true: this FMU has no Event Mode"),
        "{:?}",
        take_log()
    );
    // a wrong instantiation token
    let c = lib.instantiate_raw(
        "token",
        "{00000000-0000-0000-0000-000000000000}",
        Some(&lib.resource_path),
        Options::default(),
    );
    assert!(c.is_null());
    assert!(
        fmi_host::log_contains("{00000000-0000-0000-0000-000000000000} does not match"),
        "{:?}",
        take_log()
    );
    take_log();
    // Model Exchange
    assert!(lib.instantiate_model_exchange_raw("me").is_null());
    assert!(
        fmi_host::log_contains(
            "fmi3InstantiateModelExchange: this FMU implements Co-Simulation only"
        ),
        "{:?}",
        take_log()
    );

    let a = lib.instance("a");
    a.initialise();
    let b = &lib.b;
    let refused = |name: &str, status: u32| {
        assert_eq!(status, ERR, "{name}");
        assert!(fmi_host::log_contains(name), "{name}: {:?}", take_log());
        take_log();
    };
    let [mut f0, mut f1, mut f2, mut f3, mut f4] = [false; 5];
    let mut t = 0.0;
    let mut x = [0.0; 2];
    // SAFETY (each call): a valid instance and valid out pointers.
    refused("fmi3EnterEventMode", unsafe { b.fmi3EnterEventMode(a.c) });
    refused("fmi3UpdateDiscreteStates", unsafe {
        b.fmi3UpdateDiscreteStates(a.c, &mut f0, &mut f1, &mut f2, &mut f3, &mut f4, &mut t)
    });
    refused("fmi3EnterContinuousTimeMode", unsafe {
        b.fmi3EnterContinuousTimeMode(a.c)
    });
    refused("fmi3SetTime", unsafe { b.fmi3SetTime(a.c, 0.5) });
    refused("fmi3GetContinuousStates", unsafe {
        b.fmi3GetContinuousStates(a.c, x.as_mut_ptr(), 2)
    });
    refused("fmi3EnterStepMode", unsafe { b.fmi3EnterStepMode(a.c) });
    // The instance steps on.
    assert_eq!(a.do_step(0.0, 0.01).status, OK, "{:?}", take_log());
}

/// The oscillator with its injected end (fault 3 at t_fault = 0.05): the step that reaches it
/// ends the simulation, as an early return where the host allows one, else fmi3Discard.
#[test]
fn fmi3_an_ended_step_is_an_early_return_or_a_discard() {
    use oscillator::vr;
    let lib = Library3::load(&pack_oscillator_as(&dir(), FmiVersion::V3), "oscillator");
    for early in [true, false] {
        let (a, t, r) = ended_oscillator(&lib, early);
        let h = 0.01;
        let expected = if early { OK } else { DISCARD };
        assert_eq!(r.status, expected, "early return allowed: {early}: {r:?}");
        assert_eq!(r.early_return, early, "{r:?}");
        assert!(r.terminate, "{r:?}");
        assert!(r.last_time >= t && r.last_time < t + h, "{r:?} at t = {t}");
        assert!(a.get_float64(&[vr::X]).is_ok(), "outputs stay readable");
        take_log();
        assert_eq!(a.do_step(r.last_time, h).status, ERR);
        assert!(fmi_host::log_contains("not allowed in state StepFailed"));
        assert_eq!(a.terminate(), OK);
    }
}

/// The end of the bubble: the fluid of rigid_wall (no structure, coarse mesh) stepped by
/// `H_END` until a step does not complete. The step that reaches the collapse answers fmi3OK
/// with earlyReturn and terminateSimulation where the host allows early return; the same step
/// from the same state (serialised, into a fresh instance that does not allow it) answers
/// fmi3Discard with terminateSimulation, at the same lastSuccessfulTime, bit for bit.
#[test]
fn fmi3_the_collapse_is_an_early_return_or_a_discard() {
    const H_END: f64 = 0.05;
    let fmus = pack_scene_as(
        &dir(),
        "rw",
        "rigid_wall",
        &["bubble.panels=16"],
        FmiVersion::V3,
    );
    let fluid = &fmus[0];
    let lib = fluid.load3();
    let early = Options {
        early_return_allowed: true,
        logging_on: true,
        ..Options::default()
    };
    let a = lib.instance_with("early", early);
    a.initialise();
    let t0 = std::time::Instant::now();
    let mut t = 0.0;
    let (before, r) = loop {
        let s = a.get_state();
        let bytes = a.serialize(s);
        a.free_state(s);
        let r = a.do_step(t, H_END);
        if r.status != OK || r.early_return {
            break (bytes, r);
        }
        assert!(!r.terminate && r.last_time == t + H_END, "{r:?}");
        t += H_END;
        assert!(t < 2.5, "no collapse before the scene's t_end");
    };
    let log: Vec<String> = take_log()
        .into_iter()
        .filter(|l| !l.contains("[logAll]"))
        .collect();
    eprintln!(
        "collapse in the step from {t} by {H_END}: {r:?}; {:.1} s; {log:?}",
        t0.elapsed().as_secs_f64()
    );
    assert_eq!(r.status, OK, "{log:?}");
    assert!(
        r.early_return && r.terminate && !r.event_handling_needed,
        "{r:?}"
    );
    assert!(
        r.last_time > t && r.last_time < t + H_END,
        "{r:?} at t = {t}"
    );
    // the report's collapse time is 2.024 (scenes/rigid_wall.toml); the coarse mesh is close
    assert!((r.last_time - 2.024).abs() < 0.05, "{r:?}");
    // (the message names fmi2DoStep: `fmi3_a_discard_message_names_the_fmi3_function`)
    let says = format!(
        "DoStep: step from {t} by {H_END} discarded at t = {}: collapsed",
        r.last_time
    );
    assert!(
        log.iter().any(|l| l.contains(&says)),
        "the reason is logged: {log:?}"
    );
    assert_eq!(a.get_float64(&[TIME_VR]), Ok(vec![r.last_time]));
    let (outs, n) = refs(&Target::product("", fluid).outputs);
    let ended = a.get_float64_n(&outs, n).expect("outputs stay readable");
    assert!(ended.iter().all(|x| x.is_finite()));
    take_log();
    assert_eq!(a.do_step(r.last_time, H_END).status, ERR);
    assert!(fmi_host::log_contains("not allowed in state StepFailed"));
    assert_eq!(a.terminate(), OK);

    let b = lib.instance("no early return");
    let s = b.deserialize(&before).expect("deserialise");
    assert_eq!(b.set_state(s), OK, "{:?}", take_log());
    b.free_state(s);
    let d = b.do_step(t, H_END);
    assert_eq!(d.status, DISCARD, "{d:?} {:?}", take_log());
    assert!(d.terminate && !d.early_return, "{d:?}");
    assert_eq!(d.last_time.to_bits(), r.last_time.to_bits(), "{d:?} {r:?}");
    let bits = |v: Vec<f64>| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(b.get_float64_n(&outs, n).unwrap()), bits(ended));
    assert_eq!(b.terminate(), OK);
}

/// The oscillator stepped with its injected end (fault 3 at t_fault), logging on.
fn ended_oscillator(lib: &Library3, early: bool) -> (Instance3<'_>, f64, fmi_host::fmi3::Step) {
    use oscillator::vr;
    let a = lib.instance_with(
        "ends",
        Options {
            early_return_allowed: early,
            logging_on: true,
            ..Options::default()
        },
    );
    assert_eq!(a.set_int32(&[vr::FAULT], &[3]), OK);
    assert_eq!(a.set_float64(&[vr::T_FAULT], &[0.05]), OK);
    a.initialise();
    let mut t = 0.0;
    loop {
        let r = a.do_step(t, 0.01);
        if r.status != OK || r.early_return || t > 1.0 {
            return (a, t, r);
        }
        assert!(!r.terminate && r.last_time == t + 0.01, "{r:?}");
        t += 0.01;
    }
}

/// The message of a discarded step names the function the FMI 3.0 host called.
#[test]
fn fmi3_a_discard_message_names_the_fmi3_function() {
    let lib = Library3::load(&pack_oscillator_as(&dir(), FmiVersion::V3), "oscillator");
    for early in [false, true] {
        take_log();
        let (_a, t, r) = ended_oscillator(&lib, early);
        assert!(r.terminate, "{r:?}");
        let log = take_log();
        assert!(
            log.iter()
                .any(|l| l.contains(&format!("fmi3DoStep: step from {t} by 0.01 discarded"))),
            "early return allowed: {early}: {:?}",
            log.iter()
                .filter(|l| l.contains("discarded"))
                .collect::<Vec<_>>()
        );
    }
}

/// A step whose end state is not finite (the oscillator driven by a force of 1e300) ends the
/// simulation with fmi3Discard and a lastSuccessfulTime before t + h (the step's start: the state
/// at t + h is not a successful one), whether or not early return is allowed: an early return
/// would hand the host a valid state at lastSuccessfulTime, and there is none inside the step.
#[test]
fn fmi3_a_non_finite_end_of_step_returns_before_the_end_of_the_step() {
    use oscillator::vr;
    let lib = Library3::load(&pack_oscillator_as(&dir(), FmiVersion::V3), "oscillator");
    for early in [true, false] {
        let a = lib.instance_with(
            "non-finite",
            Options {
                early_return_allowed: early,
                ..Options::default()
            },
        );
        a.initialise();
        assert_eq!(a.set_float64(&[vr::FORCE], &[1e300]), OK);
        let h = 1e-3;
        let r = a.do_step(0.0, h);
        assert_eq!(r.status, DISCARD, "early return allowed: {early}: {r:?}");
        assert!(r.terminate && !r.early_return, "{r:?}");
        assert!(
            r.last_time < h,
            "early return allowed: {early}: lastSuccessfulTime {} of a step to {h}",
            r.last_time
        );
    }
}

/// The FMI 3.0 face is the FMI 2.0 one on array variables: the same FMUs (compliant_sphere fluid
/// and FE structure) stepped with the same inputs give the same outputs and the same directional
/// derivatives (fmi3GetDirectionalDerivative of the arrays, fmi2GetDirectionalDerivative of their
/// elements) to the bit; a broken derivative call answers fmi3Error and the instance steps on.
#[test]
fn fmi3_steps_and_derivatives_equal_the_fmi2_face_bit_for_bit() {
    let v2 = fmi_host::pack_scene(&dir(), "cs2", "compliant_sphere", &["bubble.panels=16"]);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for (f3, f2) in compliant_sphere().iter().zip(&v2) {
        assert_eq!(f3.desc.guid(), f2.desc.guid(), "{}", f3.id);
        let (lib3, lib2) = (f3.load3(), f2.load());
        let (a3, a2) = (lib3.instance("fmi3"), lib2.instance("fmi2"));
        let sj = fmi2_slave::STEP_JACOBIAN_VR;
        assert_eq!(a3.set_boolean(&[sj], &[true]), OK, "{:?}", take_log());
        assert_eq!(a2.set_boolean(&[sj], &[true]), 0);
        a3.initialise();
        a2.initialise();
        let outputs = Target::product("", f3).outputs;
        let (outs, n) = refs(&outputs);
        let scalars: Vec<u32> = outputs
            .iter()
            .flat_map(|v| v.vr..v.vr + v.len as u32)
            .collect();
        let (unknown, known) = if f3.id == "bubble_fluid" {
            ("p", "vn")
        } else {
            ("vn", "p")
        };
        let (u, k) = (f3.array(unknown), f3.array(known));
        let seed: Vec<f64> = (0..k.len())
            .map(|i| 1.0 + i as f64 / k.len() as f64)
            .collect();
        // (the fluid's derivative is that of one fluid step: h = dt_next)
        let mut t = 0.0;
        let mut h = H;
        for step in 0..3 {
            if f3.id == "bubble_fluid" {
                let dt = [f3.vr("dt_next")];
                h = a3.get_float64(&dt).unwrap()[0];
                assert_eq!(a2.get_real(&dt).unwrap()[0].to_bits(), h.to_bits());
            }
            let (vr, v) = inputs(f3, step);
            assert_eq!(a3.set_float64(&[vr], &v), OK);
            assert_eq!(a2.set_real(&k, &v), 0);
            assert_eq!(a3.do_step(t, h).status, OK, "{:?}", take_log());
            assert_eq!(a2.do_step(t, h), 0, "{:?}", take_log());
            t += h;
            let y3 = a3.get_float64_n(&outs, n).unwrap();
            assert!(
                bits(&y3) == bits(&a2.get_real(&scalars).unwrap()),
                "{} step {step}",
                f3.id
            );
            let d3 = a3
                .directional_derivative(&[u[0]], &[k[0]], &seed, u.len())
                .unwrap_or_else(|s| panic!("{}: {s} {:?}", f3.id, take_log()));
            let d2 = a2.directional_derivative(&u, &k, &seed, false).unwrap();
            assert!(bits(&d3) == bits(&d2), "{} step {step}: derivatives", f3.id);
            assert!(d3.iter().all(|x| x.is_finite()) && d3.iter().any(|&x| x != 0.0));
        }
        let nu = u.len();
        let refused = |says: &str, r: Result<Vec<f64>, u32>| {
            assert_eq!(r.err(), Some(ERR), "{}: {says}", f3.id);
            assert!(
                fmi_host::log_contains(says),
                "{}: {says}: {:?}",
                f3.id,
                take_log()
            );
            take_log();
        };
        take_log();
        refused(
            &format!(
                "nValues is {}, but the 1 variables hold {nu} values",
                nu - 1
            ),
            a3.directional_derivative(&[u[0]], &[k[0]], &seed, nu - 1),
        );
        refused(
            &format!(
                "nValues is {}, but the 1 variables hold {} values",
                k.len() - 1,
                k.len()
            ),
            a3.directional_derivative(&[u[0]], &[k[0]], &seed[1..], nu),
        );
        refused(
            "is not a Real output",
            a3.directional_derivative(&[k[0]], &[k[0]], &seed, k.len()),
        );
        refused(
            "is not a Real input",
            a3.directional_derivative(&[u[0]], &[u[0]], &vec![1.0; nu], nu),
        );
        refused(
            "must be finite",
            a3.directional_derivative(&[u[0]], &[k[0]], &vec![f64::NAN; k.len()], nu),
        );
        let r = a3.do_step(t, h);
        assert!(
            r.status == OK && !r.terminate,
            "{}: {r:?} {:?}",
            f3.id,
            take_log()
        );
    }
}

/// FMI 3.0 (fmi3Variable.xsd): the start value of a String variable is a `<Start value=".."/>`
/// child element, not an attribute; fmpy's validation refuses the attribute ("Element 'String',
/// attribute 'start': The attribute 'start' is not allowed").
#[test]
fn fmi3_a_string_start_value_is_a_start_element() {
    let desc = <oscillator::Oscillator as fmi2_slave::Model>::describe(None).unwrap();
    let xml = FmiVersion::V3.model_description(&desc).unwrap();
    let line = xml
        .lines()
        .find(|l| l.contains("<String "))
        .expect("the oscillator's String variable");
    assert!(!line.contains(" start="), "{line}");
    assert!(xml.contains("<Start value=\"oscillator\"/>"), "{xml}");
}
