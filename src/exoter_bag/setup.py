"""ament_python package of the ExoTeR emulator's bags: format, recorder, replay, info, recover."""

from setuptools import find_packages, setup

PACKAGE = "exoter_bag"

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
    description="rosbag2-style MCAP bags of the ExoTeR graph: format, recorder, replay",
    license="Apache-2.0",
    python_requires=">=3.11",
    entry_points={
        "console_scripts": [
            "exoter_recorder = exoter_bag.transport.recorder:main",
            "exoter_replay = exoter_bag.transport.replay:main",
        ],
    },
)
