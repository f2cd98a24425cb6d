#!/usr/bin/env bash
# The wheel as a Python user meets it: installed into a fresh virtual environment outside the
# checkout (with fmpy and the dask extra from PyPI), then, in a private mount namespace where the
# checkout and the Rust toolchain are hidden and no cargo is on PATH, the three calls of the API:
# bubble_cosim.run (compliant_sphere through the FMUs), bubble_cosim.fmu_path loaded and simulated
# by fmpy, and bubble_cosim.sweep on a Dask LocalCluster. CI runs it after scripts/wheel.sh.
#   scripts/test_wheel.sh [dist/bubble_cosim-*.whl]
set -euo pipefail
cd "$(dirname "$0")/.."
wheel=${1:-$(ls -t dist/bubble_cosim-*.whl | head -1)}
wheel=$(realpath "$wheel")
work=$(mktemp -d /tmp/bcosim-wheel-XXXXXX)
trap 'rm -rf "$work"' EXIT
fmpy_pin=$(grep -i '^fmpy==' crosscheck/requirements.txt)
python3 -m venv "$work/venv"
"$work/venv/bin/pip" install -q "${wheel}[dask]" "$fmpy_pin"
cat > "$work/use.py" <<'PY'
import pathlib, sys
import bubble_cosim, fmpy


def main():
    work = pathlib.Path(sys.argv[1])
    print("bubble_cosim", bubble_cosim.__version__, "from", pathlib.Path(bubble_cosim.__file__).parent)
    print("scenes:", ", ".join(bubble_cosim.scenes()))

    r = bubble_cosim.run("compliant_sphere", out=work / "run")
    print(r)
    assert r.exit_code == 0, r
    assert r.summary["end_reason"].startswith("collapsed"), r.summary["end_reason"]
    assert len(r.history) > 100 and r.history["t"][-1] > 1.5, len(r.history)
    assert (work / "run" / "fmus" / "bubble_fluid.fmu").is_file(), "the run did not go through the FMUs"

    fmu = bubble_cosim.fmu_path("rigid_wall", "fluid")
    md = fmpy.read_model_description(fmu)
    assert md.fmiVersion == "2.0" and md.coSimulation is not None
    res = fmpy.simulate_fmu(fmu, stop_time=0.2, output_interval=0.01, output=["z_north", "z_south"])
    assert len(res) >= 20 and res["z_north"][-1] > res["z_north"][0], res["z_north"][[0, -1]]
    print(f"fmpy: {md.modelName} {md.guid} z_north {res['z_north'][0]:.5f} -> {res['z_north'][-1]:.5f}")
    structure = bubble_cosim.fmu_path("compliant_sphere", "structure")
    assert fmpy.read_model_description(structure).coSimulation.modelIdentifier == "bubble_structure"

    sweep = work / "two.toml"
    scene = bubble_cosim.scene_file("rigid_wall")
    sweep.write_text("\n".join(['[sweep]', 'name = "two"', f'scene = "{scene}"', '',
                                 '[[axis]]', 'key = "bubble.z0"', 'values = [1.5, 2.0]', '']))
    table = bubble_cosim.sweep(sweep, jobs=2, out=work / "sweep")
    assert len(table) == 2, table
    print("sweep:", table.dtype.names[:6], len(table), "cases")


# the Dask LocalCluster starts its workers by spawning: the script must be importable
if __name__ == "__main__":
    main()
PY
hide=("$PWD")
for d in "$HOME/.cargo" "$HOME/.rustup"; do [ -d "$d" ] && hide+=("$d"); done
unshare --mount bash -euo pipefail -c '
  work=$1; shift
  for d in "$@"; do mount -t tmpfs -o ro none "$d"; done
  cd "$work"
  export PATH="$work/venv/bin:/usr/bin:/bin" HOME="$work"
  unset CARGO CARGO_HOME RUSTUP_HOME CARGO_TARGET_DIR BUBBLE_COSIM_LIB_DIR BCOSIM_EXE PYTHONPATH
  ! command -v cargo >/dev/null || { echo "cargo is still on PATH" >&2; exit 1; }
  python use.py "$work"
' bash "$work" "${hide[@]}"
echo "test_wheel: run, fmu_path + fmpy and sweep passed from $(basename "$wheel")"
