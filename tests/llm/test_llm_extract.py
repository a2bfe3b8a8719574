"""JSON and code extraction from free-form model answers."""

from __future__ import annotations

import pytest

from specloco.llm.errors import LLMResponseError
from specloco.llm.extract import extract_code, extract_json


@pytest.mark.parametrize(
    "text",
    [
        '{"specs": [{"name": "a"}]}',
        'Sure:\n```json\n{"specs": [{"name": "a"}]}\n```',
        '```\n{\n  "specs": [{"name": "a",},],  // trailing commas and a comment\n}\n```',
        "{'specs': [{'name': 'a'}]}",  # a Python dict literal
        "<think>maybe {broken</think>The answer: {\"specs\": [{\"name\": \"a\"}]} -- done",
        "\u201c\u201d {\u201cspecs\u201d: [{\u201cname\u201d: \u201ca\u201d}]}",  # smart quotes
        '[{"name": "a", "formula": "x"}]',
    ],
    ids=["plain", "fenced", "lenient", "python", "think", "smart-quotes", "bare-list"],
)
def test_extract_json(text):
    assert extract_json(text)["specs"][0]["name"] == "a"


@pytest.mark.parametrize("text", ["", "   ", "<think>still thinking", "no braces at all", "{not: json: at all"])
def test_extract_json_failures(text):
    with pytest.raises(LLMResponseError):
        extract_json(text)


def test_extract_code():
    answer = "Here:\n```text\nnotes\n```\n```python\ndef helper(x):\n    return x\n```\n```py\ndef compute_dense_reward(ctx):\n    return ctx.vx\n```"
    assert extract_code(answer).startswith("def compute_dense_reward")
    assert extract_code("def compute_dense_reward(ctx):\n    return 0.0").startswith("def compute_dense_reward")
    with pytest.raises(LLMResponseError):
        extract_code("")
