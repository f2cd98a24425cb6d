import os
import sys
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]

# The project's Python package from the source tree (python/bubble_cosim), for this process and
# the `python -m bubble_cosim` children: it is not installed into the test venv (the wheel is
# tested on its own, by scripts/test_wheel.sh, in a fresh venv).
_PY = str(ROOT / "python")
if _PY not in sys.path:
    sys.path.insert(0, _PY)
if _PY not in os.environ.get("PYTHONPATH", "").split(os.pathsep):
    os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (_PY, os.environ.get("PYTHONPATH")) if p)


@pytest.fixture(scope="session")
def test_fmus() -> pathlib.Path:
    """Folder with the test FMUs packed by `cargo run -p fmi_host --bin pack_oscillator`."""
    d = pathlib.Path(os.environ.get("BCOSIM_TEST_FMUS", ROOT / "out" / "test_fmus"))
    if not (d / "oscillator.fmu").exists():
        pytest.fail(f"{d}/oscillator.fmu missing: run scripts/test.sh (it packs the test FMUs first)")
    return d
