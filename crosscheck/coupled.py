"""A second co-simulation master, in Python on fmpy's low-level FMU2Slave API, implementing the
Rust master's serial explicit scheme (the report's: structure first with the lagged pressure, then
the fluid with the structure's velocity as value at t_i plus its slope to t_{i+1}) with the same
step rule (the fluid's dt_next, cut to land on t_end) and the same order of calls.

    python crosscheck/coupled.py DIR_WITH_FMUS T_END [--csv OUT.csv]

Interface nodes must coincide (the shipped scenes); the Rust master's arc-length map is then the
identity.
"""
import argparse
import csv
import pathlib
import shutil
import sys
import tempfile

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave, fmi2Discard
from fmpy.fmi1 import FMICallException


class Slave:
    def __init__(self, path, name):
        self.md = read_model_description(str(path))
        self.dir = extract(str(path), unzipdir=tempfile.mkdtemp())
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}

    def indexed(self, base):
        out = []
        while f"{base}[{len(out) + 1}]" in self.vr:
            out.append(self.vr[f"{base}[{len(out) + 1}]"])
        return out

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def run(fmu_dir, t_end):
    fmu_dir = pathlib.Path(fmu_dir)
    fluid = Slave(fmu_dir / "bubble_fluid.fmu", "fluid")
    sname = "bubble_structure.fmu" if (fmu_dir / "bubble_structure.fmu").exists() else "bubble_membrane.fmu"
    struct = Slave(fmu_dir / sname, "structure")
    f, s = fluid.fmu, struct.fmu
    f_vn, f_p, f_m = fluid.indexed("vn"), fluid.indexed("p"), fluid.indexed("m_if")
    s_vn, s_p, s_m = struct.indexed("vn"), struct.indexed("p"), struct.indexed("m_if")
    if len(f_vn) != len(s_vn):
        raise SystemExit("interface node counts differ: this master maps by identity only")
    for x in (f, s):
        x.instantiate()
    # Same order as the Rust master: fluid enters initialisation, the structure initialises
    # completely, its masses go to the fluid inside the fluid's Initialization Mode.
    f.setupExperiment(startTime=0.0, stopTime=t_end)
    f.enterInitializationMode()
    s.setupExperiment(startTime=0.0, stopTime=t_end)
    s.enterInitializationMode()
    s.exitInitializationMode()
    coords = [f.getReal(fluid.indexed(b)) for b in ("r_if", "z_if")] + \
             [s.getReal(struct.indexed(b)) for b in ("r_if", "z_if")]
    scale = max(abs(x) for c in coords for x in c)
    if any(abs(a - b) > 1e-9 * scale for a, b in zip(coords[0] + coords[1], coords[2] + coords[3])):
        raise SystemExit("interface nodes do not coincide: this master maps by identity only")
    f.setReal(f_m, s.getReal(s_m))
    f.exitInitializationMode()
    diag = [fluid.vr[n] for n in ("z_north", "z_south", "dt_next")]
    s_diag = [struct.vr[n] for n in ("vn_north", "dt_next")]
    collapsed = fluid.vr["collapsed"]
    rows = []
    zn, zs, dt_next = f.getReal(diag)
    vn0, ds = s.getReal(s_diag)
    rows.append((0.0, zn, zs, vn0))
    t = 0.0
    vn_old = [0.0] * len(f_vn)
    n = len(f_vn)
    while t < t_end * (1 - 1e-12):
        h = dt_next
        if ds > 0:
            h = min(h, ds)
        if t + h > t_end or t + 1.5 * h > t_end:
            h = t_end - t if t + h >= t_end else 0.5 * (t_end - t)
        s.setReal(s_p, f.getReal(f_p))
        s.doStep(t, h)
        vn_new = s.getReal(s_vn)
        slope = [(b - a) / h for a, b in zip(vn_old, vn_new)]
        f.setReal(f_vn, vn_old)
        f.setRealInputDerivatives(f_vn, [1] * n, slope)
        try:
            f.doStep(t, h)
        except FMICallException as e:
            if e.status == fmi2Discard:
                break
            raise
        vn_old = vn_new
        t += h
        zn, zs, dt_next = f.getReal(diag)
        vn0, ds = s.getReal(s_diag)
        rows.append((t, zn, zs, vn0))
        if f.getBoolean([collapsed])[0]:
            break
    fluid.close()
    struct.close()
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("fmus")
    ap.add_argument("t_end", type=float)
    ap.add_argument("--csv")
    a = ap.parse_args()
    rows = run(a.fmus, a.t_end)
    out = open(a.csv, "w") if a.csv else sys.stdout
    w = csv.writer(out)
    w.writerow(["t", "z_north", "z_south", "structure_vn_north"])
    for r in rows:
        w.writerow([repr(x) for x in r])


if __name__ == "__main__":
    main()
