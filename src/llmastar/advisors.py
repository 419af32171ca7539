"""The registry's advisor half: the advisor a spec names ('llm', 'oracle', 'noisy-oracle:P', 'person', an
LLM spec) or one a caller attached, made per problem and wrapped for the person when there is one."""

from __future__ import annotations

import dataclasses
import functools
from typing import TYPE_CHECKING, Any, cast

from llmastar.errors import InputError
from llmastar.plan_spec import PlanSpec
from llmastar.plugins import AdvisorPlugin, load_advisor_plugins
from llmastar.search.problem import Problem

if TYPE_CHECKING:
    from llmastar.advice.advisor import Advisor, AdvisorFactory
    from llmastar.advice.steering import Person
    from llmastar.planners.memory import PlannerMemory

#: Advisor names; any other string must be an LLM spec (embedded, gguf:PATH, openai:MODEL) or noisy-oracle:P.
ADVISOR_NAMES = ("llm", "oracle", "person")
LLM_SPEC_PREFIXES = ("embedded", "gguf:", "openai:")
NOISY_PREFIX = "noisy-oracle:"
TRUE_MAP_ORACLE_LABEL = "oracle (knows the true map; upper bound, not an LLM)"


@functools.cache
def _advisor_plugins() -> tuple[dict[str, tuple[AdvisorPlugin, str]], dict[str, str]]:
    """The advisors other packages add (by name, with their package), loaded once on first use; and the
    sentence of each that failed, by its entry point's name."""
    found = load_advisor_plugins(ADVISOR_NAMES)
    return {plugin.name: (plugin, origin) for plugin, origin in found.plugins}, dict(found.failures)


def advisor_plugins() -> dict[str, tuple[AdvisorPlugin, str]]:
    """Every advisor plugin by name, with the package it came from."""
    return _advisor_plugins()[0]


def advisor_plugin_failures() -> list[str]:
    return list(_advisor_plugins()[1].values())


def is_llm_advisor(advisor: str) -> bool:
    return advisor == "llm" or advisor.startswith(LLM_SPEC_PREFIXES)


def seeded_advice(advisor: str) -> bool:
    """Whether the seed changes this advisor's answers (an LLM's sampling, the noisy oracle's draws, a
    plugin that says it is seeded)."""
    plugin = advisor_plugins().get(advisor)
    return is_llm_advisor(advisor) or advisor.startswith(NOISY_PREFIX) or (plugin is not None and plugin[0].seeded)


def advisor_factory(
    spec: PlanSpec,
    given: Any = None,
    person: Person | None = None,
    legacy_steering: bool = False,
    memory: PlannerMemory | None = None,
) -> AdvisorFactory:
    """The advisor the spec names (or `given`, an Advisor or a factory), made per problem; an LLM's made
    with a walk's `memory` continues the walk's conversation history."""
    inner = _inner_factory(spec, given, memory)
    if person is None:
        if inner is None:
            raise InputError("the advisor 'person' needs a person in the loop: add --interactive.")
        return inner
    from llmastar.advice.steering import Reviewed

    return lambda problem: Reviewed(
        problem, inner(problem) if inner is not None else None, person, spec.veto, legacy_steering
    )


def _inner_factory(spec: PlanSpec, given: Any, memory: PlannerMemory | None = None) -> AdvisorFactory | None:
    if given is not None:
        if isinstance(given, type) or (callable(given) and not hasattr(given, "moves")):
            return cast("AdvisorFactory", given)  # a factory: an Advisor class or a function of the problem
        if hasattr(given, "moves") and hasattr(given, "label"):
            return lambda problem: given  # an Advisor the caller made, used for every problem
        raise InputError("advisor must be 'llm', 'oracle', 'person', an LLM spec, an Advisor or a factory.")
    chosen = spec.advisor
    if chosen == "person":
        return None
    if chosen == "oracle":
        from llmastar.planners.oracle import OracleAdvisor

        return OracleAdvisor
    from llmastar.planners.noisy_oracle import NoisyOracleAdvisor, is_noisy_oracle, parse_accuracy

    if is_noisy_oracle(chosen):
        accuracy = parse_accuracy(chosen)
        return lambda problem: NoisyOracleAdvisor(problem, accuracy, spec.seed)
    if chosen in advisor_plugins():
        plugin = advisor_plugins()[chosen][0]
        return lambda problem: plugin.build(spec, problem)
    if not is_llm_advisor(chosen):
        failed = _advisor_plugins()[1].get(chosen)
        if failed is not None:
            raise InputError(failed)
        others = "".join(f", {name}" for name in advisor_plugins())
        raise InputError(
            f"unknown advisor '{chosen}'; use {', '.join(ADVISOR_NAMES)}{others}, noisy-oracle:P or an LLM "
            "spec (embedded, gguf:PATH, openai:MODEL)."
        )
    settings = spec.llm if chosen == "llm" else dataclasses.replace(spec.llm, spec=chosen)
    from llmastar.llm.spec import build_backend, build_client
    from llmastar.llm_advice.advisor import LlmAdvisor
    from llmastar.llm_advice.obstacles import choose_style

    build_backend(settings)  # load or reach the model now, so a bad spec fails before any planning

    def make(problem: Problem) -> Advisor:
        choose_style(problem.grid, settings.obstacles)
        return LlmAdvisor(
            build_client(settings),
            problem,
            settings.obstacles,
            settings.history_window,
            settings.move_advice,
            settings.rules,
            memory.exchanges if memory is not None else None,
            settings.concurrency,
        )

    return make


def true_map_advisor(spec: PlanSpec, truth: Problem) -> AdvisorFactory | None:
    """In a walk the oracle (and the noisy oracle) answer from the true map, not the belief: an upper bound.
    None for every other advisor, which is asked about the belief."""
    from llmastar.planners.noisy_oracle import NoisyOracleAdvisor, is_noisy_oracle, noisy_label, parse_accuracy
    from llmastar.planners.oracle import OracleAdvisor

    chosen = spec.advisor
    if chosen == "oracle":

        def oracle(belief: Problem) -> Advisor:
            advisor = OracleAdvisor(dataclasses.replace(truth, start=belief.start))
            advisor.label = TRUE_MAP_ORACLE_LABEL
            return advisor

        return oracle
    if is_noisy_oracle(chosen):
        accuracy = parse_accuracy(chosen)

        def noisy(belief: Problem) -> Advisor:
            advisor = NoisyOracleAdvisor(dataclasses.replace(truth, start=belief.start), accuracy, spec.seed)
            advisor.label = f"{noisy_label(accuracy)}, knows the true map"
            return advisor

        return noisy
    return None


def setup_text(spec: PlanSpec, problem: Problem) -> str:
    """What the advisor is told at the start (the paper's initialisation stage): an LLM's system prompt,
    the person's rules included; for any other advisor, a sentence saying it is told nothing."""
    if not is_llm_advisor(spec.advisor):
        if spec.advisor == "person":
            return "No LLM is asked: you answer every question yourself, so no set-up is told to anyone."
        return f"The advisor '{spec.advisor}' is not an LLM: it is told no set-up (it answers from the map itself)."
    from llmastar.llm_advice.obstacles import choose_style
    from llmastar.llm_advice.prompts import system_prompt

    choose_style(problem.grid, spec.llm.obstacles)
    return system_prompt(problem, spec.llm.obstacles, spec.llm.rules)
