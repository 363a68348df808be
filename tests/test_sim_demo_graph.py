"""`exoter sim --ros` (nodes as processes over DDS) measures what `exoter sim` measures."""

from __future__ import annotations

import subprocess
import sys

import pytest


def _report(*args: str, domain_id: int | None = None) -> list[str]:
    extra = ["--domain-id", str(domain_id)] if domain_id is not None else []
    res = subprocess.run([sys.executable, "-m", "exoter_cli.main", "sim", *args, *extra],
                         capture_output=True, text=True, timeout=240)
    assert res.returncode == 0, res.stdout + res.stderr
    lines = res.stdout.strip().splitlines()
    return lines[1:]  # the figures; the first line names the transport and the wall time


@pytest.mark.graph
def test_dds_graph_and_in_process_give_the_same_figures(ros_domain_id):
    args = ("--terrain", "4", "--duration", "3", "--mode", "wheel_walking")
    over_dds = _report(*args, "--ros", domain_id=ros_domain_id)
    in_process = _report(*args)
    assert over_dds == in_process
    assert any("motor current: mean" in line for line in over_dds)
