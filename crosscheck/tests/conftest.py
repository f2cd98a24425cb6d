import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def test_fmus() -> pathlib.Path:
    """Folder with the test FMUs packed by `cargo run -p fmi_host --bin pack_oscillator`."""
    d = pathlib.Path(os.environ.get("BCOSIM_TEST_FMUS", ROOT / "out" / "test_fmus"))
    if not (d / "oscillator.fmu").exists():
        pytest.fail(f"{d}/oscillator.fmu missing: run scripts/test.sh (it packs the test FMUs first)")
    return d
