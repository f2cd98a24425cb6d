#!/usr/bin/env bash
# Every sweep behind docs/REPORT.md, docs/COUPLING.md's series (the default coupling, every
# scheme, the M* series, the first guess, the coupling trade), the Shima study and the Froude
# series, in one command. Each is a `bubble-cosim sweep`, so an interrupted run resumes: the
# cases already run into the same folder are not run again (delete a folder to rerun it). Prints
# the wall time of each sweep and the total, also written to <root>/times.txt. In the bundle
# (bin/bubble-cosim, no Cargo.toml) it uses the bundle's binaries; in the source tree it builds
# the CLI and the FMU libraries in release first (a no-op when they are fresh).
#   scripts/report_studies.sh [--jobs N] [--root DIR] [--only NAME]...
# --jobs: cases at once per sweep (default: the cores); --root: the folders' parent (default
# out/report_studies); --only: a sweep's name (its file stem; repeatable).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc); root=out/report_studies; only=()
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs="$2"; shift 2 ;;
    --root) root="$2"; shift 2 ;;
    --only) only+=("$2"); shift 2 ;;
    *) echo "usage: $0 [--jobs N] [--root DIR] [--only NAME]..." >&2; exit 2 ;;
  esac
done
if [ -x bin/bubble-cosim ] && [ ! -f Cargo.toml ]; then
  exe=bin/bubble-cosim
else
  cargo build --release --quiet -p master -p fluid_fmu -p structure_fmu -p membrane_fmu
  exe="${CARGO_TARGET_DIR:-target}/release/bubble-cosim"
fi
# (file, what it is behind): the order puts the cheap ones first
sweeps=(
  "studies/froude.toml|REPORT, VALIDATION: the Froude series (gravity)"
  "studies/stability/froude.toml|STABILITY: Froude numbers at the extremes"
  "studies/default_coupling.toml|COUPLING: the default coupling against the converged one"
  "studies/default_coupling_mstar.toml|COUPLING: the default coupling at M* = 56 and 10"
  "studies/explicit_margin.toml|REPORT, COUPLING: M* across the explicit limit"
  "studies/explicit_margin_step.toml|REPORT, COUPLING: the step near the explicit limit"
  "studies/every_scheme.toml|COUPLING, VALIDATION: every scheme at M* = 226"
  "studies/coupling_trade/reference.toml|COUPLING: the coupling trade, reference"
  "studies/coupling_trade/explicit.toml|COUPLING: the coupling trade, explicit"
  "studies/coupling_trade/implicit.toml|COUPLING: the coupling trade, implicit"
  "studies/sphere_mstar_implicit.toml|COUPLING: the implicit schemes over M*"
  "studies/sphere_mstar_jacobian.toml|COUPLING: the Jacobian coupling over M*"
  "studies/sphere_mstar_jacobian_e1.toml|COUPLING: the Jacobian coupling, linear first guess"
  "studies/sphere_mstar_first_guess.toml|COUPLING, VALIDATION: the first guess over M*"
  "studies/shima_bbar.toml|REPORT, COUPLING: Shima's B-bar series"
  "studies/shima_zc_mstar.toml|REPORT, COUPLING, VALIDATION: Shima's standoffs x thicknesses"
)
mkdir -p "$root"
times="$root/times.txt"
: > "$times"
start=$SECONDS
status=0
for entry in "${sweeps[@]}"; do
  file=${entry%%|*}; what=${entry#*|}
  name=$(basename "$file" .toml)
  [ "$(dirname "$file")" = studies ] || name="$(basename "$(dirname "$file")")_$name"
  if [ ${#only[@]} -gt 0 ] && [[ ! " ${only[*]} " == *" $name "* ]]; then continue; fi
  t0=$SECONDS
  echo "== $name ($what)"
  if ! "$exe" sweep "$file" --jobs "$jobs" --out "$root/$name"; then
    echo "report_studies: $name did not finish (its cases so far are kept; rerun to resume)" >&2
    status=1
  fi
  printf '%5d s  %s  (%s)\n' $((SECONDS - t0)) "$name" "$what" | tee -a "$times"
done
printf '%5d s  total (--jobs %s)\n' $((SECONDS - start)) "$jobs" | tee -a "$times"
exit $status
