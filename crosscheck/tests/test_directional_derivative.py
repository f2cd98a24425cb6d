"""fmi2GetDirectionalDerivative through fmpy, an independent host (the Jacobians of the implicit
coupling): every FMU with an interface declares providesDirectionalDerivative and no output
dependent on an input, fmpy validates it; with the parameter step_jacobian false (its start value)
the derivative is the communication point's, zero, and with it true the derivative of the step just
taken agrees with central differences of the same step (restored through fmi2SetFMUstate): the
fluid's dp/dvn (the linearised step, within 1e-5 of the largest entry), the structure's and the
membrane's dvn/dp (linear step: within 1e-7)."""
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
    """providesDirectionalDerivative, no output dependent on an input (no feedthrough at a
    communication point), and the step Jacobian behind the fixed Boolean parameter step_jacobian
    (start false)."""
    path = path_of(scene, ident)
    assert validate_fmu(str(path)) == []
    md = read_model_description(str(path))
    assert md.coSimulation.providesDirectionalDerivative
    outputs = [u for u in md.outputs if u.variable.name.startswith(out + "[")]
    assert outputs and all(u.dependencies == [] for u in md.outputs)
    sj = [v for v in md.modelVariables if v.name == "step_jacobian"]
    assert len(sj) == 1
    assert (sj[0].type, sj[0].causality, sj[0].variability) == ("Boolean", "parameter", "fixed")
    assert sj[0].start in ("false", False)


@pytest.mark.parametrize("scene,ident,out,inp,tol", CASES, ids=lambda x: str(x))
def test_without_step_jacobian_the_derivative_is_the_communication_points(scene, ident, out,
                                                                          inp, tol):
    """A standard host (step_jacobian at its start value false): inputs set without a step change
    no output, and fmi2GetDirectionalDerivative answers that derivative, zero; after a step too."""
    path = path_of(scene, ident)
    md = read_model_description(str(path))
    with initialised(path, md, step_jacobian=False) as s:
        unknowns, knowns = array(md, out), array(md, inp)
        n = len(knowns)
        fluid = ident == "bubble_fluid"
        p0 = None if fluid else s.getReal(knowns[:1])[0]
        base = [0.01 * i / n for i in range(n)] if fluid else [p0 * (1 + 0.3 * i / n) for i in range(n)]
        seed = [1.0] * n
        assert s.getDirectionalDerivative(unknowns, knowns, seed) == [0.0] * len(unknowns)
        before = s.getReal(unknowns)
        s.setReal(knowns, base)
        assert s.getReal(unknowns) == before
        dt_next = [v.valueReference for v in md.modelVariables if v.name == "dt_next"]
        h = s.getReal(dt_next)[0] if fluid else 1e-3
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=h)
        assert s.getDirectionalDerivative(unknowns, knowns, seed) == [0.0] * len(unknowns)
        after = s.getReal(unknowns)
        s.setReal(knowns, [2 * b for b in base])
        assert s.getReal(unknowns) == after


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
