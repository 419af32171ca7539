"""The LLM options, defined once: `@llm_options()` adds every one of them to a command, which receives
them as one `LlmChoice`. `plan` and every `bench` command take the same set, with the same defaults."""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Annotated, Any, Optional

import typer

from llmastar.llm.client import LlmBudget
from llmastar.llm.history import parse_history
from llmastar.llm.spec import SPEC_HELP, LlmSettings, check_settings


@dataclass(frozen=True)
class LlmChoice:
    """What the person chose for the LLM on the command line (names as the options', without `--`)."""

    llm: str = "embedded"
    llm_base_url: str | None = None
    llm_temperature: float = 0.0
    seed: int = 0
    llm_timeout: float = 60.0
    llm_cache: Path | None = None
    llm_replay: bool = False
    max_llm_calls: int | None = None
    max_llm_tokens: int | None = None
    max_llm_seconds: float | None = None
    obstacles: str = "auto"
    llm_history: str = "reset"
    move_advice: str = "list"

    def settings(self) -> LlmSettings:
        settings = LlmSettings(spec=self.llm, base_url=self.llm_base_url, temperature=self.llm_temperature,
                               seed=self.seed, timeout_s=self.llm_timeout, cache=self.llm_cache,
                               replay=self.llm_replay,
                               budget=LlmBudget(max_calls=self.max_llm_calls, max_tokens=self.max_llm_tokens,
                                                max_seconds=self.max_llm_seconds), move_advice=self.move_advice)
        check_settings(settings)
        return settings

    @property
    def history(self) -> int:
        return parse_history(self.llm_history)

    def changed(self) -> list[str]:
        """The options given with a value other than their default, as flags (`--llm-cache`)."""
        default = LlmChoice()
        return [f"--{f.name.replace('_', '-')}" for f in fields(self)
                if getattr(self, f.name) != getattr(default, f.name) and f.name != "seed"]


_OPTIONS: dict[str, Any] = {
    "llm": Annotated[str, typer.Option("--llm", help=SPEC_HELP)],
    "llm_base_url": Annotated[Optional[str], typer.Option(
        "--llm-base-url", help="Server URL for openai:MODEL, e.g. http://127.0.0.1:11434/v1 (else OPENAI_BASE_URL).")],
    "llm_temperature": Annotated[float, typer.Option("--llm-temperature", help="Sampling temperature, 0 to 2.")],
    "seed": Annotated[int, typer.Option("--seed", help="Seed for the LLM's sampling and any other randomness.")],
    "llm_timeout": Annotated[float, typer.Option("--llm-timeout", help="Seconds to wait for one reply.")],
    "llm_cache": Annotated[Optional[Path], typer.Option(
        "--llm-cache", help="Record every request and reply in this JSON-lines file, and answer repeats from it.")],
    "llm_replay": Annotated[bool, typer.Option("--llm-replay", help="Answer only from --llm-cache; a miss is an "
                                                                    "error.")],
    "max_llm_calls": Annotated[Optional[int], typer.Option("--max-llm-calls", min=0,
                                                           help="LLM calls allowed per plan.")],
    "max_llm_tokens": Annotated[Optional[int], typer.Option("--max-llm-tokens", min=0,
                                                            help="LLM tokens allowed per plan.")],
    "max_llm_seconds": Annotated[Optional[float], typer.Option("--max-llm-seconds", min=0.0,
                                                               help="Seconds of LLM replies allowed per plan.")],
    "obstacles": Annotated[str, typer.Option("--obstacles", help="How the prompt describes obstacles: auto, "
                                                                 "rectangles, grid or coarse.")],
    "llm_history": Annotated[str, typer.Option("--llm-history", help="'reset' (initial messages only, each step: "
                                                                     "the paper's choice) or 'window:N' (also the "
                                                                     "last N exchanges).")],
    "move_advice": Annotated[str, typer.Option("--move-advice", help="How move questions are asked: 'list' (the "
                                                                     "model writes a JSON list of moves) or 'scores' "
                                                                     "(the moves as lettered options, their "
                                                                     "probabilities read in one forward pass; 'list' "
                                                                     "where the backend gives no log-probabilities).")],
}


#: Options that only mean something while planning (budgets per plan, how the prompts are written).
PLANNING_ONLY = ("max_llm_calls", "max_llm_tokens", "max_llm_seconds", "obstacles", "llm_history", "move_advice")


def llm_options(with_seed: bool = True, planning: bool = True,
                keep: tuple[str, ...] = ()) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Add the LLM options to a Typer command; it receives them as `llm: LlmChoice`. Without `with_seed`
    the command has its own notion of seeds (a benchmark's runs) and `--seed` is left out; without
    `planning` the per-plan budgets and prompt options are left out, except those named in `keep`."""
    names = [name for name in _OPTIONS if (with_seed or name != "seed")
             and (planning or name not in PLANNING_ONLY or name in keep)]
    defaults = LlmChoice()

    def decorate(command: Callable[..., Any]) -> Callable[..., Any]:
        own = [p for p in inspect.signature(command, eval_str=True).parameters.values() if p.name != "llm"]
        added = [inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, default=getattr(defaults, name),
                                   annotation=_OPTIONS[name]) for name in names]

        @functools.wraps(command)
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            chosen = LlmChoice(**{name: kwargs.pop(name) for name in names})
            return command(*args, llm=chosen, **kwargs)

        parameters = [p.replace(kind=inspect.Parameter.KEYWORD_ONLY) for p in own] + added
        wrapper.__signature__ = inspect.Signature(parameters)  # type: ignore[attr-defined]
        wrapper.__annotations__ = {p.name: p.annotation for p in parameters}
        return wrapper

    return decorate
