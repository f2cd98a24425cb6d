"""bubble-cosim from Python: a gas or vapour bubble near a compliant structure, coupled through
FMI 2.0 Co-Simulation FMUs.

    import bubble_cosim
    r = bubble_cosim.run("compliant_sphere", preset="draft")    # summary + history
    r.summary["collapse_time"], r.history["t"], r.history_frame()   # dict, NumPy, pandas
    fmu = bubble_cosim.fmu_path("rigid_wall", "fluid")          # for fmpy.simulate_fmu
    table = bubble_cosim.sweep("studies/froude.toml")           # on a Dask LocalCluster

`python -m bubble_cosim sweep SWEEP.toml [--scheduler ADDRESS]` runs a sweep on Dask from the
shell; the `bubble-cosim` command itself comes with the package.
"""
from importlib.metadata import PackageNotFoundError, version as _version

from ._api import Result, RunError, SceneError, fmu_path, read_csv, run, sweep
from ._paths import data_dir, exe, scene_file

try:
    __version__ = _version("bubble-cosim")
except PackageNotFoundError:  # a source checkout that was not installed
    __version__ = "unknown"

__all__ = ["run", "fmu_path", "sweep", "Result", "SceneError", "RunError", "read_csv", "exe",
           "data_dir", "scene_file", "scenes"]


def scenes():
    """The names of the shipped scenes."""
    return sorted(p.stem for p in data_dir("scenes").glob("*.toml"))
