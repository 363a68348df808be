"""ament_python package of the ExoTeR emulator's orchestration: scenarios, processes, launch."""

from setuptools import find_packages, setup

PACKAGE = "exoter_bringup"

setup(
    name=PACKAGE,
    version="0.1.0",
    packages=find_packages(exclude=["test", "tests"]),
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="ExoTeR emulator developers",
    maintainer_email="exoter-emulator@example.com",
    description="Orchestration of the ExoTeR emulator: scenarios, runner, launch files",
    license="Apache-2.0",
    python_requires=">=3.11",
)
