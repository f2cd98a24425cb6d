#!/usr/bin/env bash
# The whole test suite, as CI runs it: formatting, lints, docs, Rust tests, then fmpy cross-checks
# of the packed FMUs. Works on a fresh machine (runs scripts/setup.sh first).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy (-D warnings)"
cargo clippy --workspace --all-targets -- -D warnings
echo "== cargo doc (warnings denied)"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --quiet
echo "== release builds of the FMU libraries"
cargo build --release --quiet --workspace
echo "== cargo nextest"
cargo nextest run --workspace --no-fail-fast
echo "== fmpy cross-checks"
mkdir -p out/test_fmus
cargo run --release --quiet -p fmi_host --bin pack_oscillator -- out/test_fmus
crosscheck/.venv/bin/python -m pytest -q crosscheck/tests
