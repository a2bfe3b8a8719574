"""One rule set for config overrides: a plain value (from YAML, JSON or a command line) checked
against, and converted to, the type of the config field it replaces (:func:`coerce`), and the one
dotted-key override of a frozen config dataclass (:func:`override`).

Used for the training config's fields (:mod:`specloco.train.config`), the env config's dotted keys
(:func:`specloco.env.config.override_config`) and a reward's dotted-key options
(:mod:`specloco.rewards.registry`).
"""

from __future__ import annotations

import dataclasses
import functools
import types
import typing
from collections.abc import Mapping
from typing import Any, Literal, Union, get_args, get_origin

_UNIONS = (Union, types.UnionType)
_SCALARS = (bool, int, float, str)  # bool first: a bool is an int too


class _Mismatch(Exception):
    def __init__(self, expected: str, value: Any) -> None:
        super().__init__(expected)
        self.expected, self.value = expected, value


def coerce(value: Any, kind: Any, what: str, *, error: type[Exception]) -> Any:
    """``value`` as the type ``kind``.

    Args:
      value: the override value.
      kind: a type annotation: ``bool``; ``int`` (an integral float becomes an int); ``float`` (an int
        becomes a float); ``str``; ``Literal[...]``; ``tuple[X, ...]`` or ``tuple[X, Y]`` (from a list,
        item by item); ``Mapping[...]`` (copied to a dict); a union such as ``int | None`` or
        ``str | int`` (its first member that takes the value); ``Any`` (taken as it is).
      what: names the value in the message, e.g. ``"training config: field 'seed'"``.
      error: the typed error to raise.

    Raises:
      error: "``what`` expects <kind>, got <value>", or "``what`` may not be null".
    """
    if value is None and not (kind is Any or type(None) in get_args(kind)):
        raise error(f"{what} may not be null")
    try:
        return _fit(value, kind)
    except _Mismatch as m:
        raise error(f"{what} expects {m.expected}, got {m.value!r}") from None


def override(config: Any, overrides: Mapping[str, Any], *, error: type[Exception], where: str = "config",
             noun: str = "config key") -> Any:
    """``config`` (a frozen dataclass) with dotted-key ``overrides`` applied in order (not validated).

    ``"a"`` replaces field ``a``; ``"a.b"`` field ``b`` of the section ``a`` (a nested dataclass) or,
    when ``a`` is a mapping, its existing entry ``b``. A field's value is checked against and converted
    to its annotated type, a mapping entry's to the kind of the value it replaces (:func:`coerce`).

    Args:
      config: the config dataclass instance.
      overrides: dotted key -> plain value.
      error: the typed error to raise.
      where: names the config in messages, e.g. ``"reward 'stl:human-mg'"``.
      noun: what a key is called in messages, e.g. ``"reward option"``.

    Raises:
      error: an unknown key (naming the valid ones), a section given a value, or a value of the wrong
        type (naming the key and the value).
    """
    for key, value in overrides.items():
        config = _override_one(config, str(key), value, error, where, noun)
    return config


def _override_one(config: Any, key: str, value: Any, error: type[Exception], where: str, noun: str) -> Any:
    parts = key.split(".")
    chain = [config]  # the dataclasses from the config down to the one holding the replaced field
    for i, p in enumerate(parts):
        node = chain[-1]
        names = [f.name for f in dataclasses.fields(node)]
        if p not in names:
            section = ".".join(parts[:i]) or "the config"
            raise error(f"{where}: unknown {noun} {key!r}: {section} has no {p!r}; valid: {', '.join(names)}")
        current = getattr(node, p)
        if i == len(parts) - 1:
            if dataclasses.is_dataclass(current):
                raise error(f"{where}: {noun} {key!r} is a section; override its fields, e.g. {key}.<field>")
            new = coerce(value, _hints(type(node))[p], f"{noun} {key}", error=error)
            break
        if dataclasses.is_dataclass(current):
            chain.append(current)
            continue
        if isinstance(current, Mapping) and i == len(parts) - 2:
            sub = parts[-1]
            if sub not in current:
                raise error(f"{where}: {noun} {key!r}: {sub!r} is not one of {', '.join(current)}")
            new = {**current, sub: coerce(value, kind_of(current[sub]), f"{noun} {key}", error=error)}
            break
        raise error(f"{where}: {noun} {'.'.join(parts[: i + 1])!r} is not a section or a mapping, so {key!r} "
                    "has no meaning")
    for node, p in zip(reversed(chain), reversed(parts[: len(chain)])):
        new = dataclasses.replace(node, **{p: new})
    return new


@functools.cache
def _hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def kind_of(example: Any) -> Any:
    """The kind (for :func:`coerce`) of a value that replaces ``example``: its scalar type, a tuple's
    item by item; ``Any`` for None, mappings and other objects."""
    if isinstance(example, tuple):
        return tuple[tuple(kind_of(x) for x in example)] if example else tuple
    return next((t for t in _SCALARS if isinstance(example, t)), Any)


def _fit(value: Any, kind: Any) -> Any:
    origin, args = get_origin(kind), get_args(kind)
    if kind is Any:
        return value
    if origin in _UNIONS:
        if value is None and type(None) in args:
            return None
        members = [k for k in args if k is not type(None)]
        for k in members:
            try:
                return _fit(value, k)
            except _Mismatch:
                pass
        raise _Mismatch(" or ".join(_describe(k) for k in members), value)
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if kind is bool and isinstance(value, bool) or kind is str and isinstance(value, str):
        return value
    if kind is int and number and float(value).is_integer():
        return int(value)
    if kind is float and number:
        return float(value)
    if origin is Literal and value in args:
        return value
    if (kind is tuple or origin is tuple) and isinstance(value, (list, tuple)):
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_fit(v, args[0]) for v in value)
        if not args:
            return tuple(value)
        if len(value) == len(args):
            return tuple(_fit(v, k) for v, k in zip(value, args))
    if (kind is Mapping or origin is Mapping) and isinstance(value, Mapping):
        return dict(value)
    raise _Mismatch(_describe(kind), value)


def _describe(kind: Any) -> str:
    origin, args = get_origin(kind), get_args(kind)
    if origin is Literal:
        return "one of " + ", ".join(repr(a) for a in args)
    if kind is tuple or origin is tuple:
        return f"a list of {len(args)} values" if args and args[-1] is not Ellipsis else "a list"
    if kind is Mapping or origin is Mapping:
        return "a mapping"
    return {bool: "true/false", int: "an integer", float: "a number", str: "text"}.get(kind, str(kind))
