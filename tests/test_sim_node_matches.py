"""The sim's record of whom its held state went out to, and its start gate
(exoter_sim_node.matches)."""

from __future__ import annotations

from exoter_sim_node.matches import MatchCounts, StartGate, match_gaps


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


def test_a_publisher_short_of_the_graphs_subscriptions_is_a_gap() -> None:
    gaps = match_gaps([("/clock", 3, 3), ("/imu", 1, 2), ("/tf", 0, 1), ("/joint_states", 2, 1)])
    assert gaps == ["/imu 1 of 2", "/tf 0 of 1"]  # more matched than known: the graph lags


def test_the_paused_sim_waits_for_its_matches_then_starts_anyway() -> None:
    gate = StartGate(wait_s=5.0)
    assert gate.answer(["/imu 1 of 2"], now=100.0) == (False, "waiting for matches: /imu 1 of 2")
    assert gate.answer(["/imu 1 of 2"], now=104.9)[0] is False  # from the first request on
    ok, message = gate.answer(["/imu 1 of 2"], now=105.0)
    assert ok and message == ("starting from t = 0 after 5.0 s without every match: "
                              "/imu 1 of 2")
    assert StartGate().answer([], now=0.0) == (True, "starting from t = 0")
    late = StartGate(wait_s=5.0)
    late.answer(["/tf 0 of 1"], now=0.0)
    assert late.answer([], now=1.0) == (True, "starting from t = 0")  # matched meanwhile
