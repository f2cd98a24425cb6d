#!/usr/bin/env bash
# The shipped binaries, linked for old Linux: the three FMU libraries and the bubble-cosim CLI,
# built by cargo-zigbuild against glibc 2.17's symbol versions (zig and cargo-zigbuild come from
# PyPI, installed by scripts/setup.sh into crosscheck/.venv), then checked by check_glibc.sh.
# A plain `cargo build --release` links against this machine's glibc (2.36 here: hypot needs
# GLIBC_2.35, the pthread symbols 2.34), which RHEL 8/9, Ubuntu 20.04 and Debian 11 lack.
#   scripts/portable.sh          prints the folder that holds the results
set -euo pipefail
cd "$(dirname "$0")/.."
GLIBC=2.17
triple=x86_64-unknown-linux-gnu
export PATH="$PWD/crosscheck/.venv/bin:$PATH"
# bindgen (fmi-sys) under cargo-zigbuild does not always find the C headers (stddef.h, stdlib.h):
# name Debian's libclang, its resource folder and the system headers outright (bindings are types only)
llvm=$(ls -d /usr/lib/llvm-*/ 2>/dev/null | sort -V | tail -1)
if [ -n "$llvm" ]; then
  export LIBCLANG_PATH="${llvm}lib"
  resource=$(ls -d "${llvm}"lib/clang/*/include 2>/dev/null | sort -V | tail -1)
  [ -z "$resource" ] || export BINDGEN_EXTRA_CLANG_ARGS="-isystem $resource -isystem /usr/include/x86_64-linux-gnu -isystem /usr/include"
fi
cargo zigbuild --release --quiet --target "$triple.$GLIBC" \
  -p fluid_fmu -p structure_fmu -p membrane_fmu -p master >&2
dir="${CARGO_TARGET_DIR:-target}/$triple/release"
scripts/check_glibc.sh --max "$GLIBC" "$dir"/libfluid_fmu.so "$dir"/libstructure_fmu.so \
  "$dir"/libmembrane_fmu.so "$dir"/bubble-cosim >&2
realpath "$dir"
