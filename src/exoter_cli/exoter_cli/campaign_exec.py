"""Running independent campaign tasks: a local process pool or a Dask cluster, with a
progress bar and an ETA; a crashed task is reported with its parameters and the rest go on."""

from __future__ import annotations

import sys
import time
import traceback
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from typing import Any

from exoter_cli.args import UsageError


@dataclass(frozen=True)
class TaskFailure:
    task: Any
    error: str


def _guarded(fn: Callable, args: tuple) -> Any:
    try:
        return fn(*args)
    except Exception as exc:  # noqa: BLE001 - a crashed task is reported, not fatal
        last = traceback.format_exc().strip().splitlines()[-1]
        return TaskFailure(args[-1], f"{type(exc).__name__}: {exc} ({last})")


class Progress:
    """A one-line progress bar with an ETA on stderr (a line per 10 % when not a tty)."""

    def __init__(self, total: int, label: str) -> None:
        self.total, self.label, self.done = total, label, 0
        self.start = time.monotonic()
        self._last_print = 0.0
        self._tty = sys.stderr.isatty()
        self._last_decile = -1

    def advance(self) -> None:
        self.done += 1
        now = time.monotonic()
        elapsed = now - self.start
        eta = elapsed / self.done * (self.total - self.done)
        frac = self.done / self.total
        bar = "#" * int(30 * frac) + "." * (30 - int(30 * frac))
        text = (f"{self.label} [{bar}] {self.done}/{self.total} {100 * frac:5.1f} % "
                f"elapsed {elapsed:6.0f} s ETA {eta:6.0f} s")
        if self._tty:
            if now - self._last_print > 0.2 or self.done == self.total:
                print("\r" + text, end="" if self.done < self.total else "\n",
                      file=sys.stderr, flush=True)
                self._last_print = now
        elif int(10 * frac) != self._last_decile or self.done == self.total:
            self._last_decile = int(10 * frac)
            print(text, file=sys.stderr, flush=True)


def run_tasks(fn: Callable, common: tuple, tasks: Sequence, workers: int,
              scheduler: str | None = None, label: str = "campaign",
              on_result: Callable[[int, Any], None] | None = None) -> list:
    """``fn(*common, task)`` for every task; results in task order (TaskFailure for crashes).
    ``on_result(index, result)`` is called in this process as each result arrives (a
    benchmark writes it down at once, so a killed run loses nothing that finished)."""
    progress = Progress(len(tasks), label)
    results: list = [None] * len(tasks)

    def arrived(i: int, result: Any) -> None:
        results[i] = result
        if on_result is not None:
            on_result(i, result)
        progress.advance()

    if scheduler:
        client = connect_dask(scheduler)
        try:
            futures = [client.submit(_guarded, fn, (*common, task), pure=False)
                       for task in tasks]
            index = {f.key: i for i, f in enumerate(futures)}
            from distributed import as_completed as dask_completed

            for future in dask_completed(futures):
                arrived(index[future.key], future.result())
        finally:
            client.close()
        return results
    if workers <= 1:
        for i, task in enumerate(tasks):
            arrived(i, _guarded(fn, (*common, task)))
        return results
    with ProcessPoolExecutor(max_workers=workers) as pool:
        futures = {pool.submit(_guarded, fn, (*common, task)): i for i, task in enumerate(tasks)}
        for future in as_completed(futures):
            arrived(futures[future], future.result())
    return results


def run_or_report(fn: Callable, common: tuple, tasks: Sequence, workers: int,
                  label: str = "campaign") -> list | None:
    """:func:`run_tasks` on a local pool; None after naming every crashed task on stderr
    (the command then exits 1)."""
    results = run_tasks(fn, common, tasks, workers, label=label)
    failed = [r for r in results if isinstance(r, TaskFailure)]
    for f in failed:
        print(f"error: task {f.task} crashed: {f.error}", file=sys.stderr)
    return None if failed else results


def connect_dask(address: str, timeout: float = 5.0) -> Any:
    """A client of the Dask scheduler at ``address``; a clear error if it cannot be reached."""
    try:
        from distributed import Client
    except ImportError as exc:  # pragma: no cover - pinned in requirements.txt
        raise UsageError("--scheduler needs the 'distributed' package") from exc
    try:
        return Client(address, timeout=timeout)
    except (OSError, TimeoutError, ValueError) as exc:
        raise UsageError(f"cannot reach the Dask scheduler at {address!r}: {exc}") from exc
