"""The benchmark runner: resume after a kill, the Ray executor, and the table builder."""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from llmastar.bench.executor import read_rows, run_jobs
from llmastar.bench.jobs import Job
from llmastar.bench.suites.generated import meng_jobs, scale_jobs
from llmastar.bench.tables import size_table
from llmastar.llm.spec import LlmSettings
from llmastar.plan_spec import PlanSpec
from tests.llm.fault_server import FaultServer, Scripted, completion

ROOT = Path(__file__).resolve().parents[2]
TIMING = ("wall_s", "llm_seconds")


def comparable(rows: list[dict]) -> dict[str, dict]:
    return {r["key"]: {k: v for k, v in r.items() if k not in TIMING} for r in rows}


def test_a_killed_run_resumes_without_losing_or_duplicating_jobs(tmp_path):
    """Killed while its second job waits on an LLM server that does not answer (so exactly one job is done,
    whatever the machine's speed), the run keeps that row; once the server answers, a rerun adds the rest
    and skips what was done, past a torn last line."""
    out = tmp_path / "scale"
    results = out / "results.csv"
    planners = "astar,llm-greedy"
    with FaultServer() as server:
        server.answer(Scripted(body=completion('{"moves": ["N"]}'), delay_s=600))  # hangs: the job stays in flight
        command = [sys.executable, "-m", "llmastar.cli", "bench", "scale", "--planners", planners, "--factors", "1",
                   "--llm", "openai:fault", "--llm-base-url", server.url, "--workers", "1", "--no-progress",
                   "--out", str(out)]
        process = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                   start_new_session=True)
        deadline = time.monotonic() + 120
        while not (server.requests and read_rows(results)):
            assert time.monotonic() < deadline and process.poll() is None, "the run neither wrote a row nor asked"
            time.sleep(0.05)
        os.killpg(process.pid, signal.SIGKILL)
        process.wait()
        kept = read_rows(results)
        assert [r["planner"] for r in kept] == ["astar"]  # the first job done, the second in flight
        with results.open("a") as handle:
            handle.write("deadbeef,scale,scale:aisle")  # a torn line, as a kill mid-write leaves

        server.answer(Scripted(body=completion('{"moves": ["N"]}')))
        finished = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert finished.returncode == 0, finished.stderr
    rows = read_rows(results)
    llm = LlmSettings(spec="openai:fault", base_url=server.url)
    expected = {job.key() for job in scale_jobs(planners.split(","), [1], llm, "llm")}
    assert rows[0]["key"] == kept[0]["key"]
    assert len(rows) == len({r["key"] for r in rows}) == 6
    assert {r["key"] for r in rows} == expected


@pytest.mark.slow  # starts a local Ray
def test_the_ray_executor_gives_the_same_results_as_local_processes(tmp_path):
    jobs = meng_jobs(seed=1, maps=1, planners=["astar", "gbfs", "llm-astar"], llm=LlmSettings(), advisor="oracle")
    local = run_jobs(jobs, tmp_path / "local.csv", executor="local", workers=2, progress=False)
    on_ray = run_jobs(jobs, tmp_path / "ray.csv", executor="ray", progress=False)
    assert len(local) == len(jobs) == 30
    assert comparable(on_ray) == comparable(local)


def test_a_rerun_with_everything_done_runs_nothing(tmp_path):
    jobs = [Job(suite="t", map="aisle-16", row="A*", spec=PlanSpec(planner="astar"))]
    first = run_jobs(jobs, tmp_path / "r.csv", progress=False)
    again = run_jobs(jobs, tmp_path / "r.csv", progress=False, on_row=lambda row: (_ for _ in ()).throw(AssertionError))
    assert first == again


def test_the_table_builder_on_a_small_known_results_file(tmp_path):
    path = tmp_path / "known.csv"
    fields = ["key", "row", "map", "found", "path_length", "mdt", "search_complexity", "llm_calls", "prompt_tokens",
              "completion_tokens", "llm_seconds"]
    values = [
        ["a", "P", "m1", "True", "10", "1", "100", "4", "400", "40", "2.0"],
        ["b", "P", "m1", "True", "12", "3", "110", "6", "600", "60", "4.0"],
        ["c", "P", "m1", "False", "", "", "150", "8", "800", "80", "6.0"],
        ["d", "P", "m2", "True", "7", "0", "30", "0", "0", "0", "0"],
    ]
    with path.open("w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(fields)
        writer.writerows(values)
    rows = list(csv.DictReader(path.open()))
    table = size_table(rows, ["m1", "m2"], paper={"theirs": {"path_length": (9, 8)}})
    lines = table.splitlines()
    assert lines[2] == ("| P | 3/4 | 11 ± 1.41 / 7 | 2 ± 1.41 / 0 | 120 ± 26.46 / 30 | 6 ± 2.00 / 0 "
                        "| 600 ± 200.00 / 0 | 60 ± 20.00 / 0 | 4 ± 2.00 / 0 |")
    no_llm = size_table([{**r, "llm_calls": "0"} for r in rows], ["m1", "m2"]).splitlines()[2]
    assert no_llm == "| P | 3/4 | 11 ± 1.41 / 7 | 2 ± 1.41 / 0 | 120 ± 26.46 / 30 | - | - | - | - |"
    assert lines[3] == "| paper: theirs | | 9 / 8 |  |  |  |  |  |  |"


def test_a_results_file_with_other_columns_is_refused_not_mixed(tmp_path):


    from llmastar.errors import InputError

    path = tmp_path / "old.csv"
    path.write_text("row,planner,map\nA*,astar,aisle-16\n")
    with pytest.raises(InputError, match="not a results file of this version"):
        run_jobs([Job(suite="t", map="aisle-16", row="A*", spec=PlanSpec(planner="astar"))], path, progress=False)
    assert path.read_text() == "row,planner,map\nA*,astar,aisle-16\n"


def test_the_paper_tables_put_ppos_training_coverage_and_llm_astars_stage_sum_beside_their_search():
    from llmastar.bench.suites.paper import paper_tables

    def row(label, planner, name, complexity, **extras):
        return {"row": label, "map": name, "planner": planner, "found": "True", "path_length": "30", "mdt": "0",
                "search_complexity": str(complexity), "llm_calls": "0", "extras": json.dumps(extras)}

    rows = [row("PPO", "ppo", "aisle-24", 30, training_cells_visited=373),
            row("llm-astar [oracle bound]", "llm-astar", "aisle-24", 113, search_summed_over_stages=135)]
    text = paper_tables(rows)
    assert "| PPO | cells visited in training (what the paper's PPO column counts) | 373 | - | - |" in text
    assert "| llm-astar [oracle bound] | open + closed summed over the stages" in text and "| 135 | - | - |" in text
    assert "### 24x24 maps" in text and "16x16" not in text and "32x32" not in text  # no table without results
