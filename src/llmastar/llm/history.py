"""History policy: what earlier questions and replies go with the next question."""

from __future__ import annotations

from dataclasses import dataclass, field

from llmastar.errors import InputError

Message = dict[str, str]


def parse_history(text: str) -> int:
    """'reset' (the paper's token-saving choice) is 0 earlier exchanges; 'window:N' keeps the last N."""
    if text == "reset":
        return 0
    name, _, count = text.partition(":")
    if name == "window" and count.isdigit() and 1 <= int(count) <= 50:
        return int(count)
    raise InputError(f"--llm-history must be 'reset' or 'window:N' with N from 1 to 50, not '{text}'.")


@dataclass
class Conversation:
    initial: list[Message]
    window: int = 0
    #: Earlier exchanges, oldest first; a list the caller passes is shared (a walk's memory keeps one
    #: across the advisors its replans make, so the history is the walk's, not one plan's).
    _exchanges: list[tuple[Message, Message]] = field(default_factory=list)

    def messages_for(self, question: str) -> list[Message]:
        earlier = [m for pair in self._exchanges[-self.window :] for m in pair] if self.window else []
        return [*self.initial, *earlier, {"role": "user", "content": question}]

    def key_for(self, question: str) -> str:
        """What decides the reply to `question` now: the question with the exchanges that go with it."""
        import json

        return json.dumps(self.messages_for(question)[len(self.initial) :])

    def remember(self, question: str, reply: str) -> None:
        if self.window:
            self._exchanges.append(
                ({"role": "user", "content": question}, {"role": "assistant", "content": reply[:1000]})
            )
            del self._exchanges[: -self.window]
