"""FMU states through fmpy, an independent host (states restore into a fresh instance): a state
serialised by one instance restores into a fresh instance (instantiate, fmi2DeSerializeFMUstate,
fmi2SetFMUstate, fmi2DoStep, as fmusim --initial-fmu-state-file does) and the continued run equals
the uninterrupted one bit for bit; a corrupted state is refused with an error."""
import os
import pathlib
import shutil

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]
PACKED = pathlib.Path(os.environ.get("BCOSIM_PACKED_FMUS", ROOT / "out" / "fmus"))

# (scene folder, FMU): every FMU kind, the fluid alone and coupled.
CASES = [
    ("rigid_wall", "bubble_fluid"),
    ("compliant_sphere", "bubble_fluid"),
    ("compliant_sphere_spherical", "bubble_fluid"),
    ("compliant_sphere", "bubble_structure"),
    ("membrane_dz", "bubble_structure"),
    ("membrane_dz", "bubble_membrane"),
]
H = 1e-3


class Fmu:
    def __init__(self, path):
        self.md = read_model_description(str(path))
        self.dir = extract(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}

    def instance(self, name):
        s = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                      modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        s.instantiate()
        return s

    def array(self, base):
        return [v.valueReference for v in self.md.modelVariables if v.name.startswith(base + "[")]

    def outputs(self):
        return [v.valueReference for v in self.md.modelVariables
                if v.causality == "output" and v.type == "Real"]


def inputs(fmu, k):
    """The inputs of step k: a pressure above ambient for a structure, a small vn for the fluid."""
    if fmu.md.coSimulation.modelIdentifier == "bubble_fluid":
        vr = fmu.array("vn")
        return vr, [1e-3 * (k + 1) * (1 + i / 10) for i in range(len(vr))]
    vr = fmu.array("p")
    return vr, [1.0 + 0.05 * (k + 1) * (1 - i / len(vr)) for i in range(len(vr))]


def packed(scene, ident):
    """The packed FMU `ident` of `scene` (the test fails if scripts/test.sh has not packed it)."""
    path = PACKED / scene / f"{ident}.fmu"
    if not path.exists():
        pytest.fail(f"{path} missing: scripts/test.sh packs every scene into {PACKED}")
    return path


def saved_after(fmu, name, steps):
    """A new instance `name` of `fmu`, initialised and run `steps` steps, and its state
    serialised there."""
    s = fmu.instance(name)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    run(fmu, s, 0, steps)
    state = s.getFMUstate()
    data = s.serializeFMUstate(state)
    s.freeFMUstate(state)
    return s, data


def run(fmu, s, first, last):
    out = []
    for k in range(first, last):
        vr, v = inputs(fmu, k)
        if vr:
            s.setReal(vr, v)
        s.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        out.append(s.getReal(fmu.outputs()))
    return out


@pytest.mark.parametrize("scene,ident", CASES, ids=lambda x: x)
def test_a_state_continues_bit_for_bit_in_a_fresh_instance(scene, ident):
    fmu = Fmu(packed(scene, ident))
    try:
        a, data = saved_after(fmu, "uninterrupted", 3)
        reference = run(fmu, a, 3, 6)

        b = fmu.instance("restored")
        state = b.deSerializeFMUstate(data)
        b.setFMUstate(state)
        b.freeFMUstate(state)
        continued = run(fmu, b, 3, 6)
        assert continued == reference  # exact: the same floating-point operations

        # One corrupted byte (here: in the middle of the model's data) is refused.
        bad = bytearray(data)
        bad[len(bad) // 2] ^= 0x01
        with pytest.raises(FMICallException):
            b.deSerializeFMUstate(bytes(bad))
        for s in (a, b):
            s.terminate()
            s.freeInstance()
    finally:
        shutil.rmtree(fmu.dir, ignore_errors=True)


# fmpy's logger proxy keeps a C-level pointer to the last Python logger it was given: callbacks
# freed at the end of a test left it dangling, and the next FMU that logged through the proxy (in a
# later test file) crashed the process. The callbacks made here live as long as the process.
_CALLBACKS_KEPT = []


def logging_callbacks(messages):
    """FMI 2.0 callbacks whose logger keeps the messages (fmpy's proxy formats them); kept alive
    for the whole session (see _CALLBACKS_KEPT)."""
    from ctypes import byref
    from fmpy.fmi2 import (calloc, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                           fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, free)
    from fmpy.logging import addLoggerProxy

    def logger(component, instance, status, category, message):
        messages.append(message.decode("utf-8", "replace"))

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(byref(cb))
    _CALLBACKS_KEPT.append(cb)
    return cb


# (saved by, restored into, FMU): scenes whose FMUs have the same variables
OTHER_SCENE = [
    ("rigid_wall", "free_field", "bubble_fluid"),
    ("compliant_sphere", "sphere_gravity", "bubble_fluid"),
    ("compliant_sphere", "sphere_gravity", "bubble_structure"),
]


@pytest.mark.parametrize("saved,into,ident", OTHER_SCENE, ids=lambda x: x)
def test_a_state_of_another_scene_is_refused_naming_both(saved, into, ident):
    a, b = Fmu(packed(saved, ident)), Fmu(packed(into, ident))
    assert a.md.guid != b.md.guid
    messages = []
    cb = logging_callbacks(messages)
    try:
        s, data = saved_after(a, "saved", 2)

        t = FMU2Slave(guid=b.md.guid, unzipDirectory=b.dir, modelIdentifier=ident, instanceName="other")
        t.instantiate(callbacks=cb)
        with pytest.raises(FMICallException) as e:
            t.deSerializeFMUstate(data)
        assert e.value.status == 3  # fmi2Error
        said = "\n".join(messages)
        assert f"saved by the FMU with GUID {a.md.guid} (modelName '{ident} ({saved})')" in said, said
        assert f"this instance is the FMU with GUID {b.md.guid} (modelName '{ident} ({into})')" in said, said
        s.terminate()
        s.freeInstance()
        t.freeInstance()  # never initialised: no fmi2Terminate
    finally:
        for f in (a, b):
            shutil.rmtree(f.dir, ignore_errors=True)
