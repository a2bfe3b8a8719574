"""The real openai client against a real local HTTP server: answers, retries, timeouts, cache."""

from __future__ import annotations

import logging
import time

import pytest

from specloco.llm.cache import ResponseCache, request_key
from specloco.llm.client import ChatClient, ChatRequest, ClientConfig, guess_provider
from specloco.llm.errors import (
    LLMAuthError,
    LLMCacheMissError,
    LLMConfigError,
    LLMConnectionError,
    LLMServerError,
    LLMTimeoutError,
)

from llm_testkit import Planned, completion_body

MSG = ({"role": "user", "content": "say hi as JSON"},)


def test_plain_answer_and_usage(client_factory, fake_server):
    fake_server.push("hello")
    client = client_factory()
    r = client.complete(ChatRequest(MSG, temperature=0.2, seed=3))
    assert r.text == "hello" and not r.cached and r.tries == 1
    assert r.usage["total_tokens"] == 18
    sent = fake_server.chat_requests[0]
    assert sent["model"] == "test-model" and sent["temperature"] == 0.2 and sent["seed"] == 3
    assert sent["messages"] == [dict(m) for m in MSG]
    assert "response_format" not in sent  # no schema asked for


def test_structured_output_sent_and_fallback(client_factory, fake_server):
    schema = {"type": "object", "properties": {"a": {"type": "integer"}}, "required": ["a"], "additionalProperties": False}
    # The server rejects json_schema (400), then json_object (400), then answers free text.
    fake_server.push(
        Planned(status=400, content="response_format json_schema unsupported"),
        Planned(status=400, content="response_format json_object unsupported"),
        '{"a": 1}',
    )
    client = client_factory()
    r = client.complete(ChatRequest(MSG, schema=schema, schema_name="t"))
    assert r.text == '{"a": 1}' and r.structured_mode == "none"
    formats = [q.get("response_format", {}).get("type") for q in fake_server.chat_requests]
    assert formats == ["json_schema", "json_object", None]
    assert fake_server.chat_requests[0]["response_format"]["json_schema"]["schema"] == schema
    # the mode that worked is remembered: the next request goes straight to free text
    fake_server.push('{"a": 2}')
    client.complete(ChatRequest(MSG + ({"role": "user", "content": "again"},), schema=schema))
    assert "response_format" not in fake_server.chat_requests[-1]


def test_429_then_success_waits_as_told(client_factory, fake_server, caplog):
    fake_server.push(Planned(status=429, content="slow down", headers={"retry-after-ms": "20"}), "ok")
    client = client_factory()
    with caplog.at_level(logging.INFO, logger="specloco.llm.client"):
        r = client.complete(ChatRequest(MSG))
    assert r.text == "ok" and r.tries == 2 and client.network_calls == 2
    assert "try 1: HTTP 429; retrying in 0.02 s" in caplog.text  # the server's Retry-After is honoured


def test_500s_exhaust_retries(client_factory, fake_server):
    fake_server.default = Planned(status=500, content="boom", headers={"retry-after-ms": "10"})
    client = client_factory(max_retries=2)
    with pytest.raises(LLMServerError) as err:
        client.complete(ChatRequest(MSG))
    assert len(fake_server.chat_requests) == 3 and client.network_calls == 3
    assert "3 tries" in str(err.value) and "try 1: HTTP 500; try 2: HTTP 500; try 3: HTTP 500: boom" in str(err.value)
    assert err.value.status == 500


def test_hanging_server_times_out(client_factory, fake_server):
    fake_server.default = Planned(delay_s=5.0, content="too late")
    client = client_factory(timeout_s=0.3, max_retries=1)
    t0 = time.monotonic()
    with pytest.raises(LLMTimeoutError) as err:
        client.complete(ChatRequest(MSG))
    assert time.monotonic() - t0 < 3.0
    assert "0.3 s" in str(err.value) and "2 tries" in str(err.value)


def test_auth_failure_is_not_retried(client_factory, fake_server):
    fake_server.default = Planned(status=401, content="invalid api key")
    with pytest.raises(LLMAuthError) as err:
        client_factory().complete(ChatRequest(MSG))
    assert len(fake_server.chat_requests) == 1 and "invalid api key" in str(err.value)


def test_missing_key_for_remote_server(monkeypatch, tmp_path):
    monkeypatch.delenv("SPECLOCO_TEST_KEY", raising=False)
    client = ChatClient(ClientConfig(model="gpt-x", base_url="https://example.invalid/v1", api_key_env="SPECLOCO_TEST_KEY"))
    with pytest.raises(LLMAuthError, match="SPECLOCO_TEST_KEY is not set"):
        client.complete(ChatRequest(MSG))


def test_key_is_sent(client_factory, fake_server, monkeypatch):
    monkeypatch.setenv("SPECLOCO_TEST_KEY", "sk-test-123")
    fake_server.push("x")
    client_factory(api_key_env="SPECLOCO_TEST_KEY").complete(ChatRequest(MSG))
    assert fake_server.chat_requests[0]["_auth"] == "Bearer sk-test-123"


def test_unreachable_server(tmp_path):
    import socket

    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()  # nothing listens there now
    client = ChatClient(ClientConfig(model="m", base_url=f"http://127.0.0.1:{port}/v1", timeout_s=1.0, max_retries=1))
    with pytest.raises(LLMConnectionError, match="cannot reach .* after 2 tries"):
        client.complete(ChatRequest(MSG))


def test_cache_replay_with_server_stopped(client_factory, fake_server, tmp_path):
    fake_server.push("cached answer")
    client = client_factory()
    first = client.complete(ChatRequest(MSG, temperature=0.0))
    fake_server.stop()
    again = client_factory()  # a new client, same cache folder
    second = again.complete(ChatRequest(MSG, temperature=0.0))
    assert second.cached and second.text == first.text and again.network_calls == 0
    # a different sampling parameter is a different key: offline fails clearly
    offline = client_factory(offline=True)
    with pytest.raises(LLMCacheMissError, match="--offline"):
        offline.complete(ChatRequest(MSG, temperature=0.7))
    assert offline.complete(ChatRequest(MSG, temperature=0.0)).text == "cached answer"


def test_cache_key_covers_request(tmp_path):
    cfg = ClientConfig(model="m")
    base = ChatRequest(MSG, temperature=0.1, seed=1)
    keys = {
        request_key(base.payload(cfg)),
        request_key(ChatRequest(MSG, temperature=0.2, seed=1).payload(cfg)),
        request_key(ChatRequest(MSG, temperature=0.1, seed=2).payload(cfg)),
        request_key(ChatRequest(MSG, temperature=0.1, seed=1, sample=1).payload(cfg)),
        request_key(base.payload(ClientConfig(model="m2"))),
        request_key(ChatRequest(MSG, temperature=0.1, seed=1, schema={"type": "object"}).payload(cfg)),
    }
    assert len(keys) == 6
    assert request_key(base.payload(cfg)) == request_key(ChatRequest(MSG, temperature=0.1, seed=1).payload(cfg))
    cache = ResponseCache(tmp_path)
    k = request_key(base.payload(cfg))
    cache.path_for(k).parent.mkdir(parents=True)
    cache.path_for(k).write_text("{corrupt")
    from specloco.llm.cache import LLMCacheError

    with pytest.raises(LLMCacheError, match=str(cache.path_for(k))):  # a typed error naming the file, not a crash
        cache.get(k)


def test_bad_body_and_refusal(client_factory, fake_server):
    from specloco.llm.errors import LLMResponseError

    body = completion_body("")
    body["choices"][0]["message"] = {"role": "assistant", "content": None, "refusal": "I can't help with that"}
    fake_server.push(Planned(body=body))
    with pytest.raises(LLMResponseError, match="refused"):
        client_factory().complete(ChatRequest(MSG))


def test_config_errors():
    with pytest.raises(LLMConfigError):
        ClientConfig(model="")
    with pytest.raises(LLMConfigError, match="provider"):
        ClientConfig(model="m", provider="nope")
    assert guess_provider("gpt-5.5").name == "openai"
    assert guess_provider("qwen3.6-plus").name == "dashscope"
    assert guess_provider("qwen/qwen3-235b").name == "openrouter"
    assert ClientConfig(model="qwen3:8b", provider="ollama").resolved_base_url == "http://localhost:11434/v1"
