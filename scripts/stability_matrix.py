#!/usr/bin/env python3
"""The stability matrix: extreme but valid scenes, each run and refined, written to docs/STABILITY.md
(after the hand-written analysis of studies/stability/analysis.md).

    scripts/stability_matrix.py [--jobs N] [--only NAME ...] [--no-run]

Every sweep file of studies/stability/ is one block of the matrix. Its last axis is the refinement
(a coarse and a refined setting); the other axes make the rows. The cases run through
`bubble-cosim sweep` (finished cases are reused: a rerun only runs what is missing or changed;
every case is bounded by the file's `timeout_s`), into out/stability/<name>/. Then each row gets:
outcome (the run's end reason), exit code, steps, wall time, energy drift (runs without a
structure), whether every output was finite (history.csv and summary.json scanned), and whether
the refined run agrees (relative change of the row's figure: the collapse time when the bubble
ended, else the time of the first minimum of the equivalent radius, else the largest radius).

Exit codes that would be defects are counted and printed at the end: 101 (a panic), 124 (the time
bound: a hang), non-finite values. The script exits 1 if any is found.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STUDIES = os.path.join(ROOT, "studies", "stability")
OUT = os.path.join(ROOT, "out", "stability")
DOC = os.path.join(ROOT, "docs", "STABILITY.md")
EXE = os.environ.get("BCOSIM_EXE", os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")),
                                                 "release", "bubble-cosim"))
CONVERGED = 0.01  # relative change of the row's figure under refinement

# Why a row ends as it does and what a user should do, by block and outcome (the matrix's
# reading; docs/STABILITY.md). Matched in order: the first (block, substring) that fits.
NOTES = [
    # (block, a substring of the row's "key = value" list, a substring of the outcome, the note)
    ("gas", "", "",
     "a gas bubble that oscillates mildly (P_g0 = 10 from R0 = 0.149: R_max / R_min = 2.6, several "
     "cycles) carries shape modes that the Heun step amplifies a little every step (its stability "
     "region touches the imaginary axis only at 0: growth (omega dt)^4 / 8 per step), over many "
     "cycles; neither more panels (N = 40 fails at t = 2.58), remeshing nor smoothing every 5 steps "
     "help, a smaller step does: numerics.dphi_max = 0.001 runs P_g0 = 10, gamma = 1.4 to t = 4 "
     "(energy drift 1.2e-2, N = 20, measured)."),
    ("mstar_schemes", "aitken", "coupling instability",
     "Aitken's scalar relaxation cannot follow an added-mass ratio of 3700 (182.8 / M*): its "
     "iterations leave a residual that the energy check stops at t = 0.006. Use "
     "coupling.acceleration = \"iqn_ils\" (or \"iqn_jacobian\"), which converges at every M* here."),
    ("mstar_schemes", "", "coupling instability",
     "the explicit schemes are unstable once the added-mass ratio 182.8 / M* passes about 1 "
     "(docs/COUPLING.md; the parallel scheme's limit is lower, so M* = 226 is past it); the energy "
     "check stops the run within the first steps. Use coupling.scheme = \"serial_implicit\" with "
     "coupling.acceleration = \"iqn_ils\"."),
    ("mstar_schemes", "", "surface",
     "a light shell (M* <= 5): the collapse is nearly spherical at its end (the report stopped its "
     "series at M* = 56 for this) and the last stage is not converged: at M* = 5, N = 16 meets at "
     "t = 1.8219, N = 24 fails at 1.8244 (self-intersection; dphi_max 0.01 or 0.005, smoothing within "
     "2 % alike), N = 24 with numerics.remesh = true meets at 1.8318 (extrapolated 1.5e-6). Use "
     "numerics.remesh = true for light shells and read t_c to about 0.5 %."),
    ("standoff_patch", "", "coupling instability",
     "membrane_dz's explicit coupling of a light wall (M* = 2) is past its added-mass limit: at "
     "z0 <= 1.5 the collapse ends before the instability grows, with a distant bubble it has the "
     "time. Use coupling.scheme = \"serial_implicit\" with coupling.acceleration = \"iqn_ils\"."),
    ("froude", "1.0", "",
     "gravity as strong as the pressure difference over one radius (Fr = 1): the bubble rises and "
     "its lower surface jets upward; the surface fails before the poles meet at every resolution "
     "tried (N = 16: t = 2.0726; N = 24, half dphi_max: 2.1285; N = 30: 2.2028; remeshing: 1.8317), "
     "so the end is not converged and the projected values are guesses: a limit of the model as it "
     "stands (a jet through a strongly migrating bubble needs a toroidal or remeshed surface)."),
    ("panels", "8", "",
     "8 panels cannot carry the jet (energy drift 3.8 by the end); 16 is the fewest that reach the "
     "pole meeting here, and t_c converges from 32 on (docs/VALIDATION.md)."),
    ("", "", "timeout",
     "the case ran past the matrix's time bound (sweep.timeout_s): not a hang of the code (every "
     "loop is bounded) but more work than the bound allows; a coarser setting, or the implicit "
     "scheme's IQN-ILS acceleration, is cheaper."),
    ("", "", "node crossed the axis",
     "the surface became invalid near the axis before a named end; refine (bubble.panels) or try "
     "numerics.remesh = true."),
    ("", "", "self-intersection",
     "two panels of the surface crossed before the poles met: the jet's rim under-resolved; more "
     "bubble.panels or numerics.remesh = true."),
]


def note_for(block, row, outcome):
    for b, key, out, text in NOTES:
        if (not b or b == block) and key in row and out in outcome:
            return text
    return ""


def run_sweep(path, out, jobs):
    cmd = [EXE, "sweep", path, "--jobs", str(jobs), "--out", out]
    print("+", " ".join(os.path.relpath(c, ROOT) if os.path.isabs(c) else c for c in cmd), flush=True)
    subprocess.run(cmd, check=False)


def plan_of(path):
    p = subprocess.run([EXE, "sweep", path, "--plan"], capture_output=True, text=True, check=True)
    return json.loads(p.stdout)


def record(out, cid):
    try:
        with open(os.path.join(out, "cases", cid + ".json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def all_finite(out, cid, rec):
    """Every number of the case's summary.json and history.csv is finite."""
    def walk(v):
        if isinstance(v, float):
            return math.isfinite(v)
        if isinstance(v, dict):
            return all(walk(x) for x in v.values())
        if isinstance(v, list):
            return all(walk(x) for x in v)
        return True
    if rec.get("summary") is not None and not walk(rec["summary"]):
        return False
    hist = os.path.join(out, "cases", cid, "history.csv")
    if os.path.exists(hist):
        with open(hist) as f:
            r = csv.reader(f)
            next(r, None)
            for row in r:
                for x in row:
                    try:
                        if not math.isfinite(float(x)):
                            return False
                    except ValueError:
                        pass
    return True


def figure(s):
    """The row's figure for the refinement check: (name, value)."""
    if s is None:
        return None
    if s.get("collapse_time") is not None:
        return ("t_c", s["collapse_time"])
    mins = s.get("r_eq_minima") or []
    if mins:
        return ("t_min", mins[0][0])
    return ("R_max", s.get("r_eq_max"))


def outcome(rec):
    if rec is None:
        return "not run"
    if rec["exit_code"] == 124:
        return "timeout"
    s = rec.get("summary")
    if s is not None:
        r = s.get("end_reason", "?")
        # "fluid stopped at t = T: bubble surface invalid at t = T: REASON" -> "REASON at t = T"
        if r.startswith("fluid stopped at t = ") and ": bubble surface invalid at t = " in r:
            t = r[len("fluid stopped at t = "):].split(":")[0]
            r = f"{r.rsplit(': ', 1)[1]} at t = {float(t):.4f}"
        for stop in ("coupling instability at t = ", "implicit coupling diverged at t = "):
            if r.startswith(stop):
                t = r[len(stop):].split(" ")[0].rstrip(":")
                r = f"{stop}{float(t):.4g}"
        return r
    tail = rec.get("stderr_tail", "").strip().splitlines()
    return tail[-1] if tail else f"exit {rec['exit_code']}"


def fmt(x, d=4):
    if x is None:
        return ""
    if isinstance(x, float):
        return f"{x:.{d}g}"
    return str(x)


def block_table(name, plan, out):
    cases = plan["cases"]
    keys = [k for g in plan["axis_groups"][:-1] for k in g]
    refine_keys = plan["axis_groups"][-1]
    rows = {}
    for c in cases:
        axes = dict(c["axes"])
        rkey = tuple(axes[k].strip('"') for k in keys)
        rows.setdefault(rkey, []).append(c)
    lines = []
    head = keys + ["outcome", "exit", "steps", "wall s", "energy drift", "finite", "figure",
                   "refined (" + ", ".join(f"{k.split('.')[-1]} {dict(rows[next(iter(rows))][-1]['axes'])[k]}" for k in refine_keys) + ")",
                   "change", "converges"]
    lines.append("| " + " | ".join(head) + " |")
    lines.append("|" + "---|" * len(head))
    defects, failing, unconverged = [], [], []
    for rkey, cs in rows.items():
        coarse, fine = cs[0], cs[-1]
        rc, rf = record(out, coarse["id"]), record(out, fine["id"])
        oc = outcome(rc)
        sc = rc.get("summary") if rc else None
        fc, ff = figure(sc), figure(rf.get("summary") if rf else None)
        change = None
        if fc and ff and fc[0] == ff[0] and fc[1] and ff[1] is not None:
            change = (ff[1] - fc[1]) / abs(fc[1])
        fin = (rc is None or all_finite(out, coarse["id"], rc)) and (rf is None or all_finite(out, fine["id"], rf))
        conv = "yes" if change is not None and abs(change) < CONVERGED and outcome(rf) == oc else ("no" if rf else "")
        if rc and rc["exit_code"] != 0:
            conv = ""  # a stop: its figure is projected, not a result to converge
        code = rc["exit_code"] if rc else None
        if code in (101, 124) or not fin or (rf and rf["exit_code"] in (101, 124)):
            defects.append((rkey, oc, code))
        if code not in (0, None):
            failing.append((rkey, oc))
        elif conv == "no":
            unconverged.append((rkey, outcome(rf)))
        lines.append("| " + " | ".join([*rkey, oc, fmt(code), fmt(sc and sc.get("steps")),
                                        fmt(rc and rc["wall_s"], 3), fmt(sc and sc.get("energy_drift"), 2),
                                        ("yes" if fin else "**no**") if rc else "",
                                        (f"{fc[0]} {fc[1]:.5f}" + (" (proj.)" if code else "")) if fc and fc[1] is not None else "",
                                        outcome(rf) if outcome(rf) != oc else "same end",
                                        fmt(change, 2), conv]) + " |")
    return lines, keys, defects, failing, unconverged


def noted_rows(title, block, keys, rows, prefix):
    """A list of `rows` (row key, outcome) under `title`, each with its note; empty without rows."""
    if not rows:
        return []
    out = [title, ""]
    for rkey, oc in rows:
        row = ", ".join(f"{k} = {v}" for k, v in zip(keys, rkey))
        out.append(f"- {row}: {prefix}{oc}. {note_for(block, row, oc)}")
    return out + [""]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", nargs="*", help="sweep file stems to run (default: all)")
    ap.add_argument("--no-run", action="store_true", help="only write the document from the records")
    a = ap.parse_args()
    files = sorted(f for f in os.listdir(STUDIES) if f.endswith(".toml"))
    if a.only:
        files = [f for f in files if f[:-5] in a.only]
    with open(os.path.join(STUDIES, "analysis.md")) as fh:
        doc = fh.read().rstrip().splitlines() + ["", "## The stability matrix", ""]
    doc += ["Generated by `scripts/stability_matrix.py` from the sweeps of `studies/stability/` (each row "
           "run on a coarse setting and refined; finished cases are reused). Columns: the run's end "
           "(`summary.json` end_reason), exit code (0 a named end or t_end, 3 a surface failure or "
           "coupling stop, 124 the row's time bound), steps, wall time of the coarse run (2 cores shared "
           "with the other job), the fluid's energy drift max |E - E0| / |E0| (without a structure), "
           "whether every value of history.csv and summary.json is finite, the row's figure (t_c: "
           f"collapse time; t_min: first minimum of R_eq; R_max), the refined run's end and the figure's "
           f"relative change; it converges when the change is below {CONVERGED:g} with the same end.", "",
           "Regenerate one block: `scripts/stability_matrix.py --only NAME` (NAME a file stem of "
           "studies/stability/); all: `scripts/stability_matrix.py`.", ""]
    all_defects, all_failing = [], []
    for f in files:
        name = f[:-5]
        path = os.path.join(STUDIES, f)
        out = os.path.join(OUT, name)
        saved = os.path.join(out, "plan.json")
        if not a.no_run:
            run_sweep(path, out, a.jobs)
            plan = plan_of(path)
            os.makedirs(out, exist_ok=True)
            with open(saved, "w") as fh:
                json.dump(plan, fh)
        elif os.path.exists(saved):
            # the plan the cases ran under (case ids hash the effective scene: a later version
            # with new scene keys names the same cases differently)
            with open(saved) as fh:
                plan = json.load(fh)
        else:
            plan = plan_of(path)
        with open(path) as fh:
            intro = [l[2:].rstrip() for l in fh if l.startswith("# ")]
        lines, keys, defects, failing, unconverged = block_table(name, plan, out)
        doc += [f"### {name}", "", " ".join(intro), "", f"`bubble-cosim sweep studies/stability/{f}`", ""]
        doc += lines + [""]
        doc += noted_rows("Rows that do not end cleanly:", name, keys, failing, "")
        doc += noted_rows("Rows that end cleanly but whose refined run ends otherwise (not converged):",
                          name, keys, unconverged, "refined, ")
        all_defects += [(name, *d) for d in defects]
        all_failing += [(name, *x) for x in failing]
    doc += ["### Defects", "",
            (f"{len(all_defects)} rows with a panic (exit 101), a time-bound stop (124) or a non-finite "
             "value:" if all_defects else "None: no panic (exit 101), no hang (124), no NaN or inf in any output.")]
    for d in all_defects:
        doc.append(f"- {d}")
    doc.append("")
    with open(DOC, "w") as fh:
        fh.write("\n".join(doc))
    print(f"wrote {os.path.relpath(DOC, ROOT)}: {len(all_failing)} rows not ending cleanly, "
          f"{len(all_defects)} defects", flush=True)
    return 1 if all_defects else 0


if __name__ == "__main__":
    sys.exit(main())
