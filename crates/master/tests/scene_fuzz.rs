//! Scene fuzzing (docs/RELIABILITY.md section 5): random mutations of every shipped scene (a value
//! replaced by an extreme or a value of another type, a key or section deleted, an unknown key
//! added) are either refused as a scene error naming a key (exit status 2 in the CLI), or accepted
//! and then run a few steps in-process without an internal error (the exit-1 class), a panic
//! or a hang. A stop of the run (exit 3, e.g. a surface that becomes invalid) is allowed.
//!
//! Bounded: `CASES` mutated scenes, each accepted one run for at most 3 steps, each case in a
//! thread given `CASE_TIMEOUT`.

use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

use master::coupling;
use master::plan::Plan;
use master::scheme::Scheme;
use master::system::{self, Backend};
use proptest::prelude::*;

const CASES: u32 = 256;
const CASE_TIMEOUT: Duration = Duration::from_secs(60);

fn scenes() -> Vec<(String, toml::Table)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            (p.display().to_string(), toml::from_str(&text).unwrap())
        })
        .collect()
}

/// One step of a path into a TOML tree.
#[derive(Debug, Clone)]
enum Seg {
    Key(String),
    Index(usize),
}

/// Every node of the tree below the root (tables, arrays and values), as paths.
fn nodes(v: &toml::Value, at: &mut Vec<Seg>, out: &mut Vec<Vec<Seg>>) {
    match v {
        toml::Value::Table(t) => {
            for (k, x) in t {
                at.push(Seg::Key(k.clone()));
                out.push(at.clone());
                nodes(x, at, out);
                at.pop();
            }
        }
        toml::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                at.push(Seg::Index(i));
                out.push(at.clone());
                nodes(x, at, out);
                at.pop();
            }
        }
        _ => {}
    }
}

fn get_mut<'a>(v: &'a mut toml::Value, path: &[Seg]) -> Option<&'a mut toml::Value> {
    path.iter().try_fold(v, |v, s| match s {
        Seg::Key(k) => v.as_table_mut()?.get_mut(k),
        Seg::Index(i) => v.as_array_mut()?.get_mut(*i),
    })
}

/// A replacement value: extremes, non-finite numbers, other types, scaled numbers.
#[derive(Debug, Clone, Copy)]
enum Val {
    Zero,
    Negative,
    Tiny,
    Huge,
    Nan,
    Inf,
    NegInf,
    Scale(f64),
    IntZero,
    IntNegative,
    IntHuge,
    Text,
    Bool,
    EmptyArray,
    EmptyTable,
}

impl Val {
    fn value(self, old: &toml::Value) -> toml::Value {
        use toml::Value as V;
        match self {
            Val::Zero => V::Float(0.0),
            Val::Negative => V::Float(-1.0),
            Val::Tiny => V::Float(1e-300),
            Val::Huge => V::Float(1e300),
            Val::Nan => V::Float(f64::NAN),
            Val::Inf => V::Float(f64::INFINITY),
            Val::NegInf => V::Float(f64::NEG_INFINITY),
            Val::Scale(f) => match old {
                V::Float(x) => V::Float(x * f),
                // integers (panel and element counts) only grow or shrink by 2
                V::Integer(n) if f >= 1.0 => V::Integer(n.saturating_mul(2)),
                V::Integer(n) => V::Integer(n / 2),
                other => other.clone(),
            },
            Val::IntZero => V::Integer(0),
            Val::IntNegative => V::Integer(-3),
            Val::IntHuge => V::Integer(i64::MAX),
            Val::Text => V::String("fuzz/../x".into()),
            Val::Bool => V::Boolean(true),
            Val::EmptyArray => V::Array(vec![]),
            Val::EmptyTable => V::Table(toml::Table::new()),
        }
    }
}

#[derive(Debug, Clone)]
enum Mutation {
    /// Replace node `n` (an index into the node list, modulo its length).
    Set(usize, Val),
    /// Delete node `n`.
    Delete(usize),
    /// Add an unknown key to the table at or above node `n`.
    Unknown(usize),
}

fn val() -> impl Strategy<Value = Val> {
    prop_oneof![
        Just(Val::Zero),
        Just(Val::Negative),
        Just(Val::Tiny),
        Just(Val::Huge),
        Just(Val::Nan),
        Just(Val::Inf),
        Just(Val::NegInf),
        prop_oneof![Just(0.1), Just(0.5), Just(2.0), Just(10.0)].prop_map(Val::Scale),
        Just(Val::IntZero),
        Just(Val::IntNegative),
        Just(Val::IntHuge),
        Just(Val::Text),
        Just(Val::Bool),
        Just(Val::EmptyArray),
        Just(Val::EmptyTable),
    ]
}

/// A mild change, mostly accepted: a number scaled by 0.9 or 1.1 (integers by 2 or 1/2).
fn mild() -> impl Strategy<Value = Val> {
    prop_oneof![Just(0.9), Just(1.1)].prop_map(Val::Scale)
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        6 => (any::<usize>(), val()).prop_map(|(n, v)| Mutation::Set(n, v)),
        3 => (any::<usize>(), mild()).prop_map(|(n, v)| Mutation::Set(n, v)),
        2 => any::<usize>().prop_map(Mutation::Delete),
        1 => any::<usize>().prop_map(Mutation::Unknown),
    ]
}

fn apply(root: &mut toml::Value, m: &Mutation) {
    let mut all = Vec::new();
    nodes(root, &mut Vec::new(), &mut all);
    let pick = |n: usize| all[n % all.len()].clone();
    match *m {
        Mutation::Set(n, v) => {
            let path = pick(n);
            let slot = get_mut(root, &path).expect("a listed node");
            *slot = v.value(slot);
        }
        Mutation::Delete(n) => {
            let path = pick(n);
            let (last, parent) = path.split_last().expect("below the root");
            match (get_mut(root, parent).expect("a listed node"), last) {
                (toml::Value::Table(t), Seg::Key(k)) => {
                    t.remove(k);
                }
                (toml::Value::Array(a), Seg::Index(i)) => {
                    a.remove(*i);
                }
                _ => unreachable!("a path follows the tree"),
            }
        }
        Mutation::Unknown(n) => {
            let mut path = pick(n);
            loop {
                if let Some(toml::Value::Table(t)) = get_mut(root, &path) {
                    t.insert("fuzz_unknown".into(), toml::Value::Integer(1));
                    return;
                }
                if path.pop().is_none() {
                    break;
                }
            }
            if let toml::Value::Table(t) = root {
                t.insert("fuzz_unknown".into(), toml::Value::Integer(1));
            }
        }
    }
}

/// What a CLI run of the scene would end in: `Ok` with the steps run (exit 0 or 3), or the
/// internal error.
fn run_few_steps(mut plan: Plan) -> Result<usize, String> {
    plan.scene.time.max_steps = plan.scene.time.max_steps.min(3);
    let mut sys = system::build(&plan, &Backend::InProcess).map_err(|e| format!("build: {e}"))?;
    let sc = &plan.scene;
    coupling::initialise(&mut sys, sc.time.t_end).map_err(|e| format!("initialise: {e}"))?;
    coupling::run(
        &mut sys,
        Scheme::from_coupling(&sc.coupling),
        sc.time.t_end,
        sc.time.max_steps,
        &sc.output.profile_times,
        &mut (),
    )
    .map(|r| r.rows.len())
    .map_err(|e| format!("run: {e}"))
}

/// What became of one scene text.
#[derive(Debug, PartialEq)]
enum Outcome {
    /// A scene error naming a key (exit 2).
    Refused,
    /// Accepted, and this many steps ran.
    Ran(usize),
}

/// The outcome of one mutated scene text, `Err` with the reason when it breaks the contract.
fn verdict(text: String, origin: String) -> Result<Outcome, String> {
    let (tx, rx) = mpsc::channel();
    let t = text.clone();
    std::thread::spawn(move || {
        let out = std::panic::catch_unwind(|| match Plan::from_str(&t, "fuzz.toml", &[]) {
            Err(e) if e.key().is_some() && e.exit_code() == 2 => Ok(Outcome::Refused),
            Err(e) => Err(format!("a scene error without a key: {e}")),
            Ok(plan) => run_few_steps(plan).map(Outcome::Ran),
        });
        let _ = tx.send(out);
    });
    match rx.recv_timeout(CASE_TIMEOUT) {
        Ok(Ok(r)) => r.map_err(|e| format!("{origin}: {e}\n{text}")),
        Ok(Err(_)) => Err(format!("{origin}: panicked\n{text}")),
        Err(_) => Err(format!(
            "{origin}: no answer in {CASE_TIMEOUT:?} (a hang)\n{text}"
        )),
    }
}

#[test]
fn mutated_scenes_are_refused_by_key_or_run() {
    use proptest::test_runner::{Config, TestCaseError, TestRunner};
    let all = scenes();
    let mut runner = TestRunner::new(Config {
        cases: CASES,
        failure_persistence: None,
        // a fixed seed in CI (the same cases every run); PROPTEST_RNG_SEED=N explores others
        rng_seed: proptest::test_runner::RngSeed::Fixed(
            std::env::var("PROPTEST_RNG_SEED")
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or(0x5ce7_5eed),
        ),
        ..Config::default()
    });
    let (ran, refused) = (std::cell::Cell::new(0), std::cell::Cell::new(0));
    let strategy = (any::<usize>(), proptest::collection::vec(mutation(), 1..=3));
    let result = runner.run(&strategy, |(which, mutations)| {
        let (origin, table) = &all[which % all.len()];
        let mut root = toml::Value::Table(table.clone());
        for m in &mutations {
            apply(&mut root, m);
        }
        let text = toml::to_string(&root).expect("a TOML table serialises");
        match verdict(text, format!("{origin} with {mutations:?}")) {
            Ok(Outcome::Refused) => refused.set(refused.get() + 1),
            Ok(Outcome::Ran(_)) => ran.set(ran.get() + 1),
            Err(e) => return Err(TestCaseError::fail(e)),
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let (ran, refused) = (ran.get(), refused.get());
    eprintln!("{CASES} mutated scenes: {ran} ran a few steps, {refused} refused naming a key");
    // both branches are exercised (a mutation of a value the scene does not use, or a scaled
    // value, is accepted; most extremes are refused)
    assert!(ran >= 10 && refused >= 10, "{ran} ran, {refused} refused");
}

/// Every shipped scene unchanged is accepted and runs its 3 steps (the fuzz test's baseline).
#[test]
fn every_shipped_scene_runs_a_few_steps() {
    for (origin, table) in scenes() {
        let text = toml::to_string(&table).unwrap();
        assert_eq!(
            verdict(text, origin.clone()),
            Ok(Outcome::Ran(3)),
            "{origin}"
        );
    }
}

/// The deterministic part (the CLI's `scripts/bad_value_sweep.py` in-process): every numeric
/// key of every shipped scene set to each extreme (0, -1, 1e-300, 1e300, nan, +-inf), one at a
/// time. Before the structure's ranges, 18 of these ended in an internal error (a Cholesky
/// pivot of the static or the Newmark matrix) after the check had accepted them.
#[test]
fn every_numeric_key_at_every_extreme() {
    let extremes = [
        Val::Zero,
        Val::Negative,
        Val::Tiny,
        Val::Huge,
        Val::Nan,
        Val::Inf,
        Val::NegInf,
    ];
    let (mut ran, mut refused, mut bad) = (0, 0, Vec::new());
    for (origin, table) in scenes() {
        let root = toml::Value::Table(table);
        let mut all = Vec::new();
        nodes(&root, &mut Vec::new(), &mut all);
        for path in all {
            let mut probe = root.clone();
            let slot = get_mut(&mut probe, &path).expect("a listed node");
            if !(slot.is_float() || slot.is_integer()) {
                continue;
            }
            for v in extremes {
                let mut mutated = root.clone();
                let slot = get_mut(&mut mutated, &path).expect("a listed node");
                *slot = v.value(slot);
                let text = toml::to_string(&mutated).unwrap();
                match verdict(text, format!("{origin}: {path:?} = {v:?}")) {
                    Ok(Outcome::Refused) => refused += 1,
                    Ok(Outcome::Ran(_)) => ran += 1,
                    Err(e) => bad.push(e.lines().next().unwrap_or_default().to_owned()),
                }
            }
        }
    }
    eprintln!("numeric keys at extremes: {ran} ran a few steps, {refused} refused naming a key");
    assert!(
        bad.is_empty(),
        "{} broke the contract:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

/// A value at or past the bounds of a count (an integer leaf) or a float: about half are
/// plausible (scaled), so that most combinations pass the check and run, and the rest extremes;
/// the large counts are the sizes whose upper bounds keep memory bounded (docs/RELIABILITY.md).
fn at_bound(old: &toml::Value, k: u64) -> toml::Value {
    use toml::Value as V;
    match old {
        V::Integer(n) => {
            let n = *n;
            let values = [
                n,
                n.saturating_mul(2),
                n.saturating_mul(10),
                (n / 2).max(1),
                1,
                0,
                -3,
                10_000,
                1_000_000,
                1_000_000_000,
                i64::MAX,
            ];
            V::Integer(values[(k % values.len() as u64) as usize])
        }
        V::Float(x) => {
            let x = *x;
            let values = [
                x,
                x * 2.0,
                x * 0.5,
                x * 10.0,
                x * 1e3,
                x * 1e-3,
                0.0,
                -1.0,
                1e-300,
                1e300,
                f64::NAN,
                f64::INFINITY,
            ];
            V::Float(values[(k % values.len() as u64) as usize])
        }
        other => other.clone(),
    }
}

/// Pairs and triples of numeric keys of a shipped scene set together at their bounds, each
/// combination run as the CLI runs it (`bubble-cosim run --in-process`, 3 steps) in its own
/// process under an address-space limit of 4 GiB (`prlimit --as`, so "peak memory below 4 GiB"
/// is enforced, not sampled) and a time bound: every exit status is in the documented set (0, 2,
/// 3: no 1, no panic's 101, no abort, no signal) and none hangs. Deterministic (a fixed
/// generator), `COMBINATIONS` cases on two workers.
#[test]
fn pairs_and_triples_of_keys_at_their_bounds_stay_in_the_contract() {
    const COMBINATIONS: u64 = 600;
    const LIMIT_BYTES: u64 = 4 << 30;
    const CASE_TIME: Duration = Duration::from_secs(120);
    if std::process::Command::new("prlimit")
        .arg("--version")
        .output()
        .is_err()
    {
        panic!("prlimit (util-linux) is needed to bound the memory of each case");
    }
    let all = scenes();
    // the numeric leaves of each scene
    let leaves: Vec<Vec<Vec<Seg>>> = all
        .iter()
        .map(|(_, t)| {
            let root = toml::Value::Table(t.clone());
            let mut v = Vec::new();
            nodes(&root, &mut Vec::new(), &mut v);
            let mut probe = root.clone();
            v.into_iter()
                .filter(|p| get_mut(&mut probe, p).is_some_and(|x| x.is_float() || x.is_integer()))
                .collect()
        })
        .collect();
    // splitmix64: a fixed, dependency-free sequence
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        seed = seed.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = seed;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    };
    let cases: Vec<(usize, String, String)> = (0..COMBINATIONS)
        .map(|c| {
            let which = (next() % all.len() as u64) as usize;
            let (origin, table) = &all[which];
            let mut root = toml::Value::Table(table.clone());
            let keys = 2 + (c % 2) as usize;
            let mut what = Vec::new();
            for _ in 0..keys {
                let path = &leaves[which][(next() % leaves[which].len() as u64) as usize];
                let slot = get_mut(&mut root, path).expect("a listed node");
                *slot = at_bound(slot, next());
                what.push(format!("{path:?} = {slot}"));
            }
            (
                which,
                toml::to_string(&root).unwrap(),
                format!("{origin}: {}", what.join(", ")),
            )
        })
        .collect();
    let dir = std::env::temp_dir().join(format!("scene-combinations-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let exe = env!("CARGO_BIN_EXE_bubble-cosim");
    let counts = std::sync::Mutex::new(std::collections::BTreeMap::<i32, usize>::new());
    let bad = std::sync::Mutex::new(Vec::<String>::new());
    let next_case = std::sync::atomic::AtomicUsize::new(0);
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| loop {
                let i = next_case.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let Some((_, text, what)) = cases.get(i) else {
                    break;
                };
                let file = dir.join(format!("case{i}.toml"));
                std::fs::write(&file, text).unwrap();
                let mut child = std::process::Command::new("prlimit")
                    .arg(format!("--as={LIMIT_BYTES}"))
                    .arg("--")
                    .arg(exe)
                    .arg("run")
                    .arg(&file)
                    .args(["--in-process", "--no-plots", "--set", "time.max_steps=3"])
                    .arg("--out")
                    .arg(dir.join(format!("out{i}")))
                    .stdout(std::process::Stdio::null())
                    .stderr(std::process::Stdio::piped())
                    .spawn()
                    .unwrap();
                let start = std::time::Instant::now();
                let status = loop {
                    if let Some(st) = child.try_wait().unwrap() {
                        break Some(st);
                    }
                    if start.elapsed() > CASE_TIME {
                        let _ = child.kill();
                        let _ = child.wait();
                        break None;
                    }
                    std::thread::sleep(Duration::from_millis(20));
                };
                let mut err = String::new();
                if let Some(mut e) = child.stderr.take() {
                    let _ = std::io::Read::read_to_string(&mut e, &mut err);
                }
                let code = match status {
                    None => {
                        bad.lock()
                            .unwrap()
                            .push(format!("{what}: no end in {CASE_TIME:?}"));
                        -1
                    }
                    Some(st) => match st.code() {
                        Some(c @ (0 | 2 | 3)) => c,
                        Some(c) => {
                            let first = err.lines().rev().take(3).collect::<Vec<_>>().join(" | ");
                            bad.lock()
                                .unwrap()
                                .push(format!("{what}: exit {c}: {first}"));
                            c
                        }
                        None => {
                            bad.lock()
                                .unwrap()
                                .push(format!("{what}: killed by a signal"));
                            -2
                        }
                    },
                };
                *counts.lock().unwrap().entry(code).or_default() += 1;
                let _ = std::fs::remove_dir_all(dir.join(format!("out{i}")));
            });
        }
    });
    let _ = std::fs::remove_dir_all(&dir);
    let counts = counts.into_inner().unwrap();
    let bad = bad.into_inner().unwrap();
    eprintln!(
        "{COMBINATIONS} combinations of 2 - 3 keys at their bounds, by exit status: {counts:?}"
    );
    assert!(
        bad.is_empty(),
        "{} of {COMBINATIONS} broke the contract:\n{}",
        bad.len(),
        bad.join("\n")
    );
    assert!(
        counts.get(&2).copied().unwrap_or(0) >= 10 && counts.get(&0).copied().unwrap_or(0) >= 1,
        "both refusals and runs: {counts:?}"
    );
}
