"""Ask a typed question: schema-constrained where possible, validated always, re-asked on a bad reply,
and counted against a per-plan budget."""

from __future__ import annotations

import json
import re
import time
from dataclasses import dataclass, field
from typing import Generic, TypeVar

from pydantic import ValidationError

from llmastar.errors import LlmBudgetSpent
from llmastar.llm.schemas import Reply, json_schema
from llmastar.llm.types import Backend, ChatReply, ChatRequest

R = TypeVar("R", bound=Reply)
#: Longest reply text that is parsed at all.
MAX_PARSE_CHARS = 20_000


@dataclass(frozen=True)
class LlmBudget:
    """Per-plan limits; None is unlimited."""

    max_calls: int | None = None
    max_tokens: int | None = None
    max_seconds: float | None = None


@dataclass(frozen=True)
class CallRecord:
    """One call, for per-call breakdowns: what was evaluated, generated, and how long it took."""

    mode: str
    prompt_tokens: int
    evaluated_tokens: int
    completion_tokens: int
    seconds: float
    cached: bool


@dataclass
class LlmUsage:
    calls: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    #: Prompt tokens the model evaluated (the prompt less its prefix cache; the whole prompt when unknown).
    evaluated_tokens: int = 0
    seconds: float = 0.0
    invalid_replies: int = 0
    call_seconds: list[float] = field(default_factory=list)
    log: list[CallRecord] = field(default_factory=list)

    def add(self, reply: ChatReply, mode: str = "list") -> None:
        self.calls += 1
        self.prompt_tokens += reply.prompt_tokens
        self.completion_tokens += reply.completion_tokens
        evaluated = reply.prompt_tokens if reply.evaluated_tokens is None else reply.evaluated_tokens
        self.evaluated_tokens += evaluated
        self.seconds += reply.seconds
        self.call_seconds.append(reply.seconds)
        self.log.append(CallRecord(mode, reply.prompt_tokens, evaluated, reply.completion_tokens, reply.seconds,
                                   reply.cached))


@dataclass(frozen=True)
class Answer(Generic[R]):
    """A validated reply, or None with the last error when every attempt failed."""

    value: R | None
    error: str = ""
    attempts: int = 0


@dataclass(frozen=True)
class LlmOptions:
    temperature: float = 0.0
    seed: int = 0
    max_tokens: int = 200
    #: Times a reply that fails validation is asked again, with the error stated.
    reasks: int = 2


def extract_json(text: str) -> object:
    """Lenient parsing for backends that cannot enforce a schema: the first JSON object in the text."""
    text = text[:MAX_PARSE_CHARS].strip()
    fenced = re.search(r"```(?:json)?\s*(.*?)```", text, re.DOTALL)
    if fenced:
        text = fenced.group(1).strip()
    try:
        return json.loads(text)
    except ValueError:
        pass
    start = text.find("{")
    if start < 0:
        raise ValueError("the reply contains no JSON object")
    decoder = json.JSONDecoder()
    value, _ = decoder.raw_decode(text[start:])
    return value


class LlmClient:
    def __init__(self, backend: Backend, options: LlmOptions = LlmOptions(), budget: LlmBudget = LlmBudget()) -> None:
        self.backend = backend
        self.options = options
        self.budget = budget
        self.usage = LlmUsage()

    def _check_budget(self) -> None:
        b, u = self.budget, self.usage
        if b.max_calls is not None and u.calls >= b.max_calls:
            raise LlmBudgetSpent(f"the LLM call budget of {b.max_calls} calls is used up.")
        if b.max_tokens is not None and u.prompt_tokens + u.completion_tokens >= b.max_tokens:
            raise LlmBudgetSpent(f"the LLM token budget of {b.max_tokens} tokens is used up.")
        if b.max_seconds is not None and u.seconds >= b.max_seconds:
            raise LlmBudgetSpent(f"the LLM time budget of {b.max_seconds:g} s is used up.")

    def complete(self, messages: list[dict[str, str]], reply_type: type[Reply] | None,
                 top_logprobs: int | None = None) -> ChatReply:
        """One counted call; raises LlmBudgetSpent before a call the budget does not allow. With
        `top_logprobs`, one token is asked for and its alternatives come back in the reply."""
        self._check_budget()
        request = ChatRequest(messages=tuple(messages), schema=json_schema(reply_type) if reply_type else None,
                              temperature=self.options.temperature, seed=self.options.seed,
                              max_tokens=1 if top_logprobs else max(self.options.max_tokens,
                                                                    reply_type.reply_tokens if reply_type else 0),
                              top_logprobs=top_logprobs)
        started = time.perf_counter()
        reply = self.backend.complete(request)
        if reply.seconds <= 0.0 and not reply.cached:
            reply = ChatReply(**{**reply.__dict__, "seconds": time.perf_counter() - started})
        self.usage.add(reply, "scores" if top_logprobs else "list")
        return reply

    def ask(self, messages: list[dict[str, str]], reply_type: type[R]) -> Answer[R]:
        """Ask, validate, and re-ask with the error stated, up to `reasks` times."""
        conversation = list(messages)
        error = ""
        attempts = 0
        for attempts in range(1, self.options.reasks + 2):
            reply = self.complete(conversation, reply_type)
            try:
                return Answer(reply_type.model_validate(extract_json(reply.text)), attempts=attempts)
            except (ValueError, ValidationError, RecursionError) as problem:
                self.usage.invalid_replies += 1
                error = _short_error(problem)
            conversation = [*messages, {"role": "assistant", "content": reply.text[:500]},
                            {"role": "user", "content": f"That reply was not valid: {error}. Answer again with "
                                                        "only the JSON object."}]
        return Answer(None, error=error, attempts=attempts)


def _short_error(problem: Exception) -> str:
    if isinstance(problem, ValidationError):
        first = problem.errors()[0]
        where = ".".join(str(p) for p in first["loc"]) or "reply"
        return f"{where}: {first['msg']}"
    return str(problem)[:200]
