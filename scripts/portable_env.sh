# Sourced (`. scripts/portable_env.sh`): cargo links and compiles C for old Linux, so that one
# release build is both what the tests run and what is shipped. zig (scripts/zig-cc) is the
# linker and C compiler of the host target, against glibc 2.17's symbol versions; the build goes
# to its own folder, <target>/portable, because cargo rebuilds every unit when the linker changes
# (a plain `cargo build` beside it keeps its artefacts). scripts/test.sh sources it before its
# first cargo command, scripts/portable.sh before its build; sourcing it twice changes nothing.
if [ -z "${BUBBLE_COSIM_PORTABLE:-}" ]; then
  _bc_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
  export BUBBLE_COSIM_PORTABLE=1
  export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$_bc_root/target}/portable"
  export CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_LINKER="$_bc_root/scripts/zig-cc"
  export CC_x86_64_unknown_linux_gnu="$_bc_root/scripts/zig-cc"
  unset _bc_root
fi
