"""What every suite command shares: where it writes and how its jobs run, declared once (`@suite_run`) and
handed to the command as one `SuiteRun`; and the list options, parsed by one typed converter."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Optional, TypeVar

import typer

from llmastar.bench.suite_folder import RunOptions
from llmastar.cli.errors import user_errors
from llmastar.cli.grouped_options import grouped
from llmastar.errors import InputError

if TYPE_CHECKING:
    from llmastar.bench.live import MapTable

T = TypeVar("T")


@dataclass(frozen=True)
class SuiteRun:
    """The output folder (None: results/SUITE) and how the jobs run."""

    out: Path | None
    options: RunOptions


_FLAGS: dict[str, tuple[Any, Any]] = {
    "out": (None, Annotated[Optional[Path], typer.Option(help="Output folder (default results/SUITE).")]),
    "executor": ("local", Annotated[str, typer.Option(help="'local' (processes on this machine) or 'ray'.")]),
    "address": (None, Annotated[Optional[str], typer.Option(help="Ray cluster address (default: start a local Ray).")]),
    "workers": (
        None,
        Annotated[
            Optional[int],
            typer.Option(min=1, help="Local processes (default: 1 with the embedded LLM, else one per core)."),
        ],
    ),
    "progress": (True, Annotated[bool, typer.Option(help="Show a progress bar.")]),
}


def suite_run(command: Callable[..., Any]) -> Callable[..., Any]:
    """Add the suite's --out, --executor, --address, --workers and --progress; the command gets `run`."""
    return grouped(
        command,
        "run",
        _FLAGS,
        lambda v: SuiteRun(v["out"], RunOptions(v["executor"], v["address"], v["workers"], progress=v["progress"])),
    )


def run_into_folder(
    name: str,
    jobs: list,
    table: Callable[[list[dict]], str],
    summary: dict,
    run: SuiteRun,
    figures: bool = False,
    map_table: MapTable | None = None,
    after: Callable[[list[dict], Path], list[Path]] | None = None,
) -> None:
    """Run the suite into its folder and print its table and what it wrote."""
    from llmastar.bench.suite_folder import run_suite

    options = RunOptions(run.options.executor, run.options.address, run.options.workers, figures, run.options.progress)
    with user_errors():
        text, written = run_suite(
            name, jobs, run.out or Path(f"results/{name}"), table, summary, options, map_table=map_table, after=after
        )
    typer.echo(text)
    typer.echo(f"\nwrote {', '.join(str(p) for p in written[:-1])} and {written[-1]}")


def comma_list(text: str, flag: str, choices: Sequence[str] | None = None) -> list[str]:
    """The comma-separated words of a list option (blanks dropped); with `choices`, each must be one of them,
    else one sentence naming the flag and the word."""
    words = [part.strip() for part in text.split(",") if part.strip()]
    wrong = next((w for w in words if choices is not None and w not in choices), None)
    if wrong is not None:
        quoted = [f"'{c}'" for c in choices or ()]
        named = ", ".join(quoted[:-1]) + f" or {quoted[-1]}" if len(quoted) > 1 else "".join(quoted)
        raise InputError(f"{flag} takes {named} (one or more, comma-separated), not '{wrong}'.")
    return words


def comma_values(text: str, flag: str, convert: Callable[[str], T], kind: str) -> list[T]:
    """The comma-separated values of a list option, converted (`kind` says what each must be, for the
    refusal)."""
    try:
        return [convert(word) for word in comma_list(text, flag)]
    except ValueError:
        raise InputError(f"{flag} must be {kind} separated by commas, not '{text}'.") from None
