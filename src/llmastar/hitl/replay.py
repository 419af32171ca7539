"""Re-run a session from its transcript: same map, settings, LLM replies and decisions, same result."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from llmastar.errors import InputError, LlmastarError
from llmastar.grid.core import Grid
from llmastar.grid.text import parse_text
from llmastar.hitl.script import Script
from llmastar.hitl.session import TRANSCRIPT_VERSION, Session, SessionSettings
from llmastar.llm.spec import LlmSettings
from llmastar.search.problem import Problem

#: Keys of a result record that are clock readings, not outcomes.
TIMING_KEYS = ("search_s", "wall_s", "llm_seconds")
#: How long a replay may take; it answers from records, so this is only a guard against a hang.
REPLAY_TIMEOUT_S = 3600


def load_transcript(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"cannot read the transcript {path} ({error}).") from None
    except ValueError as error:
        raise InputError(f"{path} is not a JSON transcript ({error}).") from None
    if not isinstance(data, dict) or data.get("version") != TRANSCRIPT_VERSION or "map" not in data:
        raise InputError(f"{path} is not an llmastar session transcript (version {TRANSCRIPT_VERSION}).")
    return data


def replay(data: dict[str, Any]) -> Session:
    try:
        name = str(data["map"]["name"])
        grid = Grid(parse_text("\n".join(data["map"]["rows"]), name), name)
        problem = Problem(grid, tuple(data["start"]), tuple(data["goal"]))
        saved = data["settings"]
        llm = LlmSettings(**saved["llm"])
        settings = SessionSettings(**{**saved, "llm": llm, "mode": "approve-each"})
        script = Script.from_transcript(data)
    except (KeyError, TypeError, ValueError) as error:
        raise InputError(f"the transcript is incomplete ({error}).") from None
    session = Session(problem, grid.name, settings, script=script, llm_records=data.get("llm_records", []))
    session.start()
    if not session.wait(timeout=REPLAY_TIMEOUT_S, for_pending=False):
        raise LlmastarError("the replay did not finish within an hour.")
    return session


def outcome(record: dict[str, Any] | None) -> dict[str, Any] | None:
    return None if record is None else {k: v for k, v in record.items() if k not in TIMING_KEYS}
