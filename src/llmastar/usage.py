"""What LLM advice costs (`Usage`) and may cost (`LlmBudget`): one pair of types shared by the LLM client,
every advisor, a Result's statistics, a walk's effort and a session's snapshot, so a count is never
copied field by field from one shape into another."""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any


@dataclass(frozen=True)
class Usage:
    calls: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    seconds: float = 0.0
    #: Prompt tokens the model evaluated, the rest being reused from its prefix cache.
    evaluated_tokens: int = 0

    def __add__(self, other: Usage) -> Usage:
        return Usage(*(getattr(self, f.name) + getattr(other, f.name) for f in fields(Usage)))

    def __sub__(self, other: Usage) -> Usage:
        return Usage(*(getattr(self, f.name) - getattr(other, f.name) for f in fields(Usage)))

    @property
    def tokens(self) -> int:
        return self.prompt_tokens + self.completion_tokens

    def to_json(self) -> dict[str, Any]:
        """The counts as results and events name them (`llm_calls`, `llm_seconds`, ...)."""
        return {
            "llm_calls": self.calls,
            "prompt_tokens": self.prompt_tokens,
            "completion_tokens": self.completion_tokens,
            "llm_seconds": self.seconds,
            "evaluated_tokens": self.evaluated_tokens,
        }


@dataclass(frozen=True)
class LlmBudget:
    """Per-plan limits; None is unlimited."""

    max_calls: int | None = None
    max_tokens: int | None = None
    max_seconds: float | None = None

    def spent_by(self, usage: Usage, in_flight: int = 0) -> str | None:
        """Why `usage` leaves nothing of this budget, or None while some is left; `in_flight` calls already
        asked and not yet answered count against the call budget."""
        if self.max_calls is not None and usage.calls + in_flight >= self.max_calls:
            return f"the LLM call budget of {self.max_calls} calls is used up."
        if self.max_tokens is not None and usage.tokens >= self.max_tokens:
            return f"the LLM token budget of {self.max_tokens} tokens is used up."
        if self.max_seconds is not None and usage.seconds >= self.max_seconds:
            return f"the LLM time budget of {self.max_seconds:g} s is used up."
        return None

    def less(self, usage: Usage) -> LlmBudget:
        """What is left after `usage` (a walk's later replans get the rest of its budget)."""
        return LlmBudget(
            None if self.max_calls is None else max(self.max_calls - usage.calls, 0),
            None if self.max_tokens is None else max(self.max_tokens - usage.tokens, 0),
            None if self.max_seconds is None else max(self.max_seconds - usage.seconds, 0.0),
        )
