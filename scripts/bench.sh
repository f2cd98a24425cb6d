#!/usr/bin/env bash
# Every speed figure of docs/PERFORMANCE.md in one run: the criterion benchmarks of the kernels
# (new against the method they replaced, in the same run), the assembly and the dense LU, the
# whole-run medians through the FMUs, the implicit run, the FMI overhead ratio and the
# speed-at-equal-accuracy table. The machine is shared and noisy: compare ratios taken in one run.
#
# Usage: scripts/bench.sh [--quick]      (--quick: 3 whole runs instead of 5, no explosion rows)
#        BASE=/path/to/old/bubble-cosim scripts/bench.sh   (old and new whole runs alternated,
#        in-process: an old binary alone cannot pack FMUs of its own)
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0; [ "${1:-}" = "--quick" ] && quick=1
runs=$([ $quick = 1 ] && echo 3 || echo 5)
target_dir="${CARGO_TARGET_DIR:-target}"
exe="$target_dir/release/bubble-cosim"
cargo build --release --quiet --workspace
out=$(mktemp -d)
# criterion prints "name  time: [lo median hi]", the name on the line before when it is long
criterion_medians() {
  # a "change:" line without values announces a second "time:" line of percentages: skip that
  awk '/change:/ { if (index($0, "[") == 0) skip = 1; next }
       /time:/ { if (skip) { skip = 0; next } if ($1 != "time:") name = $1; i = index($0, "["); split(substr($0, i + 1), v, " ");
                 printf "%-32s %s %s\n", name, v[3], v[4]; next }
       NF == 1 { name = $1 }'
}

echo "== (K, E) pair and ring kernel pair, ns per element (criterion)"
cargo bench --quiet -p fluid --bench kernels -- --noplot 2>/dev/null | criterion_medians
echo "   (per element = the printed time / 1024)"

echo "== one assembly + LU + solve, free-field sphere, and the dense LU alone (criterion)"
cargo bench --quiet -p fluid --bench assembly -- --noplot 2>/dev/null | criterion_medians

# wall time of a whole command, in seconds
wall() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null 2>&1 || true; t1=$(date +%s.%N); python3 -c "import sys; print(f'{float(sys.argv[2]) - float(sys.argv[1]):.3f}')" "$t0" "$t1"; }
median() { python3 -c "import statistics,sys; print(f'{statistics.median(map(float, sys.argv[1:])):.3f}')" "$@"; }

whole() { # label, then the run arguments
  local label=$1; shift
  local new=() loc=() old=()
  # the first run packs the FMU libraries if the build is newer: not timed
  "$exe" run "$@" --no-plots --out "$out/warm" >/dev/null 2>&1 || true
  for i in $(seq "$runs"); do
    new+=("$(wall "$exe" run "$@" --no-plots --out "$out/new_$i")")
    if [ -n "${BASE:-}" ]; then
      loc+=("$(wall "$exe" run "$@" --in-process --no-plots --out "$out/loc_$i")")
      old+=("$(wall "$BASE" run "$@" --in-process --no-plots --out "$out/old_$i")")
    fi
  done
  local steps; steps=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['steps'])" "$out/new_1/summary.json")
  echo "$label: through the FMUs, median of $runs: $(median "${new[@]}") s ($steps steps; runs: ${new[*]})"
  if [ -n "${BASE:-}" ]; then
    local mn mo; mn=$(median "${loc[@]}"); mo=$(median "${old[@]}")
    echo "   in-process, alternated with BASE: new $mn s, old $mo s, old/new $(python3 -c "import sys; print(f'{float(sys.argv[1]) / float(sys.argv[2]):.1f}')" "$mo" "$mn")"
    python3 scripts/compare_histories.py "$out/old_1" "$out/loc_1" | sed 's/^/   /'
  fi
}

echo "== whole runs through the FMUs (bubble-cosim run, wall clock of the command)"
whole "compliant_sphere (the default coupling: serial implicit iqn_jacobian)" scenes/compliant_sphere.toml
whole "compliant_sphere (the report's explicit scheme)" scenes/compliant_sphere.toml \
  --set coupling.scheme=serial_explicit
whole "compliant_sphere M* = 56, serial implicit IQN-ILS" scenes/compliant_sphere.toml \
  --set structure.fe.mass_ratio=56 --set coupling.scheme=serial_implicit --set coupling.acceleration=iqn_ils
whole "rigid_wall (image, 30 panels)" scenes/rigid_wall.toml

echo "== FMI overhead (FMUs against in-process, alternated)"
scripts/bench_fmi_overhead.sh scenes/compliant_sphere.toml 3 | tail -2

echo "== speed at equal accuracy: Rayleigh collapse and explosion period (in-process, one thread)"
if [ $quick = 1 ]; then
  cargo run --release --quiet -p fluid --example speed_accuracy -- rayleigh
else
  cargo run --release --quiet -p fluid --example speed_accuracy
fi
rm -rf "$out"
