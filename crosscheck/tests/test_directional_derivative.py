"""fmi2GetDirectionalDerivative through fmpy, an independent host (the Jacobians of the implicit
coupling): every FMU with an interface declares providesDirectionalDerivative and its output
dependencies, fmpy validates it, and the derivative of the step just taken agrees with central
differences of the same step (restored through fmi2SetFMUstate): the fluid's dp/dvn (the linearised
step, within 1e-5 of the largest entry), the structure's and the membrane's dvn/dp (linear step:
within 1e-7)."""
import os
import pathlib

import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from derivatives import array, check_step_derivative, initialised

ROOT = pathlib.Path(__file__).resolve().parents[2]
PACKED = pathlib.Path(os.environ.get("BCOSIM_PACKED_FMUS", ROOT / "out" / "fmus"))

# (scene folder, FMU, output array, input array, relative tolerance)
CASES = [
    ("compliant_sphere", "bubble_fluid", "p", "vn", 1e-5),
    ("compliant_sphere", "bubble_structure", "vn", "p", 1e-7),
    ("membrane_dz", "bubble_structure", "vn", "p", 1e-7),
    ("membrane_dz", "bubble_membrane", "vn", "p", 1e-7),
]


def path_of(scene, ident):
    path = PACKED / scene / f"{ident}.fmu"
    if not path.exists():
        pytest.fail(f"{path} missing: scripts/test.sh packs every scene into {PACKED}")
    return path


@pytest.mark.parametrize("scene,ident,out,inp,tol", CASES, ids=lambda x: str(x))
def test_fmpy_validates_the_declared_derivatives(scene, ident, out, inp, tol):
    path = path_of(scene, ident)
    assert validate_fmu(str(path)) == []
    md = read_model_description(str(path))
    assert md.coSimulation.providesDirectionalDerivative
    knowns = {v.valueReference for v in md.modelVariables if v.name.startswith(inp + "[")}
    outputs = [u for u in md.outputs if u.variable.name.startswith(out + "[")]
    assert outputs and all({d.valueReference for d in u.dependencies} == knowns for u in outputs)


def test_rigid_wall_fluid_provides_none():
    path = path_of("rigid_wall", "bubble_fluid")
    md = read_model_description(str(path))
    assert not md.coSimulation.providesDirectionalDerivative


@pytest.mark.parametrize("scene,ident,out,inp,tol", CASES, ids=lambda x: str(x))
def test_the_derivative_of_a_step_matches_finite_differences(scene, ident, out, inp, tol):
    path = path_of(scene, ident)
    md = read_model_description(str(path))
    with initialised(path, md) as s:
        unknowns, knowns = array(md, out), array(md, inp)
        n = len(knowns)
        fluid = ident == "bubble_fluid"
        dt_next = [v.valueReference for v in md.modelVariables if v.name == "dt_next"]
        if fluid:
            base = [0.01 * i / n for i in range(n)]
        else:
            p0 = s.getReal(knowns[:1])[0]
            base = [p0 * (1 + 0.3 * i / n) for i in range(n)]
        # nothing to linearise before a step
        with pytest.raises(FMICallException):
            s.getDirectionalDerivative(unknowns, knowns[:1], [1.0])
        t = 0.0
        for _ in range(3):
            h = s.getReal(dt_next)[0] if fluid else 1e-3
            s.setReal(knowns, base)
            s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
        h = s.getReal(dt_next)[0] if fluid else 1e-3

        def column_by_column(dz, seed):
            # column by column, the same as the whole seed at once
            cols = [s.getDirectionalDerivative(unknowns, [k], [1.0]) for k in knowns]
            by_cols = [sum(cols[j][i] * seed[j] for j in range(n)) for i in range(len(unknowns))]
            largest = max(abs(x) for x in dz)
            assert max(abs(a - b) for a, b in zip(by_cols, dz)) <= 1e-12 * largest

        eps = 1e-6 if fluid else 1e-3 * base[0]
        check_step_derivative(s, t, h, unknowns, knowns, base, eps, tol, column_by_column)
