"""fmpy as an independent host of the product FMUs: validation of every FMU that `bubble-cosim pack`
writes for the scenes, the 34 fmi2 symbols, and the fluid FMU run alone by fmpy's simulate_fmu
against the master's in-process run of the same scene."""
import ctypes
import csv
import os
import pathlib
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
PACKED = pathlib.Path(os.environ.get("BCOSIM_PACKED_FMUS", ROOT / "out" / "fmus"))

COMMON_AND_CS = """fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset
fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean
fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative
fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep fmi2GetStatus
fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus""".split()


def packed_fmus():
    return sorted(PACKED.glob("*/*.fmu"))


def test_every_scene_was_packed():
    scenes = sorted(p.stem for p in (ROOT / "scenes").glob("*.toml"))
    packed = {p.parent.name for p in packed_fmus()}
    missing = [s for s in scenes if s not in packed]
    assert not missing, f"not packed: {missing} (scripts/test.sh packs every scene into {PACKED})"


@pytest.mark.parametrize("fmu", packed_fmus(), ids=lambda p: f"{p.parent.name}/{p.name}")
def test_fmpy_validation_reports_no_problem(fmu):
    problems = validate_fmu(str(fmu))
    assert problems == [], problems


@pytest.mark.parametrize("fmu", packed_fmus(), ids=lambda p: f"{p.parent.name}/{p.name}")
def test_all_34_symbols_exported(fmu, tmp_path):
    md = read_model_description(str(fmu))
    ident = md.coSimulation.modelIdentifier
    with zipfile.ZipFile(fmu) as z:
        z.extract(f"binaries/linux64/{ident}.so", tmp_path)
    lib = ctypes.CDLL(str(tmp_path / "binaries" / "linux64" / f"{ident}.so"))
    missing = [f for f in COMMON_AND_CS if not hasattr(lib, f)]
    assert len(COMMON_AND_CS) == 34
    assert not missing, missing


def read_history(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def pack_and_run_rigid_wall(sets, tmp_path):
    """rigid_wall with `sets` packed into tmp_path/fmu and run in-process into tmp_path/lib: the
    packed fluid FMU and the in-process history."""
    exe = os.environ.get("BCOSIM_EXE", str(ROOT / "target" / "release" / "bubble-cosim"))
    subprocess.run([exe, "pack", "scenes/rigid_wall.toml", *sets, "--out", str(tmp_path / "fmu")],
                   cwd=ROOT, check=True, capture_output=True)
    subprocess.run([exe, "run", "scenes/rigid_wall.toml", *sets, "--in-process", "--no-plots",
                    "--out", str(tmp_path / "lib")], cwd=ROOT, check=True, capture_output=True)
    return str(tmp_path / "fmu" / "bubble_fluid.fmu"), read_history(tmp_path / "lib" / "history.csv")


def test_fluid_fmu_alone_in_fmpy_matches_the_library_run(tmp_path):
    """rigid_wall, coarse: fmpy's fixed communication step (larger than dt_next, so the FMU
    sub-steps) against the master's in-process run that follows dt_next exactly."""
    sets = ["--set", "bubble.panels=16", "--set", "time.t_end=0.6"]
    fmu, ref = pack_and_run_rigid_wall(sets, tmp_path)
    res = simulate_fmu(fmu, stop_time=0.6,
                       output_interval=0.02, output=["z_north", "z_south", "volume"])
    assert len(res) >= 30
    # Same model, different step sequence: agreement to the step error of the Heun scheme plus the
    # linear interpolation of the reference history (measured 2e-5 on the poles, 1.6e-4 on V).
    tol = {"z_north": 1e-4, "z_south": 1e-4, "volume": 5e-4}
    for name in ["z_north", "z_south", "volume"]:
        lib = np.interp(res["time"], ref["t"], ref[name])
        err = np.max(np.abs(res[name] - lib))
        assert err < tol[name], f"{name}: max difference {err:.3e}"
        # and not trivially equal to a constant
        assert np.ptp(res[name]) > 0.05


def test_membrane_fmu_in_fmpy_with_a_pressure_step_from_csv(tmp_path):
    """The membrane FMU alone, driven by fmpy with p[i] from a CSV: a uniform pressure step dp on
    the spring-backed membrane without tension makes every interior node an oscillator,
    w(t) = -(dp/K)(1 - cos(sqrt(K/m) t)), an independent closed form."""
    fmu = PACKED / "membrane_dz" / "bubble_membrane.fmu"
    md = read_model_description(str(fmu))
    n = sum(1 for v in md.modelVariables if v.name.startswith("p["))
    dp, p_inf, m, k = 0.1, 1.0, 2.0, 2.0
    rows = [(0.0, p_inf + dp), (10.0, p_inf + dp)]
    names = ["time"] + [f"p[{i}]" for i in range(1, n + 1)]
    with open(tmp_path / "in.csv", "w") as f:
        f.write(",".join(names) + "\n")
        for t, p in rows:
            f.write(",".join([f"{t}"] + [f"{p}"] * n) + "\n")
    signals = np.genfromtxt(tmp_path / "in.csv", delimiter=",", names=True, deletechars="")
    errors = []
    for h in (0.01, 0.005):
        res = simulate_fmu(str(fmu), stop_time=6.0, output_interval=h, input=signals,
                           output=["un_north", "vn_north"])
        w_exact = -(dp / k) * (1 - np.cos(np.sqrt(k / m) * res["time"]))
        assert np.max(np.abs(res["un_north"])) > 0.09, "the membrane responds (peak 2 dp/K = 0.1)"
        errors.append(np.max(np.abs(res["un_north"] - w_exact)))
    # A host sets the input at the start of each step and the FMU applies it as the end-of-step
    # load: a lag of one step, so the error is first order in h, bounded by (dp/K) omega h.
    omega = np.sqrt(k / m)
    assert errors[0] < (dp / k) * omega * 0.01, errors
    assert errors[1] < (dp / k) * omega * 0.005, errors
    assert 1.6 < errors[0] / errors[1] < 2.4, f"first order in h: {errors}"


def test_fluid_fmu_in_fmpy_with_the_same_steps_equals_the_library_run(tmp_path):
    """With the report's step rule and dt_max below the rule's step, every step is dt_max: fmpy's
    fixed communication step then takes exactly the library's steps, and the histories agree to
    round-off."""
    sets = ["--set", "bubble.panels=16", "--set", "time.t_end=0.3", "--set", "numerics.step_rule=report",
            "--set", "numerics.dphi_max=1.0", "--set", "numerics.dt_max=0.002"]
    fmu, ref = pack_and_run_rigid_wall(sets, tmp_path)
    assert np.allclose(ref["dt"][1:], 0.002, rtol=1e-9, atol=0), "the library run took constant steps"
    res = simulate_fmu(fmu, stop_time=0.3,
                       output_interval=0.002, output=["z_north", "z_south", "volume"])
    assert len(res) == len(ref["t"])
    for name in ["z_north", "z_south", "volume"]:
        rel = np.max(np.abs(res[name] - ref[name]) / np.abs(ref[name]))
        assert rel < 1e-12, f"{name}: relative difference {rel:.3e}"


def test_structure_fmu_in_fmpy_breathes_like_a_thin_shell(tmp_path):
    """The finite-element sphere FMU (compliant_sphere data, no fluid) driven by fmpy with a uniform
    pressure step from a CSV: the breathing response peaks at twice the static deflection,
    2 dp R^2 (1 - nu) / (2 E t), half a breathing period after the step,
    f0 = sqrt(2E / (rho (1 - nu))) / (2 pi R). The FE values differ from these thin-shell formulas
    by about 1-2 % (validation/structure.md: thin vs Lame 1.6 %, breathing +1 %)."""
    fmu = PACKED / "compliant_sphere" / "bubble_structure.fmu"
    md = read_model_description(str(fmu))
    n = sum(1 for v in md.modelVariables if v.name.startswith("p["))
    rho = next(float(v.start) for v in md.modelVariables if v.name == "steel.density")
    dp, R, t_s, E, nu = 0.1, 4.0, 0.075, 10000.0, 0.3
    names = ["time"] + [f"p[{i}]" for i in range(1, n + 1)]
    with open(tmp_path / "in.csv", "w") as f:
        f.write(",".join(names) + "\n")
        for t in (0.0, 10.0):
            f.write(",".join([f"{t}"] + [f"{1.0 + dp}"] * n) + "\n")
    signals = np.genfromtxt(tmp_path / "in.csv", delimiter=",", names=True, deletechars="")
    res = simulate_fmu(str(fmu), stop_time=1.0, output_interval=0.001, input=signals,
                       output=["un_north", "un_south"])
    du = res["un_north"] - res["un_north"][0]
    dus = res["un_south"] - res["un_south"][0]
    w_static = dp * R**2 * (1 - nu) / (2 * E * t_s)
    half_period = 0.5 * 2 * np.pi * R / np.sqrt(2 * E / (rho * (1 - nu)))
    k = np.argmin(du)
    assert abs(-du[k] / (2 * w_static) - 1) < 0.03, (du[k], 2 * w_static)
    assert abs(res["time"][k] / half_period - 1) < 0.02, (res["time"][k], half_period)
    assert np.max(np.abs(du - dus)) < 1e-3 * w_static, "uniform load: north and south breathe alike"
