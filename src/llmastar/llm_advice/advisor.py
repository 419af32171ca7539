"""An Advisor backed by an LLM client: prompts out, typed replies back, cells in (row, column).

Move questions come in two modes: `list` asks for a JSON list of moves (generated), `scores` lists the
valid moves as lettered options and reads their probabilities in one forward pass (planners/move_scores),
falling back to `list` when the backend returns no log-probabilities. Answers to move questions are
remembered within a plan, keyed by the whole request, so a state asked about twice costs one call.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TypeVar

from llmastar.advice.advisor import (
    MoveQuestion,
    PathQuestion,
    Progress,
    Region,
    RewardQuestion,
    SubgoalQuestion,
    WaypointQuestion,
)
from llmastar.errors import InputError
from llmastar.grid.core import Cell
from llmastar.llm.client import LlmClient
from llmastar.llm.history import Conversation
from llmastar.llm_advice import prompts
from llmastar.llm_advice.move_scores import TOP_ALTERNATIVES, chosen_moves, label_shares
from llmastar.llm_advice.schemas import (
    DIRECTION_DELTAS,
    MoveChoice,
    Reply,
    RewardLayout,
    SubgoalChoice,
    WaypointList,
    written_path_type,
)
from llmastar.search.problem import Problem
from llmastar.usage import Usage

AnyReply = TypeVar("AnyReply", bound=Reply)


class LlmAdvisor:
    def __init__(
        self,
        client: LlmClient,
        problem: Problem,
        obstacle_style: str = "auto",
        history: int = 0,
        move_advice: str = "list",
        rules: str = "",
        exchanges: list | None = None,
    ) -> None:
        self.client = client
        self.problem = problem
        self.label = client.backend.model
        if move_advice not in ("list", "scores"):
            raise InputError(f"--move-advice must be 'list' or 'scores', not '{move_advice}'.")
        self.move_advice = move_advice
        initial = prompts.initial_messages(problem, obstacle_style, rules)
        self._conversation = (
            Conversation(initial, history) if exchanges is None else Conversation(initial, history, exchanges)
        )
        self._remembered: dict[str, list[Cell] | None] = {}
        #: Set when the backend returned no log-probabilities: scores mode then asks in list mode.
        self.scores_unavailable = False
        #: The letters' probabilities for a question that names no cell, per question context.
        self._letter_bias: dict[str, dict[str, float]] = {}
        #: Whether any move question was asked: outputs name the move-advice mode only then.
        self.moves_asked = False

    def _ask(self, question: str, kind: type[AnyReply]) -> AnyReply | None:
        answer = self.client.ask(self._conversation.messages_for(question), kind)
        if answer.value is not None:
            self._conversation.remember(question, answer.value.model_dump_json())
        return answer.value

    def moves(self, question: MoveQuestion) -> Sequence[Cell] | None:
        self.moves_asked = True
        if self.move_advice == "scores" and not self.scores_unavailable:
            text = prompts.move_options_question(question)
            key = f"scores|{self._conversation.key_for(text)}"
            if key not in self._remembered:
                self._remembered[key] = self._scored_moves(question, text)
            if not self.scores_unavailable:
                return self._remembered[key]
        text = prompts.move_question(question)
        key = f"list|{self._conversation.key_for(text)}"
        if key not in self._remembered:
            self._remembered[key] = self._listed_moves(question, text)
        return self._remembered[key]

    def _listed_moves(self, question: MoveQuestion, text: str) -> list[Cell] | None:
        reply = self._ask(text, MoveChoice)
        if reply is None:
            return None
        assert isinstance(reply, MoveChoice)
        cell = question.cell
        return [(cell[0] + DIRECTION_DELTAS[name][0], cell[1] + DIRECTION_DELTAS[name][1]) for name in reply.moves]

    def _bias(self, question: MoveQuestion) -> dict[str, float] | None:
        """The model's preference among the letters when no cell is named (contextual calibration, Zhao
        et al., ICML 2021): one forward pass per question context, dividing it out removes the pull of
        the letter itself (a small model's 'A')."""
        free = prompts.move_options_question(question, content_free=True)
        if free not in self._letter_bias:
            reply = self.client.complete(self._conversation.messages_for(free), None, top_logprobs=TOP_ALTERNATIVES)
            if reply.top_logprobs is None:
                return None
            self._letter_bias[free] = label_shares(reply.top_logprobs, list(prompts.OPTION_LETTERS.values()))
        return self._letter_bias[free]

    def _scored_moves(self, question: MoveQuestion, text: str) -> list[Cell] | None:
        bias = self._bias(question)
        reply = (
            None
            if bias is None
            else self.client.complete(self._conversation.messages_for(text), None, top_logprobs=TOP_ALTERNATIVES)
        )
        if reply is None or reply.top_logprobs is None:
            self.scores_unavailable = True
            return None
        cells = chosen_moves(reply.top_logprobs, prompts.move_options(question), bias)
        if cells is not None:
            self._conversation.remember(text, reply.text)
        return cells

    def subgoal(self, question: SubgoalQuestion) -> Cell | None:
        reply = self._ask(prompts.subgoal_question(question), SubgoalChoice)
        return None if reply is None else (reply.row, reply.col)

    def waypoints(self, question: WaypointQuestion) -> Sequence[Cell] | None:
        reply = self._ask(prompts.waypoints_question(question), WaypointList)
        return None if reply is None else [(p.row, p.col) for p in reply.waypoints]

    def path(self, question: PathQuestion) -> Sequence[Cell] | None:
        reply = self._ask(prompts.path_question(question), written_path_type(question.max_cells))
        return None if reply is None else [(p.row, p.col) for p in reply.path]

    def reward_layout(self, question: RewardQuestion) -> Sequence[Region] | None:
        reply = self._ask(prompts.reward_question(question), RewardLayout)
        if reply is None:
            return None
        assert isinstance(reply, RewardLayout)
        return [Region(r.top, r.left, r.bottom, r.right, 1.0 if r.kind == "prefer" else -1.0) for r in reply.regions]

    def observe(self, progress: Progress) -> None:
        return None  # the exploration history reaches the LLM inside the sub-goal question

    def usage(self) -> Usage:
        return self.client.usage

    @property
    def advice_mode(self) -> str | None:
        """How move questions were asked, as outputs report it (None when none was asked)."""
        if not self.moves_asked:
            return None
        if self.move_advice == "scores" and self.scores_unavailable:
            return "scores, asked as list (the backend gave no log-probabilities)"
        return self.move_advice
