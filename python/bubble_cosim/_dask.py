"""Run a bubble-cosim sweep file on a Dask cluster.

    python -m bubble_cosim sweep SWEEP.toml [--scheduler tcp://host:8786] [--jobs N] [--out DIR]

The plan (cases, ids, run arguments) comes from `bubble-cosim sweep SWEEP.toml --plan`, so every
case is validated before any runs, exactly as the local `bubble-cosim sweep` does. One Dask task per
case not yet run runs `bubble-cosim run` on a worker and returns the case's record (exit code, wall
time, summary.json, the end of stderr); the client writes the record into OUT/cases/<id>.json and,
at the end, `bubble-cosim sweep SWEEP.toml --gather` writes sweep.csv and the plots from the records:
the same writer as the local sweep, so the two tables agree case by case (wall times aside).

Workers need the bubble-cosim binary and the scenes at the same paths as the client (a shared
filesystem, or the same installed package on every machine); the run folders land in OUT/cases/<id>/ on the
worker's filesystem, while the records travel back through Dask, so sweep.csv is complete even
when the workers do not share OUT. Without --scheduler a LocalCluster of --jobs single-threaded
workers is started (fmpy's Dask examples use the same pattern: one task per parameter set,
gathered on the client).
"""
import argparse
import json
import os
import subprocess
import sys
import time

EXIT_SCENE = 2


def default_exe():
    from . import _paths

    try:
        return _paths.exe()
    except FileNotFoundError:
        return _paths.EXE_NAME


TIMED_OUT = 124  # master::sweep::TIMED_OUT


def run_case(case, exe, scene, out, threads, timeout_s=None):
    """One case on a worker: `bubble-cosim run` into OUT/cases/<id>/; returns its record (the
    schema of master::sweep::Record)."""
    d = os.path.join(out, "cases", case["id"])
    env = dict(os.environ, BUBBLE_COSIM_THREADS=str(threads))
    t0 = time.perf_counter()
    try:
        p = subprocess.run([exe, "run", scene, *case["run_args"], "--out", d], env=env,
                           stdin=subprocess.DEVNULL, capture_output=True, text=True,
                           timeout=timeout_s)
        code, err = p.returncode, p.stderr
    except subprocess.TimeoutExpired as e:
        err = e.stderr.decode(errors="replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
        code = TIMED_OUT
        err += f"\nstopped: the case ran longer than sweep.timeout_s = {timeout_s} s"
    except OSError as e:
        code, err = -1, f"could not start {exe}: {e}"
    wall = time.perf_counter() - t0
    try:
        with open(os.path.join(d, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError):
        summary = None
    lines = [l for l in err.splitlines() if l.strip()]
    return {"id": case["id"], "exit_code": code, "wall_s": wall, "summary": summary,
            "stderr_tail": "\n".join(lines[-5:])}


def is_final(code):
    """A run that ended (not interrupted, killed or refused; a case stopped at its time bound too):
    recorded, never run again (as master::sweep::is_final: a refusal, exit 2, is of the case's
    folder or a missing library, both gone on the next run)."""
    return code in (0, 1, 3) or code == TIMED_OUT


def record_path(out, case_id):
    return os.path.join(out, "cases", case_id + ".json")


def write_record(out, rec):
    path = record_path(out, rec["id"])
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + ".tmp")
    with open(tmp, "w") as f:
        json.dump(rec, f, indent=2)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m bubble_cosim sweep", description=__doc__.split("\n")[0])
    ap.add_argument("file", help="the sweep file (same format as `bubble-cosim sweep`)")
    ap.add_argument("--scheduler", help="address of a running dask scheduler (tcp://host:port); "
                    "default: a LocalCluster")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                    help="workers of the LocalCluster (default: cores)")
    ap.add_argument("--threads", type=int, default=1,
                    help="assembly threads per case (BUBBLE_COSIM_THREADS, default 1)")
    ap.add_argument("--out", help="output folder (default out/<sweep name>)")
    ap.add_argument("--exe", default=default_exe(), help="the bubble-cosim binary")
    a = ap.parse_args(argv)

    p = subprocess.run([a.exe, "sweep", a.file, "--plan"], capture_output=True, text=True)
    if p.returncode != 0:
        sys.stderr.write(p.stderr)
        return p.returncode
    plan = json.loads(p.stdout)
    out = os.path.abspath(a.out or os.path.join("out", plan["name"]))
    scene = os.path.abspath(plan["scene"])
    exe = os.path.abspath(a.exe)
    todo = [c for c in plan["cases"] if not os.path.exists(record_path(out, c["id"]))]
    print(f"{plan['name']}: {len(plan['cases'])} cases, {len(plan['cases']) - len(todo)} already run, "
          f"{len(todo)} to run on dask into {out}", file=sys.stderr, flush=True)

    if todo:
        from dask.distributed import Client, LocalCluster, as_completed

        if a.scheduler:
            client = Client(a.scheduler)
            cluster = None
        else:
            cluster = LocalCluster(n_workers=max(1, a.jobs), threads_per_worker=1, processes=True,
                                   dashboard_address=None)
            client = Client(cluster)
        try:
            futures = [client.submit(run_case, c, exe, scene, out, a.threads, plan.get("timeout_s"),
                                     key=f"case-{c['id']}",
                                     pure=False) for c in todo]
            done = failed = 0
            for fut in as_completed(futures):
                try:
                    rec = fut.result()
                except Exception as e:  # a lost worker: recorded as not run (the case runs again)
                    failed += 1
                    print(f"task failed: {e}", file=sys.stderr, flush=True)
                    continue
                if is_final(rec["exit_code"]):
                    write_record(out, rec)
                done += 1
                failed += rec["exit_code"] != 0
                print(f"[{done}/{len(todo)}] case {rec['id']} exit {rec['exit_code']} in "
                      f"{rec['wall_s']:.1f} s", file=sys.stderr, flush=True)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()

    g = subprocess.run([exe, "sweep", a.file, "--gather", "--out", out])
    return g.returncode


if __name__ == "__main__":
    sys.exit(main())
