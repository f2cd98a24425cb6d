"""The spherical fluid model (fluid.model = "spherical", docs/SPHERICAL.md) in fmpy: the packed
fluid FMU of the free field run alone by fmpy's simulate_fmu (a communication step larger than the
model's own, so the FMU sub-steps) against the Rayleigh-Plesset figures of docs/PHYSICS.md,
"Validation cases"; its modelDescription (the same variables as the boundary-element FMU's, the
step Jacobian behind step_jacobian among them), and that Jacobian against central differences of
a step."""
import os
import pathlib
import subprocess

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXE = os.environ.get("BCOSIM_EXE", str(ROOT / "target" / "release" / "bubble-cosim"))


def pack(scene, out, *sets):
    args = [EXE, "pack", f"scenes/{scene}.toml", "--set", "fluid.model=spherical", "--out", str(out)]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, cwd=ROOT, check=True, capture_output=True)


def test_free_field_spherical_fmu_in_fmpy_is_rayleigh_plesset(tmp_path):
    pack("free_field", tmp_path)
    fmu = str(tmp_path / "bubble_fluid.fmu")
    assert validate_fmu(fmu) == []
    res = simulate_fmu(fmu, stop_time=1.85, output_interval=0.005,
                       output=["r_eq", "z_north", "z_south", "volume", "collapsed"])
    t, r = res["time"], res["r_eq"]
    # poles at z_b +- R, the centre at rest without gravity
    assert np.allclose(res["z_north"] - res["z_south"], 2 * r, rtol=0, atol=1e-13)
    assert np.allclose(0.5 * (res["z_north"] + res["z_south"]), 1.5, rtol=0, atol=1e-13)
    assert np.allclose(res["volume"], 4 / 3 * np.pi * r**3, rtol=1e-13)
    # R_max = 1 at t = 0.8978 (sampled every 0.005: within R'' h^2 / 2 of the maximum)
    k = int(np.argmax(r))
    assert abs(r[k] - 1.0) < 5e-5, r[k]
    assert abs(t[k] - 0.8978) < 0.005, t[k]
    # still running before the minimum at 1.8591; the minimum R = 0.0883 by the collapse output
    assert not res["collapsed"].any()
    res = simulate_fmu(fmu, stop_time=2.0, output_interval=0.01,
                       output=["collapsed", "collapse_time", "r_eq"])
    assert res["collapsed"][-1]
    assert abs(res["collapse_time"][-1] - 1.8591) < 5e-5, res["collapse_time"][-1]
    assert abs(res["r_eq"][-1] - 0.0883) < 5e-5, res["r_eq"][-1]


def test_spherical_fmu_has_the_boundary_element_fmus_variables(tmp_path):
    pack("compliant_sphere", tmp_path / "sph")
    subprocess.run([EXE, "pack", "scenes/compliant_sphere.toml", "--out", str(tmp_path / "bem")],
                   cwd=ROOT, check=True, capture_output=True)
    sph = read_model_description(str(tmp_path / "sph" / "bubble_fluid.fmu"))
    bem = read_model_description(str(tmp_path / "bem" / "bubble_fluid.fmu"))
    # the same variables, the switch of the derivatives (step_jacobian) among them
    assert [(v.name, v.valueReference, v.causality) for v in sph.modelVariables] == \
        [(v.name, v.valueReference, v.causality) for v in bem.modelVariables]
    assert "step_jacobian" in [v.name for v in sph.modelVariables]
    assert bem.coSimulation.providesDirectionalDerivative
    assert sph.coSimulation.providesDirectionalDerivative
    assert validate_fmu(str(tmp_path / "sph" / "bubble_fluid.fmu")) == []


def test_spherical_step_jacobian_matches_finite_differences(tmp_path):
    """dp/dvn of the spherical model's step (crates/fluid/src/spherical/jacobian.rs) through fmpy
    after three steps, against central differences of the same step (eps 1e-4 along the seed: the
    step is affine in vn far below the tolerance; smaller ones meet the error controller's
    decisions). Measured 9.9e-7 of the largest entry by the Rust test of the same step."""
    from derivatives import array, check_step_derivative, initialised
    pack("compliant_sphere", tmp_path)
    path = tmp_path / "bubble_fluid.fmu"
    md = read_model_description(str(path))
    with initialised(path, md) as s:
        unknowns, knowns = array(md, "p"), array(md, "vn")
        n = len(knowns)
        dt_next = [v.valueReference for v in md.modelVariables if v.name == "dt_next"]
        base = [0.01 * i / n for i in range(n)]
        t = 0.0
        for _ in range(3):
            h = s.getReal(dt_next)[0]
            s.setReal(knowns, base)
            s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
        h = s.getReal(dt_next)[0]
        check_step_derivative(s, t, h, unknowns, knowns, base, 1e-4, 1e-5)
