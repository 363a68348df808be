"""Generated courses: valid, reproducible from their seed, drawn from the documented
distribution; `exoter courses generate` and its bad input."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from exoter_core.config import load_project_config
from exoter_core.evaluation.course_generation import (
    INDEX_FILE,
    CourseDistribution,
    course_yaml,
    generate_course,
    write_generated,
)
from exoter_core.evaluation.traverse import run_traverse
from exoter_core.world.course import load_course


@pytest.fixture(scope="module")
def config():
    return load_project_config()


def test_every_course_is_valid_and_reads_back_the_same(config, tmp_path):
    paths = write_generated(tmp_path, 120, 5)
    for i, p in enumerate(paths):
        assert load_course(p, config) == generate_course(5, i)
    index = json.loads((tmp_path / INDEX_FILE).read_text())
    assert index["seed"] == 5 and index["n"] == 120 and len(index["courses"]) == 120


def test_a_course_depends_only_on_the_seed_and_its_index():
    assert generate_course(3, 17) == generate_course(3, 17)
    assert generate_course(3, 17) != generate_course(4, 17)



def test_the_first_courses_of_a_larger_set_are_those_of_a_smaller_one(tmp_path):
    small = write_generated(tmp_path / "a", 3, 9)
    large = write_generated(tmp_path / "b", 8, 9)
    assert [p.read_bytes() for p in small] == [p.read_bytes() for p in large[:3]]


def test_the_distribution_is_the_documented_one():
    d = CourseDistribution()
    courses = [generate_course(11, i) for i in range(400)]
    counts = [len(c.segments) for c in courses]
    assert min(counts) == d.min_segments and max(counts) == d.max_segments
    terrains, slopes = [], []
    for c in courses:
        first = c.segments[0]
        assert d.first_ahead_m[0] - 1e-3 <= first.length + c.start_x <= d.first_ahead_m[1] + 1e-3
        for prev, s in zip(c.segments, c.segments[1:], strict=False):
            assert d.length_m[0] - 1e-3 <= s.length <= d.length_m[1] + 1e-3
            assert (prev.terrain_id, prev.slope_deg) != (s.terrain_id, s.slope_deg)
        for s in c.segments:
            assert 0.0 <= s.slope_deg <= d.max_up_deg[s.terrain_id]
            assert s.slope_deg * 2 == round(s.slope_deg * 2)  # 0.5 deg steps
            assert s.turn_deg == 0.0  # straight by default
            terrains.append(s.terrain_id)
            slopes.append(s.slope_deg)
    assert set(terrains) == set(d.terrains)
    assert 0.3 < np.mean(np.asarray(slopes) == 0.0) < 0.6  # 0.4 flat, and draws of 0


def test_bends_when_asked_stay_within_the_loaders_radius(config, tmp_path):
    d = CourseDistribution(bend_fraction=1.0)
    bent = [generate_course(2, i, d) for i in range(60)]
    assert any(c.bends for c in bent)
    for c in bent:
        p = tmp_path / f"{c.name}.yaml"
        p.write_text(course_yaml(c))
        assert load_course(p, config) == c  # the loader checks the radius and the ends


def test_generated_courses_run_from_their_start(config):
    """What the generator makes runs: a few seconds of each of ten courses in both modes
    (slopes from the first segment on, where the start used to blow up)."""
    from exoter_core.onboard.selection.blm_table import load_blm_table

    table = load_blm_table(config.config_dir / "blm_table.yaml")
    steep_start = [c for c in (generate_course(0, i) for i in range(200))
                   if c.segments[0].slope_deg >= 6.0][:5]
    assert steep_start
    for course in steep_start:
        for mode in ("normal_driving", "wheel_walking"):
            run = run_traverse(config, course, mode, table, None, 3.0)
            assert run.ended_by == "duration" and run.duration_s == pytest.approx(3.0)
            assert np.all(np.isfinite(run.path_s))
            assert run.path_s.min() - run.path_s[0] > -0.01  # no slide back (was 7 cm)


def _cli(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "exoter_cli.main", "courses", "generate",
                           *args], capture_output=True, text=True, timeout=120)


def test_the_command_writes_the_courses_and_refuses_to_write_over_them(tmp_path):
    out = tmp_path / "c"
    ok = _cli("--n", "3", "--seed", "4", "--out", str(out))
    assert ok.returncode == 0, ok.stderr
    assert sorted(p.name for p in out.glob("*.yaml")) == [f"gen-s4-000{i}.yaml"
                                                          for i in range(3)]
    before = (out / "gen-s4-0000.yaml").read_bytes()
    again = _cli("--n", "3", "--seed", "5", "--out", str(out))
    assert again.returncode == 2 and "not an empty folder" in again.stderr
    assert (out / "gen-s4-0000.yaml").read_bytes() == before


@pytest.mark.parametrize(("args", "message"), [
    (["--n", "0", "--seed", "1"], "--n"),
    (["--n", "x", "--seed", "1"], "--n"),
    (["--n", "3", "--seed", "-1"], "--seed"),
    (["--n", "3"], "--seed"),
])
def test_bad_input_is_one_error_line(tmp_path, args, message):
    res = _cli(*args, "--out", str(tmp_path / "o"))
    assert res.returncode == 2
    # (pybullet prints its build time when imported: not ours to silence)
    lines = [ln for ln in res.stderr.strip().splitlines() if not ln.startswith("pybullet build")]
    assert len(lines) == 1 and lines[0].startswith("error:") and message in lines[0]
    assert not (tmp_path / "o").exists()
