"""The session engine and the terminal front end: each decision's effect, refused edits, stop, replay."""

from __future__ import annotations

import io
import json
import subprocess
import sys
from pathlib import Path

from llmastar.grid.builtin import PAPER_MAPS
from llmastar.hitl.decisions import Decision
from llmastar.hitl.replay import outcome, replay
from llmastar.hitl.session import Session, SessionSettings
from llmastar.report import result_record
from llmastar.search.problem import Problem
from llmastar.search.result import Status
from llmastar.search.validate import path_violation

ROOT = Path(__file__).resolve().parents[2]


def session(name: str = "double-door-24", advisor: str = "oracle", mode: str = "approve-each",
            start: bool = True) -> Session:
    paper_map = PAPER_MAPS[name]
    problem = Problem(paper_map.grid(), paper_map.start, paper_map.goal)
    made = Session(problem, name, SessionSettings(advisor=advisor, mode=mode, adaptive_value=False))
    return made.start() if start else made


def next_proposal(s: Session) -> dict:
    assert s.wait(timeout=120), "no proposal came"
    assert s.pending is not None
    return s.pending


def test_approve_each_waits_and_accepting_everything_reaches_the_goal():
    s = session()
    proposals = 0
    while not s.done:
        if s.wait(timeout=60) and s.pending is not None:
            proposals += 1
            assert s.decide(Decision("accept"))[0]
    assert s.result is not None and s.result.status is Status.FOUND
    assert path_violation(s.problem, s.result.path) is None
    assert proposals >= 2 and [e["type"] for e in s.events].count("proposal") == proposals


def test_an_edit_moves_the_subgoal_and_an_edit_onto_an_obstacle_changes_nothing():
    s = session()
    first = next_proposal(s)
    ok, message = s.decide(Decision("edit", (0, 0)))
    assert not ok and message == "(0, 0) is an obstacle; the proposal is unchanged."
    ok, message = s.decide(Decision("edit", (99, 3)))
    assert not ok and "off the 24x24 map" in message
    assert s.pending == first
    assert s.decide(Decision("edit", (16, 20)))[0]
    while not s.done:
        if s.wait(timeout=60) and s.pending is not None:
            s.decide(Decision("accept"))
    assert s.result.extras["subgoals"][0] == [16, 20]
    assert (16, 20) in s.result.path and s.result.found


def test_decline_asks_again_and_stop_ends_with_what_was_done():
    s = session()
    next_proposal(s)
    assert s.decide(Decision("decline", text="not that way"))[0]
    second = next_proposal(s)
    assert second["index"] == 1 and second["declined_so_far"] == [f"({second['cell'][0]}, {second['cell'][1]}): not that way"]
    assert s.decide(Decision("accept"))[0]
    next_proposal(s)
    assert s.decide(Decision("stop"))[0]
    s.wait(timeout=30, for_pending=False)
    assert s.result.status is Status.STOPPED
    assert len(s.result.path) > 1 and s.result.path[0] == s.problem.start
    assert s.decide(Decision("accept")) == (False, "the run has finished.")


def test_show_gives_intermediate_results_at_any_time():
    s = session()
    next_proposal(s)
    s.decide(Decision("accept"))
    next_proposal(s)
    snapshot = json.loads(s.decide(Decision("show"))[1])
    assert snapshot["stages"] == 1 and len(snapshot["path"]) > 1 and snapshot["searched"]
    s.decide(Decision("stop"))


def test_on_request_runs_alone_until_interrupted():
    s = session(mode="on-request", start=False)
    assert s.decide(Decision("interrupt"))[0]  # before it starts: the oracle proposes faster than a test can type
    s.start()
    proposal = next_proposal(s)
    assert proposal["index"] == 0
    s.decide(Decision("accept"))
    s.wait(timeout=60, for_pending=False)
    assert s.result.found and s.pending is None


def test_decline_reasons_and_guidance_reach_the_llms_next_prompt():
    s = session("aisle-16", advisor="llm")
    first = next_proposal(s)
    s.decide(Decision("guide", text="stay in the lower half"))
    s.decide(Decision("decline", text="too close to the wall"))
    next_proposal(s)
    s.decide(Decision("stop"))
    s.wait(timeout=60, for_pending=False)
    prompts = [json.loads(line)["request"]["messages"][-1]["content"] for line in s.transcript()["llm_records"]]
    asked_again = [p for p in prompts if "too close to the wall" in p]
    assert asked_again and f"({first['cell'][0]}, {first['cell'][1]}): too close to the wall" in asked_again[0]
    assert "stay in the lower half" in asked_again[0]


def test_a_transcript_replays_to_the_same_result_with_the_llm():
    s = session("canyon-16", advisor="llm")
    next_proposal(s)
    s.decide(Decision("decline", text="pick a cell nearer the goal"))
    next_proposal(s)
    s.decide(Decision("edit", (10, 10)))
    while not s.done:
        if s.wait(timeout=60) and s.pending is not None:
            s.decide(Decision("accept"))
    transcript = json.loads(json.dumps(s.transcript()))
    assert transcript["result"]["found"] and transcript["llm_records"]
    again = replay(transcript)
    assert outcome(result_record(again.result, again.problem, again.map_name)) == outcome(transcript["result"])


def test_the_terminal_front_end_over_standard_input(tmp_path):
    script = "show\ndecline too close to the wall\nedit 0,0\nedit 16,20\naccept\naccept\naccept\naccept\n"
    path = tmp_path / "t.json"
    done = subprocess.run([sys.executable, "-m", "llmastar.cli", "plan", "--map", "double-door-24", "--planner",
                           "llm-astar", "--advisor", "oracle", "--interactive", "--transcript", str(path)],
                          input=script, capture_output=True, text=True, cwd=ROOT, timeout=120)
    out = done.stdout
    assert "(0, 0) is an obstacle; the proposal is unchanged." in out
    assert "decision on proposal 0: decline - too close to the wall" in out
    assert "decision on proposal 1: edit (16, 20)" in out
    assert "P" in out and "finished: found" in out and done.returncode == 0
    replayed = subprocess.run([sys.executable, "-m", "llmastar.cli", "replay", str(path)], capture_output=True,
                              text=True, cwd=ROOT, timeout=120)
    assert replayed.returncode == 0 and "the same result (found" in replayed.stdout


def test_end_of_input_in_approve_each_stops_and_keeps_the_transcript(tmp_path):
    path = tmp_path / "t.json"
    done = subprocess.run([sys.executable, "-m", "llmastar.cli", "plan", "--map", "aisle-24", "--planner",
                           "llm-astar", "--advisor", "oracle", "--interactive", "--transcript", str(path)],
                          input="", capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert done.returncode == 4 and "the run was stopped" in done.stderr
    assert json.loads(path.read_text())["result"]["status"] == "stopped"


def test_terminal_parse_errors_are_sentences():
    from llmastar.hitl.terminal import parse_line

    assert parse_line("edit 3") == "edit needs a cell: row and column."
    assert parse_line("fly") .startswith("unknown action 'fly'")
    assert parse_line("g") == "guide needs some words, for example 'go through the lower door'."
    assert isinstance(parse_line("a"), Decision)
    assert io  # the module is used for stdin-like input elsewhere


def step_session(mode: str = "approve-each") -> Session:
    paper_map = PAPER_MAPS["aisle-24"]
    problem = Problem(paper_map.grid(), paper_map.start, paper_map.goal)
    return Session(problem, "aisle-24", SessionSettings(planner="llm-astar-step", advisor="oracle", mode=mode)).start()


def test_move_proposals_can_be_accepted_declined_edited_and_refused():
    s = step_session()
    first = next_proposal(s)
    assert first["kind"] == "moves" and first["cell"] == [1, 22]
    assert first["moves"] == [[2, 22], [2, 21]] and first["costs"] == [1.0, 1.4142]
    assert s.decide(Decision("edit", (9, 9), cells=((9, 9),))) == (
        False, "(9, 9) is not a valid move from (1, 22); the proposal is unchanged.")
    assert s.decide(Decision("edit", (2, 22), cells=((2, 22),)))[0]      # keep only the move south
    second = next_proposal(s)
    assert second["cell"] == [2, 22]
    assert s.decide(Decision("decline"))[0]                               # every valid move instead
    next_proposal(s)
    s.decide(Decision("stop"))
    s.wait(timeout=30, for_pending=False)
    assert s.result.status is Status.STOPPED
    assert [d["action"] for d in s.decisions] == ["edit", "decline", "stop"]
    assert s.result.stats.open_size + s.result.stats.closed_size >= 8  # the decline opened all neighbours


def test_a_step_session_in_auto_mode_finishes_like_the_planner_alone():
    from llmastar.planners.llm_step import LlmStepAStar
    from llmastar.planners.oracle import OracleAdvisor

    s = step_session(mode="auto")
    s.wait(timeout=60, for_pending=False)
    alone = LlmStepAStar(OracleAdvisor).plan(s.problem)
    assert s.result.path == alone.path and s.result.stats.expanded == alone.stats.expanded
    assert sum(e["type"] == "proposal" for e in s.events) == alone.stats.expanded - 1
