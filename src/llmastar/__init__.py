"""llmastar: LLM-advised A* path planning on occupancy grids, with a person in the loop."""

from llmastar.errors import LlmastarError, MapFormatError
from llmastar.grid import Grid, MapSpec, load_map
from llmastar.registry import PlannerOptions, get_planner
from llmastar.search import Budget, MotionModel, Problem, Result, Status

__all__ = [
    "Budget",
    "Grid",
    "LlmastarError",
    "MapFormatError",
    "MapSpec",
    "MotionModel",
    "PlannerOptions",
    "Problem",
    "Result",
    "Status",
    "get_planner",
    "load_map",
]
__version__ = "0.1.0"
