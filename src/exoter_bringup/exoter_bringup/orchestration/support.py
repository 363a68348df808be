"""Process and environment helpers of a scenario run: an empty ROS domain, the out folder,
stopping and freezing node processes."""

from __future__ import annotations

import contextlib
import signal
import subprocess
import threading
from collections.abc import Iterator
from pathlib import Path

from exoter_bringup.orchestration.observer import Observer
from exoter_bringup.orchestration.summary import SUMMARY_FILE
from exoter_bringup.processes import NodeProcess, lease_domain_id
from exoter_core.config import ConfigError

DOMAIN_SETTLE_S = 0.5  # wall seconds of discovery before a domain counts as empty
DOMAIN_ATTEMPTS = 5
STOP_TIMEOUT_S = 15.0  # wall seconds a node gets to stop after its stop signal
LOG_TAIL_LINES = 12


class OrchestrationError(ConfigError):
    """The run cannot start: an executable is missing, the out folder holds a run."""


def join_empty_domain(stack: contextlib.ExitStack,
                       domain_id: int | None) -> tuple[Observer, int]:
    """The observer on ``domain_id`` (or a leased one) that no other process uses.

    Leases keep cooperating processes apart; this also skips a leased domain that a process
    outside the lease scheme (a fixed ROS_DOMAIN_ID) uses.
    """
    for _attempt in range(DOMAIN_ATTEMPTS):
        with contextlib.ExitStack() as attempt:
            domain = (domain_id if domain_id is not None
                      else attempt.enter_context(lease_domain_id()))
            obs = attempt.enter_context(Observer(domain))
            others = obs.foreign_nodes(DOMAIN_SETTLE_S)
            if not others:
                stack.enter_context(attempt.pop_all())
                return obs, domain
        if domain_id is not None:
            raise OrchestrationError(
                f"ROS_DOMAIN_ID {domain_id} is in use by other nodes ({', '.join(others)}): "
                "choose another --domain-id, or leave it out")
    raise OrchestrationError(f"found no free ROS domain in {DOMAIN_ATTEMPTS} attempts")


def prepare_out_dir(out: Path, create: bool = True) -> Path:
    """``out`` with ``logs/`` (if ``create``); OrchestrationError if it holds a run."""
    taken = [n for n in ("bag", "logs", SUMMARY_FILE) if (out / n).exists()]
    if taken:
        raise OrchestrationError(f"{out} already holds a run ({', '.join(taken)}): "
                                 "choose another --out folder")
    if create:
        try:
            (out / "logs").mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise OrchestrationError(f"cannot create {out / 'logs'}: {exc.strerror}") from None
    return out


def stop_process(proc: NodeProcess, sig: signal.Signals) -> int:
    """``sig``, then NodeProcess.stop (SIGINT, SIGTERM, SIGKILL) if it is still running."""
    if proc.poll() is None:
        proc.send_signal(sig)
        with contextlib.suppress(subprocess.TimeoutExpired):
            proc.wait(STOP_TIMEOUT_S)
    return proc.stop(STOP_TIMEOUT_S / 3)


def log_tail(text: str, lines: int = LOG_TAIL_LINES) -> list[str]:
    """The last non-blank lines of a log."""
    return [line for line in text.strip().splitlines() if line.strip()][-lines:]


@contextlib.contextmanager
def sigint_ignored() -> Iterator[None]:
    """Ctrl-C while the run stops its nodes must not leave them behind (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
