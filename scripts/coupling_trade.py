#!/usr/bin/env python3
"""The coupled speed/accuracy trade (docs/COUPLING.md, "Which scheme at which accuracy"): which
coupling scheme is cheapest at a given accuracy for a given added-mass ratio. Reads the sweeps of
studies/coupling_trade/ (run them first, or let this script run them: finished cases are reused) and
writes the table and the plot for docs/COUPLING.md ("Which scheme at which accuracy").

    python3 scripts/coupling_trade.py [--no-run]

Error of a run: the larger relative error of its collapse time and height against the converged
implicit solution at the same M* and discretisation (reference.toml: serial implicit IQN-ILS at
tolerance 1e-10), i.e. the coupling's own error, the discretisation's being common to all.
"""
import argparse
import csv
import math
import os
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "out" / "coupling_trade"
BIN = Path(os.environ.get("BUBBLE_COSIM", ROOT / "target" / "release" / "bubble-cosim"))
IMG = ROOT / "docs" / "img" / "coupling_trade.png"
SWEEPS = ["reference", "explicit", "implicit"]


def read(name):
    p = OUT / name / "sweep.csv"
    if not p.exists():
        return []
    with open(p) as f:
        # a string axis value is written as TOML (`"iqn_ils"`): the bare word here
        return [{k: (v[1:-1] if len(v) > 1 and v[0] == v[-1] == '"' else v) for k, v in r.items()} for r in csv.DictReader(f)]


def num(row, key):
    try:
        x = float(row.get(key, ""))
        return x if math.isfinite(x) else None
    except ValueError:
        return None


def scheme_of(row):
    s = row.get("coupling.scheme", "")
    a = row.get("coupling.acceleration", "")
    e = row.get("coupling.extrapolation", "0")
    return f"{s} {a}".strip() + (f" (extrapolation {e})" if e not in ("", "0") else "")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--no-run", action="store_true")
    a = ap.parse_args()
    if not a.no_run:
        for s in SWEEPS:
            subprocess.run([BIN, "sweep", f"studies/coupling_trade/{s}.toml", "--jobs", "1", "--out", OUT / s], cwd=ROOT)
    ref = {}
    for r in read("reference"):
        if r["exit_code"] == "0":
            ref[float(r["structure.fe.mass_ratio"])] = (num(r, "collapse_time"), num(r, "collapse_height"))
    pts = []
    for name in ("explicit", "implicit"):
        for r in read(name):
            m = float(r["structure.fe.mass_ratio"])
            tol = num(r, "coupling.tolerance")
            e = None
            if r["exit_code"] == "0" and m in ref and r.get("collapse_projected") != "true":
                tc, zc = num(r, "collapse_time"), num(r, "collapse_height")
                if tc is not None and zc is not None:
                    e = max(abs(tc - ref[m][0]) / ref[m][0], abs(zc - ref[m][1]) / ref[m][1])
            pts.append(
                dict(
                    m=m,
                    scheme=scheme_of(r),
                    tol=tol,
                    err=e,
                    wall=num(r, "wall_time_s"),
                    it=num(r, "mean_iterations_per_step"),
                    code=r["exit_code"],
                    end=r.get("end_reason", ""),
                )
            )
    lines = []
    w = lines.append
    for m in sorted(ref, reverse=True):
        w(f"**M* = {m:g}** (reference t_c {ref[m][0]:.7f}, z_c {ref[m][1]:.7f})")
        w("")
        w("| scheme | tolerance | error | it/step | wall s |")
        w("|---|---|---|---|---|")
        for p in sorted((p for p in pts if p["m"] == m), key=lambda p: (p["scheme"], -(p["tol"] or 1))):
            err = f"{p['err']:.1e}" if p["err"] is not None else f"exit {p['code']}: {p['end'].split(':')[0].split(' at t')[0]}"
            tol = f"{p['tol']:g}" if p["tol"] is not None else "-"
            it = f"{p['it']:.2f}" if p["it"] is not None else "-"
            wall = f"{p['wall']:.2f}" if p["wall"] is not None else "-"
            w(f"| {p['scheme']} | {tol} | {err} | {it} | {wall} |")
        w("")
    w("Cheapest run within each accuracy (error against the converged implicit solution):")
    w("")
    targets = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6]
    w("| M* | " + " | ".join(f"<= {t:g}" for t in targets) + " |")
    w("|---|" + "---|" * len(targets))
    for m in sorted(ref, reverse=True):
        cells = []
        for t in targets:
            ok = [p for p in pts if p["m"] == m and p["err"] is not None and p["err"] <= t and p["wall"]]
            if not ok:
                cells.append("none")
                continue
            b = min(ok, key=lambda p: p["wall"])
            tol = f", tol {b['tol']:g}" if b["tol"] is not None else ""
            cells.append(f"{b['scheme']}{tol} ({b['wall']:.2f} s)")
        w(f"| {m:g} | " + " | ".join(cells) + " |")
    print("\n".join(lines))
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    ms = sorted(ref, reverse=True)
    if not ms:
        return
    fig, axes = plt.subplots(1, len(ms), figsize=(4.2 * len(ms), 4.0), squeeze=False)
    every = sorted({p["scheme"] for p in pts})
    colour = {s: f"C{i}" for i, s in enumerate(every)}
    for ax, m in zip(axes[0], ms):
        for s in every:
            # in tolerance order (loosest first), so that a line follows one scheme's refinement
            ps = sorted((p for p in pts if p["m"] == m and p["scheme"] == s and p["err"]), key=lambda p: -(p["tol"] or 1.0))
            if ps:
                ax.loglog([p["wall"] for p in ps], [p["err"] for p in ps], "o-" if ps[0]["tol"] else "s", ms=4, lw=0.8, color=colour[s], label=s)
        ax.legend(fontsize=6)
        ax.set_title(f"M* = {m:g}")
        ax.set_xlabel("wall time [s]")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].set_ylabel("error against the converged implicit run")
    fig.tight_layout()
    fig.savefig(IMG, dpi=110)
    print(f"wrote {IMG}")


if __name__ == "__main__":
    main()
