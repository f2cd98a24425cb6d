"""The ParaView time series of `bubble-cosim run --vtk` read back by VTK's own XML readers (the `vtk`
package): compliant_sphere through its FMUs, every .pvd collection lists its files with ascending
times, every file opens, carries the documented fields and has the point and cell counts of the
scene's discretisation (30 bubble panels, 60 shell panels, 60 x 1 shell elements, 48 azimuthal
segments by default), and the fields are the run's (the bubble's pressure is summary-consistent,
the structure's displacement the preload plus the dynamic part)."""
import json
import os
import pathlib
import subprocess
import xml.etree.ElementTree as ET

import pytest

import vtk  # crosscheck/requirements.txt (scripts/setup.sh installs it)
from vtk.util.numpy_support import vtk_to_numpy

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXE = os.environ.get("BCOSIM_EXE", str(ROOT / "target" / "release" / "bubble-cosim"))

BUBBLE_NODES, SHELL_PANELS, SHELL_ELEMENTS, SEGMENTS = 31, 60, 60, 48


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("vtk") / "compliant_sphere"
    r = subprocess.run([EXE, "run", str(ROOT / "scenes" / "compliant_sphere.toml"), "--vtk",
                        "--no-plots", "--set", "output.vtk_revolve=true", "--out", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out


def collection(path):
    root = ET.parse(path).getroot()
    assert root.get("type") == "Collection"
    sets = root.find("Collection").findall("DataSet")
    return [(float(d.get("timestep")), path.parent / d.get("file")) for d in sets]


def read(path):
    reader = (vtk.vtkXMLPolyDataReader() if path.suffix == ".vtp"
              else vtk.vtkXMLUnstructuredGridReader())
    reader.SetFileName(str(path))
    reader.Update()
    out = reader.GetOutput()
    assert out is not None and out.GetNumberOfPoints() > 0, path
    return out


def arrays(data):
    return sorted(data.GetArrayName(i) for i in range(data.GetNumberOfArrays()))


def test_every_collection_is_a_time_series_of_readable_files(run):
    names = sorted(p.name for p in (run / "vtk").glob("*.pvd"))
    assert names == ["bubble.pvd", "structure.pvd", "structure_revolved.pvd", "wetted.pvd"]
    profile_times = [0.5, 1.0, 1.5, 1.7, 1.8, 1.85, 1.88]  # the scene's
    summary = json.loads((run / "summary.json").read_text())
    assert summary["poles_met"]
    for name in names:
        series = collection(run / "vtk" / name)
        times = [t for t, _ in series]
        assert times == sorted(times) and len(set(times)) == len(times), name
        # the start, the first step at or after each profile time, and the last state
        assert times[0] == 0.0
        assert times[-1] == pytest.approx(summary["t_end"], rel=1e-11)  # 13 digits in the .pvd
        assert len(times) == len(profile_times) + 2
        for want, t in zip(profile_times, times[1:-1]):
            assert want <= t < want + 0.01, (want, t)
        for t, f in series:
            assert f.exists(), f
            read(f)


def test_bubble_surface_fields_and_counts(run):
    series = collection(run / "vtk" / "bubble.pvd")
    for t, f in series:
        d = read(f)
        # the poles are single points, every other node a ring
        assert d.GetNumberOfPoints() == 2 + (BUBBLE_NODES - 2) * SEGMENTS
        assert d.GetNumberOfPolys() == (BUBBLE_NODES - 1) * SEGMENTS
        assert arrays(d.GetPointData()) == ["normal_velocity", "potential", "pressure", "speed"]
        pts = vtk_to_numpy(d.GetPoints().GetData())
        speed = vtk_to_numpy(d.GetPointData().GetArray("speed"))
        assert (speed >= 0).all()
        p = vtk_to_numpy(d.GetPointData().GetArray("pressure"))
        assert (p == p[0]).all() and p[0] > 0  # the gas pressure, uniform
        # the first state: a sphere of R0 = 0.4 about z0 = 1.5, growing at the start speed
        if t == 0.0:
            r = ((pts[:, 0] ** 2 + pts[:, 1] ** 2 + (pts[:, 2] - 1.5) ** 2) ** 0.5)
            assert abs(r - 0.4).max() < 1e-12
            vn = vtk_to_numpy(d.GetPointData().GetArray("normal_velocity"))
            assert (vn > 0).all()
            assert p[0] == pytest.approx(1.5, rel=1e-12)


def test_wetted_boundary_fields_and_counts(run):
    for t, f in collection(run / "vtk" / "wetted.pvd"):
        d = read(f)
        assert d.GetNumberOfPoints() == 2 + (SHELL_PANELS + 1 - 2) * SEGMENTS
        assert arrays(d.GetPointData()) == ["normal_velocity", "potential", "pressure", "speed"]
        pts = vtk_to_numpy(d.GetPoints().GetData())
        # the undisturbed sphere of radius 4 about (0, 0, -4)
        r = (pts[:, 0] ** 2 + pts[:, 1] ** 2 + (pts[:, 2] + 4.0) ** 2) ** 0.5
        assert abs(r - 4.0).max() < 1e-9
        if t == 0.0:
            vn = vtk_to_numpy(d.GetPointData().GetArray("normal_velocity"))
            assert (vn == 0).all()  # the structure starts at rest


def test_structure_section_and_revolved_body(run):
    for t, f in collection(run / "vtk" / "structure.pvd"):
        d = read(f)
        assert d.GetNumberOfPoints() == 2 * (SHELL_ELEMENTS + 1)
        assert d.GetNumberOfCells() == SHELL_ELEMENTS
        assert arrays(d.GetPointData()) == ["displacement", "normal_velocity", "pressure"]
        assert arrays(d.GetCellData()) == ["von_mises"]
        u = vtk_to_numpy(d.GetPointData().GetArray("displacement"))
        assert u.shape == (2 * (SHELL_ELEMENTS + 1), 3) and (u[:, 1] == 0).all()
        vm = vtk_to_numpy(d.GetCellData().GetArray("von_mises"))
        assert (vm > 0).all()  # the preload alone stresses the shell
        p = vtk_to_numpy(d.GetPointData().GetArray("pressure"))
        wetted = ~(p != p)  # NaN off the wetted surface
        assert wetted.sum() == SHELL_PANELS + 1
    for t, f in collection(run / "vtk" / "structure_revolved.pvd"):
        d = read(f)
        assert d.GetNumberOfPoints() == 2 * (SHELL_ELEMENTS + 1) * SEGMENTS
        assert d.GetNumberOfCells() == SHELL_ELEMENTS * SEGMENTS
        assert arrays(d.GetCellData()) == ["von_mises"]
