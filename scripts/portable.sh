#!/usr/bin/env bash
# The shipped binaries, linked for old Linux: the three FMU libraries and the bubble-cosim CLI,
# built with zig as linker and C compiler against glibc 2.17's symbol versions
# (scripts/portable_env.sh), then checked by check_glibc.sh. A plain `cargo build --release` links
# against this machine's glibc (2.36 here: hypot needs GLIBC_2.35, the pthread symbols 2.34),
# which RHEL 8/9, Ubuntu 20.04 and Debian 11 lack. Under scripts/test.sh, which builds the whole
# workspace this way, the build here has nothing left to do.
#   scripts/portable.sh          prints the folder that holds the results
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/portable_env.sh
glibc=$(sed -n 's/^glibc=//p' scripts/zig-cc)
# the whole workspace, as scripts/test.sh builds it: a build of some packages alone unifies the
# dependencies' features differently and would rebuild them (and then the next workspace build again)
cargo build --release --quiet --workspace >&2
dir="$CARGO_TARGET_DIR/release"
scripts/check_glibc.sh --max "$glibc" "$dir"/libfluid_fmu.so "$dir"/libstructure_fmu.so \
  "$dir"/libmembrane_fmu.so "$dir"/bubble-cosim >&2
realpath "$dir"
