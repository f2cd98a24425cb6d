"""The elastic tube FMUs (testing/benchmarks, packed by `cargo run -p fmi_host --bin
pack_benchmarks -- out/bench`) through fmpy: they validate with providesDirectionalDerivative,
declare their outputs' dependencies, and fmi2GetDirectionalDerivative after a window agrees with
central differences of the same window restored through fmi2SetFMUstate (the fluid's exact
linearisation, the tube law's slope: within 1e-6 of the largest entry)."""
import os
import pathlib

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from derivatives import array, check_step_derivative, initialised

ROOT = pathlib.Path(__file__).resolve().parents[2]
BENCH = pathlib.Path(os.environ.get("BCOSIM_BENCH_FMUS", ROOT / "out" / "bench"))

# (FMU, output array, input array, input values at node i of 101)
CASES = [
    ("tube_fluid", "y", "x", lambda i: 1.0 + 0.02 * ((i * 37) % 11) / 11),
    ("tube_solid", "x", "y", lambda i: 500.0 + 10.0 * i),
]


def path_of(ident):
    path = BENCH / f"{ident}.fmu"
    if not path.exists():
        pytest.fail(f"{path} missing: scripts/test.sh packs the benchmark FMUs into {BENCH}")
    return path


@pytest.mark.parametrize("ident,out,inp,values", CASES, ids=lambda x: str(x))
def test_the_tube_derivative_of_a_window_matches_finite_differences(ident, out, inp, values):
    path = path_of(ident)
    assert validate_fmu(str(path)) == []
    md = read_model_description(str(path))
    assert md.coSimulation.providesDirectionalDerivative
    knowns = array(md, inp)
    outputs = [u for u in md.outputs if u.variable.name.startswith(out + "[")]
    for u in outputs:
        deps = {d.valueReference for d in u.dependencies}
        # the fluid's outputs depend on every cross section, the tube law is local
        assert deps == set(knowns) if ident == "tube_fluid" else len(deps) == 1
    with initialised(path, md) as s:
        unknowns, n = array(md, out), len(knowns)
        base = [values(i) for i in range(n)]
        h, t = 0.01, 0.0
        for _ in range(2):
            s.setReal(knowns, base)
            s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
        eps = 1e-6 * max(abs(b) for b in base)
        check_step_derivative(s, t, h, unknowns, knowns, base, eps, 1e-6)
