"""fmpy as an independent host of the export layer, on the oscillator test FMU."""
import math

import numpy as np
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu


def closed_form(t, m=1.0, k=4 * math.pi**2, c=0.4, x0=1.0, v0=0.0):
    wn = math.sqrt(k / m)
    zeta = c / (2 * math.sqrt(k * m))
    wd = wn * math.sqrt(1 - zeta**2)
    s = zeta * wn
    a, b = x0, (v0 + s * x0) / wd
    return np.exp(-s * t) * (a * np.cos(wd * t) + b * np.sin(wd * t))


def test_validation_reports_no_problem(test_fmus):
    problems = validate_fmu(str(test_fmus / "oscillator.fmu"))
    assert problems == [], problems


def test_simulate_matches_closed_form(test_fmus):
    res = simulate_fmu(
        str(test_fmus / "oscillator.fmu"),
        stop_time=3.0,
        output_interval=0.01,
        output=["x", "v"],
    )
    err = np.max(np.abs(res["x"] - closed_form(res["time"])))
    assert err < 1e-6, err


def test_parameters_and_a_larger_step(test_fmus):
    # A communication step 50x the internal step: the FMU sub-steps and stays exact.
    res = simulate_fmu(
        str(test_fmus / "oscillator.fmu"),
        stop_time=2.0,
        output_interval=0.05,
        start_values={"c": 0.8, "x0": 0.5},
        output=["x"],
    )
    err = np.max(np.abs(res["x"] - closed_form(res["time"], c=0.8, x0=0.5)))
    assert err < 1e-6, err
