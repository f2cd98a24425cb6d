#!/usr/bin/env python3
"""The spherical fluid model against the boundary-element model (issue 17, docs/VALIDATION.md
section 9): each case run by `bubble-cosim run` with both fluid models, the summaries tabulated
(collapse time and height, R_eq extrema, the structure's peak north-pole velocity and displacement
beyond the preload, steps and wall time) with the relative differences, as a markdown table.

Usage: scripts/study_spherical.py [OUT_DIR] [CASE ...]   (default out/spherical, every case)
The comparison plot of docs/img/spherical_vs_bem.png: scripts/study_spherical.py --plot OUT_DIR CASE
"""
import csv
import json
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
EXE = os.environ.get("BCOSIM_EXE", str(ROOT / "target" / "release" / "bubble-cosim"))
IMPLICIT = ["coupling.scheme=serial_implicit", "coupling.acceleration=iqn_ils"]

# label -> (scene, --set values)
CASES = {
    "free_field": ("free_field", []),
    "rigid_wall": ("rigid_wall", []),
    "rigid_sphere": ("rigid_sphere", []),
    "cs226": ("compliant_sphere", []),
    "cs226_implicit": ("compliant_sphere", IMPLICIT),
    "cs56": ("compliant_sphere", IMPLICIT + ["structure.fe.mass_ratio=56"]),
    "cs10": ("compliant_sphere", IMPLICIT + ["structure.fe.mass_ratio=10"]),
    "cs226_z4": ("compliant_sphere", ["bubble.z0=4"]),
}
MODELS = ["boundary_element", "spherical"]
FIELDS = ["collapse_time", "collapse_height", "r_eq_max", "r_eq_min",
          "structure_peak_vn_north", "structure_peak_un_north", "steps", "wall_time_s"]


def run(out, label, model):
    scene, sets = CASES[label]
    d = out / f"{label}_{model}"
    args = [EXE, "run", f"scenes/{scene}.toml", "--in-process", "--no-plots", "--out", str(d),
            "--set", f"fluid.model={model}"]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, cwd=ROOT, check=True, capture_output=True)
    with open(d / "summary.json") as f:
        return json.load(f)


def table(out, labels):
    head = "| case | model | t_c | z_c | R_eq max | R_eq min | peak vn_north | peak un_north | steps | wall s |"
    print(head)
    print("|---" * 10 + "|")
    for label in labels:
        s = {m: run(out, label, m) for m in MODELS}
        for m in MODELS:
            row = [label, m] + [fmt(s[m].get(k)) for k in FIELDS]
            print("| " + " | ".join(row) + " |")
        rel = []
        for k in FIELDS[:-2]:
            a, b = s["boundary_element"].get(k), s["spherical"].get(k)
            rel.append(f"{(b - a) / abs(a):+.2%}" if a and b is not None else "-")
        ratio = s["boundary_element"]["wall_time_s"] / s["spherical"]["wall_time_s"]
        print(f"| {label} | difference | " + " | ".join(rel) + f" | | BEM/sph {ratio:.1f} |")
        sys.stdout.flush()


def fmt(v):
    if v is None:
        return "-"
    if isinstance(v, int):
        return str(v)
    return f"{v:.5g}"


def history(d):
    with open(d / "history.csv") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def plot(out, label):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    h = {m: history(out / f"{label}_{m}") for m in MODELS}
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    style = {"boundary_element": "-", "spherical": "--"}
    for m in MODELS:
        t = h[m]["t"]
        ax[0].plot(t, h[m]["z_north"], "C0" + style[m], label=f"z_north ({m})")
        ax[0].plot(t, h[m]["z_south"], "C1" + style[m], label=f"z_south ({m})")
        ax[0].plot(t, h[m]["r_eq"], "C2" + style[m], label=f"R_eq ({m})")
        ax[1].plot(t, h[m]["structure_vn_north"], "C3" + style[m], label=f"vn north pole ({m})")
        ax[1].plot(t, [u - h[m]["structure_un_north"][0] for u in h[m]["structure_un_north"]],
                   "C4" + style[m], label=f"un - preload ({m})")
    ax[0].set_xlabel("t")
    ax[0].set_ylabel("height, radius")
    ax[0].legend(fontsize=7)
    ax[1].set_xlabel("t")
    ax[1].set_ylabel("structure north pole")
    ax[1].legend(fontsize=7)
    fig.suptitle(f"{label}: boundary-element (solid) and spherical (dashed) fluid models")
    fig.tight_layout()
    dest = ROOT / "docs" / "img" / f"spherical_vs_bem_{label}.png"
    fig.savefig(dest, dpi=110)
    print(f"wrote {dest}")


if __name__ == "__main__":
    args = sys.argv[1:]
    if args and args[0] == "--plot":
        plot(pathlib.Path(args[1]), args[2])
    else:
        out = pathlib.Path(args[0]) if args else ROOT / "out" / "spherical"
        table(out, args[1:] or list(CASES))
