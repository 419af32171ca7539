"""A session's record of its LLM exchanges: every request and reply as JSON lines in a private folder, so the
transcript replays without asking the LLM again, and the page can show the last questions and replies."""

from __future__ import annotations

import json
import tempfile
from pathlib import Path


class LlmRecord:
    """The record's file (the LLM client's cache, in replay mode when `lines` came from a transcript)."""

    def __init__(self, lines: list[str] | None = None) -> None:
        self._folder = tempfile.TemporaryDirectory(prefix="llmastar-session-")
        self.path = Path(self._folder.name) / "llm.jsonl"
        if lines is not None:
            self.path.write_text("".join(line + "\n" for line in lines))
        self._read_bytes = self._read_lines = 0

    def count(self) -> int:
        """Lines in the record so far, read from where the last count stopped (it only grows)."""
        if not self.path.exists():
            return self._read_lines
        with self.path.open("rb") as record:
            record.seek(self._read_bytes)
            new = record.read()
        self._read_bytes += len(new)
        self._read_lines += new.count(b"\n")
        return self._read_lines

    def lines(self) -> list[str]:
        return self.path.read_text().splitlines() if self.path.exists() else []

    def exchanges(self, last: int) -> list[dict[str, str]]:
        """The last questions the LLM was asked (the final message of each request) and its raw replies."""
        exchanges = []
        for line in self.lines()[-last:]:
            entry = json.loads(line)
            messages = entry.get("request", {}).get("messages") or [{}]
            exchanges.append(
                {"question": str(messages[-1].get("content", "")), "reply": str(entry.get("reply", {}).get("text", ""))}
            )
        return exchanges

    def private(self, message: str) -> str:
        """A message with the record's temporary path named for the person instead."""
        return message.replace(str(self.path), "the session's record of LLM replies")

    def close(self) -> None:
        self._folder.cleanup()
