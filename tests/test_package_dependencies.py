"""Every package.xml declares what its package's Python code imports, and the layering holds.

Read with ``ast`` (nothing is imported, no DDS): every ``import`` and ``from ... import`` in
``src/<pkg>/<pkg>/**/*.py`` and ``src/<pkg>/launch/*.py`` (also those inside functions and
``if TYPE_CHECKING:`` blocks: an import is a dependency wherever it is), each top-level module
mapped to the package that provides it:

* a project package (a folder under ``src/`` with a package.xml), or a ROS package
  (``rclpy``, the message packages ``*_msgs`` / ``*_srvs`` / ``*_interfaces``, the rest of
  :data:`ROS_PACKAGES`): the key is its own name;
* a third-party library: its rosdep key in :data:`ROSDEP_KEYS`, or, for a library with no
  rosdep key that installs from PyPI (:data:`PIP_ONLY`), an XML comment in the package.xml
  naming it (a ROS user has to be told to pip-install it);
* the standard library (``sys.stdlib_module_names``) and the package itself: nothing.

A module in none of these fails the test until it is added to a table here. The rules:

(a) an import whose key the package.xml does not declare as ``depend`` or ``exec_depend``;
(b) a node package imports only exoter_core, exoter_ros_common, message packages, rclpy and
    third-party libraries: never another node package, exoter_bag, exoter_bringup or exoter_cli
    (nodes talk over topics, not through each other's modules);
(c) exoter_core imports no ROS package (no rclpy, no message package);
(d) exoter_bag's ``storage/`` (the bag format) imports no rclpy and no message package.
"""

from __future__ import annotations

import ast
import re
import sys
import xml.etree.ElementTree as ET
from collections.abc import Iterator, Mapping, Set
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]
SRC = REPO_ROOT / "src"

NODE_PACKAGES = frozenset(
    {"exoter_sim_node", "exoter_planner", "exoter_slip_estimator", "exoter_mode_selector",
     "exoter_localization"})
# project packages every node package may import
NODE_MAY_IMPORT = frozenset({"exoter_core", "exoter_ros_common"})
# package -> the subfolders of its Python package that must not import ROS ("" = all of it)
ROS_FREE: dict[str, tuple[str, ...]] = {"exoter_core": ("",), "exoter_bag": ("storage",)}

# ROS packages imported by their own name (message packages are recognised by MESSAGE_PACKAGE).
ROS_PACKAGES = frozenset({
    "rclpy", "ament_index_python", "launch", "launch_ros", "rosidl_runtime_py",
    "rosidl_parser", "rosbag2_py", "rpyutils",
})
MESSAGE_PACKAGE = re.compile(r"^[a-z][a-z0-9_]*_(msgs|srvs|interfaces)$")
# What a ROS-free part may still import of ROS: ament_index_python only reads the ament
# resource index (files under AMENT_PREFIX_PATH; no middleware, no messages), and
# exoter_core.config imports it lazily, inside a try, to find share/exoter_core/config in an
# installed workspace; without it (pip install, source checkout) the core works the same.
ROS_FREE_MAY_IMPORT = frozenset({"ament_index_python"})

# Third-party Python modules -> rosdep keys (the keys of rosdistro's rosdep/python.yaml).
ROSDEP_KEYS: dict[str, str] = {
    "numpy": "python3-numpy",
    "yaml": "python3-yaml",
    "matplotlib": "python3-matplotlib",
    "pybullet": "python3-pybullet",  # the key installs it with pip
    "zstandard": "python3-zstandard",
    "lz4": "python3-lz4",
    "pytest": "python3-pytest",
    "PIL": "python3-pil",  # Pillow: the overlay of exoter render's frames
}
# Third-party modules with no rosdep key: from PyPI (requirements.txt). The package.xml must
# name the module in a comment, so a ROS user knows to pip-install it.
PIP_ONLY: dict[str, str] = {
    "mcap": "mcap",  # the MCAP record layer of the bag format
    "distributed": "distributed",  # dask's scheduler client (exoter campaign --scheduler)
    "dask": "dask",
    "foxglove": "foxglove-sdk",  # the WebSocket server of exoter_foxglove_bridge
    "imageio_ffmpeg": "imageio-ffmpeg",  # the MP4 encoder of exoter render (its own ffmpeg)
}

# Known node-to-node imports, (importing package, imported module) -> why it is tolerated.
# Removed by the typed-messages change: the estimate and the gait state then travel as typed
# messages, and these two imports (and this allow-list) go. Nothing else belongs here.
KNOWN_NODE_TO_NODE: dict[tuple[str, str], str] = {}


@dataclass(frozen=True)
class Import:
    file: Path
    line: int
    module: str  # dotted, absolute

    @property
    def top(self) -> str:
        return self.module.split(".")[0]


@dataclass(frozen=True)
class Finding:
    package: str
    imp: Import
    problem: str
    rule: str  # "declared", "node-to-node", "ros-free"

    def __str__(self) -> str:
        try:
            where = self.imp.file.relative_to(REPO_ROOT)
        except ValueError:
            where = self.imp.file
        return f"{where}:{self.imp.line}: import {self.imp.module}: {self.problem}"


def imports_in(path: Path) -> Iterator[Import]:
    """Every absolute import in ``path``, at any depth (functions, TYPE_CHECKING, try)."""
    tree = ast.parse(path.read_text(), filename=str(path))
    for node in sorted(ast.walk(tree), key=lambda n: getattr(n, "lineno", 0)):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield Import(path, node.lineno, alias.name)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield Import(path, node.lineno, node.module)
        # relative imports (level > 0) stay inside the package


def python_files(pkg_dir: Path) -> list[Path]:
    """The package's Python code: its Python package and its launch files."""
    files = sorted((pkg_dir / pkg_dir.name).rglob("*.py"))
    return files + sorted((pkg_dir / "launch").glob("*.py"))


@dataclass(frozen=True)
class Manifest:
    name: str
    declared: frozenset[str]  # depend and exec_depend
    comments: str  # the text of every XML comment

    @classmethod
    def read(cls, path: Path) -> Manifest:
        root = ET.parse(path, parser=ET.XMLParser(
            target=ET.TreeBuilder(insert_comments=True))).getroot()
        declared = frozenset(
            (el.text or "").strip() for el in root if el.tag in ("depend", "exec_depend"))
        comments = " ".join(el.text or "" for el in root.iter() if el.tag is ET.Comment)
        return cls((root.findtext("name") or "").strip(), declared, comments)


def is_ros(module: str) -> bool:
    return module in ROS_PACKAGES or bool(MESSAGE_PACKAGE.match(module))


def check_package(pkg_dir: Path, project: Set[str],
                  node_packages: Set[str] = NODE_PACKAGES,
                  node_may_import: Set[str] = NODE_MAY_IMPORT,
                  ros_free: Mapping[str, tuple[str, ...]] | None = None,
                  allowed: Mapping[tuple[str, str], str] | None = None) -> list[Finding]:
    """The findings of one package (``src/<pkg>`` with package.xml); ``project``: the names
    of all project packages; ``allowed``: node-to-node imports to tolerate."""
    ros_free = ROS_FREE if ros_free is None else ros_free
    allowed = {} if allowed is None else allowed
    pkg = pkg_dir.name
    manifest = Manifest.read(pkg_dir / "package.xml")
    assert manifest.name == pkg, f"{pkg_dir}/package.xml: <name> is {manifest.name!r}"
    ros_free_dirs = [pkg_dir / pkg / sub for sub in ros_free.get(pkg, ())]
    findings: list[Finding] = []
    for path in python_files(pkg_dir):
        for imp in imports_in(path):
            top = imp.top
            if top == pkg or top in sys.stdlib_module_names or top == "__future__":
                continue
            # (c), (d): ROS-free parts
            if (is_ros(top) and top not in ROS_FREE_MAY_IMPORT
                    and any(path.is_relative_to(d) for d in ros_free_dirs)):
                part = pkg if pkg_dir / pkg in ros_free_dirs else \
                    f"{pkg}/{path.parent.relative_to(pkg_dir / pkg).parts[0]}/"
                findings.append(Finding(pkg, imp, f"{part} must not import ROS ({top})",
                                        "ros-free"))
            # (b): node packages talk over topics, not through each other's modules
            if (pkg in node_packages and top in project and top not in node_may_import
                    and not MESSAGE_PACKAGE.match(top)):
                key = (pkg, imp.module)
                if key not in allowed:
                    findings.append(Finding(
                        pkg, imp, f"node package {pkg} must not import {top} (a node may "
                        f"import only {', '.join(sorted(node_may_import))}, message packages, "
                        "rclpy and third-party libraries)", "node-to-node"))
            # (a): declared in package.xml
            if top in project or is_ros(top):
                key = top
            elif top in ROSDEP_KEYS:
                key = ROSDEP_KEYS[top]
            elif top in PIP_ONLY:
                if PIP_ONLY[top] not in manifest.comments:
                    findings.append(Finding(
                        pkg, imp, f"{top} has no rosdep key (pip): {pkg}/package.xml must name "
                        f"'{PIP_ONLY[top]}' in a comment", "declared"))
                continue
            else:
                findings.append(Finding(
                    pkg, imp, f"unknown module {top!r}: map it in "
                    "tests/test_package_dependencies.py (ROSDEP_KEYS, PIP_ONLY or ROS_PACKAGES)",
                    "declared"))
                continue
            if key not in manifest.declared:
                findings.append(Finding(
                    pkg, imp, f"{pkg}/package.xml does not declare <exec_depend>{key}"
                    "</exec_depend>", "declared"))
    return findings


def project_packages(src: Path) -> dict[str, Path]:
    return {p.parent.name: p.parent for p in sorted(src.glob("*/package.xml"))}


def check_tree(src: Path, **kwargs) -> list[Finding]:
    packages = project_packages(src)
    return [f for pkg_dir in packages.values()
            for f in check_package(pkg_dir, set(packages), **kwargs)]


def used_allowances(src: Path) -> set[tuple[str, str]]:
    """The KNOWN_NODE_TO_NODE entries the tree still needs."""
    findings = check_tree(src, allowed={})
    return {(f.package, f.imp.module) for f in findings if f.rule == "node-to-node"}


# -- the project -----------------------------------------------------------------------------
def test_project_packages_found() -> None:
    packages = project_packages(SRC)
    assert NODE_PACKAGES | {"exoter_core", "exoter_ros_common", "exoter_bag", "exoter_bringup",
                            "exoter_cli"} <= set(packages)
    for pkg_dir in packages.values():
        if (pkg_dir / "setup.py").is_file():
            assert python_files(pkg_dir), f"no Python files found in {pkg_dir}"


@pytest.mark.parametrize("rule", ["declared", "node-to-node", "ros-free"])
def test_project_packages(rule: str) -> None:
    findings = [f for f in check_tree(SRC, allowed=KNOWN_NODE_TO_NODE) if f.rule == rule]
    assert not findings, "\n".join(str(f) for f in findings)


def test_known_node_to_node_imports_are_still_there() -> None:
    """An allow-list entry whose import is gone must go too (the list only shrinks)."""
    stale = set(KNOWN_NODE_TO_NODE) - used_allowances(SRC)
    assert not stale, ("KNOWN_NODE_TO_NODE lists imports that no longer exist: remove "
                       f"{sorted(stale)}")


# -- the checker itself, on a synthetic tree ------------------------------------------------
def _package(src: Path, name: str, depends: list[str], files: dict[str, str],
             comment: str = "") -> None:
    pkg = src / name
    (pkg / name).mkdir(parents=True)
    deps = "\n".join(f"  <exec_depend>{d}</exec_depend>" for d in depends)
    (pkg / "package.xml").write_text(
        f'<?xml version="1.0"?>\n<package format="3">\n  <name>{name}</name>\n{deps}\n'
        f"  <!-- {comment} -->\n</package>\n")
    (pkg / "setup.py").write_text("")
    (pkg / name / "__init__.py").write_text("")
    for rel, text in files.items():
        (pkg / name / rel).parent.mkdir(parents=True, exist_ok=True)
        (pkg / name / rel).write_text(text)


def _clean_tree(src: Path) -> None:
    _package(src, "core", ["python3-numpy"], {"a.py": "import os\nimport numpy as np\n"})
    _package(src, "node_a", ["core", "rclpy", "std_msgs"], {
        "n.py": "import rclpy\nfrom std_msgs.msg import String\nfrom core import a\n"
                "from . import helpers\n",
        "helpers.py": "def f():\n    from node_a import n\n    return n\n"})
    _package(src, "node_b", ["rclpy"], {"m.py": "import rclpy\n"})
    _package(src, "bag", ["python3-yaml"], {"storage/fmt.py": "import yaml\nimport mcap\n",
                                            "transport/rec.py": "import json\n"},
             comment="mcap: from PyPI")


def _check(src: Path, **kwargs) -> list[Finding]:
    kwargs.setdefault("node_packages", {"node_a", "node_b"})
    kwargs.setdefault("node_may_import", {"core"})
    kwargs.setdefault("ros_free", {"core": ("",), "bag": ("storage",)})
    return check_tree(src, **kwargs)


def test_checker_passes_a_clean_tree(tmp_path: Path) -> None:
    _clean_tree(tmp_path)
    assert _check(tmp_path) == []


def test_checker_finds_an_undeclared_import(tmp_path: Path) -> None:
    _clean_tree(tmp_path)
    # inside a function, and a third-party module mapped to its rosdep key
    (tmp_path / "node_b" / "node_b" / "late.py").write_text(
        "def f():\n    import numpy\n    from sensor_msgs.msg import Imu\n")
    findings = _check(tmp_path)
    assert [(f.rule, f.imp.module, f.imp.line) for f in findings] == [
        ("declared", "numpy", 2), ("declared", "sensor_msgs.msg", 3)]
    text = str(findings[0])
    assert "node_b/late.py:2" in text and "<exec_depend>python3-numpy</exec_depend>" in text


def test_checker_finds_a_pip_only_module_without_a_comment(tmp_path: Path) -> None:
    _clean_tree(tmp_path)
    (tmp_path / "core" / "core" / "b.py").write_text("import mcap\nimport frobnicate\n")
    problems = [f.problem for f in _check(tmp_path)]
    assert len(problems) == 2
    assert "must name 'mcap' in a comment" in problems[0]
    assert "unknown module 'frobnicate'" in problems[1]


def test_checker_finds_a_node_to_node_import(tmp_path: Path) -> None:
    _clean_tree(tmp_path)
    # declared in package.xml: still a layering violation
    (tmp_path / "node_b" / "package.xml").write_text(
        (tmp_path / "node_b" / "package.xml").read_text().replace(
            "<exec_depend>rclpy", "<exec_depend>node_a</exec_depend>\n  <exec_depend>rclpy"))
    (tmp_path / "node_b" / "node_b" / "x.py").write_text("from node_a.helpers import f\n")
    findings = _check(tmp_path)
    assert [(f.rule, f.package, f.imp.module) for f in findings] == [
        ("node-to-node", "node_b", "node_a.helpers")]
    assert "node package node_b must not import node_a" in str(findings[0])
    # the allow-list names exactly that import
    assert _check(tmp_path, allowed={("node_b", "node_a.helpers"): "known"}) == []
    assert _check(tmp_path, allowed={("node_b", "node_a.other"): "known"}) != []


def test_checker_finds_ros_in_ros_free_parts(tmp_path: Path) -> None:
    _clean_tree(tmp_path)
    for pkg in ("core", "bag"):
        xml = tmp_path / pkg / "package.xml"
        xml.write_text(xml.read_text().replace(
            "</package>", "<exec_depend>rclpy</exec_depend><exec_depend>nav_msgs"
                          "</exec_depend></package>"))
    (tmp_path / "core" / "core" / "r.py").write_text("def f():\n    import rclpy\n")
    (tmp_path / "bag" / "bag" / "storage" / "q.py").write_text(
        "from nav_msgs.msg import Odometry\n")
    (tmp_path / "bag" / "bag" / "transport" / "ok.py").write_text("import rclpy\n")
    findings = _check(tmp_path)
    assert [(f.rule, f.package, f.imp.module) for f in findings] == [
        ("ros-free", "bag", "nav_msgs.msg"), ("ros-free", "core", "rclpy")]
    assert "bag/storage/ must not import ROS" in str(findings[0])


# -- inside exoter_core: what runs on the rover against what only the simulation knows ------
CORE = SRC / "exoter_core" / "exoter_core"
# the shared leaves: modules at the top of exoter_core, known to both sides
SHARED_LEAVES = frozenset({"config", "rover_model", "centreline", "geometry", "cost", "metrics",
                           "protocols", "palette", "urdf_kinematics", "tick_timing"})
READING_TYPES = "sensors.readings"  # what the onboard software reads of the sensors
# the part of exoter_core a module is in -> the parts it may import (evaluation: any)
CORE_MAY_IMPORT: dict[str, frozenset[str]] = {
    "shared": frozenset({"shared"}),
    READING_TYPES: frozenset({"shared", READING_TYPES}),
    "world": frozenset({"shared", "world"}),
    "sensors": frozenset({"shared", "world", "sensors", READING_TYPES}),
    "onboard": frozenset({"shared", "onboard", READING_TYPES}),
}
# the onboard node packages: they run on the rover, so they keep the onboard rule
ONBOARD_NODE_PACKAGES = frozenset({"exoter_planner", "exoter_slip_estimator",
                                   "exoter_mode_selector", "exoter_localization"})
# Known exceptions, (file relative to src/, imported module) -> why. Nothing else belongs here.
KNOWN_CORE_EXCEPTIONS: dict[tuple[str, str], str] = {
    ("exoter_planner/exoter_planner/path_follower_node.py", "exoter_core.world.course"):
        "the path follower reads the course file it is told to follow and uses only its "
        "centreline (the path), never its terrains",
}


def core_part(module: str) -> str:
    """The part of exoter_core that ``exoter_core.<...>`` is in: shared, world, sensors,
    sensors.readings, onboard or evaluation ('' for the package itself)."""
    parts = module.split(".")[1:]
    if not parts:
        return ""
    if parts[0] in SHARED_LEAVES:
        return "shared"
    if parts[:2] == ["sensors", "readings"]:
        return READING_TYPES
    return parts[0]


def core_findings(core: Path, src: Path, node_dirs: list[Path],
                  exceptions: Mapping[tuple[str, str], str]) -> list[str]:
    """Every import of exoter_core that breaks :data:`CORE_MAY_IMPORT`, in the core (``core``,
    its package folder) and in the onboard node packages (``node_dirs``: they may import what
    ``onboard`` may)."""
    found = []
    files = [(p, core_part("exoter_core." + ".".join(
        p.relative_to(core).with_suffix("").parts))) for p in sorted(core.rglob("*.py"))]
    files += [(p, "onboard") for d in node_dirs for p in python_files(d)]
    for path, part in files:
        may = CORE_MAY_IMPORT.get(part)
        if may is None:  # evaluation, and the package's face
            continue
        for imp in imports_in(path):
            if imp.top != "exoter_core":
                continue
            target = core_part(imp.module)
            if target in may or target == "" or (
                    str(path.relative_to(src)), imp.module) in exceptions:
                continue
            found.append(f"{path.relative_to(src)}:{imp.line}: import {imp.module}: {part} "
                         f"must not import {target} (it may import {', '.join(sorted(may))})")
    return found


def test_core_layers() -> None:
    """onboard imports only itself, the shared leaves and the sensors' reading types; world and
    sensors never import onboard or evaluation; the onboard nodes keep the onboard rule."""
    found = core_findings(CORE, SRC, [SRC / p for p in sorted(ONBOARD_NODE_PACKAGES)],
                          KNOWN_CORE_EXCEPTIONS)
    assert not found, "\n".join(found)


def test_core_layers_cover_every_module() -> None:
    """Every module of exoter_core is in a known part: a new top-level module is a shared leaf
    only when the table here says so."""
    parts = {core_part("exoter_core." + ".".join(p.relative_to(CORE).with_suffix("").parts))
             for p in CORE.rglob("*.py")}
    assert parts <= set(CORE_MAY_IMPORT) | {"evaluation", "", "__init__"}, parts


def test_known_core_exceptions_are_still_there() -> None:
    stale = [key for key in KNOWN_CORE_EXCEPTIONS
             if core_findings(CORE, SRC, [SRC / p for p in sorted(ONBOARD_NODE_PACKAGES)],
                              {k: v for k, v in KNOWN_CORE_EXCEPTIONS.items() if k != key})
             == []]
    assert not stale, f"KNOWN_CORE_EXCEPTIONS lists imports that no longer exist: {stale}"


def test_core_layers_checker_finds_an_onboard_import_of_the_world(tmp_path: Path) -> None:
    core = tmp_path / "exoter_core" / "exoter_core"
    files = {
        "onboard/planning/gait.py": "from exoter_core.config import LEGS\n"
                                    "from exoter_core.sensors.readings import VoSample\n"
                                    "from exoter_core.onboard.estimation import x\n",
        "onboard/selection/bad.py": "def f():\n    from exoter_core.world.sim import ExoterSim\n",
        "world/sim.py": "from exoter_core.evaluation.runs import run\n",
        "sensors/suite.py": "from exoter_core.world.sim import SimState\n",
        "sensors/readings.py": "from exoter_core.sensors.suite import SensorSuite\n",
        "evaluation/runs.py": "from exoter_core.world.sim import ExoterSim\n",
        "geometry.py": "from exoter_core.onboard.planning.gait import MODES\n",
    }
    for rel, text in files.items():
        (core / rel).parent.mkdir(parents=True, exist_ok=True)
        (core / rel).write_text(text)
    node = tmp_path / "exoter_planner"
    (node / "exoter_planner").mkdir(parents=True)
    (node / "exoter_planner" / "n.py").write_text("from exoter_core.evaluation.runs import r\n")
    found = core_findings(core, tmp_path, [node], {})
    assert [f.split(": import ")[0] for f in found] == [
        "exoter_core/exoter_core/geometry.py:1",
        "exoter_core/exoter_core/onboard/selection/bad.py:2",
        "exoter_core/exoter_core/sensors/readings.py:1",
        "exoter_core/exoter_core/world/sim.py:1",
        "exoter_planner/exoter_planner/n.py:1",
    ]
    assert "onboard must not import world" in found[1]
    allowed = {("exoter_planner/exoter_planner/n.py", "exoter_core.evaluation.runs"): "known"}
    assert len(core_findings(core, tmp_path, [node], allowed)) == 4
