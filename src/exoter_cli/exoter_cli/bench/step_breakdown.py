"""The physics step's breakdown for ``exoter bench sim`` (ExoterSim.step_breakdown): where a
step's time goes, so the next regression shows which part grew."""

from __future__ import annotations

# (key, label) in the order of the step, the I/O first, grouped; the labels of the I/O in C
# (CompiledStep.run through Bullet's C API) and through pybullet's Python functions
IO_PARTS_C = (("state", "state request (6 wheel links + 18 drive joints, one command)"),
              ("forces", "external forces (one command per force, 2 per loaded wheel)"),
              ("motor_targets", "velocity targets (one command, 18 drives)"),
              ("joint_states", "the last step's joint states (once per run)"))
IO_PARTS_PYBULLET = (("state", "link states (getLinkStates, 6 wheels)"),
                     ("forces", "external forces (applyExternalForce, 2 per loaded wheel)"),
                     ("motor_targets", "motor targets (setJointMotorControlArray)"),
                     ("joint_states", "joint states (getJointStates, 18 drives)"))
MODEL_PARTS = (("soil", "soil model, 6 wheels (compiled)"),
               ("drives", "drives, 18 (compiled)"))


def step_breakdown_lines(parts: dict[str, float], steps: int) -> list[str]:
    """The report's lines: microseconds per step of each part of an instrumented pass of
    ``steps`` steps (the timers cost a little: their share is in 'loop and timers')."""
    in_c = parts.get("in_c", 0.0) > 0.0
    io_parts = IO_PARTS_C if in_c else IO_PARTS_PYBULLET
    us = {key: value * 1e6 for key, value in parts.items() if key != "in_c"}
    io = sum(us[key] for key, _ in io_parts)
    model = sum(us[key] for key, _ in MODEL_PARTS)
    rest = us["total"] - io - model - us["step_simulation"]
    how = ("the whole step in C: Bullet's C API" if in_c
           else "pybullet's Python functions (a bent course or the GUI)")
    lines = [f"  breakdown, us per step (a pass of {steps} steps with a timer around each part; "
             f"I/O through {how}):",
             f"    stepSimulation (Bullet's multibody dynamics)  {us['step_simulation']:7.1f}",
             f"    I/O with Bullet                               {io:7.1f}"]
    lines += [f"      {label:<58s}{us[key]:7.1f}" for key, label in io_parts]
    lines.append(f"    soil model and drives                         {model:7.1f}")
    lines += [f"      {label:<58s}{us[key]:7.1f}" for key, label in MODEL_PARTS]
    lines.append(f"    loop and timers                               {rest:7.1f}")
    lines.append(f"    total (instrumented)                          {us['total']:7.1f}")
    outside = us["total"] - us["step_simulation"]
    lines.append(f"  outside Bullet's step: {outside:.1f} us per step, "
                 f"{outside / us['step_simulation'] * 100:.0f} % of its stepSimulation here "
                 "(driven by the soil's forces, a step costs Bullet more than the bare one "
                 "above, which runs without them)")
    return lines
