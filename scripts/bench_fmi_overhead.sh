#!/usr/bin/env bash
# FMI overhead as a ratio measured in one run: the same scene through the packed FMUs and
# in-process, alternating, N times each; prints the wall times and the ratio of the medians.
# Usage: scripts/bench_fmi_overhead.sh [SCENE] [N] [--set k=v ...]
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-scenes/membrane_dz.toml}; n=${2:-5}; shift $(( $# >= 2 ? 2 : $# ))
exe="${CARGO_TARGET_DIR:-target}/release/bubble-cosim"
out=$(mktemp -d)
"$exe" pack "$scene" "$@" --out "$out/fmus" >/dev/null
wall() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['wall_time_s'])" "$1/summary.json"; }
fmu=(); loc=()
for i in $(seq "$n"); do
  "$exe" run "$scene" "$@" --fmus "$out/fmus" --no-plots --out "$out/f$i" >/dev/null
  "$exe" run "$scene" "$@" --in-process --no-plots --out "$out/l$i" >/dev/null
  fmu+=("$(wall "$out/f$i")"); loc+=("$(wall "$out/l$i")")
done
python3 - "${fmu[*]}" "${loc[*]}" <<'PY'
import statistics, sys
f = [float(x) for x in sys.argv[1].split()]; l = [float(x) for x in sys.argv[2].split()]
print("fmu wall times (s):       ", " ".join(f"{x:.3f}" for x in f))
print("in-process wall times (s):", " ".join(f"{x:.3f}" for x in l))
print(f"ratio of medians fmu / in-process: {statistics.median(f) / statistics.median(l):.4f}")
PY
cmp -s "$out/f1/history.csv" "$out/l1/history.csv" && echo "histories identical: yes" || echo "histories identical: NO"
