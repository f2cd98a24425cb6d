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
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "out" / "accuracy"
DOC = ROOT / "docs" / "ACCURACY.md"
IMG = ROOT / "docs" / "img"
BIN = Path(os.environ.get("BUBBLE_COSIM", ROOT / "target" / "release" / "bubble-cosim"))
# every run on one thread (the wall times are one core's), unless the caller says otherwise
os.environ.setdefault("BUBBLE_COSIM_THREADS", "1")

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
        ["rayleigh.sweep.toml", "rayleigh.options.sweep.toml", "rayleigh.spline.sweep.toml", "rayleigh.bs.sweep.toml", "rayleigh.dp.sweep.toml", "rayleigh.spherical.sweep.toml"],
        err_collapse_time(T_RAYLEIGH),
        "collapse time against Rayleigh's 0.914681",
        None,
    ),
    "free_field": (
        ["free_field.sweep.toml", "free_field.options.sweep.toml", "free_field.spline.sweep.toml", "free_field.bs.sweep.toml", "free_field.dp.sweep.toml", "free_field.spherical.sweep.toml"],
        err_free_field,
        "the larger of the first minimum's time (1.859109) and radius (0.08829) errors, Rayleigh-Plesset",
        None,
    ),
    "explosion_eps100": (
        ["explosion_eps100.sweep.toml", "explosion_eps100.options.sweep.toml", "explosion_eps100.spline.sweep.toml", "explosion_eps100.bs.sweep.toml", "explosion_eps100.dp.sweep.toml", "explosion_eps100.spherical.sweep.toml"],
        err_explosion,
        "period (the first minimum's time) against 1.98865",
        None,
    ),
    "vapour_wall3": (
        ["vapour_wall3.sweep.toml", "vapour_wall3.options.sweep.toml", "vapour_wall3.spline.sweep.toml", "vapour_wall3.bs.sweep.toml", "vapour_wall3.dp.sweep.toml", "vapour_wall3.spherical.sweep.toml"],
        err_collapse_time(image_model(3.0)),
        "collapse time against the image model 0.976635 (itself O(1/gamma^2) = O(0.1) off: a floor, see below)",
        None,
    ),
    "vapour_wall5": (
        ["vapour_wall5.sweep.toml", "vapour_wall5.options.sweep.toml", "vapour_wall5.spline.sweep.toml", "vapour_wall5.bs.sweep.toml", "vapour_wall5.dp.sweep.toml", "vapour_wall5.spherical.sweep.toml"],
        err_collapse_time(image_model(5.0)),
        "collapse time against the image model 0.951853 (a floor, as above)",
        None,
    ),
    "rigid_wall": (
        ["rigid_wall.sweep.toml", "rigid_wall.options.sweep.toml", "rigid_wall.spline.sweep.toml", "rigid_wall.bs.sweep.toml", "rigid_wall.dp.sweep.toml", "rigid_wall.spherical.sweep.toml"],
        err_against(lambda: load_reference("rigid_wall")),
        "the larger of the collapse time and height errors against the converged fine run",
        ("scenes/rigid_wall.toml", ["numerics.surface=spline", "bubble.panels=96", "numerics.dphi_max=0.00125", "numerics.dt_max=0.00125"]),
    ),
    "compliant_sphere": (
        ["compliant_sphere.sweep.toml", "compliant_sphere.spline.sweep.toml", "compliant_sphere.dp.sweep.toml", "compliant_sphere.spherical.sweep.toml"],
        err_collapse_time_against(lambda: load_reference("compliant_sphere")),
        "the collapse time against the converged fine run (the height against it is the front's z_c column"
        " and the second front; the reference's own height estimate, 3.1e-4, is their floor)",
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

# Further `--estimate-error` runs shown with a case's reference: (label, out/accuracy/estimate_<case>_<sub>,
# scene, --set overrides).
ESTIMATES = {
    "compliant_sphere": [("standard preset's own estimate", "standard", "scenes/compliant_sphere.toml", [])],
}


def load_estimate(name, sub):
    p = OUT / f"estimate_{name}_{sub}" / "summary.json"
    return json.loads(p.read_text()) if p.exists() else None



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
        for _, sub, scene, sets in ESTIMATES.get(name, []):
            out = OUT / f"estimate_{name}_{sub}"
            if not (out / "summary.json").exists():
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


# The date, build and load of the last full run (written by hand after it: the script cannot see the
# machine's other work). `python3 scripts/accuracy_study.py --no-run` keeps them.
RUN_NOTE = (
    "Every case was rerun on 2026-12-24 (release build of commit 9beb702's Rust code), one run at a time on one"
    " core and one thread (`taskset -c 1 python3 scripts/accuracy_study.py --jobs 1`, `BUBBLE_COSIM_THREADS=1`)"
    " while a test suite ran on the other core (load average LOAD over the study): wall times"
    " are comparable within this document only, not with other documents or sessions. The whole study"
    " (every sweep and reference below) took STUDY_MIN minutes."
)
RUN_LOAD = "1.5 - 4.4, median 3.1, on the two cores"
RUN_MINUTES = ("51.3 minutes as run (3078 s); without the runs dropped since to keep it near 45 minutes (the options sweeps' N = 96"
               " and 128, three Dormand-Prince sweeps' N = 64: 366 s of run loops) and with the standard estimate added (8 s),"
               " about 45")


# Hand-measured content of "Fourth order in time" (single commands, not the sweeps): included verbatim.
BY_HAND = ROOT / "studies" / "accuracy" / "fourth_order_by_hand.md"

# Cases whose front table also shows the height error against the reference (the front itself is
# on the error named in CASES).
HEIGHT_COLUMN = {"compliant_sphere"}

# The prose of the document: written against the numbers of the last full run (RUN_NOTE); read it
# again after a rerun.
SAYS = [
    """- **Space dominates with linear panels.** Their spatial error is the larger one down to dphi_max =
  0.04 up to N ~ 48: those fronts run along the largest step with N growing. Linear panels converge at
  order 2.0 - 2.5 in space (tables below), Heun's step at 1.6 - 2.1 in time where the change is above
  the noise (explosion_eps100: 1.1, its changes near the noise).""",
    """- **The accurate end is the spline surface, now mostly under Dormand-Prince.** The spline surface's
  spatial order is 3.7 - 4.8 on the reference cases. With Dormand-Prince (dt_max 0.05) the time error
  is gone from tolerance 1e-6 on and a run costs a fiftieth of Heun's steps: on rigid_wall 10 of the
  front's 15 points are Dormand-Prince runs, everything below 2e-5 (down to 1.9e-7 in 2.3 s, where Heun
  at dphi_max 0.0025 reached 1.1e-6 in 12 s); on rayleigh it is the front from 4.3e-6 at 0.16 s. Where
  it is not on the front the reasons are below: the sampled first minimum of the gas bubbles, and the
  coupling windows of compliant_sphere.""",
    """- **The vapour collapses near a wall need N >= 32 on the spline surface.** At N <= 24 most spline
  runs, Heun's and Dormand-Prince's alike, end in a self-intersection of the jet just before the
  collapse (exit 3, listed in the cases' sections); `fine` has 48. Their fronts are at the image
  model's floor from the cheapest spline runs on.""",
    """- **The gas bubbles' first minimum is sampled at the recorded steps.** free_field's and
  explosion_eps100's errors are the time (and free_field's radius) of the first minimum of R_eq, which
  is the smallest of the recorded master steps (`r_eq_minima`, no interpolation). Dormand-Prince's long
  steps leave that figure at 1e-5 (free_field) and 2.4e-5 - 3.0e-5 (explosion_eps100) whatever N
  (24 ... 64, explosion_eps100 24 ... 48) and the tolerance: the error changes with the tolerance by the steps' placement, not with
  the panels. The spherical model, with its short steps, is the whole front of both.""",
    """- **The coupled case.** compliant_sphere's collapse time converges on the spline surface to 2.0e-5
  (N = 24, dphi_max 0.005), its height only with the shell: the z_c column of its front falls with the
  sphere panels and shell elements (7.9e-3, 4.2e-3, 1.6e-3 at 24, 32, 48 elements), not with the
  bubble's surface. Its reference is the default coupling's, z_c +- 3.1e-4 at observed order 2.18
  (section compliant_sphere). Dormand-Prince at dt_max 0.05 ends in a coupling instability at tolerance
  1e-5 (t = 0.38, every N) and its t_c error stays 3e-5 - 1.5e-4 (coupling windows of up to 0.05).""",
    """- **Error cancellation.** A few points lie far below their neighbours (rayleigh N = 48, dphi_max 0.04:
  1.0e-5, against 2.2e-4 at the smaller steps) because the time error (positive) cancels the spatial
  error (negative): they are lucky, not a setting to choose, and they sit on the drawn front because a
  front takes every run at face value.""",
    """- **Not levers.** `numerics.quadrature_tol` 1e-6 or 1e-8 gives the same collapse times to 7 digits as
  1e-10 (the regular rules' error is far below the panels'); the spline tangential derivative on the
  linear surface does not help either (rigid_wall N = 16: further from the reference). Their wall-time
  differences are within the noise of this loaded machine (up to +-40 % either way between neighbours).
  Measured so at N 12 ... 128 on 2026-12-24; the sweeps now stop at N = 64 to keep the study's time.""",
    """- **Floors of the references.** The vapour collapses near a wall are measured against the first-order
  image model, whose own O(1/gamma^2) error (1.6e-3 at standoff 3, 7e-4 at 5) is the floor of those
  fronts; their orders are from self-convergence.""",
    """- **A gap found earlier, fixed.** rigid_wall with linear panels at N = 24 and 32 and dphi_max <= 0.005
  once ended with z_c = 0.827 - 0.836, 1 % below every other run: the last Heun predictor had carried
  the poles past each other; the meeting is taken from the predictor since (VALIDATION.md section 7).
  Every run here is after that fix.""",
]

CASE_NOTES = {
    "compliant_sphere": """The reference and every sweep run the default coupling (`serial_implicit`, `iqn_jacobian`,
tolerance 1e-4; the report's `serial_explicit` had a first-order lag error of 1.8e-3 in z_c at the
standard preset, docs/COUPLING.md), and `--estimate-error` refines the sphere panels and the shell's
meridional elements with the bubble panels. The height converges at second order (observed 2.18;
the fluid's Heun step, the shell's bilinear elements and the generalised-alpha step are all second
order). **Known gap:** the target z_c +- 1e-5 with an order >= 2 is met in its order, not in its
size: at order 2.18, 1e-5 needs the mesh and step about (3.1e-4 / 1e-5)^(1/2.18) = 4.8 times finer
than the reference (some 100 times its cost); a fourth-order fluid step would leave the structure's
second-order error (the Dormand-Prince sweep below). With the shell's elements held fixed in the
coarser levels (as `--estimate-error` did before it refined them; measured
2026-12-24) the levels were not in the asymptotic range: the reference's z_c +- 5.4e-4 at order 1.83,
t_c +- 1.2e-4 at 0.67, the standard preset's z_c +- 1.6e-3 at 2.53. The collapse time changes by 1.3e-5 and 1.6e-5 between
the levels (observed order 0.74, far below the schemes' 2: not asymptotic); its estimate is 5.4e-5. The fronts'
error is the collapse time; the z_c column and the second front below measure the height against
the reference, whose own +- 3.1e-4 (3.2e-4 relative) is the floor of that column.""",
}

FOURTH_ORDER_INTRO = """\
`numerics.integrator = "dormand_prince"` (crates/fluid/src/model/rk.rs): Dormand & Prince's 5(4) pair,
seven stages first same as last (six integral-equation solves per accepted step), the fifth-order
solution carried and the local error of the embedded fourth-order one held below `numerics.tolerance`
(controller exponent 1/5), with Bogacki-Shampine's rejection, rollback, pole-meeting and stage-defect
handling (both pairs are one tableau-driven attempt; Bogacki-Shampine's histories are byte-identical to
before). Tests: `model::rk::tests::the_pairs_show_their_orders_in_fixed_steps` (fixed steps on the
free-field bubble: the time error falls as steps^-6.3 from 24 to 48 steps, Bogacki-Shampine's as
steps^-3.1), `the_dormand_prince_pair_shows_its_order_on_the_free_field_bubble` (panels' error
separated, order 2 in N), `a_rejected_dormand_prince_step_restores_the_state`,
`the_tables_are_consistent`, and coupled under the default implicit coupling, linear and spline
(`crates/master/tests/integrators.rs`, `dormand_prince_runs_coupled_under_the_implicit_coupling`)."""

FOURTH_ORDER_SAYS = [
    """- **rigid_wall: the time error is gone from 1e-6 on.** At each N the error stops changing below
  tolerance 1e-6 - 1e-7: what is left is the spline panels' (N = 24: 1.35e-5, 32: 3.5e-6, 48: 5.3e-7,
  64: 3.8e-7 in the larger difference). Heun at dphi_max 0.0025 at N = 48 is within 9.4e-7 of the
  reference in 2825 steps, 12.1 s; Dormand-Prince at N = 48 and 1e-6 within 8.0e-7 in 63 steps, 1.44 s.""",
    """- **The cheapest setting within 2e-6 whose next panel count also meets it** is still N = 48 at
  tolerance 1e-6 (8.0e-7; N = 64 at 1e-6: 5.5e-7), which `fine` on rigid_wall is
  (crates/scene/src/presets.rs): 0.85 s here against standard's 0.90 s (0.94x) at 3e-3 of standard's
  error. N = 48 at 1e-5 (1.39e-6, 0.91 s) meets it too; N = 32 misses at every tolerance (3.5e-6,
  spatial).""",
    """- **The other cases** (the table above): on rayleigh Dormand-Prince is the front from 0.16 s down to
  3.4e-6 (N = 48, 1e-5, 0.38 s; at N >= 48 its error stays 3.4e-6 - 4.8e-6 over the tolerance, near
  the spherical model's 5.0e-6); on free_field and explosion_eps100 its figure is the sampled first minimum
  (section "What the measurements say"); on compliant_sphere tolerance 1e-5 ends in a coupling
  instability at t = 0.38 (exit 3 at every N: the interface work check, under the implicit coupling;
  its message still suggests `serial_implicit`) and the collapse time does not converge in the
  tolerance (1.5e-4, 1.2e-4, 3e-5 at 1e-6, 1e-7, 1e-8, the same at every N: the coupling windows of up
  to dt_max = 0.05, as measured by hand below), while the height scatters by 1e-3 between N.""",
]

# The cases on a rigid wall, where `fine` is Dormand-Prince already (crates/scene/src/presets.rs).
FINE_IS_DP = {"rigid_wall", "vapour_wall3", "vapour_wall5"}


def presets_says(cases):
    """The text under the presets table, its figures from this run's sweeps."""
    out = [
        "The wall times of this table are single runs of this study (one core, loaded, see the top), so the",
        "ratios scatter by some +-30 %. The alternating benchmark on an idle machine (2026-12-19,",
        "`scripts/bench_presets.sh scenes/rigid_wall.toml`, 5 rounds, medians) measured draft 0.044 s against",
        "standard's 0.510 s for the whole command, 11.7x, with the collapse time 2.020223 against 2.021941",
        "(-0.085 %); for fine on rigid_wall see \"Fourth order in time\" (fine / standard 0.92x and 1.02x",
        "in two alternated runs).",
        "",
    ]
    rows = {n: presets_rows(n) for n in cases}
    dr = [(n, r["draft"][0]) for n, r in rows.items() if "draft" in r and r["draft"][0] is not None]
    if dr:
        worst = max(dr, key=lambda x: x[1])
        out.append(f"- Draft's largest error is {worst[1]:.2e} ({worst[0]}; free_field's row is the larger of its t_min and R_min errors); " + ", ".join(f"{n} {e:.1e}" for n, e in dr) + ".")
    fs = []
    for n, r in rows.items():
        if "fine" in r and "standard" in r and r["fine"][1] and r["standard"][1]:
            fs.append(f"{n} {r['fine'][1] / r['standard'][1]:.1f}x")
    if fs:
        out.append("- Fine's wall time against standard's: " + ", ".join(fs) + " (on a rigid wall, rigid_wall and the vapour walls, fine is Dormand-Prince; elsewhere Heun at a quarter of standard's step).")
    better = []
    for n, r in rows.items():
        if "fine" not in r or r["fine"][0] is None or n in FINE_IS_DP:
            continue
        c = cheapest_within(n, r["fine"][0], "dormand_prince")
        if c is not None and c["wall"] < r["fine"][1]:
            better.append(f"{n}: {c['label']} at {c['err']:.2e} in {c['wall']:.2f} s against fine's {r['fine'][0]:.2e} in {r['fine'][1]:.2f} s")
    if better:
        out.append("- **Where a Dormand-Prince run of the sweeps is cheaper than `fine` at `fine`'s error or better** (a candidate for the")
        out.append("  preset; presets.rs is not changed by this study): " + "; ".join(better) + ".")
    return "\n".join(out)



def figure(summary, name):
    """(value, estimate or None) of one figure of a summary.json with `error_estimate`."""
    est = dict((k, v) for k, v in (summary.get("error_estimate") or {}).get("estimates", []))
    return summary.get(name), est.get(name)


def est_txt(summary, name, digits=".7f"):
    v, e = figure(summary, name)
    if v is None:
        return "-"
    if not e:
        return f"{v:{digits}} (no estimate)"
    order = f", order {e['order']:.2f}" if e.get("order") is not None else ", no observed order (the larger difference)"
    return f"{v:{digits}} +- {e['error']:.1e}{order}"


def levels_table(summary):
    """The levels of an `--estimate-error` run (level 0 is the run itself): panels, the keys the
    coarser levels set, wall, t_c, z_c."""
    rep = summary.get("error_estimate") or {}
    t = ["| level | bubble panels | settings | wall s | collapse time | collapse height |", "|---|---|---|---|---|---|"]
    for i, lv in enumerate(rep.get("levels", [])):
        vals = lv.get("values") or []
        # values follow the figures of the estimate: collapse_time, collapse_height, ...
        tc = vals[0] if len(vals) > 0 else None
        zc = vals[1] if len(vals) > 1 else None
        sets = []
        for o in lv.get("overrides", []):
            k, _, v = o.partition("=")
            if k == "bubble.panels":
                continue
            try:
                v = format(float(v), ".3g")
            except ValueError:
                pass
            sets.append(f"{k.split('.')[-1]}={v}")
        sets = " ".join(sets) or "the command's"
        t.append(f"| {i}{' (the run)' if i == 0 else ''} | {lv.get('bubble_panels')} | {sets} | {fmt(lv.get('wall_time_s'), '.1f')} | {fmt(tc, '.7f')} | {fmt(zc, '.7f')} |")
    return t, ["collapse_time", "collapse_height"]


def dp_rows(name):
    files, err, _, _ = CASES[name]
    f = f"{name}.dp.sweep.toml"
    return [r for r in read_sweep(f)] if f in files else []


def dp_orders(name):
    """Dormand-Prince: the order in space over N at the smallest tolerance (against the reference, or
    self-convergence for the vapour walls), and the change from the smallest tolerance over the
    tolerance at N = 48 (the time error's slope in the tolerance, not an order in the step)."""
    _, err, _, _ = CASES[name]
    rows = [r for r in dp_rows(name) if r.get("exit_code") == "0"]
    if not rows:
        return None, None, "", ""
    tols = sorted({float(r["numerics.tolerance"]) for r in rows})
    tmin = tols[0]
    at = {int(r["bubble.panels"]): r for r in rows if float(r["numerics.tolerance"]) == tmin}

    def val(r):
        if name in ("free_field", "explosion_eps100"):
            m = first_minimum(r)
            return None if m is None else m[0]
        return num(r, "collapse_time")

    if name.startswith("vapour_wall"):
        n_top = max(at)
        f_top = val(at[n_top])
        sp = [(n, abs(val(r) - f_top) / abs(f_top)) for n, r in sorted(at.items()) if n < n_top and val(r) is not None]
    else:
        sp = [(n, err(r)) for n, r in sorted(at.items())]
    sp = [(n, e) for n, e in sp if e]
    p_space = -slope([n for n, _ in sp], [e for _, e in sp]) if len(sp) >= 3 else None
    n_t = 48 if any(int(r["bubble.panels"]) == 48 for r in rows) else max(int(r["bubble.panels"]) for r in rows)
    by_tol = {float(r["numerics.tolerance"]): r for r in rows if int(r["bubble.panels"]) == n_t}
    t = []
    if tmin in by_tol and val(by_tol[tmin]) is not None:
        f0 = val(by_tol[tmin])
        for tol in tols[1:]:
            if tol in by_tol and val(by_tol[tol]) is not None and val(by_tol[tol]) != f0:
                t.append((tol, abs(val(by_tol[tol]) - f0) / abs(f0)))
    p_tol = slope([x for x, _ in t], [d for _, d in t]) if len(t) >= 2 else None
    return p_space, p_tol, ", ".join(f"{n}: {e:.2e}" for n, e in sp), ", ".join(f"{x:g}: {d:.2e}" for x, d in t)


def rigid_wall_dp_table():
    """rigid_wall, spline surface: Heun at the finest step (N = 32, 48) and every Dormand-Prince run,
    the signed differences of t_c and z_c from the reference (absolute, as the 2e-6 target of `fine`)."""
    ref = load_reference("rigid_wall")
    if ref is None:
        return []
    t = ["| integrator | N | control | t_c - reference | z_c - reference | larger | steps | wall s |", "|---|---|---|---|---|---|---|---|"]
    rows = []
    for r in read_sweep("rigid_wall.spline.sweep.toml"):
        if r.get("exit_code") == "0" and float(r["numerics.dphi_max"]) == 0.0025 and int(r["bubble.panels"]) in (32, 48):
            rows.append(("heun", int(r["bubble.panels"]), "dphi_max = dt_max = 0.0025", r))
    for r in sorted(dp_rows("rigid_wall"), key=lambda r: (int(r["bubble.panels"]), -float(r["numerics.tolerance"]))):
        rows.append(("dormand_prince", int(r["bubble.panels"]), f"tolerance {float(r['numerics.tolerance']):g}", r))
    for integ, n, ctl, r in rows:
        if r.get("exit_code") != "0":
            t.append(f"| {integ} | {n} | {ctl} | exit {r.get('exit_code')} ({r.get('end_reason', '')}) | | | | {fmt(num(r, 'wall_time_s'), '.2f')} |")
            continue
        a = None if num(r, "collapse_time") is None else num(r, "collapse_time") - ref["collapse_time"]
        b = None if num(r, "collapse_height") is None else num(r, "collapse_height") - ref["collapse_height"]
        big = max(abs(a), abs(b)) if a is not None and b is not None else None
        fine = integ == "dormand_prince" and n == 48 and ctl == "tolerance 1e-06"
        cells = [integ, str(n), ctl + (" (`fine`)" if fine else ""), fmt(a, "+.2e"), fmt(b, "+.2e"), fmt(big, ".2e"), r.get("steps", ""), fmt(num(r, "wall_time_s"), ".2f")]
        if fine:
            cells = [f"**{c}**" for c in cells]
        t.append("| " + " | ".join(cells) + " |")
    return t


def dp_summary_table(cases):
    """Per case: Dormand-Prince's runs, its share of the front, its most accurate run and the
    front's most accurate run of another kind."""
    t = ["| case | DP runs (exit 0 / all) | DP points on the front | most accurate DP run: error, wall s, settings | most accurate other run: error, wall s, options |", "|---|---|---|---|---|"]
    for name in cases:
        rows = dp_rows(name)
        if not rows:
            continue
        pts = points(name)
        fr = front(pts)
        dp = [p for p in pts if "dormand_prince" in p["variant"]]
        other = [p for p in pts if "dormand_prince" not in p["variant"]]
        ok = sum(1 for r in rows if r.get("exit_code") == "0")
        on = sum(1 for p in fr if "dormand_prince" in p["variant"])
        best = min(dp, key=lambda p: p["err"]) if dp else None
        bo = min(other, key=lambda p: p["err"]) if other else None
        bt = f"{best['err']:.2e}, {best['wall']:.2f}, {best['label']}" if best else "-"
        ot = f"{bo['err']:.2e}, {bo['wall']:.2f}, {bo['label']} ({bo['variant']})" if bo else "-"
        t.append(f"| {name} | {ok} / {len(rows)} | {on} of {len(fr)} | {bt} | {ot} |")
    return t


def cheapest_within(name, target, kind=None):
    """The cheapest run within `target`, optionally of one variant substring."""
    pts = [p for p in points(name) if p["err"] <= target and (kind is None or kind in p["variant"])]
    return min(pts, key=lambda p: p["wall"]) if pts else None


def write_doc(cases):
    lines = []
    w = lines.append
    load = RUN_NOTE.replace("LOAD", RUN_LOAD).replace("STUDY_MIN", RUN_MINUTES)
    w("# Speed and accuracy")
    w("")
    w("What a setting costs and how accurate it is. Every run below is a point: its error against")
    w("an independent reference (or a converged fine run, stated) and the wall time of its run loop")
    w("(`wall_time_s`, in-process, one case at a time). Generated by `python3 scripts/accuracy_study.py`")
    w("(it runs the sweeps of `studies/accuracy/` and reuses every finished case; `--no-run` only rewrites")
    w("this file and the plots; the hand-measured part of \"Fourth order in time\" is included from")
    lines.extend(textwrap.fill("`studies/accuracy/fourth_order_by_hand.md`). " + load, 104).split("\n"))
    w("")
    w("The coupled case (compliant_sphere) runs the default coupling, `serial_implicit` with `iqn_jacobian`")
    w("(docs/COUPLING.md, \"The default coupling\"), in every sweep and in its reference.")
    w("")
    w("Knobs swept: `bubble.panels` 12 ... 128; the step control `numerics.dphi_max` = `numerics.dt_max`")
    w("0.04 ... 0.0025 (two decades of cost); the tangential derivative (`numerics.tangential`, central or")
    w("spline) and the regular panel rules' tolerance (`numerics.quadrature_tol` 1e-10, 1e-8, 1e-6) over the")
    w("panels (N 12 ... 64) at dphi_max = 0.005; the cubic-spline surface (`numerics.surface = \"spline\"`, N 8 ... 48 x step);")
    w("Bogacki-Shampine 3(2) with error control (`numerics.integrator`, `numerics.tolerance` 1e-3 ... 1e-6,")
    w("dt_max 0.05, N 16 ... 64) on the cases without a structure; Dormand-Prince 5(4) with error control")
    w("(`numerics.integrator = \"dormand_prince\"`, `numerics.tolerance` 1e-5 ... 1e-8, dt_max 0.05) on the")
    w("spline surface, N 24 ... 64, on every case (explosion_eps100 and the vapour walls N 24 ... 48;")
    w("compliant_sphere N 24 ... 48 with the sphere panels and")
    w("shell elements twice N; section \"Fourth order in time\").")
    w("")
    w("What the measurements say:")
    w("")
    for b in SAYS:
        lines.extend(b.rstrip("\n").split("\n"))
    w("")
    for name in cases:
        files, _, what, ref = CASES[name]
        pts = points(name)
        w(f"## {name}")
        w("")
        w(f"Error: {what}. Sweeps: " + ", ".join(f"`studies/accuracy/{f}`" for f in files) + ".")
        r = None
        if ref is not None:
            r = load_reference(name)
            scene, sets = ref
            cmd = f"`bubble-cosim run {scene} --in-process --estimate-error " + " ".join(f"--set {s}" for s in sets) + "`"
            w("")
            if r:
                w(
                    f"Reference: {cmd}: collapse time {est_txt(r, 'collapse_time')}, height {est_txt(r, 'collapse_height')}"
                    " (`--estimate-error`: two coarser levels, panels / sqrt 2 and steps x sqrt 2 each"
                    + (", the sphere panels and shell elements with the panels" if name == "compliant_sphere" else "")
                    + "; Richardson with the observed order, times 1.25). Its levels:"
                )
                w("")
                lines.extend(levels_table(r)[0])
            else:
                w(f"Reference: {cmd} (not run yet).")
            for label, sub, scene2, sets2 in ESTIMATES.get(name, []):
                s2 = load_estimate(name, sub)
                cmd2 = f"`bubble-cosim run {scene2} --in-process --estimate-error" + "".join(f" --set {x}" for x in sets2) + "`"
                w("")
                if s2:
                    w(f"The {label}, {cmd2}: collapse time {est_txt(s2, 'collapse_time', '.6f')}, height {est_txt(s2, 'collapse_height', '.6f')}; levels:")
                    w("")
                    lines.extend(levels_table(s2)[0])
                else:
                    w(f"The {label}, {cmd2} (not run yet).")
            if name in CASE_NOTES:
                w("")
                lines.extend(CASE_NOTES[name].rstrip("\n").split("\n"))
        w("")
        if not pts:
            w("(no runs yet)")
            w("")
            continue
        fr = front(pts)
        plot(name, pts, fr)
        w(f"![{name}: error against wall time](img/accuracy_{name}.png)")
        w("")
        failed = []
        for f in files:
            failed += [(f, row) for row in read_sweep(f) if row.get("exit_code") not in ("0", 0)]
        w(f"{len(pts)} runs" + (f" ({len(failed)} more ended with an exit status other than 0, listed below the orders)" if failed else "") + ". The front (no other run is both faster and more accurate):")
        w("")
        hz = name in HEIGHT_COLUMN and r is not None
        w("| wall s | error | " + ("z_c error | " if hz else "") + "settings | options |")
        w("|---|---|" + ("---|" if hz else "") + "---|---|")
        for p in fr:
            zc = ""
            if hz:
                zc = fmt(rel(num(p["row"], "collapse_height"), r["collapse_height"]), ".2e") + " | "
            w(f"| {p['wall']:.3f} | {p['err']:.2e} | {zc}{p['label']} | {p['variant']} |")
        w("")
        if hz:
            both = []
            for q in pts:
                e2 = rel(num(q["row"], "collapse_height"), r["collapse_height"])
                if e2 is not None:
                    both.append(dict(q, err=max(q["err"], e2)))
            fz = front(both)
            w(f"The front in the larger of the collapse time and height errors (the height's floor: the reference's own estimate, {fmt(figure(r, 'collapse_height')[1] and figure(r, 'collapse_height')[1]['error'] / r['collapse_height'], '.1e')} relative):")
            w("")
            w("| wall s | larger error | settings | options |")
            w("|---|---|---|---|")
            for q in fz:
                w(f"| {q['wall']:.3f} | {q['err']:.2e} | {q['label']} | {q['variant']} |")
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
        if dp_rows(name):
            ps, pt, sp_txt, t_txt = dp_orders(name)
            w(f"| spline, Dormand-Prince | **{fmt(ps, '.2f')}** | (at the smallest tolerance) {sp_txt} | **{fmt(pt, '.2f')}** (slope in the tolerance) | (by tolerance, at N = 48) {t_txt} |")
        w("")
        w(
            "In space: the error against the reference"
            + (" (here: the change from the finest N, since the image model's own O(1/gamma^2) error is the floor)" if selfc else "")
            + " over N at the finest step; in time: the change from the finest step over dphi_max at N = 48"
            " (linear) or 24 (spline), which leaves the spatial error out; for Dormand-Prince the same over N at"
            " tolerance 1e-8 and over the tolerance at N = 48 (relative)."
        )
        w("")
        if failed:
            w("Runs that did not end with exit status 0 (not points of the plot):")
            w("")
            w("| sweep | settings | exit | end | wall s |")
            w("|---|---|---|---|---|")
            for f, row in failed:
                w(f"| `{f}` | {label_of(row)} | {row.get('exit_code', '')} | {row.get('end_reason', '')} | {fmt(num(row, 'wall_time_s'), '.2f')} |")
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
    w("## Fourth order in time")
    w("")
    lines.extend(FOURTH_ORDER_INTRO.rstrip("\n").split("\n"))
    w("")
    w("Every case (sweeps `studies/accuracy/*.dp.sweep.toml`, errors as in the case's section):")
    w("")
    lines.extend(dp_summary_table(cases))
    w("")
    if "rigid_wall" in cases:
        w("rigid_wall in detail: the signed differences from the reference (t_c 2.0225689, z_c 0.8416432; absolute,")
        w("as the 2e-6 target of `fine`, where the fronts are relative), Heun")
        w("at the finest step of `studies/accuracy/rigid_wall.spline.sweep.toml` and every run of")
        w("`studies/accuracy/rigid_wall.dp.sweep.toml` (the wall times are this study's, as above):")
        w("")
        lines.extend(rigid_wall_dp_table())
        w("")
    w("`steps` are the master's steps (each up to `dt_max`, the fluid's accepted sub-steps within them).")
    w("What it says:")
    w("")
    for b in FOURTH_ORDER_SAYS:
        lines.extend(b.rstrip("\n").split("\n"))
    if BY_HAND.exists():
        kept = BY_HAND.read_text()
        if kept.startswith("<!--"):
            kept = kept[kept.index("-->") + 3:].lstrip("\n")
        lines.extend(kept.rstrip("\n").split("\n"))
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
    lines.extend(presets_says(cases).split("\n"))
    w("")
    DOC.write_text("\n".join(lines) + "\n")
    print(f"wrote {DOC}")
    if set(cases) == set(CASES):
        update_readme(presets_section(cases))


def update_readme(table):
    """README.md repeats the presets table: its rows are replaced by this run's (the table is found by
    its header line; nothing else in README is touched)."""
    readme = ROOT / "README.md"
    text = readme.read_text().split("\n")
    try:
        i = text.index(table[0])
    except ValueError:
        print("README.md: no presets table found, left as it is")
        return
    j = i
    while j < len(text) and text[j].startswith("|"):
        j += 1
    text[i:j] = table
    readme.write_text("\n".join(text))
    print(f"updated the presets table of {readme}")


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
