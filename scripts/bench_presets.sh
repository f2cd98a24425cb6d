#!/usr/bin/env bash
# The presets' cost on one scene (docs/ACCURACY.md, "Presets": draft >= 10x cheaper than standard
# with the collapse time within 1 %): the three presets alternated, N rounds, in-process, the median
# whole-command wall time and the median run-loop time (summary.json's wall_time_s), with each
# preset's collapse time and its difference from standard. The machine is shared and noisy: compare
# the ratios of one run.
#
# Usage: scripts/bench_presets.sh [SCENE] [ROUNDS]     (default scenes/rigid_wall.toml, 5)
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-scenes/rigid_wall.toml}
rounds=${2:-5}
exe="${CARGO_TARGET_DIR:-target}/release/bubble-cosim"
[ -x "$exe" ] || cargo build --release --quiet -p master
out=$(mktemp -d)
presets=(draft standard fine)
[ "${SKIP_FINE:-0}" = 1 ] && presets=(draft standard)
for r in $(seq "$rounds"); do
  for p in "${presets[@]}"; do
    t0=$(date +%s.%N)
    "$exe" run "$scene" --in-process --no-plots --preset "$p" --out "$out/$p-$r" >/dev/null 2>&1
    t1=$(date +%s.%N)
    echo "$p $r $t0 $t1" >> "$out/times"
  done
done
python3 - "$out" "$scene" "$rounds" <<'PY'
import json, statistics, sys
from pathlib import Path
out, scene, rounds = Path(sys.argv[1]), sys.argv[2], int(sys.argv[3])
rows = {}
for line in (out / "times").read_text().split("\n"):
    if not line:
        continue
    p, r, t0, t1 = line.split()
    s = json.loads((out / f"{p}-{r}" / "summary.json").read_text())
    rows.setdefault(p, []).append((float(t1) - float(t0), s["wall_time_s"], s.get("collapse_time"), s["steps"]))
print(f"{scene}, {rounds} rounds alternated, in-process:")
print("| preset | steps | whole command s (median) | run loop s (median) | collapse time | vs standard |")
print("|---|---|---|---|---|---|")
std = rows["standard"]
tc_std = std[0][2]
for p, v in rows.items():
    whole = statistics.median(x[0] for x in v)
    loop = statistics.median(x[1] for x in v)
    tc = v[0][2]
    d = f"{(tc - tc_std) / tc_std:+.2e}" if tc is not None and tc_std else "-"
    print(f"| {p} | {v[0][3]} | {whole:.3f} | {loop:.3f} | {tc if tc is None else round(tc, 6)} | {d} |")
w = lambda p, i: statistics.median(x[i] for x in rows[p])
print(f"standard / draft: {w('standard', 0) / w('draft', 0):.1f}x whole command, {w('standard', 1) / w('draft', 1):.1f}x run loop")
PY
rm -rf "$out"
