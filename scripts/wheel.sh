#!/usr/bin/env bash
# The Python wheel dist/bubble_cosim-<version>-py3-none-manylinux*.whl, built with maturin
# (bindings = "bin": the CLI as the package's executable, python/pyproject.toml): the portable CLI,
# the FMU libraries into <prefix>/lib/bubble-cosim/ (where the CLI looks), and in the package the
# scenes, studies and prebuilt FMUs of every shipped scene.
#   scripts/wheel.sh            prints the path of the wheel
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/crosscheck/.venv/bin:$PATH"
bin_dir=$(scripts/portable.sh)
data=python/bubble_cosim/_data
libs=python/bubble_cosim.data/data/lib/bubble-cosim
rm -rf "$data" python/bubble_cosim.data
mkdir -p "$data/fmus" "$libs" dist
for k in fluid_fmu structure_fmu membrane_fmu; do cp "$bin_dir/lib$k.so" "$libs/"; done
cp -r scenes studies "$data/"
for s in scenes/*.toml; do
  scene=$(basename "$s" .toml)
  BUBBLE_COSIM_LIB_DIR="$bin_dir" "$bin_dir/bubble-cosim" pack "$s" --out "$data/fmus/$scene" >/dev/null
done
rm -f dist/bubble_cosim-*.whl
# maturin links through its own zig wrapper; in the portable build's target folder the two would
# rebuild each other's artefacts every time (the linker is part of every unit's fingerprint), so
# the wheel's build has a target folder of its own
wheel_target="${CARGO_TARGET_DIR:-$PWD/target}/wheel"
(cd python && CARGO_TARGET_DIR="$wheel_target" \
  maturin build --release --quiet --zig --compatibility manylinux2014 --out ../dist >&2)
ls dist/bubble_cosim-*.whl
