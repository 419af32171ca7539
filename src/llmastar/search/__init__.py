"""Search: motion models, problems, the compiled kernel and the classical planners on it."""

from llmastar.search.budget import Budget
from llmastar.search.motion import MotionModel
from llmastar.search.planners import Planner
from llmastar.search.problem import Problem
from llmastar.search.result import Result, SearchStats, Status, Trace

__all__ = [
    "Budget",
    "MotionModel",
    "Planner",
    "Problem",
    "Result",
    "SearchStats",
    "Status",
    "Trace",
]
