"""The paper's LLM A* as its authors ran it: at every expanded cell the advisor names the moves worth
taking, and only those neighbours enter the open list (ranked by f = g + h, a correct A*)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from llmastar.advice.advisor import Advisor, Expanded, move_question
from llmastar.grid.core import Cell
from llmastar.planners.base import AdvisedPlanner, Run
from llmastar.planners.hooked_search import SearchRecord, hooked_astar
from llmastar.search.budget import Budget
from llmastar.search.problem import Problem


@dataclass
class PruningHook:
    """Asks the advisor per expansion. With no valid proposal it allows every valid move; the moves it
    prunes are held back and admitted if the open list runs dry, so the search stays complete. Both
    count as fallbacks."""

    problem: Problem
    advisor: Advisor
    run: Run
    held_back: list[tuple[Cell, Cell]] = field(default_factory=list)

    def __call__(self, cell: Cell, parent: Cell | None, g: float) -> Sequence[Cell]:
        question = move_question(self.problem, cell, parent, g)
        valid = question.valid
        self.advisor.observe(Expanded(cell))
        proposed = set(self.advisor.moves(question) or [])
        chosen = [n for n in valid if n in proposed]
        if not chosen:
            self.run.fallbacks += 1
            chosen = list(valid)
        self.held_back.extend((cell, n) for n in valid if n not in chosen)
        return chosen

    def reserve(self) -> list[tuple[Cell, Cell]]:
        released, self.held_back = self.held_back, []
        if released:
            self.run.fallbacks += 1
        return released


@dataclass(frozen=True)
class LlmStepAStar(AdvisedPlanner):
    #: "textbook" (f = g + h) or "seed" (the authors' ranking, as the paper's LLM rows were searched).
    ranking: str = "textbook"
    #: The heuristic's weight w (f = g + w*h): the LLM's pruning over weighted A*, the baseline to beat.
    weight: float = 1.0
    name: str = "llm-astar-step"

    def search(self, problem: Problem, advisor: Advisor, budget: Budget, run: Run, started: float) -> None:
        hook = PruningHook(problem, advisor, run)
        record = SearchRecord()
        try:
            hooked_astar(
                problem,
                problem.start,
                [problem.goal],
                hook,
                budget=budget,
                clock_start=started,
                record=record,
                reserve=hook.reserve,
                seed_ranking=self.ranking == "seed",
                h_weight=self.weight,
            )
        finally:
            run.take(record)
