"""What the directional-derivative tests share (test_directional_derivative.py for the bubble
FMUs, test_tube_derivatives.py for the elastic tube): an instance through fmpy, the value
references of an array, and fmi2GetDirectionalDerivative of the step just taken against central
differences of the same step restored through fmi2SetFMUstate."""
import contextlib

import pytest
from fmpy import extract
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave


def array(md, base):
    """The value references of `base[0]`, `base[1]`, ... in modelDescription order."""
    return [v.valueReference for v in md.modelVariables if v.name.startswith(base + "[")]


@contextlib.contextmanager
def initialised(path, md, step_jacobian=True):
    """An instance of the FMU at `path`, out of Initialization Mode at t = 0; freed after. An FMU
    with the Boolean parameter `step_jacobian` gets it set to `step_jacobian` before
    Initialization Mode (true: fmi2GetDirectionalDerivative answers the derivative of the step
    just taken, which these tests check; false, its start value: the derivative at one
    communication point, zero)."""
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="dd")
    s.instantiate()
    try:
        sj = [v for v in md.modelVariables if v.name == "step_jacobian"]
        if sj:
            assert sj[0].type == "Boolean" and sj[0].causality == "parameter"
            s.setBoolean([sj[0].valueReference], [step_jacobian])
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        yield s
    finally:
        s.terminate()
        s.freeInstance()


def check_step_derivative(s, t, h, unknowns, knowns, base, eps, tol, at_step=None):
    """From the instance's present state: a step of h from t with the inputs `base`, its
    directional derivative along a fixed seed, and central differences of the same step (inputs
    base +- eps seed) from the saved state; asserts the two agree within `tol` of the largest
    entry and that an input is refused as an unknown. `at_step(dz, seed)` runs right after the
    derivative, while the instance is still at that step."""
    n = len(knowns)
    start = s.getFMUstate()
    s.setReal(knowns, base)
    s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
    seed = [((i * 7) % 5 - 2) * 0.1 for i in range(n)]
    dz = s.getDirectionalDerivative(unknowns, knowns, seed)
    if at_step is not None:
        at_step(dz, seed)
    ends = []
    for sign in (1.0, -1.0):
        s.setFMUstate(start)
        s.setReal(knowns, [b + sign * eps * d for b, d in zip(base, seed)])
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        ends.append(s.getReal(unknowns))
    fd = [(a - b) / (2 * eps) for a, b in zip(*ends)]
    largest = max(abs(x) for x in dz)
    assert largest > 0
    worst = max(abs(a - b) for a, b in zip(fd, dz))
    assert worst <= tol * largest, (worst, largest)
    with pytest.raises(FMICallException):
        s.getDirectionalDerivative(knowns[:1], knowns[:1], [1.0])
    s.freeFMUstate(start)
