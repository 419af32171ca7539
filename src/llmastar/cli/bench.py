"""`llmastar bench SUITE`: the paper suite and the larger ones, resumable, local or on Ray."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Optional

import typer

from llmastar.cli.errors import user_errors
from llmastar.cli.llm_options import changed_flags, llm_options
from llmastar.errors import InputError
from llmastar.llm.spec import LlmSettings
from llmastar.rl.train import DEFAULT_EPISODES

if TYPE_CHECKING:
    from llmastar.bench.live import MapTable

bench_app = typer.Typer(help="Benchmark suites; a rerun with the same --out skips finished jobs.", no_args_is_help=True)

Out = Annotated[Optional[Path], typer.Option(help="Output folder (default results/SUITE).")]
Executor = Annotated[str, typer.Option(help="'local' (processes on this machine) or 'ray'.")]
Address = Annotated[Optional[str], typer.Option(help="Ray cluster address (default: start a local Ray).")]
Workers = Annotated[
    Optional[int], typer.Option(min=1, help="Local processes (default: 1 with the embedded LLM, else one per core).")
]
Planners = Annotated[str, typer.Option(help="Comma-separated planner names.")]
Advisor = Annotated[
    str,
    typer.Option(
        help="For llm-* planners: 'llm', 'oracle' (the upper bound) or "
        "'noisy-oracle:P' (the oracle's answer with probability P, else random; "
        "seeded by the run index)."
    ),
]
#: Benchmarks have no --seed: the seed of each job is its run's index (0, 1, ...), in results.csv.
bench_llm_options = llm_options(with_seed=False)
Progress = Annotated[bool, typer.Option(help="Show a progress bar.")]
QUICK_PPO_EPISODES = 300
QUICK_MAPS = ("aisle-24", "canyon-24", "double-door-24")


def _llm(llm: LlmSettings) -> LlmSettings:
    """The LLM settings every job that asks an LLM carries (summary.json records them as JSON)."""
    return llm


def _run(
    name: str,
    jobs: list,
    out: Path | None,
    table: Callable[[list[dict]], str],
    summary: dict,
    executor: str,
    address: str | None,
    workers: int | None,
    progress: bool,
    figures: bool = False,
    map_table: MapTable | None = None,
    after: Callable[[list[dict], Path], list[Path]] | None = None,
) -> None:
    """Run the suite into its folder (results/NAME by default) and print its table and what it wrote."""
    from llmastar.bench.suite_folder import run_suite

    with user_errors():
        text, written = run_suite(
            name,
            jobs,
            out or Path(f"results/{name}"),
            table,
            summary,
            executor,
            address,
            workers,
            figures,
            progress,
            map_table=map_table,
            after=after,
        )
    typer.echo(text)
    typer.echo(f"\nwrote {', '.join(str(p) for p in written[:-1])} and {written[-1]}")


@bench_app.command("paper")
@bench_llm_options
def paper_command(
    llm: LlmSettings,
    out: Out = None,
    runs: Annotated[int, typer.Option(min=1, help="Runs of each seeded row.")] = 3,
    quick: Annotated[
        bool, typer.Option(help=f"One run; LLM and PPO rows on the 24x24 maps only; PPO {QUICK_PPO_EPISODES} episodes.")
    ] = False,
    ppo_episodes: Annotated[int, typer.Option(min=1, help="PPO training episodes per map and run.")] = DEFAULT_EPISODES,
    figures: Annotated[bool, typer.Option(help="A path figure per map and row, like the paper's Fig. 2.")] = True,
    only: Annotated[
        str, typer.Option(help="Row groups to run, comma-separated: classical, llm, oracle, ppo.")
    ] = "classical,llm,oracle,ppo",
    executor: Executor = "local",
    address: Address = None,
    workers: Workers = None,
    progress: Progress = True,
) -> None:
    """The paper's Table I and its size ablation, every planner row, beside the paper's numbers."""
    from llmastar.bench.paper_figures import paper_figures
    from llmastar.bench.suites.paper import map_table, paper_jobs, paper_tables

    with user_errors():
        if "llm" not in _groups(only) and changed_flags(llm):
            raise InputError(f"{changed_flags(llm)[0]} has no effect: --only {only} runs no LLM row.")
        settings = _llm(llm)
        if quick:
            runs, ppo_episodes = 1, QUICK_PPO_EPISODES
        jobs = paper_jobs(
            runs,
            settings,
            ppo_episodes,
            llm_maps=QUICK_MAPS if quick else None,
            ppo_maps=QUICK_MAPS if quick else None,
            groups=_groups(only),
            skip_slow=quick,
        )
    _run(
        "paper",
        jobs,
        out,
        paper_tables,
        {"llm": settings, "runs": runs, "quick": quick, "ppo_episodes": ppo_episodes, "groups": _groups(only)},
        executor,
        address,
        workers,
        progress,
        figures=figures,
        map_table=map_table,
        after=paper_figures if figures else None,
    )


@bench_app.command("movingai")
@bench_llm_options
def movingai_command(
    llm: LlmSettings,
    folder: Annotated[Path, typer.Argument(help="A folder of MovingAI .map files and their .scen files.")],
    out: Out = None,
    planners: Planners = "astar,jps,wastar,gbfs",
    every: Annotated[int, typer.Option(min=1, help="Use every Nth scen line.")] = 10,
    advisor: Advisor = "llm",
    executor: Executor = "local",
    address: Address = None,
    workers: Workers = None,
    progress: Progress = True,
) -> None:
    """MovingAI scenarios: cost relative to optimal, search complexity relative to A*, time."""
    from llmastar.bench.suites.movingai import movingai_jobs, movingai_table

    with user_errors():
        settings = _llm(llm)
        names = _planners(planners, advisor, llm)
        jobs = movingai_jobs(folder, names, every, settings, advisor)
    _run(
        "movingai",
        jobs,
        out,
        movingai_table,
        {"folder": str(folder), "every": every, "planners": names, "llm": settings},
        executor,
        address,
        workers,
        progress,
    )


@bench_app.command("meng")
@bench_llm_options
def meng_command(
    llm: LlmSettings,
    out: Out = None,
    planners: Planners = "astar,wastar,gbfs,llm-waypoints",
    maps: Annotated[int, typer.Option(min=1, help="Maps to generate (ten queries each).")] = 10,
    seed: Annotated[int, typer.Option(help="Seed of the generated maps.")] = 0,
    advisor: Advisor = "llm",
    executor: Executor = "local",
    address: Address = None,
    workers: Workers = None,
    progress: Progress = True,
) -> None:
    """Maps made as Meng et al. made theirs (50x30, wall segments, blocked straight lines), from a seed."""
    from llmastar.bench.suites.generated import meng_jobs, pooled_table

    with user_errors():
        settings = _llm(llm)
        names = _planners(planners, advisor, llm)
        jobs = meng_jobs(seed, maps, names, settings, advisor)
    _run(
        "meng",
        jobs,
        out,
        pooled_table,
        {"maps": maps, "map_seed": seed, "planners": names, "llm": settings},
        executor,
        address,
        workers,
        progress,
    )


@bench_app.command("scale")
@bench_llm_options
def scale_command(
    llm: LlmSettings,
    out: Out = None,
    planners: Planners = "astar,jps,wastar,gbfs,llm-waypoints",
    factors: Annotated[str, typer.Option(help="Comma-separated enlargement factors.")] = "2,4,6,8,10",
    large: Annotated[
        Optional[list[Path]],
        typer.Option(help="A 512x512 MovingAI .map (its .scen beside it) to add; repeat for more."),
    ] = None,
    advisor: Advisor = "llm",
    executor: Executor = "local",
    address: Address = None,
    workers: Workers = None,
    progress: Progress = True,
) -> None:
    """The 24x24 paper maps enlarged: how search, prompt tokens and time grow with size."""
    from llmastar.bench.suites.generated import scale_jobs, scale_table

    with user_errors():
        settings = _llm(llm)
        names = _planners(planners, advisor, llm)
        try:
            chosen = [int(f) for f in factors.split(",")]
        except ValueError:
            raise InputError(f"--factors must be whole numbers separated by commas, not '{factors}'.") from None
        if any(not 1 <= f <= 22 for f in chosen):
            raise InputError("every --factors value must be between 1 and 22 (512 cells a side at most).")
        for path in large or []:
            if not path.is_file() or not path.with_name(path.name + ".scen").is_file():
                raise InputError(f"--large needs a .map file with its .scen beside it; {path} is not one.")
        jobs = scale_jobs(names, chosen, settings, advisor, large=[p.resolve() for p in large or []])
    _run(
        "scale",
        jobs,
        out,
        scale_table,
        {"factors": chosen, "planners": names, "llm": settings, "large": [str(p) for p in large or []]},
        executor,
        address,
        workers,
        progress,
    )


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
            help="A folder of MovingAI .map files with their .scen "
            "beside them: two queries a map (scen buckets 5 and "
            "10)."
        ),
    ] = None,
    advisor: Annotated[
        Optional[str],
        typer.Option(
            help="For llm-* planners: 'oracle' (default here: it knows the "
            "true map, an upper bound), 'llm' or 'noisy-oracle:P'."
        ),
    ] = None,
    executor: Executor = "local",
    address: Address = None,
    workers: Workers = None,
    progress: Progress = True,
) -> None:
    """Terrain the robot has not seen: it senses within a radius, moves and replans. Travelled cost against
    the optimal cost with full knowledge, search effort summed over the plans, replans and LLM calls, for
    repeated A*, D* Lite and the advised planners (an oracle advisor knows the true map)."""
    from llmastar.bench.suites.unknown import unknown_jobs, unknown_table
    from llmastar.grid.builtin import PAPER_MAPS
    from llmastar.registry import planner_entry
    from llmastar.unknown.sensing import SensingModel, sensing_kind

    with user_errors():
        settings = _llm(llm)
        forward = "astar-forward" in [p.strip() for p in planners.split(",")]
        names = _planners(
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
        jobs = unknown_jobs(
            names, chosen, [k == "stale" for k in kinds], settings, advisor, names_of_maps, movingai, kind
        )
    _run(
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
            "advisor": advisor,
            "llm": settings,
        },
        executor,
        address,
        workers,
        progress,
    )


@bench_app.command("advice")
def advice_command(
    out: Out = None,
    planners: Planners = "llm-astar-step,llm-astar,llm-greedy,llm-waypoints",
    accuracies: Annotated[
        str, typer.Option(help="Comma-separated noisy-oracle accuracies P, each 0 to 1.")
    ] = "0,0.25,0.5,0.75,0.9,1",
    maps: Annotated[
        str,
        typer.Option(
            help="Comma-separated built-in map names, or map files that mark a start "
            "and a goal (default: the nine paper maps)."
        ),
    ] = "",
    seeds: Annotated[int, typer.Option(min=1, help="Seeds per accuracy (each one draws the noisy oracle anew).")] = 3,
    executor: Executor = "local",
    address: Address = None,
    workers: Workers = None,
    progress: Progress = True,
) -> None:
    """How accurate must an adviser be to pay? Every advised planner under the noisy oracle at each P,
    beside A*, weighted A* and greedy best-first; the break-even accuracies; a plot per planner."""
    from llmastar.bench.suites.advice import advice_jobs, advice_table, write_outputs

    with user_errors():
        names = _advised_planners(planners)
        chosen = _accuracies(accuracies)
        specs = map_specs(maps)
        jobs = advice_jobs(specs, names, chosen, seeds)
    _run(
        "advice",
        jobs,
        out,
        advice_table,
        {"planners": names, "accuracies": chosen, "maps": specs, "seeds": seeds},
        executor,
        address,
        workers,
        progress,
        after=write_outputs,
    )


def _advised_planners(text: str) -> list[str]:
    from llmastar.registry import planner_entry

    names = [n.strip() for n in text.split(",") if n.strip()]
    plain = [name for name in names if not planner_entry(name).needs_advisor]
    if plain or not names:
        raise InputError(
            f"--planners takes advised planners only (the baselines always run), not '{plain[0] if plain else text}'."
        )
    return names


def _accuracies(text: str) -> list[float]:
    from llmastar.planners.noisy_oracle import parse_accuracy

    parts = [p.strip() for p in text.split(",") if p.strip()]
    if not parts:
        raise InputError("--accuracies needs at least one number from 0 to 1.")
    return sorted({parse_accuracy(p) for p in parts})


def map_specs(text: str) -> list[str]:
    """Job map specs for --maps; each is resolved now, so a bad one is refused before anything runs."""
    from llmastar.grid.builtin import PAPER_MAPS
    from llmastar.grid.map_spec import resolve

    names = [n.strip() for n in text.split(",") if n.strip()] or list(PAPER_MAPS)
    for name in names:
        if name not in PAPER_MAPS and not Path(name).is_file():
            raise InputError(f"--maps: '{name}' is neither a built-in map ({', '.join(PAPER_MAPS)}) nor a file.")
    specs = [name if name in PAPER_MAPS else f"file:{Path(name).resolve()}" for name in names]
    for name, spec in zip(names, specs):
        _, start, goal = resolve(spec)
        if start is None or goal is None:
            raise InputError(f"the map {name} marks no start and goal, which --maps needs.")
    return specs


def _planners(text: str, advisor: str, llm: LlmSettings) -> list[str]:
    """The planners named, refusing the advisor and LLM options when nothing would use them."""
    from llmastar.planners.noisy_oracle import is_noisy_oracle, parse_accuracy
    from llmastar.registry import planner_entry

    names = [n.strip() for n in text.split(",") if n.strip()]
    advised = [name for name in names if planner_entry(name).needs_advisor]
    if is_noisy_oracle(advisor):
        parse_accuracy(advisor)
    elif advisor not in ("llm", "oracle"):
        raise InputError(f"--advisor must be 'llm', 'oracle' or 'noisy-oracle:P' in a benchmark, not '{advisor}'.")
    changed = changed_flags(llm)
    if not advised and (advisor != "llm" or changed):
        flag = "--advisor" if advisor != "llm" else changed[0]
        raise InputError(f"{flag} has no effect: none of {', '.join(names)} asks an advisor.")
    if advisor != "llm" and changed:
        raise InputError(f"{changed[0]} has no effect with --advisor {advisor}: no LLM is asked.")
    from llmastar.registry import move_askers

    if llm.move_advice != LlmSettings().move_advice and not set(advised) & set(move_askers()):
        raise InputError(
            f"--move-advice has no effect on {', '.join(names)}; only {' and '.join(move_askers())} ask move questions."
        )
    return names


def _groups(text: str) -> list[str]:
    from llmastar.bench.suites.paper import GROUPS

    chosen = [g.strip() for g in text.split(",") if g.strip()]
    unknown = [g for g in chosen if g not in GROUPS]
    if unknown or not chosen:
        raise InputError(f"--only takes groups from {', '.join(GROUPS)}, not '{text}'.")
    return chosen
