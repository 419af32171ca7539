"""Record and replay: every request and reply in a JSON-lines file, keyed by what decides the reply.

A hit answers from the file even while recording, so a request asked twice gets one reply and a
replayed run repeats the recorded one bit for bit.
"""

from __future__ import annotations

import hashlib
import json
import threading
from dataclasses import asdict
from pathlib import Path

from llmastar.errors import LlmError
from llmastar.llm.types import Backend, ChatReply, ChatRequest


def request_key(request: ChatRequest, model: str) -> str:
    material = json.dumps(request.key_material(model), sort_keys=True, ensure_ascii=False)
    return hashlib.sha256(material.encode()).hexdigest()


def _load(path: Path) -> dict[str, ChatReply]:
    """Read a record file, skipping a torn last line (a run killed mid-write loses only that reply)."""
    replies: dict[str, ChatReply] = {}
    if not path.exists():
        return replies
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise LlmError(f"cannot read the LLM record file {path} ({error}).") from error
    for number, line in enumerate(lines, 1):
        try:
            entry = json.loads(line)
            reply = entry["reply"]
            alternatives = reply.get("top_logprobs")
            replies[entry["key"]] = ChatReply(
                text=str(reply["text"]),
                prompt_tokens=int(reply["prompt_tokens"]),
                completion_tokens=int(reply["completion_tokens"]),
                seconds=float(reply["seconds"]),
                model=str(reply["model"]),
                cached=True,
                evaluated_tokens=reply.get("evaluated_tokens"),
                top_logprobs=None if alternatives is None else {str(k): float(v) for k, v in alternatives.items()},
            )
        except (ValueError, KeyError, TypeError, AttributeError) as error:
            if number == len(lines):
                break
            raise LlmError(f"{path}, line {number}: not an LLM record ({error}).") from error
    return replies


class RecordingBackend:
    """Wraps a backend (or nothing, when replaying) with a record file."""

    def __init__(self, inner: Backend | None, path: Path, model: str, replay: bool) -> None:
        self._inner = inner
        self._path = path
        self._model = model
        self._replay = replay
        self._replies = _load(path)
        self._lock = threading.Lock()
        if replay and not path.exists():
            raise LlmError(f"--llm-replay needs a record file, and {path} does not exist.")

    @property
    def model(self) -> str:
        return self._model

    def complete(self, request: ChatRequest) -> ChatReply:
        key = request_key(request, self._model)
        with self._lock:
            hit = self._replies.get(key)
        if hit is not None:
            return hit
        if self._replay or self._inner is None:
            raise LlmError(
                f"{self._path} has no recorded reply for this request (model {self._model}); "
                "record it first with --llm-cache without --llm-replay."
            )
        reply = self._inner.complete(request)
        entry = {
            "key": key,
            "request": request.key_material(self._model),
            "reply": {
                k: v
                for k, v in asdict(reply).items()
                if k
                in (
                    "text",
                    "prompt_tokens",
                    "completion_tokens",
                    "seconds",
                    "model",
                    "top_logprobs",
                    "evaluated_tokens",
                )
            },
        }
        with self._lock:
            self._replies[key] = ChatReply(**{**asdict(reply), "cached": True})
            try:
                with self._path.open("a", encoding="utf-8") as out:
                    out.write(json.dumps(entry, ensure_ascii=False) + "\n")
            except OSError as error:
                raise LlmError(f"cannot write the LLM record file {self._path} ({error.strerror}).") from error
        return reply
