"""The session engine: a planning run as a stream of events and a person's decisions.

Any steerable planner from the registry runs in its own thread with the session as the person in the
`Reviewed` advisor wrapper. Decisions reach the planner through one queue; a stop is always delivered
(it is queued when a proposal waits, and otherwise seen under the same lock that posts the next one);
when input ends nobody is left to answer, so a proposal that needs an answer stops the run. Everything
is recorded in a transcript that replays to the same result: a replay is a scripted person feeding the
same queue, with the LLM's replies answered from the record.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import queue
import tempfile
import threading
import time
from pathlib import Path
from typing import Any, Literal

from llmastar.advice.advisor import Expanded, Progress, StageDone
from llmastar.advice.steering import Decision, Proposal, StopPlanning
from llmastar.advisors import is_llm_advisor
from llmastar.errors import InputError, LlmastarError
from llmastar.grid.text import format_text
from llmastar.hitl.decisions import edit_problem
from llmastar.hitl.events import finished_event, proposal_event
from llmastar.hitl.script import Script
from llmastar.plan_spec import PlanSpec
from llmastar.registry import Attached, build_planner
from llmastar.report import result_record
from llmastar.search.problem import Problem
from llmastar.search.result import Result
from llmastar.usage import Usage

Mode = Literal["auto", "approve-each", "on-request"]
MODES: tuple[str, ...] = ("auto", "approve-each", "on-request")
#: 4: the plan spec, whole (motion model included), in place of version 3's hand-picked settings.
TRANSCRIPT_VERSION = 4
log = logging.getLogger("llmastar.session")


class Session:
    """Both sides of a run: the person's (decide, wait, snapshot) and, as a Person, the planner's. The plan
    is the spec's, on the problem's map; the problem's motion model must be the spec's."""

    def __init__(
        self,
        problem: Problem,
        map_name: str,
        spec: PlanSpec,
        mode: str = "approve-each",
        script: Script | None = None,
        llm_records: list[str] | None = None,
    ) -> None:
        if mode not in MODES:
            raise InputError(f"unknown mode '{mode}'; use one of {', '.join(MODES)}.")
        if problem.motion != spec.motion:
            raise InputError("the session's problem has another motion model than its plan spec.")
        self.problem, self.map_name, self.spec, self.mode = problem, map_name, spec, mode
        self.events: list[dict[str, Any]] = []
        self.decisions: list[dict[str, Any]] = []
        self.guidance_log: list[dict[str, Any]] = []
        self.result: Result | None = None
        #: What ended the run if not a result: a domain error (its type says which) or a bug.
        self.failure: BaseException | None = None
        self._lock = threading.Lock()
        self._changed = threading.Condition(self._lock)
        self._inbox: queue.Queue[Decision] = queue.Queue()
        self._new_guidance: list[str] = []
        self._pending: dict[str, Any] | None = None
        self._stop_requested = self._interrupted = self._input_closed = False
        self._proposals = self._asks = self._observed = 0
        self._script = script
        self._usage = Usage()
        self._expanded: list[list[int]] = []
        self._snapshot: dict[str, Any] = {"stages": 0, "path": [list(problem.start)], "searched": [], "expanded": 0}
        self._record_dir = tempfile.TemporaryDirectory(prefix="llmastar-session-")
        self._record = Path(self._record_dir.name) / "llm.jsonl"
        if llm_records is not None:
            self._record.write_text("".join(line + "\n" for line in llm_records))
        planned = spec
        if is_llm_advisor(spec.advisor):  # the session records every reply, so its transcript replays
            planned = spec.replace(
                llm=dataclasses.replace(spec.llm, cache=self._record, replay=llm_records is not None)
            )
        self._planner = build_planner(planned, Attached(person=self))
        self._thread: threading.Thread | None = None
        self._started = time.time()

    # ----- the planner's side (its own thread): the Person protocol -----
    def guidance(self) -> list[str]:
        with self._lock:
            index, self._asks = self._asks, self._asks + 1
            if self._script is not None:
                new = self._script.guidance_at(index)
            else:
                new, self._new_guidance = self._new_guidance, []
            if new:
                self.guidance_log.append({"ask": index, "text": list(new)})
        return new

    def review(self, proposal: Proposal) -> Decision:
        with self._lock:
            index, self._proposals = self._proposals, self._proposals + 1
            event = proposal_event(proposal, index, self.problem)
            self._usage = proposal.usage
            self._emit_locked(event)
            if self._stop_requested:
                return self._log_locked(index, Decision("stop"))
            if self._script is not None:
                self._inbox.put(self._script.decision_at(index))
            elif not (self.mode == "approve-each" or (self.mode == "on-request" and self._interrupted)):
                return self._log_locked(index, Decision("accept"))
            elif self._input_closed:
                return self._log_locked(index, Decision("stop", text="end of input"))
            self._pending = event
            self._changed.notify_all()
        decision = self._inbox.get()
        with self._lock:
            self._pending = None
            if decision.action != "stop":
                self._interrupted = False
            return self._log_locked(index, decision)

    def observe(self, progress: Progress) -> None:
        with self._lock:
            self._observed += 1
            if isinstance(progress, Expanded):
                self._expanded.append(list(progress.cell))
                self._snapshot = {**self._snapshot, "searched": list(self._expanded), "expanded": len(self._expanded)}
            elif isinstance(progress, StageDone):
                self._stage_done_locked(progress)
            if self._script is not None:
                stop = self._script.stops_at(self._observed)
            else:
                stop = self._stop_requested
                if stop:
                    self.decisions.append({"at_observe": self._observed, **Decision("stop").to_json()})
        if stop:
            raise StopPlanning()

    def _stage_done_locked(self, progress: StageDone) -> None:
        self._snapshot = {
            **self._snapshot,
            "stages": progress.stage,
            "path": [list(c) for c in progress.path],
            "searched": sorted(list(c) for c in progress.searched),
            "subgoals": [list(c) for c in progress.subgoals],
            "path_length": len(progress.path),
            "search_complexity": len(progress.searched),
        }
        self._emit_locked(
            {
                "type": "stage",
                "stage": progress.stage,
                "path": self._snapshot["path"],
                "subgoals": self._snapshot["subgoals"],
                "path_length": len(progress.path),
                "search_complexity": len(progress.searched),
                **_usage_counts(self._usage),
            }
        )

    def _log_locked(self, index: int, decision: Decision) -> Decision:
        self.decisions.append({"proposal": index, **decision.to_json()})
        self._emit_locked({"type": "decision", "proposal": index, **decision.to_json()})
        return decision

    def _emit_locked(self, event: dict[str, Any]) -> None:
        event["t"] = round(time.time() - self._started, 3)
        event["seq"] = len(self.events)
        self.events.append(event)
        self._changed.notify_all()

    def _emit(self, event: dict[str, Any]) -> None:
        with self._lock:
            self._emit_locked(event)

    def _run(self) -> None:
        try:
            result = self._planner.plan(self.problem, trace=True)
            if "llm_error" in result.extras:  # name the transcript, never the session's temporary file
                result.extras["llm_error"] = self._private(result.extras["llm_error"])
            record = result_record(result, self.problem, self.map_name)
            with self._lock:
                self._snapshot = {
                    **self._snapshot,
                    "path": record["path"],
                    "searched": _searched(result),
                    "stages": record.get("stages", self._snapshot["stages"]),
                    "path_length": record["path_length"],
                    "search_complexity": record["search_complexity"],
                    "llm_calls": record["llm_calls"],
                    "prompt_tokens": record["prompt_tokens"],
                    "completion_tokens": record["completion_tokens"],
                }
                self.result = result
                self._emit_locked(finished_event(record))
        except Exception as error:
            if not isinstance(error, LlmastarError):
                log.exception("the planner failed in a session")
            with self._lock:
                self.failure = error
                self._emit_locked({"type": "error", "message": self.error})

    # ----- the person's side -----
    def start(self) -> Session:
        self._thread = threading.Thread(target=self._run, daemon=True, name="llmastar-session")
        self._thread.start()
        return self

    @property
    def error(self) -> str | None:
        """The failure as one sentence for the person."""
        if self.failure is None:
            return None
        if isinstance(self.failure, LlmastarError):
            return self._private(str(self.failure))
        return "the planner failed unexpectedly; the details are in the log."

    def _private(self, message: str) -> str:
        return message.replace(str(self._record), "the session's record of LLM replies")

    @property
    def done(self) -> bool:
        return self.result is not None or self.failure is not None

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
        with self._lock:
            if decision.action == "guide":
                self._new_guidance.append(decision.text)
                self._emit_locked({"type": "guidance", "text": decision.text})
                return True, "guidance noted; the next proposal will take it into account."
            if decision.action == "interrupt":
                self._interrupted = True
                return True, "the run will wait at the next proposal."
            if decision.action == "stop":
                self._stop_requested = True
                if self._pending is not None:
                    self._pending = None
                    self._inbox.put(decision)
                return True, "stopping."
            if self._pending is None:
                return False, f"there is no proposal waiting to {decision.action}."
            if decision.action == "edit":
                problem = self._edit_problem(self._pending, decision)
                if problem is not None:
                    return False, problem
            self._pending = None  # taken: a second decision must wait for the next proposal
            self._inbox.put(decision)
        return True, f"{decision.action} sent."

    def close_input(self) -> None:
        """Nobody is left to answer: a proposal waiting now, or one that needs an answer later, stops."""
        with self._lock:
            self._input_closed = True
            if self._pending is not None:
                self._pending = None
                self._inbox.put(Decision("stop", text="end of input"))

    def llm_exchanges(self, last: int) -> list[dict[str, str]]:
        """The last questions the LLM was asked (the final message of each request) and its raw replies."""
        if not self._record.exists():
            return []
        exchanges = []
        for line in self._record.read_text().splitlines()[-last:]:
            entry = json.loads(line)
            messages = entry.get("request", {}).get("messages") or [{}]
            exchanges.append(
                {"question": str(messages[-1].get("content", "")), "reply": str(entry.get("reply", {}).get("text", ""))}
            )
        return exchanges

    def close(self) -> None:
        """Free what the session holds on disk (its record of LLM replies); a finished session's results stay."""
        self._record_dir.cleanup()

    def note(self, text: str) -> None:
        """A message for the person, placed in the event stream so it shows in order."""
        self._emit({"type": "note", "text": text})

    def _edit_problem(self, pending: dict[str, Any], decision: Decision) -> str | None:
        """Why an edit cannot apply to the pending proposal, or None when it can."""
        if pending["kind"] == "moves":
            valid = {tuple(c) for c in pending["valid"]}
            here = tuple(pending["cell"])
            for cell in decision.cells:
                if cell not in valid:
                    return (
                        f"({cell[0]}, {cell[1]}) is not a valid move from ({here[0]}, {here[1]}); "
                        "the proposal is unchanged."
                    )
            return None
        for cell in decision.cells or ((decision.cell,) if decision.cell else ()):
            problem = edit_problem(self.problem.grid, cell)
            if problem is not None:
                return problem
        return None

    def wait(self, timeout: float, for_pending: bool = True) -> bool:
        """Wait until a proposal is pending (or the run ends); True if that happened in time."""
        with self._changed:
            return self._changed.wait_for(lambda: (for_pending and self._pending is not None) or self.done, timeout)

    def wait_for_event(self, seen: int, timeout: float) -> bool:
        """Wait until there are more than `seen` events (or the run ends); True if so in time."""
        with self._changed:
            return self._changed.wait_for(lambda: len(self.events) > seen or self.done, timeout)

    def snapshot(self) -> dict[str, Any]:
        with self._lock:
            return {**self._snapshot, **({} if self.result is not None else _usage_counts(self._usage))}

    def transcript(self) -> dict[str, Any]:
        grid = self.problem.grid
        records = self._record.read_text().splitlines() if self._record.exists() else []
        with self._lock:
            return {
                "version": TRANSCRIPT_VERSION,
                "map": {"name": self.map_name, "rows": format_text(grid).splitlines()},
                "start": list(self.problem.start),
                "goal": list(self.problem.goal),
                "spec": self.spec.to_json(),
                "mode": self.mode,
                "events": list(self.events),
                "decisions": list(self.decisions),
                "guidance": list(self.guidance_log),
                "result": result_record(self.result, self.problem, self.map_name) if self.result else None,
                "error": self.error,
                "llm_records": records,
            }


def _searched(result: Result) -> list[list[int]]:
    if result.trace is None:
        return []
    import numpy as np

    mask = result.trace.open_mask | result.trace.closed_mask
    return [[int(i), int(j)] for i, j in np.argwhere(mask)]


def _usage_counts(usage: Usage) -> dict[str, int]:
    """The counts a snapshot and a stage event carry (calls and tokens; seconds are in the result)."""
    return {
        "llm_calls": usage.calls,
        "prompt_tokens": usage.prompt_tokens,
        "completion_tokens": usage.completion_tokens,
    }
