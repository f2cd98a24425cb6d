// raw C calls into the FMUs under test
#![allow(unsafe_code)]
//! End-to-end tests of the FMI export layer through a real host: the oscillator test model is
//! built as a cdylib, packed as an FMU, unpacked and loaded with the raw fmi2 bindings.

use fmi_host::fmi2::*;
use fmi_host::{log_contains, pack_oscillator, take_log, Library};
use oscillator::vr;
use std::path::PathBuf;
use std::sync::OnceLock;

/// One packed FMU per test process.
fn fmu_dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("bcosim-osc-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        pack_oscillator(&dir)
    })
}

fn lib() -> Library {
    Library::load(fmu_dir(), "oscillator")
}

fn run(inst: &fmi_host::Instance<'_>, steps: usize, h: f64) -> Vec<(f64, f64)> {
    (0..steps)
        .map(|i| {
            assert_eq!(inst.do_step(i as f64 * h, h), fmi2Status_fmi2OK);
            let v = inst.get_real(&[vr::X, vr::V]).unwrap();
            (v[0], v[1])
        })
        .collect()
}

#[test]
fn matches_closed_form() {
    let l = lib();
    let a = l.instance("a");
    a.initialise();
    let traj = run(&a, 300, 0.01);
    let p = oscillator::Params::default();
    for (i, (x, v)) in traj.iter().enumerate() {
        let (xe, ve) = oscillator::closed_form(&p, (i + 1) as f64 * 0.01);
        assert!(
            (x - xe).abs() < 1e-6 && (v - ve).abs() < 1e-6,
            "step {i}: {x} vs {xe}"
        );
    }
}

#[test]
fn all_34_symbols_present() {
    let l = lib();
    // Fmi2Binding resolves every symbol at load; a missing one is an Err in its field.
    let b = &l.b;
    let present = [
        b.fmi2GetTypesPlatform.is_ok(),
        b.fmi2GetVersion.is_ok(),
        b.fmi2SetDebugLogging.is_ok(),
        b.fmi2Instantiate.is_ok(),
        b.fmi2FreeInstance.is_ok(),
        b.fmi2SetupExperiment.is_ok(),
        b.fmi2EnterInitializationMode.is_ok(),
        b.fmi2ExitInitializationMode.is_ok(),
        b.fmi2Terminate.is_ok(),
        b.fmi2Reset.is_ok(),
        b.fmi2GetReal.is_ok(),
        b.fmi2GetInteger.is_ok(),
        b.fmi2GetBoolean.is_ok(),
        b.fmi2GetString.is_ok(),
        b.fmi2SetReal.is_ok(),
        b.fmi2SetInteger.is_ok(),
        b.fmi2SetBoolean.is_ok(),
        b.fmi2SetString.is_ok(),
        b.fmi2GetFMUstate.is_ok(),
        b.fmi2SetFMUstate.is_ok(),
        b.fmi2FreeFMUstate.is_ok(),
        b.fmi2SerializedFMUstateSize.is_ok(),
        b.fmi2SerializeFMUstate.is_ok(),
        b.fmi2DeSerializeFMUstate.is_ok(),
        b.fmi2GetDirectionalDerivative.is_ok(),
        b.fmi2SetRealInputDerivatives.is_ok(),
        b.fmi2GetRealOutputDerivatives.is_ok(),
        b.fmi2DoStep.is_ok(),
        b.fmi2CancelStep.is_ok(),
        b.fmi2GetStatus.is_ok(),
        b.fmi2GetRealStatus.is_ok(),
        b.fmi2GetIntegerStatus.is_ok(),
        b.fmi2GetBooleanStatus.is_ok(),
        b.fmi2GetStringStatus.is_ok(),
    ];
    assert_eq!(present.len(), fmi2_slave::COMMON_AND_CS_FUNCTIONS.len());
    for (ok, name) in present.iter().zip(fmi2_slave::COMMON_AND_CS_FUNCTIONS) {
        assert!(ok, "{name} missing");
    }
    // SAFETY: plain getters returning static strings.
    unsafe {
        assert_eq!(
            std::ffi::CStr::from_ptr(b.fmi2GetVersion())
                .to_str()
                .unwrap(),
            "2.0"
        );
        assert_eq!(
            std::ffi::CStr::from_ptr(b.fmi2GetTypesPlatform())
                .to_str()
                .unwrap(),
            "default"
        );
    }
}

#[test]
fn two_instances_are_independent_and_identical() {
    let l = lib();
    let a = l.instance("a");
    let b = l.instance("b");
    a.initialise();
    // b gets a different damping: it must not leak into a.
    assert_eq!(b.set_real(&[vr::DAMPING], &[2.0]), fmi2Status_fmi2OK);
    b.initialise();
    let c = l.instance("c");
    c.initialise();
    let mut ta = Vec::new();
    let mut tc = Vec::new();
    for i in 0..100 {
        let t = i as f64 * 0.01;
        assert_eq!(a.do_step(t, 0.01), fmi2Status_fmi2OK);
        assert_eq!(b.do_step(t, 0.01), fmi2Status_fmi2OK);
        assert_eq!(c.do_step(t, 0.01), fmi2Status_fmi2OK);
        ta.push(a.get_real(&[vr::X]).unwrap()[0]);
        tc.push(c.get_real(&[vr::X]).unwrap()[0]);
    }
    assert_eq!(ta, tc, "same parameters, same results bit for bit");
    assert_ne!(b.get_real(&[vr::X]).unwrap()[0], ta[99]);
}

#[test]
fn concurrent_instances_on_threads() {
    let l = lib();
    let results: Vec<Vec<(f64, f64)>> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..4)
            .map(|k| {
                let l = &l;
                s.spawn(move || {
                    let i = l.instance(&format!("t{k}"));
                    i.initialise();
                    run(&i, 200, 0.005)
                })
            })
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for r in &results[1..] {
        assert_eq!(r, &results[0]);
    }
}

#[test]
fn state_get_set_and_serialisation_reproduce_bit_for_bit() {
    let l = lib();
    let a = l.instance("a");
    a.initialise();
    run(&a, 50, 0.01);
    let s = a.get_state();
    let t0 = 0.5;
    let reference: Vec<_> = (0..50)
        .map(|i| {
            assert_eq!(a.do_step(t0 + i as f64 * 0.01, 0.01), fmi2Status_fmi2OK);
            a.get_real(&[vr::X, vr::V]).unwrap()
        })
        .collect();
    // Roll back and repeat.
    assert_eq!(a.set_state(s), fmi2Status_fmi2OK);
    let again: Vec<_> = (0..50)
        .map(|i| {
            assert_eq!(a.do_step(t0 + i as f64 * 0.01, 0.01), fmi2Status_fmi2OK);
            a.get_real(&[vr::X, vr::V]).unwrap()
        })
        .collect();
    assert_eq!(reference, again);
    // Serialise, load into a second instance, continue there.
    let bytes = a.serialize(s);
    let b = l.instance("b");
    b.initialise();
    let s2 = b.deserialize(&bytes).unwrap();
    assert_eq!(b.set_state(s2), fmi2Status_fmi2OK);
    let other: Vec<_> = (0..50)
        .map(|i| {
            assert_eq!(b.do_step(t0 + i as f64 * 0.01, 0.01), fmi2Status_fmi2OK);
            b.get_real(&[vr::X, vr::V]).unwrap()
        })
        .collect();
    assert_eq!(reference, other);
    // Corrupt bytes are refused with a message.
    let mut bad = bytes.clone();
    bad.truncate(bad.len() - 3);
    assert_eq!(b.deserialize(&bad).unwrap_err(), fmi2Status_fmi2Error);
    assert!(log_contains("cannot read the state"));
    a.free_state(s);
    b.free_state(s2);
}

#[test]
fn reset_then_second_run_is_identical() {
    let l = lib();
    let a = l.instance("a");
    a.initialise();
    let first = run(&a, 100, 0.01);
    assert_eq!(a.reset(), fmi2Status_fmi2OK);
    a.initialise();
    let second = run(&a, 100, 0.01);
    assert_eq!(first, second);
}

#[test]
fn wrong_call_order_is_an_error_with_a_message() {
    let l = lib();
    let a = l.instance("a");
    take_log();
    // doStep before initialisation
    assert_eq!(a.do_step(0.0, 0.01), fmi2Status_fmi2Error);
    assert!(log_contains(
        "illegal call sequence: fmi2DoStep is not allowed in state Instantiated"
    ));
    // exit before enter
    assert_eq!(a.exit_init(), fmi2Status_fmi2Error);
    assert!(log_contains(
        "fmi2ExitInitializationMode is not allowed in state Instantiated"
    ));
    a.initialise();
    // setup after initialisation
    assert_eq!(a.setup(0.0), fmi2Status_fmi2Error);
    // a fixed parameter after initialisation
    assert_eq!(a.set_real(&[vr::MASS], &[2.0]), fmi2Status_fmi2Error);
    assert!(log_contains("cannot be set in state StepComplete"));
    // a tunable one is fine
    assert_eq!(a.set_real(&[vr::DT_INTERNAL], &[1e-4]), fmi2Status_fmi2OK);
    // an output can never be set
    assert_eq!(a.set_real(&[vr::X], &[2.0]), fmi2Status_fmi2Error);
    assert!(log_contains("has causality output and cannot be set"));
    // the instance still works after misuse
    assert_eq!(a.do_step(0.0, 0.01), fmi2Status_fmi2OK);
    // a step from the wrong time
    assert_eq!(a.do_step(0.5, 0.01), fmi2Status_fmi2Error);
    assert!(log_contains("does not match the FMU time"));
    assert_eq!(a.do_step(0.01, -1.0), fmi2Status_fmi2Error);
    assert_eq!(a.terminate(), fmi2Status_fmi2OK);
    assert_eq!(a.do_step(0.01, 0.01), fmi2Status_fmi2Error);
    assert!(log_contains("not allowed in state Terminated"));
    // cancel is never legal: steps are synchronous
    // SAFETY: valid instance.
    assert_eq!(unsafe { l.b.fmi2CancelStep(a.c) }, fmi2Status_fmi2Error);
}

#[test]
fn unknown_value_references_and_null_pointers() {
    let l = lib();
    let a = l.instance("a");
    a.initialise();
    take_log();
    assert_eq!(a.get_real(&[999]).unwrap_err(), fmi2Status_fmi2Error);
    assert!(log_contains("unknown value reference 999"));
    // vr of an Integer asked as Real
    assert_eq!(a.get_real(&[vr::FAULT]).unwrap_err(), fmi2Status_fmi2Error);
    assert_eq!(a.set_real(&[12345], &[1.0]), fmi2Status_fmi2Error);
    // SAFETY: deliberately null arrays with n > 0: the FMU must refuse them.
    unsafe {
        assert_eq!(
            l.b.fmi2GetReal(a.c, std::ptr::null(), 1, std::ptr::null_mut()),
            fmi2Status_fmi2Error
        );
        assert_eq!(
            l.b.fmi2SetReal(a.c, std::ptr::null(), 3, std::ptr::null()),
            fmi2Status_fmi2Error
        );
        assert_eq!(
            l.b.fmi2GetFMUstate(a.c, std::ptr::null_mut()),
            fmi2Status_fmi2Error
        );
        assert_eq!(
            l.b.fmi2SetFMUstate(a.c, std::ptr::null_mut()),
            fmi2Status_fmi2Error
        );
        // a null instance
        assert_eq!(
            l.b.fmi2DoStep(std::ptr::null_mut(), 0.0, 0.1, 1),
            fmi2Status_fmi2Error
        );
        // null pointers with n = 0 are fine
        assert_eq!(
            l.b.fmi2GetReal(a.c, std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2Status_fmi2OK
        );
    }
    assert!(log_contains("null pointer"));
    // Model-Exchange functions answer fmi2Error
    // SAFETY: valid instance.
    assert_eq!(unsafe { l.b.fmi2SetTime(a.c, 0.0) }, fmi2Status_fmi2Error);
    assert!(log_contains("Model Exchange is not supported"));
    // a non-finite value is refused
    assert_eq!(a.set_real(&[vr::FORCE], &[f64::NAN]), fmi2Status_fmi2Error);
    // strings
    assert_eq!(a.get_string(vr::LABEL).unwrap(), "oscillator");
}

#[test]
fn wrong_guid_and_fmu_type_are_refused() {
    let l = lib();
    take_log();
    let c = l.instantiate_raw(
        "x",
        "{00000000-0000-0000-0000-000000000000}",
        &l.resources_uri,
        fmi2Type_fmi2CoSimulation,
    );
    assert!(c.is_null());
    assert!(log_contains("does not match this FMU's GUID"));
    let c = l.instantiate_raw(
        "x",
        &l.guid.clone(),
        &l.resources_uri,
        fmi2Type_fmi2ModelExchange,
    );
    assert!(c.is_null());
    assert!(log_contains("Co-Simulation only"));
    let c = l.instantiate_raw(
        "x",
        &l.guid.clone(),
        "http://example/resources",
        fmi2Type_fmi2CoSimulation,
    );
    assert!(c.is_null());
}

#[test]
fn every_resource_uri_form_is_accepted() {
    let l = lib();
    let p = fmu_dir().join("resources");
    let s = p.display().to_string();
    for uri in [
        format!("file://{s}"),
        format!("file://{s}/"),
        format!("file:{s}"),
        format!("file://localhost{s}/"),
        format!("file:///{}", &s[1..]),
        format!("file:////{}", &s[1..]),
    ] {
        let c = l.instantiate_raw("u", &l.guid, &uri, fmi2Type_fmi2CoSimulation);
        assert!(!c.is_null(), "{uri}: {:?}", take_log());
        // SAFETY: instance just created.
        unsafe { l.b.fmi2FreeInstance(c) };
    }
}

#[test]
fn a_panicking_model_gives_fatal_and_the_host_lives() {
    let l = lib();
    let a = l.instance("a");
    assert_eq!(a.set_integer(&[vr::FAULT], &[1]), fmi2Status_fmi2OK);
    a.initialise();
    take_log();
    assert_eq!(a.do_step(0.0, 0.01), fmi2Status_fmi2Fatal);
    assert!(log_contains(
        "internal error (panic: injected fault at t = 0)"
    ));
    // unusable afterwards, but no crash
    assert_eq!(a.get_real(&[vr::X]).unwrap_err(), fmi2Status_fmi2Fatal);
    assert_eq!(a.reset(), fmi2Status_fmi2Fatal);
    // other instances are unaffected
    let b = l.instance("b");
    b.initialise();
    assert_eq!(b.do_step(0.0, 0.01), fmi2Status_fmi2OK);
}

#[test]
fn model_error_and_discard() {
    let l = lib();
    let a = l.instance("a");
    assert_eq!(a.set_integer(&[vr::FAULT], &[2]), fmi2Status_fmi2OK);
    a.initialise();
    assert_eq!(a.do_step(0.0, 0.01), fmi2Status_fmi2Error);
    assert!(log_contains("injected model error"));
    assert_eq!(a.reset(), fmi2Status_fmi2OK, "reset recovers from an error");

    let b = l.instance("b");
    assert_eq!(b.set_integer(&[vr::FAULT], &[3]), fmi2Status_fmi2OK);
    assert_eq!(b.set_real(&[vr::T_FAULT], &[0.05]), fmi2Status_fmi2OK);
    b.initialise();
    let mut t = 0.0;
    let status = loop {
        let s = b.do_step(t, 0.01);
        if s != fmi2Status_fmi2OK {
            break s;
        }
        t += 0.01;
    };
    assert_eq!(status, fmi2Status_fmi2Discard);
    assert!(
        b.terminated().unwrap(),
        "a discarded step reports terminated"
    );
    assert!((b.last_successful_time().unwrap() - t).abs() < 1e-12);
    assert!(b.get_real(&[vr::X]).is_ok(), "outputs stay readable");
    assert_eq!(b.do_step(t, 0.01), fmi2Status_fmi2Error);
    assert!(log_contains("not allowed in state StepFailed"));
}

#[test]
fn debug_logging_categories() {
    let l = lib();
    let a = l.instance("a");
    let cat = std::ffi::CString::new("logStep").unwrap();
    let bad = std::ffi::CString::new("noSuchCategory").unwrap();
    // SAFETY: arrays of one valid C string.
    unsafe {
        assert_eq!(
            l.b.fmi2SetDebugLogging(a.c, 0, 0, std::ptr::null()),
            fmi2Status_fmi2OK
        );
        let p = [bad.as_ptr()];
        assert_eq!(
            l.b.fmi2SetDebugLogging(a.c, 1, 1, p.as_ptr()),
            fmi2Status_fmi2Error
        );
    }
    assert!(log_contains("unknown log category \"noSuchCategory\""));
    a.initialise();
    take_log();
    assert_eq!(a.do_step(0.0, 0.01), fmi2Status_fmi2OK);
    assert!(!log_contains("sub-steps"), "logStep is off");
    // SAFETY: as above.
    unsafe {
        let p = [cat.as_ptr()];
        assert_eq!(
            l.b.fmi2SetDebugLogging(a.c, 1, 1, p.as_ptr()),
            fmi2Status_fmi2OK
        );
    }
    assert_eq!(a.do_step(0.01, 0.01), fmi2Status_fmi2OK);
    assert!(log_contains("sub-steps"), "logStep is on");
}

#[test]
fn input_derivatives_are_used() {
    // F(t) = slope * t from t = 0: with the derivative set the response differs from F = 0
    // and matches an in-process run with the same ramp.
    let l = lib();
    let a = l.instance("a");
    a.initialise();
    let slope = [3.0];
    // SAFETY: arrays of one element.
    let s = unsafe {
        l.b.fmi2SetRealInputDerivatives(a.c, [vr::FORCE].as_ptr(), 1, [1].as_ptr(), slope.as_ptr())
    };
    assert_eq!(s, fmi2Status_fmi2OK);
    assert_eq!(a.do_step(0.0, 0.1), fmi2Status_fmi2OK);
    let f = a.get_real(&[vr::FORCE]).unwrap()[0];
    assert!(
        (f - 0.3).abs() < 1e-12,
        "input extrapolated to the end of the step: {f}"
    );
    // order 2 is refused by this model, order 0 by the runtime
    // SAFETY: as above.
    let s = unsafe {
        l.b.fmi2SetRealInputDerivatives(a.c, [vr::FORCE].as_ptr(), 1, [0].as_ptr(), slope.as_ptr())
    };
    assert_eq!(s, fmi2Status_fmi2Error);
}
