"""The Dask sweep runner (python/bubble_cosim) against `bubble-cosim sweep`: the same 4-case sweep
file run locally with 2 jobs and on a dask LocalCluster with 2 workers gives the same sweep.csv case
by case (every column but the wall time, which is measured)."""
import csv
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXE = os.environ.get("BCOSIM_EXE", str(ROOT / "target" / "release" / "bubble-cosim"))


def table(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {r["case"]: {k: v for k, v in r.items() if k != "wall_time_s"} for r in rows}


def test_dask_and_local_sweeps_agree_case_by_case(tmp_path):
    sweep = tmp_path / "sweep.toml"
    sweep.write_text(f"""[sweep]
name = "dask_check"
scene = "{ROOT / 'scenes' / 'rigid_wall.toml'}"
[set]
"bubble.panels" = 12
"time.t_end" = 0.5
[[axis]]
key = "bubble.z0"
values = [1.5, 2.0]
[[axis]]
key = "gas.p_g0"
geomspace = {{ start = 1.0, stop = 4.0, num = 2 }}
""")
    local, dask = tmp_path / "local", tmp_path / "dask"
    r = subprocess.run([EXE, "sweep", str(sweep), "--jobs", "2", "--out", str(local)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    r = subprocess.run([sys.executable, "-m", "bubble_cosim", "sweep", str(sweep), "--jobs", "2",
                        "--out", str(dask), "--exe", EXE], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert "4 to run on dask" in r.stderr
    a, b = table(local / "sweep.csv"), table(dask / "sweep.csv")
    assert len(a) == 4
    assert a == b
    assert all(row["exit_code"] in ("0", "3") for row in a.values())
    # resumed on dask: nothing left to run
    r = subprocess.run([sys.executable, "-m", "bubble_cosim", "sweep", str(sweep), "--out", str(dask),
                        "--exe", EXE], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0 and "4 already run, 0 to run" in r.stderr, r.stderr
