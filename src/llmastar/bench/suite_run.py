"""Run a suite into an output folder: results.csv, table.md, figures/ and summary.json."""

from __future__ import annotations

import importlib.metadata
import json
import os
import platform
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from llmastar.bench.jobs import Job
from llmastar.bench.runner import run_jobs
from llmastar.errors import InputError


def versions() -> dict[str, str]:
    found = {}
    for package in ("llmastar", "numpy", "numba", "llama_cpp_python", "openai", "torch", "stable_baselines3", "ray"):
        try:
            found[package] = importlib.metadata.version(package)
        except importlib.metadata.PackageNotFoundError:
            continue
    return found


def run_suite(name: str, jobs: list[Job], out: Path, table: Callable[[list[dict]], str], settings: dict[str, Any],
              executor: str = "local", address: str | None = None, workers: int | None = None,
              figures: bool = False, progress: bool = True) -> tuple[str, Path]:
    """Run (or resume) the suite; returns the Markdown table and where it was written."""
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise InputError(f"cannot create the output folder {out} ({error.strerror}).") from None
    started = time.perf_counter()
    rows = run_jobs(jobs, out / "results.csv", executor=executor, address=address, workers=workers,
                    figure_dir=out / "figures" if figures else None, progress=progress)
    wanted = {job.key() for job in jobs}
    rows = [row for row in rows if row["key"] in wanted]
    text = table(rows)
    (out / "table.md").write_text(f"# {name} suite\n\n{text}\n")
    summary = {"suite": name, "machine": platform.platform(), "processor": platform.processor(),
               "cpus": os.cpu_count(), "python": platform.python_version(), "versions": versions(),
               "jobs": len(jobs), "rows_in_file": len(rows), "seconds_this_run": round(time.perf_counter() - started, 1),
               "seeds": sorted({job.seed for job in jobs}), "executor": executor, **settings}
    (out / "summary.json").write_text(json.dumps(summary, indent=1, default=str))
    return text, out / "table.md"
