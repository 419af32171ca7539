"""Print each map's rows the moment its last job finishes, so a long suite shows results from its
first minutes instead of only at the end. Lines go through tqdm so the progress bar stays below them."""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Sequence
from typing import Any

from tqdm import tqdm

from llmastar.bench.jobs import Job

Row = dict[str, Any]
#: The table of one map's rows.
MapTable = Callable[[Sequence[Row], str], str]


class MapsAsTheyFinish:
    """Counts the jobs left per map and prints that map's table when the count reaches zero."""

    def __init__(
        self, jobs: Sequence[Job], done_keys: set[str], table: MapTable, echo: Callable[[str], None] = tqdm.write
    ) -> None:
        self._table, self._echo = table, echo
        self._left = Counter(job.map for job in jobs if job.key() not in done_keys)
        self._rows: dict[str, list[Row]] = {}
        self._wanted = {job.key() for job in jobs}

    def __call__(self, row: Row) -> None:
        if row["key"] not in self._wanted:
            return
        name = row["map"]
        self._rows.setdefault(name, []).append(row)
        self._left[name] -= 1
        if self._left[name] == 0:
            self._echo(f"\n{name}:\n{self._table(self._rows[name], name)}")
