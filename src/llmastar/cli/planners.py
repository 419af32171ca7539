"""`llmastar planners` and `llmastar advisors`: what the registry has, built in or added by another package's
plugin, and where each came from."""

from __future__ import annotations

import json
from typing import Annotated

import typer

from llmastar.advisors import ADVISOR_NAMES, advisor_plugin_failures, advisor_plugins
from llmastar.registry import planners, plugin_failures


def planners_command(
    as_json: Annotated[bool, typer.Option("--json", help="One JSON object on stdout.")] = False,
) -> None:
    """List every planner with its summary and the package it came from; a plugin that failed to load is
    named in one sentence on stderr, and the others are listed all the same."""
    entries = list(planners().values())
    rows = [
        {"name": e.name, "summary": e.help, "origin": e.origin, "advised": e.needs_advisor, "steerable": e.steerable}
        for e in entries
    ]
    failures = plugin_failures()
    if as_json:
        typer.echo(json.dumps({"planners": rows, "failed_plugins": failures}))
    else:
        width = max(len(e.name) for e in entries)
        for e in entries:
            typer.echo(f"{e.name:<{width}}  [{e.origin}]  {e.help}")
    for failure in failures:
        typer.echo(f"warning: {failure}", err=True)


#: The built-in advisors, as `--advisor` takes them.
BUILT_IN_ADVISORS = {
    "llm": "the LLM the --llm options name (default: the embedded SmolLM2-135M)",
    "oracle": "the optimal answer from the true map: an upper bound, not an LLM",
    "person": "you, answering every question (with --interactive)",
    "noisy-oracle:P": "the oracle's answer with probability P, otherwise a random answer of the same kind (seeded)",
    "embedded, gguf:PATH, openai:MODEL": "an LLM named directly",
}


def advisors_command(
    as_json: Annotated[bool, typer.Option("--json", help="One JSON object on stdout.")] = False,
) -> None:
    """List the advisors `--advisor` takes, built in and from plugins, with where each came from; a plugin
    that failed to load is named in one sentence on stderr."""
    assert set(ADVISOR_NAMES) <= set(BUILT_IN_ADVISORS)
    rows = [{"name": name, "summary": summary, "origin": "llmastar"} for name, summary in BUILT_IN_ADVISORS.items()]
    rows += [{"name": n, "summary": p.summary, "origin": origin} for n, (p, origin) in advisor_plugins().items()]
    if as_json:
        typer.echo(json.dumps({"advisors": rows, "failed_plugins": advisor_plugin_failures()}))
    else:
        width = max(len(row["name"]) for row in rows)
        for row in rows:
            typer.echo(f"{row['name']:<{width}}  [{row['origin']}]  {row['summary']}")
    for failure in advisor_plugin_failures():
        typer.echo(f"warning: {failure}", err=True)
