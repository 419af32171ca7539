"""Ask a typed question: schema-constrained where possible, validated always, re-asked on a bad reply,
and counted against a per-plan budget."""

from __future__ import annotations

import json
import re
import threading
import time
from dataclasses import dataclass, field
from typing import Any, Generic, TypeVar

from pydantic import BaseModel, ValidationError

from llmastar.errors import LlmBudgetSpent
from llmastar.llm.types import Backend, ChatReply, ChatRequest
from llmastar.usage import LlmBudget, Usage

R = TypeVar("R", bound=BaseModel)
#: Longest reply text that is parsed at all.
MAX_PARSE_CHARS = 20_000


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
class CallLedger:
    """Every call of a client, one record each, beside the totals (a `Usage`)."""

    total: Usage = Usage()
    invalid_replies: int = 0
    log: list[CallRecord] = field(default_factory=list)

    def add(self, reply: ChatReply, mode: str = "list") -> None:
        usage = reply_usage(reply)
        self.total += usage
        self.log.append(
            CallRecord(
                mode, reply.prompt_tokens, usage.evaluated_tokens, reply.completion_tokens, reply.seconds, reply.cached
            )
        )


@dataclass(frozen=True)
class Answer(Generic[R]):
    """A validated reply, or None with the last error when every attempt failed."""

    value: R | None
    error: str = ""
    attempts: int = 0
    #: What its calls cost, every attempt included.
    usage: Usage = Usage()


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
    """Safe to call from several threads at once (questions asked ahead): the budget is checked and the
    ledger written under one lock, and a call under way counts against the call budget."""

    def __init__(self, backend: Backend, options: LlmOptions = LlmOptions(), budget: LlmBudget = LlmBudget()) -> None:
        self.backend = backend
        self.options = options
        self.budget = budget
        self.ledger = CallLedger()
        self._lock = threading.Lock()
        self._in_flight = 0

    @property
    def usage(self) -> Usage:
        return self.ledger.total

    def _start_call(self) -> None:
        with self._lock:
            spent = self.budget.spent_by(self.usage, self._in_flight)
            if spent is not None:
                raise LlmBudgetSpent(spent)
            self._in_flight += 1

    def complete(
        self,
        messages: list[dict[str, str]],
        reply_type: type[BaseModel] | None,
        top_logprobs: int | None = None,
        redraw: int = 0,
    ) -> ChatReply:
        """One counted call; raises LlmBudgetSpent before a call the budget does not allow. With
        `top_logprobs`, one token is asked for and its alternatives come back in the reply. `redraw` asks the
        same question again with another sampling seed (the plan's seed + redraw), so a sampled reply may
        differ; at temperature 0 it cannot."""
        request = ChatRequest(
            messages=tuple(messages),
            schema=json_schema(reply_type) if reply_type else None,
            temperature=self.options.temperature,
            seed=self.options.seed + redraw,
            max_tokens=1 if top_logprobs else max(self.options.max_tokens, reply_tokens(reply_type)),
            top_logprobs=top_logprobs,
        )
        self._start_call()
        started = time.perf_counter()
        try:
            reply = self.backend.complete(request)
        except BaseException:
            with self._lock:
                self._in_flight -= 1
            raise
        if reply.seconds <= 0.0 and not reply.cached:
            reply = ChatReply(**{**reply.__dict__, "seconds": time.perf_counter() - started})
        with self._lock:
            self._in_flight -= 1
            self.ledger.add(reply, "scores" if top_logprobs else "list")
        return reply

    def ask(self, messages: list[dict[str, str]], reply_type: type[R], redraw: int = 0) -> Answer[R]:
        """Ask, validate, and re-ask with the error stated, up to `reasks` times (`redraw`: see `complete`)."""
        conversation = list(messages)
        error = ""
        attempts = 0
        spent = Usage()
        for attempts in range(1, self.options.reasks + 2):
            reply = self.complete(conversation, reply_type, redraw=redraw)
            spent += reply_usage(reply)
            try:
                return Answer(reply_type.model_validate(extract_json(reply.text)), attempts=attempts, usage=spent)
            except (ValueError, ValidationError, RecursionError) as problem:
                with self._lock:
                    self.ledger.invalid_replies += 1
                error = _short_error(problem)
            conversation = [
                *messages,
                {"role": "assistant", "content": reply.text[:500]},
                {
                    "role": "user",
                    "content": f"That reply was not valid: {error}. Answer again with only the JSON object.",
                },
            ]
        return Answer(None, error=error, attempts=attempts, usage=spent)


def reply_usage(reply: ChatReply) -> Usage:
    """One reply's cost, as the ledger counts it."""
    evaluated = reply.prompt_tokens if reply.evaluated_tokens is None else reply.evaluated_tokens
    return Usage(1, reply.prompt_tokens, reply.completion_tokens, reply.seconds, evaluated)


def json_schema(model: type[BaseModel]) -> dict[str, Any]:
    """The JSON schema sent to the backend, with references inlined (llama.cpp's grammar wants that)."""
    schema = model.model_json_schema()
    definitions = schema.pop("$defs", {})

    def inline(node: Any) -> Any:
        if isinstance(node, dict):
            if "$ref" in node:
                return inline(definitions[node["$ref"].rsplit("/", 1)[-1]])
            return {k: inline(v) for k, v in node.items() if k != "title"}
        if isinstance(node, list):
            return [inline(v) for v in node]
        return node

    return inline(schema)


def reply_tokens(reply_type: type[BaseModel] | None) -> int:
    """Completion tokens a reply of this type may need (its `reply_tokens`, when it declares one)."""
    return int(getattr(reply_type, "reply_tokens", 0)) if reply_type is not None else 0


def _short_error(problem: Exception) -> str:
    if isinstance(problem, ValidationError):
        first = problem.errors()[0]
        where = ".".join(str(p) for p in first["loc"]) or "reply"
        return f"{where}: {first['msg']}"
    return str(problem)[:200]
