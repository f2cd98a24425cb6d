#!/usr/bin/env bash
# The release bundle as a user meets it: unpacked into a temporary folder outside the checkout and
# run with no cargo or rustc on PATH, in a private mount namespace where the checkout (and
# ~/.cargo, ~/.rustup) are hidden under empty tmpfs mounts. It runs the README's first command
# (scripts/quickstart.sh: compliant_sphere through FMUs packed from the bundle's libraries; the
# same summary as the in-tree run, wall times aside), a run on the bundle's prebuilt FMUs and a
# two-case sweep. CI runs it after scripts/dist.sh.
#   scripts/test_dist.sh [dist/bubble-cosim-*.tar.gz]
set -euo pipefail
cd "$(dirname "$0")/.."
tarball=${1:-$(ls -t dist/bubble-cosim-*.tar.gz | head -1)}
work=$(mktemp -d /tmp/bcosim-dist-XXXXXX)
trap 'rm -rf "$work"' EXIT
tar -xzf "$tarball" -C "$work"
bundle=$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'bubble-cosim-*')
checkout=$PWD
exe="${CARGO_TARGET_DIR:-target}/release/bubble-cosim"

echo "test_dist: in-tree reference run"
"$exe" run scenes/compliant_sphere.toml --no-plots --out "$work/intree" >/dev/null

cat > "$work/two.toml" <<TOML
[sweep]
name = "two"
scene = "$bundle/scenes/rigid_wall.toml"

[[axis]]
key = "bubble.z0"
values = [1.5, 2.0]
TOML

hide=("$checkout")
for d in "$HOME/.cargo" "$HOME/.rustup"; do [ -d "$d" ] && hide+=("$d"); done
echo "test_dist: the bundle with ${hide[*]} hidden"
unshare --mount bash -euo pipefail -c '
  work=$1; bundle=$2; shift 2
  for d in "$@"; do mount -t tmpfs -o ro none "$d"; done
  cd "$bundle"
  export PATH=/usr/bin:/bin HOME="$work"
  unset CARGO CARGO_HOME RUSTUP_HOME CARGO_TARGET_DIR BUBBLE_COSIM_LIB_DIR
  ! command -v cargo >/dev/null || { echo "cargo is still on PATH" >&2; exit 1; }
  bin/bubble-cosim --version
  scripts/quickstart.sh scenes/compliant_sphere.toml --out "$work/bundle"
  bin/bubble-cosim run scenes/rigid_wall.toml --fmus fmus/rigid_wall --no-plots --out "$work/prebuilt"
  bin/bubble-cosim sweep "$work/two.toml" --out "$work/sweep" --jobs 2
' bash "$work" "$bundle" "${hide[@]}"

python3 - "$work" <<'PY'
import json, sys, pathlib
w = pathlib.Path(sys.argv[1])
a = json.loads((w / "intree" / "summary.json").read_text())
b = json.loads((w / "bundle" / "summary.json").read_text())
timing = {"wall_time_s", "steps_per_second", "wall_s"}
diff = [k for k in sorted(set(a) | set(b)) if k not in timing and a.get(k) != b.get(k)]
assert not diff, f"bundle and in-tree summaries differ in {diff}: " + str([(k, a.get(k), b.get(k)) for k in diff])
assert (w / "bundle" / "fmus" / "bubble_fluid.fmu").is_file(), "the bundle run did not pack through its libraries"
rows = (w / "sweep" / "sweep.csv").read_text().strip().splitlines()
assert len(rows) == 3, f"sweep.csv has {len(rows) - 1} cases, expected 2"
print(f"test_dist: bundle summary equals the in-tree one ({len(a)} keys, timings aside); sweep of 2 cases ok")
PY
