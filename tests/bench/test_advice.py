"""`llmastar bench advice`: the noisy-oracle curve, its break-even accuracies, resuming and Ray."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from llmastar.bench.executor import read_rows
from llmastar.bench.suites.advice import Point, break_even, break_even_text, curve
from llmastar.cli import app
from tests.bench.ray_and_local import rows_both_ways

runner = CliRunner()


def point(accuracy: float, ratio: float, found: int = 3) -> Point:
    return Point(accuracy, ratio, 0.0, 1.0, found, 3)


def test_break_even_interpolates_between_the_accuracies_around_the_crossing():
    points = [point(0.0, 1.4), point(0.5, 1.2), point(1.0, 0.8)]
    where, first = break_even(points, 1.0)
    assert where == pytest.approx(0.75)
    assert first.accuracy == 1.0
    assert break_even_text(points, 1.0).startswith("P≈0.75")


def test_break_even_is_none_when_the_planner_never_gets_below_and_first_when_always():
    assert break_even([point(0.0, 1.4), point(1.0, 1.1)], 1.0) is None
    assert break_even_text([point(0.0, 1.4), point(1.0, 1.1)], 1.0) == "never on this grid"
    assert break_even_text([point(0.0, 0.4), point(1.0, 0.3)], 1.0) == "already at P=0"


def test_a_point_that_misses_the_goal_does_not_count_as_beating_the_baseline():
    # Fewer cells at P = 0.5, but a run stopped short of the goal: the break-even is the next P, measured.
    points = [point(0.0, 0.5, found=1), point(0.5, 0.4, found=2), point(1.0, 0.3)]
    assert break_even(points, 1.0)[0] == 1.0
    assert break_even_text(points, 1.0).startswith("P=1,")


def test_a_dip_below_the_baseline_that_does_not_last_is_not_the_break_even():
    points = [point(0.0, 1.3), point(0.25, 0.9), point(0.5, 1.1), point(1.0, 0.5)]
    assert break_even(points, 1.0)[0] == pytest.approx(0.5 + 0.1 / 0.6 * 0.5)


def test_bench_advice_writes_the_curve_the_table_and_a_figure_per_planner_and_resumes(tmp_path):
    args = ["bench", "advice", "--maps", "aisle-24,canyon-24", "--planners", "llm-astar-step,llm-waypoints",
            "--accuracies", "1,0", "--seeds", "2", "--out", str(tmp_path), "--no-progress"]
    first = runner.invoke(app, args)
    assert first.exit_code == 0, first.output
    rows = read_rows(tmp_path / "results.csv")
    # 3 baselines per map, and 2 planners x 2 accuracies x 2 seeds per map.
    assert len(rows) == 2 * (3 + 2 * 2 * 2)
    record = json.loads((tmp_path / "curve.json").read_text())
    step = {p["accuracy"]: p for p in record["planners"]["llm-astar-step"]}
    # The perfect adviser prunes to the optimal moves: fewer cells than A*; the random one more.
    assert step[1.0]["search_ratio"] < 1.0 < step[0.0]["search_ratio"]
    assert step[1.0]["path_ratio"] == 1.0
    assert record["baselines"]["astar"]["search_ratio"] == 1.0
    assert "| llm-astar-step | P≈" in first.output and "| llm-waypoints |" in first.output
    for planner in ("llm-astar-step", "llm-waypoints"):
        assert (tmp_path / "figures" / f"advice-{planner}.png").stat().st_size > 10_000
    again = runner.invoke(app, args)
    assert again.exit_code == 0
    assert read_rows(tmp_path / "results.csv") == rows


def test_the_noisy_oracle_at_p1_gives_the_oracle_rows_numbers(tmp_path):
    from llmastar.bench.executor import run_jobs
    from llmastar.bench.jobs import Job
    from llmastar.bench.suites.advice import advice_jobs
    from llmastar.plan_spec import PlanSpec

    rows = run_jobs(advice_jobs(["double-door-24"], ["llm-astar-step"], [1.0], 1), tmp_path / "r.csv", progress=False)
    spec = PlanSpec(planner="llm-astar-step", advisor="oracle")
    oracle = run_jobs([Job(suite="t", map="double-door-24", row="o", spec=spec)], tmp_path / "o.csv", progress=False)[0]
    mine = next(r for r in rows if r["planner"] == "llm-astar-step")
    assert mine["search_complexity"] == oracle["search_complexity"]
    astar = next(r for r in rows if r["planner"] == "astar")
    assert curve(rows)["llm-astar-step"][0].search_ratio == pytest.approx(
        int(oracle["search_complexity"]) / int(astar["search_complexity"]))


@pytest.mark.slow  # starts a local Ray
def test_bench_advice_on_ray_gives_the_same_rows_as_local(tmp_path):
    base = ["bench", "advice", "--maps", "aisle-16", "--planners", "llm-astar-step", "--accuracies", "0.5",
            "--seeds", "2", "--no-progress"]
    local, on_ray = rows_both_ways(base, tmp_path, ("key", "search_complexity", "path_length"))
    assert on_ray == local


@pytest.mark.parametrize("args, message", [
    (["--planners", "astar"], "--planners takes advised planners only"),
    (["--accuracies", "0.5,1.5"], "accuracy must be a number from 0 to 1"),
    (["--maps", "nowhere-24"], "nowhere-24"),
])
def test_bench_advice_refuses_bad_input_in_one_sentence(tmp_path, args, message):
    result = runner.invoke(app, ["bench", "advice", "--out", str(tmp_path), "--no-progress", *args])
    assert result.exit_code == 2
    assert message in result.output
    assert "Traceback" not in result.output
