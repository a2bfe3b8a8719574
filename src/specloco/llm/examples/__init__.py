"""Example LLM answers that ship with specloco, for the README's tour.

``example-answer-mg.json`` is an answer **we wrote** in the recorded format ``specloco llm import``
reads (the paper's nested JSON: shared specifications, then one template per gait). It is not the
paper's recorded output and not the output of any model; it exists so that the first step of the
tour has a file to import. ``python -m specloco.llm.examples`` copies it into the current folder.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

NAMES = ("example-answer-mg.json",)


def example_path(name: str = NAMES[0]) -> Path:
    """The installed file of an example answer."""
    if name not in NAMES:
        raise KeyError(f"unknown example {name!r}; known: {', '.join(NAMES)}")
    return Path(str(resources.files(__name__) / name))


def copy_example(name: str = NAMES[0], out_dir: str | Path = ".") -> Path:
    """Copy an example answer into ``out_dir`` (created if missing); returns the written path."""
    out = Path(out_dir) / name
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_bytes(example_path(name).read_bytes())
    return out
