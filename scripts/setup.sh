#!/usr/bin/env bash
# Install what a fresh machine lacks (idempotent): the Debian package for the fmi-sys bindings, and
# the Python virtual environment crosscheck/.venv with the pinned fmpy for the cross-checks and the
# build tools of the shipped artefacts (zig, cargo-zigbuild, hatchling). The plots need no system
# fonts (the CLI carries its typeface).
set -euo pipefail
cd "$(dirname "$0")/.."

need_apt=()
dpkg -s libclang-dev >/dev/null 2>&1 || need_apt+=(libclang-dev)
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

