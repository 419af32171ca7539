"""What goes to a backend and what comes back: plain values, so they can be cached and compared."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol


@dataclass(frozen=True)
class ChatRequest:
    """One chat completion; `schema` asks for JSON that follows it where the backend can enforce that."""

    messages: tuple[dict[str, str], ...]
    schema: dict[str, Any] | None = None
    temperature: float = 0.0
    seed: int = 0
    max_tokens: int = 256
    #: Ask for this many alternatives of the first reply token with their log-probabilities (scores mode).
    top_logprobs: int | None = None

    def key_material(self, model: str) -> dict[str, Any]:
        """Everything that decides the reply: the cache key is made from this (top_logprobs only when
        asked, so the keys of records made before it existed still match)."""
        material = {
            "model": model,
            "messages": list(self.messages),
            "schema": self.schema,
            "temperature": self.temperature,
            "seed": self.seed,
            "max_tokens": self.max_tokens,
        }
        if self.top_logprobs is not None:
            material["top_logprobs"] = self.top_logprobs
        return material


@dataclass(frozen=True)
class ChatReply:
    text: str
    prompt_tokens: int = 0
    completion_tokens: int = 0
    seconds: float = 0.0
    model: str = ""
    #: True when the reply came from a record file rather than the model.
    cached: bool = False
    #: The first reply token's alternatives and their log-probabilities; None when none came back.
    top_logprobs: dict[str, float] | None = None
    #: Prompt tokens the model actually evaluated (the rest came from its prefix cache); None if unknown.
    evaluated_tokens: int | None = None
    extra: dict[str, Any] = field(default_factory=dict)


class Backend(Protocol):
    """A chat model. Raises LlmError when it cannot answer at all."""

    @property
    def model(self) -> str: ...

    def complete(self, request: ChatRequest) -> ChatReply: ...
