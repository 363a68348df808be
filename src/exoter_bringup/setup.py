"""ament_python package of the ExoTeR emulator's orchestration: scenarios, processes, launch."""

from pathlib import Path

from setuptools import find_packages, setup

PACKAGE = "exoter_bringup"
HERE = Path(__file__).resolve().parent
# `ros2 launch exoter_bringup <file>`: sim.launch.py, traverse.launch.py (paths relative to here)
LAUNCH_FILES = sorted(f"launch/{p.name}" for p in (HERE / "launch").glob("*.launch.py"))

setup(
    name=PACKAGE,
    version="0.1.0",
    packages=find_packages(exclude=["test", "tests"]),
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
        (f"share/{PACKAGE}/launch", LAUNCH_FILES),
    ],
    install_requires=["setuptools"],
    entry_points={
        "console_scripts": [
            # several nodes in one process (exoter_bringup.node_container)
            "exoter_node_container = exoter_bringup.node_container:main",
        ],
    },
    zip_safe=True,
    maintainer="ExoTeR emulator developers",
    maintainer_email="exoter-emulator@example.com",
    description="Orchestration of the ExoTeR emulator: scenarios, runner, launch files",
    license="Apache-2.0",
    python_requires=">=3.11",
)
