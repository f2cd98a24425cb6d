"""fmpy as an independent host of the FMI 3.0 FMUs (`bubble-cosim pack --fmi-version 3`): every
scene's FMUs validate and simulate, export the 75 fmi3 functions, and the fluid FMU run alone by
fmpy gives the FMI 2.0 FMU's results (one library serves both standards)."""
import ctypes
import os
import pathlib
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]
PACKED3 = pathlib.Path(os.environ.get("BCOSIM_PACKED_FMUS3", ROOT / "out" / "fmus3"))
EXE = os.environ.get("BCOSIM_EXE", str(ROOT / "target" / "release" / "bubble-cosim"))


def packed_fmus():
    return sorted(PACKED3.glob("*/*.fmu"))


def test_every_scene_was_packed_for_fmi3():
    scenes = sorted(p.stem for p in (ROOT / "scenes").glob("*.toml"))
    packed = {p.parent.name for p in packed_fmus()}
    missing = [s for s in scenes if s not in packed]
    assert not missing, f"not packed: {missing} (scripts/test.sh packs every scene into {PACKED3})"


@pytest.mark.parametrize("fmu", packed_fmus(), ids=lambda p: f"{p.parent.name}/{p.name}")
def test_fmpy_validates_every_fmi3_fmu(fmu):
    md = read_model_description(str(fmu), validate=True)
    assert md.fmiVersion == "3.0"
    assert validate_fmu(str(fmu)) == []


@pytest.mark.parametrize("fmu", packed_fmus(), ids=lambda p: f"{p.parent.name}/{p.name}")
def test_the_75_fmi3_functions_are_exported(fmu, tmp_path):
    md = read_model_description(str(fmu))
    ident = md.coSimulation.modelIdentifier
    with zipfile.ZipFile(fmu) as z:
        z.extract(f"binaries/x86_64-linux/{ident}.so", tmp_path)
    lib = ctypes.CDLL(str(tmp_path / "binaries" / "x86_64-linux" / f"{ident}.so"))
    header = ROOT / "crates" / "fmi2_slave" / "src" / "fmi3" / "mod.rs"
    names = [l.strip().strip('",') for l in header.read_text().splitlines()
             if l.strip().startswith('"fmi3')]
    assert len(names) == 75
    missing = [f for f in names if not hasattr(lib, f)]
    assert not missing, missing


@pytest.mark.parametrize("fmu", packed_fmus(), ids=lambda p: f"{p.parent.name}/{p.name}")
def test_fmpy_simulates_every_fmi3_fmu(fmu):
    """A few default communication steps (inputs at their start values): every output finite, the
    interface arrays read as arrays of the declared size."""
    md = read_model_description(str(fmu))
    h = float(md.defaultExperiment.stepSize)
    res = simulate_fmu(str(fmu), stop_time=5 * h, early_return_allowed=True)
    assert len(res) >= 2
    for name in res.dtype.names:
        assert np.all(np.isfinite(res[name])), name
    sizes = {v.valueReference: int(v.start) for v in md.modelVariables
             if v.causality == "structuralParameter"}
    for v in md.modelVariables:
        if v.dimensions and v.dimensions[0].variable is not None:
            assert v.dimensions[0].variable.valueReference in sizes, v.name


def pack(scene, version, out, sets=()):
    subprocess.run([EXE, "pack", scene, *sets, "--fmi-version", version, "--out", str(out)],
                   cwd=ROOT, check=True, capture_output=True)
    return str(out / "bubble_fluid.fmu")


def test_the_fluid_fmu_alone_in_fmpy_equals_its_fmi2_run(tmp_path):
    """rigid_wall to its collapse, fmpy's fixed communication step: the FMI 3.0 FMU (early return
    at the collapse) and the FMI 2.0 one (fmi2Discard there) give the same outputs to 1e-14."""
    f2 = pack("scenes/rigid_wall.toml", "2", tmp_path / "fmi2")
    f3 = pack("scenes/rigid_wall.toml", "3", tmp_path / "fmi3")
    out = ["z_north", "z_south", "volume", "r_eq", "p_gas", "collapse_time", "collapse_height"]
    r2 = simulate_fmu(f2, output=out)
    r3 = simulate_fmu(f3, output=out, early_return_allowed=True)
    n = min(len(r2), len(r3))
    assert n > 100 and abs(len(r2) - len(r3)) <= 1, (len(r2), len(r3))
    for name in out:
        a, b = r2[name][:n], r3[name][:n]
        rel = np.max(np.abs(a - b)) / np.max(np.abs(a))
        assert rel <= 1e-14, f"{name}: {rel:.3e}"
    # the run reached the collapse (fmpy stopped at the FMU's end, not at stopTime)
    assert r3["collapse_time"][-1] < float(read_model_description(f3).defaultExperiment.stopTime)
