"""A group of options declared once and handed to a command as one value: the command's signature loses
its `target` parameter and gains the group's flags, which typer reads; each call collects the flags back
into the one value (the LLM settings, the plan spec's leaves)."""

from __future__ import annotations

import functools
import inspect
from collections.abc import Callable
from typing import Any


def grouped(
    command: Callable[..., Any],
    target: str,
    flags: dict[str, tuple[Any, Any]],
    collect: Callable[[dict[str, Any]], Any],
) -> Callable[..., Any]:
    """`flags` maps each parameter name to (default, annotation); `collect` turns their values into the
    argument `target` of `command`."""
    own = [p for p in inspect.signature(command, eval_str=True).parameters.values() if p.name != target]
    added = [
        inspect.Parameter(name, inspect.Parameter.KEYWORD_ONLY, default=default, annotation=annotation)
        for name, (default, annotation) in flags.items()
    ]

    @functools.wraps(command)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        values = {name: kwargs.pop(name) for name in flags}
        return command(*args, **{target: collect(values)}, **kwargs)

    parameters = [p.replace(kind=inspect.Parameter.KEYWORD_ONLY) for p in own] + added
    wrapper.__signature__ = inspect.Signature(parameters)  # type: ignore[attr-defined]
    wrapper.__annotations__ = {p.name: p.annotation for p in parameters}
    return wrapper
