"""When to try a failed call again and how long to wait: transient faults only, within a deadline."""

from __future__ import annotations

import email.utils
import time
from collections.abc import Callable
from dataclasses import dataclass

import openai
from tenacity import RetryCallState

#: Longest wait honoured from a server's Retry-After, so a hostile value cannot stall a run.
MAX_RETRY_AFTER_S = 30.0


@dataclass(frozen=True)
class RetryPolicy:
    attempts: int = 4
    first_wait_s: float = 0.5
    max_wait_s: float = 8.0


def is_transient(error: BaseException) -> bool:
    """Connection refused, timeouts, 429 and 5xx may pass; anything else will fail the same way again."""
    if isinstance(error, (openai.APIConnectionError, openai.RateLimitError, openai.InternalServerError)):
        return True
    return isinstance(error, openai.APIStatusError) and error.status_code >= 500


def retry_after_seconds(error: BaseException | None) -> float | None:
    """The server's Retry-After (seconds or an HTTP date), capped; None when absent or unreadable."""
    response = getattr(error, "response", None)
    value = response.headers.get("retry-after") if response is not None else None
    if not value:
        return None
    try:
        seconds = float(value)
    except ValueError:
        parsed = email.utils.parsedate_to_datetime(value) if value else None
        if parsed is None:
            return None
        seconds = parsed.timestamp() - time.time()
    return min(max(seconds, 0.0), MAX_RETRY_AFTER_S)


def wait_seconds(policy: RetryPolicy) -> Callable[[RetryCallState], float]:
    """A tenacity wait: the server's Retry-After when given, else exponential backoff."""

    def wait(state: RetryCallState) -> float:
        error = state.outcome.exception() if state.outcome is not None else None
        told = retry_after_seconds(error)
        if told is not None:
            return told
        return min(policy.max_wait_s, policy.first_wait_s * 2 ** (state.attempt_number - 1))

    return wait
