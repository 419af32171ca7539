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

from llmastar.advice.advisor import Expanded, Progress, Region, StageDone, SubgoalQuestion, Walked
from llmastar.advice.steering import Decision, Proposal, StopPlanning, Vetoes, edit_problem, subgoal_edit_problem
from llmastar.advisors import is_llm_advisor, setup_text
from llmastar.errors import InputError, LlmastarError
from llmastar.grid.core import Cell
from llmastar.grid.text import format_text
from llmastar.hitl.conversation import conversation
from llmastar.hitl.decisions import region_problem
from llmastar.hitl.events import finished_event, proposal_event
from llmastar.hitl.script import Script
from llmastar.plan_spec import PlanSpec
from llmastar.registry import Attached, build_planner, holders
from llmastar.report import result_record
from llmastar.search.problem import Problem
from llmastar.search.result import Result
from llmastar.usage import Usage

Mode = Literal["auto", "approve-each", "on-request"]
MODES: tuple[str, ...] = ("auto", "approve-each", "on-request")
#: 4: the plan spec, whole (motion model included), in place of version 3's hand-picked settings. 5: the
#: person's accepts are heard, a declined set of moves opens the others, reward layouts are proposals, the
#: guidance entries may carry rewards and auto mode's accepts are marked automatic. Older transcripts replay
#: with the steering they had (`Reviewed(legacy=True)`).
TRANSCRIPT_VERSION = 5
#: Seconds between copies of the search's open and closed sets into the snapshot while nobody is asked.
SNAPSHOT_EVERY_S = 0.2
#: Seconds an undo waits for a decision just sent to reach the planner.
UNDO_WAIT_S = 30.0
log = logging.getLogger("llmastar.session")


class Session:
    """Both sides of a run: the person's (decide, wait, snapshot, undo) and, as a Person, the planner's. The
    plan is the spec's, on the problem's map; the problem's motion model must be the spec's."""

    def __init__(
        self,
        problem: Problem,
        map_name: str,
        spec: PlanSpec,
        mode: str = "approve-each",
        script: Script | None = None,
        llm_records: list[str] | None = None,
        legacy_steering: bool = False,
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
        #: A replay's original events: they say where each recorded LLM exchange came (a replay asks none).
        self.recorded_events: list[dict[str, Any]] | None = None
        #: What ended the run if not a result: a domain error (its type says which) or a bug.
        self.failure: BaseException | None = None
        self._lock = threading.Lock()
        self._changed = threading.Condition(self._lock)
        self._script = script
        self._legacy = legacy_steering
        self._record_dir = tempfile.TemporaryDirectory(prefix="llmastar-session-")
        self._record = Path(self._record_dir.name) / "llm.jsonl"
        if llm_records is not None:
            self._record.write_text("".join(line + "\n" for line in llm_records))
        self._record_bytes = self._record_lines = 0
        self._planned = spec
        if is_llm_advisor(spec.advisor):  # the session records every reply, so its transcript replays
            self._planned = spec.replace(
                llm=dataclasses.replace(spec.llm, cache=self._record, replay=llm_records is not None)
            )
        self._new_guidance: list[str] = []
        self._new_rewards: list[Region] = []
        self._stop_requested = self._interrupted = self._input_closed = False
        #: Watching the search: paused (the planner waits at its next expansion) and seconds per expansion.
        self._paused = False
        self._pace_s = 0.0
        self._thread: threading.Thread | None = None
        #: Which run is current: each planner thread carries the number it was started with.
        self._generation = 0
        self._started = time.time()
        self._reset_run(prefix=None)

    def _reset_run(self, prefix: Script | None, prefix_proposals: int = 0, prefix_asks: int = 0) -> None:
        """A fresh planner and a fresh view of its run; with `prefix`, its first proposals and asks are
        answered from it without a word to the person (how undo returns to an earlier state)."""
        self._inbox: queue.Queue[Decision] = queue.Queue()
        #: Decisions sent that the planner has not taken yet (an undo waits for them to be logged).
        self._unheard = 0
        self._pending: dict[str, Any] | None = None
        self._pending_proposal: Proposal | None = None
        self._proposals = self._asks = self._observed = 0
        self._proposal_asks: dict[int, int] = {}
        self._delivered_rewards: list[Region] = []
        #: Sub-goals the person declined under binding vetoes, so an edit to one is refused.
        self._vetoed_subgoals: set[Cell] = set()
        self._prefix, self._prefix_proposals, self._prefix_asks = prefix, prefix_proposals, prefix_asks
        self._usage = Usage()
        self._progress: Progress | None = None
        self._copied_at = 0.0
        self._snapshot: dict[str, Any] = {
            "stages": 0,
            "path": [list(self.problem.start)],
            "open": [],
            "closed": [],
            "searched": [],
            "expanded": 0,
            "subgoals": [],
            "key_points": [],
            "regions": [],
        }
        self._planner = build_planner(self._planned, Attached(person=self, legacy_steering=self._legacy))

    # ----- the planner's side (its own thread): the Person protocol -----
    def _current_locked(self) -> bool:
        """Whether the calling planner thread is this session's run (an undo replaces the run)."""
        return getattr(threading.current_thread(), "generation", None) == self._generation

    def _check_current(self) -> None:
        """A planner thread an undo replaced stops at its next word with the person, saying nothing."""
        if not self._current_locked():
            raise StopPlanning()

    def _quiet_locked(self) -> bool:
        """Whether the run is replaying the decisions an undo kept (nothing is shown for those)."""
        return self._prefix is not None and self._proposals < self._prefix_proposals

    def guidance(self) -> list[str]:
        with self._lock:
            self._check_current()
            index, self._asks = self._asks, self._asks + 1
            source = self._script
            if source is None and self._prefix is not None and index < self._prefix_asks:
                source = self._prefix
            if source is not None:
                new, rewards = source.guidance_at(index), source.rewards_at(index)
            else:
                new, self._new_guidance = self._new_guidance, []
                rewards, self._new_rewards = self._new_rewards, []
            self._delivered_rewards = list(rewards)
            if (new or rewards) and (source is None or source is self._script):  # an undo's prefix is logged
                entry: dict[str, Any] = {"ask": index, "text": list(new)}
                if rewards:
                    entry["rewards"] = [r.to_json() for r in rewards]
                self.guidance_log.append(entry)
            if rewards:
                self._snapshot = {
                    **self._snapshot,
                    "regions": self._snapshot["regions"] + [r.to_json() for r in rewards],
                }
        return new

    def rewards(self) -> list[Region]:
        """The regions delivered with the last guidance (the wrapper asks for both together)."""
        with self._lock:
            delivered, self._delivered_rewards = self._delivered_rewards, []
        return delivered

    def review(self, proposal: Proposal) -> Decision:
        with self._lock:
            self._check_current()
            index, self._proposals = self._proposals, self._proposals + 1
            self._proposal_asks[index] = self._asks
            self._usage = proposal.usage
            self._copy_progress_locked()
            if self._prefix is not None and index < self._prefix_proposals:
                return self._heard_locked(proposal, self._prefix.decision_at(index))  # kept by an undo: logged
            event = proposal_event(proposal, index, self.problem)
            # The intermediate result the proposal is made from, so a front end can draw it with the proposal.
            event.update(
                path_so_far=self._snapshot["path"],
                open_count=len(self._snapshot["open"]),
                closed_count=len(self._snapshot["closed"]),
            )
            self._emit_locked(event)
            if self._stop_requested:
                return self._log_locked(index, Decision("stop"))
            if self._script is not None:
                self._inbox.put(self._script.decision_at(index))
            elif not (self.mode == "approve-each" or (self.mode == "on-request" and self._interrupted)):
                return self._log_locked(index, Decision("accept", automatic=True))
            elif self._input_closed:
                return self._log_locked(index, Decision("stop", text="end of input"))
            self._pending, self._pending_proposal = event, proposal
            self._snapshot = {**self._snapshot, "proposal": event}
            self._changed.notify_all()
        decision = self._inbox.get()
        with self._lock:
            self._check_current()
            self._unheard = max(self._unheard - 1, 0)
            self._pending = self._pending_proposal = None
            self._snapshot = {**self._snapshot, "proposal": None}
            if decision.action != "stop":
                self._interrupted = False
            return self._log_locked(index, self._heard_locked(proposal, decision))

    def _heard_locked(self, proposal: Proposal, decision: Decision) -> Decision:
        """Keep what the session must know of a decision: the sub-goals vetoed for good."""
        if (
            self.spec.veto == "binding"
            and proposal.kind == "subgoal"
            and decision.action == "decline"
            and proposal.cells[0] != self.problem.goal
        ):
            self._vetoed_subgoals.add(proposal.cells[0])
        return decision

    def observe(self, progress: Progress) -> None:
        with self._lock:
            self._check_current()
            if isinstance(progress, Walked):  # the robot's step: drawn, not counted (stops replay by count)
                walk = [list(c) for c in progress.walk]
                self._snapshot = {**self._snapshot, "walk": walk, "replans": progress.replans}
                return
            self._observed += 1
            if isinstance(progress, Expanded):
                self._progress = progress
                if time.monotonic() - self._copied_at >= SNAPSHOT_EVERY_S:
                    self._copy_progress_locked()
            elif isinstance(progress, StageDone):
                self._stage_done_locked(progress)
            while self._paused and not self._stop_requested and self._script is None:
                self._changed.wait(timeout=0.5)
                self._check_current()
            if self._script is not None:
                stop = self._script.stops_at(self._observed)
            else:
                stop = self._stop_requested
                if stop:
                    self.decisions.append({"at_observe": self._observed, **Decision("stop").to_json()})
            pace = self._pace_s if self._script is None and not self._quiet_locked() else 0.0
        if stop:
            raise StopPlanning()
        if pace and isinstance(progress, Expanded):
            time.sleep(pace)

    def _copy_progress_locked(self) -> None:
        """The last expansion's path and open and closed sets, copied while the planner waits on us."""
        progress, self._copied_at = self._progress, time.monotonic()
        if not isinstance(progress, Expanded):
            return
        closed = sorted(progress.closed_cells)
        opened = sorted(set(progress.open_cells) - set(progress.closed_cells))
        self._snapshot = {
            **self._snapshot,
            "path": [list(c) for c in progress.path] or [list(progress.cell)],
            "current": list(progress.cell),
            "open": [list(c) for c in opened],
            "closed": [list(c) for c in closed],
            "searched": [list(c) for c in sorted({*closed, *opened})],
            "expanded": len(closed),
        }

    def _stage_done_locked(self, progress: StageDone) -> None:
        self._snapshot = {
            **self._snapshot,
            "stages": progress.stage,
            "path": [list(c) for c in progress.path],
            "open": sorted(list(c) for c in progress.open_cells),
            "closed": sorted(list(c) for c in progress.searched - progress.open_cells),
            "searched": sorted(list(c) for c in progress.searched),
            "subgoals": [list(c) for c in progress.subgoals],
            "key_points": [list(c) for c in progress.key_points],
            "stage_regions": [r.to_json() for r in progress.regions],
            "path_length": len(progress.path),
            "search_complexity": len(progress.searched),
        }
        if self._quiet_locked():
            return
        self._emit_locked(
            {
                "type": "stage",
                "stage": progress.stage,
                "path": self._snapshot["path"],
                "subgoals": self._snapshot["subgoals"],
                "key_points": self._snapshot["key_points"],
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
        # How many LLM exchanges had happened by now, so the conversation puts each one where it belongs.
        event["llm_records"] = self._records_so_far()
        self.events.append(event)
        self._changed.notify_all()

    def _records_so_far(self) -> int:
        """Lines in the record of LLM replies, read from where the last count stopped (it only grows)."""
        if not self._record.exists():
            return self._record_lines
        with self._record.open("rb") as record:
            record.seek(self._record_bytes)
            new = record.read()
        self._record_bytes += len(new)
        self._record_lines += new.count(b"\n")
        return self._record_lines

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
                if not self._current_locked():
                    return  # an undo replaced this run
                self._snapshot = {
                    **self._snapshot,
                    "path": record["path"],
                    "searched": _cells(result, "searched"),
                    "open": _cells(result, "open"),
                    "closed": _cells(result, "closed"),
                    "stages": record.get("stages", self._snapshot["stages"]),
                    "subgoals": record.get("subgoals", self._snapshot["subgoals"]),
                    "key_points": record.get("key_points", self._snapshot["key_points"]),
                    "path_length": record["path_length"],
                    "search_complexity": record["search_complexity"],
                    "llm_calls": record["llm_calls"],
                    "prompt_tokens": record["prompt_tokens"],
                    "completion_tokens": record["completion_tokens"],
                    "proposal": None,
                }
                # The event first: whoever sees the session done must find its last event in the stream.
                self._emit_locked(finished_event(record))
                self.result = result
        except Exception as error:
            if not isinstance(error, LlmastarError):
                log.exception("the planner failed in a session")
            with self._lock:
                if not self._current_locked():
                    return
                self._emit_locked({"type": "error", "message": self._sentence(error)})
                self.failure = error

    # ----- the person's side -----
    def start(self) -> Session:
        with self._lock:
            self._generation += 1
            thread = threading.Thread(target=self._run, daemon=True, name=f"llmastar-session-{self._generation}")
            thread.generation = self._generation  # type: ignore[attr-defined]
            self._thread = thread
            thread.start()
        return self

    @property
    def error(self) -> str | None:
        """The failure as one sentence for the person."""
        return None if self.failure is None else self._sentence(self.failure)

    def _sentence(self, error: BaseException) -> str:
        if isinstance(error, LlmastarError):
            return self._private(str(error))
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
        if decision.action == "setup":
            return True, self.setup()
        if decision.action == "undo":
            return self.undo()
        with self._lock:
            if decision.action == "guide":
                self._new_guidance.append(decision.text)
                self._emit_locked({"type": "guidance", "text": decision.text})
                return True, "guidance noted; the next proposal will take it into account."
            if decision.action == "reward":
                return self._reward_locked(decision)
            if decision.action == "interrupt":
                self._interrupted = True
                return True, "the run will wait at the next proposal."
            if decision.action in ("pause", "resume"):
                self._paused = decision.action == "pause"
                self._changed.notify_all()
                return True, "paused: the search waits at its next step." if self._paused else "resumed."
            if decision.action == "pace":
                self._pace_s = float(decision.text)
                return True, f"the search now takes {decision.text} s a step while you watch."
            if decision.action == "stop":
                self._stop_requested = True
                self._changed.notify_all()
                if self._pending is not None:
                    self._pending = self._pending_proposal = None
                    self._inbox.put(decision)
                return True, "stopping."
            if self._pending is None:
                return False, f"there is no proposal waiting to {decision.action}."
            if decision.action == "edit":
                problem = self._edit_problem(self._pending, decision)
                if problem is not None:
                    return False, problem
            self._pending = self._pending_proposal = None  # taken: a second decision waits for the next one
            self._unheard += 1
            self._inbox.put(decision)
        return True, f"{decision.action} sent."

    def _reward_locked(self, decision: Decision) -> tuple[bool, str]:
        """Regions to prefer or avoid: the ones given, or (given none) the waiting proposal's cells."""
        regions = list(decision.regions)
        if not regions:
            if self._pending is None or not self._pending["cells"]:
                return False, "there is no proposal waiting to reward; give a region: 'reward avoid 3,4-6,9'."
            value = 1.0 if decision.text.lower() == "prefer" else -1.0
            regions = [Region(c[0], c[1], c[0], c[1], value) for c in self._pending["cells"]]
        for region in regions:
            problem = region_problem(self.problem.grid, region)
            if problem is not None:
                return False, problem
        self._new_rewards.extend(regions)
        text = "; ".join(r.text() for r in regions)
        self._emit_locked({"type": "reward", "regions": [r.to_json() for r in regions], "text": text})
        shaped = self.spec.options.get("env_value", "off") != "off"  # only a planner that learns one has it
        effect = (
            "it enters the environment value's reward layout from the next stage on"
            if shaped
            else "the advisor hears it with every later question (it shapes the cost in "
            f"{holders('env_value')} with --env-value)"
        )
        return True, f"reward noted: {text}; {effect}."

    def setup(self) -> str:
        """What the advisor was told at the start (the system prompt, the person's rules included)."""
        return setup_text(self.spec, self.problem)

    def undo(self) -> tuple[bool, str]:
        """Take back the person's last decision: the run restarts from the transcript's decisions before it
        (answered from the record, so no LLM call is repeated) and shows that proposal again. Guidance and
        rewards given since that proposal was shown are kept, and reach the next question as before."""
        with self._changed:
            self._changed.wait_for(lambda: self._unheard == 0 or self.done, timeout=UNDO_WAIT_S)
            answered = [e for e in self.decisions if "proposal" in e and not e.get("automatic")]
            if not answered:
                return False, "there is no decision of yours to undo."
            last = answered[-1]
            undone = int(last["proposal"])
            kept = [e for e in self.decisions if "proposal" in e and int(e["proposal"]) < undone]
            asks = self._proposal_asks.get(undone, 0)
            guidance = [e for e in self.guidance_log if int(e["ask"]) < asks]
            # What the person said after that proposal was shown is kept: it is said again, live.
            later = [e for e in self.guidance_log if int(e["ask"]) >= asks]
            self._new_guidance[:0] = [text for e in later for text in e["text"]]
            self._new_rewards[:0] = [Region.from_json(r) for e in later for r in e.get("rewards", [])]
            old = self._thread
            self._generation += 1  # the old planner thread stops at its next word with the person
            if self._pending is not None:
                self._inbox.put(Decision("stop", text="undo"))
        if old is not None:
            old.join(timeout=self.spec.llm.timeout_s + 5.0)
        with self._lock:
            self.decisions, self.guidance_log = kept, guidance
            self._stop_requested = False
            self._interrupted = True  # the undone proposal waits for the person, whatever the mode
            self._reset_run(Script.from_transcript({"decisions": kept, "guidance": guidance}), undone, asks)
            self._emit_locked(
                {
                    "type": "undo",
                    "proposal": undone,
                    "action": last["action"],
                    "text": f"undid your {last['action']} of proposal {undone}; it will be shown again.",
                }
            )
        self.start()
        return True, f"undid your {last['action']} of proposal {undone}; it will be shown again."

    def close_input(self) -> None:
        """Nobody is left to answer: a proposal waiting now, or one that needs an answer later, stops."""
        with self._lock:
            self._input_closed = True
            if self._pending is not None:
                self._pending = self._pending_proposal = None
                self._inbox.put(Decision("stop", text="end of input"))

    def conversation(self) -> list[dict[str, Any]]:
        """The whole exchange in order: the set-up, each question and reply, the person's side."""
        records = self._record.read_text().splitlines() if self._record.exists() else []
        with self._lock:
            events = list(self.recorded_events if self.recorded_events is not None else self.events)
        return conversation(self.setup(), events, records)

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
        kind = pending["kind"]
        if kind == "rewards":
            if not decision.regions:
                return "edit a reward layout with regions: 'edit avoid 3,4-6,9 prefer 1,1-2,2'."
            for region in decision.regions:
                problem = region_problem(self.problem.grid, region)
                if problem is not None:
                    return problem
            return None
        if decision.regions:
            return f"regions edit a reward layout, not a {kind} proposal; the proposal is unchanged."
        if kind == "moves":
            valid = {tuple(c) for c in pending["valid"]}
            here = tuple(pending["cell"])
            for cell in decision.cells:
                if cell not in valid:
                    return (
                        f"({cell[0]}, {cell[1]}) is not a valid move from ({here[0]}, {here[1]}); "
                        "the proposal is unchanged."
                    )
            return None
        proposal = self._pending_proposal
        if kind == "subgoal" and proposal is not None and isinstance(proposal.question, SubgoalQuestion):
            target = decision.cell or (decision.cells[0] if decision.cells else None)
            if target is None:
                return "edit needs a cell: row and column."
            return subgoal_edit_problem(self.problem, proposal.question, target, Vetoes(subgoals=self._vetoed_subgoals))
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
        """Intermediate results at any moment: the path to the most promising open cell (or the walk, or
        the stages' path), open and closed cells apart, sub-goals, key points, regions, the waiting
        proposal, and the LLM's calls and tokens so far."""
        with self._lock:
            waiting = [r.to_json() for r in self._new_rewards]  # marked, reaching the planner at its next question
            regions = self._snapshot["regions"] + waiting
            return {
                **self._snapshot,
                "regions": regions,
                **({} if self.result is not None else _usage_counts(self._usage)),
            }

    def transcript(self) -> dict[str, Any]:
        grid = self.problem.map_grid  # the spec's robot is applied to it again on replay
        records = self._record.read_text().splitlines() if self._record.exists() else []
        with self._lock:
            return {
                "version": TRANSCRIPT_VERSION,
                "map": {
                    "name": self.map_name,
                    "rows": format_text(grid).splitlines(),
                    **({"resolution": grid.resolution} if grid.resolution else {}),
                },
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


def _cells(result: Result, which: Literal["open", "closed", "searched"]) -> list[list[int]]:
    """The finished search's open cells, closed cells, or both (searched)."""
    if result.trace is None:
        return []
    import numpy as np

    trace = result.trace
    mask = {"open": trace.open_mask, "closed": trace.closed_mask}.get(which, trace.open_mask | trace.closed_mask)
    return [[int(i), int(j)] for i, j in np.argwhere(mask)]


def _usage_counts(usage: Usage) -> dict[str, int]:
    """The counts a snapshot and a stage event carry (calls and tokens; seconds are in the result)."""
    return {
        "llm_calls": usage.calls,
        "prompt_tokens": usage.prompt_tokens,
        "completion_tokens": usage.completion_tokens,
    }
