"""Where the time of one list-mode move question goes, with the embedded model in-process, against a
scores-mode question asked at the same kind of cell: the prompt tokens the call evaluates (the map
description is held by llama.cpp from the call before), the reply it generates, and what the JSON-schema
grammar costs, applied by llama-cpp-python (to the whole vocabulary at each step) and by llmastar's own
greedy decoding (to the favourite token, the vocabulary only where the grammar rules it out). Then the
same questions on the same weights stored another way (F16, Q8_0 and F32, made here by llama.cpp's own
requantiser) and with flash attention, each counted by how many replies are the shipped model's reply,
because a faster model that answers differently is another model.

The questions are those of a real plan: `llmastar plan --planner llm-astar-step --max-llm-calls N
--llm-cache FILE` in each mode, read back from the record file. The first question of each plan (which
evaluates the map description too) is left out. Writes the tables into BENCHMARKS.md between the
list-call-cost markers.

    .venv/bin/python benchmarks/list_call_cost.py [--map aisle-24] [--questions 30]
"""

from __future__ import annotations

import argparse
import ctypes
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from llmastar.llm.embedded import CONTEXT_TOKENS, LlamaBackend, chat_options, embedded_model_path  # noqa: E402
from llmastar.llm.llama_prompt import cached_prefix, chat_formatter, prompt_tokens  # noqa: E402
from llmastar.llm.types import ChatRequest  # noqa: E402
from markers import write_block  # noqa: E402

THREADS = os.cpu_count() or 2


def recorded_requests(map_name: str, mode: str, questions: int, folder: Path) -> list[ChatRequest]:
    """The move questions of the first `questions` + 1 calls of a real plan, less the first."""
    record = folder / f"{mode}.jsonl"
    command = [
        str(ROOT / ".venv/bin/llmastar"),
        "plan",
        "--map",
        map_name,
        "--planner",
        "llm-astar-step",
        "--move-advice",
        mode,
        "--max-llm-calls",
        str(questions + 1),
        "--llm-cache",
        str(record),
    ]
    ran = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, check=False)
    if not record.exists():  # the plan asked nothing: say what the CLI said, in its own sentence
        raise SystemExit(f"list_call_cost.py: {ran.stderr.strip().splitlines()[-1] if ran.stderr.strip() else 'no plan ran.'}")
    requests = []
    for line in record.read_text().splitlines()[1:]:
        asked = json.loads(line)["request"]
        requests.append(
            ChatRequest(
                messages=tuple(asked["messages"]),
                schema=asked["schema"],
                temperature=asked["temperature"],
                seed=asked["seed"],
                max_tokens=asked["max_tokens"],
                top_logprobs=asked.get("top_logprobs"),
            )
        )
    if not requests:
        raise SystemExit(f"the {mode}-mode plan on {map_name} recorded no questions: {' '.join(command)}")
    return requests


def timed(call: Callable[[], Any]) -> tuple[Any, float]:
    started = time.perf_counter()
    value = call()
    return value, time.perf_counter() - started


@dataclass
class ListCalls:
    """Means over the list questions, and the shipped model's replies to compare other set-ups with."""

    whole_s: float
    theirs_s: float
    same_as_theirs: int
    evaluated: float
    prompt_s: float
    generated: float
    without_grammar_s: float
    replies: list[str]

    @property
    def generation_s(self) -> float:
        return self.whole_s - self.prompt_s

    @property
    def their_generation_s(self) -> float:
        return self.theirs_s - self.prompt_s


def warm_up(messages: tuple[dict[str, str], ...]) -> ChatRequest:
    """A question of one token that leaves the map description (the system prompt) in the context."""
    return ChatRequest(messages=(messages[0], {"role": "user", "content": "Hello."}), max_tokens=1)


def list_calls(requests: list[ChatRequest]) -> ListCalls:
    """Each list question asked through the embedded backend (llmastar's greedy decoding under the grammar),
    then again on a second copy of the model: through llama-cpp-python's create_chat_completion with the
    schema as its grammar, its new prompt tokens evaluated alone, and its reply's length generated without
    the grammar."""
    import llama_cpp

    backend = LlamaBackend(embedded_model_path(), "shipped")
    raw = llama_cpp.Llama(str(embedded_model_path()), n_ctx=CONTEXT_TOKENS, seed=0, verbose=False, n_threads=THREADS)
    formatter = chat_formatter(raw)
    backend.complete(warm_up(requests[0].messages))
    raw.create_chat_completion(messages=list(warm_up(requests[0].messages).messages), max_tokens=1)
    whole, theirs_s, evaluated, prompt_s, generated, free_s, replies = [], [], [], [], [], [], []
    same = 0
    for request in requests:
        reply = backend.complete(request)
        whole.append(reply.seconds)
        generated.append(reply.completion_tokens)
        replies.append(reply.text)
        tokens = prompt_tokens(raw, formatter, list(request.messages))
        held = min(cached_prefix(raw, tokens), len(tokens) - 1)  # as the backend counts it
        raw.n_tokens = held
        _, seconds = timed(lambda: raw.eval(tokens[held:]))
        evaluated.append(len(tokens) - held)
        prompt_s.append(seconds)
        raw.n_tokens = held
        options = {**chat_options(request), "max_tokens": reply.completion_tokens}
        options.pop("response_format", None)  # the reply's length, generated without the grammar
        _, seconds = timed(lambda: raw.create_chat_completion(messages=list(request.messages), **options))
        free_s.append(seconds)
        raw.n_tokens = held
        theirs, seconds = timed(
            lambda: raw.create_chat_completion(messages=list(request.messages), **chat_options(request))
        )
        theirs_s.append(seconds)
        same += theirs["choices"][0]["message"]["content"] == reply.text
    raw.close()
    mean = statistics.fmean
    return ListCalls(
        whole_s=mean(whole),
        theirs_s=mean(theirs_s),
        same_as_theirs=same,
        evaluated=mean(evaluated),
        prompt_s=mean(prompt_s),
        generated=mean(generated),
        without_grammar_s=mean(free_s) - mean(prompt_s),
        replies=replies,
    )


def scores_calls(requests: list[ChatRequest]) -> tuple[float, float]:
    """Mean seconds of a scores question and the new prompt tokens it evaluated."""
    backend = LlamaBackend(embedded_model_path(), "shipped-scores")
    backend.complete(warm_up(requests[0].messages))
    replies = [backend.complete(request) for request in requests]
    return (
        statistics.fmean(reply.seconds for reply in replies),
        statistics.fmean(reply.evaluated_tokens or 0 for reply in replies),
    )


def stored_another_way(folder: Path) -> dict[str, Path]:
    """The shipped weights requantised by llama.cpp into F16, Q8_0 and F32."""
    import llama_cpp

    made = {}
    for name, ftype in (
        ("F16", llama_cpp.LLAMA_FTYPE_MOSTLY_F16),
        ("Q8_0", llama_cpp.LLAMA_FTYPE_MOSTLY_Q8_0),
        ("F32", llama_cpp.LLAMA_FTYPE_ALL_F32),
    ):
        params = llama_cpp.llama_model_quantize_default_params()
        params.ftype = ftype
        params.allow_requantize = True
        params.nthread = THREADS
        target = folder / f"{name}.gguf"
        if (
            llama_cpp.llama_model_quantize(
                str(embedded_model_path()).encode(), str(target).encode(), ctypes.byref(params)
            )
            != 0
        ):
            raise SystemExit(f"llama.cpp could not requantise the embedded model to {name}.")
        made[name] = target
    return made


def variant(path: Path, requests: list[ChatRequest], shipped: list[str], **settings: Any) -> tuple[float, int]:
    """Mean seconds a list call and how many replies equal the shipped model's."""
    import llama_cpp

    model = llama_cpp.Llama(str(path), n_ctx=CONTEXT_TOKENS, seed=0, verbose=False, n_threads=THREADS, **settings)
    model.create_chat_completion(messages=list(warm_up(requests[0].messages).messages), max_tokens=1)
    seconds, same = [], 0
    for request, text in zip(requests, shipped):
        reply, spent = timed(
            lambda: model.create_chat_completion(messages=list(request.messages), **chat_options(request))
        )
        seconds.append(spent)
        same += reply["choices"][0]["message"]["content"] == text
    model.close()
    return statistics.fmean(seconds), same


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", default="aisle-24")
    parser.add_argument("--questions", type=int, default=30)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(scratch)
        listed = recorded_requests(args.map, "list", args.questions, folder)
        scored = recorded_requests(args.map, "scores", args.questions, folder)
        parts = list_calls(listed)
        scores_s, scores_evaluated = scores_calls(scored)
        rows: list[tuple[str, float, int]] = [("shipped Q4_1", parts.theirs_s, parts.same_as_theirs)]
        rows.append(
            ("shipped Q4_1, flash attention", *variant(embedded_model_path(), listed, parts.replies, flash_attn=True))
        )
        for name, path in stored_another_way(folder).items():
            rows.append((f"requantised to {name}", *variant(path, listed, parts.replies)))
    n = len(listed)
    text = (
        f"The first {n} questions after the first of an `llm-astar-step` plan on {args.map} in each mode, the "
        f"embedded model in-process on {THREADS} cores ({platform.platform()}).\n\n"
        "| a move question | list mode, llama-cpp-python's grammar | list mode, llmastar's decoding (used) "
        "| scores mode |\n|---|---|---|---|\n"
        f"| new prompt tokens evaluated | {parts.evaluated:.1f} | {parts.evaluated:.1f} | {scores_evaluated:.1f} |\n"
        f"| reply tokens generated | {parts.generated:.1f} | {parts.generated:.1f} | 0 (one forward pass) |\n"
        f"| whole call, s | {parts.theirs_s:.3f} | {parts.whole_s:.3f} | {scores_s:.3f} |\n"
        f"| of which evaluating the prompt, s | {parts.prompt_s:.3f} | {parts.prompt_s:.3f} | {scores_s:.3f} |\n"
        f"| of which generating the reply, s | {parts.their_generation_s:.3f} | {parts.generation_s:.3f} | 0 |\n"
        f"| replies the same as llama-cpp-python's | {n} of {n} | {parts.same_as_theirs} of {n} | |\n\n"
        f"Without any grammar the same replies' lengths take {parts.without_grammar_s:.3f} s to generate. A list "
        f"call took {parts.whole_s / scores_s:.1f} times a scores call ({parts.theirs_s / scores_s:.1f} times "
        f"with llama-cpp-python's grammar); evaluating its prompt alone {parts.prompt_s / scores_s:.1f} times, at "
        f"{parts.prompt_s / parts.evaluated * 1000:.2f} ms a new token.\n\n"
        "The same list questions through llama-cpp-python's grammar on other set-ups of the same weights:\n\n"
        "| the list questions on | s a call | replies the shipped model's |\n|---|---|---|\n"
        + "".join(f"| {name} | {seconds:.3f} | {same} of {n} |\n" for name, seconds, same in rows)
    )
    write_block("list-call-cost", text)
    print(text)


if __name__ == "__main__":
    main()
