"""Every planner by name, with its capabilities as data: the one place that turns a PlanSpec into a
planner, and the only place that wires planners, advisors and replanners together.

    import llmastar
    planner = llmastar.get_planner("llm-astar", advisor="oracle")
    planner = llmastar.build_planner(llmastar.PlanSpec.of("wastar", weight=3))
"""

from llmastar.catalog.entry import Attached, PlannerEntry
from llmastar.registry.build import advisor_for, build_planner, search_words, setup_for
from llmastar.registry.check import check_spec
from llmastar.registry.entries import (
    REGISTRY,
    advised_planners,
    ahead_askers,
    askers_of,
    move_askers,
    planner_entry,
    planners,
    plugin_failures,
    reference_planner,
    steerable_planners,
    users,
)
from llmastar.registry.options import OptionField, fit_spec, holders, option_fields, options_of

__all__ = [
    "REGISTRY",
    "Attached",
    "OptionField",
    "PlannerEntry",
    "advised_planners",
    "advisor_for",
    "ahead_askers",
    "askers_of",
    "build_planner",
    "check_spec",
    "fit_spec",
    "holders",
    "move_askers",
    "option_fields",
    "options_of",
    "planner_entry",
    "planners",
    "plugin_failures",
    "reference_planner",
    "search_words",
    "setup_for",
    "steerable_planners",
    "users",
]
