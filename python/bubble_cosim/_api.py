"""The Python API: run a scene, find a shipped FMU for fmpy, run a sweep on Dask.

Every call goes through the `bubble-cosim` executable, so a Python run and a command-line run of
the same scene write the same files and give the same numbers.
"""
import csv
import json
import os
import pathlib
import subprocess
import tempfile
import warnings

from . import _paths

# exit statuses of bubble-cosim (README, "What a run writes")
EXIT_SCENE = 2
EXIT_NOT_CONVERGED = 3

_FMU_FILES = {
    "fluid": ("bubble_fluid.fmu",),
    "structure": ("bubble_structure.fmu", "bubble_membrane.fmu"),
    "membrane": ("bubble_membrane.fmu",),
}


class SceneError(ValueError):
    """The scene (or an override) was refused: exit status 2, nothing was written."""


class RunError(RuntimeError):
    """bubble-cosim failed (exit status 1, or killed by a signal)."""


class Result:
    """What one run wrote: `summary` (summary.json as a dict), `history` (history.csv as a NumPy
    structured array, one field per column, named as in the file), `out` (the output folder) and
    `exit_code` (0, or 3 when a participant could not continue: the outputs then hold the last
    valid state and the collapse values are projected)."""

    def __init__(self, out: pathlib.Path, exit_code: int):
        self.out = out
        self.exit_code = exit_code
        with open(out / "summary.json") as f:
            self.summary = json.load(f)
        self.history = read_csv(out / "history.csv")

    def history_frame(self):
        """history.csv as a pandas DataFrame (needs pandas)."""
        import pandas

        return pandas.DataFrame({n: self.history[n] for n in self.history.dtype.names})

    def __repr__(self):
        return (f"Result(out={str(self.out)!r}, exit_code={self.exit_code}, "
                f"end_reason={self.summary.get('end_reason')!r}, rows={len(self.history)})")


def read_csv(path):
    """A CSV file of bubble-cosim as a NumPy structured array: float columns where every value
    parses as a number, strings otherwise; the column names are kept as written."""
    import numpy as np

    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path} is empty")
    names, body = rows[0], rows[1:]
    cols = []
    for j, name in enumerate(names):
        values = [r[j] if j < len(r) else "" for r in body]
        try:
            cols.append(np.array([float(v) if v != "" else np.nan for v in values]))
        except ValueError:
            cols.append(np.array(values, dtype=str))
    dtype = [(n, c.dtype) for n, c in zip(names, cols)]
    out = np.empty(len(body), dtype=dtype)
    for n, c in zip(names, cols):
        out[n] = c
    return out


def _overrides(set, kwargs):
    """`set={"bubble.z0": 2.0}` and keyword overrides `bubble__z0=2.0` as `--set key=value`."""
    pairs = dict(set or {})
    for k, v in kwargs.items():
        pairs[k.replace("__", ".")] = v
    args = []
    for k, v in pairs.items():
        if isinstance(v, bool):
            v = "true" if v else "false"
        elif isinstance(v, str):
            v = json.dumps(v)  # a TOML basic string
        args += ["--set", f"{k}={v}"]
    return args


def run(scene, preset=None, out=None, *, set=None, in_process=False, plots=False, vtk=False,
        fmus=None, estimate_error=False, threads=None, **kwargs):
    """Run a scene (a path, or the name of a shipped scene such as "compliant_sphere") through
    its FMUs, as `bubble-cosim run` does, and return its `Result`.

    Overrides are any scene key, as `set={"bubble.z0": 2.0}` or as keywords with `__` for the
    dot (`bubble__z0=2.0`). `preset` is "draft", "standard" or "fine". Without `out`, the run
    writes into a new temporary folder (kept: its path is `Result.out`). A refused scene raises
    `SceneError` with the CLI's message; a failed run raises `RunError`.
    """
    scene_path = _paths.scene_file(scene)
    out = pathlib.Path(out) if out is not None else pathlib.Path(
        tempfile.mkdtemp(prefix=f"bubble-cosim-{scene_path.stem}-")) / "run"
    cmd = [_paths.exe(), "run", str(scene_path), "--out", str(out)]
    if preset:
        cmd += ["--preset", preset]
    if in_process:
        cmd.append("--in-process")
    if fmus is not None:
        cmd += ["--fmus", str(fmus)]
    if not plots:
        cmd.append("--no-plots")
    if vtk:
        cmd.append("--vtk")
    if estimate_error:
        cmd.append("--estimate-error")
    cmd += _overrides(set, kwargs)
    env = dict(os.environ)
    if threads is not None:
        env["BUBBLE_COSIM_THREADS"] = str(threads)
    p = subprocess.run(cmd, capture_output=True, text=True, stdin=subprocess.DEVNULL, env=env)
    if p.returncode == EXIT_SCENE:
        raise SceneError(p.stderr.strip())
    if p.returncode not in (0, EXIT_NOT_CONVERGED):
        raise RunError(f"bubble-cosim exited {p.returncode}: {p.stderr.strip()}")
    if p.returncode == EXIT_NOT_CONVERGED:
        warnings.warn(f"{scene_path.stem}: {p.stderr.strip()}", RuntimeWarning, stacklevel=2)
    return Result(out, p.returncode)


def fmu_path(scene, which="fluid"):
    """The path of a shipped scene's FMU, for fmpy: `which` is "fluid", "structure" (the FE
    structure or the membrane, whichever the scene couples), "membrane" or "ssp". A scene that
    is not shipped prebuilt (a path of your own, or a source checkout) is packed once into a
    cache folder by `bubble-cosim pack`."""
    scene_path = _paths.scene_file(scene)
    shipped = _paths.data_dir("fmus") / scene_path.stem
    from_shipped = _paths.installed() and scene_path.parent == _paths.data_dir("scenes")
    folder = shipped if from_shipped else _pack_cached(scene_path)
    names = (f"{scene_path.stem}.ssp",) if which == "ssp" else _FMU_FILES.get(which)
    if names is None:
        raise ValueError(f"which = {which!r}: one of fluid, structure, membrane, ssp")
    for n in names:
        if (folder / n).is_file():
            return str(folder / n)
    have = sorted(p.name for p in folder.iterdir())
    raise FileNotFoundError(f"scene {scene_path.stem} has no {which} FMU (it has {', '.join(have)})")


def _pack_cached(scene_path):
    cache = pathlib.Path(os.environ.get("XDG_CACHE_HOME", pathlib.Path.home() / ".cache"))
    import hashlib

    key = hashlib.sha256(scene_path.read_bytes()).hexdigest()[:16]
    folder = cache / "bubble-cosim" / "fmus" / f"{scene_path.stem}-{key}"
    if not (folder / "bubble_fluid.fmu").is_file():
        p = subprocess.run([_paths.exe(), "pack", str(scene_path), "--out", str(folder)],
                           capture_output=True, text=True, stdin=subprocess.DEVNULL)
        if p.returncode == EXIT_SCENE:
            raise SceneError(p.stderr.strip())
        if p.returncode != 0:
            raise RunError(f"bubble-cosim pack exited {p.returncode}: {p.stderr.strip()}")
    return folder


def sweep(file, scheduler=None, jobs=None, out=None, threads=1):
    """Run a sweep file on Dask (one task per case: `scheduler` is the address of a running
    scheduler, or None for a LocalCluster of `jobs` single-threaded workers) and return
    sweep.csv as a NumPy structured array. Cases already run in `out` are not run again."""
    from . import _dask

    plan = subprocess.run([_paths.exe(), "sweep", str(file), "--plan"], capture_output=True,
                          text=True, stdin=subprocess.DEVNULL)
    if plan.returncode == EXIT_SCENE:
        raise SceneError(plan.stderr.strip())
    if plan.returncode != 0:
        raise RunError(f"bubble-cosim sweep --plan exited {plan.returncode}: {plan.stderr.strip()}")
    name = json.loads(plan.stdout)["name"]
    out = pathlib.Path(out if out is not None else pathlib.Path("out") / name).resolve()
    args = [str(file), "--out", str(out), "--exe", _paths.exe(), "--threads", str(threads)]
    if scheduler is not None:
        args += ["--scheduler", str(scheduler)]
    if jobs is not None:
        args += ["--jobs", str(jobs)]
    code = _dask.main(args)
    if code != 0:
        raise RunError(f"the sweep exited {code}")
    return read_csv(out / "sweep.csv")
