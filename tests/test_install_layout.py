"""What the packages install (their setup.py data_files, and the colcon workspace after
`make setup`): each node package its own parameter file into share/<pkg>/config, exoter_core
the project data of config/ but no node parameter file. Fast: setup.py is run with
setuptools.setup replaced (nothing is built)."""

from __future__ import annotations

import runpy
from pathlib import Path
from typing import Any

import pytest
import setuptools

from exoter_bringup.orchestration.registry import NODES

REPO_ROOT = Path(__file__).resolve().parents[1]
SRC = REPO_ROOT / "src"
CONFIG = REPO_ROOT / "config"
INSTALL = REPO_ROOT / "ros_ws" / "install"
NODE_PACKAGES = sorted({spec.package for spec in NODES.values()})


def setup_kwargs(package: str, monkeypatch: pytest.MonkeyPatch) -> dict[str, Any]:
    """The keyword arguments src/<package>/setup.py passes to setuptools.setup."""
    captured: dict[str, Any] = {}
    monkeypatch.setattr(setuptools, "setup", lambda **kwargs: captured.update(kwargs))
    monkeypatch.chdir(SRC / package)
    runpy.run_path(str(SRC / package / "setup.py"))
    return captured


def installed(package: str, monkeypatch: pytest.MonkeyPatch) -> dict[str, Path]:
    """share/... destination -> source file (resolved) of the package's data_files."""
    out = {}
    for dest, files in setup_kwargs(package, monkeypatch)["data_files"]:
        for f in files:
            out[f"{dest}/{Path(f).name}"] = (SRC / package / f).resolve()
    return out


def test_registry_parameter_files_are_named_after_their_package() -> None:
    assert NODE_PACKAGES == ["exoter_localization", "exoter_mode_selector", "exoter_planner",
                             "exoter_sim_node", "exoter_slip_estimator", "exoter_viz"]
    for spec in NODES.values():  # named after the node's executable (its package's own)
        assert spec.params_file == f"{spec.executable}.yaml"
        assert (CONFIG / spec.params_file).is_file()


@pytest.mark.parametrize("package", NODE_PACKAGES)
def test_node_package_installs_its_parameter_file(package: str,
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    files = installed(package, monkeypatch)
    executables = sorted(s.executable for s in NODES.values() if s.package == package)
    dests = [f"share/{package}/config/{name}.yaml" for name in executables]
    for dest, name in zip(dests, executables, strict=True):
        assert files.get(dest) == CONFIG / f"{name}.yaml"
    # nothing else of config/ (the project data is exoter_core's)
    assert sorted(d for d, src in files.items() if src.is_relative_to(CONFIG)) == dests


def test_core_installs_the_project_data_but_no_parameter_file(
        monkeypatch: pytest.MonkeyPatch) -> None:
    files = installed("exoter_core", monkeypatch)
    from_config = {src for src in files.values() if src.is_relative_to(CONFIG)}
    yaml_files = {p.resolve() for p in CONFIG.rglob("*.y*ml")}
    parameter_files = {(CONFIG / spec.params_file).resolve() for spec in NODES.values()}
    assert from_config == yaml_files - parameter_files
    for name in ("rover.yaml", "terrains.yaml", "locomotion.yaml", "courses/demo.yaml",
                 "scenarios/demo.yaml", "blm_table.yaml", "slip_correction.yaml"):
        assert files[f"share/exoter_core/config/{name}"] == (CONFIG / name).resolve()


@pytest.mark.skipif(not INSTALL.is_dir(), reason="no colcon workspace ros_ws/install: run "
                    "'make setup' to check what colcon installs")
@pytest.mark.parametrize("name", sorted(NODES))
def test_colcon_installed_the_parameter_file(name: str) -> None:
    spec = NODES[name]
    installed_file = (INSTALL / spec.package / "share" / spec.package / "config"
                      / f"{spec.executable}.yaml")
    assert installed_file.is_file(), f"{installed_file} missing: run 'make setup'"
    assert installed_file.read_text() == (CONFIG / f"{spec.executable}.yaml").read_text()
    assert (INSTALL / "exoter_core" / "share" / "exoter_core" / "config" / "rover.yaml").is_file()


@pytest.mark.parametrize("name", sorted(NODES))
def test_a_config_folder_without_parameter_files_falls_back_to_the_installed_ones(
        name: str, tmp_path: Path) -> None:
    """A config folder of the user's (or share/exoter_core/config of an installed workspace)
    holds no node parameter file: the node's own installed copy is used."""
    from exoter_bringup.orchestration.registry import known_parameters, parameter_file

    if not (INSTALL / NODES[name].package).is_dir():
        pytest.skip("ros_ws/install not built (make setup)")
    spec = NODES[name]
    assert parameter_file(spec, CONFIG) == CONFIG / spec.params_file  # the source tree first
    found = parameter_file(spec, tmp_path)
    assert found is not None and found.is_file() and found.parent.name == "config"
    assert found.resolve() == (CONFIG / spec.params_file).resolve()  # symlinked install
    assert "share" in found.parts and spec.package in found.parts
    assert known_parameters(spec, tmp_path) == known_parameters(spec, CONFIG)
