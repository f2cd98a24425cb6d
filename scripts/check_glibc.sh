#!/usr/bin/env bash
# Fail when a shipped binary needs a newer glibc than the oldest systems we promise to load on.
#   scripts/check_glibc.sh FILE... [--max 2.17]
# Reads the GLIBC_x.y versions of the dynamic symbols each file imports (objdump -T) and compares
# the highest with --max (default 2.17: RHEL/Rocky/Alma 7 and newer, Ubuntu 14.04 and newer).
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
status=0
for f in "${files[@]}"; do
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
