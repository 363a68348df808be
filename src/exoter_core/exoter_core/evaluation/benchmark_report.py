"""The selector benchmark's report: ratios to a per-course reference and their statistics.

An *instance* is a (course, seed) pair. Its **reference** is the best measured of the
baselines that ran on it (fixed ND, fixed WW, the oracle and the plan,
:data:`~exoter_core.evaluation.selector_registry.REFERENCE_BASELINES`): the lowest A s/m of those
that completed the course, and, for time, the shortest time of those that completed it. An instance
no baseline completes is *infeasible* and left out of every ratio; completion rates are over the
feasible instances.

Per selector and instance, the **A s/m ratio** is its A s/m over the reference (inf when it
did not complete: it bought no course with its charge) and the **time ratio** its time over
the reference time (inf likewise). Per selector: the completion rate; the median,
interquartile mean (the mean of the middle half), p90, p95 and worst of each ratio (linear
quantiles, inf where they reach a run that did not complete) with bootstrap 95 % intervals
(the instances resampled, 2000 times, a fixed seed: the same records give the same report);
the share of instances at or below the better fixed mode's A s/m (the lower of fixed ND's
and fixed WW's among those that completed; an instance where neither completed counts when
the selector completed); the largest excess over it; and the performance profile, the share
of instances with ratio <= tau.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING

BOOTSTRAP_RESAMPLES = 2000
BOOTSTRAP_SEED = 0
PROFILE_TAUS = tuple(round(1.0 + 0.01 * k, 2) for k in range(0, 101))  # 1.00 .. 2.00
STATISTICS = ("median", "iqm", "p90", "p95", "worst")


def _ok(record: dict[str, Any] | None) -> bool:
    return bool(record and record.get("completed") and record.get("as_per_m") is not None)


@dataclass(frozen=True)
class Instance:
    course: str
    seed: int
    records: dict[str, dict[str, Any]]  # selector -> record
    reference_as_per_m: float  # inf: infeasible
    reference_time_s: float
    reference_by: str  # which baseline gave the reference A s/m
    better_fixed_as_per_m: float  # inf: neither fixed mode completed

    @property
    def feasible(self) -> bool:
        return math.isfinite(self.reference_as_per_m)


def instances(records: Sequence[dict[str, Any]], baselines: Sequence[str]) -> list[Instance]:
    """The (course, seed) instances of ``records``, in course then seed order."""
    grouped: dict[tuple[str, int], dict[str, dict[str, Any]]] = {}
    for r in records:
        grouped.setdefault((r["course"], int(r["seed"])), {})[r["selector"]] = r
    out = []
    for (course, seed), recs in sorted(grouped.items()):
        ref = [(recs[b]["as_per_m"], b) for b in baselines if _ok(recs.get(b))]
        times = [recs[b]["duration_s"] for b in baselines if _ok(recs.get(b))]
        fixed = [recs[m]["as_per_m"] for m in (NORMAL_DRIVING, WHEEL_WALKING) if _ok(recs.get(m))]
        best = min(ref) if ref else (math.inf, "")
        out.append(Instance(course, seed, recs, best[0], min(times) if times else math.inf,
                            best[1], min(fixed) if fixed else math.inf))
    return out


def ratios(insts: Sequence[Instance], selector: str, quantity: str = "as_per_m") -> np.ndarray:
    """Per feasible instance: the selector's A s/m (``as_per_m``) or time (``duration_s``)
    over the reference; inf where it did not complete or did not run."""
    out = []
    for inst in insts:
        if not inst.feasible:
            continue
        r = inst.records.get(selector)
        ref = inst.reference_as_per_m if quantity == "as_per_m" else inst.reference_time_s
        out.append(r[quantity] / ref if r is not None and _ok(r) and ref > 0 else math.inf)
    return np.asarray(out, dtype=float)


def quantile(sorted_values: np.ndarray, q: float) -> float:
    """numpy's linear quantile of ascending values, where inf stays inf: a quantile that
    falls between a finite value and inf, or on inf, is inf."""
    h = (len(sorted_values) - 1) * q
    lo, hi = math.floor(h), math.ceil(h)
    a, b = float(sorted_values[lo]), float(sorted_values[hi])
    if hi == lo or a == b:
        return a
    if math.isinf(b):
        return math.inf
    return a + (b - a) * (h - lo)


def _stat(values: np.ndarray, name: str) -> float:
    s = np.sort(values)
    if name == "median":
        return quantile(s, 0.5)
    if name == "p90":
        return quantile(s, 0.9)
    if name == "p95":
        return quantile(s, 0.95)
    if name == "worst":
        return float(s[-1])
    if name == "iqm":
        k = len(s) // 4
        return float(np.mean(s[k:len(s) - k]))  # inf if one of the middle half is
    raise ValueError(f"unknown statistic {name!r}")


def statistics(values: np.ndarray, resamples: int = BOOTSTRAP_RESAMPLES,
               seed: int = BOOTSTRAP_SEED) -> dict[str, dict[str, float]]:
    """Each of :data:`STATISTICS` with its bootstrap 95 % interval (percentile method)."""
    if len(values) == 0:
        return {n: {"value": math.nan, "ci_low": math.nan, "ci_high": math.nan}
                for n in STATISTICS}
    rng = np.random.default_rng(seed)
    draws = rng.integers(0, len(values), size=(resamples, len(values)))
    resampled = np.sort(values[draws], axis=1)  # one resample a row
    out = {}
    for name in STATISTICS:
        boot = np.sort(_row_stat(resampled, name))
        out[name] = {"value": _stat(values, name), "ci_low": quantile(boot, 0.025),
                     "ci_high": quantile(boot, 0.975)}
    return out


def _row_quantile(rows: np.ndarray, q: float) -> np.ndarray:
    """:func:`quantile` of every row of ascending ``rows`` at once."""
    h = (rows.shape[1] - 1) * q
    lo, hi = math.floor(h), math.ceil(h)
    a, b = rows[:, lo], rows[:, hi]
    with np.errstate(invalid="ignore"):
        mixed = a + (b - a) * (h - lo)
    return np.where((hi == lo) | (a == b), a, np.where(np.isinf(b), math.inf, mixed))


def _row_stat(rows: np.ndarray, name: str) -> np.ndarray:
    """:func:`_stat` of every row of ascending ``rows`` (one bootstrap resample each)."""
    if name in ("median", "p90", "p95"):
        return _row_quantile(rows, {"median": 0.5, "p90": 0.9, "p95": 0.95}[name])
    if name == "worst":
        return rows[:, -1]
    k = rows.shape[1] // 4
    return np.mean(rows[:, k:rows.shape[1] - k], axis=1)


def profile(values: np.ndarray, taus: Sequence[float] = PROFILE_TAUS) -> list[float]:
    """The performance profile: the share of instances with ratio <= tau, per tau."""
    n = max(len(values), 1)
    return [float(np.count_nonzero(values <= t + 1e-12)) / n for t in taus]


def selector_summary(insts: Sequence[Instance], selector: str) -> dict[str, Any]:
    feasible = [i for i in insts if i.feasible]
    ran = [i for i in feasible if selector in i.records]
    done = [i for i in ran if _ok(i.records[selector])]
    fixed_done = [i for i in ran if math.isfinite(i.better_fixed_as_per_m)]
    at_or_below, excess = 0, []
    for i in ran:
        r = i.records[selector]
        if not math.isfinite(i.better_fixed_as_per_m):
            at_or_below += int(_ok(r))
            continue
        mine = r["as_per_m"] if _ok(r) else math.inf
        at_or_below += int(mine <= i.better_fixed_as_per_m * (1.0 + 1e-9))
        excess.append(mine / i.better_fixed_as_per_m - 1.0)
    av = ratios(insts, selector)
    time = ratios(insts, selector, "duration_s")
    missed_fixed = sorted(f"{i.course} (seed {i.seed})" for i in fixed_done
                          if not _ok(i.records[selector]))
    crashed = sorted(f"{i.course} (seed {i.seed}): {i.records[selector]['error']}"
                     for i in ran if i.records[selector].get("error"))
    return {
        "instances": len(ran),
        "completed": len(done),
        "completion_rate": len(done) / len(ran) if ran else math.nan,
        "missed_where_a_fixed_mode_completed": missed_fixed,
        "crashed": crashed,
        "as_per_m_ratio": statistics(av),
        "time_ratio": statistics(time),
        "share_at_or_below_better_fixed": at_or_below / len(ran) if ran else math.nan,
        "max_excess_over_better_fixed": max(excess) if excess else math.nan,
        "profile_as_per_m": profile(av),
        "profile_time": profile(time),
    }


def worst_instances(insts: Sequence[Instance], selector: str, n: int = 10) -> list[dict[str, Any]]:
    """The ``n`` feasible instances with the selector's highest A s/m ratio, each with its
    course, the figures of every selector there and the selector's switch log."""
    rows = []
    for i in insts:
        r = i.records.get(selector)
        if not i.feasible or r is None:
            continue
        ratio = r["as_per_m"] / i.reference_as_per_m if _ok(r) else math.inf
        rows.append((ratio, i))
    rows.sort(key=lambda x: (-x[0], x[1].course, x[1].seed))
    out = []
    for ratio, i in rows[:n]:
        r = i.records[selector]
        out.append({
            "course": i.course, "seed": i.seed, "ratio": ratio,
            "reference_as_per_m": i.reference_as_per_m, "reference_by": i.reference_by,
            "segments": r["course_def"]["segments"],
            "as_per_m": {s: (x["as_per_m"] if _ok(x) else None)
                         for s, x in sorted(i.records.items())},
            "ended_by": r["ended_by"], "switches": r["switches"],
        })
    return out


def plan_exceptions(insts: Sequence[Instance], tolerance: float = 0.0) -> list[dict[str, Any]]:
    """Instances where ``plan`` is above the better fixed mode or the oracle, each with the
    figures and a reason in words."""
    out = []
    for i in insts:
        plan = i.records.get("plan")
        if not i.feasible or plan is None:
            continue
        rivals = {s: i.records[s]["as_per_m"] for s in (NORMAL_DRIVING, WHEEL_WALKING, "oracle")
                  if _ok(i.records.get(s))}
        if not rivals:
            continue
        best_rival = min(rivals, key=lambda s: rivals[s])
        mine = plan["as_per_m"] if _ok(plan) else math.inf
        if mine <= rivals[best_rival] * (1.0 + tolerance) + 1e-12:
            continue
        excess = mine / rivals[best_rival] - 1.0
        out.append({"course": i.course, "seed": i.seed, "plan_as_per_m": mine,
                    "best": best_rival, "best_as_per_m": rivals[best_rival],
                    "excess": excess, "reason": _plan_reason(plan, i.records[best_rival],
                                                             best_rival, excess)})
    return out


def _plan_reason(plan: dict[str, Any], rival: dict[str, Any], rival_name: str,
                 excess: float) -> str:
    if not _ok(plan):
        return f"plan did not complete (ended by {plan['ended_by']})"
    same_modes = [s["to"] for s in plan["switches"]] == [s["to"] for s in rival["switches"]]
    predicted = plan.get("planned_charge_as")
    measured = plan["charge_as"]
    pred = (f"; the plan predicted {predicted:.1f} A s and measured {measured:.1f} A s"
            if predicted is not None else "")
    if excess <= 0.02:
        return (f"within 2 % of {rival_name} ({excess:.1%}): the spread of one run's charge "
                f"(sensor noise, the path follower, where a switch lands){pred}")
    if same_modes:
        return (f"the same mode sequence as {rival_name}, switched elsewhere{pred}: the "
                "rover's straddle of a boundary costs other than the table's cells")
    return (f"the table's costs, measured on uniform 17 s runs, mispredict this course{pred}; "
            f"{rival_name} drove {[s['to'] for s in rival['switches']] or 'one mode'}")
