"""The lockstep sim's record of whom its held state went out to (exoter_sim_node.matches)."""

from __future__ import annotations

from exoter_sim_node.matches import MatchCounts


def test_a_new_match_after_the_state_went_out_is_seen() -> None:
    counts = {"joint_states": 1, "imu": 1, "commanders": 0}
    m = MatchCounts()
    for key, n in counts.items():
        m.sent(key, n, lambda key=key: counts[key])
    assert not m.grown()
    counts["commanders"] = 1  # the planner's /joint_commands publisher matched
    assert m.grown()
    m.sent("commanders", 1, lambda: counts["commanders"])  # republished: seen by it
    assert not m.grown()


def test_a_lost_match_is_not_a_reason_to_republish() -> None:
    counts = {"imu": 2}
    m = MatchCounts()
    m.sent("imu", 2, lambda: counts["imu"])
    counts["imu"] = 1
    assert not m.grown()
    counts["imu"] = 2  # back to what it went out to: nobody new
    assert not m.grown()


def test_nothing_sent_yet_has_no_growth() -> None:
    assert not MatchCounts().grown()


def test_a_topic_not_sent_this_time_is_not_a_reason_to_republish() -> None:
    """A VO subscriber that matched after the last VO update: the next publication without a
    VO update starts a new record, so its growth does not republish the state every poll."""
    counts = {"imu": 1, "vo": 1}
    m = MatchCounts()
    for key in counts:
        m.sent(key, counts[key], lambda key=key: counts[key])
    counts["vo"] = 2
    assert m.grown()
    m.clear()  # the republication, this tick without a VO update
    m.sent("imu", 1, lambda: counts["imu"])
    assert not m.grown()
