#!/usr/bin/env python3
"""Compare the history.csv (and summary.json) of two runs of the same scene column by column.

Prints, per column, the largest difference relative to the column's largest magnitude, and the
summary fields that differ beyond 1e-9 relative. Used to show that a speed change left the
results unchanged to the printed digits (docs/PERFORMANCE.md).
Usage: scripts/compare_histories.py OLD_DIR NEW_DIR [OLD_DIR2 NEW_DIR2 ...]
"""
import csv
import json
import sys


def load(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(v) if v not in ("", "nan") else float("nan") for v in r] for r in rows[1:]]


def compare(old, new):
    ho, ro = load(f"{old}/history.csv")
    hn, rn = load(f"{new}/history.csv")
    out = [f"{new}: {len(ro)} / {len(rn)} rows (old / new)"]
    n = min(len(ro), len(rn))
    worst = []
    for j, name in enumerate(ho):
        if name not in hn or name in ("wall_time",):
            continue
        k = hn.index(name)
        scale = max((abs(r[j]) for r in ro[:n] if r[j] == r[j]), default=0.0) or 1.0
        d = max((abs(ro[i][j] - rn[i][k]) for i in range(n) if ro[i][j] == ro[i][j]), default=0.0)
        worst.append((d / scale, name))
    worst.sort(reverse=True)
    out.append("  largest column differences (relative to the column's max): " + ", ".join(f"{c} {d:.1e}" for d, c in worst[:4]))
    so = json.load(open(f"{old}/summary.json"))
    sn = json.load(open(f"{new}/summary.json"))
    diffs = []
    for key, v in so.items():
        if isinstance(v, float) and isinstance(sn.get(key), float) and "wall" not in key and "per_second" not in key:
            rel = abs(v - sn[key]) / max(abs(v), 1e-300)
            if rel > 1e-9:
                diffs.append(f"{key} {v:.8g} -> {sn[key]:.8g}")
        elif key in ("end_reason", "steps") and sn.get(key) != v:
            diffs.append(f"{key} {v} -> {sn.get(key)}")
    out.append("  summary differences > 1e-9: " + ("; ".join(diffs) if diffs else "none"))
    return "\n".join(out)


if __name__ == "__main__":
    a = sys.argv[1:]
    if not a or len(a) % 2 or a[0] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if a and a[0] in ("-h", "--help") else 2)
    for i in range(0, len(a), 2):
        print(compare(a[i], a[i + 1]))
