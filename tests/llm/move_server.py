"""A real HTTP server on 127.0.0.1 that answers move questions deterministically: the reply is a function of
the request's messages alone (a hash picks the moves), as a server at temperature 0 answers. It can take a
while over each reply, like a hosted API, and it logs what it was asked and how many requests were in
flight at once."""

from __future__ import annotations

import hashlib
import json
import threading
import time
from http.server import BaseHTTPRequestHandler

from tests.llm.local_server import LocalServer

DIRECTIONS = ("N", "S", "W", "E", "NW", "NE", "SW", "SE")


def scripted_moves(messages: list[dict]) -> list[str]:
    """Between one and eight moves, the same for the same messages."""
    digest = hashlib.sha256(json.dumps(messages, sort_keys=True).encode()).digest()
    chosen = [name for bit, name in enumerate(DIRECTIONS) if digest[0] >> bit & 1]
    return chosen or [DIRECTIONS[digest[1] % 8]]


class MoveServer(LocalServer):
    def __init__(self, delay_s: float = 0.0) -> None:
        self.delay_s = delay_s
        self.requests: list[list[dict]] = []
        self.most_at_once = 0
        self._at_once = 0
        self._lock = threading.Lock()
        server = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args: object) -> None:
                pass

            def do_POST(self) -> None:
                body = json.loads(self.rfile.read(int(self.headers.get("content-length", 0))) or b"{}")
                messages = body.get("messages", [])
                with server._lock:
                    server.requests.append(messages)
                    server._at_once += 1
                    server.most_at_once = max(server.most_at_once, server._at_once)
                time.sleep(server.delay_s)
                # Out of flight before the reply is sent: the client's next request cannot overlap this one.
                with server._lock:
                    server._at_once -= 1
                try:
                    content = json.dumps({"moves": scripted_moves(messages)})
                    reply = json.dumps({
                        "id": "x", "object": "chat.completion", "created": 0, "model": "scripted",
                        "choices": [{"index": 0, "finish_reason": "stop",
                                     "message": {"role": "assistant", "content": content}}],
                        "usage": {"prompt_tokens": len(json.dumps(messages)) // 4, "completion_tokens": 9,
                                  "total_tokens": len(json.dumps(messages)) // 4 + 9},
                    }).encode()
                    self.send_response(200)
                    self.send_header("content-type", "application/json")
                    self.send_header("content-length", str(len(reply)))
                    self.end_headers()
                    self.wfile.write(reply)
                except (BrokenPipeError, ConnectionResetError):
                    pass

        self._serve(Handler)
