"""`llmastar planners`: every planner the registry has, built in or added by another package's plugin."""

from __future__ import annotations

import json
from typing import Annotated

import typer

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
