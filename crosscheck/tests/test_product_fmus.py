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


def test_fluid_fmu_alone_in_fmpy_matches_the_library_run(tmp_path):
    """rigid_wall, coarse: fmpy's fixed communication step (larger than dt_next, so the FMU
    sub-steps) against the master's in-process run that follows dt_next exactly."""
    sets = ["--set", "bubble.panels=16", "--set", "time.t_end=0.6"]
    exe = os.environ.get("BCOSIM_EXE", str(ROOT / "target" / "release" / "bubble-cosim"))
    subprocess.run([exe, "pack", "scenes/rigid_wall.toml", *sets, "--out", str(tmp_path / "fmu")],
                   cwd=ROOT, check=True, capture_output=True)
    subprocess.run([exe, "run", "scenes/rigid_wall.toml", *sets, "--in-process", "--no-plots",
                    "--out", str(tmp_path / "lib")], cwd=ROOT, check=True, capture_output=True)
    ref = read_history(tmp_path / "lib" / "history.csv")
    res = simulate_fmu(str(tmp_path / "fmu" / "bubble_fluid.fmu"), stop_time=0.6,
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
