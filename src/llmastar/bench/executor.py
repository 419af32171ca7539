"""Run jobs, appending each finished row to a CSV at once: a rerun skips what is done, so a crash or
Ctrl-C loses at most the jobs in flight. Local processes by default; Ray when asked."""

from __future__ import annotations

import csv
import os
from collections.abc import Callable, Iterable
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from pathlib import Path
from typing import Any

from tqdm import tqdm

from llmastar.bench.job_row import COLUMNS, run_job
from llmastar.bench.jobs import Job
from llmastar.errors import InputError

Row = dict[str, Any]


def read_rows(path: Path) -> list[Row]:
    """Rows already in a results file; a torn last line (a killed run) is dropped."""
    if not path.exists():
        return []
    with path.open(newline="") as handle:
        reader = csv.DictReader(handle)
        if reader.fieldnames is not None and list(reader.fieldnames) != list(COLUMNS):
            raise InputError(
                f"{path} is not a results file of this version (other columns); choose another --out or delete it."
            )
        rows = list(reader)
    if rows and (rows[-1].get("extras") is None or None in rows[-1].values()):
        rows.pop()
    return rows


class ResultsFile:
    def __init__(self, path: Path) -> None:
        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)
        rows = read_rows(path)
        self.done = {row["key"] for row in rows}
        if path.exists():
            # Rewrite without a torn line before appending to it.
            self._write_all(rows)

    def _write_all(self, rows: list[Row]) -> None:
        temporary = self.path.with_suffix(".tmp")
        with temporary.open("w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=COLUMNS, extrasaction="ignore")
            writer.writeheader()
            writer.writerows(rows)
        temporary.replace(self.path)

    def append(self, row: Row) -> None:
        new = not self.path.exists()
        with self.path.open("a", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=COLUMNS, extrasaction="ignore")
            if new:
                writer.writeheader()
            writer.writerow(row)
            handle.flush()
            os.fsync(handle.fileno())
        self.done.add(row["key"])


def default_workers(jobs: list[Job]) -> int:
    """One process when the embedded model runs (it already uses every core), else one per core."""
    if any(job.uses_llm for job in jobs):
        return 1
    return max(1, min(os.cpu_count() or 1, 8))


def run_jobs(
    jobs: Iterable[Job],
    results: Path,
    executor: str = "local",
    workers: int | None = None,
    address: str | None = None,
    figure_dir: Path | None = None,
    progress: bool = True,
    on_row: Callable[[Row], None] | None = None,
) -> list[Row]:
    """Run every job not yet in `results`; returns all rows of the file afterwards."""
    file = ResultsFile(results)
    todo = list({job.key(): job for job in jobs if job.key() not in file.done}.values())
    figures = str(figure_dir) if figure_dir is not None else None
    if figure_dir is not None:
        figure_dir.mkdir(parents=True, exist_ok=True)
    bar = tqdm(total=len(todo), desc="bench", unit="job", disable=not progress)

    def finished(row: Row) -> None:
        file.append(row)
        bar.update(1)
        if on_row is not None:
            on_row(row)

    try:
        if executor == "ray":
            _run_ray(todo, figures, address, finished)
        elif executor == "local":
            _run_local(todo, figures, workers or default_workers(todo), finished)
        else:
            raise InputError(f"unknown executor '{executor}'; use 'local' or 'ray'.")
    finally:
        bar.close()
    return read_rows(results)


def _run_local(todo: list[Job], figures: str | None, workers: int, finished: Callable[[Row], None]) -> None:
    if workers == 1:
        for job in todo:
            finished(run_job(job, figures))
        return
    with ProcessPoolExecutor(max_workers=workers) as pool:
        pending = {pool.submit(run_job, job, figures) for job in todo}
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                finished(future.result())


def _run_ray(todo: list[Job], figures: str | None, address: str | None, finished: Callable[[Row], None]) -> None:
    try:
        import ray
    except ImportError as error:
        raise InputError("--executor ray needs Ray: pip install 'ray>=2.9'.") from error
    started_here = not ray.is_initialized()
    if started_here:
        ray.init(address=address, include_dashboard=False, log_to_driver=False, configure_logging=False)
    try:
        remote = ray.remote(num_cpus=1)(run_job)
        pending = [remote.remote(job, figures) for job in todo]
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            for ref in done:
                finished(ray.get(ref))
    finally:
        if started_here:
            ray.shutdown()
