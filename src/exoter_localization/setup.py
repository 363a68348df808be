"""ament_python package of the ExoTeR localization node."""

from setuptools import find_packages, setup

PACKAGE = "exoter_localization"

setup(
    name=PACKAGE,
    version="0.1.0",
    packages=find_packages(exclude=["test", "tests"]),
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
        # the node's parameter file: config/<package>.yaml of the checkout (setuptools wants
        # a path relative to this file), as get_package_share_directory(PACKAGE)/config/
        (f"share/{PACKAGE}/config", [f"../../config/{PACKAGE}.yaml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="ExoTeR emulator developers",
    maintainer_email="exoter-emulator@example.com",
    description="rclpy node around the ExoTeR onboard localization filter (odometry/filtered)",
    license="Apache-2.0",
    python_requires=">=3.11",
    entry_points={
        "console_scripts": [
            "exoter_localization = exoter_localization.localization_node:main",
        ],
    },
)
