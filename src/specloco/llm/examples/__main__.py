"""``python -m specloco.llm.examples [NAME] [--out DIR]``: copy an example LLM answer (written by us,
not by a model) into DIR, default the current folder."""

from __future__ import annotations

import argparse

from specloco.llm.examples import NAMES, copy_example


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m specloco.llm.examples", description=__doc__.splitlines()[0])
    p.add_argument("name", nargs="?", default=NAMES[0], choices=NAMES)
    p.add_argument("--out", default=".", help="folder to copy it into (default: the current folder)")
    args = p.parse_args(argv)
    path = copy_example(args.name, args.out)
    print(f"wrote {path} (an example answer written by the specloco developers, not a model's output)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
