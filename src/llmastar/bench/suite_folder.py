"""Run a suite into an output folder: results.csv, table.md, figures/ and summary.json."""

from __future__ import annotations

import dataclasses
import importlib.metadata
import json
import os
import platform
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from llmastar.bench.executor import read_rows, run_jobs
from llmastar.bench.jobs import Job
from llmastar.bench.live import MapsAsTheyFinish, MapTable
from llmastar.errors import InputError


def versions() -> dict[str, str]:
    found = {}
    for package in ("llmastar", "numpy", "numba", "llama_cpp_python", "openai", "torch", "stable_baselines3", "ray"):
        try:
            found[package] = importlib.metadata.version(package)
        except importlib.metadata.PackageNotFoundError:
            continue
    return found


@dataclass(frozen=True)
class RunOptions:
    """How a suite's jobs run: 'local' processes (`workers`, default one per core or one with the embedded
    LLM) or 'ray' (at `address`, else a local Ray); a path figure per job; a progress bar."""

    executor: str = "local"
    address: str | None = None
    workers: int | None = None
    figures: bool = False
    progress: bool = True


def run_suite(
    name: str,
    jobs: list[Job],
    out: Path,
    table: Callable[[list[dict]], str],
    settings: dict[str, Any],
    run: RunOptions = RunOptions(),
    map_table: MapTable | None = None,
    after: Callable[[list[dict], Path], list[Path]] | None = None,
) -> tuple[str, list[Path]]:
    """Run (or resume) the suite; returns the Markdown table and the files written, the table first. With `map_table`,
    each map's rows are printed as soon as that map's last job finishes; `after` writes what a suite
    makes of its rows besides the table (plots, a curve file) into the folder."""
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise InputError(f"cannot create the output folder {out} ({error.strerror}).") from None
    started = time.perf_counter()
    results = out / "results.csv"
    on_row = None
    if map_table is not None:
        on_row = MapsAsTheyFinish(jobs, {row["key"] for row in read_rows(results)}, map_table)
    rows = run_jobs(
        jobs,
        results,
        executor=run.executor,
        address=run.address,
        workers=run.workers,
        figure_dir=out / "figures" if run.figures else None,
        progress=run.progress,
        on_row=on_row,
    )
    wanted = {job.key() for job in jobs}
    rows = [row for row in rows if row["key"] in wanted]
    text = table(rows)
    extra = after(rows, out) if after is not None else []
    (out / "table.md").write_text(f"# {name} suite\n\n{text}\n")
    summary = {
        "suite": name,
        "machine": platform.platform(),
        "processor": platform.processor(),
        "cpus": os.cpu_count(),
        "python": platform.python_version(),
        "versions": versions(),
        "jobs": len(jobs),
        "rows_in_file": len(rows),
        "seconds_this_run": round(time.perf_counter() - started, 1),
        "seeds": sorted({job.seed for job in jobs}),
        "executor": run.executor,
        **settings,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=1, default=_jsonable))
    return text, [out / "table.md", out / "results.csv", out / "summary.json", *extra]


def _jsonable(value: object) -> object:
    """Settings (dataclasses) as their fields; anything else (a Path) as text."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return dataclasses.asdict(value)
    return str(value)
