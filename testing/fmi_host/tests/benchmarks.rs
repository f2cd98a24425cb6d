//! The benchmark FMUs of `testing/benchmarks` through a real host: packed, unzipped, loaded with the
//! raw fmi2 bindings, coupled by hand, and compared bit for bit with the same calls made on the
//! Models in-process.

use benchmarks::elastic_tube::{self, TubeFluid, TubeSolid};
use benchmarks::two_mass::{vr_a, vr_b, TwoMassA, TwoMassB};
use fmi2_slave::{InstantiateContext, Model, NullLog, StepOutcome};
use fmi_host::fmi2::*;
use fmi_host::{pack_benchmarks, unzip, Instance, Library};
use std::path::PathBuf;
use std::sync::OnceLock;

/// The four FMUs packed and unzipped once per test process: dir/<id>/ for each.
fn fmu_dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("bcosim-bench-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let fmus = pack_benchmarks(&dir);
        assert_eq!(fmus.len(), 4);
        for fmu in &fmus {
            assert!(fmu.exists(), "{}", fmu.display());
            unzip(fmu, &dir.join(fmu.file_stem().unwrap()));
        }
        dir
    })
}

fn lib(id: &str) -> Library {
    Library::load(&fmu_dir().join(id), id)
}

fn model<M: Model>() -> M {
    let d = M::describe(None).unwrap();
    let mut m = M::instantiate(InstantiateContext {
        instance_name: "in-process",
        resources: None,
        description: &d,
    })
    .unwrap();
    m.setup_experiment(0.0, None, None);
    m.exit_initialization_mode(&NullLog).unwrap();
    m
}

fn ok(s: fmi2Status) {
    assert_eq!(s, fmi2Status_fmi2OK, "{:?}", fmi_host::take_log());
}

const XS: [u32; 2] = [vr_a::X, vr_a::X + 1];

/// Serial explicit coupling, A first, with extrapolated input derivatives, by hand: once through
/// the FMUs, once on the Models, every output compared bit for bit.
#[test]
fn two_mass_fmus_match_the_models_bit_for_bit() {
    let (la, lb) = (lib("two_mass_a"), lib("two_mass_b"));
    let (a, b) = (la.instance("a"), lb.instance("b"));
    a.initialise();
    b.initialise();
    let mut ma: TwoMassA = model();
    let mut mb: TwoMassB = model();
    let h = 0.01;
    // Initial outputs, read before the first step.
    let x0 = b.get_real(&XS).unwrap();
    ok(a.set_real(&XS, &x0));
    for (k, &r) in XS.iter().enumerate() {
        ma.set_real(r, mb.get_real(vr_b::X + k as u32).unwrap())
            .unwrap();
    }
    let y0 = a.get_real(&[vr_a::Y]).unwrap()[0];
    assert_eq!(y0.to_bits(), ma.get_real(vr_a::Y).unwrap().to_bits());
    assert_eq!(y0, 10.0, "kc (u1_0 - u2_0) with the defaults");
    let (mut x_prev, mut y_prev) = (x0.clone(), y0);
    for i in 0..50 {
        let t = i as f64 * h;
        // A: inputs from B, derivative extrapolated from the last two samples.
        let x = b.get_real(&XS).unwrap();
        let dx: Vec<f64> = x.iter().zip(&x_prev).map(|(x, p)| (x - p) / h).collect();
        ok(a.set_real(&XS, &x));
        ok(a.set_real_input_derivatives(&XS, &[1, 1], &dx));
        ok(a.do_step(t, h));
        for k in 0..2 {
            ma.set_real(XS[k], x[k]).unwrap();
            ma.set_real_input_derivative(XS[k], 1, dx[k]).unwrap();
        }
        assert_eq!(ma.do_step(t, h, &NullLog).unwrap(), StepOutcome::Complete);
        // B: the force from A's step.
        let y = a.get_real(&[vr_a::Y]).unwrap()[0];
        let dy = (y - y_prev) / h;
        ok(b.set_real(&[vr_b::Y], &[y]));
        ok(b.set_real_input_derivatives(&[vr_b::Y], &[1], &[dy]));
        ok(b.do_step(t, h));
        mb.set_real(vr_b::Y, y).unwrap();
        mb.set_real_input_derivative(vr_b::Y, 1, dy).unwrap();
        assert_eq!(mb.do_step(t, h, &NullLog).unwrap(), StepOutcome::Complete);
        let fmu: Vec<u64> = a
            .get_real(&[vr_a::Y, vr_a::U1, vr_a::V1])
            .unwrap()
            .into_iter()
            .chain(b.get_real(&XS).unwrap())
            .map(f64::to_bits)
            .collect();
        let inproc: Vec<u64> = [vr_a::Y, vr_a::U1, vr_a::V1]
            .iter()
            .map(|&r| ma.get_real(r).unwrap())
            .chain(XS.iter().map(|&r| mb.get_real(r).unwrap()))
            .map(f64::to_bits)
            .collect();
        assert_eq!(fmu, inproc, "step {i}");
        (x_prev, y_prev) = (x, y);
    }
    // The oscillation is under way (not a trivially zero run).
    assert!(b.get_real(&[vr_b::X]).unwrap()[0].abs() > 1e-2);
}

fn outputs_a(a: &Instance<'_>) -> Vec<u64> {
    a.get_real(&[vr_a::Y, vr_a::U1, vr_a::V1])
        .unwrap()
        .into_iter()
        .map(f64::to_bits)
        .collect()
}

/// fmi2GetFMUstate, a step, fmi2SetFMUstate, the same step again: bit-identical outputs, also
/// through a serialised and deserialised state; the input derivatives are part of the state.
#[test]
fn two_mass_state_restore_repeats_a_step_bit_for_bit() {
    let la = lib("two_mass_a");
    let a = la.instance("a");
    a.initialise();
    let h = 0.01;
    for i in 0..10 {
        ok(a.set_real(&XS, &[0.01 * i as f64, 0.1]));
        ok(a.set_real_input_derivatives(&XS, &[1, 1], &[0.5, -0.2]));
        ok(a.do_step(i as f64 * h, h));
    }
    ok(a.set_real(&XS, &[0.2, 0.3]));
    ok(a.set_real_input_derivatives(&XS, &[1, 1], &[1.5, 2.0]));
    let s = a.get_state();
    ok(a.do_step(0.1, h));
    let first = outputs_a(&a);
    ok(a.do_step(0.11, h));
    ok(a.set_state(s));
    // No inputs set again: the restored state carries values and derivatives.
    ok(a.do_step(0.1, h));
    assert_eq!(outputs_a(&a), first);
    let bytes = a.serialize(s);
    let s2 = a.deserialize(&bytes).unwrap();
    ok(a.do_step(0.11, h));
    ok(a.set_state(s2));
    ok(a.do_step(0.1, h));
    assert_eq!(outputs_a(&a), first);
    a.free_state(s);
    a.free_state(s2);
    // A repeated step with different inputs gives a different answer (the restore is real).
    let lb = lib("two_mass_b");
    let b = lb.instance("b");
    b.initialise();
    let sb = b.get_state();
    ok(b.set_real(&[vr_b::Y], &[1.0]));
    ok(b.do_step(0.0, h));
    let u_forced = b.get_real(&[vr_b::X]).unwrap()[0];
    ok(b.set_state(sb));
    ok(b.do_step(0.0, h));
    assert_eq!(b.get_real(&[vr_b::X]).unwrap()[0], 0.0);
    assert!(u_forced > 0.0);
    b.free_state(sb);
}

/// Bad parameters are fmi2Error with a message, never a crash.
#[test]
fn two_mass_bad_parameter_is_an_error() {
    let la = lib("two_mass_a");
    let a = la.instance("a");
    assert_eq!(a.set_real(&[vr_a::M1], &[0.0]), fmi2Status_fmi2Error);
    assert!(fmi_host::log_contains("m1 = 0"));
}

/// The tube pair through the FMUs: initial outputs are the tutorial's initial state, and serial
/// explicit windows match the Models bit for bit, up to and including the window where the
/// explicit scheme blows up (the strong added-mass coupling that makes the tutorial use implicit
/// coupling with IQN-ILS): the solid FMU discards that step exactly as the Model does.
#[test]
fn tube_fmus_match_the_models_bit_for_bit() {
    use elastic_tube::vr;
    let n1 = elastic_tube::N_CELLS + 1;
    let xs: Vec<u32> = (0..n1 as u32).map(|i| vr::X + i).collect();
    let ys: Vec<u32> = (0..n1 as u32).map(|i| vr::Y + i).collect();
    let (lf, ls) = (lib("tube_fluid"), lib("tube_solid"));
    let (f, s) = (lf.instance("fluid"), ls.instance("solid"));
    f.initialise();
    s.initialise();
    let mut mf: TubeFluid = model();
    let mut ms: TubeSolid = model();
    assert!(f.get_real(&ys).unwrap().iter().all(|&p| p == 0.0));
    let a0 = elastic_tube::TubeParams::default().a0();
    assert!(s.get_real(&xs).unwrap().iter().all(|&a| a == a0));
    let dt = 0.01;
    let mut blew_up = None;
    for k in 0..10 {
        let t = k as f64 * dt;
        let a = s.get_real(&xs).unwrap();
        ok(f.set_real(&xs, &a));
        for (i, &r) in xs.iter().enumerate() {
            assert_eq!(a[i].to_bits(), ms.get_real(r).unwrap().to_bits());
            mf.set_real(r, a[i]).unwrap();
        }
        if k == 1 {
            // State restore through the FMU repeats a fluid window bit for bit.
            let st = f.get_state();
            ok(f.do_step(t, dt));
            let first = f.get_real(&ys).unwrap();
            ok(f.set_state(st));
            ok(f.do_step(t, dt));
            let again = f.get_real(&ys).unwrap();
            assert!(first
                .iter()
                .zip(&again)
                .all(|(a, b)| a.to_bits() == b.to_bits()));
            f.free_state(st);
        } else {
            ok(f.do_step(t, dt));
        }
        assert_eq!(mf.do_step(t, dt, &NullLog).unwrap(), StepOutcome::Complete);
        let p = f.get_real(&ys).unwrap();
        for (i, &r) in ys.iter().enumerate() {
            assert_eq!(
                p[i].to_bits(),
                mf.get_real(r).unwrap().to_bits(),
                "window {k}, node {i}"
            );
        }
        ok(s.set_real(&ys, &p));
        for (i, &r) in ys.iter().enumerate() {
            ms.set_real(r, p[i]).unwrap();
        }
        let status = s.do_step(t, dt);
        let outcome = ms.do_step(t, dt, &NullLog).unwrap();
        if status == fmi2Status_fmi2Discard {
            assert!(matches!(outcome, StepOutcome::Discard { .. }));
            blew_up = Some(k);
            break;
        }
        ok(status);
        assert_eq!(outcome, StepOutcome::Complete);
    }
    let k = blew_up.expect("serial explicit coupling of the tube is expected to blow up");
    assert!(k >= 2, "blew up in window {k}");
}
