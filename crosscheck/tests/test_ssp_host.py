"""The packed SSP of a coupled scene, run by a host that knows nothing of the project, written here
from the SSP 1.0 and FMI 2.0 standards: the SSD read (and checked against the SSP 1.0 schema) with
pyssp-standard, every component's parameter bindings applied before fmi2EnterInitializationMode
(SSP 1.0, ParameterBinding: the names are the FMU's variable names, inline values in an
ssv:ParameterSet), the DefaultExperiment's start and stop time given to fmi2SetupExperiment, and
the FMUs stepped by fmpy's low-level FMU2Slave as a fixed-step Jacobi co-simulation: at every
communication point t_n every connection copies its start connector's output to its end connector's
input, then every component steps from t_n by h.

It equals the Rust master's Jacobi run (`coupling.scheme = "parallel_explicit"`) through the same
FMUs: the master sets the structure's mass per area m_if[i] on the fluid in Initialization Mode,
and the SSD binds those values, so both start from the same locally reacting pressure. The fluid's
own step is the communication step (step rule "report" with a large dphi_max, dt_max = h), so both
hosts make the same fmi2DoStep calls.

    BCOSIM_EXE=target/release/bubble-cosim pytest crosscheck/tests/test_ssp_host.py
"""
import csv
import os
import pathlib
import shutil
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from pyssp_standard.ssd import SSD, Component

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXE = os.environ.get("BCOSIM_EXE", str(ROOT / "target" / "release" / "bubble-cosim"))
H = 0.002


class Host:
    """A fixed-step Jacobi SSP host: components, their parameter bindings, connections."""

    def __init__(self, ssp, work):
        self.dir = work / "ssp"
        with zipfile.ZipFile(ssp) as z:
            z.extractall(self.dir)
        ssd = SSD(self.dir / "SystemStructure.ssd")
        ssd.__check_compliance__()  # the SSP 1.0 schema (xmlschema)
        self.start, self.stop = ssd.default_experiment.start_time, ssd.default_experiment.stop_time
        self.components = {}
        self.bound = {}
        for c in ssd.system.elements:
            assert isinstance(c, Component) and c.component_type == "application/x-fmu-sharedlibrary"
            md = read_model_description(str(self.dir / c.source))
            vr = {v.name: v.valueReference for v in md.modelVariables if v.type == "Real"}
            s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(self.dir / c.source)),
                          modelIdentifier=md.coSimulation.modelIdentifier, instanceName=c.name)
            self.components[c.name] = (s, vr)
            values = {}
            for b in c.parameter_bindings or []:
                assert b.type == "application/x-ssp-parameter-set" and b.source is None, "inline only"
                assert b.ssv is not None and b.ssv.name, "a named ssv:ParameterSet"
                prefix = b.prefix or ""
                for p in b.ssv.parameters:
                    assert p["type_name"] == "Real", p
                    name = p["name"][len(prefix):] if p["name"].startswith(prefix) else p["name"]
                    values[name] = float(p["type_value"].parameter["value"])
            self.bound[c.name] = values
        self.connections = [(k.start_element, k.start_connector, k.end_element, k.end_connector)
                            for k in ssd.system.connections]

    def initialise(self):
        for name, (s, vr) in self.components.items():
            s.instantiate()
            values = self.bound[name]
            if values:  # before fmi2EnterInitializationMode (SSP 1.0)
                s.setReal([vr[n] for n in values], list(values.values()))
            s.setupExperiment(startTime=self.start, stopTime=self.stop)
            s.enterInitializationMode()
            s.exitInitializationMode()

    def exchange(self):
        """Every connection at once, from the outputs as they are (Jacobi)."""
        got = [self.components[a][0].getReal([self.components[a][1][x]])[0]
               for a, x, _, _ in self.connections]
        for (_, _, b, y), v in zip(self.connections, got):
            s, vr = self.components[b]
            s.setReal([vr[y]], [v])

    def get(self, component, names):
        s, vr = self.components[component]
        return s.getReal([vr[n] for n in names])

    def close(self):
        for s, _ in self.components.values():
            s.terminate()
            s.freeInstance()
            shutil.rmtree(s.unzipDirectory, ignore_errors=True)


def rust_jacobi(scene, sets, work):
    """Pack the scene and run it with the Rust master through the packed FMUs (history.csv)."""
    fmus = work / "fmus"
    subprocess.run([EXE, "pack", f"scenes/{scene}.toml", *sets, "--out", str(fmus)], cwd=ROOT, check=True,
                   capture_output=True)
    r = subprocess.run([EXE, "run", f"scenes/{scene}.toml", *sets, "--fmus", str(fmus), "--no-plots",
                        "--out", str(work / "rust")], cwd=ROOT, capture_output=True)
    assert r.returncode == 0, r.stderr.decode()
    rows = list(csv.DictReader(open(work / "rust" / "history.csv")))
    return fmus / f"{scene}.ssp", {k: np.array([float(x[k]) for x in rows]) for k in rows[0]}


# (scene, overrides, structure FMU): membrane_dz with 16 panels, M* = 20 (so that Jacobi is stable;
# the scene's M* = 2 is not), t <= 0.5, with the finite-element structure and with the membrane
# model. (compliant_sphere is not here: the master's energy check stops its Jacobi run at the third
# step, for steps 0.0005 to 0.004, so there is no Rust Jacobi run to compare with.)
MDZ = ["bubble.panels=16", "time.t_end=0.5"]
CASES = [
    ("membrane_dz", MDZ + ["structure.materials.membrane.density=640"], "bubble_structure"),
    ("membrane_dz", MDZ + ["structure.model=membrane", "structure.membrane.mass_per_area=20"], "bubble_membrane"),
]


@pytest.mark.parametrize("scene,sets,structure", CASES, ids=[c[2] for c in CASES])
def test_a_standard_ssp_host_equals_the_rust_jacobi_run(scene, sets, structure, tmp_path):
    sets = [a for s in sets + ["numerics.step_rule=report", "numerics.dphi_max=10", f"numerics.dt_max={H}",
                               "coupling.scheme=parallel_explicit"] for a in ("--set", s)]
    ssp, rust = rust_jacobi(scene, sets, tmp_path)
    assert np.all(np.abs(rust["dt"][1:] - H) < 1e-15), "the master followed the fixed step"
    host = Host(ssp, tmp_path)
    assert host.bound["bubble_fluid"], "the SSD binds m_if on the fluid"
    assert all(n.startswith("m_if[") for n in host.bound["bubble_fluid"])
    n_if = len(host.bound["bubble_fluid"])
    fluid = ["z_north", "z_south", "volume", "p[1]", f"p[{n_if}]"]
    solid = ["vn_north", "un_north", "vn_south", "un_south"]
    columns = ["z_north", "z_south", "volume", "p_if_first", "p_if_last"] + [f"structure_{x}" for x in solid]
    try:
        host.initialise()
        ours = [host.get("bubble_fluid", fluid) + host.get(structure, solid)]
        n_steps = int(round((host.stop - host.start) / H))
        assert len(rust["t"]) == n_steps + 1
        for n in range(n_steps):
            host.exchange()
            t = host.start + n * H
            for s, _ in host.components.values():
                s.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            ours.append(host.get("bubble_fluid", fluid) + host.get(structure, solid))
    finally:
        host.close()
    ours = np.array(ours)
    worst = {}
    for j, c in enumerate(columns):
        r = rust[c]
        # the peak of the change from the start (for the absolute pressures: of the gauge pressure)
        scale = np.max(np.abs(r - (1.0 if c.startswith("p_if") else 0.0)))
        d = np.max(np.abs(ours[:, j] - r))
        if scale == 0.0:  # a node held fixed (the patch's edge)
            assert d == 0.0, c
            continue
        worst[c] = d / scale
    print(f"{scene}: max |SSP host - Rust Jacobi| / peak: " + ", ".join(f"{c} {w:.2e}" for c, w in worst.items()))
    assert max(worst.values()) < 1e-10, worst
