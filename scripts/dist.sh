#!/usr/bin/env bash
# The release bundle: dist/bubble-cosim-<version>-<platform>.tar.gz, which runs unpacked anywhere,
# without a Rust toolchain or this checkout:
#   bin/bubble-cosim                       the CLI (finds its FMU libraries in ../lib/bubble-cosim/)
#   lib/bubble-cosim/lib*_fmu.so           the fluid, structure and membrane FMU libraries
#   fmus/<scene>/*.fmu (+ <case>.ssp)      prebuilt FMUs of every shipped scene, packed by bin/
#   scenes/ (with pairs/) studies/ docs/ README.md CHANGELOG.md LICENSE-MIT LICENSE-APACHE
#   scripts/quickstart.sh                  the README's first command (runs the bundle's binary)
#   scripts/report_studies.sh              every study sweep of the docs, resumable (the bundle's binary)
# The binaries are the portable ones (scripts/portable.sh: glibc 2.17 symbol versions).
#   scripts/dist.sh              prints the path of the tarball
set -euo pipefail
cd "$(dirname "$0")/.."
version=$(sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -1)
platform=x86_64-linux-glibc2.17
name="bubble-cosim-$version"
bin_dir=$(scripts/portable.sh)
stage="${CARGO_TARGET_DIR:-target}/dist/$name"
rm -rf "$stage"
mkdir -p "$stage/bin" "$stage/lib/bubble-cosim" "$stage/fmus" dist
cp "$bin_dir/bubble-cosim" "$stage/bin/"
for k in fluid_fmu structure_fmu membrane_fmu; do
  cp "$bin_dir/lib$k.so" "$stage/lib/bubble-cosim/"
done
cp -r scenes studies docs "$stage/"
cp README.md CHANGELOG.md LICENSE-MIT LICENSE-APACHE "$stage/"
mkdir -p "$stage/scripts"
cp scripts/quickstart.sh "$stage/scripts/"   # the README's first command, bundle branch
cp scripts/report_studies.sh "$stage/scripts/"   # every study sweep, bundle branch
# the FMUs are packed by the staged binary from the staged libraries: the layout is tested here too
for s in scenes/*.toml; do
  scene=$(basename "$s" .toml)
  env -u BUBBLE_COSIM_LIB_DIR "$stage/bin/bubble-cosim" pack "$stage/scenes/$scene.toml" \
    --out "$stage/fmus/$scene" >/dev/null
done
tarball="dist/$name-$platform.tar.gz"
tar -czf "$tarball" -C "$(dirname "$stage")" "$name"
echo "$tarball"
