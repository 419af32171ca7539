"""Any OpenAI-compatible chat-completions server (OpenAI, Ollama, vLLM, llama.cpp, LM Studio)."""

from __future__ import annotations

import os
import re
import time
from typing import Any

import openai
from tenacity import Retrying, retry_if_exception, stop_after_attempt, stop_after_delay

from llmastar.errors import LlmError
from llmastar.llm.retry import RetryPolicy, is_transient, wait_seconds
from llmastar.llm.types import ChatReply, ChatRequest

#: A local server needs no key, but the SDK insists on one.
PLACEHOLDER_KEY = "no-key-needed"
#: Replies longer than this are cut before parsing: a hostile server must not exhaust memory.
MAX_REPLY_CHARS = 100_000
#: How to ask for JSON, best first; a server that refuses one format is asked with the next.
JSON_MODES = ("json_schema", "json_object", "none")
#: The most alternatives OpenAI's API allows per token.
MAX_TOP_LOGPROBS = 20


def _redact(text: str, key: str) -> str:
    """The key never appears in a message, nor anything that looks like one."""
    if key and key != PLACEHOLDER_KEY:
        text = text.replace(key, "[redacted]")
    return re.sub(r"sk-[A-Za-z0-9_\-*]{6,}", "sk-[redacted]", text)


def _refuses_format(error: openai.APIStatusError) -> bool:
    """400 and 422 refuse a request; llama-cpp-python's server answers a response_format it lacks with 500."""
    if isinstance(error, (openai.BadRequestError, openai.UnprocessableEntityError)):
        return True
    return error.status_code == 500 and "response_format" in str(error.message)


def _refuses_logprobs(error: openai.APIStatusError) -> bool:
    """A server that cannot give log-probabilities says so with a 400, 422 or (llama.cpp's) 500 naming them."""
    return error.status_code in (400, 422, 500) and "logprob" in str(error.message).lower()


class OpenAIBackend:
    def __init__(
        self, model: str, base_url: str | None = None, timeout_s: float = 60.0, policy: RetryPolicy = RetryPolicy()
    ) -> None:
        self._key = os.environ.get("OPENAI_API_KEY") or PLACEHOLDER_KEY
        self._base_url = base_url or os.environ.get("OPENAI_BASE_URL") or None
        self._client = openai.OpenAI(api_key=self._key, base_url=self._base_url, timeout=timeout_s, max_retries=0)
        self._model = model
        self._timeout_s = timeout_s
        self._policy = policy
        self._json_mode = 0
        #: Set when the server refused a request for log-probabilities; it is not asked again.
        self._no_logprobs = False

    @property
    def model(self) -> str:
        return f"openai:{self._model}"

    def _response_format(self, schema: dict[str, Any] | None, json_mode: int) -> dict[str, Any] | None:
        mode = JSON_MODES[json_mode]
        if schema is None or mode == "none":
            return None
        if mode == "json_schema":
            return {"type": "json_schema", "json_schema": {"name": "reply", "schema": schema}}
        return {"type": "json_object", "schema": schema}

    def _call(self, request: ChatRequest, json_mode: int) -> Any:
        options: dict[str, Any] = {
            "model": self._model,
            "messages": list(request.messages),
            "temperature": request.temperature,
            "seed": request.seed,
            "max_tokens": request.max_tokens,
        }
        if request.top_logprobs:
            options.update(logprobs=True, top_logprobs=min(int(request.top_logprobs), MAX_TOP_LOGPROBS))
        response_format = self._response_format(request.schema, json_mode)
        if response_format is not None:
            options["response_format"] = response_format
        return self._client.chat.completions.create(**options)

    def _call_with_format_fallback(self, request: ChatRequest) -> Any:
        while True:
            json_mode = self._json_mode
            try:
                return self._call(request, json_mode)
            except openai.APIStatusError as error:
                if request.top_logprobs and _refuses_logprobs(error):
                    self._no_logprobs = True
                    return None
                if not _refuses_format(error) or request.schema is None or json_mode == len(JSON_MODES) - 1:
                    raise
                # max: calls under way at once that are refused together step down one format, not several
                self._json_mode = max(self._json_mode, json_mode + 1)

    def complete(self, request: ChatRequest) -> ChatReply:
        if request.top_logprobs and self._no_logprobs:
            return ChatReply(text="", model=self.model)  # no scores: the caller asks in list mode
        started = time.perf_counter()
        retrying = Retrying(
            stop=stop_after_attempt(self._policy.attempts) | stop_after_delay(self._timeout_s * self._policy.attempts),
            wait=wait_seconds(self._policy),
            retry=retry_if_exception(is_transient),
            reraise=True,
        )
        try:
            response = retrying(self._call_with_format_fallback, request)
        except openai.APIError as error:
            raise LlmError(self._describe(error)) from error
        except ValueError as error:  # a body that is not JSON at all
            raise LlmError(
                _redact(
                    f"the LLM server at {self._base_url} sent a reply that is not a chat "
                    f"completion ({str(error)[:120]}).",
                    self._key,
                )
            ) from error
        seconds = time.perf_counter() - started
        if response is None:
            return ChatReply(text="", model=self.model, seconds=seconds)
        return self._reply(response, seconds)

    def _describe(self, error: openai.APIError) -> str:
        where = self._base_url or "the OpenAI API"
        if isinstance(error, openai.APITimeoutError):
            what = f"did not answer within {self._timeout_s:g} s"
        elif isinstance(error, openai.APIConnectionError):
            what = "could not be reached (is the server running?)"
        elif isinstance(error, openai.APIStatusError):
            what = f"answered HTTP {error.status_code}: {str(error.message)[:200]}"
        else:
            what = f"sent a reply that is not a chat completion ({str(error)[:200]})"
        return _redact(f"the LLM server at {where} {what}.", self._key)

    def _reply(self, response: Any, seconds: float) -> ChatReply:
        choices = getattr(response, "choices", None)
        if not choices:
            raise LlmError(_redact(f"the LLM server at {self._base_url} sent a reply with no choices.", self._key))
        message = getattr(choices[0], "message", None)
        text = getattr(message, "content", None) or ""
        if not isinstance(text, str):
            text = str(text)
        usage = getattr(response, "usage", None)
        prompt = _count(getattr(usage, "prompt_tokens", 0))
        cached = _count(getattr(getattr(usage, "prompt_tokens_details", None), "cached_tokens", None))
        return ChatReply(
            text=text[:MAX_REPLY_CHARS],
            prompt_tokens=prompt,
            completion_tokens=_count(getattr(usage, "completion_tokens", 0)),
            seconds=seconds,
            model=self.model,
            top_logprobs=_first_token_alternatives(choices[0]),
            evaluated_tokens=prompt - cached if cached else None,
        )


def _count(value: Any) -> int:
    """A token count from a reply; anything that is not a plain non-negative number counts 0."""
    return value if isinstance(value, int) and value >= 0 else 0


def _first_token_alternatives(choice: Any) -> dict[str, float] | None:
    """The first token's alternatives from a chat choice's `logprobs`; None when the server sent none.
    A hostile server can send anything here, so only well-formed entries are kept, and at most
    MAX_TOP_LOGPROBS of them."""
    content = getattr(getattr(choice, "logprobs", None), "content", None)
    if not isinstance(content, list) or not content:
        return None
    entries = getattr(content[0], "top_logprobs", None)
    if not isinstance(entries, list):
        return None
    found: dict[str, float] = {}
    for entry in entries[:MAX_TOP_LOGPROBS]:
        token, logprob = getattr(entry, "token", None), getattr(entry, "logprob", None)
        if isinstance(token, str) and isinstance(logprob, (int, float)) and logprob <= 0:
            found[token[:32]] = max(found.get(token[:32], float("-inf")), float(logprob))
    return found or None
