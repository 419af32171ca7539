"""The `llmastar` command line. Only this module turns domain errors into messages and exit codes.

Exit codes (a stable contract): 0 a path was found; 2 bad input (bad flag, bad map, start or goal off
the map or blocked); 3 no path exists; 4 the run ended early (a budget ran out, a walk stalled, a person
stopped it); 5 the LLM could not be used (server down, model missing, replay miss).
"""

from __future__ import annotations

import json
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Annotated, NoReturn, Optional

import typer

from llmastar import cli_llm
from llmastar.cli_bench import bench_app
from llmastar.cli_llm import llm_app
from llmastar.errors import InputError, LlmastarError, LlmError
from llmastar.llm.spec import LlmSettings
from llmastar.grid.builtin import PAPER_MAPS
from llmastar.grid.core import parse_cell
from llmastar.grid.load import load_map
from llmastar.search.budget import Budget
from llmastar.search.motion import MotionModel
from llmastar.llm.history import parse_history
from llmastar.planners.registry import ALL_HELP, PlannerOptions, make_planner
from llmastar.search.problem import Problem
from llmastar.search.result import Result, Status

EXIT_FOUND, EXIT_BAD_INPUT, EXIT_NO_PATH, EXIT_BUDGET, EXIT_LLM = 0, 2, 3, 4, 5
FIGURE_SUFFIXES = (".png", ".svg", ".pdf")
RANKING_HELP = "For astar: 'textbook' or 'seed' (the authors' ranking; turns --corner-cutting on, as their code had)."

app = typer.Typer(help="LLM-advised A* path planning on occupancy grids.", no_args_is_help=True,
                  add_completion=False, pretty_exceptions_enable=False)
app.add_typer(bench_app, name="bench")
app.add_typer(llm_app, name="llm")


def _fail(message: str, code: int = EXIT_BAD_INPUT) -> NoReturn:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(code)


@contextmanager
def user_errors() -> Iterator[None]:
    """Turn a domain error into one sentence on stderr and exit code 2 (5 for the LLM's own failures)."""
    try:
        yield
    except LlmError as error:
        _fail(str(error), EXIT_LLM)
    except LlmastarError as error:
        _fail(str(error))


def exit_code(status: Status) -> int:
    if status is Status.FOUND:
        return EXIT_FOUND
    if status is Status.NO_PATH:
        return EXIT_NO_PATH
    if status.is_budget:
        return EXIT_BUDGET
    return EXIT_BAD_INPUT


STATUS_SENTENCES: dict[Status, Callable[[Problem], str]] = {
    Status.NO_PATH: lambda p: f"no path exists from {p.start} to {p.goal} on this map.",
    Status.START_OFF_MAP: lambda p: f"the start {p.start} is off the {p.grid.height}x{p.grid.width} map.",
    Status.GOAL_OFF_MAP: lambda p: f"the goal {p.goal} is off the {p.grid.height}x{p.grid.width} map.",
    Status.START_BLOCKED: lambda p: f"the start {p.start} is on an obstacle.",
    Status.GOAL_BLOCKED: lambda p: f"the goal {p.goal} is on an obstacle.",
    Status.BUDGET_EXPANSIONS: lambda p: "the expansion budget ran out before a path was found.",
    Status.BUDGET_SECONDS: lambda p: "the time budget ran out before a path was found.",
    Status.BUDGET_LLM: lambda p: "the LLM budget ran out before a path was found.",
    Status.STALLED: lambda p: "the walk looped or ran out of steps before reaching the goal.",
    Status.STOPPED: lambda p: "the run was stopped before reaching the goal.",
}


@app.command("maps")
def maps_command(as_json: Annotated[bool, typer.Option("--json", help="One JSON list on stdout.")] = False) -> None:
    """List the built-in maps with their size, start and goal (row, column)."""
    rows = []
    for name, paper_map in PAPER_MAPS.items():
        grid = paper_map.grid()
        rows.append({"name": name, "height": grid.height, "width": grid.width,
                     "start": list(paper_map.start), "goal": list(paper_map.goal),
                     "free_cells": grid.free_count()})
    if as_json:
        typer.echo(json.dumps(rows))
        return
    typer.echo(f"{'name':<16} {'size':>7}  {'start':>9}  {'goal':>9}  {'free':>5}")
    for row in rows:
        size = f"{row['height']}x{row['width']}"
        start, goal = ",".join(map(str, row["start"])), ",".join(map(str, row["goal"]))
        typer.echo(f"{row['name']:<16} {size:>7}  {start:>9}  {goal:>9}  {row['free_cells']:>5}")


@app.command("plan")
def plan_command(
    map_spec: Annotated[str, typer.Option("--map", help="A built-in map name or a file (.txt, .map, .yaml, image).")],
    start: Annotated[Optional[str], typer.Option(help="Start cell 'I,J' (row, column); built-in maps have one.")] = None,
    goal: Annotated[Optional[str], typer.Option(help="Goal cell 'I,J' (row, column); built-in maps have one.")] = None,
    planner: Annotated[str, typer.Option(help="; ".join(f"{k}: {v}" for k, v in ALL_HELP.items()))] = "astar",
    ranking: Annotated[str, typer.Option(help=RANKING_HELP)] = "textbook",
    weight: Annotated[float, typer.Option(help="For wastar: the heuristic weight.")] = 2.0,
    connectivity: Annotated[int, typer.Option(help="8 or 4 neighbours.")] = 8,
    corner_cutting: Annotated[bool, typer.Option(help="Let a diagonal pass a blocked corner.")] = False,
    cost: Annotated[str, typer.Option(help="'octile' (diagonal sqrt 2) or 'manhattan' (diagonal 2).")] = "octile",
    max_expansions: Annotated[Optional[int], typer.Option(min=1, help="Stop after this many expansions.")] = None,
    max_seconds: Annotated[Optional[float], typer.Option(min=0.0, help="Stop after this many seconds.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object on stdout.")] = False,
    figure: Annotated[Optional[Path], typer.Option(help="Write a figure (.png, .svg or .pdf).")] = None,
    show: Annotated[bool, typer.Option(help="Draw the map, search and path as text.")] = False,
    unknown_free: Annotated[bool, typer.Option(help="ROS maps: plan through unknown cells.")] = False,
    image_threshold: Annotated[int, typer.Option(help="Image maps: gray level (0-255) from which a pixel is free.")] = 128,
    advisor: Annotated[str, typer.Option(help="For llm-* planners: 'llm', or 'oracle' (answers from the true "
                                              "optimal path: an upper bound, not an LLM).")] = "llm",
    llm: cli_llm.LlmSpec = "embedded",
    llm_base_url: cli_llm.BaseUrl = None,
    llm_temperature: cli_llm.Temperature = 0.0,
    seed: cli_llm.Seed = 0,
    llm_timeout: cli_llm.Timeout = 60.0,
    llm_cache: cli_llm.Cache = None,
    llm_replay: cli_llm.Replay = False,
    max_llm_calls: cli_llm.MaxCalls = None,
    max_llm_tokens: cli_llm.MaxTokens = None,
    max_llm_seconds: cli_llm.MaxLlmSeconds = None,
    obstacles: Annotated[str, typer.Option(help="How the prompt describes obstacles: auto, rectangles, grid or "
                                                "coarse.")] = "auto",
    llm_history: Annotated[str, typer.Option(help="'reset' (initial messages only, each step: the paper's "
                                                  "choice) or 'window:N' (also the last N exchanges).")] = "reset",
    max_stages: Annotated[int, typer.Option(help="For llm-astar: stages at most; the last one targets the goal.")] = 8,
    adaptive_value: Annotated[bool, typer.Option(help="For llm-astar: the learned environment value.")] = True,
    max_steps: Annotated[Optional[int], typer.Option(min=1, help="For llm-greedy: steps before it stops as "
                                                                 "stalled (default 4x the perimeter).")] = None,
    model: Annotated[Optional[Path], typer.Option(help="For ppo: a model from `llmastar train-ppo`.")] = None,
    ppo_episodes: Annotated[int, typer.Option(min=1, help="For ppo without --model: train on the fly for this "
                                                          "many episodes first.")] = 2000,
    interactive: Annotated[bool, typer.Option(help="Steer llm-astar (its sub-goals) or llm-astar-step (its "
                                                   "moves) yourself: accept, decline, edit, guide or stop "
                                                   "(type 'help').")] = False,
    mode: Annotated[str, typer.Option(help="With --interactive: approve-each, on-request or auto.")] = "approve-each",
    transcript: Annotated[Optional[Path], typer.Option(help="With --interactive: where to write the session "
                                                            "transcript (default results/transcripts/).")] = None,
) -> None:
    """Plan one path and report the paper's metrics."""
    from llmastar.report import result_record

    with user_errors():
        if figure is not None and figure.suffix.lower() not in FIGURE_SUFFIXES:
            raise InputError(f"the figure must end in {', '.join(FIGURE_SUFFIXES)}, not '{figure.suffix}'.")
        if connectivity not in (4, 8):
            raise InputError(f"--connectivity must be 4 or 8, not {connectivity}.")
        if cost not in ("octile", "manhattan"):
            raise InputError(f"--cost must be 'octile' or 'manhattan', not '{cost}'.")
        spec = load_map(map_spec, unknown_is_free=unknown_free, image_threshold=image_threshold)
        start_cell = parse_cell(start, "--start") if start else spec.start
        goal_cell = parse_cell(goal, "--goal") if goal else spec.goal
        if start_cell is None or goal_cell is None:
            raise InputError(f"{map_spec} has no built-in start and goal; give --start I,J and --goal I,J.")
        settings = cli_llm.llm_settings(llm, llm_base_url, llm_temperature, seed, llm_timeout, llm_cache, llm_replay,
                                        max_llm_calls, max_llm_tokens, max_llm_seconds)
        chosen = make_planner(planner, PlannerOptions(
            ranking=ranking, weight=weight, advisor=advisor, llm=settings, obstacle_style=obstacles,
            history=parse_history(llm_history), max_stages=max_stages, adaptive_value=adaptive_value,
            max_steps=max_steps, seed=seed, model=model, ppo_episodes=ppo_episodes))
        motion = MotionModel(connectivity=connectivity, corner_cutting=corner_cutting or ranking == "seed",  # type: ignore[arg-type]
                             cost=cost)  # type: ignore[arg-type]
        problem = Problem(spec.grid, start_cell, goal_cell, motion)
    if interactive:
        with user_errors():
            result = _interactive(problem, spec.grid.name, planner, mode, transcript, settings, advisor, obstacles,
                                  max_stages, adaptive_value, seed)
    else:
        with user_errors():
            result = chosen.plan(problem, Budget(max_expansions, max_seconds), trace=figure is not None or show)
    record = result_record(result, problem, spec.grid.name)
    if as_json:
        typer.echo(json.dumps(record))
    else:
        _print_summary(record)
    if show:
        from llmastar.viz import render_text

        typer.echo(render_text(problem.grid, problem.start, problem.goal, result, color=sys.stdout.isatty()))
    if figure is not None:
        _write_figure(problem, result, spec.grid.name, figure)
    if not result.found:
        _fail(STATUS_SENTENCES[result.status](problem), exit_code(result.status))


def _interactive(problem: Problem, map_name: str, planner: str, mode: str, transcript: Path | None,
                 settings: "LlmSettings", advisor: str, obstacles: str, max_stages: int, adaptive_value: bool,
                 seed: int) -> Result:
    import time

    from llmastar.hitl.session import MODES, Session, SessionSettings
    from llmastar.hitl.session import PLANNERS as SESSION_PLANNERS
    from llmastar.hitl.terminal import run_terminal

    if planner not in SESSION_PLANNERS:
        raise InputError("--interactive steers the sub-goals of --planner llm-astar or the moves of "
                         "--planner llm-astar-step; choose one of them.")
    if mode not in MODES:
        raise InputError(f"--mode must be one of {', '.join(MODES)}, not '{mode}'.")
    session = Session(problem, map_name, SessionSettings(planner=planner, advisor=advisor, llm=settings,
                                                         mode=mode,  # type: ignore[arg-type]
                                                         max_stages=max_stages, adaptive_value=adaptive_value,
                                                         seed=seed, obstacle_style=obstacles))
    try:
        run_terminal(session, sys.stdin, typer.echo, color=sys.stdout.isatty())
    finally:
        path = transcript or Path("results/transcripts") / f"session-{time.strftime('%Y%m%d-%H%M%S')}.json"
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps(session.transcript(), indent=1))
            typer.echo(f"transcript written to {path}")
        except OSError as error:
            typer.echo(f"error: cannot write the transcript {path} ({error.strerror}).", err=True)
    if session.error is not None:
        raise LlmError(session.error) if "LLM" in session.error else InputError(session.error)
    assert session.result is not None
    return session.result


def _print_summary(record: dict) -> None:
    typer.echo(f"{record['planner']} on {record['map']}: {record['status']}")
    if record["found"]:
        typer.echo(f"  path length {record['path_length']} cells, {record['moves']} moves, cost {record['cost']:.4f}, "
                   f"MDT {record['mdt']}")
    typer.echo(f"  search complexity {record['search_complexity']} (open {record['open_size']} + closed "
               f"{record['closed_size']}), {record['expanded']} expanded, {record['search_s'] * 1e3:.3f} ms search")
    if "advisor" in record:
        typer.echo(f"  advisor {record['advisor']}: {record['llm_calls']} calls, {record['prompt_tokens']} prompt + "
                   f"{record['completion_tokens']} completion tokens, {record['llm_seconds']:.2f} s, "
                   f"{record['fallbacks']} fallbacks")


def _write_figure(problem: Problem, result: Result, map_name: str, figure: Path) -> None:
    from llmastar import metrics
    from llmastar.viz import draw, save_figure

    title = (f"{result.planner} on {map_name}: {metrics.path_length(result.path)} cells, "
             f"MDT {metrics.mdt(result.path, problem.start, problem.goal)}, "
             f"search complexity {metrics.search_complexity(result)}")
    try:
        save_figure(draw(problem.grid, problem.start, problem.goal, result, title), figure)
    except OSError as error:
        _fail(f"cannot write the figure {figure} ({error.strerror or error}).")


@app.command("serve")
def serve_command(
    host: Annotated[str, typer.Option(help="Address to bind; 127.0.0.1 keeps it on this machine.")] = "127.0.0.1",
    port: Annotated[int, typer.Option(min=1, max=65535, help="Port.")] = 8000,
) -> None:
    """The browser front end: pick a map, place start and goal, run and steer the planner."""
    import uvicorn

    from llmastar.hitl.web import create_app

    typer.echo(f"llmastar is serving on http://{host}:{port}/ (Ctrl-C stops it)")
    try:
        uvicorn.run(create_app(), host=host, port=port, log_level="warning")
    except OSError as error:
        _fail(f"cannot serve on {host}:{port} ({error.strerror or error}).")


@app.command("replay")
def replay_command(
    transcript: Annotated[Path, typer.Argument(help="A transcript written by `plan --interactive` or `serve`.")],
) -> None:
    """Re-run a session from its transcript and check that it arrives at the same result."""
    from llmastar.hitl.replay import load_transcript, outcome, replay

    with user_errors():
        data = load_transcript(transcript)
        session = replay(data)
    if session.error is not None:
        _fail(f"the replay failed: {session.error}", EXIT_LLM)
    assert session.result is not None
    from llmastar.report import result_record

    again = outcome(result_record(session.result, session.problem, session.map_name))
    if again is None or again != outcome(data.get("result")):
        _fail("the replay arrived at a different result than the transcript records.")
    typer.echo(f"replayed {len(data.get('decisions', []))} decisions: the same result ({again['status']}, "
               f"path length {again['path_length']}, search complexity {again['search_complexity']}).")


@app.command("train-ppo")
def train_ppo_command(
    map_spec: Annotated[str, typer.Option("--map", help="A built-in map name or a map file.")],
    out: Annotated[Path, typer.Option(help="Where to save the model (.zip); the log (.json) and the "
                                           "convergence plots (.png) go beside it.")],
    start: Annotated[Optional[str], typer.Option(help="Start cell 'I,J'; built-in maps have one.")] = None,
    goal: Annotated[Optional[str], typer.Option(help="Goal cell 'I,J'; built-in maps have one.")] = None,
    episodes: Annotated[int, typer.Option(min=1, help="Training episodes (at most 200 steps each).")] = 2000,
    seed: Annotated[int, typer.Option(help="Seed: the same seed repeats a run on this machine.")] = 0,
    progress: Annotated[bool, typer.Option(help="Show a progress bar.")] = True,
) -> None:
    """Train the paper's PPO baseline on one map, with its easy-to-difficult curriculum."""
    from llmastar.rl.train import save, train_ppo

    with user_errors():
        if out.suffix != ".zip":
            raise InputError(f"--out must end in .zip, not '{out.name}'.")
        spec = load_map(map_spec)
        start_cell = parse_cell(start, "--start") if start else spec.start
        goal_cell = parse_cell(goal, "--goal") if goal else spec.goal
        if start_cell is None or goal_cell is None:
            raise InputError(f"{map_spec} has no built-in start and goal; give --start I,J and --goal I,J.")
        problem = Problem(spec.grid, start_cell, goal_cell)
        invalid = problem.invalid_status()
        if invalid is not None:
            raise InputError(STATUS_SENTENCES[invalid](problem))
        model, log = train_ppo(problem, spec.grid.name, episodes, seed, progress=progress)
        written = save(model, log, out)
    reached = sum(log.successes[-50:])
    typer.echo(f"trained {log.episodes} episodes in {log.seconds:.1f} s; {reached} of the last "
               f"{min(50, log.episodes)} reached the goal; {log.distinct_cells_visited} distinct cells visited.")
    typer.echo("wrote " + ", ".join(str(p) for p in written))


def main() -> None:
    app()


if __name__ == "__main__":
    main()
