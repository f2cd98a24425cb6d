#!/usr/bin/env python3
"""The speed/accuracy study of docs/ACCURACY.md (the speed/accuracy front and the presets).

Runs the sweeps of studies/accuracy/ (panels x step, and the options over the panels, per case;
the presets on every case), the converged reference runs of the cases without an independent
reference (rigid_wall, compliant_sphere: `run --estimate-error` at a fine resolution), then writes
docs/ACCURACY.md with one log-log error-versus-wall-time plot per case (docs/img/accuracy_*.png,
every run a point, the Pareto front drawn), the front as a table, the observed orders in space and
time, and the presets table.

Finished runs are reused: a sweep never reruns a case it has a record of, a reference run is
skipped when its summary.json exists. `--no-run` only regenerates the document from what is there.

    python3 scripts/accuracy_study.py [--no-run] [--jobs 1] [--cases rayleigh,free_field]

Wall times are the run loop's (`wall_time_s` of summary.json), one case at a time (`--jobs 1`), so
that the cases of one case's sweep are measured under the same load.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "out" / "accuracy"
DOC = ROOT / "docs" / "ACCURACY.md"
IMG = ROOT / "docs" / "img"
BIN = Path(os.environ.get("BUBBLE_COSIM", ROOT / "target" / "release" / "bubble-cosim"))

# Independent references (docs/PHYSICS.md, "Validation cases"): Rayleigh's collapse time, the
# Rayleigh-Plesset first minimum of the free field, the explosion bubble's period, and the
# first-order image model of a vapour collapse at standoff gamma,
# t_c = 0.914681 (1 + 0.2032 / gamma).
T_RAYLEIGH = 0.914681
FF_TMIN, FF_RMIN = 1.859109, 0.08829
EXPLOSION_PERIOD = 1.98865


def image_model(gamma):
    return T_RAYLEIGH * (1.0 + 0.2032 / gamma)


def first_minimum(row):
    """(t, R) of the first minimum of the equivalent radius; a run that ended at it (the spherical
    model's "minimum volume reached") has it as its collapse time and smallest radius."""
    m = row.get("r_eq_minima") or ""
    try:
        pts = json.loads(m)
        if pts:
            return pts[0]
    except (ValueError, TypeError):
        pass
    if "minimum volume" in row.get("end_reason", ""):
        t, r = num(row, "collapse_time"), num(row, "r_eq_min")
        if t is not None and r is not None:
            return [t, r]
    return None


def num(row, key):
    v = row.get(key, "")
    try:
        x = float(v)
        return x if math.isfinite(x) else None
    except (TypeError, ValueError):
        return None


def rel(a, b):
    return None if a is None or b is None else abs(a - b) / abs(b)


def err_collapse_time(ref):
    return lambda row: rel(num(row, "collapse_time"), ref)


def err_free_field(row):
    m = first_minimum(row)
    if m is None:
        return None
    return max(rel(m[0], FF_TMIN), rel(m[1], FF_RMIN))


def err_explosion(row):
    m = first_minimum(row)
    return None if m is None else rel(m[0], EXPLOSION_PERIOD)


def err_against(reference):
    """Largest relative error of collapse time and height against a reference run's summary."""

    def f(row):
        ref = reference()
        if ref is None:
            return None
        a = rel(num(row, "collapse_time"), ref["collapse_time"])
        b = rel(num(row, "collapse_height"), ref["collapse_height"])
        return None if a is None or b is None else max(a, b)

    return f


def err_collapse_time_against(reference):
    def f(row):
        ref = reference()
        return None if ref is None else rel(num(row, "collapse_time"), ref["collapse_time"])

    return f


def load_reference(name):
    p = OUT / f"reference_{name}" / "summary.json"
    if not p.exists():
        return None
    return json.loads(p.read_text())


# name -> (sweep files, error of a row, what the error is, reference run or None)
CASES = {
    "rayleigh": (
        ["rayleigh.sweep.toml", "rayleigh.options.sweep.toml", "rayleigh.spline.sweep.toml", "rayleigh.bs.sweep.toml", "rayleigh.spherical.sweep.toml"],
        err_collapse_time(T_RAYLEIGH),
        "collapse time against Rayleigh's 0.914681",
        None,
    ),
    "free_field": (
        ["free_field.sweep.toml", "free_field.options.sweep.toml", "free_field.spline.sweep.toml", "free_field.bs.sweep.toml", "free_field.spherical.sweep.toml"],
        err_free_field,
        "the larger of the first minimum's time (1.859109) and radius (0.08829) errors, Rayleigh-Plesset",
        None,
    ),
    "explosion_eps100": (
        ["explosion_eps100.sweep.toml", "explosion_eps100.options.sweep.toml", "explosion_eps100.spline.sweep.toml", "explosion_eps100.bs.sweep.toml", "explosion_eps100.spherical.sweep.toml"],
        err_explosion,
        "period (the first minimum's time) against 1.98865",
        None,
    ),
    "vapour_wall3": (
        ["vapour_wall3.sweep.toml", "vapour_wall3.options.sweep.toml", "vapour_wall3.spline.sweep.toml", "vapour_wall3.bs.sweep.toml", "vapour_wall3.spherical.sweep.toml"],
        err_collapse_time(image_model(3.0)),
        "collapse time against the image model 0.976635 (itself O(1/gamma^2) = O(0.1) off: a floor, see below)",
        None,
    ),
    "vapour_wall5": (
        ["vapour_wall5.sweep.toml", "vapour_wall5.options.sweep.toml", "vapour_wall5.spline.sweep.toml", "vapour_wall5.bs.sweep.toml", "vapour_wall5.spherical.sweep.toml"],
        err_collapse_time(image_model(5.0)),
        "collapse time against the image model 0.951853 (a floor, as above)",
        None,
    ),
    "rigid_wall": (
        ["rigid_wall.sweep.toml", "rigid_wall.options.sweep.toml", "rigid_wall.spline.sweep.toml", "rigid_wall.bs.sweep.toml", "rigid_wall.spherical.sweep.toml"],
        err_against(lambda: load_reference("rigid_wall")),
        "the larger of the collapse time and height errors against the converged fine run",
        ("scenes/rigid_wall.toml", ["numerics.surface=spline", "bubble.panels=96", "numerics.dphi_max=0.00125", "numerics.dt_max=0.00125"]),
    ),
    "compliant_sphere": (
        ["compliant_sphere.sweep.toml", "compliant_sphere.spline.sweep.toml", "compliant_sphere.spherical.sweep.toml"],
        err_collapse_time_against(lambda: load_reference("compliant_sphere")),
        "the collapse time against the converged fine run (its height is not converged to better than 1e-3"
        " even there, see the reference: it is left out of the error)",
        (
            "scenes/compliant_sphere.toml",
            [
                "numerics.surface=spline",
                "bubble.panels=48",
                "boundary.sphere_panels=120",
                "structure.fe.meridional_elements=120",
                "numerics.dphi_max=0.0025",
                "numerics.dt_max=0.0025",
            ],
        ),
    ),
}

PRESETS = ["draft", "standard", "fine"]


def sh(cmd):
    print("+", " ".join(str(c) for c in cmd), flush=True)
    return subprocess.run(cmd, cwd=ROOT).returncode


def run_all(cases, jobs):
    for name in cases:
        files, _, _, ref = CASES[name]
        if ref is not None:
            out = OUT / f"reference_{name}"
            if not (out / "summary.json").exists():
                scene, sets = ref
                cmd = [BIN, "run", scene, "--in-process", "--no-plots", "--estimate-error", "--out", out]
                for s in sets:
                    cmd += ["--set", s]
                sh(cmd)
        for f in files:
            sh([BIN, "sweep", f"studies/accuracy/{f}", "--jobs", str(jobs), "--out", OUT / f.replace(".toml", "")])
        f = f"{name}.presets.sweep.toml"
        sh([BIN, "sweep", f"studies/accuracy/{f}", "--jobs", "1", "--out", OUT / f.replace(".toml", "")])


def read_sweep(f):
    p = OUT / f.replace(".toml", "") / "sweep.csv"
    if not p.exists():
        return []
    with open(p) as fh:
        # a string axis value is written as TOML (`"spline"`): the bare word here
        return [{k: (v[1:-1] if len(v) > 1 and v[0] == v[-1] == '"' else v) for k, v in r.items()} for r in csv.DictReader(fh)]


def label_of(row):
    keys = [k for k in row if k.startswith(("bubble.", "numerics.", "boundary.", "structure."))]
    return " ".join(f"{k.split('.')[-1]}={row[k]}" for k in keys)


# What a sweep file sets for all its cases (not an axis column of its sweep.csv).
FILE_VARIANT = {".spline.": "surface=spline", ".bs.": "integrator=bogacki_shampine", ".dp.": "surface=spline integrator=dormand_prince", ".spherical.": "the spherical model"}


def variant_of(row, file=""):
    """The options a point was run with (its colour in the plot)."""
    parts = [v for k, v in FILE_VARIANT.items() if k in file]
    for k in ("numerics.tangential", "numerics.quadrature_tol", "numerics.integrator", "numerics.surface"):
        if k in row and row[k] != "":
            v = row[k]
            try:
                v = format(float(v), "g")
            except ValueError:
                pass
            parts.append(f"{k.split('.')[-1]}={v}")
    return ", ".join(parts) or "central, quadrature 1e-10 (defaults)"


def preset_values(preset):
    """The keys a preset sets, from `bubble-cosim presets --json` (the scene crate's table)."""
    table = json.loads(subprocess.run([BIN, "presets", "--json"], cwd=ROOT, capture_output=True, text=True, check=True).stdout)
    vals = {}
    for kind in ("compliant_sphere", "compliant_patch"):
        vals.update(dict(table[preset][kind]))
    return vals.items()


def points(name):
    files, err, _, _ = CASES[name]
    pts = []
    for f in files:
        for row in read_sweep(f):
            if row.get("exit_code") not in ("0", 0):
                continue
            e, w = err(row), num(row, "wall_time_s")
            if e is None or w is None or e == 0.0:
                continue
            pts.append({"err": e, "wall": w, "label": label_of(row), "variant": variant_of(row, f), "row": row})
    return pts


def front(pts):
    """The Pareto front: no other point is both faster and more accurate."""
    best, out = math.inf, []
    for p in sorted(pts, key=lambda p: (p["wall"], p["err"])):
        if p["err"] < best:
            out.append(p)
            best = p["err"]
    return out


def plot(name, pts, fr):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    variants = sorted({p["variant"] for p in pts})
    markers = "osD^vP*X"
    for i, v in enumerate(variants):
        vs = [p for p in pts if p["variant"] == v]
        ax.loglog([p["wall"] for p in vs], [p["err"] for p in vs], markers[i % len(markers)], ms=4, alpha=0.7, label=v)
    ax.step([p["wall"] for p in fr], [p["err"] for p in fr], "k-", where="post", lw=1, label="front")
    ax.set_xlabel("wall time of the run loop [s]")
    ax.set_ylabel("relative error")
    ax.set_title(name)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    IMG.mkdir(parents=True, exist_ok=True)
    fig.savefig(IMG / f"accuracy_{name}.png", dpi=110)
    plt.close(fig)


def slope(xs, ys):
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    n = len(lx)
    mx, my = sum(lx) / n, sum(ly) / n
    sxx = sum((a - mx) ** 2 for a in lx)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sxx if sxx > 0 else float("nan")


def orders(name, file, n_time=48, self_convergence=False):
    """Observed orders of one sweep (panels x step): in space, the error against the reference
    over N (>= 16, or >= 8 for a spline sweep) at the finest step, or with `self_convergence` the
    change from the finest N (where the reference has an error of its own, the image model's);
    in time, the change from the finest step over dphi_max at N = `n_time` (self-convergence: it
    leaves the spatial error out)."""
    _, err, _, _ = CASES[name]
    rows = [r for r in read_sweep(file) if r.get("exit_code") == "0"]
    if not rows:
        return None, None, "", ""
    steps = sorted({float(r["numerics.dphi_max"]) for r in rows})
    finest = steps[0]
    n_min = 8 if ".spline." in file else 16

    def val(r):
        if name in ("free_field", "explosion_eps100"):
            m = first_minimum(r)
            return None if m is None else m[0]
        return num(r, "collapse_time")

    at_finest = {int(r["bubble.panels"]): r for r in rows if float(r["numerics.dphi_max"]) == finest}
    if self_convergence:
        n_top = max(at_finest)
        f_top = val(at_finest[n_top])
        sp = [(n, abs(val(r) - f_top) / abs(f_top)) for n, r in sorted(at_finest.items()) if n >= n_min and n < n_top and val(r) is not None]
    else:
        sp = [(n, err(r)) for n, r in sorted(at_finest.items()) if n >= n_min]
    sp = [(n, e) for n, e in sp if e]
    p_space = -slope([n for n, _ in sp], [e for _, e in sp]) if len(sp) >= 3 else None
    at = {float(r["numerics.dphi_max"]): r for r in rows if int(r["bubble.panels"]) == n_time}
    t = []
    if finest in at and val(at[finest]) is not None:
        f0 = val(at[finest])
        for st in steps[1:]:
            if st in at and val(at[st]) is not None and val(at[st]) != f0:
                t.append((st, abs(val(at[st]) - f0)))
    p_time = slope([st for st, _ in t], [d for _, d in t]) if len(t) >= 2 else None
    sp_txt = ", ".join(f"{n}: {e:.2e}" for n, e in sp)
    t_txt = ", ".join(f"{st}: {d:.2e}" for st, d in t)
    return p_space, p_time, sp_txt, t_txt


def fmt(x, spec=".3g"):
    return "-" if x is None else format(x, spec)


def presets_rows(name):
    """(preset, error, wall, steps, end) of the case's presets sweep."""
    _, err, _, _ = CASES[name]
    out = {}
    for row in read_sweep(f"{name}.presets.sweep.toml"):
        out[row["numerics.preset"]] = (
            err(row) if row.get("exit_code") == "0" else None,
            num(row, "wall_time_s"),
            row.get("steps", ""),
            row.get("end_reason", ""),
            row.get("exit_code", ""),
        )
    return out


def presets_section(cases):
    """The presets table: every case, every preset; and the draft/standard cost ratio."""
    t = ["| case | " + " | ".join(f"{p} error, wall s" for p in PRESETS) + " | standard / draft wall |", "|---|" + "---|" * (len(PRESETS) + 1)]
    for name in cases:
        r = presets_rows(name)
        cells = []
        for p in PRESETS:
            if p not in r:
                cells.append("-")
                continue
            e, wall, steps, end, code = r[p]
            cells.append(f"{fmt(e, '.2e')}, {fmt(wall, '.3f')}" + ("" if code == "0" else f" (exit {code})"))
        ratio = "-"
        if "draft" in r and "standard" in r and r["draft"][1] and r["standard"][1]:
            ratio = f"{r['standard'][1] / r['draft'][1]:.1f}x"
        t.append(f"| {name} | " + " | ".join(cells) + f" | {ratio} |")
    return t


def write_doc(cases):
    lines = []
    w = lines.append
    w("# Speed and accuracy")
    w("")
    w("What a setting costs and how accurate it is. Every run below is a point: its error against")
    w("an independent reference (or a converged fine run, stated) and the wall time of its run loop")
    w("(`wall_time_s`, in-process, one case at a time). Generated by `python3 scripts/accuracy_study.py`")
    w("(it runs the sweeps of `studies/accuracy/` and reuses every finished case; `--no-run` only rewrites")
    w("this file and the plots). Every case was rerun on 2026-12-19, one at a time with nothing else")
    w("running (after the pole-meeting fix of VALIDATION.md section 7); wall times are comparable within this")
    w("document, not with other sessions.")
    w("")
    w("Knobs swept: `bubble.panels` 12 ... 128; the step control `numerics.dphi_max` = `numerics.dt_max`")
    w("0.04 ... 0.0025 (two decades of cost); the tangential derivative (`numerics.tangential`, central or")
    w("spline) and the regular panel rules' tolerance (`numerics.quadrature_tol` 1e-10, 1e-8, 1e-6) over the")
    w("panels at dphi_max = 0.005; the cubic-spline surface (`numerics.surface = \"spline\"`, N 8 ... 48 x step);")
    w("Bogacki-Shampine 3(2) with error control (`numerics.integrator`, `numerics.tolerance` 1e-3 ... 1e-6,")
    w("dt_max 0.05, N 16 ... 64) on the cases without a structure (its long steps make the explicit")
    w("coupling of compliant_sphere unstable: docs/PERFORMANCE.md, \"Error-controlled time stepping\").")
    w("")
    w("What the measurements say:")
    w("")
    w("- **Space dominates.** With linear panels the spatial error is the larger one down to dphi_max = 0.04 up")
    w("  to N ~ 48: the fronts run along the largest step with N growing. Linear panels converge at order 2.0 -")
    w("  2.5 in space (tables below), Heun's step at 1.8 - 2.1 in time where the change is above the noise.")
    w("- **The spline surface is the accurate end.** Its spatial order is 3.7 - 4.8 on the reference cases; at N =")
    w("  32 - 48 its error is the step's. Below about 1e-4 every front is made of spline runs, which is why")
    w("  `fine` is a spline preset. It fails on the vapour collapses near a wall at N <= 24 (a self-intersection")
    w("  of the jet, exit 3): use N >= 32 there.")
    w("- **Error cancellation.** A few points lie far below their neighbours (rayleigh N = 48, dphi_max 0.04:")
    w("  1.0e-5) because the time error (positive) cancels the spatial error (negative): they are lucky, not a")
    w("  setting to choose, and they sit on the drawn front because a front takes every run at face value.")
    w("- **Not levers.** `numerics.quadrature_tol` 1e-6 or 1e-8 gives the same collapse times to 7 digits as")
    w("  1e-10 (the regular rules' error is far below the panels'); the spline tangential derivative on the")
    w("  linear surface does not help either (rigid_wall N = 16: further from the reference). Their wall-time")
    w("  differences are within the machine's noise.")
    w("- **Floors of the references.** The vapour collapses near a wall are measured against the first-order")
    w("  image model, whose own O(1/gamma^2) error (1.6e-3 at standoff 3, 7e-4 at 5) is the floor of those")
    w("  fronts; their orders are from self-convergence. The compliant sphere's collapse height is not")
    w("  converged even in its reference (estimate 9.8e-4, observed order 1.6): its error is the collapse time.")
    w("- **A gap found here, fixed.** rigid_wall with linear panels at N = 24 and 32 and dphi_max <= 0.005")
    w("  ended with z_c = 0.827 - 0.836, 1 % below every other run. The last Heun predictor had carried the")
    w("  poles past each other, and the corrector solved at that inverted surface; the meeting is now taken")
    w("  from the predictor (VALIDATION.md section 7). The cases ending with the poles meeting (rigid_wall,")
    w("  compliant_sphere, the vapour walls) and the two references were rerun after the fix on 2026-12-19.")
    w("")
    for name in cases:
        files, _, what, ref = CASES[name]
        pts = points(name)
        w(f"## {name}")
        w("")
        w(f"Error: {what}. Sweeps: " + ", ".join(f"`studies/accuracy/{f}`" for f in files) + ".")
        if ref is not None:
            r = load_reference(name)
            scene, sets = ref
            cmd = f"`bubble-cosim run {scene} --in-process --estimate-error " + " ".join(f"--set {s}" for s in sets) + "`"
            if r:
                w("")
                w(
                    f"Reference: {cmd}: collapse time {fmt(r.get('collapse_time'), '.7f')} (estimated error "
                    f"{fmt(r.get('collapse_time_error_estimate'), '.1e')}), height {fmt(r.get('collapse_height'), '.7f')} "
                    f"(estimated error {fmt(r.get('collapse_height_error_estimate'), '.1e')}); the error estimate of "
                    "item 5 (two coarser levels, Richardson with the observed order) is how it is known to be converged."
                )
            else:
                w("")
                w(f"Reference: {cmd} (not run yet).")
        w("")
        if not pts:
            w("(no runs yet)")
            w("")
            continue
        fr = front(pts)
        plot(name, pts, fr)
        w(f"![{name}: error against wall time](img/accuracy_{name}.png)")
        w("")
        w(f"{len(pts)} runs. The front (no other run is both faster and more accurate):")
        w("")
        w("| wall s | error | settings | options |")
        w("|---|---|---|---|")
        for p in fr:
            w(f"| {p['wall']:.3f} | {p['err']:.2e} | {p['label']} | {p['variant']} |")
        w("")
        w("Observed orders (fitted slopes of the log-log error):")
        w("")
        w("| surface | in space | errors at the finest step, by N | in time | changes from the finest step, by dphi_max |")
        w("|---|---|---|---|---|")
        selfc = name.startswith("vapour_wall")
        for f in files:
            if ".options." in f or ".bs." in f or ".dp." in f or ".spherical." in f:
                continue
            surf = "spline" if ".spline." in f else "linear"
            ps, pt, sp_txt, t_txt = orders(name, f, n_time=24 if surf == "spline" else 48, self_convergence=selfc)
            w(f"| {surf} | **{fmt(ps, '.2f')}** | {sp_txt} | **{fmt(pt, '.2f')}** | {t_txt} |")
        w("")
        w(
            "In space: the error against the reference"
            + (" (here: the change from the finest N, since the image model's own O(1/gamma^2) error is the floor)" if selfc else "")
            + " over N at the finest step; in time: the change from the finest step over dphi_max at N = 48"
            " (linear) or 24 (spline), which leaves the spatial error out."
        )
        w("")
    w("## The spherical model on the front")
    w("")
    w("`fluid.model = \"spherical\"` (docs/SPHERICAL.md) is the draft end of the trade: one run per case")
    w("(sweeps `studies/accuracy/*.spherical.sweep.toml`), errors as above, against the standard BEM run.")
    w("Where the bubble jets (rigid_wall, compliant_sphere) the spherical model has no jet and ends at its")
    w("volume minimum: its collapse time is the minimum's and its height the centre's.")
    w("")
    w("| case | spherical error, wall s | standard BEM error, wall s | wall ratio |")
    w("|---|---|---|---|")
    for name in cases:
        _, err, _, _ = CASES[name]
        sph = [r for r in read_sweep(f"{name}.spherical.sweep.toml") if r.get("exit_code") == "0"]
        std = presets_rows(name).get("standard")
        if not sph or not std:
            continue
        e, wall = err(sph[0]), num(sph[0], "wall_time_s")
        ratio = f"{std[1] / wall:.0f}x" if wall and std[1] else "-"
        w(f"| {name} | {fmt(e, '.2e')}, {fmt(wall, '.4f')} | {fmt(std[0], '.2e')}, {fmt(std[1], '.3f')} | {ratio} |")
    w("")
    # "Fourth order in time" is measured by hand (one case at a time on one core): kept as written
    kept = DOC.read_text() if DOC.exists() else ""
    if "## Fourth order in time\n" in kept:
        kept = kept[kept.index("## Fourth order in time\n"):]
        lines.extend(kept[:kept.index("## Presets\n")].rstrip("\n").split("\n"))
        w("")
    w("## Presets")
    w("")
    w("`numerics.preset` (or `--preset`; `crates/scene/src/presets.rs`) fills in the fluid's resolution and step keys a")
    w("scene leaves out; keys written in the scene or given by `--set` win. Values:")
    w("")
    w("```")
    w(subprocess.run([BIN, "presets"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.rstrip())
    w("```")
    w("")
    w("Measured on every case (errors as in the sections above; sweeps `studies/accuracy/*.presets.sweep.toml`):")
    w("")
    lines.extend(presets_section(cases))
    w("")
    w("The wall times of this table are single runs, one sweep per case, rerun on 2026-12-19 with nothing")
    w("else running; a run's time on this machine still drifts by +-30 % within minutes, so the ratios")
    w("scatter. The alternating benchmark on an idle")
    w("machine, `scripts/bench_presets.sh scenes/rigid_wall.toml` (5 rounds, medians), measured draft 0.044 s")
    w("against standard's 0.510 s for the whole command, **11.7x**, with the collapse time 2.020223 against")
    w("2.021941 (-0.085 %). Draft's errors: collapse times and periods within 0.35 %, the free field's")
    w("R_min within 0.85 % (the free_field row is the larger of its two errors). Fine is within 1e-4 on every")
    w("case whose reference allows it (not the vapour walls, whose image model is 1e-3 off).")
    w("")
    DOC.write_text("\n".join(lines) + "\n")
    print(f"wrote {DOC}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--no-run", action="store_true")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--cases", default=",".join(CASES))
    a = ap.parse_args()
    cases = [c for c in a.cases.split(",") if c]
    for c in cases:
        if c not in CASES:
            sys.exit(f"unknown case {c}: one of {', '.join(CASES)}")
    if not a.no_run:
        run_all(cases, a.jobs)
    write_doc(cases)


if __name__ == "__main__":
    main()
