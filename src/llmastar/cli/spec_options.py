"""The plan spec's options as command-line flags, derived from its fields: `@spec_options()` adds a flag for
every leaf of `plan_spec.OPTIONS` outside the LLM's (those come from `llm_options`), with the spec's
default and help, and hands the command the leaves given as one dict. Adding an option to the spec adds
its flag here without another list."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Any, Optional

import typer

from llmastar.cli.grouped_options import grouped
from llmastar.plan_spec import OPTIONS, PlanSpec, leaf_type, leaves

#: Leaves that other options carry: the LLM's (llm_options) and the seed (with them, as --seed).
_ELSEWHERE = ("llm.", "seed")


def spec_leaves() -> list[str]:
    return [leaf for leaf in OPTIONS if leaf in _DEFAULTS and not leaf.startswith(_ELSEWHERE)]


def _cli_type(leaf: str) -> Any:
    """The flag's Python type: a Literal's values' type, None allowed where the leaf may be unset."""
    kind = leaf_type(leaf)
    base = str if kind.base is Path and leaf.startswith("sensing.") else kind.base
    return Optional[base] if kind.optional else base


def _help(leaf: str) -> str:
    choices = leaf_type(leaf).choices
    text = OPTIONS[leaf].help
    return text if all(str(c) in text for c in choices) else f"{text} One of {', '.join(map(str, choices))}."


def _declaration(leaf: str) -> str:
    """The flag as typer declares it: a switch pair for a yes/no leaf (`--corner-cutting/--no-corner-cutting`)."""
    name = OPTIONS[leaf].flag
    return f"{name}/--no-{name[2:]}" if leaf_type(leaf).base is bool else name


_DEFAULTS = leaves(PlanSpec())


def spec_options(prefixes: tuple[str, ...] = ("",)) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Add a flag per spec leaf (those starting with one of `prefixes`); the command receives
    `spec_values: dict[leaf, value]`."""
    names = {leaf: leaf.replace(".", "__") for leaf in spec_leaves() if leaf.startswith(prefixes)}

    flags = {
        name: (_DEFAULTS[leaf], Annotated[_cli_type(leaf), typer.Option(_declaration(leaf), help=_help(leaf))])
        for leaf, name in names.items()
    }

    def decorate(command: Callable[..., Any]) -> Callable[..., Any]:
        return grouped(command, "spec_values", flags, lambda values: {leaf: values[n] for leaf, n in names.items()})

    return decorate
