#!/usr/bin/env bash
# Install what a fresh machine lacks (idempotent): Debian packages for the fmi-sys bindings and for
# plot fonts, and the Python virtual environment with the pinned fmpy for the cross-checks.
set -euo pipefail
cd "$(dirname "$0")/.."

need_apt=()
dpkg -s libclang-dev >/dev/null 2>&1 || need_apt+=(libclang-dev)
dpkg -s fonts-dejavu-core >/dev/null 2>&1 || need_apt+=(fonts-dejavu-core)
dpkg -s libfontconfig1-dev >/dev/null 2>&1 || need_apt+=(libfontconfig1-dev)
if [ ${#need_apt[@]} -gt 0 ]; then
  echo "setup: installing ${need_apt[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${need_apt[@]}" >/dev/null
fi

if [ ! -x crosscheck/.venv/bin/python ] || ! crosscheck/.venv/bin/python -c 'import fmpy, pytest' 2>/dev/null \
   || ! cmp -s crosscheck/requirements.txt crosscheck/.venv/.installed-requirements; then
  echo "setup: creating the Python venv crosscheck/.venv (pinned requirements)"
  python3 -m venv crosscheck/.venv
  crosscheck/.venv/bin/pip install -q --upgrade pip
  crosscheck/.venv/bin/pip install -q -r crosscheck/requirements.txt
  cp crosscheck/requirements.txt crosscheck/.venv/.installed-requirements
fi

# The project's Python package (the Dask sweep runner, python/bubble_cosim), editable.
if ! crosscheck/.venv/bin/python -c 'import bubble_cosim.sweep, dask.distributed' 2>/dev/null; then
  echo "setup: installing python/ (bubble_cosim) into crosscheck/.venv"
  crosscheck/.venv/bin/pip install -q -e python/
fi

command -v cargo-nextest >/dev/null 2>&1 || cargo install --locked cargo-nextest
