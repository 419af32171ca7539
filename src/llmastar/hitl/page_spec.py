"""The plan spec a page asks for: the leaves it may set (JSON, by dotted name) over the server's own LLM."""

from __future__ import annotations

import dataclasses
import json

from llmastar.advisors import ADVISOR_NAMES, advisor_plugins, is_llm_advisor
from llmastar.errors import InputError
from llmastar.llm.spec import LlmSettings
from llmastar.plan_spec import PlanSpec, page_leaves, spec_from_leaves, validated
from llmastar.planners.noisy_oracle import is_noisy_oracle
from llmastar.registry import check_spec

#: The longest plan-options JSON a page may send.
MAX_SPEC_CHARS = 4000


class PageRequestError(InputError):
    """Plan options a page sent that the server will not plan with; the message is for the person."""


def page_spec(text: str, planner: str, served: LlmSettings) -> PlanSpec:
    """The plan spec from the page's form: the leaves a page may set (JSON, by dotted name) and the server's
    LLM, whose own settings (how it is reached, what a plan may spend) the page cannot change."""
    if len(text) > MAX_SPEC_CHARS:
        raise PageRequestError("the plan options are too long.")
    try:
        given = json.loads(text or "{}")
    except ValueError:
        raise PageRequestError("the plan options must be a JSON object.") from None
    if not isinstance(given, dict):
        raise PageRequestError("the plan options must be a JSON object.")
    allowed = page_leaves()
    for leaf in given:
        if leaf not in allowed:
            raise PageRequestError(f"the page cannot set '{str(leaf)[:40]}'; it sets {', '.join(allowed)}.")
    advisor = given.get("advisor", "llm")
    names = (*ADVISOR_NAMES, *advisor_plugins())
    if not isinstance(advisor, str) or not (advisor in names or is_noisy_oracle(advisor)):
        raise PageRequestError(f"advisor must be one of {', '.join(names)} or noisy-oracle:P.")
    chosen = {leaf.removeprefix("llm."): value for leaf, value in given.items() if leaf.startswith("llm.")}
    # The server's LLM only where one is asked; otherwise any LLM option given is refused by the registry.
    base = served if is_llm_advisor(advisor) else LlmSettings()
    llm = validated(lambda: dataclasses.replace(base, **chosen), "llm.")
    plain = {leaf: value for leaf, value in given.items() if not leaf.startswith("llm.")}
    spec = spec_from_leaves({**plain, "planner": planner, "llm": llm})
    check_spec(spec, steered=True)
    return spec
