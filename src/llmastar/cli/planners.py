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
    rows: list[dict[str, object]] = [
        {"name": e.name, "summary": e.summary, "origin": e.origin, "advised": e.needs_advisor, "steerable": e.steerable}
        for e in entries
    ]
    _listing("planners", rows, plugin_failures(), as_json)


def _listing(kind: str, rows: list[dict[str, object]], failures: list[str], as_json: bool) -> None:
    """One JSON object, or a line per row (name, [origin], summary); each failed plugin a warning on stderr."""
    if as_json:
        typer.echo(json.dumps({kind: rows, "failed_plugins": failures}))
    else:
        width = max(len(str(row["name"])) for row in rows)
        for row in rows:
            typer.echo(f"{row['name']!s:<{width}}  [{row['origin']}]  {row['summary']}")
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
    rows: list[dict[str, object]] = [
        {"name": name, "summary": summary, "origin": "llmastar"} for name, summary in BUILT_IN_ADVISORS.items()
    ]
    rows += [{"name": n, "summary": p.summary, "origin": origin} for n, (p, origin) in advisor_plugins().items()]
    _listing("advisors", rows, advisor_plugin_failures(), as_json)


def record_schema_command() -> None:
    """Print the JSON schema of the record `plan --json` prints (docs/schema/plan-record.schema.json)."""
    from llmastar.record_schema import schema_text

    typer.echo(schema_text(), nl=False)
