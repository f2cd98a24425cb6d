#!/usr/bin/env python3
"""(The Shima sweep and the implicit M* series are sweep files now: studies/shima_zc_mstar.toml,
studies/sphere_mstar_implicit.toml, run by `bubble-cosim sweep`; this script keeps the explicit
stability bisection, the rigid-wall and B-bar companions and the markdown tables of
docs/COUPLING.md.)

The coupled studies of docs/COUPLING.md: the explicit stability limit, the implicit iteration counts
(compliant_sphere) and the Shima composite-wall sweep, run one simulation at a time through
`bubble-cosim run`.

    python3 scripts/study_coupling.py explicit   # B: explicit schemes over M*
    python3 scripts/study_coupling.py bisect     # B: bisection of the explicit limits
    bubble-cosim sweep studies/sphere_mstar_implicit.toml   # C (was: study_coupling.py implicit)
    bubble-cosim sweep studies/shima_zc_mstar.toml          # D (was: study_coupling.py shima)
    bubble-cosim sweep studies/shima_bbar.toml              # D, B-bar
    python3 scripts/study_coupling.py rigid      # D: the rigid-wall companions (a scene copy)
    python3 scripts/study_coupling.py tables     # print the markdown tables of everything run so far

Environment: B (the bubble-cosim binary, default $CARGO_TARGET_DIR/release/bubble-cosim),
OUT (output root, default out/study). Runs are cached: a case whose summary.json exists with the
same command is not run again. Every run is `nice -n 10 B run SCENE --in-process --no-plots --out
DIR --set ...`; results are collected into OUT/results.json.
"""
import csv
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
B = os.environ.get("B", os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target")),
                                     "release", "bubble-cosim"))
OUT = os.environ.get("OUT", os.path.join(ROOT, "out", "study"))
SPHERE = os.path.join(ROOT, "scenes", "compliant_sphere.toml")
SHIMA = os.path.join(ROOT, "scenes", "shima_composite.toml")

# The coarsened compliant_sphere discretisation used for the whole of B and C.
COARSE = ["bubble.panels=20", "boundary.sphere_panels=30", "structure.fe.meridional_elements=30"]
MSTARS = [226, 150, 92, 56, 30, 15, 10, 5, 2]


def sphere_avg():
    """compliant_sphere with [structure.newmark] replaced by the report's average acceleration."""
    path = os.path.join(OUT, "compliant_sphere_newmark_avg.toml")
    text = open(SPHERE).read()
    assert "[structure.newmark]\nrho_inf = 0.5\n" in text
    text = text.replace("[structure.newmark]\nrho_inf = 0.5\n", "[structure.newmark]\nbeta = 0.25\ngamma = 0.5\n")
    os.makedirs(OUT, exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    return path


def tag_of(sets):
    return "_".join(s.split(".")[-1].replace("=", "") for s in sets).replace("[", "").replace("]", "")


def run(name, scene, sets):
    """Run one case (cached); return a dict of its outcome."""
    d = os.path.join(OUT, name)
    cmd = ["nice", "-n", "10", B, "run", scene, "--in-process", "--no-plots", "--out", d]
    for s in sets:
        cmd += ["--set", s]
    shown = "B run " + os.path.relpath(scene, ROOT) + "".join(" --set " + s for s in sets)
    # beside the run folder: a run replaces its folder whole and refuses one with other files
    meta = d + ".meta.json"
    if os.path.exists(meta):
        m = json.load(open(meta))
        if m.get("cmd") == cmd:
            return m
    t0 = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.time() - t0
    m = {"name": name, "cmd": cmd, "shown": shown, "rc": p.returncode, "wall": wall,
         "stdout": p.stdout.strip()[-2000:], "stderr": p.stderr.strip()[-2000:]}
    sj = os.path.join(d, "summary.json")
    if os.path.exists(sj) and p.returncode in (0, 3):
        s = json.load(open(sj))
        m["summary"] = s
        m.update(history_stats(os.path.join(d, "history.csv"), sets))
    json.dump(m, open(meta, "w"), indent=1)
    print(f"{name}: rc {p.returncode}, {wall:.1f} s, "
          f"{m.get('summary', {}).get('end_reason', p.stderr.strip()[-300:])}", flush=True)
    return m


def history_stats(path, sets):
    tol = 1e-6
    maxit = 50
    for s in sets:
        if s.startswith("coupling.tolerance="):
            tol = float(s.split("=")[1])
        if s.startswith("coupling.max_iterations="):
            maxit = int(s.split("=")[1])
    rows = []
    with open(path) as f:
        head = f.readline().strip().split(",")
        for line in f:
            rows.append([float(x) for x in line.strip().split(",")])
    if not rows:
        return {}
    col = {h: i for i, h in enumerate(head)}
    out = {"t_last": rows[-1][col["t"]], "rows": len(rows)}
    it = col.get("iterations")
    if it is not None:
        out["unconverged_steps"] = sum(1 for r in rows[1:] if r[it] >= maxit and r[col["residual"]] > tol)
    for k in ("structure_vn_north", "structure_un_north"):
        if k in col:
            out["peak_" + k] = max(abs(r[col[k]]) for r in rows)
    return out


def explicit_variants():
    avg = sphere_avg()
    return [
        ("se_ga", "serial_explicit, gen.-alpha 0.5", SPHERE, ["coupling.scheme=serial_explicit"]),
        ("se_avg", "serial_explicit, Newmark avg. accel.", avg, ["coupling.scheme=serial_explicit"]),
        ("seff_ga", "serial_explicit_fluid_first, gen.-alpha 0.5", SPHERE,
         ["coupling.scheme=serial_explicit_fluid_first"]),
        ("pe_ga", "parallel_explicit, gen.-alpha 0.5", SPHERE, ["coupling.scheme=parallel_explicit"]),
    ]


def implicit_variants():
    base = ["coupling.scheme=serial_implicit"]
    return [
        ("si_aitken", "serial_implicit, Aitken", SPHERE, base + ["coupling.acceleration=aitken"]),
        ("si_iqn8", "serial_implicit, IQN-ILS reuse 8", SPHERE,
         base + ["coupling.acceleration=iqn_ils", "coupling.reuse=8"]),
        ("si_iqn0", "serial_implicit, IQN-ILS reuse 0", SPHERE,
         base + ["coupling.acceleration=iqn_ils", "coupling.reuse=0"]),
        ("pi_iqn8", "parallel_implicit, IQN-ILS reuse 8", SPHERE,
         ["coupling.scheme=parallel_implicit", "coupling.acceleration=iqn_ils", "coupling.reuse=8"]),
    ]


def sphere_case(key, scene, extra, ms):
    sets = COARSE + extra + [f"structure.fe.mass_ratio={ms:g}"]
    return run(f"sphere_{key}_M{ms:g}", scene, sets)


def stable(m):
    """Ran to the collapse. At the smallest M* some explicit runs 'collapse' within the first steps
    (the poles meet at t < 1e-3 after the surface blew up): those count as unstable."""
    s = m.get("summary", {})
    return m["rc"] == 0 and (s.get("collapse_time") or 0.0) > 1.0


def explicit():
    for key, _, scene, extra in explicit_variants():
        for ms in MSTARS:
            sphere_case(key, scene, extra, ms)


def bisect(n=3):
    for key, _, scene, extra in explicit_variants():
        done = {}
        for ms in MSTARS:
            meta = os.path.join(OUT, f"sphere_{key}_M{ms:g}") + ".meta.json"
            if os.path.exists(meta):
                done[ms] = stable(json.load(open(meta)))
        ok = [m for m, s in done.items() if s]
        bad = [m for m, s in done.items() if not s]
        up = 226
        while not ok and up < 20000:  # unstable at every listed M*: go up by doubling
            up *= 2
            if stable(sphere_case(key, scene, extra, up)):
                ok.append(up)
            else:
                bad.append(up)
        if not ok or not bad:
            continue
        hi = min(ok)  # the smallest stable M*
        lo = max([b for b in bad if b < hi], default=None)  # the largest unstable one below it
        if lo is None:
            continue
        for _ in range(n):
            mid = round(0.5 * (lo + hi), 1)
            if mid in (lo, hi):
                break
            if stable(sphere_case(key, scene, extra, mid)):
                hi = mid
            else:
                lo = mid


def implicit(mstars=None):
    raise SystemExit("the implicit M* series is a sweep file now: "
                     "bubble-cosim sweep studies/sphere_mstar_implicit.toml")


# Shima composite: M* = 1.39 t_r + 0.137
SHIMA_TR = [0.086, 0.15, 0.25, 0.4, 0.6, 0.8, 1.0, 1.2, 1.43]
SHIMA_Z0 = [1.14, 1.43, 1.71]
SHIMA_COARSE = [s for s in os.environ.get("SHIMA_COARSE", "").split(";") if s]
SHIMA_SCHEME = ["coupling.scheme=serial_implicit", "coupling.acceleration=" +
                os.environ.get("SHIMA_ACCEL", "iqn_ils")]


def mstar_shima(tr):
    return 1.39 * tr + 0.024 * 5.714


def shima(z0s=None, trs=None, integration="full"):
    raise SystemExit("the Shima study is a sweep file now: bubble-cosim sweep studies/shima_zc_mstar.toml "
                     "(and studies/shima_bbar.toml); the rigid walls: study_coupling.py rigid")


def rigid_scene():
    """rigid_wall.toml with the Shima bubble's gas (vapour, p_v = 0): a scene copy, since --set cannot
    switch gas.model while the polytropic keys are in the file."""
    path = os.path.join(OUT, "rigid_wall_vapour.toml")
    text = open(os.path.join(ROOT, "scenes", "rigid_wall.toml")).read()
    old = 'model = "polytropic"\np_g0 = 1.5\ngamma = 1.25\n'
    assert old in text
    os.makedirs(OUT, exist_ok=True)
    with open(path, "w") as f:
        f.write(text.replace(old, 'model = "vapour"\np_v = 0.0\n'))
    return path


def rigid_shima(z0):
    """The Shima bubble (vapour, from rest at R0 = Rmax, the scene's bubble panels) over a rigid wall
    (image source)."""
    bp = [s for s in SHIMA_COARSE if s.startswith("bubble.panels=")] or ["bubble.panels=26"]
    sets = bp + [f"bubble.z0={z0}", "bubble.r0=1.0", "bubble.start=rest", "time.t_end=1.5"]
    return run(f"shima_rigid_z{z0}", rigid_scene(), sets)


# The runs of the sweep files, under the names this script gives its own runs, so that the tables
# and study_plots.py read both (SWEEPS: the folder holding the sweeps' output folders, default out/).
SWEEPS = os.environ.get("SWEEPS", os.path.join(ROOT, "out"))
VARIANT_KEYS = {("serial_implicit", "aitken", "8"): "si_aitken", ("serial_implicit", "iqn_ils", "8"): "si_iqn8",
                ("serial_implicit", "iqn_ils", "0"): "si_iqn0", ("parallel_implicit", "iqn_ils", "8"): "pi_iqn8"}


def sweep_runs():
    """{name: case folder} of the cases run by `bubble-cosim sweep studies/...` (a sweep not run
    is absent)."""
    runs = {}

    def cases(sweep):
        path = os.path.join(SWEEPS, sweep, "sweep.csv")
        if not os.path.exists(path):
            return []
        return [(r, os.path.join(SWEEPS, sweep, "cases", r["case"])) for r in csv.DictReader(open(path))
                if r["exit_code"] != ""]

    for r, d in cases("sphere_mstar_implicit"):
        v = tuple(r[k].strip('"') for k in ("coupling.scheme", "coupling.acceleration", "coupling.reuse"))
        if v in VARIANT_KEYS:
            runs[f"sphere_{VARIANT_KEYS[v]}_M{float(r['structure.fe.mass_ratio']):g}"] = d
    for r, d in cases("shima_zc_mstar"):
        runs[f"shima_full_z{r['bubble.z0']}_tr{float(r['structure.fe.layers[0].thickness'])}"] = d
    for r, d in cases("shima_bbar"):
        integ = r["structure.fe.integration"].strip('"')
        runs[f"shima_{integ}_z1.43_tr{float(r['structure.fe.layers[0].thickness'])}"] = d
    return runs


def names():
    """Every run name: this script's own runs and the sweeps' cases."""
    own = [n[:-len(".meta.json")] for n in os.listdir(OUT) if n.endswith(".meta.json")] \
        if os.path.isdir(OUT) else []
    return sorted(set(own) | set(sweep_runs()))


def run_dir(name):
    return sweep_runs().get(name) or os.path.join(OUT, name)


def pole_gap(name):
    """z_north - z_south at the last valid state (how far the projection of z_c reaches)."""
    path = os.path.join(run_dir(name), "history.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        head = f.readline().strip().split(",")
        last = None
        for line in f:
            last = line
    if last is None:
        return None
    v = [float(x) for x in last.strip().split(",")]
    return v[head.index("z_north")] - v[head.index("z_south")]


def load(name):
    """A run's meta: this script's own, or one made from a sweep case's record and history."""
    meta = os.path.join(OUT, name) + ".meta.json"
    if os.path.exists(meta):
        return json.load(open(meta))
    d = sweep_runs().get(name)
    if d is None or not os.path.exists(d + ".json"):
        return None
    rec = json.load(open(d + ".json"))
    m = {"name": name, "rc": rec["exit_code"], "wall": rec["wall_s"], "stderr": rec["stderr_tail"],
         "summary": rec.get("summary") or {}}
    hist = os.path.join(d, "history.csv")
    if os.path.exists(hist):
        m.update(history_stats(hist, []))
    return m


def fmt(x, f="{:.5f}"):
    return "-" if x is None else f.format(x)


def outcome(m):
    s = m.get("summary", {})
    if m["rc"] == 0 and (s.get("collapse_time") or 0.0) < 1e-2:
        return f"spurious 'poles met' at t = {s.get('collapse_time'):.2e} (step {s.get('steps')}): blown up"
    if m["rc"] == 0:
        return "completed (" + s.get("end_reason", "") + ")"
    why = s.get("end_reason", "")
    if "bubble surface invalid" in why:
        return f"exit {m['rc']}: {why.split(': ')[-1]} at t = {m.get('t_last', 0.0):.4f}"
    if s:
        return f"stopped, exit {m['rc']}: {why}"
    return f"failed, exit {m['rc']}: {m['stderr'][-200:]}"


def cell(m):
    s = m.get("summary", {})
    if stable(m):
        return f"ok, z_c {s['collapse_height']:.4f}"
    if m["rc"] == 0:
        return f"blown up: spurious 'poles met' at step {s.get('steps')} (exit 0)"
    why = s.get("end_reason", "")
    kind = "instability" if "coupling instability" in why else ("surface: " + why.split(": ")[-1])
    return f"{kind} at t = {m.get('t_last', 0.0):.3g} (step {s.get('steps')})"


def explicit_matrix():
    """B as one table: M* rows, scheme columns."""
    var = explicit_variants()
    ms_all = sorted({float(n.split("_M")[1]) for n in names() for k, *_ in var
                     if n.startswith(f"sphere_{k}_M")}, reverse=True)
    lam = float(os.environ.get("LAMBDA226", "0.8091"))
    print("| M* | lambda | " + " | ".join(v[1] for v in var) + " |")
    print("|---|---|" + "---|" * len(var))
    for ms in ms_all:
        cells = []
        for key, *_ in var:
            m = load(f"sphere_{key}_M{ms:g}")
            cells.append(cell(m) if m else "")
        print(f"| {ms:g} | {lam * 226 / ms:.3f} | " + " | ".join(cells) + " |")


def bbar_table(z0=1.43):
    """Full integration against B-bar along one standoff."""
    print("| t_r | M* | z_c full | z_c B-bar | difference | t_c full / B-bar | peak vn axis full / B-bar | "
          "peak un axis full / B-bar |")
    print("|---|---|---|---|---|---|---|---|")
    for tr in SHIMA_TR:
        f, b = load(f"shima_full_z{z0}_tr{tr}"), load(f"shima_bbar_z{z0}_tr{tr}")
        if not f or not b:
            continue
        sf, sb = f.get("summary", {}), b.get("summary", {})
        zf, zb = sf.get("collapse_height"), sb.get("collapse_height")
        pf = "*" if sf.get("collapse_projected") else ""
        pb = "*" if sb.get("collapse_projected") else ""
        d = f"{zb - zf:+.5f}" if zf is not None and zb is not None else "-"
        print(f"| {tr:g} | {mstar_shima(tr):.3f} | {fmt(zf)}{pf} | {fmt(zb)}{pb} | {d} | "
              f"{fmt(sf.get('collapse_time'))} / {fmt(sb.get('collapse_time'))} | "
              f"{fmt(sf.get('structure_peak_vn_north'), '{:.4f}')} / {fmt(sb.get('structure_peak_vn_north'), '{:.4f}')} | "
              f"{fmt(sf.get('structure_peak_un_north'), '{:.4f}')} / {fmt(sb.get('structure_peak_un_north'), '{:.4f}')} |")


def sphere_runs(variants):
    """The runs of each of `variants` that have a meta, by variant, largest M* first:
    (key, label, M*, meta, summary)."""
    for key, label, _, _ in variants:
        ms_all = sorted({float(n.split("_M")[1]) for n in names() if n.startswith(f"sphere_{key}_M")},
                        reverse=True)
        for ms in ms_all:
            m = load(f"sphere_{key}_M{ms:g}")
            if m:
                yield key, label, ms, m, m.get("summary", {})


def tables():
    explicit_matrix()
    print("## B explicit\n")
    print("| scheme | M* | outcome | steps | z_c | t_c | wall s |")
    print("|---|---|---|---|---|---|---|")
    for _, label, ms, m, s in sphere_runs(explicit_variants()):
        print(f"| {label} | {ms:g} | {outcome(m)} | {s.get('steps', '-')} | "
              f"{fmt(s.get('collapse_height')) if m['rc'] == 0 else '-'} | "
              f"{fmt(s.get('collapse_time')) if m['rc'] == 0 else '-'} | {m['wall']:.1f} |")
    print("\n## C implicit\n")
    print("| scheme | M* | outcome | it/step mean / max | unconverged steps | z_c | last pole gap | t_c | peak vn / un north | wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for key, label, ms, m, s in sphere_runs(implicit_variants()):
        print(f"| {label} | {ms:g} | {outcome(m)} | {fmt(s.get('mean_iterations_per_step'), '{:.2f}')} / "
              f"{s.get('max_iterations_per_step', '-')} | {m.get('unconverged_steps', '-')} | "
              f"{fmt(s.get('collapse_height'))}{' (proj.)' if s.get('collapse_projected') else ''} | "
              f"{fmt(pole_gap(f'sphere_{key}_M{ms:g}'), '{:.3f}') if s.get('collapse_projected') else '-'} | "
              f"{fmt(s.get('collapse_time'))} | {fmt(s.get('structure_peak_vn_north'), '{:.4f}')} / "
              f"{fmt(s.get('structure_peak_un_north'), '{:.4f}')} | {m['wall']:.1f} |")
    print("\n## D shima\n")
    print("| integration | Z0 | t_r | M* | outcome | z_c | last pole gap | t_c | it/step mean / max | unconv. | peak vn / un axis | wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for n in (n for n in names() if n.startswith("shima_")):
        m = load(n)
        if not m:
            continue
        s = m.get("summary", {})
        parts = n.split("_")
        if parts[1] == "rigid":
            z0 = parts[2][1:]
            print(f"| rigid wall | {z0} | - | inf | {outcome(m)} | {fmt(s.get('collapse_height'))} | "
                  f"{fmt(pole_gap(n), '{:.3f}')} | "
                  f"{fmt(s.get('collapse_time'))} | - | - | - | {m['wall']:.1f} |")
            continue
        integ, z0, tr = parts[1], parts[2][1:], float(parts[3][2:])
        print(f"| {integ} | {z0} | {tr:g} | {mstar_shima(tr):.3f} | {outcome(m)} | "
              f"{fmt(s.get('collapse_height'))}{' (proj.)' if s.get('collapse_projected') else ''} | "
              f"{fmt(pole_gap(n), '{:.3f}')} | "
              f"{fmt(s.get('collapse_time'))} | {fmt(s.get('mean_iterations_per_step'), '{:.2f}')} / "
              f"{s.get('max_iterations_per_step', '-')} | {m.get('unconverged_steps', '-')} | "
              f"{fmt(s.get('structure_peak_vn_north'), '{:.4f}')} / {fmt(s.get('structure_peak_un_north'), '{:.4f}')} | "
              f"{m['wall']:.1f} |")


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else "tables"
    if what == "explicit":
        explicit()
    elif what == "bisect":
        bisect()
    elif what == "implicit":
        implicit([float(x) for x in sys.argv[2].split(",")] if len(sys.argv) > 2 else None)
    elif what == "shima":
        z0s = [float(x) for x in sys.argv[2].split(",")] if len(sys.argv) > 2 and sys.argv[2] else None
        trs = [float(x) for x in sys.argv[3].split(",")] if len(sys.argv) > 3 and sys.argv[3] else None
        integ = sys.argv[4] if len(sys.argv) > 4 else "full"
        shima(z0s, trs, integ)
    elif what == "rigid":
        for z0 in SHIMA_Z0:
            rigid_shima(z0)
    elif what == "bbar_table":
        bbar_table()
    elif what == "matrix":
        explicit_matrix()
    else:
        tables()
