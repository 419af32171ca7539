"""An Advisor backed by an LLM client: prompts out, typed replies back, cells in (row, column)."""

from __future__ import annotations

from collections.abc import Sequence

from llmastar.grid.core import Cell
from llmastar.llm import prompts
from llmastar.llm.client import LlmClient
from llmastar.llm.history import Conversation
from llmastar.llm.schemas import DIRECTION_DELTAS, MoveChoice, Reply, RewardLayout, SubgoalChoice, WaypointList
from llmastar.planners.advisor import (AdvisorUsage, MoveQuestion, Progress, Region, RewardQuestion,
                                       SubgoalQuestion, WaypointQuestion)
from llmastar.search.problem import Problem


class LlmAdvisor:
    def __init__(self, client: LlmClient, problem: Problem, obstacle_style: str = "auto", history: int = 0) -> None:
        self.client = client
        self.problem = problem
        self.label = client.backend.model
        self._conversation = Conversation(prompts.initial_messages(problem, obstacle_style), history)

    def _ask(self, question: str, kind: type[Reply]) -> Reply | None:
        answer = self.client.ask(self._conversation.messages_for(question), kind)
        if answer.value is not None:
            self._conversation.remember(question, answer.value.model_dump_json())
        return answer.value

    def moves(self, question: MoveQuestion) -> Sequence[Cell] | None:
        reply = self._ask(prompts.move_question(question), MoveChoice)
        if reply is None:
            return None
        assert isinstance(reply, MoveChoice)
        cell = question.cell
        return [(cell[0] + DIRECTION_DELTAS[name][0], cell[1] + DIRECTION_DELTAS[name][1]) for name in reply.moves]

    def subgoal(self, question: SubgoalQuestion) -> Cell | None:
        reply = self._ask(prompts.subgoal_question(question), SubgoalChoice)
        return None if reply is None else (reply.row, reply.col)  # type: ignore[attr-defined]

    def waypoints(self, question: WaypointQuestion) -> Sequence[Cell] | None:
        reply = self._ask(prompts.waypoints_question(question), WaypointList)
        return None if reply is None else [(p.row, p.col) for p in reply.waypoints]  # type: ignore[attr-defined]

    def reward_layout(self, question: RewardQuestion) -> Sequence[Region] | None:
        reply = self._ask(prompts.reward_question(question), RewardLayout)
        if reply is None:
            return None
        assert isinstance(reply, RewardLayout)
        return [Region(r.top, r.left, r.bottom, r.right, 1.0 if r.kind == "prefer" else -1.0) for r in reply.regions]

    def observe(self, progress: Progress) -> None:
        return None  # the exploration history reaches the LLM inside the sub-goal question

    def usage(self) -> AdvisorUsage:
        u = self.client.usage
        return AdvisorUsage(u.calls, u.prompt_tokens, u.completion_tokens, u.seconds)
