#!/usr/bin/env bash
# Fail when a shipped binary needs a newer glibc than the oldest systems we promise to load on.
#   scripts/check_glibc.sh FILE... [--max 2.17]
# Reads the GLIBC_x.y versions of the dynamic symbols each file imports (objdump -T) and compares
# the highest with --max (default 2.17: RHEL/Rocky/Alma 7 and newer, Ubuntu 14.04 and newer), and
# holds the libraries each file needs (its DT_NEEDED entries) to the manylinux2014 policy's list,
# which is what the wheel's tag promises (python/hatch_build.py).
set -euo pipefail
max=2.17
files=()
while [ $# -gt 0 ]; do
  case "$1" in
    --max) max="$2"; shift 2 ;;
    *) files+=("$1"); shift ;;
  esac
done
[ ${#files[@]} -gt 0 ] || { echo "usage: $0 FILE... [--max X.Y]" >&2; exit 2; }
# manylinux2014's libraries on x86_64 (PEP 599)
allowed=" libgcc_s.so.1 libstdc++.so.6 libm.so.6 libdl.so.2 librt.so.1 libc.so.6 libnsl.so.1 libutil.so.1 
  libpthread.so.0 libresolv.so.2 libX11.so.6 libXext.so.6 libXrender.so.1 libICE.so.6 libSM.so.6 libGL.so.1 
  libgobject-2.0.so.0 libgthread-2.0.so.0 libglib-2.0.so.0 ld-linux-x86-64.so.2 "
status=0
for f in "${files[@]}"; do
  for lib in $(objdump -p "$f" | awk '$1 == "NEEDED" {print $2}'); do
    case "$allowed" in
      *" $lib "*) ;;
      *) echo "FAIL $f needs $lib, which is not on the manylinux2014 list" >&2; status=1 ;;
    esac
  done
  need=$(objdump -T "$f" | grep -o 'GLIBC_[0-9][0-9.]*' | sed 's/GLIBC_//' | sort -uV | tail -1)
  need=${need:-none}
  if [ "$need" != none ] && [ "$(printf '%s\n%s\n' "$need" "$max" | sort -V | tail -1)" != "$max" ]; then
    echo "FAIL $f needs GLIBC_$need (> $max):" >&2
    objdump -T "$f" | grep -E "GLIBC_$need( |\))" | awk '{print "     " $NF}' | sort -u >&2
    status=1
  else
    echo "ok   $f: GLIBC_$need <= $max"
  fi
done
exit $status
