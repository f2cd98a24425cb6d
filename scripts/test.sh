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

section "doc references resolve inside the repository (scripts/check_doc_links.py)"
python3 scripts/check_doc_links.py
section "cargo fmt --check"
cargo fmt --all -- --check
section "cargo clippy (-D warnings)"
cargo clippy --workspace --all-targets -- -D warnings
section "cargo doc (warnings denied)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet
# One build profile for the product and the tests: the test binaries are built with the release
# profile, so they share every dependency and library artefact with the FMU libraries and the CLI
# (a separate test profile was a second full compilation of the workspace and its dependencies)
section "release build: the FMU libraries, the CLI and the test binaries (one profile)"
cargo build --release --quiet --workspace
cargo test --release --quiet --workspace --no-run
section "portable builds of the shipped binaries (glibc <= 2.17, scripts/portable.sh)"
portable=$(scripts/portable.sh)
scripts/check_fmu_exports.sh "$portable"
section "the FMU libraries export only fmi2* and fmi3* functions, stripped"
scripts/check_fmu_exports.sh
section "cargo nextest"
cargo nextest run --workspace --profile ci --cargo-profile release
section "packing every scene's FMUs (bubble-cosim pack, from the portable libraries)"
export BUBBLE_COSIM_LIB_DIR="$portable"
mkdir -p out/test_fmus out/fmus out/fmus3
cargo run --release --quiet -p fmi_host --bin pack_oscillator -- out/test_fmus
target_dir="${CARGO_TARGET_DIR:-target}"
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
cargo run --release --quiet -p fmi_host --bin pack_benchmarks -- out/bench >/dev/null
"$BCOSIM_EXE" couple scenes/pairs/elastic_tube.toml --fmus out/bench --out out/pairs/elastic_tube
"$BCOSIM_EXE" couple scenes/pairs/two_mass.toml --fmus out/bench --out out/pairs/two_mass \
  --set coupling.scheme=serial_implicit --set coupling.acceleration=iqn_ils --set coupling.interpolation=1
section "FMI Cross-Check layout (bubble-cosim crosscheck-layout, fmpy's vendor-repository validator)"
"$BCOSIM_EXE" crosscheck-layout out/xcheck >/dev/null
crosscheck/.venv/bin/python -m fmpy.cross_check.validate_vendor_repo out/xcheck
export BCOSIM_XCHECK="$PWD/out/xcheck"
section "fmpy cross-checks"
PYTHONPATH="$PWD/python" crosscheck/.venv/bin/python -m pytest -q crosscheck/tests
section "the release bundle, unpacked outside the checkout (scripts/dist.sh, scripts/test_dist.sh)"
scripts/test_dist.sh "$(scripts/dist.sh)"
section "the Python wheel in a fresh venv (scripts/wheel.sh, scripts/test_wheel.sh)"
scripts/test_wheel.sh "$(scripts/wheel.sh | tail -1)"
echo "== section times"
report_times
