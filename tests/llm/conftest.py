"""Real LLM parts for the tests: the embedded model, and llama.cpp's OpenAI-compatible server on 127.0.0.1."""

from __future__ import annotations

import socket
import subprocess
import sys
import time
import urllib.request

import pytest

from llmastar.llm.embedded import embedded_model_path

SERVER_MODEL = "smollm2"


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


def _serve(tmp_path_factory, *extra: str):
    """`python -m llama_cpp.server` with the embedded GGUF; yields its base URL and stops it afterwards."""
    port = _free_port()
    log = (tmp_path_factory.mktemp("server") / "server.log").open("w")
    process = subprocess.Popen(
        [sys.executable, "-m", "llama_cpp.server", "--model", str(embedded_model_path()), "--host", "127.0.0.1",
         "--port", str(port), "--n_ctx", "4096", "--model_alias", SERVER_MODEL, *extra],
        stdout=log, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}/v1"
    try:
        deadline = time.monotonic() + 60
        while True:
            try:
                urllib.request.urlopen(f"{url}/models", timeout=1).close()
                break
            except OSError:
                if process.poll() is not None or time.monotonic() > deadline:
                    raise RuntimeError(f"llama_cpp.server did not start; see {log.name}") from None
                time.sleep(0.3)
        yield {"url": url, "process": process}
    finally:
        if process.poll() is None:
            process.terminate()
            process.wait(timeout=20)
        log.close()


@pytest.fixture(scope="session")
def llama_server(tmp_path_factory):
    """The server as started by default; it keeps every position's logits and returns log-probabilities."""
    yield from _serve(tmp_path_factory)


@pytest.fixture(scope="session")
def llama_server_without_logprobs(tmp_path_factory):
    """The server without the logits kept: it answers a request for log-probabilities with HTTP 500."""
    yield from _serve(tmp_path_factory, "--logits_all", "false")
