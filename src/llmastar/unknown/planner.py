"""Any planner of the registry as a robot in terrain it has not seen: the Planner that `--sensing R` builds.

`astar` replans with RepeatedAStar and `dstar-lite` with DStarLite (they send the robot the same way;
D* Lite repairs its search instead of starting again). Every other planner plans from scratch on the
belief each time (its advisor is asked about the belief's map); an oracle advisor is given the true map
instead, and its label says so.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from llmastar.errors import InputError
from llmastar.llm.client import LlmBudget
from llmastar.search.budget import Budget
from llmastar.search.problem import Problem
from llmastar.search.result import Result
from llmastar.unknown.replanners import DStarLite, PlannerReplanner, RepeatedAStar, Replanner
from llmastar.unknown.sensing import SensingModel
from llmastar.unknown.traverse import Traversal

if TYPE_CHECKING:
    from llmastar.registry import PlannerOptions

TRUE_MAP_ORACLE_LABEL = "oracle (knows the true map; upper bound, not an LLM)"


def load_prior(path: Path | np.ndarray | None) -> tuple[np.ndarray | None, str]:
    """The prior map's free cells (what the robot believed before it started) and its name."""
    if path is None:
        return None, ""
    if isinstance(path, np.ndarray):
        return path.astype(bool), "given"
    from llmastar.grid.load import load_map

    return load_map(str(path)).grid.free, Path(path).name


def true_map_advisor(options: PlannerOptions, truth: Problem) -> PlannerOptions:
    """The oracle (and the noisy oracle) answer from the true map, not the belief: an upper bound."""
    from llmastar.planners.noisy_oracle import NoisyOracleAdvisor, is_noisy_oracle, noisy_label, parse_accuracy
    from llmastar.planners.oracle import OracleAdvisor

    chosen = options.advisor
    if chosen == "oracle":
        def make(belief: Problem) -> OracleAdvisor:
            advisor = OracleAdvisor(dataclasses.replace(truth, start=belief.start))
            advisor.label = TRUE_MAP_ORACLE_LABEL
            return advisor
    elif isinstance(chosen, str) and is_noisy_oracle(chosen):
        accuracy = parse_accuracy(chosen)

        def make(belief: Problem) -> NoisyOracleAdvisor:  # type: ignore[misc]
            advisor = NoisyOracleAdvisor(dataclasses.replace(truth, start=belief.start), accuracy, options.seed)
            advisor.label = f"{noisy_label(accuracy)}, knows the true map"
            return advisor
    else:
        return options
    return dataclasses.replace(options, advisor=make)


@dataclass(frozen=True)
class DStarLitePlanner:
    """D* Lite on a map it knows whole: one search (backward, from the goal), no repairs to make."""

    name: str = "dstar-lite"

    def plan(self, problem: Problem, budget: Budget = Budget(), trace: bool = False) -> Result:
        whole = SensingModel(max(problem.grid.shape))
        return Traversal(DStarLite(problem.motion), whole).run(problem, budget, trace)


@dataclass(frozen=True)
class SensingPlanner:
    planner: str
    options: PlannerOptions
    sensing: SensingModel

    @property
    def name(self) -> str:
        return self.planner

    def replanner(self, problem: Problem) -> Replanner:
        if self.planner == "astar":
            if self.options.ranking != "textbook":
                raise InputError("--ranking seed has no effect with --sensing: the robot replans with textbook A*.")
            if self.options.replan_search not in ("backward", "forward"):
                raise InputError(f"--replan-search must be 'backward' or 'forward', not '{self.options.replan_search}'.")
            if self.options.replan_search == "backward":
                return RepeatedAStar(problem.motion, name="astar")
        if self.planner == "dstar-lite":
            return DStarLite(problem.motion)
        from llmastar.registry import build_planner

        options = true_map_advisor(dataclasses.replace(self.options, sensing=None, sensing_model="square", prior=None,
                                                       replan_search="backward"), problem)
        build_planner(self.planner, options)  # refuse a bad option before the robot moves

        def build(remaining: LlmBudget) -> object:
            return build_planner(self.planner, dataclasses.replace(
                options, llm=dataclasses.replace(options.llm, budget=remaining)))

        return PlannerReplanner(build, problem.motion, self.planner, options.llm.budget)

    def plan(self, problem: Problem, budget: Budget = Budget(), trace: bool = False) -> Result:
        prior, prior_name = load_prior(self.options.prior)
        return Traversal(self.replanner(problem), self.sensing, prior, prior_name).run(problem, budget, trace)
