"""The LLM layer: prompts from the grammar and the signal registry, one OpenAI-compatible client
(GPT through OpenAI, Qwen through DashScope / vLLM / Ollama / OpenRouter), validate-and-repair spec
proposal, a content-addressed response cache, the importer of recorded LLM outputs, and Text2Reward
code generation.

Public API (import from the submodules; this package imports nothing heavy)::

    from specloco.llm.client import ClientConfig, ChatClient, ChatRequest, PROVIDERS
    from specloco.llm.cache import ResponseCache
    from specloco.llm.prompts import spec_prompt, reward_prompt
    from specloco.llm.propose import ProposeConfig, propose_spec_set, write_proposal
    from specloco.llm.importers import import_llm_output, write_import
    from specloco.llm.reward_gen import generate_reward_code, write_reward_code
    from specloco.llm.aliases import lookup_alias, alias_table_markdown
"""

from specloco.llm.errors import (
    ImportFormatError,
    LLMAuthError,
    LLMCacheMissError,
    LLMConfigError,
    LLMConnectionError,
    LLMError,
    LLMResponseError,
    LLMServerError,
    LLMTimeoutError,
    SpecGenerationError,
)

__all__ = [
    "ImportFormatError", "LLMAuthError", "LLMCacheMissError", "LLMConfigError", "LLMConnectionError", "LLMError",
    "LLMResponseError", "LLMServerError", "LLMTimeoutError", "SpecGenerationError",
]
