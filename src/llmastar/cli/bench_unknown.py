"""`llmastar bench unknown`: walks in terrain the robot has not seen, as a suite."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Optional

import typer

from llmastar.cli.bench import (
    Address,
    Executor,
    Out,
    Progress,
    Workers,
    bench_app,
    bench_llm_options,
    chosen_planners,
    run_into_folder,
)
from llmastar.cli.errors import user_errors
from llmastar.errors import InputError
from llmastar.llm.spec import LlmSettings


@bench_app.command("unknown")
@bench_llm_options
def unknown_command(
    llm: LlmSettings,
    out: Out = None,
    planners: Annotated[
        str, typer.Option(help="Comma-separated planner names; 'astar-forward' is textbook A* repeated from the robot.")
    ] = "astar,astar-forward,dstar-lite,llm-astar,llm-astar-step,llm-greedy",
    radii: Annotated[str, typer.Option(help="Comma-separated sensing radii (cells).")] = "1,3,5",
    priors: Annotated[
        str,
        typer.Option(
            help="'none', 'stale' (the true map but for six square patches cleared or filled, seeded) or 'none,stale'."
        ),
    ] = "none,stale",
    sensing_model: Annotated[str, typer.Option(help="'square' or 'sight' (line of sight).")] = "square",
    maps: Annotated[str, typer.Option(help="Comma-separated paper map names (default: all nine).")] = "",
    movingai: Annotated[
        Optional[Path],
        typer.Option(
            help="A folder of MovingAI .map files with their .scen beside them: the first query of each of "
            "--buckets on each map."
        ),
    ] = None,
    buckets: Annotated[
        str,
        typer.Option(
            help="With --movingai: comma-separated scen buckets, or 'auto' (5 and 10, and on maps of 512x512 "
            "cells or more the longest bucket)."
        ),
    ] = "auto",
    advisor: Annotated[
        Optional[str],
        typer.Option(
            help="For llm-* planners: 'oracle' (default here: it knows the "
            "true map, an upper bound), 'llm' or 'noisy-oracle:P'."
        ),
    ] = None,
    values: Annotated[
        str,
        typer.Option(
            help="For llm-astar: comma-separated environment values to walk with, each 'off' or bonus|cost "
            "with '/belief' (the belief reward) and '/g+h' (h shaped too) added, e.g. off,bonus,cost/belief/g+h."
        ),
    ] = "off",
    memory: Annotated[
        str,
        typer.Option(
            help="'none' (every walk starts blind), 'earlier' (each walk starts from the memory of one earlier "
            "walk of another query on the same map: the reverse query on a paper map, the next query of the "
            "bucket on a MovingAI map) or 'none,earlier'."
        ),
    ] = "none",
    executor: Executor = "local",
    address: Address = None,
    workers: Workers = None,
    progress: Progress = True,
) -> None:
    """Terrain the robot has not seen: it senses within a radius, moves and replans. Travelled cost against
    the optimal cost with full knowledge, search effort summed over the plans, replans and LLM calls, for
    repeated A*, D* Lite and the advised planners (an oracle advisor knows the true map)."""
    from llmastar.bench.suites.unknown import unknown_jobs, unknown_table, value_options
    from llmastar.grid.builtin import PAPER_MAPS
    from llmastar.registry import holders, planner_entry
    from llmastar.registry import planners as registered
    from llmastar.unknown.sensing import SensingModel, sensing_kind

    with user_errors():
        settings = llm
        forward = "astar-forward" in [p.strip() for p in planners.split(",")]
        names = chosen_planners(
            ",".join(p for p in planners.split(",") if p.strip() != "astar-forward") or "astar", advisor or "llm", llm
        )  # the default is refused nowhere, a given one where unused
        names += ["astar-forward"] if forward else []
        advisor = advisor or "oracle"
        blind = [name for name in names if name != "astar-forward" and not planner_entry(name).reads("sensing.radius")]
        if blind:
            raise InputError(f"{blind[0]} cannot walk unseen terrain; it needs the whole map before it starts.")
        try:
            chosen = sorted({int(r) for r in radii.split(",") if r.strip()})
        except ValueError:
            raise InputError(f"--radii must be whole numbers separated by commas, not '{radii}'.") from None
        kind = sensing_kind(sensing_model)
        for radius in chosen:
            SensingModel(radius, kind)
        kinds = [p.strip() for p in priors.split(",") if p.strip()]
        if not kinds or set(kinds) - {"none", "stale"}:
            raise InputError(f"--priors takes 'none', 'stale' or both, not '{priors}'.")
        names_of_maps = [m.strip() for m in maps.split(",") if m.strip()] or list(PAPER_MAPS)
        unknown = [m for m in names_of_maps if m not in PAPER_MAPS]
        if unknown:
            raise InputError(f"--maps takes paper map names ({', '.join(PAPER_MAPS)}), not '{unknown[0]}'.")
        if movingai is not None and not movingai.is_dir():
            raise InputError(f"--movingai must be a folder of .map files, not {movingai}.")
        if buckets != "auto" and movingai is None:
            raise InputError("--buckets chooses MovingAI queries: add --movingai FOLDER.")
        try:
            chosen_buckets = None if buckets == "auto" else sorted({int(b) for b in buckets.split(",") if b.strip()})
        except ValueError:
            raise InputError(
                f"--buckets must be 'auto' or whole numbers separated by commas, not '{buckets}'."
            ) from None
        value_list = [v.strip() for v in values.split(",") if v.strip()] or ["off"]
        for value in value_list:
            value_options(value)
        if value_list != ["off"] and not any(n in registered() and registered()[n].reads("env_value") for n in names):
            raise InputError(f"--values is for {holders('env_value')}: add it to --planners.")
        memories = [m.strip() for m in memory.split(",") if m.strip()]
        if not memories or set(memories) - {"none", "earlier"}:
            raise InputError(f"--memory takes 'none', 'earlier' or both, not '{memory}'.")
        jobs = unknown_jobs(
            names,
            chosen,
            [k == "stale" for k in kinds],
            settings,
            advisor,
            names_of_maps,
            movingai,
            kind,
            chosen_buckets,
            value_list,
            [m == "earlier" for m in memories],
        )
    run_into_folder(
        "unknown",
        jobs,
        out,
        unknown_table,
        {
            "planners": names,
            "radii": chosen,
            "priors": kinds,
            "sensing_model": sensing_model,
            "maps": names_of_maps,
            "movingai": str(movingai) if movingai else None,
            "buckets": buckets,
            "advisor": advisor,
            "values": value_list,
            "memory": memories,
            "llm": settings,
        },
        executor,
        address,
        workers,
        progress,
    )
