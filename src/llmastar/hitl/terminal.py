"""The terminal front end: the map in colour with the proposal marked, and short typed commands.
It reads plain standard input, so a session can be scripted with a pipe."""

from __future__ import annotations

import json
import threading
from collections.abc import Callable
from typing import IO

import numpy as np

from llmastar.advice.steering import Decision
from llmastar.hitl.decisions import parse_decision
from llmastar.hitl.session import Session

HELP = (
    "commands: accept (a) | decline [reason] (d) | edit I,J [I,J ...] (e) | guide TEXT (g) | show (s) | "
    "interrupt (i) | stop (q) | help (h)"
)
ALIASES = {
    "a": "accept",
    "d": "decline",
    "e": "edit",
    "g": "guide",
    "s": "show",
    "q": "stop",
    "i": "interrupt",
    "h": "help",
    "?": "help",
}
COLOURS = {"#": "\x1b[90m", "+": "\x1b[36m", "*": "\x1b[33m", "S": "\x1b[32;1m", "G": "\x1b[31;1m", "P": "\x1b[35;1m"}


def draw(session: Session, proposal: list[list[int]] | None, color: bool) -> str:
    """'#' obstacle, '.' free, '+' searched, '*' path so far, 'S' start, 'G' goal, 'P' the proposal
    (the sub-goal, or the cells the proposed moves lead to)."""
    grid, snapshot = session.problem.grid, session.snapshot()
    chars = np.where(grid.free, ".", "#").astype("<U1")
    for i, j in snapshot.get("searched", []):
        chars[i, j] = "+"
    for i, j in snapshot.get("path", []):
        chars[i, j] = "*"
    chars[session.problem.start] = "S"
    chars[session.problem.goal] = "G"
    for cell in proposal or []:
        if grid.in_bounds((cell[0], cell[1])):
            chars[cell[0], cell[1]] = "P"
    rows = ["".join(f"{COLOURS[c]}{c}\x1b[0m" if color and c in COLOURS else c for c in row) for row in chars]
    return "\n".join(rows)


def parse_line(line: str) -> Decision | str:
    """A typed command as a decision, or a sentence saying what is wrong with it."""
    word, _, rest = line.strip().partition(" ")
    action = ALIASES.get(word.lower(), word.lower())
    if action == "help":
        return HELP
    data: dict = {"action": action, "text": rest}
    if action == "edit":
        pairs = [p.split(",") for p in rest.replace(", ", ",").split()]
        data["cells"] = pairs if pairs and all(len(p) == 2 for p in pairs) else None
        data["text"] = ""
    try:
        return parse_decision(data)
    except ValueError as error:
        return str(error)


def run_terminal(session: Session, lines: IO[str], say: Callable[[str], None], color: bool = False) -> None:
    """Drive a session from `lines` until it finishes. Everything shown goes through the session's event
    stream, so the screen keeps the order of events; end of input means nobody is left to answer."""
    say(f"planning on {session.map_name} in {session.mode} mode; {HELP}")

    def read() -> None:
        for line in lines:
            if session.done:
                break
            if line.strip():
                _take(session, line)
        if not session.done:
            if session.mode == "approve-each":
                session.note("end of input: nobody is left to approve, so the run stops here.")
            else:
                session.note("end of input: the run goes on alone, and stops if it needs an answer.")
        session.close_input()

    session.start()
    threading.Thread(target=read, daemon=True, name="llmastar-terminal-input").start()
    shown = 0
    while True:
        session.wait_for_event(shown, timeout=0.5)
        while shown < len(session.events):
            _report(session, session.events[shown], say, color)
            shown += 1
        if session.done and shown >= len(session.events):
            return


def _take(session: Session, line: str) -> None:
    """One typed line: a decision for the session, or a sentence saying what is wrong with it."""
    parsed = parse_line(line)
    if isinstance(parsed, str):
        session.note(parsed)
        return
    if parsed.action in ("accept", "decline", "edit"):
        # A scripted line may arrive before its proposal: wait for one (or the end of the run).
        while not session.wait(timeout=1.0, for_pending=True):
            pass
    ok, message = session.decide(parsed)
    if parsed.action == "show" and ok:
        session.note(_show(message))
    elif not ok or parsed.action in ("interrupt", "stop"):
        session.note(message)


def _show(message: str) -> str:
    snapshot = json.loads(message)
    return (
        f"so far: stage {snapshot.get('stages', 0)}, path {len(snapshot['path'])} cells, "
        f"{len(snapshot.get('searched', []))} cells searched, {snapshot.get('llm_calls', 0)} LLM calls, "
        f"{snapshot.get('prompt_tokens', 0)} prompt + {snapshot.get('completion_tokens', 0)} completion tokens"
    )


def _cells(cells: list[list[int]]) -> str:
    return " ".join(f"({c[0]}, {c[1]})" for c in cells) or "none"


def _report(session: Session, event: dict, say: Callable[[str], None], color: bool) -> None:
    kind = event["type"]
    if kind == "proposal":
        say(draw(session, event["cells"], color))
        origin = (
            ""
            if event["from_advisor"]
            else " (the planner's default: you answer)"
            if session.spec.advisor == "person"
            else " (the advisor gave nothing usable: the planner's own choice)"
        )
        if event["kind"] == "moves":
            moves = ", ".join(f"({m[0]}, {m[1]}) cost {c}" for m, c in zip(event["moves"], event["costs"]))
            say(f"proposal {event['index']}: from ({event['cell'][0]}, {event['cell'][1]}) take {moves}{origin}")
        elif event["kind"] == "subgoal":
            say(
                f"proposal {event['index']}: sub-goal ({event['cell'][0]}, {event['cell'][1]}) from "
                f"({event['current'][0]}, {event['current'][1]}), straight-line distance {event['distance']}{origin}"
            )
        else:
            say(f"proposal {event['index']}: waypoints {_cells(event['cells'])}{origin}")
    elif kind == "decision":
        cells = " ".join(f"({c[0]}, {c[1]})" for c in event.get("cells") or [])
        say(
            f"decision on proposal {event['proposal']}: {event['action']}"
            + (f" {cells}" if cells and event["action"] == "edit" else "")
            + (f" - {event['text']}" if event.get("text") else "")
        )
    elif kind == "guidance":
        say(f"guidance noted: {event['text']}")
    elif kind == "note":
        say(event["text"])
    elif kind == "stage":
        say(
            f"stage {event['stage']} done: path {event['path_length']} cells, search complexity "
            f"{event['search_complexity']}"
        )
    elif kind == "finished":
        say(draw(session, None, color))
        length = f", path length {event['path_length']}, MDT {event['mdt']}" if event["found"] else ""
        say(
            f"finished: {event['status']}{length}, search complexity {event['search_complexity']}, "
            f"{event['llm_calls']} LLM calls"
        )
    elif kind == "error":
        say(f"error: {event['message']}")
