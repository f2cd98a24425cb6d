//! The product FMUs (fluid, FE structure, membrane) through the raw binding: FMU states restore
//! into a fresh instance and continue bit for bit, corrupted or foreign states are refused with
//! fmi2Error (never a panic or fmi2Fatal), and a step that would leave a non-finite state or
//! output never answers fmi2OK (docs/RELIABILITY.md sections 6 and 7).

use fmi2_slave::Causality;
use fmi_host::fmi2::*;
use fmi_host::{pack_scene, take_log, Instance, ProductFmu};
use std::path::PathBuf;
use std::sync::OnceLock;

/// The packed FMUs of the scenes used here (one packing per test process).
struct Packed {
    /// Fluid of rigid_wall (no structure).
    rigid_wall: Vec<ProductFmu>,
    /// Fluid and FE structure of membrane_dz.
    membrane_dz_fe: Vec<ProductFmu>,
    /// Fluid and membrane of membrane_dz with structure.model = membrane.
    membrane_dz_membrane: Vec<ProductFmu>,
    /// Fluid and FE structure of compliant_sphere.
    compliant_sphere: Vec<ProductFmu>,
}

fn packed() -> &'static Packed {
    static P: OnceLock<Packed> = OnceLock::new();
    P.get_or_init(|| {
        let dir: PathBuf =
            std::env::temp_dir().join(format!("bcosim-products-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let coarse = ["bubble.panels=16"];
        Packed {
            rigid_wall: pack_scene(&dir, "rigid_wall", "rigid_wall", &coarse),
            membrane_dz_fe: pack_scene(&dir, "membrane_dz_fe", "membrane_dz", &coarse),
            membrane_dz_membrane: pack_scene(
                &dir,
                "membrane_dz_membrane",
                "membrane_dz",
                &["bubble.panels=16", "structure.model=membrane"],
            ),
            compliant_sphere: pack_scene(&dir, "compliant_sphere", "compliant_sphere", &coarse),
        }
    })
}

/// Every FMU kind with a label: fluid (free of structure, and coupled), FE structure, membrane.
fn cases() -> Vec<(&'static str, &'static ProductFmu)> {
    let p = packed();
    vec![
        ("rigid_wall/fluid", &p.rigid_wall[0]),
        ("compliant_sphere/fluid", &p.compliant_sphere[0]),
        ("membrane_dz/fluid", &p.membrane_dz_fe[0]),
        ("membrane_dz/structure", &p.membrane_dz_fe[1]),
        ("compliant_sphere/structure", &p.compliant_sphere[1]),
        ("membrane_dz/membrane", &p.membrane_dz_membrane[1]),
    ]
}

const H: f64 = 1e-3;

/// The inputs of step `k`: a structure gets a pressure above ambient that grows with k, a fluid
/// a small normal velocity of its interface (none without one).
fn inputs(fmu: &ProductFmu, k: usize) -> (Vec<u32>, Vec<f64>) {
    if fmu.id == "bubble_fluid" {
        let vr = fmu.array("vn");
        let v = (0..vr.len())
            .map(|i| 1e-3 * (k as f64 + 1.0) * (1.0 + i as f64 / 10.0))
            .collect();
        (vr, v)
    } else {
        let vr = fmu.array("p");
        let v = (0..vr.len())
            .map(|i| 1.0 + 0.05 * (k as f64 + 1.0) * (1.0 - i as f64 / vr.len() as f64))
            .collect();
        (vr, v)
    }
}

/// Steps `from..to` of the schedule; every Real output after each step, as bit patterns.
fn steps(fmu: &ProductFmu, inst: &Instance<'_>, from: usize, to: usize) -> Vec<Vec<u64>> {
    let outs = fmu.reals(Causality::Output);
    (from..to)
        .map(|k| {
            let (vr, v) = inputs(fmu, k);
            assert_eq!(
                inst.set_real(&vr, &v),
                fmi2Status_fmi2OK,
                "{:?}",
                take_log()
            );
            let s = inst.do_step(k as f64 * H, H);
            assert_eq!(
                s,
                fmi2Status_fmi2OK,
                "{} step {k}: {:?}",
                fmu.id,
                take_log()
            );
            inst.get_real(&outs)
                .unwrap()
                .iter()
                .map(|x| x.to_bits())
                .collect()
        })
        .collect()
}

/// A state after `k` steps, serialised.
fn state_after(fmu: &ProductFmu, inst: &Instance<'_>, k: usize) -> Vec<u8> {
    inst.initialise();
    steps(fmu, inst, 0, k);
    let s = inst.get_state();
    let b = inst.serialize(s);
    inst.free_state(s);
    b
}

#[test]
fn a_state_restored_into_a_fresh_instance_continues_bit_for_bit() {
    for (label, fmu) in cases() {
        let lib = fmu.load();
        let a = lib.instance("uninterrupted");
        let bytes = state_after(fmu, &a, 3);
        let reference = steps(fmu, &a, 3, 6);
        // What fmusim --initial-fmu-state-file does: instantiate, deserialise, set, step.
        let b = lib.instance("restored");
        let s = b.deserialize(&bytes).expect("deserialise");
        assert_eq!(
            b.set_state(s),
            fmi2Status_fmi2OK,
            "{label}: {:?}",
            take_log()
        );
        b.free_state(s);
        let continued = steps(fmu, &b, 3, 6);
        assert!(continued == reference, "{label}: the restored run differs");
        // The calculated parameters are the same too.
        let calc = fmu.reals(Causality::CalculatedParameter);
        let bits = |i: &Instance<'_>| -> Vec<u64> {
            i.get_real(&calc)
                .unwrap()
                .iter()
                .map(|x| x.to_bits())
                .collect()
        };
        assert_eq!(bits(&a), bits(&b), "{label}: calculated parameters");
    }
}

#[test]
fn a_restored_state_keeps_the_parameters_it_was_saved_with() {
    let fmu = &packed().membrane_dz_membrane[1];
    let lib = fmu.load();
    let a = lib.instance("a");
    let tension = fmu.vr("tension");
    assert_eq!(a.set_real(&[tension], &[0.5]), fmi2Status_fmi2OK);
    let bytes = state_after(fmu, &a, 2);
    let reference = steps(fmu, &a, 2, 4);
    let b = lib.instance("b");
    let s = b.deserialize(&bytes).unwrap();
    assert_eq!(b.set_state(s), fmi2Status_fmi2OK, "{:?}", take_log());
    assert_eq!(b.get_real(&[tension]).unwrap(), vec![0.5]);
    assert!(steps(fmu, &b, 2, 4) == reference);
}

/// Every Real variable of an instance (a refused call must leave it unchanged).
fn all_reals(fmu: &ProductFmu, inst: &Instance<'_>) -> Vec<u64> {
    let vr: Vec<u32> = fmu
        .desc
        .variables
        .iter()
        .filter(|v| v.ty == fmi2_slave::VarType::Real)
        .map(|v| v.vr)
        .collect();
    inst.get_real(&vr)
        .unwrap()
        .iter()
        .map(|x| x.to_bits())
        .collect()
}

#[test]
fn every_single_byte_corruption_of_a_state_is_refused() {
    let mut report = Vec::new();
    for (label, fmu) in cases() {
        let lib = fmu.load();
        let a = lib.instance("a");
        let bytes = state_after(fmu, &a, 2);
        let before = all_reals(fmu, &a);
        let (mut tried, mut refused) = (0usize, 0usize);
        let mut accepted = Vec::new();
        for i in 0..bytes.len() {
            for flip in [0x01u8, 0x80, 0xff] {
                let mut c = bytes.clone();
                c[i] ^= flip;
                tried += 1;
                match a.deserialize(&c) {
                    Err(s) if s == fmi2Status_fmi2Error => refused += 1,
                    Err(s) => panic!("{label}: byte {i} ^ {flip:#x}: status {s}"),
                    Ok(st) => {
                        accepted.push((i, flip));
                        a.free_state(st);
                    }
                }
            }
        }
        for n in [0, 1, 8, bytes.len() / 2, bytes.len() - 1] {
            tried += 1;
            match a.deserialize(&bytes[..n]) {
                Err(s) if s == fmi2Status_fmi2Error => refused += 1,
                Err(s) => panic!("{label}: truncated to {n} bytes: status {s}"),
                Ok(st) => {
                    accepted.push((n, 0));
                    a.free_state(st);
                }
            }
        }
        take_log();
        assert!(
            accepted.is_empty(),
            "{label}: {} of {tried} corruptions accepted, first {:?}",
            accepted.len(),
            &accepted[..accepted.len().min(8)]
        );
        assert_eq!(
            all_reals(fmu, &a),
            before,
            "{label}: a refused state changed the instance"
        );
        assert_eq!(a.do_step(2.0 * H, H), fmi2Status_fmi2OK, "{label}");
        report.push(format!("{label}: {refused} of {tried} refused"));
    }
    eprintln!("{}", report.join("\n"));
}

#[test]
fn states_of_another_scene_or_another_kind_are_refused_with_an_error() {
    let p = packed();
    let pairs: [(&str, &ProductFmu, &ProductFmu); 4] = [
        (
            "structure -> membrane",
            &p.membrane_dz_fe[1],
            &p.membrane_dz_membrane[1],
        ),
        (
            "membrane -> structure",
            &p.membrane_dz_membrane[1],
            &p.membrane_dz_fe[1],
        ),
        (
            "fluid rigid_wall -> fluid compliant_sphere",
            &p.rigid_wall[0],
            &p.compliant_sphere[0],
        ),
        (
            "structure compliant_sphere -> structure membrane_dz",
            &p.compliant_sphere[1],
            &p.membrane_dz_fe[1],
        ),
    ];
    for (label, from, to) in pairs {
        let (lf, lt) = (from.load(), to.load());
        let a = lf.instance("from");
        let bytes = state_after(from, &a, 1);
        let b = lt.instance("to");
        b.initialise();
        take_log();
        assert_eq!(
            b.deserialize(&bytes).err(),
            Some(fmi2Status_fmi2Error),
            "{label}"
        );
        assert!(
            fmi_host::log_contains("fmi2DeSerializeFMUstate"),
            "{label}: no message"
        );
        // An FMU state pointer of the other instance (a host mixing up its instances).
        take_log();
        let s = a.get_state();
        assert_eq!(b.set_state(s), fmi2Status_fmi2Error, "{label}: pointer");
        assert!(
            fmi_host::log_contains("fmi2SetFMUstate"),
            "{label}: no message"
        );
        a.free_state(s);
        // b is unharmed.
        assert_eq!(
            b.do_step(0.0, H),
            fmi2Status_fmi2OK,
            "{label}: {:?}",
            take_log()
        );
    }
}

#[test]
fn huge_inputs_never_give_a_non_finite_state_behind_ok() {
    for (label, fmu) in cases() {
        let lib = fmu.load();
        let a = lib.instance("a");
        a.initialise();
        let vr = if fmu.id == "bubble_fluid" {
            fmu.array("vn")
        } else {
            fmu.array("p")
        };
        if vr.is_empty() {
            continue;
        }
        if fmu.id == "bubble_fluid" {
            // A structure velocity beyond the model's physical range (vn_limit, 1e3 sqrt(p_inf/rho))
            // is refused with the value and the range named, as its derivative is; never a false
            // "collapse" behind fmi2OK.
            for x in [1e7, 1e10, 1e150, 1e300] {
                take_log();
                assert_eq!(a.set_real(&vr, &vec![x; vr.len()]), fmi2Status_fmi2Error);
                assert!(
                    fmi_host::log_contains(&format!("vn[1] = {x:e} is outside the physical range")),
                    "{label}: {:?}",
                    take_log()
                );
            }
            assert_eq!(
                a.do_step(0.0, H),
                fmi2Status_fmi2OK,
                "{label}: {:?}",
                take_log()
            );
            continue;
        }
        assert_eq!(a.set_real(&vr, &vec![1e300; vr.len()]), fmi2Status_fmi2OK);
        let s = a.do_step(0.0, H);
        let outs = fmu.reals(Causality::Output);
        let values = a.get_real(&outs);
        let log = take_log();
        eprintln!("{label}: status {s}, log {log:?}");
        let all_finite = values.is_ok_and(|v| v.iter().all(|x| x.is_finite()));
        assert!(
            s == fmi2Status_fmi2Discard
                || s == fmi2Status_fmi2Error
                || (s == fmi2Status_fmi2OK && all_finite),
            "{label}: status {s} with finite outputs: {all_finite}"
        );
        if s == fmi2Status_fmi2Discard {
            assert_eq!(a.terminated(), Ok(true), "{label}");
        }
    }
}

#[test]
fn a_non_positive_ambient_pressure_is_refused_by_every_fmu() {
    for (label, fmu) in cases() {
        let lib = fmu.load();
        for p_inf in [0.0, -1.0] {
            let a = lib.instance("a");
            assert_eq!(a.setup(0.0), fmi2Status_fmi2OK);
            assert_eq!(a.enter_init(), fmi2Status_fmi2OK);
            assert_eq!(a.set_real(&[fmu.vr("p_inf")], &[p_inf]), fmi2Status_fmi2OK);
            take_log();
            assert_eq!(
                a.exit_init(),
                fmi2Status_fmi2Error,
                "{label}: p_inf = {p_inf}"
            );
            assert!(fmi_host::log_contains("p_inf"), "{label}: {:?}", take_log());
        }
    }
}

/// The scene's parameter rules hold for a host that sets parameters itself: a density of 1e300
/// rho_f (the scene allows [1e-6, 1e6] rho_f) set before initialisation is refused at
/// fmi2ExitInitializationMode with the parameter and its range named, not accepted through a step.
#[test]
fn a_density_outside_the_scene_rule_is_refused_at_initialisation() {
    for (label, fmu) in cases() {
        let Some(density) = fmu
            .desc
            .variables
            .iter()
            .find(|v| v.name.ends_with(".density"))
        else {
            continue;
        };
        let lib = fmu.load();
        let a = lib.instance("a");
        assert_eq!(a.set_real(&[density.vr], &[1e300]), fmi2Status_fmi2OK);
        assert_eq!(a.setup(0.0), fmi2Status_fmi2OK);
        assert_eq!(a.enter_init(), fmi2Status_fmi2OK);
        take_log();
        assert_eq!(a.exit_init(), fmi2Status_fmi2Error, "{label}");
        let says = format!(
            "{} = 1e300: must be within [1e-6, 1e6] `rho_f`",
            density.name
        );
        assert!(fmi_host::log_contains(&says), "{label}: {:?}", take_log());
        assert_eq!(a.do_step(0.0, H), fmi2Status_fmi2Error, "{label}");
    }
}

/// fmi2GetDirectionalDerivative through the raw binding: the FMUs with an interface answer it
/// after a step (finite, the same column by column as along a seed), a broken call (null
/// pointers, an input as unknown, an output as known, a non-finite seed) is an fmi2Error that
/// leaves the instance stepping on; the rigid-wall fluid, which declares no derivatives, refuses.
#[test]
fn directional_derivatives_are_answered_or_refused_with_an_error() {
    for (label, fmu) in cases() {
        let lib = fmu.load();
        let a = lib.instance("dd");
        let sj = fmu
            .desc
            .variable(fmi2_slave::STEP_JACOBIAN_VR, fmi2_slave::VarType::Boolean)
            .filter(|v| v.name == fmi2_slave::STEP_JACOBIAN)
            .map(|v| v.vr);
        assert_eq!(
            sj.is_some(),
            fmu.desc.provides_directional_derivative,
            "{label}"
        );
        if let Some(vr) = sj {
            assert_eq!(a.set_boolean(&[vr], &[true]), fmi2Status_fmi2OK, "{label}");
        }
        a.initialise();
        if let Some(vr) = sj {
            assert_eq!(a.get_boolean(&[vr]), Ok(vec![true]), "{label}");
            // fixed: not after initialisation
            assert_eq!(
                a.set_boolean(&[vr], &[false]),
                fmi2Status_fmi2Error,
                "{label}"
            );
        }
        let (unknowns, knowns) = if fmu.id == "bubble_fluid" {
            (fmu.array("p"), fmu.array("vn"))
        } else {
            (fmu.array("vn"), fmu.array("p"))
        };
        assert_eq!(
            fmu.desc.provides_directional_derivative,
            !knowns.is_empty(),
            "{label}"
        );
        if knowns.is_empty() {
            let out = fmu.reals(Causality::Output);
            assert_eq!(
                a.directional_derivative(&out[..1], &[], &[], false),
                Err(fmi2Status_fmi2Error),
                "{label}"
            );
            continue;
        }
        let n = knowns.len();
        let h = if fmu.id == "bubble_fluid" {
            a.get_real(&[fmu.vr("dt_next")]).unwrap()[0]
        } else {
            H
        };
        let (vr, v) = inputs(fmu, 0);
        assert_eq!(a.set_real(&vr, &v), fmi2Status_fmi2OK);
        assert_eq!(
            a.do_step(0.0, h),
            fmi2Status_fmi2OK,
            "{label}: {:?}",
            take_log()
        );
        let seed: Vec<f64> = (0..n).map(|i| 1.0 + i as f64 / n as f64).collect();
        let dz = a
            .directional_derivative(&unknowns, &knowns, &seed, false)
            .unwrap_or_else(|s| panic!("{label}: status {s}: {:?}", take_log()));
        assert!(
            dz.iter().all(|x| x.is_finite()) && dz.iter().any(|&x| x != 0.0),
            "{label}"
        );
        let mut by_columns = vec![0.0; unknowns.len()];
        for (j, &k) in knowns.iter().enumerate() {
            let col = a
                .directional_derivative(&unknowns, &[k], &[1.0], false)
                .unwrap();
            for (b, c) in by_columns.iter_mut().zip(col) {
                *b += c * seed[j];
            }
        }
        let largest = dz.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        for (x, y) in dz.iter().zip(&by_columns) {
            assert!((x - y).abs() <= 1e-9 * largest, "{label}: {x} against {y}");
        }
        type Call<'a> = (&'a [u32], &'a [u32], &'a [f64], bool);
        let bad: [Call<'_>; 4] = [
            (&unknowns, &knowns, &seed, true),
            (&knowns[..1], &knowns[..1], &[1.0], false),
            (&unknowns[..1], &unknowns[..1], &[1.0], false),
            (&unknowns[..1], &knowns[..1], &[f64::NAN], false),
        ];
        for (i, (u, k, d, null)) in bad.into_iter().enumerate() {
            assert_eq!(
                a.directional_derivative(u, k, d, null),
                Err(fmi2Status_fmi2Error),
                "{label}: broken call {i}"
            );
        }
        assert_eq!(
            a.do_step(h, h),
            fmi2Status_fmi2OK,
            "{label}: {:?}",
            take_log()
        );
    }
}
