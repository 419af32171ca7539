"""`llmastar plan`: one path on one map, by any registered planner, alone or steered by a person."""

from __future__ import annotations

import json
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Annotated, Optional

import typer

from llmastar.cli.errors import exit_code, fail, status_sentence, user_errors
from llmastar.cli.llm_options import LlmChoice, llm_options
from llmastar.errors import InputError, LlmastarError
from llmastar.grid.builtin import PAPER_MAPS
from llmastar.grid.core import parse_cell
from llmastar.grid.load import load_map
from llmastar.planners.env_value import DEFAULT_ENV_VALUE
from llmastar.registry import DEFAULT_MAX_STAGES, REGISTRY, PlannerEntry, PlannerOptions, build_planner, planner_entry
from llmastar.search.budget import Budget
from llmastar.search.motion import MotionModel
from llmastar.search.problem import Problem
from llmastar.search.result import Result

FIGURE_SUFFIXES = (".png", ".svg", ".pdf")
RANKING_HELP = ("For astar and the A*-based advised planners (llm-astar-step, llm-astar, llm-waypoints): 'textbook' "
                "or 'seed' (the authors' ranking; turns --corner-cutting on, as their code had).")
ADVISOR_HELP = ("For llm-* planners: 'llm', 'oracle' (answers from the true optimal path: an upper bound, not an "
                "LLM), 'noisy-oracle:P' (the oracle's answer with probability P, else a random one; seeded by "
                "--seed), or 'person' (with --interactive: you answer every question).")
DEFAULT_PPO_EPISODES = 2000


def plan_command(
    llm: LlmChoice,
    map_spec: Annotated[str, typer.Option("--map", help="A built-in map name or a file (.txt, .map, .yaml, image).")],
    start: Annotated[Optional[str], typer.Option(help="Start cell 'I,J' (row, column); built-in maps have one.")] = None,
    goal: Annotated[Optional[str], typer.Option(help="Goal cell 'I,J' (row, column); built-in maps have one.")] = None,
    planner: Annotated[str, typer.Option(help="; ".join(f"{e.name}: {e.help}" for e in REGISTRY.values()))] = "astar",
    ranking: Annotated[str, typer.Option(help=RANKING_HELP)] = "textbook",
    weight: Annotated[float, typer.Option(help="For wastar: the heuristic weight.")] = 2.0,
    connectivity: Annotated[int, typer.Option(help="8 or 4 neighbours.")] = 8,
    corner_cutting: Annotated[bool, typer.Option(help="Let a diagonal pass a blocked corner.")] = False,
    cost: Annotated[str, typer.Option(help="'octile' (diagonal sqrt 2) or 'manhattan' (diagonal 2).")] = "octile",
    max_expansions: Annotated[Optional[int], typer.Option(min=1, help="Stop after this many expansions.")] = None,
    max_seconds: Annotated[Optional[float], typer.Option(min=0.0, help="Stop after this many seconds.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print one JSON object on stdout (all else on stderr).")]
    = False,
    figure: Annotated[Optional[Path], typer.Option(help="Write a figure (.png, .svg or .pdf).")] = None,
    show: Annotated[bool, typer.Option(help="Draw the map, search and path as text.")] = False,
    unknown_free: Annotated[bool, typer.Option(help="ROS maps: plan through unknown cells.")] = False,
    image_threshold: Annotated[int, typer.Option(help="Image maps: gray level (0-255) from which a pixel is free.")] = 128,
    advisor: Annotated[str, typer.Option(help=ADVISOR_HELP)] = "llm",
    max_stages: Annotated[int, typer.Option(help="For llm-astar: stages at most; the last one targets the goal.")]
    = DEFAULT_MAX_STAGES,
    env_value: Annotated[str, typer.Option(help="For llm-astar: the environment value learned while searching: "
                                                "off, bonus (pixel change rewarded) or cost (penalised).")]
    = DEFAULT_ENV_VALUE,
    max_steps: Annotated[Optional[int], typer.Option(min=1, help="For llm-greedy: steps before it stops as "
                                                                 "stalled (default 4x the perimeter).")] = None,
    model: Annotated[Optional[Path], typer.Option(help="For ppo: a model from `llmastar train-ppo`.")] = None,
    ppo_episodes: Annotated[int, typer.Option(min=1, help="For ppo without --model: train on the fly for this "
                                                          "many episodes first.")] = DEFAULT_PPO_EPISODES,
    sensing: Annotated[Optional[int], typer.Option(min=1, help="Terrain not seen yet: the robot knows only the cells "
                                                              "within this radius of where it has been, moves "
                                                              "and replans.")] = None,
    sensing_model: Annotated[str, typer.Option(help="With --sensing: 'square' (every cell within the radius) or "
                                                    "'sight' (within it and in line of sight).")] = "square",
    prior: Annotated[Optional[Path], typer.Option(help="With --sensing: a map of what the robot believed before it "
                                                       "started (may be wrong); without it unseen cells are "
                                                       "believed free.")] = None,
    replan_search: Annotated[str, typer.Option(help="For astar with --sensing: 'backward' (from the goal, the walk "
                                                    "D* Lite makes) or 'forward' (textbook A* from the robot).")]
    = "backward",
    animation: Annotated[Optional[Path], typer.Option(help="With --sensing: write the walk as a GIF (and its last "
                                                           "frame beside it as .png).")] = None,
    interactive: Annotated[bool, typer.Option(help="Steer an llm-* planner yourself: accept, decline, edit, "
                                                   "guide or stop each proposal (type 'help').")] = False,
    mode: Annotated[str, typer.Option(help="With --interactive: approve-each, on-request or auto.")] = "approve-each",
    transcript: Annotated[Optional[Path], typer.Option(help="With --interactive: where to write the session "
                                                            "transcript (default results/transcripts/).")] = None,
) -> None:
    """Plan one path and report the paper's metrics."""
    from llmastar.report import result_record

    def echo(text: str) -> None:
        typer.echo(text, err=as_json)  # with --json, stdout holds the JSON object alone

    with user_errors():
        if figure is not None and figure.suffix.lower() not in FIGURE_SUFFIXES:
            raise InputError(f"the figure must end in {', '.join(FIGURE_SUFFIXES)}, not '{figure.suffix}'.")
        if connectivity not in (4, 8):
            raise InputError(f"--connectivity must be 4 or 8, not {connectivity}.")
        if cost not in ("octile", "manhattan"):
            raise InputError(f"--cost must be 'octile' or 'manhattan', not '{cost}'.")
        entry = planner_entry(planner)
        given = {"ranking": ranking != "textbook", "weight": weight != 2.0, "advisor": advisor != "llm",
                 "max_stages": max_stages != DEFAULT_MAX_STAGES, "env_value": env_value != DEFAULT_ENV_VALUE,
                 "max_steps": max_steps is not None, "model": model is not None,
                 "ppo_episodes": ppo_episodes != DEFAULT_PPO_EPISODES, "sensing": sensing is not None,
                 "sensing_model": sensing_model != "square", "prior": prior is not None,
                 "replan_search": replan_search != "backward"}
        _refuse_unused(entry, [name for name, changed in given.items() if changed], llm, advisor, interactive,
                       mode, transcript)
        if animation is not None and sensing is None:
            raise InputError("--animation draws a walk in unseen terrain: add --sensing R.")
        if animation is not None and animation.suffix.lower() != ".gif":
            raise InputError(f"the animation must end in .gif, not '{animation.suffix}'.")
        if prior is not None and not prior.exists():
            raise InputError(f"the prior map {prior} does not exist.")
        spec = load_map(map_spec, unknown_is_free=unknown_free, image_threshold=image_threshold)
        start_cell = parse_cell(start, "--start") if start else spec.start
        goal_cell = parse_cell(goal, "--goal") if goal else spec.goal
        if start_cell is None or goal_cell is None:
            raise InputError(f"{map_spec} has no built-in start and goal; give --start I,J and --goal I,J.")
        settings = llm.settings()
        options = PlannerOptions(ranking=ranking, weight=weight, advisor=advisor, llm=settings,
                                 obstacle_style=llm.obstacles, history=llm.history, max_stages=max_stages,
                                 env_value=env_value, max_steps=max_steps, seed=llm.seed, model=model,
                                 ppo_episodes=ppo_episodes, sensing=sensing, sensing_model=sensing_model, prior=prior,
                                 replan_search=replan_search)
        motion = MotionModel(connectivity=connectivity, corner_cutting=corner_cutting or ranking == "seed",  # type: ignore[arg-type]
                             cost=cost)  # type: ignore[arg-type]
        problem = Problem(spec.grid, start_cell, goal_cell, motion)
        budget = Budget(max_expansions, max_seconds)
        map_label = map_spec.lower() if map_spec.lower() in PAPER_MAPS else Path(map_spec).name
        if interactive:
            result = _interactive(problem, map_label, planner, mode, transcript, options, budget, echo)
        else:
            result = build_planner(planner, options).plan(problem, budget,
                                                          trace=figure is not None or show or animation is not None)
    record = result_record(result, problem, map_label)
    if as_json:
        typer.echo(json.dumps(record))
    else:
        _print_summary(record)
    if show:
        from llmastar.viz import render_text

        echo(render_text(problem.grid, problem.start, problem.goal, result, color=sys.stdout.isatty() and not as_json))
    if figure is not None:
        _write_figure(problem, result, map_label, figure)
    if animation is not None:
        _write_animation(problem, result, map_label, animation)
    if not result.found:
        fail(status_sentence(result.status, problem, result.extras), exit_code(result.status))


def _users(option: str) -> str:
    return ", ".join(e.name for e in REGISTRY.values() if option in e.options) or "no planner"


def refuse_move_advice(llm: LlmChoice, planners: list[str]) -> None:
    """--move-advice changes only how move questions are asked: refused where none is asked."""
    from llmastar.registry import move_askers

    if llm.move_advice != LlmChoice.move_advice and not set(planners) & set(move_askers()):
        raise InputError(f"--move-advice has no effect on {', '.join(planners)}; only {' and '.join(move_askers())} "
                         "ask move questions.")


def _refuse_unused(entry: PlannerEntry, changed: list[str], llm: LlmChoice, advisor: str, interactive: bool,
                   mode: str, transcript: Path | None) -> None:
    """An option the chosen planner would ignore is refused in one sentence, never accepted in silence."""
    for option in changed:
        if option not in entry.options:
            flag = f"--{option.replace('_', '-')}"
            raise InputError(f"{flag} has no effect on {entry.name}; it is for {_users(option)}.")
    llm_flags = llm.changed()
    from llmastar.planners.noisy_oracle import is_noisy_oracle

    seeded_advice = advisor == "llm" or is_noisy_oracle(advisor)
    if llm.seed != 0 and not (entry.seeded or (entry.needs_advisor and seeded_advice)):
        raise InputError(f"--seed has no effect on {entry.name} with this advisor; it seeds the LLM's sampling, "
                         "the noisy oracle and the seeded planners (llm-astar, ppo).")
    if llm_flags and ("llm" not in entry.options or advisor != "llm"):
        reason = f"{entry.name} asks no LLM" if "llm" not in entry.options else f"the advisor is '{advisor}'"
        raise InputError(f"{llm_flags[0]} has no effect here: {reason}.")
    refuse_move_advice(llm, [entry.name])
    if not interactive and (mode != "approve-each" or transcript is not None):
        raise InputError("--mode and --transcript are for --interactive sessions.")
    if interactive and not entry.steerable:
        steerable = ", ".join(e.name for e in REGISTRY.values() if e.steerable)
        raise InputError(f"--interactive steers one of {steerable}, not {entry.name}.")
    if advisor == "person" and not interactive:
        raise InputError("--advisor person needs --interactive: you answer the planner's questions yourself.")


def _interactive(problem: Problem, map_name: str, planner: str, mode: str, transcript: Path | None,
                 options: PlannerOptions, budget: Budget, echo: Callable[[str], None]) -> Result:
    from llmastar.hitl.session import Session, SessionSettings
    from llmastar.hitl.terminal import run_terminal

    if budget != Budget():
        raise InputError("--max-expansions and --max-seconds are not used in an interactive session; "
                         "stop it yourself with 'stop'.")
    session = Session(problem, map_name, SessionSettings(
        planner=planner, advisor=str(options.advisor), llm=options.llm, mode=mode,  # type: ignore[arg-type]
        max_stages=options.max_stages, env_value=options.env_value, seed=options.seed, sensing=options.sensing,
        sensing_model=options.sensing_model, prior=str(options.prior) if options.prior is not None else None,
        obstacle_style=options.obstacle_style, history=options.history, max_steps=options.max_steps,
        ranking=options.ranking))
    try:
        run_terminal(session, sys.stdin, echo, color=sys.stdout.isatty())
    finally:
        path = transcript or Path("results/transcripts") / f"session-{time.strftime('%Y%m%d-%H%M%S')}.json"
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps(session.transcript(), indent=1))
            echo(f"transcript written to {path}")
        except OSError as error:
            typer.echo(f"error: cannot write the transcript {path} ({error.strerror}).", err=True)
    if isinstance(session.failure, LlmastarError):
        raise session.failure
    if session.failure is not None:
        fail(session.error or "the planner failed.", 1)
    assert session.result is not None
    return session.result


def _print_summary(record: dict) -> None:
    typer.echo(f"{record['planner']} on {record['map']}: {record['status']}")
    if record["found"]:
        typer.echo(f"  path length {record['path_length']} cells, {record['moves']} moves, cost {record['cost']:.4f}, "
                   f"MDT {record['mdt']}")
    elif record["path"]:
        typer.echo(f"  partial path {record['path_length']} cells, from {tuple(record['path'][0])} to "
                   f"{tuple(record['path'][-1])} (in the JSON with --json)")
    entry = REGISTRY.get(record["planner"])
    walked = record.get("sensing")
    if walked:
        prior = f", prior {record['prior']}" if record.get("prior") else ""
        typer.echo(f"  walked in unseen terrain (sensing {walked['radius']}, {walked['model']}{prior}): "
                   f"{record['replans']} replans, {record['plans']} plans searching {record['search_effort']} "
                   f"cells in all, {record['cells_known']} cells seen")
    if entry is not None and entry.walker and not walked:
        searched = f"{record['search_complexity']} cells accessed"
    else:
        unit = f" {record['search_unit']}" if "search_unit" in record else ""
        searched = (f"{record['search_complexity']}{unit} (open {record['open_size']} + closed "
                    f"{record['closed_size']})")
    scanned = f", {record['cells_scanned']} cells scanned while jumping" if "cells_scanned" in record else ""
    typer.echo(f"  search complexity {searched}, {record['expanded']} expanded{scanned}, "
               f"{record['search_s'] * 1e3:.3f} ms search")
    if "advisor" in record:
        mode = f", move advice {record['move_advice']}" if "move_advice" in record else ""
        evaluated = f" ({record['evaluated_tokens']} prompt tokens evaluated)" if record["llm_calls"] else ""
        typer.echo(f"  advisor {record['advisor']}: {record['llm_calls']} calls, {record['prompt_tokens']} prompt + "
                   f"{record['completion_tokens']} completion tokens{evaluated}, {record['llm_seconds']:.2f} s, "
                   f"{record['fallbacks']} fallbacks{mode}")


def _write_animation(problem: Problem, result: Result, map_name: str, animation: Path) -> None:
    from llmastar.unknown.animation import write_walk_figures

    try:
        write_walk_figures(problem, result, animation, f"{result.planner} on {map_name}")
    except OSError as error:
        fail(f"cannot write the animation {animation} ({error.strerror or error}).")


def _write_figure(problem: Problem, result: Result, map_name: str, figure: Path) -> None:
    from llmastar.viz import draw, figure_title, save_figure

    title = figure_title(result.planner, map_name, result, problem.start, problem.goal)
    try:
        save_figure(draw(problem.grid, problem.start, problem.goal, result, title), figure)
    except OSError as error:
        fail(f"cannot write the figure {figure} ({error.strerror or error}).")


plan_command = llm_options()(plan_command)
