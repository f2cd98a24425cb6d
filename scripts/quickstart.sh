#!/usr/bin/env bash
# Fresh machine to first result, and the same command in the release bundle.
#   scripts/quickstart.sh [SCENE.toml] [bubble-cosim run options...]
# In the source tree: install what is missing (scripts/setup.sh), build the CLI and the FMU
# libraries in release once, and run the default scene (an explosion bubble next to a compliant
# spherical shell, M* = 226) through the FMUs. In the unpacked release bundle (bin/bubble-cosim,
# no Cargo.toml): run it with the bundle's prebuilt binaries, nothing installed or built.
# Writes out/compliant_sphere/: summary.json, history.csv, profiles.csv, *.png, fmus/.
set -euo pipefail
cd "$(dirname "$0")/.."
scene="${1:-scenes/compliant_sphere.toml}"
if [ -x bin/bubble-cosim ] && [ ! -f Cargo.toml ]; then
  exec bin/bubble-cosim run "$scene" "${@:2}"
fi
scripts/setup.sh
# the CLI and the three FMU libraries, in one cargo invocation (one feature set); the test and
# benchmark crates are not needed to run
cargo build --release -p master -p fluid_fmu -p structure_fmu -p membrane_fmu
target_dir="${CARGO_TARGET_DIR:-target}"
"$target_dir/release/bubble-cosim" run "$scene" "${@:2}"
