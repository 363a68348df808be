"""The current audit (exoter_core.evaluation.current_audit, `exoter audit currents`)."""

from __future__ import annotations

import csv
import json
import subprocess
import sys

import numpy as np
import pytest

from exoter_core.config import load_project_config, with_drive_model
from exoter_core.evaluation.current_audit import CAUSES, AuditCase, audit_run, interaction_forces


def test_interaction_forces_split_internal_from_balanced():
    pts = np.array([[0.265, 0.31], [0.265, -0.31], [0.0, 0.31], [0.0, -0.31], [-0.265, 0.31],
                    [-0.265, -0.31]])
    # equal forward forces: they move the rover, none of it is interaction
    same = np.tile([2.0, 0.0], (6, 1))
    assert np.allclose(interaction_forces(pts, same), 0.0, atol=1e-12)
    # front pair pushes, rear pair pulls: no net force, no net yaw moment: all interaction
    fight = np.array([[3.0, 0.0], [3.0, 0.0], [0.0, 0.0], [0.0, 0.0], [-3.0, 0.0], [-3.0, 0.0]])
    assert np.allclose(interaction_forces(pts, fight), fight, atol=1e-12)
    # in general the interaction has zero resultant and zero moment, and the rest is the
    # minimum-norm set with the given resultant (orthogonal to the interaction)
    rng = np.random.default_rng(3)
    f = rng.normal(0.0, 2.0, (6, 2))
    inter = interaction_forces(pts, f)
    p = pts - pts.mean(axis=0)
    assert np.allclose(inter.sum(axis=0), 0.0, atol=1e-12)
    assert abs(np.sum(p[:, 0] * inter[:, 1] - p[:, 1] * inter[:, 0])) < 1e-12
    assert abs(np.sum((f - inter) * inter)) < 1e-12
    assert np.allclose((f - inter).sum(axis=0), f.sum(axis=0))


@pytest.fixture(scope="module")
def config():
    return load_project_config()


@pytest.fixture(scope="module")
def walking_audits(config):
    return {model: audit_run(with_drive_model(config, model),
                             AuditCase(1, 0.0, "wheel_walking"), 4.0, 2.0)
            for model in ("physical", "lossless_gear", "paper_eq8")}


def test_causes_add_up_to_the_measured_charge(walking_audits):
    for model, totals in walking_audits.items():
        allocated = sum(totals.charge.values())
        assert totals.duration == pytest.approx(2.0, abs=0.01)
        assert allocated == pytest.approx(totals.measured_charge, rel=1e-6), model
        groups = {g for g, _ in totals.charge}
        assert {"walking, bracing", "walking, stepping", "wheels, bracing",
                "wheels, stepping", "steering"} <= groups
        assert {c for _, c in totals.charge} == set(CAUSES)


def test_walking_current_is_the_stepping_legs_rotors(walking_audits):
    phys = walking_audits["physical"]
    total = sum(phys.mean_current(g, c) for g, c in phys.charge)
    rotor = sum(phys.mean_current(g, "rotor_planned") for g in ("walking, stepping",
                                                               "wheels, stepping"))
    assert rotor > 0.6 * total  # the reflected rotor inertia, accelerated as planned
    # the old model charged the rotor through 1/e: twice the walking drives' rotor current
    old = walking_audits["lossless_gear"]
    ratio = (old.mean_current("walking, stepping", "rotor_planned")
             / phys.mean_current("walking, stepping", "rotor_planned"))
    assert ratio == pytest.approx(1 / 0.49, rel=0.1)
    # with the paper's Eq. 8 (J_m at the joint) the rotor costs nothing
    eq8 = walking_audits["paper_eq8"]
    assert abs(sum(eq8.mean_current(g, "rotor_planned") for g, _ in eq8.charge)) < 1e-3
    assert eq8.measured_charge < 0.3 * phys.measured_charge


def test_audit_command_writes_table_json_and_figure(tmp_path):
    out = tmp_path / "audit"
    res = subprocess.run([sys.executable, "-m", "exoter_cli.main", "audit", "currents", "--out",
                          str(out), "--terrains", "4", "--modes", "normal_driving",
                          "--duration", "3", "--measure-from", "1.5", "--drive-models",
                          "physical", "paper_eq8"], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stdout + res.stderr
    rows = list(csv.DictReader(open(out / "current_audit.csv")))
    assert {r["drive_model"] for r in rows} == {"physical", "paper_eq8"}
    assert {r["group"] for r in rows} == {"walking", "wheels", "steering"}
    meta = json.loads((out / "current_audit.json").read_text())
    assert len(meta["runs"]) == 2
    for run in meta["runs"]:
        assert run["allocated_current_a"] == pytest.approx(run["mean_current_a"], abs=1e-4)
        part = sum(float(r["mean_current_a"]) for r in rows
                   if r["drive_model"] == run["drive_model"])
        assert part == pytest.approx(run["mean_current_a"], abs=1e-3)
    assert (out / "current_audit.png").stat().st_size > 10_000


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--terrains", "9"], "unknown terrain id 9"),
        (["--duration", "3", "--measure-from", "3"], "--measure-from 3 s must be below"),
        (["--drive-models", "physical", "physical"], "--drive-models lists physical twice"),
        (["--drive-models", "vortex"], "invalid choice"),
        (["--duration", "1.005", "--measure-from", "1.001"], "the run ends at 1 s"),
        (["--drive-model", "physical", "--drive-models", "paper_eq8"], "not both"),
        (["--out", "/etc/hostname/x"], "cannot create it"),
    ],
)
def test_audit_mistakes_are_one_line_errors(tmp_path, args, message):
    out = [] if "--out" in args else ["--out", str(tmp_path / "a")]
    res = subprocess.run([sys.executable, "-m", "exoter_cli.main", "audit", "currents", *out,
                          *args], capture_output=True, text=True, timeout=60)
    assert res.returncode == 2
    assert message in res.stderr
    assert "Traceback" not in res.stderr


def test_moment_arms_reproduce_the_gears_torques(config):
    """The audit's moments of the soil forces about the joint axes (ground_torques) give
    the torques Bullet's gears transmit: steady normal driving on terrain 4, where the
    wheels push against the soil (the leg's own weight and inertia aside)."""
    from exoter_core.config import LEGS
    from exoter_core.evaluation.current_audit import ground_torques
    from exoter_core.rover_model import joint_sets
    from exoter_core.world.sim import ExoterSim, SimSettings

    sets = joint_sets(config.rover)
    with ExoterSim(config, 4, 0.0, SimSettings(seed=0)) as sim:
        sim.set_velocity_targets({n: 0.08 / config.rover.wheel_radius for n in sets.wheels})
        sim.advance(3.0)
        got, want, wheel = [], [], []
        for _ in range(20):
            sim.advance(0.02)
            contacts = sim.wheel_contacts
            centres, _ = sim.joint_frames(list(sets.wheels))
            points = np.vstack([[c.contact_point for c in contacts], centres])
            forces = np.vstack([[c.at_contact for c in contacts], [c.at_axle for c in contacts]])
            torques = ground_torques(sim, [list(sets.wheels), list(sets.walking)], points,
                                     forces, list(LEGS) * 2)
            state = sim.state()
            for name, tau in torques.items():
                got.append(tau)
                want.append(state.effort[state.joint_names.index(name)])
                wheel.append(name in sets.wheels)
    got, want, wheel = np.array(got), np.array(want), np.array(wheel)
    assert np.all(np.abs(want[wheel]) > 0.2)  # the wheels drive (0.35 N m each)
    assert np.sqrt(np.mean((got - want) ** 2)) < 0.03 * np.sqrt(np.mean(want ** 2))


@pytest.mark.parametrize("command", [["campaign", "slip", "--write", "--out", "x"],
                                     ["campaign", "modes", "--write", "--out", "x"],
                                     ["calibrate", "--write", "--out", "x"]])
def test_write_refuses_a_drive_model_other_than_the_configs(tmp_path, command):
    """The installed tables go with config/rover.yaml's drive model: refused before any run."""
    res = subprocess.run([sys.executable, "-m", "exoter_cli.main", *command, "--drive-model",
                          "paper_eq8"], capture_output=True, text=True, timeout=60, cwd=tmp_path)
    assert res.returncode == 2
    assert "--drive-model paper_eq8 (the config's: physical)" in res.stderr
    assert "Traceback" not in res.stderr and not (tmp_path / "x").exists()


def test_bench_graph_refuses_a_drive_model():
    res = subprocess.run([sys.executable, "-m", "exoter_cli.main", "bench", "graph",
                          "--drive-model", "paper_eq8"], capture_output=True, text=True,
                         timeout=60)
    assert res.returncode == 2 and "applies in-process" in res.stderr
