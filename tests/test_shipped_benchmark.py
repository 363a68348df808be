"""The shipped selector benchmark (docs/benchmarks/selectors) is what the report makes of its
own records: nothing in it is typed in by hand."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from exoter_cli.benchmark_files import write_report
from exoter_core.world.course import load_course

BENCHMARKS = Path(__file__).resolve().parents[1] / "docs" / "benchmarks"
SHIPPED = BENCHMARKS / "selectors"
# every shipped benchmark folder: the realistic one, the ExoMars VME one (issue 25)
FOLDERS = ("selectors", "selectors_exomars_vme")


def _records(folder: Path) -> list[dict]:
    if not (folder / "records.jsonl").is_file():
        pytest.fail(f"{folder}/records.jsonl is missing: the shipped benchmark has no records")
    return [json.loads(line) for line in (folder / "records.jsonl").read_text().splitlines()]


@pytest.fixture(scope="module")
def records() -> list[dict]:
    return _records(SHIPPED)


@pytest.mark.parametrize("name", FOLDERS)
def test_the_report_is_made_from_the_shipped_records(tmp_path, name):
    folder = BENCHMARKS / name
    summary = json.loads((folder / "summary.json").read_text())
    write_report(tmp_path, _records(folder), list(summary["selectors"]))
    for file in ("results.csv", "summary.json", "report.md"):
        assert (tmp_path / file).read_bytes() == (folder / file).read_bytes(), file


def test_every_course_was_run_by_every_selector_and_is_the_shipped_file(records):
    from exoter_core.config import load_project_config
    from exoter_core.evaluation.selector_benchmark import course_record

    config = load_project_config()
    courses = sorted((SHIPPED / "courses").glob("*.yaml"))
    assert len(courses) >= 200
    by_course: dict[str, set[str]] = {}
    for r in records:
        by_course.setdefault(r["course"], set()).add(r["selector"])
    selectors = set.union(*by_course.values())
    assert {"normal_driving", "wheel_walking", "oracle", "plan", "paper_eq23",
            "adaptive"} <= selectors
    assert all(s == selectors for s in by_course.values())
    defs = {r["course"]: r["course_def"] for r in records}
    for p in courses:
        c = load_course(p, config)
        assert defs[c.name] == course_record(c)
