"""The `llmastar` command line: one Typer app. Only this package turns domain errors into messages and
exit codes (cli.errors holds both)."""

from __future__ import annotations

import sys

import typer

try:  # Typer 0.20+ carries its own copy of click; older ones use the click package
    from typer._click import exceptions as click_errors
except ImportError:  # pragma: no cover
    from click import exceptions as click_errors  # type: ignore[no-redef]

from llmastar.cli import bench_advice, bench_unknown, commands  # noqa: F401 - their commands join bench_app
from llmastar.cli.bench import bench_app
from llmastar.cli.errors import EXIT_BAD_INPUT
from llmastar.cli.llm import llm_app
from llmastar.cli.plan import plan_command
from llmastar.cli.planners import advisors_command, planners_command, schema_command
from llmastar.cli.serve import serve_command

app = typer.Typer(
    help="LLM-advised A* path planning on occupancy grids.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
app.command("maps")(commands.maps_command)
app.command("plan")(plan_command)
app.command("planners")(planners_command)
app.command("advisors")(advisors_command)
app.command("schema")(schema_command)
app.command("serve")(serve_command)
app.command("replay")(commands.replay_command)
app.command("train-ppo")(commands.train_ppo_command)
app.add_typer(bench_app, name="bench")
app.add_typer(llm_app, name="llm")


def main() -> None:
    """Run the app; a usage error (unknown flag, missing value) is one sentence and exit 2, not a box."""
    try:
        code = app(prog_name="llmastar", standalone_mode=False)
    except click_errors.NoArgsIsHelpError as error:
        typer.echo(error.ctx.get_help() if error.ctx is not None else "llmastar --help lists the commands.")
        sys.exit(0)
    except click_errors.NoSuchOption as error:
        typer.echo(
            f"error: {_command(error)} has no option {error.option_name}; `{_command(error)} --help` lists them.",
            err=True,
        )
        sys.exit(EXIT_BAD_INPUT)
    except click_errors.UsageError as error:
        message = error.format_message().rstrip(".")
        typer.echo(f"error: {message[:1].lower()}{message[1:]}; `{_command(error)} --help` says more.", err=True)
        sys.exit(EXIT_BAD_INPUT)
    except typer.Abort:
        typer.echo("error: interrupted.", err=True)
        sys.exit(130)
    sys.exit(code if isinstance(code, int) else 0)


def _command(error: click_errors.UsageError) -> str:
    return error.ctx.command_path if error.ctx is not None else "llmastar"
