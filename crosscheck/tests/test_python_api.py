"""The Python API (python/bubble_cosim) from the source tree, against the CLI it drives: a run's
Result equals the files the CLI writes, overrides reach the scene, refused scenes raise SceneError
with the CLI's message, and fmu_path gives an FMU fmpy reads. The installed wheel is tested the same
way in a fresh venv by scripts/test_wheel.sh."""
import json
import os
import pathlib

import fmpy
import pytest

import bubble_cosim

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(autouse=True)
def _exe(monkeypatch):
    if "BCOSIM_EXE" not in os.environ:
        monkeypatch.setenv("BCOSIM_EXE", str(ROOT / "target" / "release" / "bubble-cosim"))


def test_run_returns_the_summary_and_history_the_cli_wrote(tmp_path):
    r = bubble_cosim.run("rigid_wall", out=tmp_path / "a", in_process=True,
                         set={"bubble.panels": 12}, time__t_end=0.3)
    assert r.exit_code == 0
    assert r.summary == json.loads((tmp_path / "a" / "summary.json").read_text())
    assert r.summary["end_reason"].startswith("reached time.t_end"), r.summary["end_reason"]
    lines = (tmp_path / "a" / "history.csv").read_text().strip().splitlines()
    assert len(r.history) == len(lines) - 1
    assert list(r.history.dtype.names) == lines[0].split(",")
    assert abs(r.history["t"][-1] - 0.3) < 1e-9
    # the structured array holds the numbers as written (the third column is z_north)
    first = [float(v) for v in lines[1].split(",")[:3]]
    assert r.history["z_north"][0] == first[2]


def test_overrides_reach_the_scene(tmp_path):
    a = bubble_cosim.run("rigid_wall", out=tmp_path / "a", in_process=True,
                         set={"bubble.panels": 12, "time.t_end": 0.05})
    b = bubble_cosim.run("rigid_wall", out=tmp_path / "b", in_process=True,
                         bubble__panels=12, time__t_end=0.05, bubble__z0=2.0)
    assert b.history["z_north"][0] - a.history["z_north"][0] == pytest.approx(0.5, abs=1e-12)


def test_a_refused_scene_raises_scene_error_with_the_key(tmp_path):
    with pytest.raises(bubble_cosim.SceneError, match="bubble.r0"):
        bubble_cosim.run("rigid_wall", out=tmp_path / "x", set={"bubble.r0": 1.5})
    assert not (tmp_path / "x").exists()
    with pytest.raises(FileNotFoundError, match="rigid_wall"):
        bubble_cosim.run("no_such_scene")


def test_fmu_path_gives_an_fmu_fmpy_reads(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    fluid = bubble_cosim.fmu_path("membrane_dz", "fluid")
    structure = bubble_cosim.fmu_path("membrane_dz", "structure")
    ssp = bubble_cosim.fmu_path("membrane_dz", "ssp")
    assert fmpy.read_model_description(fluid).coSimulation.modelIdentifier == "bubble_fluid"
    assert fmpy.read_model_description(structure).coSimulation.modelIdentifier in (
        "bubble_structure", "bubble_membrane")
    assert pathlib.Path(ssp).suffix == ".ssp"
    with pytest.raises(ValueError, match="which"):
        bubble_cosim.fmu_path("membrane_dz", "solver")
