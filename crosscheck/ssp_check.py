"""The SSP file written by `bubble-cosim pack` run by fmpy's SSP runner (fixed-step Jacobi) for
membrane_dz (coarsened: 12 bubble panels, M* = 20 so that the explicit Jacobi scheme is stable), at
two communication steps, against the Rust master's Jacobi run with the same step.

fmpy's runner starts every connector at 0 (so the structure sees p = 0 for the first step instead
of the fluid's initial pressure) and ignores parameter bindings: the difference from the Rust run
is that one-step start error, and it shrinks with the step. With the report's step rule and
dPhi_max large, the fluid's own step is dt_max = the communication step, so both masters take the
same steps.

    python crosscheck/ssp_check.py [T_END]
"""
import csv
import os
import pathlib
import subprocess
import sys
import tempfile

import numpy as np
from fmpy.ssp.simulation import simulate_ssp

ROOT = pathlib.Path(__file__).resolve().parents[1]
EXE = os.environ.get("BCOSIM_EXE", str(ROOT / "target" / "release" / "bubble-cosim"))


def compare(h, t_end, work):
    sets = ["--set", "bubble.panels=12", "--set", f"time.t_end={t_end}", "--set", "numerics.step_rule=report",
            "--set", "numerics.dphi_max=10", "--set", f"numerics.dt_max={h}",
            "--set", "coupling.scheme=parallel_explicit",
            # M* = 20: Jacobi (explicit) is unstable at the scene's M* = 2 (the energy check stops it)
            "--set", "structure.materials.membrane.density=640"]
    fmus = work / f"fmus_{h}"
    subprocess.run([EXE, "pack", "scenes/membrane_dz.toml", *sets, "--out", str(fmus)], cwd=ROOT, check=True,
                   capture_output=True)
    r = subprocess.run([EXE, "run", "scenes/membrane_dz.toml", *sets, "--fmus", str(fmus), "--no-plots",
                        "--out", str(work / f"rust_{h}")], cwd=ROOT, capture_output=True)
    assert r.returncode in (0, 3), r.stderr.decode()
    rows = list(csv.DictReader(open(work / f"rust_{h}" / "history.csv")))
    t_r = np.array([float(x["t"]) for x in rows])
    v_r = np.array([float(x["structure_vn_north"]) for x in rows])
    res = simulate_ssp(str(fmus / "membrane_dz.ssp"), stop_time=t_end, step_size=h)
    t_s = res["time"]
    v_s = res["bubble_structure.vn[1]"]
    v_ri = np.interp(t_s, t_r, v_r)
    return np.max(np.abs(v_s - v_ri)), np.max(np.abs(v_r))


def main():
    t_end = float(sys.argv[1]) if len(sys.argv) > 1 else 0.5
    work = pathlib.Path(tempfile.mkdtemp())
    for h in (0.004, 0.002):
        d, scale = compare(h, t_end, work)
        print(f"h = {h}: max |vn[1] SSP - vn_north Rust Jacobi| = {d:.3e} (max |vn| {scale:.3e})")


if __name__ == "__main__":
    main()
