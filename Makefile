# ExoTeR locomotion-software emulator. `make setup` is idempotent: stamp files make a
# second run with nothing changed take a few seconds.
SHELL := /bin/bash
.SHELLFLAGS := -eo pipefail -c
.DEFAULT_GOAL := help

PYTHON ?= python3.11
VENV := .venv
# Stamps live inside what they stand for: deleting .venv or ros_ws/install redoes that step.
STAMP_REQ := $(VENV)/.stamp-requirements
STAMP_EDIT := $(VENV)/.stamp-editable
STAMP_CMAKE := $(VENV)/.stamp-cmake-paths
STAMP_COLCON := ros_ws/install/.stamp-colcon
STAMP_ACTIVATE := $(VENV)/.stamp-activate
ROS_ENV := scripts/ros_env.sh
PIP := $(VENV)/bin/pip

# Every ament_python package under src/ (their setup.py, setup.cfg, package.xml, markers).
PKG_DIRS := $(patsubst %/setup.py,%,$(wildcard src/*/setup.py))
PKG_FILES := $(wildcard $(addsuffix /setup.py,$(PKG_DIRS)) $(addsuffix /setup.cfg,$(PKG_DIRS)) \
	$(addsuffix /package.xml,$(PKG_DIRS)) $(addsuffix /resource/*,$(PKG_DIRS)))
# C extensions of the Python packages (exoter_core's compiled physics step): built in place by
# the editable install and by colcon (setup.py ext_modules); an edit rebuilds them.
C_SOURCES := $(wildcard src/*/*/*.c src/*/*/*.h src/*/*/*/*.c src/*/*/*/*.h)
# The ament_cmake interface package(s) under src/ (CMakeLists.txt, package.xml, msg files):
# built by the same colcon build, against the venv's ROS wheels (DESIGN.md section 3).
MSG_DIRS := $(patsubst %/CMakeLists.txt,%,$(wildcard src/*/CMakeLists.txt))
MSG_FILES := $(wildcard $(addsuffix /CMakeLists.txt,$(MSG_DIRS)) $(addsuffix /package.xml,$(MSG_DIRS)) \
	$(addsuffix /msg/*.msg,$(MSG_DIRS)))
# exoter_core installs the YAML files under config/ (data_files, symlinked), each node package
# its own parameter file config/<package>.yaml into share/<package>/config, exoter_bringup its
# launch files: a new or removed file needs a rebuild, an edited one does not. CONFIG_LIST
# changes only with the set of names.
CONFIG_FILES := $(shell find config -name '*.yaml' -o -name '*.yml' 2>/dev/null | sort) \
	$(sort $(wildcard src/*/launch/*.launch.py))
CONFIG_LIST := ros_ws/build/.config-files
# src/tf2_msgs stands in for ros2/geometry2's tf2_msgs (/tf), which the PyPI wheels do not
# have; where a real one is installed in the venv prefix it is used and this one not built.
COLCON_SKIP := $(if $(wildcard $(VENV)/share/tf2_msgs/package.xml),--packages-skip tf2_msgs,)

PYTEST_ARGS ?=

.PHONY: help setup test lint demo bench clean FORCE

help:
	@echo "make setup   venv (.venv) + pinned requirements + editable packages + colcon build (ros_ws/)"
	@echo "make test    ruff check + mypy (exoter_core, strict) + pytest tests/ (PYTEST_ARGS='-m \"not graph\"' to skip DDS tests)"
	@echo "make lint    ruff check"
	@echo "make demo    the closed-loop traverse: mode selector + all nodes over DDS on the demo course, vs fixed ND and WW; demo.mp4"
	@echo "make bench   exoter bench sim; exoter bench graph (sim + planner over DDS); exoter bench record; exoter bench traverse; campaign modes"
	@echo "make clean   remove .venv, ros_ws build/install/log"

setup: $(STAMP_COLCON) $(STAMP_ACTIVATE)

$(STAMP_REQ): requirements.txt
	@test -x $(VENV)/bin/python || $(PYTHON) -m venv $(VENV)
	$(PIP) install --quiet --disable-pip-version-check -r requirements.txt
	@touch $@

# Editable installs put the console scripts (`exoter`, ...) on the venv PATH. PEP 660 with the
# venv's own setuptools: the legacy `setup.py develop` path would honour setup.cfg's
# script_dir=$base/lib/<pkg> and hide the scripts from .venv/bin.
$(STAMP_EDIT): $(STAMP_REQ) $(PKG_FILES) $(C_SOURCES)
	$(PIP) install --quiet --disable-pip-version-check --no-deps --no-build-isolation \
		--use-pep517 $(addprefix -e ,$(PKG_DIRS))
	@touch $@

# The wheels' exported CMake targets name the wheel builder's Python and numpy include
# folders; rewrite them to this venv's once per install (a reinstall restores them).
$(STAMP_CMAKE): $(STAMP_REQ) scripts/patch_cmake_paths.py
	$(VENV)/bin/python scripts/patch_cmake_paths.py
	@touch $@

$(CONFIG_LIST): FORCE
	@mkdir -p $(@D)
	@echo '$(CONFIG_FILES)' | cmp -s - $@ || echo '$(CONFIG_FILES)' > $@

# --symlink-install: Python sources and config files are symlinked, so edits need no rebuild;
# package files (setup.py, ...), a message file or a new config file do. Built with the venv's
# colcon and python (the scripts' shebang), not with a previously sourced workspace; the venv is
# the only ament/CMake prefix (the interface package finds rosidl and its typesupports there).
$(STAMP_COLCON): $(STAMP_EDIT) $(STAMP_CMAKE) $(PKG_FILES) $(C_SOURCES) $(MSG_FILES) $(CONFIG_LIST)
	@# colcon leaves symlinks to removed sources behind: drop the dangling ones first
	@find ros_ws/build ros_ws/install ros_ws/config -xtype l -delete 2>/dev/null || true
	cd ros_ws && env -u COLCON_PREFIX_PATH -u PYTHONPATH -u LD_LIBRARY_PATH \
		AMENT_PREFIX_PATH="$(CURDIR)/$(VENV)" CMAKE_PREFIX_PATH="$(CURDIR)/$(VENV)" \
		VIRTUAL_ENV="$(CURDIR)/$(VENV)" PATH="$(CURDIR)/$(VENV)/bin:$$PATH" \
		colcon --log-base log build --symlink-install --event-handlers console_cohesion- summary- \
		$(COLCON_SKIP)
	@touch $@

# `. .venv/bin/activate` gives the project's ROS environment too (scripts/ros_env.bash: the
# workspace, loopback DDS, the RMW), as `scripts/ros_env.sh COMMAND` does: one block at the end
# of the activate script, added once (venv rebuilt: added again).
$(STAMP_ACTIVATE): $(STAMP_REQ) scripts/ros_env.bash
	$(VENV)/bin/python scripts/hook_activate.py $(VENV)/bin/activate scripts/ros_env.bash
	@touch $@

lint: $(STAMP_REQ)
	$(ROS_ENV) ruff check .
	$(ROS_ENV) mypy

# pytest exit codes are not masked: 5 (no tests collected) fails `make test` like a failure.
test: setup
	$(ROS_ENV) ruff check .
	$(ROS_ENV) mypy
	$(ROS_ENV) python -m pytest $(PYTEST_ARGS)

# The main job: the closed-loop traverse of the demo course, every node its own process over
# DDS, recorded; then the same course in fixed ND and fixed WW. Results in out/runs/demo-*/,
# with the adaptive run's video demo.mp4 (rendered from its bag at twice real time) and a
# still of it, demo.png. DEMO_OUT (evaluated once) names the run folder.
DEMO_OUT := out/runs/demo-$(shell date +%Y%m%d-%H%M%S)
demo: setup
	$(ROS_ENV) exoter run config/scenarios/demo.yaml --out $(DEMO_OUT)
	$(ROS_ENV) exoter render $(DEMO_OUT) --out $(DEMO_OUT)/demo.mp4 --speed 2 --fps 15 \
		--still $(DEMO_OUT)/demo.png

bench: setup
	$(ROS_ENV) exoter bench sim
	$(ROS_ENV) exoter bench graph
	$(ROS_ENV) exoter bench record
	$(ROS_ENV) exoter bench traverse
	@echo "== the full mode-comparison campaign (paper protocol, 300 runs): wall time and real-time factor"
	$(ROS_ENV) exoter campaign modes --out out/bench-campaign-modes

clean:
	rm -rf $(VENV) ros_ws/build ros_ws/install ros_ws/log ros_ws/config
	find src tests -name __pycache__ -type d -prune -exec rm -rf {} +
	find src -name '*.egg-info' -type d -prune -exec rm -rf {} +
	find src -name '*.so' -delete
