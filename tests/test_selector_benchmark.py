"""`exoter benchmark selectors`: records, resume, crashes, custom selectors, the report, Dask,
bad input; the report's statistics on records made by hand."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from exoter_cli.main import main
from exoter_core.evaluation.benchmark_report import (
    instances,
    plan_exceptions,
    profile,
    selector_summary,
    statistics,
)

TESTS = Path(__file__).resolve().parent
# two short courses: 0.5 and 1.0 m to drive (a few seconds each)
COURSES = {
    "short_firm": "name: short_firm\nstart_x_m: -0.5\nsegments:\n"
                  "  - {length_m: 1.0, terrain: 1, slope_deg: 0.0}\n",
    "short_change": "name: short_change\nstart_x_m: -0.5\nsegments:\n"
                    "  - {length_m: 1.0, terrain: 2, slope_deg: 0.0}\n"
                    "  - {length_m: 0.5, terrain: 4, slope_deg: 3.0}\n",
}


@pytest.fixture(scope="module")
def courses(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("courses")
    for name, text in COURSES.items():
        (d / f"{name}.yaml").write_text(text)
    return d


def _bench(out: Path, courses: Path, *extra: str) -> int:
    if str(TESTS) not in sys.path:
        sys.path.insert(0, str(TESTS))
    return main(["benchmark", "selectors", "--courses", str(courses), "--out", str(out),
                 "--workers", "1", *extra])


def _files(out: Path) -> dict[str, bytes]:
    names = ["results.csv", "summary.json", "report.md"]
    names += [f"runs/{p.name}" for p in sorted((out / "runs").glob("*.json"))]
    return {n: (out / n).read_bytes() for n in names}


def test_every_selector_on_every_course_then_resume_runs_only_what_is_missing(
        tmp_path, courses, capsys):
    out = tmp_path / "b"
    assert _bench(out, courses, "--selectors", "normal_driving", "plan") == 0
    runs = sorted(p.name for p in (out / "runs").glob("*.json"))
    assert runs == ["short_change__normal_driving__s0.json", "short_change__plan__s0.json",
                    "short_firm__normal_driving__s0.json", "short_firm__plan__s0.json"]
    rec = json.loads((out / "runs" / "short_firm__plan__s0.json").read_text())
    assert rec["completed"] and rec["ended_by"] == "course_end"
    assert rec["as_per_m"] == pytest.approx(rec["charge_as"] / rec["distance_m"])
    assert (out / "fig_performance_profile.png").stat().st_size > 5000
    before = (out / "runs" / "short_firm__plan__s0.json").stat().st_mtime_ns
    capsys.readouterr()
    assert _bench(out, courses, "--selectors", "normal_driving", "plan",
                  "selector_examples:AlwaysNormalDriving", "--resume") == 0
    said = capsys.readouterr().out
    assert "6 runs, 4 already recorded" in said and "2 to run" in said
    assert (out / "runs" / "short_firm__plan__s0.json").stat().st_mtime_ns == before
    summary = json.loads((out / "summary.json").read_text())
    mine = summary["selectors"]["selector_examples:AlwaysNormalDriving"]
    assert mine["completed"] == 2
    # a custom ND-only selector drives what fixed ND drives, to the last digit
    a = json.loads((out / "runs" / "short_firm__normal_driving__s0.json").read_text())
    b = json.loads((out / "runs" / "short_firm__selector_examples-AlwaysNormalDriving__s0.json"
                    ).read_text())
    assert a["charge_as"] == b["charge_as"] and a["distance_m"] == b["distance_m"]


def test_a_crashing_selector_is_named_and_loses_no_other_result(tmp_path, courses, capsys):
    out = tmp_path / "b"
    code = _bench(out, courses, "--selectors", "normal_driving",
                  "selector_examples:CrashesAfterOneSecond")
    assert code == 1
    err = capsys.readouterr().err
    assert "crashed" in err and "CrashesAfterOneSecond" in err
    crashed = json.loads((out / "runs" / "short_firm__selector_examples-CrashesAfterOneSecond"
                          "__s0.json").read_text())
    assert crashed["ended_by"] == "crashed" and "selector bug" in crashed["error"]
    ok = json.loads((out / "runs" / "short_firm__normal_driving__s0.json").read_text())
    assert ok["completed"]
    report = (out / "report.md").read_text()
    assert "crashed on" in report and "selector bug" in report


def test_a_dask_cluster_gives_the_local_pools_bytes(tmp_path, courses):
    from distributed import LocalCluster

    selectors = ("--selectors", "wheel_walking", "paper_eq23", "adaptive", "plan")
    local = tmp_path / "local"
    assert _bench(local, courses, *selectors, "--workers", "2") == 0  # a process pool
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        dask = tmp_path / "dask"
        assert _bench(dask, courses, *selectors, "--scheduler", cluster.scheduler_address) == 0
    assert _files(local) == _files(dask)


@pytest.mark.parametrize(("args", "message"), [
    (["--selectors", "greedy"], "unknown selector 'greedy'"),
    (["--selectors", "no_such_module:X"], "cannot import"),
    (["--selectors", "selector_examples:NotASelector"], "not an onboard selector"),
    (["--selectors", "plan", "plan"], "twice"),
    (["--courses", "/no/such/folder"], "no such folder"),
    (["--generate", "3"], "needs --seed"),
    (["--resume"], "holds no benchmark"),
    (["--scheduler", "tcp://127.0.0.1:9"], "cannot reach the Dask scheduler"),
    (["--seeds", "0"], "--seeds"),
])
def test_bad_input_is_one_error_before_anything_runs(tmp_path, courses, capsys, args, message):
    argv = ["--courses", str(courses)] if "--courses" not in args and "--generate" not in args \
        else []
    if str(TESTS) not in sys.path:
        sys.path.insert(0, str(TESTS))
    try:
        code = main(["benchmark", "selectors", "--out", str(tmp_path / "o"), *argv, *args])
    except SystemExit as exc:  # argparse's own checks exit
        code = exc.code
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error:") and message in err[0]
    assert not (tmp_path / "o").exists()


def test_an_invalid_course_file_is_named(tmp_path, capsys):
    d = tmp_path / "c"
    d.mkdir()
    (d / "bad.yaml").write_text("segments:\n  - {length_m: 2, terrain: 9, slope_deg: 0}\n")
    assert main(["benchmark", "selectors", "--courses", str(d), "--out",
                 str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "bad.yaml" in err and "not a known terrain" in err


def test_a_full_out_folder_is_refused_without_resume(tmp_path, courses, capsys):
    out = tmp_path / "o"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    assert main(["benchmark", "selectors", "--courses", str(courses), "--out", str(out)]) == 2
    assert "not empty" in capsys.readouterr().err
    assert (out / "keep.txt").read_text() == "mine"


# -- the statistics, on records made by hand ---------------------------------------------------
def _rec(course, selector, as_per_m, duration=100.0, completed=True, switches=()):
    return {"course": course, "selector": selector, "seed": 0, "completed": completed,
            "ended_by": "course_end" if completed else "no_progress", "error": None,
            "distance_m": 2.0, "duration_s": duration,
            "charge_as": None if as_per_m is None else 2.0 * as_per_m,
            "as_per_m": as_per_m, "max_cross_track_m": 0.0, "accelerated_step_requests": 0,
            "switches": list(switches), "course_def": {"segments": []},
            "planned_charge_as": None}


BASE = ("normal_driving", "wheel_walking", "oracle", "plan")


def test_the_reference_is_the_best_completed_baseline_and_ratios_follow():
    recs = [
        _rec("a", "normal_driving", 10.0, 120.0), _rec("a", "wheel_walking", 40.0, 80.0),
        _rec("a", "oracle", 12.0, 90.0), _rec("a", "plan", 9.0, 95.0),
        _rec("a", "adaptive", 9.9, 100.0),
        # b: ND stalls, the reference is WW's
        _rec("b", "normal_driving", None, 30.0, completed=False),
        _rec("b", "wheel_walking", 50.0, 70.0), _rec("b", "oracle", 60.0, 75.0),
        _rec("b", "plan", 55.0, 72.0), _rec("b", "adaptive", None, 40.0, completed=False),
        # c: nothing completes: infeasible, left out
        *[_rec("c", s, None, 30.0, completed=False) for s in (*BASE, "adaptive")],
    ]
    insts = instances(recs, BASE)
    a, b, c = insts
    assert a.reference_as_per_m == 9.0 and a.reference_by == "plan"
    assert a.reference_time_s == 80.0 and a.better_fixed_as_per_m == 10.0
    assert b.reference_as_per_m == 50.0 and b.better_fixed_as_per_m == 50.0
    assert not c.feasible
    m = selector_summary(insts, "adaptive")
    assert m["instances"] == 2 and m["completed"] == 1
    assert m["missed_where_a_fixed_mode_completed"] == ["b (seed 0)"]
    assert m["share_at_or_below_better_fixed"] == 0.5  # a: 9.9 <= 10; b: did not complete
    assert math.isinf(m["as_per_m_ratio"]["worst"]["value"])
    assert m["as_per_m_ratio"]["median"]["value"] == math.inf or m["as_per_m_ratio"][
        "median"]["value"] > 1.0
    assert m["profile_as_per_m"][0] == 0.0 and m["profile_as_per_m"][10] == 0.5  # tau 1.10
    (e,) = plan_exceptions(insts)  # b: plan 55 above WW's 50
    assert e["course"] == "b" and e["best"] == "wheel_walking"
    assert e["excess"] == pytest.approx(0.1)


def test_a_quantile_that_reaches_a_run_that_did_not_complete_is_inf():
    values = np.array([1.0] * 19 + [np.inf])
    s = statistics(values)
    assert math.isinf(s["p95"]["value"]) and s["p90"]["value"] == 1.0
    assert s["median"]["value"] == 1.0 and s["iqm"]["value"] == 1.0
    assert s["p95"]["ci_low"] == 1.0 and math.isinf(s["p95"]["ci_high"])


def test_statistics_and_their_intervals():
    values = np.array([1.0, 1.0, 1.02, 1.05, 1.1, 1.3, np.inf, 1.0])
    s = statistics(values)
    assert s["median"]["value"] == pytest.approx(np.median(values[np.isfinite(values)][:7]),
                                                 abs=0.03)
    assert math.isinf(s["worst"]["value"])
    assert s["iqm"]["value"] == pytest.approx(np.mean(sorted(values)[2:6]))
    for name, st in s.items():
        if math.isfinite(st["value"]):
            assert st["ci_low"] <= st["value"] <= st["ci_high"], name
    assert statistics(values) == s  # a fixed bootstrap seed: the same report
    assert profile(np.array([1.0, 1.5, np.inf]), [1.0, 1.5, 2.0]) == [1 / 3, 2 / 3, 2 / 3]


def test_the_readmes_own_selector_scores(tmp_path, courses, monkeypatch):
    """The README's example of a selector of one's own runs in the benchmark as written."""
    text = (TESTS.parent / "README.md").read_text()
    start = text.index(
        "```python\nfrom exoter_core.onboard.selection.mode_selection import Decision")
    code = text[start + len("```python\n"):text.index("```", start + 10)]
    (tmp_path / "my_selectors.py").write_text(code)
    monkeypatch.syspath_prepend(str(tmp_path))
    out = tmp_path / "b"
    assert main(["benchmark", "selectors", "--courses", str(courses), "--out", str(out),
                 "--workers", "1", "--selectors", "my_selectors:Stubborn", "normal_driving"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["selectors"]["my_selectors:Stubborn"]["instances"] == 2


def test_the_bootstraps_rows_are_the_statistics_of_each_resample():
    from exoter_core.evaluation.benchmark_report import STATISTICS, _row_stat, _stat

    rng = np.random.default_rng(3)
    values = np.concatenate([1.0 + rng.exponential(0.05, 37), [np.inf, np.inf]])
    rows = np.sort(values[rng.integers(0, len(values), size=(50, len(values)))], axis=1)
    for name in STATISTICS:
        assert list(_row_stat(rows, name)) == [_stat(r, name) for r in rows], name
