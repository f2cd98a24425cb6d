//! What the property tests of the FMI status contract share across the standards
//! (`tests/fuzz.rs` for FMI 2.0, `tests/fmi3.rs` for FMI 3.0): the host calls ([`Op`]) and their
//! generators, the machine states a host tracks ([`St`]), what the fuzzer knows of an FMU
//! ([`Target`]), the status checks and the bounded runner.

use crate::{FmiVersion, ProductFmu};
use fmi2_slave::{Causality, VarType, Variability};
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence, TestCaseError, TestRunner};
use std::path::PathBuf;

/// The machine states of the Co-Simulation table as a host sees them (FMI 2.0's names; FMI 3.0's
/// Step Mode is `StepComplete`, and after a step that ended the simulation, `StepFailed`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum St {
    Instantiated,
    /// FMI 3.0 only.
    ConfigurationMode,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

/// One host call.
#[derive(Debug, Clone)]
pub enum Op {
    /// FMI 2.0: fmi2SetupExperiment at this start time.
    Setup(f64),
    /// FMI 2.0: fmi2EnterInitializationMode.
    EnterInit,
    /// FMI 3.0: fmi3EnterInitializationMode at this start time.
    EnterInitAt(f64),
    /// FMI 3.0: fmi3EnterConfigurationMode.
    EnterConfig,
    /// FMI 3.0: fmi3ExitConfigurationMode.
    ExitConfig,
    ExitInit,
    /// A step from the FMU's time (or a wrong time, `skew != 0`) by `h`.
    DoStep {
        h: f64,
        skew: f64,
    },
    /// Set an input (index into the FMU's inputs) to a value (an array: every element).
    SetInput(usize, f64),
    /// Set every input to one value.
    SetAllInputs(f64),
    /// Set a parameter (index into the FMU's Real parameters) to a value, or (product FMUs) to
    /// its start value times a factor.
    SetParam(usize, f64, f64),
    GetOutputs,
    /// FMI 3.0: get the outputs with one value too few in nValues.
    GetOutputsShort,
    /// FMI 3.0: read a structural parameter (index into the sizes) and set it to its value plus
    /// this offset.
    SetSize(usize, u64),
    /// FMI 3.0: read the independent variable `time`.
    GetTime,
    /// FMI 3.0: set `time` (never legal).
    SetTime(f64),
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
    /// FMI 2.0: fmi2CancelStep (never legal: steps are synchronous).
    CancelStep,
    /// FMI 2.0: fmi2GetRealStatus(fmi2LastSuccessfulTime).
    Status,
    /// FMI 3.0: a function the FMU does not provide (fmi3EnterEventMode).
    NotProvided,
}

/// Inputs and parameters: ordinary values and the extremes.
pub fn value() -> impl Strategy<Value = f64> {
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
pub fn factor() -> impl Strategy<Value = f64> {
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

fn do_step() -> impl Strategy<Value = Op> {
    (
        prop_oneof![4 => Just(1e-3), 2 => Just(2.5e-4), 1 => Just(0.0), 1 => Just(-1e-3),
                    1 => Just(f64::NAN), 1 => Just(f64::INFINITY)],
        prop_oneof![6 => Just(0.0), 1 => Just(0.5), 1 => Just(-1e-3)],
    )
        .prop_map(|(h, skew)| Op::DoStep { h, skew })
}

fn round_trip() -> impl Strategy<Value = Op> {
    (
        0..8usize,
        any::<usize>(),
        prop_oneof![Just(0u8), Just(1u8), Just(0x80u8)],
    )
        .prop_map(|(k, at, flip)| Op::RoundTrip { k, at, flip })
}

/// One host call of the standard `version`: the calls both share, with the same weights, and
/// each standard's own.
pub fn op(version: FmiVersion) -> BoxedStrategy<Op> {
    match version {
        FmiVersion::V2 => prop_oneof![
            1 => prop_oneof![Just(0.0), Just(0.25), Just(f64::NAN)].prop_map(Op::Setup),
            2 => Just(Op::EnterInit),
            2 => Just(Op::ExitInit),
            8 => do_step(),
            3 => (0..64usize, value()).prop_map(|(i, x)| Op::SetInput(i, x)),
            2 => value().prop_map(Op::SetAllInputs),
            2 => (0..64usize, value(), factor()).prop_map(|(i, x, f)| Op::SetParam(i, x, f)),
            2 => Just(Op::GetOutputs),
            2 => Just(Op::GetState),
            2 => (0..8usize).prop_map(Op::SetState),
            2 => round_trip(),
            1 => Just(Op::Terminate),
            1 => Just(Op::Reset),
            1 => Just(Op::CancelStep),
            1 => Just(Op::Status),
        ]
        .boxed(),
        FmiVersion::V3 => prop_oneof![
            3 => prop_oneof![Just(0.0), Just(0.25), Just(f64::NAN)].prop_map(Op::EnterInitAt),
            1 => Just(Op::EnterConfig),
            1 => Just(Op::ExitConfig),
            2 => Just(Op::ExitInit),
            8 => do_step(),
            3 => (0..64usize, value()).prop_map(|(i, x)| Op::SetInput(i, x)),
            2 => value().prop_map(Op::SetAllInputs),
            2 => (0..64usize, value(), factor()).prop_map(|(i, x, f)| Op::SetParam(i, x, f)),
            2 => Just(Op::GetOutputs),
            1 => Just(Op::GetOutputsShort),
            1 => (0..4usize, prop_oneof![3 => Just(0u64), 1 => Just(1u64)])
                .prop_map(|(k, d)| Op::SetSize(k, d)),
            1 => Just(Op::GetTime),
            1 => value().prop_map(Op::SetTime),
            2 => Just(Op::GetState),
            2 => (0..8usize).prop_map(Op::SetState),
            2 => round_trip(),
            1 => Just(Op::Terminate),
            1 => Just(Op::Reset),
            1 => Just(Op::NotProvided),
        ]
        .boxed(),
    }
}

/// The calls a host starts with (most sequences do, so that steps are reached).
pub fn init_prefix(version: FmiVersion) -> Vec<Op> {
    match version {
        FmiVersion::V2 => vec![Op::Setup(0.0), Op::EnterInit, Op::ExitInit],
        FmiVersion::V3 => vec![Op::EnterInitAt(0.0), Op::ExitInit],
    }
}

/// Random call sequences of `version`: 1 to `max_ops` calls, 80 % after [`init_prefix`].
pub fn sequences(version: FmiVersion, max_ops: usize) -> impl Strategy<Value = Vec<Op>> {
    let init = init_prefix(version);
    (
        proptest::bool::weighted(0.8),
        proptest::collection::vec(op(version), 1..max_ops),
    )
        .prop_map(move |(prefix, ops)| {
            if prefix {
                init.iter().cloned().chain(ops).collect()
            } else {
                ops
            }
        })
}

/// A variable as a get or set moves it: its value reference and number of values (FMI 2.0: a
/// scalar, 1; FMI 3.0: an array moves all its elements).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Var {
    pub vr: u32,
    pub len: usize,
}

impl Var {
    pub fn scalar(vr: u32) -> Var {
        Var { vr, len: 1 }
    }
}

/// The value references of `vars` and the number of values they hold.
pub fn refs(vars: &[Var]) -> (Vec<u32>, usize) {
    (
        vars.iter().map(|v| v.vr).collect(),
        vars.iter().map(|v| v.len).sum(),
    )
}

/// What the fuzzer knows of one FMU.
pub struct Target {
    pub label: &'static str,
    pub unpacked: PathBuf,
    pub id: String,
    pub inputs: Vec<Var>,
    /// (variable, fixed?) of the Real parameters the fuzzer may set.
    pub params: Vec<(Var, bool)>,
    /// Their start values, for product FMUs (set as start times a factor).
    pub starts: Option<Vec<f64>>,
    pub outputs: Vec<Var>,
    /// FMI 3.0: (value reference, value) of the structural parameters.
    pub sizes: Vec<(u32, u64)>,
}

impl Target {
    /// A product FMU, with the variables of the standard it was packed in.
    pub fn product(label: &'static str, f: &ProductFmu) -> Target {
        let reals = |c: Causality| {
            f.desc
                .variables
                .iter()
                .filter(move |v| v.causality == c && v.ty == VarType::Real)
        };
        let params: Vec<&fmi2_slave::Variable> = reals(Causality::Parameter).collect();
        let starts = Some(
            params
                .iter()
                .map(|v| match v.start {
                    Some(fmi2_slave::Value::Real(x)) => x,
                    _ => 1.0,
                })
                .collect(),
        );
        let params = params
            .iter()
            .map(|v| (Var::scalar(v.vr), v.variability == Variability::Fixed))
            .collect();
        let (inputs, outputs, sizes) = match f.version {
            FmiVersion::V2 => (
                reals(Causality::Input).map(|v| Var::scalar(v.vr)).collect(),
                reals(Causality::Output)
                    .map(|v| Var::scalar(v.vr))
                    .collect(),
                vec![],
            ),
            FmiVersion::V3 => {
                use fmi2_slave::fmi3::view::{Kind, View};
                let view = View::new(&f.desc).expect("an FMI 3.0 view");
                let of = |c: Causality| -> Vec<Var> {
                    view.vars
                        .iter()
                        .filter(|x| {
                            view.var_type(&f.desc, x) == Some(VarType::Real)
                                && f.desc.variables[x.first].causality == c
                        })
                        .map(|x| Var {
                            vr: x.vr,
                            len: x.len(),
                        })
                        .collect()
                };
                let sizes = view
                    .vars
                    .iter()
                    .filter_map(|x| match x.kind {
                        Kind::Size { len, .. } => Some((x.vr, len as u64)),
                        _ => None,
                    })
                    .collect();
                (of(Causality::Input), of(Causality::Output), sizes)
            }
        };
        // An FMI 3.0 parameter is a scalar as in FMI 2.0 (no parameter arrays in these models).
        Target {
            label,
            unpacked: f.unpacked.clone(),
            id: f.id.clone(),
            inputs,
            params,
            starts,
            outputs,
            sizes,
        }
    }

    /// The oscillator test FMU unpacked at `unpacked` (the same scalars in both standards).
    pub fn oscillator(label: &'static str, unpacked: PathBuf) -> Target {
        use oscillator::vr;
        // The oscillator's parameters are tunable or fixed as its modelDescription says; not
        // dt_internal: its sub-step count is h / dt_internal (a test model's choice).
        let desc = <oscillator::Oscillator as fmi2_slave::Model>::describe(None).unwrap();
        let params = [vr::MASS, vr::STIFFNESS, vr::DAMPING, vr::X0, vr::V0]
            .iter()
            .map(|&r| {
                let v = desc.variables.iter().find(|v| v.vr == r).unwrap();
                (Var::scalar(r), v.variability == Variability::Fixed)
            })
            .collect();
        Target {
            label,
            unpacked,
            id: "oscillator".into(),
            inputs: vec![Var::scalar(vr::FORCE)],
            params,
            outputs: [vr::X, vr::V, vr::ENERGY, vr::NATURAL_FREQUENCY]
                .map(Var::scalar)
                .to_vec(),
            starts: None,
            sizes: vec![],
        }
    }

    /// The variable and its fixedness of a SetInput / SetParam call, and the value it sets
    /// (a product FMU's parameter: its start times the factor); `None` if there is none.
    pub fn target_of(&self, op: &Op) -> Option<(Var, bool, f64)> {
        match *op {
            Op::SetInput(i, x) => {
                (!self.inputs.is_empty()).then(|| (self.inputs[i % self.inputs.len()], false, x))
            }
            Op::SetParam(i, x, f) => {
                if self.params.is_empty() {
                    return None;
                }
                let (v, fixed) = self.params[i % self.params.len()];
                let x = match &self.starts {
                    Some(s) if !s.is_empty() => s[i % s.len()] * f,
                    _ => x,
                };
                Some((v, fixed, x))
            }
            _ => None,
        }
    }
}

/// `Ok` if `ok`, else a failure with `what` and the captured log.
pub fn check(ok: bool, what: impl FnOnce() -> String) -> Result<(), TestCaseError> {
    if ok {
        Ok(())
    } else {
        Err(TestCaseError::fail(format!(
            "{} (log: {:?})",
            what(),
            crate::take_log()
        )))
    }
}

/// The status of a call the table forbids (error) or allows (`allowed`: the statuses it may
/// give); never Fatal. The numbers are the same in both standards (OK 0 .. Fatal 4).
pub fn expect(op: &Op, status: u32, legal: bool, allowed: &[u32]) -> Result<(), TestCaseError> {
    const ERROR: u32 = 3;
    const FATAL: u32 = 4;
    check(status != FATAL, || format!("{op:?}: Fatal"))?;
    if legal {
        check(allowed.contains(&status), || {
            format!("{op:?}: status {status}, expected one of {allowed:?}")
        })
    } else {
        check(status == ERROR, || {
            format!("{op:?}: illegal in this state but answered {status}")
        })
    }
}

/// Run `cases` generated values of `strategy` through `body` (which returns the number of calls
/// and the steps answered OK, Discard, Error), with a fixed seed (PROPTEST_RNG_SEED=N explores
/// others) and no persisted failure files; panics with the failing case, prints the counts.
pub fn run<T: std::fmt::Debug>(
    label: &str,
    cases: u32,
    strategy: impl Strategy<Value = T>,
    body: impl Fn(T) -> Result<(usize, [usize; 3]), TestCaseError>,
) {
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        max_shrink_iters: 64,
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
    let result = runner.run(&strategy, |v| {
        let (n, st) = body(v)?;
        calls.set(calls.get() + n);
        let mut s = stats.get();
        (0..3).for_each(|k| s[k] += st[k]);
        stats.set(s);
        Ok(())
    });
    if let Err(e) = result {
        panic!("{label}: {e}");
    }
    let [ok, discard, error] = stats.get();
    eprintln!(
        "{label}: {cases} sequences, {} calls, steps: {ok} OK, {discard} Discard (FMI 3.0: or an early return), {error} Error; {:.1} s",
        calls.get(),
        t0.elapsed().as_secs_f64()
    );
}
