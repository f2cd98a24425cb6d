"""The FMI Cross-Check layout of `bubble-cosim crosscheck-layout` (crosscheck/xcheck.py): fmpy's
vendor-repository validator reports no problem, and fmpy's simulation of every FMU with its
_ref.opt and _in.csv reproduces the exporting tool's _ref.csv to 1e-6 relative (measured: equal to
the last bit). The layout is the one scripts/test.sh writes (BCOSIM_XCHECK), or written here."""
import os
import re
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "crosscheck"))
import xcheck  # noqa: E402

MODELS = ["bubble_fluid", "bubble_membrane", "bubble_structure"]


@pytest.fixture(scope="module")
def layout(tmp_path_factory):
    given = os.environ.get("BCOSIM_XCHECK")
    if given:
        return pathlib.Path(given)
    exe = os.environ.get("BCOSIM_EXE", str(ROOT / "target" / "release" / "bubble-cosim"))
    out = tmp_path_factory.mktemp("xcheck")
    subprocess.run([exe, "crosscheck-layout", str(out)], cwd=ROOT, check=True, capture_output=True)
    return out


@pytest.mark.parametrize("version", xcheck.VERSIONS)
def test_the_layout_has_the_three_models(layout, version):
    assert [d.name for d in xcheck.model_dirs(layout, version)] == MODELS
    # the layout's version folder is the workspace version (one number for CLI and FMUs)
    version = re.search(r'^version = "([^"]+)"', (ROOT / "Cargo.toml").read_text(), re.M).group(1)
    assert all(d.parent.name == version for d in xcheck.model_dirs(layout))


def test_fmpy_vendor_repo_validator_reports_no_problem(layout):
    status, out = xcheck.validator_output(layout)
    assert status == 0 and "0 problems found" in out and "Validated 6 FMUs" in out, out
    assert xcheck.validate(layout) == []


@pytest.mark.parametrize("version", xcheck.VERSIONS)
@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("runner_style", [True, False], ids=["runner", "output_interval"])
def test_fmpy_reproduces_the_reference(layout, model, runner_style, version):
    d = next(d for d in xcheck.model_dirs(layout, version) if d.name == model)
    res, ref = xcheck.simulate(d, runner_style)
    devs, first = xcheck.compare(res, ref)
    assert first is None, first
    assert len(res) > 50 and devs
    # the reference moves (not a constant signal compared with itself)
    assert max(float(ref[n].max() - ref[n].min()) for n in ref.dtype.names[1:]) > 0
    if version == "3.0" and model != "bubble_fluid":
        # the interface arrays are compared whole: un has all the wetted nodes
        assert ref["un"].ndim == 2 and ref["un"].shape[1] > 10
