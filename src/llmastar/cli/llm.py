"""`llmastar llm check`: does the LLM answer, which model is it, how fast."""

from __future__ import annotations

import json
import time
from typing import Annotated

import typer

from llmastar.cli.errors import error_exit_code, fail
from llmastar.cli.llm_options import LlmChoice, llm_options
from llmastar.errors import LlmastarError

llm_app = typer.Typer(help="The LLM backends.", no_args_is_help=True)


@llm_app.command("check")
@llm_options(planning=False)
def check_command(llm: LlmChoice,
                  as_json: Annotated[bool, typer.Option("--json", help="One JSON object on stdout.")] = False) -> None:
    """Say whether the LLM answers, which model it is, and how long one reply took."""
    from llmastar.llm.schemas import MoveChoice
    from llmastar.llm.spec import build_client

    question = [{"role": "system", "content": "You answer with JSON only."},
                {"role": "user", "content": "A robot at (5, 5) must reach (0, 0) on an empty grid. Which "
                                            "moves are worth taking? Reply as {\"moves\": [...]} using N, S, "
                                            "W, E, NW, NE, SW, SE."}]
    try:
        started = time.perf_counter()
        client = build_client(llm.settings())
        load_s = time.perf_counter() - started
        answer = client.ask(question, MoveChoice)
    except LlmastarError as error:
        if as_json:  # the promise of --json holds when the check fails too
            typer.echo(json.dumps({"llm": llm.llm, "answers": False, "error": str(error)}))
        fail(str(error), error_exit_code(error))
    usage = client.usage
    record = {"llm": llm.llm, "model": client.backend.model, "answers": True, "valid_reply": answer.value is not None,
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
