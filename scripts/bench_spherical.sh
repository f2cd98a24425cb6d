#!/usr/bin/env bash
# The reduced model's cost as ratios taken in one alternated run (docs/PERFORMANCE.md, "The
# spherical model at its real cost"): compliant_sphere with fluid.model = spherical and with the
# boundary elements, each through its packed FMUs and in-process, one assembly thread, N rounds
# (default 3); prints the medians of wall_time_s (summary.json: initialisation and run, not the
# loading of the FMUs), the BEM / spherical ratio in-process and the FMU / in-process ratio of
# each model. With BASE=/path/to/old/bubble-cosim (its FMU libraries beside it) the old binary
# runs in the same rounds, alternated with the new one.
# Usage: scripts/bench_spherical.sh [N] [SCENE]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-3}; scene=${2:-scenes/compliant_sphere.toml}
export BUBBLE_COSIM_THREADS=1
exe="${CARGO_TARGET_DIR:-target}/release/bubble-cosim"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
bins=(new); [ -n "${BASE:-}" ] && bins=(old new)
bin() { if [ "$1" = old ]; then echo "$BASE"; else echo "$exe"; fi; }
libs() { if [ "$1" = old ]; then dirname "$BASE"; else dirname "$exe"; fi; }
models=(spherical boundary_element)
for b in "${bins[@]}"; do
  for m in "${models[@]}"; do
    BUBBLE_COSIM_LIB_DIR=$(libs "$b") "$(bin "$b")" pack "$scene" --set fluid.model="$m" \
      --out "$out/fmus_${b}_$m" >/dev/null
  done
done
wall() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['wall_time_s'])" "$1/summary.json"; }
for i in $(seq "$n"); do
  for b in "${bins[@]}"; do
    for m in "${models[@]}"; do
      "$(bin "$b")" run "$scene" --set fluid.model="$m" --fmus "$out/fmus_${b}_$m" --no-plots \
        --out "$out/${b}_${m}_fmu_$i" >/dev/null
      "$(bin "$b")" run "$scene" --set fluid.model="$m" --in-process --no-plots \
        --out "$out/${b}_${m}_inp_$i" >/dev/null
      echo "$b $m fmu $(wall "$out/${b}_${m}_fmu_$i")" >>"$out/times"
      echo "$b $m inp $(wall "$out/${b}_${m}_inp_$i")" >>"$out/times"
    done
  done
done
python3 - "$out/times" <<'PY'
import collections, statistics, sys
t = collections.defaultdict(list)
for line in open(sys.argv[1]):
    b, m, path, x = line.split()
    t[(b, m, path)].append(float(x))
med = {k: statistics.median(v) for k, v in t.items()}
for b in sorted({k[0] for k in t}, reverse=True):
    for m in ("spherical", "boundary_element"):
        f, l = med[(b, m, "fmu")], med[(b, m, "inp")]
        runs = " ".join(f"{x:.3f}" for x in t[(b, m, "fmu")]) + " / " + " ".join(f"{x:.3f}" for x in t[(b, m, "inp")])
        print(f"{b} {m:16} fmu {f:.3f} s  in-process {l:.3f} s  fmu/in-process {f / l:.3f}  (runs {runs})")
    print(f"{b} in-process boundary_element / spherical: {med[(b, 'boundary_element', 'inp')] / med[(b, 'spherical', 'inp')]:.1f}x")
PY
for m in "${models[@]}"; do
  cmp -s "$out/new_${m}_fmu_1/history.csv" "$out/new_${m}_inp_1/history.csv" \
    && echo "$m: FMU and in-process histories identical" || echo "$m: FMU and in-process histories DIFFER"
  if [ -n "${BASE:-}" ]; then
    cmp -s "$out/old_${m}_inp_1/history.csv" "$out/new_${m}_inp_1/history.csv" \
      && echo "$m: old and new histories identical" || echo "$m: old and new histories DIFFER"
  fi
done
