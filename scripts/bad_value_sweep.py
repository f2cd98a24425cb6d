#!/usr/bin/env python3
"""Bad-value sweep of the scene contract (docs/RELIABILITY.md section 5): every numeric key of every
shipped scene (and the defaulted [numerics], [time], [coupling], [output] keys) set to 0, -1,
1e-300, 1e300, nan and inf, through `bubble-cosim check` and `bubble-cosim run --in-process
--set time.max_steps=3`. Every outcome must be exit 0 (accepted and ran), 2 (refused, naming
the key) or 3 (the run stopped early, reason given); never 1, a panic (101) or a hang.

usage: scripts/bad_value_sweep.py [BIN] [SCENE ...]   (BIN default target/release/bubble-cosim)
"""
import collections
import subprocess
import sys
import tempfile
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
VALUES = ["0", "-1", "1e-300", "1e300", "nan", "inf"]
DEFAULTED = [
    "numerics.dphi_max", "numerics.dt_max", "numerics.dt_min_ratio", "numerics.quadrature_tol",
    "numerics.smoothing_interval", "numerics.threads", "time.t_end", "time.max_steps",
    "coupling.relaxation", "coupling.tolerance", "coupling.min_iterations",
    "coupling.max_iterations", "coupling.filter", "output.every", "gravity.froude",
]


def numeric_keys(tree, at=""):
    if isinstance(tree, dict):
        for k, v in tree.items():
            yield from numeric_keys(v, f"{at}.{k}" if at else k)
    elif isinstance(tree, list):
        for i, v in enumerate(tree):
            yield from numeric_keys(v, f"{at}[{i}]")
    elif isinstance(tree, (int, float)) and not isinstance(tree, bool):
        yield at


def main():
    args = sys.argv[1:]
    binary = args.pop(0) if args and not args[0].endswith(".toml") else str(ROOT / "target/release/bubble-cosim")
    scenes = [Path(a) for a in args] or sorted((ROOT / "scenes").glob("*.toml"))
    counts = collections.Counter()
    bad = []
    for scene in scenes:
        tree = tomllib.loads(scene.read_text())
        keys = list(dict.fromkeys(list(numeric_keys(tree)) + DEFAULTED))
        for key in keys:
            for value in VALUES:
                for cmd in ("check", "run"):
                    with tempfile.TemporaryDirectory() as out:
                        argv = [binary, cmd, str(scene), "--set", f"{key}={value}"]
                        if cmd == "run":
                            argv += ["--in-process", "--no-plots", "--set", "time.max_steps=3",
                                     "--out", str(Path(out) / "o")]
                        try:
                            p = subprocess.run(argv, capture_output=True, text=True, timeout=120, cwd=ROOT)
                            rc = p.returncode
                            err = p.stderr.strip().splitlines()[-1:] if p.stderr.strip() else []
                        except subprocess.TimeoutExpired:
                            rc, err = "hang", []
                        wrote = (Path(out) / "o").exists()
                    counts[(cmd, rc)] += 1
                    if rc not in (0, 2, 3) or (rc == 2 and wrote) or (rc == 2 and key.split("[")[0].split(".")[0] not in (err[0] if err else "")):
                        bad.append((scene.name, key, value, cmd, rc, wrote, err))
    for (cmd, rc), n in sorted(counts.items(), key=str):
        print(f"{cmd:5} exit {rc}: {n}")
    for b in bad:
        print("BAD", *b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
