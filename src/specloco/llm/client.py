"""One OpenAI-compatible chat-completions client for every provider.

The ``openai`` package talks to any server that speaks the chat-completions protocol; only the
``base_url`` and the environment variable holding the key differ:

=============  ==================================================================  ======================
provider       base URL                                                             key variable
=============  ==================================================================  ======================
openai         https://api.openai.com/v1 (GPT models)                               ``OPENAI_API_KEY``
dashscope      https://dashscope-intl.aliyuncs.com/compatible-mode/v1 (Qwen)       ``DASHSCOPE_API_KEY``
vllm           http://localhost:8000/v1 (``vllm serve Qwen/...``)                   ``VLLM_API_KEY`` (opt.)
ollama         http://localhost:11434/v1 (``ollama serve``)                         none
openrouter     https://openrouter.ai/api/v1                                         ``OPENROUTER_API_KEY``
=============  ==================================================================  ======================

Without ``--base-url`` the provider is guessed from the model name (``gpt-*``, ``o1``/``o3``/``o4``
→ openai, ``qwen*`` → dashscope, a name with a ``/`` → openrouter). A server on localhost needs no key.

Retries are the SDK's: 408/409/429/5xx answers, timeouts and refused connections are retried up to
``max_retries`` times, waiting as the server's ``Retry-After`` says or with the SDK's exponential
backoff. Each retry is logged (logger ``specloco.llm.client``) and every failed try is listed in the
error raised when the retries run out; 401/403 fail at once with an auth error. Structured output is
asked for as a JSON schema; a server that rejects that (HTTP 400/422) is asked again for a plain JSON
object, then for free text, and the mode that worked is remembered.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
import logging
import os
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any
from urllib.parse import urlparse

from specloco.llm.cache import ResponseCache, request_key
from specloco.llm.errors import (
    LLMAuthError, LLMCacheMissError, LLMConfigError, LLMConnectionError, LLMError, LLMResponseError, LLMServerError,
    LLMTimeoutError,
)

if TYPE_CHECKING:  # the SDK is imported when a request first reaches the network
    import openai

_LOG = logging.getLogger(__name__)

STRUCTURED_MODES = ("auto", "json_schema", "json_object", "none")


@dataclass(frozen=True)
class Provider:
    """Connection defaults of one OpenAI-compatible service."""

    name: str
    base_url: str
    api_key_env: str | None
    description: str


PROVIDERS: dict[str, Provider] = {
    p.name: p
    for p in (
        Provider("openai", "https://api.openai.com/v1", "OPENAI_API_KEY", "OpenAI (GPT models)"),
        Provider(
            "dashscope",
            "https://dashscope-intl.aliyuncs.com/compatible-mode/v1",
            "DASHSCOPE_API_KEY",
            "Alibaba Cloud Model Studio, OpenAI-compatible mode (Qwen models)",
        ),
        Provider("vllm", "http://localhost:8000/v1", "VLLM_API_KEY", "a local vLLM server (`vllm serve MODEL`)"),
        Provider("ollama", "http://localhost:11434/v1", None, "a local Ollama server (`ollama serve`)"),
        Provider("openrouter", "https://openrouter.ai/api/v1", "OPENROUTER_API_KEY", "OpenRouter (many models)"),
    )
}


def guess_provider(model: str) -> Provider:
    """The provider whose defaults fit ``model`` when no base URL is given."""
    m = model.lower()
    if "/" in m:
        return PROVIDERS["openrouter"]
    if m.startswith("qwen"):
        return PROVIDERS["dashscope"]
    return PROVIDERS["openai"]


def is_local_url(url: str) -> bool:
    host = (urlparse(url).hostname or "").lower()
    return host in {"localhost", "127.0.0.1", "::1", "0.0.0.0"} or host.endswith(".localhost")


@dataclass(frozen=True)
class ClientConfig:
    """How to reach the model.

    Attributes:
        model: model name as the server knows it (``gpt-5.5``, ``qwen3.6-plus``, ``qwen3:8b`` ...).
        provider: a key of :data:`PROVIDERS`; ``None`` guesses from the model name (ignored for the
            URL when ``base_url`` is given, still used for the key variable).
        base_url: the server's ``/v1`` URL; ``None`` takes the provider's.
        api_key_env: environment variable holding the key; ``None`` takes the provider's.
        timeout_s: seconds to wait for one HTTP answer.
        max_retries: extra tries after a 408/409/429/5xx/timeout/connection failure (total tries =
            1 + this), made by the SDK.
        structured: ``auto`` (JSON schema, falling back to JSON object, then free text, when the
            server rejects the format), or one mode forced: ``json_schema``, ``json_object``, ``none``.
        max_tokens: optional completion-token cap sent to the server.
    """

    model: str
    provider: str | None = None
    base_url: str | None = None
    api_key_env: str | None = None
    timeout_s: float = 180.0
    max_retries: int = 4
    structured: str = "auto"
    max_tokens: int | None = None

    def __post_init__(self) -> None:
        if not self.model or not self.model.strip():
            raise LLMConfigError("the model name is empty; pass --model NAME")
        if self.provider is not None and self.provider not in PROVIDERS:
            raise LLMConfigError(f"unknown provider {self.provider!r}; choose one of {', '.join(PROVIDERS)}")
        if self.structured not in STRUCTURED_MODES:
            raise LLMConfigError(f"structured output mode {self.structured!r} is not one of {STRUCTURED_MODES}")
        if self.timeout_s <= 0:
            raise LLMConfigError(f"timeout must be positive, got {self.timeout_s}")
        if self.max_retries < 0:
            raise LLMConfigError(f"max_retries must be >= 0, got {self.max_retries}")

    @property
    def resolved_provider(self) -> Provider:
        return PROVIDERS[self.provider] if self.provider else guess_provider(self.model)

    @property
    def resolved_base_url(self) -> str:
        return (self.base_url or self.resolved_provider.base_url).rstrip("/")

    @property
    def resolved_api_key_env(self) -> str | None:
        return self.api_key_env or self.resolved_provider.api_key_env


@dataclass(frozen=True)
class ChatRequest:
    """One chat-completion request, everything that defines its answer.

    Attributes:
        messages: ``({"role": ..., "content": ...}, ...)``.
        temperature: sampling temperature, ``None`` for the server default.
        seed: sampling seed sent to the server (honoured by OpenAI/vLLM, best effort elsewhere).
        sample: index of an independent sample of the same request (part of the cache key).
        schema: JSON schema of the expected answer for structured output; ``None`` for free text.
        schema_name: the name sent with the schema.
    """

    messages: tuple[dict[str, str], ...]
    temperature: float | None = None
    seed: int | None = None
    sample: int = 0
    schema: dict[str, Any] | None = None
    schema_name: str = "answer"

    def payload(self, config: ClientConfig) -> dict[str, Any]:
        """The JSON-able description used for the cache key and the attempt log."""
        return {
            "model": config.model,
            "messages": [dict(m) for m in self.messages],
            "temperature": self.temperature,
            "seed": self.seed,
            "sample": self.sample,
            "max_tokens": config.max_tokens,
            "structured": config.structured if self.schema is not None else "none",
            "schema_name": self.schema_name if self.schema is not None else None,
            "schema": self.schema,
        }


@dataclass(frozen=True)
class ChatResponse:
    """The model's answer.

    Attributes:
        text: the message content (reasoning blocks included, if the server sends them inline).
        model: the model name the server reports.
        response_id: the server's completion id.
        usage: token counts as the server reports them (may be empty).
        structured_mode: the output format actually used (``json_schema``/``json_object``/``none``).
        finish_reason: ``stop``, ``length`` ...
        cached: True when read from the cache (no network call was made).
        key: the cache key of the request.
        tries: HTTP tries made (0 when cached).
        latency_s: seconds spent on the network (0 when cached).
        created: ISO timestamp of the original answer.
    """

    text: str
    model: str
    response_id: str | None
    usage: dict[str, Any]
    structured_mode: str
    finish_reason: str | None
    cached: bool
    key: str
    tries: int = 0
    latency_s: float = 0.0
    created: str = ""

    def record(self) -> dict[str, Any]:
        d = dataclasses.asdict(self)
        d.pop("cached")
        d.pop("key")
        return d


def _utc_now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def _response_format(mode: str, request: ChatRequest) -> dict[str, Any] | None:
    if mode == "json_schema" and request.schema is not None:
        return {
            "type": "json_schema",
            "json_schema": {"name": request.schema_name, "schema": request.schema, "strict": True},
        }
    if mode == "json_object":
        return {"type": "json_object"}
    return None


def _error_text(err: Any) -> str:
    body = getattr(err, "body", None)
    if isinstance(body, dict):
        inner = body.get("error", body)
        if isinstance(inner, dict) and inner.get("message"):
            return str(inner["message"])
        return str(body)[:300]
    return str(err)[:300]


class ChatClient:
    """Chat completions with caching, bounded retries and structured-output fallback.

    Args:
        config: connection settings.
        cache: where answers are stored and replayed from; ``None`` disables caching.
        offline: never touch the network; a cache miss raises :class:`LLMCacheMissError`.

    ``network_calls`` counts the HTTP tries made so far (retries included).
    """

    def __init__(self, config: ClientConfig, cache: ResponseCache | None = None, *, offline: bool = False):
        self.config = config
        self.cache = cache
        self.offline = offline
        self._sdk: Any = None
        self._mode: str | None = None  # structured mode that worked, remembered across calls
        self._history: list[str] = []  # the failed tries of the request in flight, one line each
        self._tries_before = 0  # tries of that request made before the SDK call in flight
        self.network_calls = 0

    # -- public -------------------------------------------------------------------------------------

    def complete(self, request: ChatRequest) -> ChatResponse:
        """Answer ``request`` from the cache, or from the server (and store it)."""
        payload = request.payload(self.config)
        key = request_key(payload)
        if self.cache is not None:
            record = self.cache.get(key)
            if record is not None:
                r = record["response"]
                return ChatResponse(
                    text=r.get("text", ""),
                    model=r.get("model", self.config.model),
                    response_id=r.get("response_id"),
                    usage=r.get("usage") or {},
                    structured_mode=r.get("structured_mode", "none"),
                    finish_reason=r.get("finish_reason"),
                    cached=True,
                    key=key,
                    created=r.get("created", ""),
                )
        if self.offline:
            where = self.cache.root if self.cache is not None else "(no cache folder)"
            raise LLMCacheMissError(
                f"--offline: no cached answer of model {self.config.model!r} for this request "
                f"(key {key[:16]}…) in {where}; run once without --offline to fill the cache"
            )
        response = self._call_network(request, key)
        if self.cache is not None:
            self.cache.put(
                key,
                {
                    "request": payload,
                    "base_url": self.config.resolved_base_url,
                    "response": response.record(),
                },
            )
        return response

    # -- network ------------------------------------------------------------------------------------

    def _api_key(self) -> str:
        var = self.config.resolved_api_key_env
        value = os.environ.get(var) if var else None
        if value:
            return value
        if is_local_url(self.config.resolved_base_url) or var is None:
            return "not-needed"  # local servers (vLLM, Ollama) accept any key
        raise LLMAuthError(
            f"environment variable {var} is not set; export your API key for "
            f"{self.config.resolved_base_url} there, or name another variable with --api-key-env"
        )

    def _client(self) -> Any:
        if self._sdk is None:
            import openai  # heavy HTTP stack, imported lazily: offline replay and prompts need none

            self._sdk = openai.OpenAI(
                api_key=self._api_key(),
                base_url=self.config.resolved_base_url,
                timeout=self.config.timeout_s,
                max_retries=self.config.max_retries,
                on_retry=self._on_retry,
            )
        return self._sdk

    def _on_retry(self, event: openai.RetryEvent) -> None:
        """The SDK is about to retry: record the failed try and log the wait."""
        what = {"http": f"HTTP {event.status_code}", "timeout": f"no answer within {self.config.timeout_s:g} s"}
        line = f"try {self._tries_before + event.attempt}: {what.get(event.reason, 'connection failed')}"
        self._history.append(line)
        _LOG.info("%s: %s; retrying in %.2f s", self.config.resolved_base_url, line, event.planned_delay)

    def _modes(self, request: ChatRequest) -> list[str]:
        if request.schema is None:
            return ["none"]
        if self._mode is not None:
            return [self._mode]
        if self.config.structured == "auto":
            return ["json_schema", "json_object", "none"]
        return [self.config.structured]

    def _arguments(self, request: ChatRequest, mode: str) -> dict[str, Any]:
        cfg = self.config
        kwargs: dict[str, Any] = {"model": cfg.model, "messages": [dict(m) for m in request.messages]}
        if request.temperature is not None:
            kwargs["temperature"] = request.temperature
        if request.seed is not None:
            kwargs["seed"] = request.seed
        if cfg.max_tokens is not None:
            kwargs["max_tokens"] = cfg.max_tokens
        fmt = _response_format(mode, request)
        if fmt is not None:
            kwargs["response_format"] = fmt
        return kwargs

    def _call_network(self, request: ChatRequest, key: str) -> ChatResponse:
        import openai  # heavy HTTP stack, imported lazily (see _client)

        client = self._client()
        modes = self._modes(request)
        self._history = []
        tries = 0
        t0 = time.monotonic()
        i = 0
        while True:
            mode = modes[i]
            self._tries_before = tries
            logged = len(self._history)
            kwargs = self._arguments(request, mode)
            try:
                completion = client.chat.completions.create(**kwargs)
            except openai.APIError as err:
                tries += self._made(logged)
                rejected_format = isinstance(err, (openai.BadRequestError, openai.UnprocessableEntityError))
                if not (rejected_format and "response_format" in kwargs and i + 1 < len(modes)):
                    raise self._error(err, tries) from None
                # the server does not take this output format: ask again without it
                self._history.append(f"try {tries}: HTTP {err.status_code} with response_format={mode}; falling back")
                i += 1
                continue
            self._mode = mode
            return self._to_response(completion, mode, key, tries + self._made(logged), time.monotonic() - t0)

    def _made(self, logged: int) -> int:
        """HTTP tries of the SDK call that began with ``logged`` lines in the history: one per retry
        it logged since, plus its last."""
        n = len(self._history) - logged + 1
        self.network_calls += n
        return n

    def _error(self, err: openai.APIError, tries: int) -> LLMError:
        """The typed error for the SDK's last exception; the failed tries are listed in its message."""
        import openai  # heavy HTTP stack, imported lazily (see _client)

        cfg = self.config
        url = cfg.resolved_base_url
        if isinstance(err, (openai.AuthenticationError, openai.PermissionDeniedError)):
            return LLMAuthError(
                f"{url} rejected the API key (HTTP {err.status_code}) from "
                f"${cfg.resolved_api_key_env or '(none)'}: {_error_text(err)}"
            )
        if isinstance(err, openai.NotFoundError):
            return LLMServerError(
                f"{url} answered 404 for model {cfg.model!r}: {_error_text(err)} "
                "(check the model name and that the base URL ends in /v1)",
                status=404,
            )
        if isinstance(err, openai.APIStatusError) and not (err.status_code >= 500 or err.status_code in (408, 409, 429)):
            return LLMServerError(
                f"{url} refused the request (HTTP {err.status_code}): {_error_text(err)}", status=err.status_code
            )
        if isinstance(err, openai.APITimeoutError):
            last = f"no answer within {cfg.timeout_s:g} s"
        elif isinstance(err, openai.APIConnectionError):
            cause = err.__cause__ or err
            last = f"connection failed: {type(cause).__name__}: {cause}"
        elif isinstance(err, openai.APIStatusError):
            limited = " (rate limited)" if err.status_code == 429 else ""
            last = f"HTTP {err.status_code}{limited}: {_error_text(err)}"
        else:  # malformed answer body and the like
            return LLMResponseError(f"{url} sent an answer that is not a chat completion: {err}")
        self._history.append(f"try {tries}: {last}")
        n = sum(1 for f in self._history if "falling back" not in f)
        history = "; ".join(self._history[-6:])
        if isinstance(err, openai.APITimeoutError):
            return LLMTimeoutError(f"{url} did not answer within {cfg.timeout_s:g} s on any of {n} tries ({history})")
        if isinstance(err, openai.APIConnectionError):
            return LLMConnectionError(
                f"cannot reach {url} after {n} tries ({history}); is the server running and the URL right?"
            )
        return LLMServerError(f"{url} kept failing, gave up after {n} tries ({history})", status=err.status_code)

    def _to_response(self, completion: Any, mode: str, key: str, tries: int, latency: float) -> ChatResponse:
        choices = getattr(completion, "choices", None) or []
        if not choices:
            raise LLMResponseError(f"{self.config.resolved_base_url} answered with no choices")
        message = choices[0].message
        text = getattr(message, "content", None)
        refusal = getattr(message, "refusal", None)
        if not text:
            if refusal:
                raise LLMResponseError(f"the model refused: {refusal}")
            # Some servers put the whole answer into a separate reasoning field.
            extra = getattr(message, "model_extra", None) or {}
            text = extra.get("reasoning_content") or extra.get("reasoning") or ""
        usage_obj = getattr(completion, "usage", None)
        usage = usage_obj.model_dump(exclude_none=True) if usage_obj is not None else {}
        return ChatResponse(
            text=text or "",
            model=getattr(completion, "model", None) or self.config.model,
            response_id=getattr(completion, "id", None),
            usage=usage,
            structured_mode=mode,
            finish_reason=getattr(choices[0], "finish_reason", None),
            cached=False,
            key=key,
            tries=tries,
            latency_s=round(latency, 4),
            created=_utc_now(),
        )


__all__ = [
    "PROVIDERS",
    "STRUCTURED_MODES",
    "ChatClient",
    "ChatRequest",
    "ChatResponse",
    "ClientConfig",
    "Provider",
    "guess_provider",
    "is_local_url",
]
