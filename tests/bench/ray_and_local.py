"""Run a bench command locally and on Ray into two folders, for tests that the rows agree."""

from __future__ import annotations

from pathlib import Path

from typer.testing import CliRunner

from llmastar.bench.executor import read_rows
from llmastar.cli import app


def rows_both_ways(args: list[str], tmp_path: Path, columns: tuple[str, ...]) -> tuple[list, list]:
    """(local, ray) rows of `llmastar ARGS`, each reduced to `columns` and sorted."""
    runner = CliRunner()
    local = runner.invoke(app, [*args, "--out", str(tmp_path / "local")])
    on_ray = runner.invoke(app, [*args, "--out", str(tmp_path / "ray"), "--executor", "ray"])
    assert local.exit_code == 0 and on_ray.exit_code == 0, on_ray.output

    def comparable(folder: Path) -> list:
        return sorted(tuple(r[c] for c in columns) for r in read_rows(folder / "results.csv"))

    return comparable(tmp_path / "local"), comparable(tmp_path / "ray")
