"""Where the installed pieces are: the `bubble-cosim` executable, its FMU libraries, and the data the
wheel ships (scenes, studies, prebuilt FMUs).

An installed wheel puts the executable into the environment's scripts folder (`<prefix>/bin`), the
FMU libraries into `<prefix>/lib/bubble-cosim/` (where the executable looks for them), and the
scenes, studies and FMUs inside the package (`bubble_cosim/_data/`). In a source checkout (no
`_data/`), the checkout's own `scenes/` and `target/release/` are used instead, so the same API
works for developers.
"""
import os
import pathlib
import shutil
import sysconfig

_PACKAGE = pathlib.Path(__file__).resolve().parent
_DATA = _PACKAGE / "_data"
# python/bubble_cosim/ -> the checkout root, when running from a source tree
_CHECKOUT = _PACKAGE.parents[1]

EXE_NAME = "bubble-cosim"


def installed() -> bool:
    """Does this package carry its data (an installed wheel), or is it a source checkout?"""
    return (_DATA / "scenes").is_dir()


def data_dir(kind: str) -> pathlib.Path:
    """The folder of the shipped `scenes`, `studies` or `fmus`."""
    if installed():
        return _DATA / kind
    if kind == "fmus":
        return _CHECKOUT / "out" / "fmus"
    return _CHECKOUT / kind


def exe() -> str:
    """The `bubble-cosim` executable: `$BCOSIM_EXE`, else the one installed beside this Python
    (the wheel's), else a checkout's release build, else the first on PATH."""
    env = os.environ.get("BCOSIM_EXE")
    if env:
        return env
    candidates = [pathlib.Path(sysconfig.get_path("scripts")) / EXE_NAME]
    if not installed():
        target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", _CHECKOUT / "target"))
        candidates.append(target / "release" / EXE_NAME)
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK):
            return str(c)
    on_path = shutil.which(EXE_NAME)
    if on_path:
        return on_path
    raise FileNotFoundError(
        f"no {EXE_NAME} executable: looked in {', '.join(map(str, candidates))} and on PATH "
        "(install the bubble-cosim wheel, or set BCOSIM_EXE)")


def scene_file(scene) -> pathlib.Path:
    """A scene given by path, or by the name of a shipped scene ("compliant_sphere")."""
    p = pathlib.Path(scene)
    if p.suffix == ".toml" or p.exists():
        if not p.is_file():
            raise FileNotFoundError(f"scene file {p} does not exist")
        return p.resolve()
    shipped = data_dir("scenes") / f"{scene}.toml"
    if shipped.is_file():
        return shipped
    names = sorted(f.stem for f in data_dir("scenes").glob("*.toml"))
    raise FileNotFoundError(f"no scene {scene!r}: give a .toml path or one of {', '.join(names)}")
