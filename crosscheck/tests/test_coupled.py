"""The Python master (crosscheck/coupled.py, fmpy's FMU2Slave) against the Rust master on the same
packed FMUs: histories of z_north, z_south and the structure's north-pole velocity equal to 1e-9
relative (the Rust history is written with 13 significant digits), and the same end time. On a
mismatch the first differing step is reported with the variable and both values."""
import csv
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "crosscheck"))
import coupled  # noqa: E402

# The Python master is the report's staggered scheme (serial_explicit, structure first), so the
# Rust master is run with that scheme rather than its implicit default.
REPORT_SCHEME = "coupling.scheme=serial_explicit"
CASES = {
    # (scene, --set overrides, t_end): membrane_dz at the report's discretisation to the collapse,
    # compliant_sphere (M* = 226) coarsened to 16 bubble panels and t_end = 0.6 for CI time.
    "membrane_dz": ("scenes/membrane_dz.toml", [REPORT_SCHEME], 1.5),
    "membrane_dz_membrane": ("scenes/membrane_dz.toml", [REPORT_SCHEME, "structure.model=membrane"], 1.5),
    "compliant_sphere_coarse": ("scenes/compliant_sphere.toml",
                                [REPORT_SCHEME, "bubble.panels=16", "time.t_end=0.6"], 0.6),
}


def first_difference(rust, py, rel=1e-9):
    if len(rust) != len(py):
        return f"{len(rust)} Rust rows against {len(py)} Python rows"
    for i, (a, b) in enumerate(zip(rust, py)):
        for k in ("t", "z_north", "z_south", "structure_vn_north"):
            x, y = float(a[k]), float(b[k])
            if abs(x - y) > rel * max(abs(x), abs(y), 1e-12):
                return f"step {i}: {k} Rust {x!r} Python {y!r}"
    return None


@pytest.mark.parametrize("case", sorted(CASES))
def test_python_master_reproduces_the_rust_master(case, tmp_path):
    scene, sets, t_end = CASES[case]
    args = [a for s in sets for a in ("--set", s)]
    exe = os.environ.get("BCOSIM_EXE", str(ROOT / "target" / "release" / "bubble-cosim"))
    subprocess.run([exe, "pack", scene, *args, "--out", str(tmp_path / "fmus")], cwd=ROOT, check=True,
                   capture_output=True)
    r = subprocess.run([exe, "run", scene, *args, "--fmus", str(tmp_path / "fmus"), "--no-plots", "--out",
                        str(tmp_path / "rust")], cwd=ROOT, capture_output=True)
    # 3: the bubble surface became invalid just before the poles met (membrane model): both
    # masters must then stop at the same step.
    assert r.returncode in (0, 3), r.stderr.decode()
    rust = list(csv.DictReader(open(tmp_path / "rust" / "history.csv")))
    py = [dict(zip(("t", "z_north", "z_south", "structure_vn_north"), map(repr, r)))
          for r in coupled.run(tmp_path / "fmus", t_end)]
    assert len(rust) > 50
    diff = first_difference(rust, py)
    assert diff is None, diff
