#!/usr/bin/env python3
"""The spherical fluid model against the boundary-element model (docs/SPHERICAL.md,
docs/VALIDATION.md section 9): each case run by `bubble-cosim run` with both fluid models, the
summaries tabulated (collapse time and height, R_eq extrema, the structure's peak north-pole
velocity and displacement beyond the preload, steps and wall time) with the relative differences, as
a markdown table.

Usage: scripts/study_spherical.py [--no-rerun] [OUT_DIR] [CASE ...]   (default out/spherical,
every case; --no-rerun tabulates the runs already in OUT_DIR)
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


def measures(out, label, model, t_cut):
    """The compared figures of one run: the first volume minimum (the poles' meeting for a jetting
    BEM run), the centroid there, R_eq extrema, and the structure's peaks up to t_cut."""
    d = out / f"{label}_{model}"
    with open(d / "summary.json") as f:
        s = json.load(f)
    h = history(d)
    t_c, z_c = s.get("collapse_time"), s.get("collapse_height")
    if t_c is None and s.get("r_eq_minima"):
        t_c = s["r_eq_minima"][0][0]
    k = max(i for i, t in enumerate(h["t"]) if t_c is None or t <= t_c + 1e-12)
    row = {"t_c": t_c, "z_c": z_c, "z_centroid": h["z_centroid"][k],
           "r_eq_max": s["r_eq_max"], "r_eq_at_t_c": h["r_eq"][k]}
    if "structure_vn_north" in h:
        n = max(i for i, t in enumerate(h["t"]) if t <= t_cut + 1e-12)
        un0 = h["structure_un_north"][0]
        row["vn_peak"] = max(abs(v) for v in h["structure_vn_north"][: n + 1])
        row["un_peak"] = max(abs(u - un0) for u in h["structure_un_north"][: n + 1])
        row["vn_peak_all"] = s.get("structure_peak_vn_north")
        row["h"] = h
    row["steps"] = s["steps"]
    row["wall"] = s["wall_time_s"]
    return row


KEYS = ["t_c", "z_c", "z_centroid", "r_eq_max", "r_eq_at_t_c", "vn_peak", "un_peak", "vn_peak_all"]


def table(out, labels, rerun=True):
    head = ("| case | model | t_c | z_c | z_centroid at t_c | R_eq max | R_eq at t_c | peak vn north "
            "(t <= BEM end) | peak un north - preload (t <= BEM end) | peak vn north (whole run) "
            "| steps | wall s |")
    print(head)
    print("|---" * 12 + "|")
    hist = []
    for label in labels:
        if rerun:
            for m in MODELS:
                run(out, label, m)
        with open(out / f"{label}_boundary_element" / "summary.json") as f:
            t_cut = json.load(f)["t_end"]
        r = {m: measures(out, label, m, t_cut) for m in MODELS}
        for m in MODELS:
            row = [label, m] + [fmt(r[m].get(k)) for k in KEYS + ["steps", "wall"]]
            print("| " + " | ".join(row) + " |")
        rel = []
        for k in KEYS:
            a, b = r["boundary_element"].get(k), r["spherical"].get(k)
            rel.append(f"{(b - a) / abs(a):+.2%}" if a and b is not None else "-")
        ratio = r["boundary_element"]["wall"] / r["spherical"]["wall"]
        print(f"| {label} | difference | " + " | ".join(rel) + f" | | BEM/sph {ratio:.1f} |")
        if "h" in r["spherical"]:
            hist.append((label, history_difference(r["boundary_element"]["h"], r["spherical"]["h"])))
        sys.stdout.flush()
    if hist:
        print()
        print("| case | max difference / BEM peak for t <= 1.8: vn north | un north | vn south | un south |")
        print("|---|---|---|---|---|")
        for label, d in hist:
            print(f"| {label} | " + " | ".join(f"{x:.2%}" for x in d) + " |")


def history_difference(b, s, t_cut=1.8):
    """Largest |BEM - spherical| over t <= t_cut relative to the BEM's peak (displacements beyond
    the preload), the spherical history interpolated at the BEM's times."""
    import bisect
    out = []
    for name in ["structure_vn_north", "structure_un_north", "structure_vn_south",
                 "structure_un_south"]:
        b0, s0 = (b[name][0], s[name][0]) if "_un_" in name else (0.0, 0.0)
        peak = worst = 0.0
        for t, x in zip(b["t"], b[name]):
            if t > t_cut:
                break
            k = min(max(bisect.bisect_left(s["t"], t), 1), len(s["t"]) - 1)
            f = (t - s["t"][k - 1]) / (s["t"][k] - s["t"][k - 1])
            y = s[name][k - 1] + f * (s[name][k] - s[name][k - 1])
            peak = max(peak, abs(x - b0))
            worst = max(worst, abs((x - b0) - (y - s0)))
        out.append(worst / peak)
    return out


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
        rerun = "--no-rerun" not in args
        args = [a for a in args if a != "--no-rerun"]
        out = pathlib.Path(args[0]) if args else ROOT / "out" / "spherical"
        table(out, args[1:] or list(CASES), rerun)
