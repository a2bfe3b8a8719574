"""Fixtures of the LLM tests: a scripted OpenAI-compatible server on 127.0.0.1 and clients for it."""

from __future__ import annotations

from typing import Any

import pytest
from llm_testkit import fake_server  # noqa: F401  (a fixture)

from specloco.llm.cache import ResponseCache
from specloco.llm.client import ChatClient, ClientConfig


@pytest.fixture
def client_factory(tmp_path, fake_server):
    """``make(**config overrides) -> ChatClient`` pointed at the fake server."""

    def make(cache: bool = True, offline: bool = False, **kw: Any) -> ChatClient:
        cfg = dict(model="test-model", base_url=fake_server.base_url, timeout_s=2.0, max_retries=2)
        cfg.update(kw)
        return ChatClient(ClientConfig(**cfg), ResponseCache(tmp_path / "cache") if cache else None, offline=offline)

    return make
