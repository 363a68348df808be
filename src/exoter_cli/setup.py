"""ament_python package of the `exoter` command (subcommands, benchmarks, plots)."""

from setuptools import find_packages, setup

PACKAGE = "exoter_cli"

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
    description="The exoter command of the ExoTeR emulator",
    license="Apache-2.0",
    python_requires=">=3.11",
    entry_points={
        "console_scripts": [
            "exoter = exoter_cli.main:main",
        ],
    },
)
