"""Greedy decoding under a JSON-schema grammar that asks the grammar about one token, not the vocabulary.

llama-cpp-python applies a grammar to all 49,152 tokens of the embedded model's vocabulary at every step
(BENCHMARKS.md, "Where a list call's time goes"), which nearly doubles a move reply's time. At temperature
0 the reply is the most likely token the grammar allows, step by step; when the grammar allows the most
likely token of all (almost every step of a move reply) that is the token, and only where it does not is
the grammar applied to the whole vocabulary. This is what llama.cpp's own sampler does, and it gives the
reply create_chat_completion gives, token for token (tests/llm/test_greedy_grammar.py).
"""

from __future__ import annotations

import ctypes
import json
from typing import Any

import numpy as np

from llmastar.errors import LlmError
from llmastar.llm.llama_prompt import evaluate_prompt

#: llama.cpp's llama_token_data, as numpy sees an array of them.
TOKEN_DATA = np.dtype([("id", np.int32), ("logit", np.float32), ("p", np.float32)])


def greedy_reply(llama: Any, tokens: list[int], schema: dict[str, Any], max_tokens: int) -> tuple[list[int], int]:
    """The reply's tokens (the end-of-generation token left out) and how many prompt tokens were evaluated."""
    import llama_cpp

    grammar = _grammar(schema)
    vocab = llama._model.vocab
    sampler = llama_cpp.llama_sampler_init_grammar(vocab, grammar._grammar.encode(), grammar._root.encode())
    if not sampler:
        raise LlmError("llama.cpp could not use the reply's JSON schema as a grammar.")
    n_vocab = llama.n_vocab()
    one = (llama_cpp.llama_token_data * 1)()
    every: Any = None
    reply: list[int] = []
    try:
        evaluated = evaluate_prompt(llama, tokens)
        room = llama.n_ctx() - len(tokens)  # as llama-cpp-python: 0 or less means up to the context's end
        for _ in range(room if max_tokens <= 0 else min(max_tokens, room)):
            logits = np.ctypeslib.as_array(llama._ctx.get_logits(), shape=(n_vocab,))
            token = int(np.argmax(logits))
            one[0] = llama_cpp.llama_token_data(token, float(logits[token]), 0.0)
            _apply(sampler, one, 1)
            if not np.isfinite(one[0].logit):  # the grammar rules the favourite out: ask it about them all
                if every is None:
                    every = (llama_cpp.llama_token_data * n_vocab)()
                view = np.frombuffer(every, dtype=TOKEN_DATA)
                view["id"], view["logit"], view["p"] = np.arange(n_vocab), logits, 0.0
                _apply(sampler, every, n_vocab)
                token = int(np.argmax(view["logit"]))
                if not np.isfinite(view["logit"][token]):  # accepting a token the grammar forbids aborts llama.cpp
                    raise LlmError("the embedded model's reply reached a point its JSON schema allows nothing after.")
            if llama_cpp.llama_vocab_is_eog(vocab, token):
                break
            llama_cpp.llama_sampler_accept(sampler, token)
            reply.append(token)
            llama.eval([token])
    finally:
        llama_cpp.llama_sampler_free(sampler)
    return reply, evaluated


def _grammar(schema: dict[str, Any]) -> Any:
    """The grammar create_chat_completion makes of a response_format schema: any JSON where it cannot."""
    from llama_cpp.llama_grammar import JSON_GBNF, LlamaGrammar

    try:
        return LlamaGrammar.from_json_schema(json.dumps(schema), verbose=False)
    except Exception:  # llama-cpp-python falls back to plain JSON on any schema it cannot convert
        return LlamaGrammar.from_string(JSON_GBNF, verbose=False)


def _apply(sampler: Any, data: Any, size: int) -> None:
    import llama_cpp

    candidates = llama_cpp.llama_token_data_array(data=data, size=size, selected=-1, sorted=False)
    llama_cpp.llama_sampler_apply(sampler, ctypes.byref(candidates))
