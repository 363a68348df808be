"""Figures of the paper, regenerated from our own runs (matplotlib, Agg backend)."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from exoter_core.config import ProjectConfig
from exoter_core.evaluation.runs import run_planned
from exoter_core.onboard.planning.gait import WHEEL_WALKING
from exoter_core.rover_model import walking_joint, wheel_joint
from exoter_core.world.sim import SimSettings


def plot_gait(config: ProjectConfig, out: Path, terrain: int = 1, duration: float = 10.0,
              leg: str = "fl", physics_rate: float = 500.0) -> dict[str, Path]:
    """Figs. 7 and 8: planned vs simulated walking-joint and wheel velocities, body speed."""
    out.mkdir(parents=True, exist_ok=True)
    run = run_planned(config, terrain, 0.0, WHEEL_WALKING, duration,
                      SimSettings(physics_rate_hz=physics_rate), keep_states=True)
    t = run.samples.t
    names = run.states[0].joint_names
    iw, iwh = names.index(walking_joint(leg)), names.index(wheel_joint(leg))
    planned_walk = np.array([o.targets[walking_joint(leg)] for o in run.outputs])
    planned_wheel = np.array([o.targets[wheel_joint(leg)] for o in run.outputs])
    sim_walk = np.array([s.velocity[iw] for s in run.states])
    sim_wheel = np.array([s.velocity[iwh] for s in run.states])
    # body speed along the heading
    speed = []
    for s in run.states:
        x, y, z, w = s.base_orientation_xyzw
        heading = np.array([1 - 2 * (y * y + z * z), 2 * (x * y + z * w)])
        speed.append(float(heading @ s.base_linear_velocity_world[:2]))
    planned_speed = np.array([o.state.body_speed for o in run.outputs])

    # commands are held for the control period that follows their stamp
    fig7, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    ax1.step(t, planned_walk, where="post", color="tab:orange", label="planned (command)")
    ax1.plot(t, sim_walk, color="tab:blue", label="simulated")
    ax1.set_ylabel(f"{leg} walking joint (rad/s)")
    ax1.legend(loc="upper right")
    ax2.step(t, planned_wheel, where="post", color="tab:orange", label="planned (command)")
    ax2.plot(t, sim_wheel, color="tab:blue", label="simulated")
    ax2.set_ylabel(f"{leg} wheel (rad/s)")
    ax2.set_xlabel("time (s)")
    fig7.suptitle(f"Wheel walking on terrain {terrain}: joint velocities (cf. paper Fig. 7)")
    fig7.tight_layout()
    p7 = out / "fig07_gait_joint_velocities.png"
    fig7.savefig(p7, dpi=110)
    plt.close(fig7)

    fig8, ax = plt.subplots(figsize=(9, 3.5))
    ax.step(t, planned_speed, where="post", color="tab:orange", label="planned")
    ax.plot(t, speed, color="tab:blue", label="simulated (ground truth)")
    mean = float(np.linalg.norm(run.samples.base_position[-1, :2]
                                - run.samples.base_position[0, :2])) / duration
    ax.axhline(mean, color="gray", ls="--", lw=1, label=f"mean {mean:.4f} m/s")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("body speed (m/s)")
    ax.legend(loc="lower right")
    ax.set_title(f"Wheel walking on terrain {terrain}: body speed (cf. paper Fig. 8)")
    fig8.tight_layout()
    p8 = out / "fig08_gait_body_speed.png"
    fig8.savefig(p8, dpi=110)
    plt.close(fig8)
    if not math.isfinite(mean):
        raise RuntimeError("non-finite mean speed")
    return {"fig7": p7, "fig8": p8, "mean_speed": mean}  # type: ignore[dict-item]
