"""The prompts: the initial content of the paper's Section IV-C (in our own words) and the questions.

Coordinates in every prompt are (row, column), as everywhere in the code.
"""

from __future__ import annotations

from collections.abc import Sequence

from llmastar.grid.core import Cell
from llmastar.llm.obstacles import describe_obstacles
from llmastar.llm.schemas import DIRECTION_DELTAS
from llmastar.search.problem import Problem

Message = dict[str, str]


def _moves_text() -> str:
    return ", ".join(f"{name} ({di:+d},{dj:+d})" for name, (di, dj) in DIRECTION_DELTAS.items())


def system_prompt(problem: Problem, obstacle_style: str = "auto") -> str:
    grid, motion = problem.grid, problem.motion
    diagonal = "sqrt(2)" if motion.cost == "octile" else "2"
    corner = ("A diagonal move may pass a blocked corner." if motion.corner_cutting
              else "A diagonal move is allowed only if it does not pass between two obstacles at a corner.")
    return "\n".join([
        "You help a robot plan a path on a grid map.",
        f"The map has {grid.height} rows and {grid.width} columns. A cell is written (row, column); "
        f"row 0 is the top row, column 0 the left column; rows grow downward, columns to the right.",
        f"The robot starts at {_cell(problem.start)} and must reach the goal at {_cell(problem.goal)}.",
        describe_obstacles(grid, obstacle_style),
        f"Moves, as (row change, column change): {_moves_text()}.",
        f"A straight move costs 1 and a diagonal move costs {diagonal}. {corner}",
        "Objective: a short collision-free path from start to goal.",
        "Rules: never move into an obstacle or off the map; move toward the goal, or where the person "
        "guiding you says; prefer choices that let the search finish quickly.",
        "Answer with JSON only.",
    ])


def _cell(cell: Cell) -> str:
    return f"({cell[0]}, {cell[1]})"


def _guidance(guidance: Sequence[str]) -> str:
    if not guidance:
        return ""
    return "\nThe person guiding you said: " + " / ".join(g.strip()[:300] for g in guidance)


def move_question(cell: Cell, parent: Cell | None, goal: Cell, guidance: Sequence[str] = ()) -> str:
    came = f", arrived from {_cell(parent)}" if parent is not None else ""
    return (f"The robot is at {_cell(cell)}{came}. The goal is {_cell(goal)}. Which moves are worth taking "
            f"from here? Reply as {{\"moves\": [...]}} with names from N, S, W, E, NW, NE, SW, SE."
            f"{_guidance(guidance)}")


def subgoal_question(current: Cell, goal: Cell, subgoals: Sequence[Cell], explored: str,
                     key_points: Sequence[Cell], guidance: Sequence[str] = (),
                     declined: Sequence[str] = ()) -> str:
    history = ", ".join(_cell(c) for c in subgoals) or "none yet"
    keys = ", ".join(_cell(c) for c in key_points[-12:]) or "none yet"
    refused = ("\nProposals the person declined: " + "; ".join(d[:200] for d in declined)) if declined else ""
    return (f"The robot is at {_cell(current)}; the goal is {_cell(goal)}.\n"
            f"Sub-goals reached so far: {history}.\nExplored so far: {explored}.\n"
            f"Key points where the search changed branch: {keys}.{refused}{_guidance(guidance)}\n"
            "Pick the next sub-goal: a free cell between here and the goal that the robot can reach, "
            "or the goal itself when it is near. Reply as {\"row\": R, \"col\": C, \"reason\": \"...\"}.")


def waypoints_question(start: Cell, goal: Cell, guidance: Sequence[str] = ()) -> str:
    return (f"List waypoints (free cells) for a path from {_cell(start)} to {_cell(goal)} that goes around "
            "the obstacles, in order, without the start and goal. Reply as "
            "{\"waypoints\": [{\"row\": R, \"col\": C}, ...]}." + _guidance(guidance))


def reward_question(current: Cell, goal: Cell, subgoal: Cell, guidance: Sequence[str] = ()) -> str:
    return (f"The robot at {_cell(current)} is heading for the sub-goal {_cell(subgoal)} on the way to "
            f"{_cell(goal)}. Mark up to 6 rectangles of cells to prefer or to avoid. Reply as "
            "{\"regions\": [{\"top\": R, \"left\": C, \"bottom\": R, \"right\": C, "
            "\"kind\": \"prefer\" or \"avoid\"}, ...]}." + _guidance(guidance))


def initial_messages(problem: Problem, obstacle_style: str = "auto") -> list[Message]:
    return [{"role": "system", "content": system_prompt(problem, obstacle_style)}]
