"""In-process llama.cpp below the chat API: the chat prompt as tokens, how many of them the context
already holds, and the next token's log-probabilities after one forward pass.

This is what scores-mode move advice needs from the embedded model: no token is generated, the options'
probabilities are read off the logits, and the map description at the start of every prompt is
evaluated once and reused (llama.cpp keeps the evaluated tokens; only the new question is evaluated).
The greedy decoding under a grammar (llama_greedy.py) starts from the same evaluated prompt.
"""

from __future__ import annotations

from typing import Any

import numpy as np


def chat_formatter(llama: Any) -> Any | None:
    """The formatter create_chat_completion uses for this model, or None when it is not a plain one."""
    from llama_cpp import llama_chat_format

    if llama.chat_format == "chat_template.default":
        template = llama.metadata.get("tokenizer.chat_template")
        if not template:
            return None
        eos, bos = llama.token_eos(), llama.token_bos()
        return llama_chat_format.Jinja2ChatFormatter(
            template=template,
            eos_token=llama._model.token_get_text(eos) if eos != -1 else "",
            bos_token=llama._model.token_get_text(bos) if bos != -1 else "",
        )
    return getattr(llama_chat_format, f"format_{str(llama.chat_format).replace('-', '_')}", None)


def prompt_tokens(llama: Any, formatter: Any, messages: list[dict[str, str]]) -> list[int]:
    """The tokens create_chat_completion would evaluate for these messages."""
    formatted = formatter(messages=messages)
    return list(llama.tokenize(formatted.prompt.encode("utf-8"), add_bos=not formatted.added_special, special=True))


def cached_prefix(llama: Any, tokens: list[int]) -> int:
    """How many leading tokens the context already holds (so need no evaluation)."""
    held = llama.input_ids[: llama.n_tokens]
    count = 0
    for a, b in zip(held, tokens):
        if int(a) != b:
            break
        count += 1
    return count


def evaluate_prompt(llama: Any, tokens: list[int]) -> int:
    """Evaluate `tokens`, reusing the prefix the context holds, and return how many were evaluated. At
    least one is, so the logits are those of this prompt's last position."""
    keep = min(cached_prefix(llama, tokens), len(tokens) - 1)
    llama.n_tokens = keep
    llama.eval(tokens[keep:])
    return len(tokens) - keep


def next_token_logprobs(llama: Any, tokens: list[int], top: int) -> tuple[dict[str, float], int]:
    """Evaluate `tokens` (reusing the cached prefix) and return the `top` most likely next tokens with
    their log-probabilities, and how many tokens were evaluated."""
    evaluated = evaluate_prompt(llama, tokens)
    logits = np.ctypeslib.as_array(llama._ctx.get_logits(), shape=(llama.n_vocab(),)).astype(np.float64)
    shifted = logits - logits.max()
    logprobs = shifted - np.log(np.exp(shifted).sum())
    best = np.argsort(logprobs)[::-1][:top]
    found: dict[str, float] = {}
    for token in best:
        text = llama.detokenize([int(token)], special=True).decode("utf-8", errors="replace")
        found[text] = max(found.get(text, -np.inf), float(logprobs[token]))
    return found, evaluated
