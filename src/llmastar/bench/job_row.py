"""Run one job and flatten its Result into a results row. Runs in worker processes and on Ray."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import numpy as np

from llmastar.bench.jobs import Job
from llmastar.grid.core import Grid
from llmastar.bench.maps import resolve
from llmastar.errors import InputError, LlmError
from llmastar.llm.client import LlmBudget
from llmastar.llm.spec import LlmSettings
from llmastar.registry import PlannerOptions, build_planner
from llmastar.report import result_record
from llmastar.search.motion import MotionModel
from llmastar.search.problem import Problem
from llmastar.search.result import Status

COLUMNS = ("key", "suite", "map", "query", "row", "planner", "advisor", "seed", "status", "found", "path_length",
           "moves", "cost", "optimum", "mdt", "search_complexity", "expanded", "llm_calls", "prompt_tokens",
           "completion_tokens", "llm_seconds", "fallbacks", "wall_s", "llm", "extras")
EXTRA_KEYS = ("stages", "subgoals", "jump_points", "waypoints", "walk_steps", "training_cells_visited",
              "training_episodes", "training_seconds", "search_unit", "cells_scanned", "evaluated_tokens", "move_advice",
              "search_summed_over_stages", "sensing", "prior", "replans", "plans", "search_effort", "expanded_summed",
              "cells_known", "travelled_cost")


def llm_settings(job: Job) -> LlmSettings:
    v = job.llm
    return LlmSettings(spec=v.get("spec", "embedded"), base_url=v.get("base_url"),
                       temperature=v.get("temperature", 0.0), seed=job.seed, timeout_s=v.get("timeout_s", 60.0),
                       cache=Path(v["cache"]) if v.get("cache") else None, replay=bool(v.get("replay")),
                       budget=LlmBudget(max_calls=v.get("max_calls"), max_tokens=v.get("max_tokens"),
                                        max_seconds=v.get("max_seconds")),
                       move_advice=v.get("move_advice", "list"))


def job_prior(job: Job, grid: Grid) -> np.ndarray | None:
    if not job.prior:
        return None
    from llmastar.bench.suites.unknown import stale_prior

    return stale_prior(grid, int(job.prior.removeprefix("stale:")))


def row_slug(label: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", label.lower()).strip("-")


def figure_name(job: Job) -> str:
    return f"{job.map.replace(':', '-')}__{row_slug(job.row)}__q{job.query}__s{job.seed}.png"


def run_job(job: Job, figure_dir: str | None = None) -> dict[str, Any]:
    grid, start, goal = resolve(job.map)
    if job.start is not None:
        start = (int(job.start[0]), int(job.start[1]))
    if job.goal is not None:
        goal = (int(job.goal[0]), int(job.goal[1]))
    if start is None or goal is None:
        raise InputError(f"the benchmark map {job.map} has no start and goal.")
    problem = Problem(grid, start, goal, MotionModel(corner_cutting=job.corner_cutting))
    options = PlannerOptions(ranking=job.ranking, advisor=job.advisor, llm=llm_settings(job),
                             obstacle_style=job.llm.get("obstacles", "auto"), history=job.llm.get("history", 0),
                             env_value=job.env_value, seed=job.seed, ppo_episodes=job.ppo_episodes,
                             sensing=job.sensing, sensing_model=job.sensing_model, prior=job_prior(job, grid),
                             replan_search=job.replan_search)
    result = build_planner(job.planner, options).plan(problem, trace=figure_dir is not None)
    if result.status is Status.LLM_FAILED:
        # Not a row: the suite stops here, and a rerun (the server back, the record complete) does this job again.
        raise LlmError(str(result.extras.get("llm_error", "the LLM failed.")))
    record = result_record(result, problem, grid.name)
    if figure_dir is not None:
        from llmastar.viz import draw, figure_title, save_figure

        title = figure_title(job.row, grid.name, result, problem.start, problem.goal)
        save_figure(draw(grid, problem.start, problem.goal, result, title), Path(figure_dir) / figure_name(job))
    row = {column: record.get(column) for column in COLUMNS}
    row.update(key=job.key(), suite=job.suite, map=job.map, query=job.query, row=job.row, planner=job.planner,
               advisor=record.get("advisor", ""), seed=job.seed, optimum=job.optimum,
               llm=job.llm.get("spec", "") if job.uses_llm else "",
               extras=json.dumps({k: record[k] for k in EXTRA_KEYS if k in record}))
    return row
