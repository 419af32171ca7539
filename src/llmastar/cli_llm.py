"""The LLM options shared by every command that uses an LLM, and `llmastar llm check`."""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Annotated, Optional

import typer

from llmastar.llm.client import LlmBudget
from llmastar.llm.spec import SPEC_HELP, LlmSettings

LlmSpec = Annotated[str, typer.Option("--llm", help=SPEC_HELP)]
BaseUrl = Annotated[Optional[str], typer.Option("--llm-base-url", help="Server URL for openai:MODEL, e.g. "
                                                 "http://127.0.0.1:11434/v1 (else OPENAI_BASE_URL).")]
Temperature = Annotated[float, typer.Option("--llm-temperature", help="Sampling temperature, 0 to 2.")]
Seed = Annotated[int, typer.Option("--seed", help="Seed for the LLM's sampling and any other randomness.")]
Timeout = Annotated[float, typer.Option("--llm-timeout", help="Seconds to wait for one reply.")]
Cache = Annotated[Optional[Path], typer.Option("--llm-cache", help="Record every request and reply in this "
                                               "JSON-lines file, and answer repeats from it.")]
Replay = Annotated[bool, typer.Option("--llm-replay", help="Answer only from --llm-cache; a miss is an error.")]
MaxCalls = Annotated[Optional[int], typer.Option("--max-llm-calls", min=0, help="LLM calls allowed per plan.")]
MaxTokens = Annotated[Optional[int], typer.Option("--max-llm-tokens", min=0, help="LLM tokens allowed per plan.")]
MaxLlmSeconds = Annotated[Optional[float], typer.Option("--max-llm-seconds", min=0.0,
                                                        help="Seconds of LLM replies allowed per plan.")]


def llm_settings(spec: str, base_url: str | None, temperature: float, seed: int, timeout_s: float,
                 cache: Path | None, replay: bool, max_calls: int | None = None, max_tokens: int | None = None,
                 max_seconds: float | None = None) -> LlmSettings:
    return LlmSettings(spec=spec, base_url=base_url, temperature=temperature, seed=seed, timeout_s=timeout_s,
                       cache=cache, replay=replay,
                       budget=LlmBudget(max_calls=max_calls, max_tokens=max_tokens, max_seconds=max_seconds))


llm_app = typer.Typer(help="The LLM backends.", no_args_is_help=True)


@llm_app.command("check")
def check_command(llm: LlmSpec = "embedded", base_url: BaseUrl = None, timeout: Timeout = 60.0,
                  as_json: Annotated[bool, typer.Option("--json", help="One JSON object on stdout.")] = False) -> None:
    """Say whether the LLM answers, which model it is, and how long one reply took."""
    from llmastar.cli import user_errors
    from llmastar.llm.schemas import MoveChoice
    from llmastar.llm.spec import build_client

    with user_errors():
        started = time.perf_counter()
        client = build_client(llm_settings(llm, base_url, 0.0, 0, timeout, None, False))
        load_s = time.perf_counter() - started
        question = [{"role": "system", "content": "You answer with JSON only."},
                    {"role": "user", "content": "A robot at (5, 5) must reach (0, 0) on an empty grid. Which "
                                                "moves are worth taking? Reply as {\"moves\": [...]} using N, S, "
                                                "W, E, NW, NE, SW, SE."}]
        answer = client.ask(question, MoveChoice)
    usage = client.usage
    record = {"llm": llm, "model": client.backend.model, "answers": True, "valid_reply": answer.value is not None,
              "reply": answer.value.model_dump() if answer.value else None, "load_s": round(load_s, 3),
              "reply_s": round(usage.call_seconds[0], 3), "calls": usage.calls,
              "prompt_tokens": usage.prompt_tokens, "completion_tokens": usage.completion_tokens}
    if as_json:
        typer.echo(json.dumps(record))
        return
    validity = "a schema-valid reply" if answer.value else f"no valid reply ({answer.error})"
    typer.echo(f"{record['model']} answers: {validity} in {record['reply_s']:.2f} s "
               f"({usage.prompt_tokens} prompt + {usage.completion_tokens} completion tokens; "
               f"loaded in {record['load_s']:.2f} s).")
