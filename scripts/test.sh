#!/usr/bin/env bash
# The whole test suite, as CI runs it: formatting, lints, docs, Rust tests, then fmpy cross-checks
# of the packed FMUs. Works on a fresh machine (runs scripts/setup.sh first).
set -euo pipefail
cd "$(dirname "$0")/.."
# every section's wall time, printed at the end and kept in out/ci_times.txt (how long CI takes,
# and where, is recorded)
times=()
section_start=$SECONDS
section_name="setup (scripts/setup.sh, cargo-nextest)"
section() {
  times+=("$(printf '%5d s  %s' $((SECONDS - section_start)) "$section_name")")
  section_start=$SECONDS
  section_name="$1"
  echo "== $1"
}
report_times() {
  times+=("$(printf '%5d s  %s' $((SECONDS - section_start)) "$section_name")")
  mkdir -p out
  { printf '%s\n' "${times[@]}"; printf '%5d s  total\n' "$SECONDS"; } | tee out/ci_times.txt
}
scripts/setup.sh
# the test runner is needed by the tests only (not by the quickstart)
command -v cargo-nextest >/dev/null 2>&1 || cargo install --locked cargo-nextest
# every cargo command below builds for old Linux (zig as linker and C compiler, in
# target/portable/): the tests run the binaries that are shipped, and the workspace is compiled
# once, not once for the tests and again for the shipped binaries
. scripts/portable_env.sh

section "doc references resolve inside the repository (scripts/check_doc_links.py)"
python3 scripts/check_doc_links.py
section "cargo fmt --check"
cargo fmt --all -- --check
section "cargo clippy (-D warnings)"
cargo clippy --workspace --all-targets -- -D warnings
section "cargo doc (warnings denied)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet
# One build for the product and the tests: the test binaries are built with the release profile
# and the portable linker, so they share every dependency and library artefact with the FMU
# libraries and the CLI that are shipped (a separate test profile, or a separate portable build,
# was another full compilation of the workspace)
section "release build, portable: the FMU libraries, the CLI and the test binaries (one build)"
cargo build --release --quiet --workspace
cargo test --release --quiet --workspace --no-run
section "the shipped binaries need glibc <= 2.17 (scripts/portable.sh, nothing left to build)"
portable=$(scripts/portable.sh)
section "the FMU libraries export only fmi2* and fmi3* functions, stripped"
scripts/check_fmu_exports.sh "$portable"
section "cargo nextest"
cargo nextest run --workspace --profile ci --cargo-profile release
section "packing every scene's FMUs (bubble-cosim pack, from the portable libraries)"
export BUBBLE_COSIM_LIB_DIR="$portable"
mkdir -p out/test_fmus out/fmus out/fmus3
target_dir="${CARGO_TARGET_DIR:-target}"
# the workspace build's own binaries (a `cargo run -p fmi_host` alone would unify the features
# of the dependencies differently and rebuild them)
"$target_dir/release/pack_oscillator" out/test_fmus
export BCOSIM_EXE="$target_dir/release/bubble-cosim"
for s in scenes/*.toml; do
  name=$(basename "$s" .toml)
  "$BCOSIM_EXE" pack "$s" --out "out/fmus/$name" >/dev/null
  "$BCOSIM_EXE" pack "$s" --fmi-version 3 --out "out/fmus3/$name" 2>/dev/null >/dev/null
done
"$BCOSIM_EXE" pack scenes/membrane_dz.toml --set structure.model=membrane --fmi-version 3 --out out/fmus3/membrane_dz 2>/dev/null >/dev/null
"$BCOSIM_EXE" pack scenes/membrane_dz.toml --set structure.model=membrane --out out/fmus/membrane_dz >/dev/null
"$BCOSIM_EXE" pack scenes/compliant_sphere.toml --set fluid.model=spherical --out out/fmus/compliant_sphere_spherical >/dev/null
section "benchmark pairs through their FMUs (bubble-cosim couple)"
"$target_dir/release/pack_benchmarks" out/bench >/dev/null
"$BCOSIM_EXE" couple scenes/pairs/elastic_tube.toml --fmus out/bench --out out/pairs/elastic_tube
"$BCOSIM_EXE" couple scenes/pairs/two_mass.toml --fmus out/bench --out out/pairs/two_mass \
  --set coupling.scheme=serial_implicit --set coupling.acceleration=iqn_ils --set coupling.interpolation=1
section "FMI Cross-Check layout (bubble-cosim crosscheck-layout, fmpy's vendor-repository validator)"
"$BCOSIM_EXE" crosscheck-layout out/xcheck >/dev/null
crosscheck/.venv/bin/python -m fmpy.cross_check.validate_vendor_repo out/xcheck
export BCOSIM_XCHECK="$PWD/out/xcheck"
# The bundle and the wheel run beside the fmpy cross-checks: each is mostly one process at a
# time (pip, a run, a sweep), so together they fill the two cores; the wheel is staged outside the
# checkout (scripts/wheel.sh), which the fmpy tests import from
section "the release bundle and the Python wheel, beside the fmpy cross-checks (logs in out/ci_logs/)"
mkdir -p out/ci_logs
bundle() { local t; t=$(scripts/dist.sh) && scripts/test_dist.sh "$t"; }
wheel() { local t; t=$(scripts/wheel.sh | tail -1) && scripts/test_wheel.sh "$t"; }
beside=(bundle wheel)
pids=()
for job in "${beside[@]}"; do
  ( start=$SECONDS; status=0; "$job" >"out/ci_logs/$job.log" 2>&1 || status=$?
    printf '%5d s  %s (beside the fmpy cross-checks)\n' $((SECONDS - start)) "$job" >"out/ci_logs/$job.time"
    exit $status ) &
  pids+=($!)
done
section "fmpy cross-checks"
pytest_status=0
PYTHONPATH="$PWD/python" crosscheck/.venv/bin/python -m pytest -q crosscheck/tests || pytest_status=$?
section "waiting for the bundle and the wheel"
failed=()
for i in "${!beside[@]}"; do
  job=${beside[$i]}
  if wait "${pids[$i]}"; then result=passed; else result=FAILED; failed+=("$job"); fi
  echo "== $job: $result"
  cat "out/ci_logs/$job.log"
  times+=("$(cat "out/ci_logs/$job.time")")
done
echo "== section times"
report_times
if [ "$pytest_status" -ne 0 ] || [ ${#failed[@]} -gt 0 ]; then
  echo "test.sh: failed: ${failed[*]} $([ "$pytest_status" -ne 0 ] && echo "fmpy cross-checks")" >&2
  exit 1
fi
