#!/usr/bin/env bash
# Fresh machine to first result: install what is missing, build in release, and run the default
# scene (an explosion bubble next to a compliant spherical shell, M* = 226) through the FMUs.
# Writes out/compliant_sphere/: summary.json, history.csv, profiles.csv, *.png, fmus/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cargo build --release --workspace
target_dir="${CARGO_TARGET_DIR:-target}"
"$target_dir/release/bubble-cosim" run "${1:-scenes/compliant_sphere.toml}" "${@:2}"
