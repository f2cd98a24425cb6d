#!/usr/bin/env bash
# The Python wheel dist/bubble_cosim-<version>-py3-none-manylinux*.whl: the portable CLI as the
# package's executable, the FMU libraries into <prefix>/lib/bubble-cosim/ (where the CLI looks), and
# in the package the scenes, studies and prebuilt FMUs of every shipped scene. The binaries are the
# portable build's (scripts/portable.sh, the bundle's too): the wheel compiles nothing itself, so
# CI builds the workspace for old glibc once, not twice. hatchling (python/pyproject.toml,
# python/hatch_build.py) packs what is staged here.
#   scripts/wheel.sh            prints the path of the wheel
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/crosscheck/.venv/bin:$PATH"
bin_dir=$(scripts/portable.sh)
# staged in a copy of python/ (with the workspace manifest, which holds the version), never in the
# checkout: a source checkout's package must stay one without _data/ (bubble_cosim._paths), also
# while the fmpy tests import it beside this build
target_dir="${CARGO_TARGET_DIR:-target}"
mkdir -p "$target_dir"
stage=$(mktemp -d "$target_dir/wheel-XXXXXX")
trap 'rm -rf "$stage"' EXIT
cp -r python "$stage/python"
cp Cargo.toml "$stage/"
rm -rf "$stage/python/bubble_cosim/_data" "$stage/python/bubble_cosim.data"
data="$stage/python/bubble_cosim/_data"
staged="$stage/python/bubble_cosim.data"
mkdir -p "$data/fmus" "$staged/data/lib/bubble-cosim" "$staged/scripts" dist
for k in fluid_fmu structure_fmu membrane_fmu; do cp "$bin_dir/lib$k.so" "$staged/data/lib/bubble-cosim/"; done
cp "$bin_dir/bubble-cosim" "$staged/scripts/"
cp -r scenes studies "$data/"
for s in scenes/*.toml; do
  scene=$(basename "$s" .toml)
  BUBBLE_COSIM_LIB_DIR="$bin_dir" "$bin_dir/bubble-cosim" pack "$s" --out "$data/fmus/$scene" >/dev/null
done
rm -f dist/bubble_cosim-*.whl
python -m pip wheel --quiet --no-deps --no-build-isolation --wheel-dir dist "$stage/python" >&2
ls dist/bubble_cosim-*.whl
