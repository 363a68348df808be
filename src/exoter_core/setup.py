"""ament_python package of the ROS-free ExoTeR core; also installs the project's data in config/.

The project data is the repo's config/ tree (rover, terrains, locomotion, courses, scenarios,
the BLM and slip-correction tables) into share/exoter_core/config. A node's parameter file
config/<executable>.yaml, named after a package under src/ or one of its executables, is
installed by that package into its own share/<package>/config, not here.
"""

import re
from pathlib import Path

from setuptools import Extension, find_packages, setup

PACKAGE = "exoter_core"
HERE = Path(__file__).resolve().parent
CONFIG_ROOT = HERE.parent.parent / "config"
# the packages next to this one and their executables: config/<name>.yaml of one of them is
# a node's parameter file
SIBLING_PACKAGES = {p.parent.name for p in HERE.parent.glob("*/package.xml")}
SIBLING_EXECUTABLES = {
    name for p in HERE.parent.glob("*/setup.py")
    for name in re.findall(r'"(\w+) = [\w.]+:\w+"', p.read_text())}


def is_parameter_file(path: Path) -> bool:
    """config/<package>.yaml or config/<executable>.yaml of a package under src/ (that
    package installs it)."""
    return path.parent == CONFIG_ROOT and path.stem in SIBLING_PACKAGES | SIBLING_EXECUTABLES


def config_data_files() -> list[tuple[str, list[str]]]:
    """Every YAML file under the repo's config/ but the node parameter files, as
    share/exoter_core/config/<subdir> entries.

    Source paths are relative to this setup.py's directory (setuptools requires relative
    data_files paths), so they read ../../config/...
    """
    by_dir: dict[str, list[str]] = {}
    for path in sorted(CONFIG_ROOT.rglob("*")):
        if path.is_file() and path.suffix in (".yaml", ".yml") and not is_parameter_file(path):
            rel_dir = path.parent.relative_to(CONFIG_ROOT).as_posix()
            dest = f"share/{PACKAGE}/config" + ("" if rel_dir == "." else f"/{rel_dir}")
            by_dir.setdefault(dest, []).append(
                (Path("..") / ".." / "config" / path.relative_to(CONFIG_ROOT)).as_posix()
            )
    return sorted(by_dir.items())


setup(
    name=PACKAGE,
    version="0.1.0",
    packages=find_packages(exclude=["test", "tests"]),
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
        *config_data_files(),
    ],
    # the compiled physics step (soil model and drives, exoter_core/world/_step_kernel.c): no FMA
    # contraction and no fast-math, so it computes what the Python reference computes
    # the kernel and its pybullet I/O through Bullet's C API (resolved at run time from the
    # loaded pybullet module: no link against it; libdl for glibc before 2.34)
    ext_modules=[Extension(f"{PACKAGE}.world._step_kernel",
                           [f"{PACKAGE}/world/_step_kernel.c", f"{PACKAGE}/world/_bullet_io.c"],
                           depends=[f"{PACKAGE}/world/_bullet_io.h"], libraries=["dl"],
                           extra_compile_args=["-O2", "-ffp-contract=off", "-fno-fast-math",
                                               "-std=c11"])],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="ExoTeR emulator developers",
    maintainer_email="exoter-emulator@example.com",
    description="ROS-free core of the ExoTeR locomotion emulator",
    license="Apache-2.0",
    python_requires=">=3.11",
)
