"""The planner's answer to /joint_states stamped t waits for the /imu sample stamped t
(exoter_planner.imu_gate, ROS-free): the heading hold's gyro is then the same on every run,
whichever topic arrives first."""

from __future__ import annotations

from exoter_planner.imu_gate import ImuGate

MS = 1_000_000


def test_a_state_waits_for_its_imu_sample_and_goes_after_it_is_fed() -> None:
    gate: ImuGate[str] = ImuGate()
    assert gate.on_joint_states(0, "s0", wall=0.0) == []  # no IMU yet: held
    assert gate.holding == 0
    assert gate.due_before_imu(0) == []
    assert gate.due_after_imu(0) == ["s0"]
    # the IMU first this time: the state is answered when it arrives
    assert gate.due_before_imu(20 * MS) == [] and gate.due_after_imu(20 * MS) == []
    assert gate.on_joint_states(20 * MS, "s1", wall=0.1) == ["s1"]
    assert gate.holding is None
    assert gate.released_without_sample == 0  # each went with its sample


def test_a_later_imu_stamp_releases_the_held_state_before_it_is_fed() -> None:
    gate: ImuGate[str] = ImuGate()
    gate.on_joint_states(0, "s0", wall=0.0)
    assert gate.due_before_imu(20 * MS) == ["s0"]  # the sample of t = 0 will not come
    assert gate.due_after_imu(20 * MS) == []
    assert gate.released_without_sample == 1
    assert gate.last_release.startswith("state stamped 0 ns answered without its /imu: a "
                                        "later /imu")


def test_a_later_state_releases_the_held_one_and_then_nothing_waits() -> None:
    gate: ImuGate[str] = ImuGate()
    gate.due_after_imu(0)
    gate.on_joint_states(0, "s0", wall=0.0)
    assert gate.on_joint_states(20 * MS, "s1", wall=0.0) == []
    # no /imu stamped 20 ms came before the state of 40 ms: both answered in order
    assert gate.on_joint_states(40 * MS, "s2", wall=0.0) == ["s1", "s2"]
    assert gate.on_joint_states(60 * MS, "s3", wall=0.0) == ["s3"]  # the stream is lost
    assert gate.released_without_sample == 3  # s1, s2 and s3 (s0 had its sample)
    assert gate.last_release.endswith("the /imu stream stopped")
    # an IMU sample again: the gate waits again
    gate.due_before_imu(60 * MS)
    gate.due_after_imu(60 * MS)
    assert gate.on_joint_states(80 * MS, "s4", wall=0.0) == []
    assert gate.due_after_imu(80 * MS) == ["s4"]


def test_a_republished_state_releases_only_after_the_wall_wait() -> None:
    gate: ImuGate[str] = ImuGate(max_wait_wall_s=1.0)
    gate.on_joint_states(0, "s0", wall=10.0)
    assert gate.on_joint_states(0, "s0 again", wall=10.5) == []
    assert gate.on_joint_states(0, "s0 again", wall=11.0) == ["s0"]
    assert "no /imu within 1 s of wall time" in gate.last_release
    assert gate.on_joint_states(20 * MS, "s1", wall=11.0) == ["s1"]  # the stream stopped
    assert gate.released_without_sample == 2


def test_an_older_state_restarts_the_gate() -> None:
    gate: ImuGate[str] = ImuGate()
    gate.due_after_imu(100 * MS)
    assert gate.on_joint_states(100 * MS, "s", wall=0.0) == ["s"]
    gate.on_joint_states(120 * MS, "late", wall=0.0)
    # the restarted run's first state drops the held one and waits for its own sample: the
    # old run's 100 ms sample does not count for it
    assert gate.on_joint_states(0, "restart", wall=0.0) == []
    assert gate.holding == 0
    assert gate.due_before_imu(0) == [] and gate.due_after_imu(0) == ["restart"]


def test_a_restart_whose_first_imu_sample_came_first_is_answered_at_once() -> None:
    gate: ImuGate[str] = ImuGate()
    gate.due_after_imu(100 * MS)
    gate.on_joint_states(100 * MS, "s", wall=0.0)
    gate.due_before_imu(0)
    gate.due_after_imu(0)  # the new run's sample before its state
    assert gate.on_joint_states(0, "restart", wall=0.0) == ["restart"]


def test_disabled_answers_every_state_at_once() -> None:
    gate: ImuGate[str] = ImuGate(enabled=False)
    assert gate.on_joint_states(0, "s0", wall=0.0) == ["s0"]
    assert gate.released_without_sample == 0  # not waiting is not a release
    assert gate.due_before_imu(0) == [] and gate.due_after_imu(0) == []


def test_release_lets_the_held_state_go_counted_with_its_reason() -> None:
    """For a caller whose key is not the state's stamp (the mode-command gate keys a state by
    the one answered before): it releases the held state itself, counted."""
    gate: ImuGate[str] = ImuGate(sample="exoter_mode_selector/command")
    assert gate.release("nothing held") == []
    assert gate.on_joint_states(100, "s2", wall=0.0) == []
    assert gate.release("a later /joint_states came before it") == ["s2"]
    assert gate.holding is None and gate.released_without_sample == 1
    assert gate.last_release == ("state stamped 100 ns answered without its "
                                 "exoter_mode_selector/command: a later /joint_states came "
                                 "before it")
