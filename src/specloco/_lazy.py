"""Lazy package exports: a package ``__init__`` that names its public API without importing it.

Importing a package runs its ``__init__``, so a package whose ``__init__`` imported its JAX, MJX or
numpy modules made every submodule heavy to import, the stage ``cli`` modules among them (and with
them ``specloco --help``). Such a package imports its public names under ``if TYPE_CHECKING:``, which
type checkers and the API docs read as usual, and :func:`lazy_exports` turns those imports into
names loaded on first use.
"""

from __future__ import annotations

import ast
import importlib
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any


def lazy_exports(package: str, init_file: str, also: Iterable[str] = ()
                 ) -> tuple[list[str], Callable[[str], Any], Callable[[], list[str]]]:
    """``__all__``, ``__getattr__`` and ``__dir__`` of a package.

    Args:
      package: the package's ``__name__``.
      init_file: its ``__init__.py`` (``__file__``), whose ``if TYPE_CHECKING:`` block's
        ``from MODULE import NAME, ...`` statements are the exports (read, not run).
      also: public names the package defines itself.

    ``__getattr__`` also imports a submodule of the package named by the attribute (``pkg.sub``
    without ``import pkg.sub``, as an eager ``__init__`` allowed).
    """
    where = _type_checking_imports(init_file)
    public = [*also, *where]

    def __getattr__(name: str) -> Any:
        module = where.get(name)
        if module is not None:
            return getattr(importlib.import_module(module), name)
        if name.startswith("__"):
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        try:
            return importlib.import_module(f"{package}.{name}")
        except ModuleNotFoundError as err:
            if err.name != f"{package}.{name}":
                raise
            raise AttributeError(f"module {package!r} has no attribute {name!r}") from None

    def __dir__() -> list[str]:
        return sorted(public)

    return public, __getattr__, __dir__


def _type_checking_imports(init_file: str) -> dict[str, str]:
    """name -> absolute module of the ``from MODULE import NAME`` statements under the file's
    top-level ``if TYPE_CHECKING:``."""
    tree = ast.parse(Path(init_file).read_text(encoding="utf-8"), filename=init_file)
    out: dict[str, str] = {}
    for node in tree.body:
        if isinstance(node, ast.If) and isinstance(node.test, ast.Name) and node.test.id == "TYPE_CHECKING":
            for stmt in node.body:
                if isinstance(stmt, ast.ImportFrom) and stmt.module and not stmt.level:
                    out.update({a.asname or a.name: stmt.module for a in stmt.names})
    if not out:
        raise ImportError(f"{init_file}: no 'from MODULE import NAME' under 'if TYPE_CHECKING:' to export")
    return out
