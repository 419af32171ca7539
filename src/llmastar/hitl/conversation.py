"""The conversation of a session, in order, as the paper's Fig. 1(c) shows one: the set-up the LLM was told,
each question with the LLM's parsed reply (the raw text kept beside it), and the person's side (proposals,
decisions with their reasons, rewards, guidance, undo) placed where they happened."""

from __future__ import annotations

import json
from typing import Any

#: Events that belong in the conversation (the rest, stage ends and notes, are progress).
SPOKEN = ("proposal", "decision", "guidance", "reward", "undo", "finished", "error")


def _exchange(line: str) -> dict[str, Any]:
    try:
        entry = json.loads(line)
        messages = entry.get("request", {}).get("messages") or [{}]
        raw = str(entry.get("reply", {}).get("text", ""))
        question = str(messages[-1].get("content", ""))
    except (ValueError, AttributeError, TypeError):
        return {"entry": "question", "text": "(an unreadable record)", "reply": None, "raw": line[:200]}
    try:
        parsed: Any = json.loads(raw)
    except ValueError:
        parsed = None  # a scores-mode reply is a letter, not JSON
    return {"entry": "question", "text": question, "reply": parsed, "raw": raw}


def conversation(setup: str, events: list[dict[str, Any]], records: list[str]) -> list[dict[str, Any]]:
    """Every entry in order: an event's `llm_records` says how many LLM exchanges had happened when it was
    emitted, so each exchange goes before the first event that counted it. `entry` names what each one is
    (setup, question, or the event's type)."""
    entries: list[dict[str, Any]] = [{"entry": "setup", "text": setup}]
    told = 0
    for event in events:
        if event.get("type") not in SPOKEN:
            continue
        counted = event.get("llm_records", told)
        upto = min(counted if isinstance(counted, int) else told, len(records))
        entries.extend(_exchange(line) for line in records[told:upto])
        told = max(told, upto)
        entries.append({"entry": event["type"], **{k: v for k, v in event.items() if k not in ("type", "seq")}})
    entries.extend(_exchange(line) for line in records[told:])
    return entries
