"""ament_python package of the ExoTeR emulator's visualisation: the path marker node, the
state publisher (the links on /tf), the Foxglove WebSocket bridge and the headless renderer of
recorded runs."""

from setuptools import find_packages, setup

PACKAGE = "exoter_viz"

setup(
    name=PACKAGE,
    version="0.1.0",
    packages=find_packages(exclude=["test", "tests"]),
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
        # the nodes' parameter files, config/<executable>.yaml of the checkout
        (f"share/{PACKAGE}/config", ["../../config/exoter_path_marker.yaml",
                                     "../../config/exoter_foxglove_bridge.yaml",
                                     "../../config/exoter_state_publisher.yaml"]),
    ],
    install_requires=["setuptools"],
    zip_safe=True,
    maintainer="ExoTeR emulator developers",
    maintainer_email="exoter-emulator@example.com",
    description="Visualisation of the ExoTeR graph: path markers, Foxglove bridge, run videos",
    license="Apache-2.0",
    python_requires=">=3.11",
    entry_points={
        "console_scripts": [
            "exoter_path_marker = exoter_viz.path_marker_node:main",
            "exoter_foxglove_bridge = exoter_viz.foxglove_bridge.node:main",
            "exoter_state_publisher = exoter_viz.state_publisher_node:main",
        ],
    },
)
