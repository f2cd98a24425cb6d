"""The wheel's build hook: the package carries native executables, so its tag is the platform's.

scripts/wheel.sh stages the portable CLI and FMU libraries (linked against glibc 2.17's symbol
versions and checked by scripts/check_glibc.sh, which also holds their libraries to the
manylinux2014 list) before it calls the build; this hook refuses a build without them, so that no
wheel without its binaries, or tagged for every platform, can be made.
"""

from pathlib import Path

from hatchling.builders.hooks.plugin.interface import BuildHookInterface

# glibc 2.17 symbol versions and manylinux2014's libraries (scripts/check_glibc.sh)
TAG = "py3-none-manylinux2014_x86_64.manylinux_2_17_x86_64"

STAGED = [
    "bubble_cosim.data/scripts/bubble-cosim",
    "bubble_cosim.data/data/lib/bubble-cosim/libfluid_fmu.so",
    "bubble_cosim.data/data/lib/bubble-cosim/libstructure_fmu.so",
    "bubble_cosim.data/data/lib/bubble-cosim/libmembrane_fmu.so",
    "bubble_cosim/_data/scenes",
    "bubble_cosim/_data/fmus",
]


class CustomBuildHook(BuildHookInterface):
    def initialize(self, version, build_data):
        if self.target_name != "wheel":
            return
        root = Path(self.root)
        missing = [p for p in STAGED if not (root / p).exists()]
        if missing:
            raise RuntimeError(
                "the wheel packs binaries built beforehand; build it with scripts/wheel.sh "
                f"(missing: {', '.join(missing)})"
            )
        build_data["pure_python"] = False
        build_data["tag"] = TAG
