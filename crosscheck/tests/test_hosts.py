"""What any host relies on, checked from fmpy: parameters set inside Initialization Mode take
effect, and the SSP file of a coupled scene runs in fmpy's SSP runner and converges toward the
Rust master's Jacobi run as the step shrinks."""
import math
import os
import pathlib
import shutil
import sys

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "crosscheck"))


def test_parameters_set_inside_initialization_mode(test_fmus):
    fmu = str(test_fmus / "oscillator.fmu")
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    d = extract(fmu)
    try:
        s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="init")
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.setReal([vr["m"], vr["x0"]], [4.0, 0.25])  # inside Initialization Mode
        s.exitInitializationMode()
        omega, x = s.getReal([vr["omega_n"], vr["x"]])
        assert abs(omega - math.sqrt(4 * math.pi**2 / 4.0)) < 1e-12
        assert x == 0.25
        s.doStep(0.0, 0.1)
        s.terminate()
        s.freeInstance()
    finally:
        shutil.rmtree(d, ignore_errors=True)


def test_ssp_runs_in_fmpy_and_converges_toward_the_rust_jacobi_run(tmp_path):
    import ssp_check

    d1, scale = ssp_check.compare(0.004, 0.3, tmp_path)
    d2, _ = ssp_check.compare(0.002, 0.3, tmp_path)
    assert scale > 1e-3, "the membrane moves"
    assert d2 < d1, (d1, d2)
    assert 1.6 < d1 / d2 < 2.4, f"first order in the step: {d1:.3e} -> {d2:.3e}"
