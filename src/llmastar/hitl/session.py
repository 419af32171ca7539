"""The session engine: a planning run as a stream of events and a person's decisions.

The planner (the hierarchical LLM A*) runs in its own thread and calls back at every proposed
sub-goal; the session turns that into events, waits for decisions as the mode says, and records
everything in a transcript that replays to the same result (the LLM's replies are recorded too).
"""

from __future__ import annotations

import dataclasses
import json
import queue
import tempfile
import threading
import time
from pathlib import Path
from typing import Any, Literal

from llmastar import metrics
from llmastar.grid.core import Cell
from llmastar.grid.text import format_text
from llmastar.hitl.decisions import Decision, edit_problem
from llmastar.llm.spec import LlmSettings
from llmastar.planners.advisor import Advisor, StageContext
from llmastar.planners.hierarchical import Exploration, HierarchicalLlmAStar
from llmastar.planners.llm_step import LlmStepAStar
from llmastar.planners.review import StopPlanning, Verdict
from llmastar.planners.registry import PlannerOptions, advisor_factory
from llmastar.report import result_record
from llmastar.search.problem import Problem
from llmastar.search.result import Result

Mode = Literal["auto", "approve-each", "on-request"]
MODES: tuple[str, ...] = ("auto", "approve-each", "on-request")
TRANSCRIPT_VERSION = 1


PLANNERS: tuple[str, ...] = ("llm-astar", "llm-astar-step")


@dataclasses.dataclass(frozen=True)
class SessionSettings:
    #: llm-astar proposes sub-goals; llm-astar-step proposes the moves worth taking at every expansion.
    planner: str = "llm-astar"
    advisor: str = "llm"
    llm: LlmSettings = LlmSettings()
    mode: Mode = "approve-each"
    max_stages: int = 8
    adaptive_value: bool = True
    seed: int = 0
    obstacle_style: str = "auto"


class Session:
    def __init__(self, problem: Problem, map_name: str, settings: SessionSettings,
                 scripted: list[dict] | None = None, llm_records: list[str] | None = None) -> None:
        if settings.mode not in MODES:
            raise ValueError(f"unknown mode '{settings.mode}'; use one of {', '.join(MODES)}.")
        if settings.planner not in PLANNERS:
            raise ValueError(f"a session steers {' or '.join(PLANNERS)}, not '{settings.planner}'.")
        self.problem, self.map_name, self.settings = problem, map_name, settings
        self.events: list[dict[str, Any]] = []
        self.decisions: list[dict[str, Any]] = []
        self.result: Result | None = None
        self.error: str | None = None
        self._lock = threading.Lock()
        self._changed = threading.Condition(self._lock)
        self._inbox: queue.Queue[Decision] = queue.Queue()
        self._guidance: list[str] = []
        self._pending_guidance: list[str] = []
        self._pending: dict[str, Any] | None = None
        self._interrupted = False
        self._stop = False
        self._proposals = 0
        self._scripted = list(scripted) if scripted is not None else None
        self._snapshot: dict[str, Any] = {"stage": 0, "path": [list(problem.start)], "searched": [], "stages": 0}
        self._advisor: Advisor | None = None
        self._expanded: list[Cell] = []
        self._record_dir = tempfile.TemporaryDirectory(prefix="llmastar-session-")
        self._record = Path(self._record_dir.name) / "llm.jsonl"
        if llm_records is not None:
            self._record.write_text("".join(line + "\n" for line in llm_records))
        llm = dataclasses.replace(settings.llm, cache=self._record, replay=llm_records is not None)
        self._options = PlannerOptions(advisor=settings.advisor, llm=llm, obstacle_style=settings.obstacle_style,
                                       max_stages=settings.max_stages, adaptive_value=settings.adaptive_value,
                                       seed=settings.seed)
        self._thread: threading.Thread | None = None
        self._started = time.time()

    # ----- the planner's side (its own thread) -----
    def _advisor_factory(self):
        make = advisor_factory(self._options)

        def build(problem: Problem) -> Advisor:
            advisor = make(problem)
            if hasattr(advisor, "guidance"):
                advisor.guidance = self._guidance  # type: ignore[attr-defined]
            self._advisor = advisor
            return advisor

        return build

    def guidance(self) -> list[str]:
        """The guidance for the proposal about to be made: what arrived since the last one is added now,
        so a replay can give the same guidance to the same proposal."""
        if self._scripted is not None:
            upcoming = next((d for d in self._scripted if d["proposal"] == self._proposals
                             and not d.get("at_stage")), None)
            if upcoming is not None:
                self._guidance[:] = upcoming.get("guidance", [])
            return self._guidance
        with self._lock:
            self._guidance.extend(self._pending_guidance)
            self._pending_guidance.clear()
        return self._guidance

    def review(self, proposal: Cell, context: StageContext) -> Verdict:
        """A proposed sub-goal (llm-astar)."""
        return self._ask({"type": "proposal", "kind": "subgoal", "cell": list(proposal),
                          "current": list(context.current), "declined_so_far": list(context.declined),
                          "cost_to_here": round(self.problem.motion.heuristic(context.current, proposal), 4)})

    def review_moves(self, cell: Cell, proposed: list[Cell], valid: list[Cell]) -> Verdict:
        """The moves proposed at an expansion (llm-astar-step), each with its step cost."""
        self._expanded.append(cell)
        with self._lock:
            self._snapshot = {**self._snapshot, "searched": [list(c) for c in self._expanded],
                              "stages": len(self._expanded)}
        costs = [round(self.problem.motion.step_cost((n[0] - cell[0], n[1] - cell[1])), 4) for n in proposed]
        return self._ask({"type": "proposal", "kind": "moves", "cell": list(cell), "current": list(cell),
                          "moves": [list(n) for n in proposed], "costs": costs, "valid": [list(n) for n in valid]})

    def _ask(self, event: dict[str, Any]) -> Verdict:
        index = self._proposals
        self._proposals += 1
        usage = self._advisor.usage() if self._advisor else None
        event.update(index=index, llm_calls=usage.calls if usage else 0,
                     prompt_tokens=usage.prompt_tokens if usage else 0,
                     completion_tokens=usage.completion_tokens if usage else 0)
        self._emit(event)
        if self._scripted is not None:
            return self._replay_verdict(index)
        while True:
            if self._stop:
                return self._log(index, Decision("stop"))
            must_wait = self.settings.mode == "approve-each" or (self.settings.mode == "on-request"
                                                                 and self._interrupted)
            if not must_wait:
                return self._log(index, Decision("accept"))
            with self._lock:
                self._pending = event
                self._changed.notify_all()
            decision = self._inbox.get()
            if decision.action == "stop":
                return self._log(index, decision)
            if decision.action in ("accept", "decline", "edit"):
                self._interrupted = False
                return self._log(index, decision)

    def _log(self, index: int, decision: Decision) -> Verdict:
        self.decisions.append({"proposal": index, **decision.to_json(), "guidance": list(self._guidance)})
        self._emit({"type": "decision", "proposal": index, **decision.to_json()})
        return Verdict(decision.action, decision.cell, decision.text, decision.cells)  # type: ignore[arg-type]

    def _replay_verdict(self, index: int) -> Verdict:
        assert self._scripted is not None
        recorded = next((d for d in self._scripted if d["proposal"] == index and not d.get("at_stage")), None)
        if recorded is None:
            return self._log(index, Decision("accept"))
        self._scripted.remove(recorded)
        return self._log(index, Decision.from_json(recorded))

    def stage_done(self, run: Exploration) -> None:
        searched = sorted(run.closed_cells | run.open_cells)
        usage = self._advisor.usage() if self._advisor else None
        snapshot = {"stage": len(run.stages), "path": [list(c) for c in run.path],
                    "searched": [list(c) for c in searched], "stages": len(run.stages),
                    "subgoals": [list(c) for c in run.subgoals],
                    "path_length": metrics.path_length(run.path), "search_complexity": len(searched),
                    "llm_calls": usage.calls if usage else 0,
                    "prompt_tokens": usage.prompt_tokens if usage else 0,
                    "completion_tokens": usage.completion_tokens if usage else 0}
        with self._lock:
            self._snapshot = snapshot
        self._emit({"type": "stage", **{k: v for k, v in snapshot.items() if k != "searched"}})
        if self._scripted is not None:
            stop = next((d for d in self._scripted if d.get("at_stage") and d["proposal"] == self._proposals), None)
            if stop is not None:
                raise StopPlanning()
        elif self._stop:
            self.decisions.append({"proposal": self._proposals, **Decision("stop").to_json(), "at_stage": True,
                                   "guidance": list(self._guidance)})
            raise StopPlanning()

    def _emit(self, event: dict[str, Any]) -> None:
        with self._lock:
            event["t"] = round(time.time() - self._started, 3)
            event["seq"] = len(self.events)
            self.events.append(event)
            self._changed.notify_all()

    def _run(self) -> None:
        try:
            planner: HierarchicalLlmAStar | LlmStepAStar
            if self.settings.planner == "llm-astar-step":
                planner = LlmStepAStar(self._advisor_factory(), reviewer=self)
            else:
                planner = HierarchicalLlmAStar(self._advisor_factory(), max_stages=self.settings.max_stages,
                                               adaptive_value=self.settings.adaptive_value, seed=self.settings.seed,
                                               reviewer=self)
            result = planner.plan(self.problem, trace=True)
            record = result_record(result, self.problem, self.map_name)
            searched = []
            if result.trace is not None:
                import numpy as np

                mask = result.trace.open_mask | result.trace.closed_mask
                searched = [[int(i), int(j)] for i, j in np.argwhere(mask)]
            with self._lock:
                self._snapshot = {**self._snapshot, "path": record["path"], "searched": searched,
                                  "stages": record.get("stages", 0), "path_length": record["path_length"],
                                  "search_complexity": record["search_complexity"]}
                self.result = result
            self._emit({"type": "finished", **{k: record[k] for k in (
                "status", "found", "path", "path_length", "mdt", "search_complexity", "cost", "llm_calls",
                "prompt_tokens", "completion_tokens", "fallbacks")}})
        except Exception as error:  # noqa: BLE001 - a session must end with a message, never a dead thread
            with self._lock:
                self.error = str(error) or type(error).__name__
            self._emit({"type": "error", "message": self.error})

    # ----- the person's side -----
    def start(self) -> Session:
        self._thread = threading.Thread(target=self._run, daemon=True, name="llmastar-session")
        self._thread.start()
        return self

    @property
    def done(self) -> bool:
        return self.result is not None or self.error is not None

    @property
    def pending(self) -> dict[str, Any] | None:
        with self._lock:
            return self._pending

    def decide(self, decision: Decision) -> tuple[bool, str]:
        """Apply a decision; returns (applied, a sentence for the person)."""
        if self.done:
            return False, "the run has finished."
        if decision.action == "show":
            return True, json.dumps(self.snapshot())
        if decision.action == "guide":
            with self._lock:
                self._pending_guidance.append(decision.text)
            self._emit({"type": "guidance", "text": decision.text})
            return True, "guidance noted; the next proposal will take it into account."
        if decision.action == "interrupt":
            self._interrupted = True
            return True, "the run will wait at the next proposal."
        if decision.action == "stop":
            self._stop = True
            with self._lock:
                waiting, self._pending = self._pending, None
            if waiting is not None:
                self._inbox.put(decision)
            return True, "stopping."
        with self._lock:
            pending = self._pending
        if decision.action == "edit" and pending is not None:
            problem = self._edit_problem(pending, decision)
            if problem is not None:
                return False, problem
        with self._lock:
            if self._pending is None:
                return False, f"there is no proposal waiting to {decision.action}."
            self._pending = None  # taken: a second decision must wait for the next proposal
        self._inbox.put(decision)
        return True, f"{decision.action} sent."

    def _edit_problem(self, pending: dict[str, Any], decision: Decision) -> str | None:
        """Why an edit cannot apply to the pending proposal, or None when it can."""
        if pending["kind"] == "moves":
            valid = {tuple(c) for c in pending["valid"]}
            here = tuple(pending["cell"])
            for cell in decision.cells:
                if cell not in valid:
                    return (f"({cell[0]}, {cell[1]}) is not a valid move from ({here[0]}, {here[1]}); "
                            "the proposal is unchanged.")
            return None
        assert decision.cell is not None
        return edit_problem(self.problem.grid, decision.cell)

    def wait(self, timeout: float, for_pending: bool = True) -> bool:
        """Wait until a proposal is pending (or the run ends); True if that happened in time."""
        deadline = time.monotonic() + timeout
        with self._changed:
            while not ((for_pending and self._pending is not None) or self.done):
                left = deadline - time.monotonic()
                if left <= 0:
                    return False
                self._changed.wait(left)
        return True

    def snapshot(self) -> dict[str, Any]:
        with self._lock:
            snapshot = dict(self._snapshot)
        usage = self._advisor.usage() if self._advisor else None
        if usage:
            snapshot.update(llm_calls=usage.calls, prompt_tokens=usage.prompt_tokens,
                            completion_tokens=usage.completion_tokens)
        return snapshot

    def transcript(self) -> dict[str, Any]:
        grid = self.problem.grid
        records = self._record.read_text().splitlines() if self._record.exists() else []
        settings = dataclasses.asdict(self.settings)
        settings["llm"] = {k: v for k, v in settings["llm"].items() if k in ("spec", "base_url", "temperature",
                                                                               "seed", "max_tokens")}
        return {
            "version": TRANSCRIPT_VERSION, "map": {"name": self.map_name, "rows": format_text(grid).splitlines()},
            "start": list(self.problem.start), "goal": list(self.problem.goal), "settings": settings,
            "events": list(self.events), "decisions": list(self.decisions),
            "result": result_record(self.result, self.problem, self.map_name) if self.result else None,
            "error": self.error, "llm_records": records,
        }
