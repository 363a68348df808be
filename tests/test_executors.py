"""Which executor the processes spin (exoter_ros_common.executors), by EXOTER_EXECUTOR."""

from __future__ import annotations

import pytest

from exoter_ros_common.executors import EVENTS, EXECUTOR_ENV, SINGLE, executor_kind


@pytest.mark.parametrize(("env", "kind"), [
    ({}, EVENTS), ({EXECUTOR_ENV: ""}, EVENTS), ({EXECUTOR_ENV: "events"}, EVENTS),
    ({EXECUTOR_ENV: " single "}, SINGLE),
])
def test_kind_from_the_environment(env: dict[str, str], kind: str) -> None:
    assert executor_kind(env) == kind


def test_an_unknown_kind_is_an_error() -> None:
    with pytest.raises(ValueError, match="EXOTER_EXECUTOR='multi'"):
        executor_kind({EXECUTOR_ENV: "multi"})
