#!/usr/bin/env bash
# The FMU shared libraries export the fmi2* and fmi3* functions and nothing else (one library serves
# both standards; crates/fmi2_slave/exports.map,
# linked by each FMU crate's build.rs) and carry no symbol table in release builds: fails, naming
# the library and the symbol, on any other dynamic symbol or a .symtab section.
# Usage: scripts/check_fmu_exports.sh [DIR]  (default: target/release, or $CARGO_TARGET_DIR/release)
set -euo pipefail
cd "$(dirname "$0")/.."
dir="${1:-${CARGO_TARGET_DIR:-target}/release}"
status=0
found=0
for lib in "$dir"/libfluid_fmu.so "$dir"/libstructure_fmu.so "$dir"/libmembrane_fmu.so; do
  [ -f "$lib" ] || { echo "check_fmu_exports: $lib missing (cargo build --release first)" >&2; status=1; continue; }
  found=$((found + 1))
  others=$(nm -D --defined-only "$lib" | awk '{print $NF}' | grep -v '^fmi[23]' || true)
  if [ -n "$others" ]; then
    echo "check_fmu_exports: $lib exports more than the fmi2* and fmi3* functions:" >&2
    echo "$others" | sed 's/^/  /' >&2
    status=1
  fi
  n=$(nm -D --defined-only "$lib" | awk '{print $NF}' | grep -c '^fmi2' || true)
  if [ "$n" -ne 44 ]; then
    echo "check_fmu_exports: $lib exports $n fmi2* functions, expected 44 (the 34 common and Co-Simulation functions, the 10 of Model Exchange)" >&2
    status=1
  fi
  n3=$(nm -D --defined-only "$lib" | awk '{print $NF}' | grep -c '^fmi3' || true)
  if [ "$n3" -ne 75 ]; then
    echo "check_fmu_exports: $lib exports $n3 fmi3* functions, expected the 75 of FMI 3.0" >&2
    status=1
  fi
  if [ "${CARGO_PROFILE_RELEASE_STRIP:-}" != none ] && readelf -S "$lib" | grep -q '\.symtab'; then
    echo "check_fmu_exports: $lib still has a symbol table (.symtab)" >&2
    status=1
  fi
done
[ "$status" -eq 0 ] && echo "check_fmu_exports: $found libraries export only their fmi2* (44) and fmi3* (75) functions, stripped"
exit "$status"
