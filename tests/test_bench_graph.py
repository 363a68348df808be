"""`exoter bench graph`: the sim and planner nodes over DDS, measured (figures not asserted)."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest

pytestmark = [pytest.mark.graph, pytest.mark.timeout(90)]


def test_bench_graph_reports_real_time_factor_and_one_command_per_tick() -> None:
    res = subprocess.run(
        [sys.executable, "-m", "exoter_cli.main", "bench", "graph", "--duration", "2"],
        capture_output=True, text=True, timeout=80,
    )
    assert res.returncode == 0, res.stdout + res.stderr
    assert re.search(r"2\.0 s simulated in [0-9.]+ s wall: real-time factor [0-9.]+", res.stdout)
    assert "planner reports wheel_walking" in res.stdout, res.stdout
    seen = re.search(r"/ground_truth/odom seen here: (\d+) for (\d+) ticks", res.stdout)
    assert seen and seen.group(1) == seen.group(2) == "100", res.stdout
    assert re.search(r"messages: \d+ /s on the graph", res.stdout)
    # the per-node breakdown, from the timing summaries the nodes log when they stop
    for node in ("exoter_sim_node", "exoter_planner"):
        assert re.search(rf"{node}: \d+ (ticks|answers), [0-9.]+ ms/tick wall", res.stdout), \
            res.stdout
    for phase in ("physics \\(sim.advance\\)", "waiting for the command", "/imu callbacks",
                  "in them, the answers' planner update", "spin_once \\(idle waits included\\)"):
        assert re.search(rf"{phase}[^:]*: [0-9.]+ ms/tick \(\d+ calls\)", res.stdout), \
            (phase, res.stdout)
    assert len(re.findall(r"CPU \(all threads\): [0-9.]+ ms/tick", res.stdout)) == 3, res.stdout
    assert "no timing summary" not in res.stdout, res.stdout
