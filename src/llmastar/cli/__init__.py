"""The `llmastar` command line: one Typer app. Only this package turns domain errors into messages and
exit codes (cli.errors holds both)."""

from __future__ import annotations

import typer

from llmastar.cli import commands
from llmastar.cli.bench import bench_app
from llmastar.cli.llm import llm_app
from llmastar.cli.plan import plan_command

app = typer.Typer(help="LLM-advised A* path planning on occupancy grids.", no_args_is_help=True,
                  add_completion=False, pretty_exceptions_enable=False)
app.command("maps")(commands.maps_command)
app.command("plan")(plan_command)
app.command("serve")(commands.serve_command)
app.command("replay")(commands.replay_command)
app.command("train-ppo")(commands.train_ppo_command)
app.add_typer(bench_app, name="bench")
app.add_typer(llm_app, name="llm")


def main() -> None:
    app()
