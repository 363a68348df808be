"""The selector benchmark's report files, from its run records alone
(:mod:`exoter_core.evaluation.benchmark_report` computes; this writes): ``results.csv`` (one row per
run, with its ratios), ``summary.json`` (per selector, the statistics, and the aims),
``report.md`` (the same for people, with the ten worst courses of each onboard selector and
their switch logs) and the figures."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from exoter_cli.csv_table import write_csv
from exoter_core.evaluation.benchmark_report import (
    PROFILE_TAUS,
    Instance,
    instances,
    plan_exceptions,
    selector_summary,
    worst_instances,
)
from exoter_core.evaluation.selector_registry import (
    ADAPTIVE,
    FIXED,
    KNOWS_THE_COURSE,
    PAPER_EQ23,
    REFERENCE_BASELINES,
)

RESULT_COLUMNS = ["course", "selector", "seed", "completed", "ended_by", "distance_m",
                  "duration_s", "charge_as", "as_per_m", "as_per_m_ratio", "time_ratio",
                  "better_fixed_as_per_m", "reference_as_per_m", "reference_by", "switches",
                  "accelerated_step_requests", "error"]
SHORT = {"normal_driving": "ND", "wheel_walking": "WW"}


def _json_safe(value: Any) -> Any:
    if isinstance(value, float):
        return value if math.isfinite(value) else (None if math.isnan(value) else
                                                    ("inf" if value > 0 else "-inf"))
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_json_safe(v) for v in value]
    return value


def _row(inst: Instance, rec: dict) -> dict:
    done = bool(rec["completed"]) and rec["as_per_m"] is not None
    nan = math.nan
    return {
        "course": rec["course"], "selector": rec["selector"], "seed": rec["seed"],
        "completed": bool(rec["completed"]), "ended_by": rec["ended_by"],
        "distance_m": rec["distance_m"] if rec["distance_m"] is not None else nan,
        "duration_s": rec["duration_s"] if rec["duration_s"] is not None else nan,
        "charge_as": rec["charge_as"] if rec["charge_as"] is not None else nan,
        "as_per_m": rec["as_per_m"] if rec["as_per_m"] is not None else math.inf,
        "as_per_m_ratio": (rec["as_per_m"] / inst.reference_as_per_m if done and inst.feasible
                           else (math.inf if inst.feasible else nan)),
        "time_ratio": (rec["duration_s"] / inst.reference_time_s if done and inst.feasible
                       else (math.inf if inst.feasible else nan)),
        "better_fixed_as_per_m": inst.better_fixed_as_per_m,
        "reference_as_per_m": inst.reference_as_per_m, "reference_by": inst.reference_by,
        "switches": len(rec["switches"]),
        "accelerated_step_requests": rec["accelerated_step_requests"],
        "error": rec["error"] or "",
    }


def aims(summary: dict[str, dict], exceptions: list[dict]) -> dict[str, Any]:
    """Issue 23's aims, as measured (None where the selector was not run)."""
    out: dict[str, Any] = {}
    a = summary.get(ADAPTIVE)
    if a is not None:
        out["adaptive_completes_every_course_a_fixed_mode_completes"] = not a[
            "missed_where_a_fixed_mode_completed"]
        out["adaptive_share_at_or_below_better_fixed_ge_0.98"] = (
            a["share_at_or_below_better_fixed"] >= 0.98)
        out["adaptive_never_more_than_5_percent_above_better_fixed"] = (
            a["max_excess_over_better_fixed"] <= 0.05)
        out["adaptive_median_ratio_le_1.03"] = a["as_per_m_ratio"]["median"]["value"] <= 1.03
        out["adaptive_p95_ratio_le_1.15"] = a["as_per_m_ratio"]["p95"]["value"] <= 1.15
    if "plan" in summary:
        out["plan_at_or_below_better_fixed_and_oracle_everywhere"] = not exceptions
    return out


def write_report(out: Path, records: list[dict], selectors: list[str]) -> list[Path]:
    baselines = [b for b in REFERENCE_BASELINES if b in selectors]
    insts = instances(records, baselines)
    rows = [_row(i, i.records[s]) for i in insts for s in selectors if s in i.records]
    write_csv(out / "results.csv", RESULT_COLUMNS, rows)
    summary = {s: selector_summary(insts, s) for s in selectors}
    exceptions = plan_exceptions(insts) if "plan" in selectors else []
    feasible = [i for i in insts if i.feasible]
    onboard = [s for s in selectors if s not in FIXED and s not in KNOWS_THE_COURSE]
    worst = {s: worst_instances(insts, s) for s in onboard}
    body = {
        "courses": len({i.course for i in insts}), "instances": len(insts),
        "feasible_instances": len(feasible),
        "infeasible": [f"{i.course} (seed {i.seed})" for i in insts if not i.feasible],
        "reference_baselines": baselines, "selectors": summary,
        "plan_exceptions": exceptions, "aims": aims(summary, exceptions),
        "worst": worst, "profile_taus": list(PROFILE_TAUS),
    }
    (out / "summary.json").write_text(json.dumps(_json_safe(body), indent=1,
                                                 allow_nan=False) + "\n")
    figures = _figures(out, summary, selectors, insts)
    (out / "report.md").write_text(_markdown(body, summary, selectors, worst, exceptions,
                                             figures))
    return [out / "results.csv", out / "summary.json", out / "report.md", *figures]


def _figures(out: Path, summary: dict, selectors: list[str], insts: list[Instance]
             ) -> list[Path]:
    from exoter_cli.plots.benchmark import plot_profiles, plot_ratio_scatter

    paths = [plot_profiles(out / "fig_performance_profile.png", summary, selectors)]
    onboard = [s for s in (ADAPTIVE, PAPER_EQ23) if s in selectors]
    if onboard and any(m in selectors for m in FIXED):
        paths.append(plot_ratio_scatter(out / "fig_selector_vs_better_fixed.png", insts,
                                        onboard))
    return paths


def _fmt(x: Any, digits: int = 3) -> str:
    if x is None:
        return "-"
    if isinstance(x, float):
        if math.isinf(x):
            return "inf"
        if math.isnan(x):
            return "-"
        return f"{x:.{digits}f}"
    return str(x)


def _stat_cell(stat: dict) -> str:
    return (f"{_fmt(stat['value'])} [{_fmt(stat['ci_low'])}, {_fmt(stat['ci_high'])}]")


def _markdown(body: dict, summary: dict, selectors: list[str], worst: dict,
              exceptions: list[dict], figures: list[Path]) -> str:
    lines = ["# Selector benchmark", "",
             f"{body['courses']} courses, {body['instances']} instances (course x seed), "
             f"{body['feasible_instances']} feasible (some baseline completes them). "
             "Reference per instance: the best measured of "
             f"{', '.join(body['reference_baselines'])} "
             "(A s/m: the lowest of those that completed; time: the shortest). Ratios are to "
             "it; a run that did not complete has ratio inf. Brackets: bootstrap 95 % "
             "intervals over the instances.", "",
             "| selector | completed | A s/m ratio: median | IQM | p90 | p95 | worst | "
             "at or below the better fixed mode | max excess over it | time ratio: median | "
             "p95 |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in selectors:
        m = summary[s]
        r, t = m["as_per_m_ratio"], m["time_ratio"]
        lines.append(
            f"| {s} | {m['completed']}/{m['instances']} ({_fmt(m['completion_rate'] * 100, 1)} %) "
            f"| {_stat_cell(r['median'])} | {_stat_cell(r['iqm'])} | {_stat_cell(r['p90'])} "
            f"| {_stat_cell(r['p95'])} | {_fmt(r['worst']['value'])} | "
            f"{_fmt(m['share_at_or_below_better_fixed'] * 100, 1)} % | "
            f"{_fmt(m['max_excess_over_better_fixed'] * 100, 1)} % | "
            f"{_stat_cell(t['median'])} | {_stat_cell(t['p95'])} |")
    lines += ["", "## Aims (issue 23)", ""]
    for k, v in body["aims"].items():
        lines.append(f"- {k.replace('_', ' ')}: **{'met' if v else 'not met'}**")
    for s in selectors:
        missed = summary[s]["missed_where_a_fixed_mode_completed"]
        if missed and s not in FIXED:
            lines.append(f"- {s} did not complete {len(missed)} instance(s) a fixed mode "
                         f"completed: {', '.join(missed)}")
        if summary[s]["crashed"]:
            lines.append(f"- {s} crashed on: {'; '.join(summary[s]['crashed'])}")
    if body["infeasible"]:
        lines.append(f"- no baseline completed: {', '.join(body['infeasible'])}")
    if "plan" in selectors:
        lines += ["", "## Where the plan is above the better fixed mode or the oracle", ""]
        if not exceptions:
            lines.append("Nowhere.")
        for e in exceptions:
            lines.append(f"- {e['course']} (seed {e['seed']}): plan {_fmt(e['plan_as_per_m'], 2)}"
                         f" A s/m, {e['best']} {_fmt(e['best_as_per_m'], 2)} "
                         f"(+{e['excess'] * 100:.1f} %): {e['reason']}")
    lines += ["", "## Figures", ""]
    lines += [f"![{p.stem}]({p.name})" for p in figures]
    for s, rows in worst.items():
        lines += ["", f"## The ten worst instances of {s}", ""]
        for w in rows:
            segs = ", ".join(f"T{g['terrain']} {g['slope_deg']:g} deg {g['length_m']:.2f} m"
                             for g in w["segments"])
            costs = ", ".join(f"{k} {_fmt(v, 1)}" for k, v in w["as_per_m"].items())
            lines.append(f"- **{w['course']}** (seed {w['seed']}): ratio {_fmt(w['ratio'])} "
                         f"(reference {_fmt(w['reference_as_per_m'], 1)} A s/m by "
                         f"{w['reference_by']}), ended by {w['ended_by']}; course: {segs}; "
                         f"A s/m: {costs}")
            for sw in w["switches"]:
                lines.append(f"  - t {sw['t_s']:.1f} s, x {sw['x_m']:.2f} m -> "
                             f"{SHORT.get(sw['to'], sw['to'])}: {sw['reason']}")
    return "\n".join(lines) + "\n"
