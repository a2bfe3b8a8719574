"""Test kit: a real HTTP server on 127.0.0.1 speaking the OpenAI chat-completions protocol, scripted per test.

Each test queues answers (``server.push(...)``); the server pops one per request and records every
request body, so tests can check what the real ``openai`` client sent.
"""

from __future__ import annotations

import json
import threading
import time
from collections import deque
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any, Callable

import pytest


@dataclass
class Planned:
    status: int = 200
    content: str | None = None
    body: Any = None  # a full JSON body instead of a chat completion around ``content``
    headers: dict[str, str] = field(default_factory=dict)
    delay_s: float = 0.0
    when: Callable[[dict[str, Any]], bool] | None = None  # answer only if this returns True


def completion_body(content: str, model: str = "test-model", finish: str = "stop") -> dict[str, Any]:
    return {
        "id": f"chatcmpl-{int(time.time() * 1e6)}",
        "object": "chat.completion",
        "created": int(time.time()),
        "model": model,
        "choices": [{"index": 0, "message": {"role": "assistant", "content": content}, "finish_reason": finish}],
        "usage": {"prompt_tokens": 11, "completion_tokens": 7, "total_tokens": 18},
    }


class FakeOpenAIServer:
    def __init__(self) -> None:
        self.queue: deque[Planned] = deque()
        self.requests: list[dict[str, Any]] = []
        self.default: Planned | None = None
        self.release = threading.Event()
        self.lock = threading.Lock()
        server = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args: Any) -> None:  # keep pytest output clean
                pass

            def do_POST(self) -> None:  # noqa: N802 (http.server API)
                length = int(self.headers.get("content-length") or 0)
                raw = self.rfile.read(length) if length else b""
                try:
                    body = json.loads(raw or b"{}")
                except ValueError:
                    body = {"_raw": raw.decode("utf-8", "replace")}
                body["_path"] = self.path
                body["_auth"] = self.headers.get("authorization")
                with server.lock:
                    server.requests.append(body)
                    plan = server._next(body)
                if plan.delay_s:
                    server.release.wait(plan.delay_s)
                if plan.body is not None:
                    payload = json.dumps(plan.body).encode()
                elif plan.status == 200:
                    payload = json.dumps(completion_body(plan.content or "", body.get("model", "m"))).encode()
                else:
                    payload = json.dumps({"error": {"message": plan.content or f"status {plan.status}"}}).encode()
                try:
                    self.send_response(plan.status)
                    self.send_header("content-type", "application/json")
                    self.send_header("content-length", str(len(payload)))
                    for k, v in plan.headers.items():
                        self.send_header(k, v)
                    self.end_headers()
                    self.wfile.write(payload)
                except (BrokenPipeError, ConnectionResetError):
                    pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.port = self.httpd.server_address[1]
        self.base_url = f"http://127.0.0.1:{self.port}/v1"
        self.thread = threading.Thread(target=self.httpd.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True)
        self.thread.start()

    def _next(self, body: dict[str, Any]) -> Planned:
        for i, plan in enumerate(self.queue):
            if plan.when is None or plan.when(body):
                del self.queue[i]
                return plan
        if self.default is not None:
            return self.default
        return Planned(status=500, content="test server: no answer queued")

    def push(self, *plans: Planned | str) -> None:
        for p in plans:
            self.queue.append(Planned(content=p) if isinstance(p, str) else p)

    @property
    def chat_requests(self) -> list[dict[str, Any]]:
        return [r for r in self.requests if r.get("_path", "").endswith("/chat/completions")]

    def stop(self) -> None:
        self.release.set()
        self.httpd.shutdown()
        self.httpd.server_close()
        self.thread.join(timeout=2)




@pytest.fixture
def fake_server():
    """A :class:`FakeOpenAIServer` for one test, stopped after it."""
    server = FakeOpenAIServer()
    try:
        yield server
    finally:
        server.stop()
