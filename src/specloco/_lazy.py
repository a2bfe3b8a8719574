"""Lazy package exports: a package ``__init__`` that names its public API without importing it.

Importing a package runs its ``__init__``, so a package whose ``__init__`` imported its JAX, MJX or
numpy modules made every submodule heavy to import, the stage ``cli`` modules among them (and with
them ``specloco --help``). Such a package lists its names here instead; each loads on first use.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterable, Mapping
from typing import Any


def lazy_exports(package: str, exports: Mapping[str, Iterable[str]], also: Iterable[str] = ()
                 ) -> tuple[list[str], Callable[[str], Any], Callable[[], list[str]]]:
    """``__all__``, ``__getattr__`` and ``__dir__`` of ``package``.

    Args:
      package: the package's ``__name__``.
      exports: submodule (absolute name) -> the names it provides.
      also: public names the package defines itself.

    ``__getattr__`` also imports a submodule of the package named by the attribute (``pkg.sub``
    without ``import pkg.sub``, as an eager ``__init__`` allowed).
    """
    where = {name: module for module, names in exports.items() for name in names}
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
