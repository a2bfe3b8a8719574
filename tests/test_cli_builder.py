"""The CLI plumbing: flags from a config dataclass, KEY=VALUE pairs, override coercion (no JAX work)."""

from __future__ import annotations

import argparse
import dataclasses
import re
from collections.abc import Mapping
from typing import Any, Literal

import pytest

from specloco._cli import ConfigFlags, Flag, parse_pairs, yaml_value
from specloco._overrides import coerce, kind_of, override
from specloco.errors import SpeclocoError
from specloco.vocab import parse_signal_window


class _Bad(SpeclocoError):
    pass


@dataclasses.dataclass(frozen=True)
class _Config:
    out: str
    steps: int = 500
    noise: float | None = None
    name: str = "run"
    dr: bool = False
    video: bool = True
    speeds: tuple[float, ...] = (0.5, 1.0)
    mode: Literal["fast", "slow"] = "fast"
    window: str | int = "fixed"
    notes: tuple[str, ...] = ()
    bands: Mapping[str, Any] = dataclasses.field(default_factory=dict)


_FLAGS = ConfigFlags(_Config, {
    "out": "output",
    "steps": Flag("control steps", flag="--n"),
    "noise": "noise level",
    "name": "",
    "dr": "randomise",
    "video": "no videos",
    "speeds": "speeds",
    "mode": "mode",
    "window": Flag("window", parse=parse_signal_window),
    "notes": Flag("a note", flag="--note", repeat=True),
    "bands": Flag("bands", flag="--band", repeat=True, parse=lambda items: parse_pairs(items, "--band", error=_Bad)),
}, error=_Bad)


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="t")
    _FLAGS.add_to(p)
    return p


def test_flags_come_from_the_fields():
    p = _parser()
    options = {a.dest: a for a in p._actions}  # noqa: SLF001
    assert options["steps"].option_strings == ["--n"] and options["steps"].type is int
    assert options["noise"].type is float and options["out"].required
    assert options["dr"].option_strings == ["--dr"] and options["video"].option_strings == ["--no-video"]
    assert options["mode"].choices == ("fast", "slow")
    assert options["notes"].option_strings == ["--note"]
    assert all(a.default is None for a in p._actions if a.dest in _FLAGS.flags)  # noqa: SLF001


def test_help_shows_the_dataclass_defaults():
    text = _parser().format_help()
    assert "control steps (default 500)" in text and "speeds (default 0.5,1)" in text
    assert "default run" in text and "mode (default fast)" in text
    assert "noise level\n" in text  # None: no default shown


def test_values_are_only_the_given_fields_converted():
    args = _parser().parse_args(["--out", "o", "--n", "7", "--speeds", "0.3, 2", "--no-video", "--window", "14",
                                 "--note", "a", "--note", "b", "--band", "x=1"])
    assert _FLAGS.values(args) == {"out": "o", "steps": 7, "speeds": (0.3, 2.0), "video": False, "window": 14,
                                   "notes": ("a", "b"), "bands": {"x": "1"}}
    cfg = _Config(**_FLAGS.values(_parser().parse_args(["--out", "o"])))
    assert cfg == _Config(out="o")


def test_bad_values_exit_2_or_raise_the_typed_error(capsys):
    with pytest.raises(SystemExit) as exc:
        _parser().parse_args(["--out", "o", "--n", "many"])
    assert exc.value.code == 2 and "invalid int value" in capsys.readouterr().err
    with pytest.raises(_Bad, match=r"--speeds: 'x' is not a number"):
        _FLAGS.values(_parser().parse_args(["--out", "o", "--speeds", "1,x"]))
    with pytest.raises(_Bad, match="give at least one value"):
        _FLAGS.values(_parser().parse_args(["--out", "o", "--speeds", ","]))
    with pytest.raises(_Bad, match="--band expects KEY=VALUE, got 'x'"):
        _FLAGS.values(_parser().parse_args(["--out", "o", "--band", "x"]))


def test_presets_show_their_defaults():
    flags = ConfigFlags(_Config, {"steps": "steps", "name": "name"},
                        presets={"small": _Config(out="a", steps=5), "big": _Config(out="a", steps=50)})
    p = argparse.ArgumentParser()
    flags.add_to(p)
    text = " ".join(p.format_help().split())
    assert "steps (default: small 5, big 50)" in text and "name (default run)" in text


def test_a_field_the_builder_cannot_read_needs_a_parser():
    with pytest.raises(TypeError, match="needs Flag"):
        ConfigFlags(_Config, {"bands": "bands"}).add_to(argparse.ArgumentParser())


def test_parse_pairs_and_yaml_values():
    assert parse_pairs([" a =1e-4", "b.c=[1, 2]", "d=x: y: z"], "--set", error=_Bad, value=yaml_value) == \
        {"a": 1e-4, "b.c": [1, 2], "d": "x: y: z"}
    for bad in ("novalue", "=3"):
        with pytest.raises(_Bad, match="--set expects KEY=VALUE"):
            parse_pairs([bad], "--set", error=_Bad)
    with pytest.raises(_Bad, match="--param expects NAME=NUMBER, got 'e=x'"):
        parse_pairs(["e=x"], "--param", error=_Bad, what="NAME=NUMBER", value=float)


@pytest.mark.parametrize("value, kind, out", [
    (2.0, int, 2), (3, float, 3.0), ([1, 2.0], tuple[float, float], (1.0, 2.0)), ([64, 64.0], tuple[int, ...], (64, 64)),
    (None, int | None, None), (14, str | int, 14), ("tied", str | int, "tied"), ({"a": 1}, Mapping[str, Any], {"a": 1}),
    ("slow", Literal["fast", "slow"], "slow"), (object, Any, object),
])
def test_coerce_converts(value, kind, out):
    assert coerce(value, kind, "x", error=_Bad) == out


@pytest.mark.parametrize("value, kind, message", [
    (1, bool, "x expects true/false, got 1"), (True, int, "x expects an integer, got True"),
    (2.5, int, "x expects an integer, got 2.5"), ("fast", float, "x expects a number, got 'fast'"),
    (None, int, "x may not be null"), ([1], tuple[float, float], "x expects a list of 2 values"),
    (["a"], tuple[int, ...], "x expects an integer, got 'a'"), (True, str | int, "x expects text or an integer"),
    (3, Mapping[str, Any], "x expects a mapping"), ("fast", Literal["slow"], "x expects one of 'slow'"),
])
def test_coerce_names_the_value(value, kind, message):
    with pytest.raises(_Bad, match=message.replace("[", r"\[")):
        coerce(value, kind, "x", error=_Bad)


def test_kind_of_follows_the_value_it_replaces():
    assert kind_of(True) is bool and kind_of(2) is int and kind_of("a") is str
    assert kind_of((1.0, 2)) == tuple[float, int] and kind_of(None) is Any and kind_of({"a": 1}) is Any


def test_parse_signal_window():
    assert parse_signal_window("14") == 14 and parse_signal_window("tied") == "tied"


def test_every_stage_registers_its_commands():
    from specloco.cli import build_parser

    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))  # noqa: SLF001
    assert {"stl", "env", "llm", "generate", "refine", "generate-reward", "reward", "collect", "data", "fit", "filter",
            "train", "distill",
            "evaluate", "report", "audit", "run", "campaign"} == set(sub.choices)


@dataclasses.dataclass(frozen=True)
class _Inner:
    rate: float = 1.0
    limits: tuple[float, ...] = (0.0,)


@dataclasses.dataclass(frozen=True)
class _Outer:
    inner: _Inner = _Inner()
    weights: Mapping[str, float] = dataclasses.field(default_factory=lambda: {"a": 1.0})
    name: str = "x"


def test_dotted_key_override_of_sections_fields_and_mapping_entries():
    Outer, Inner = _Outer, _Inner
    got = override(Outer(), {"inner.rate": 2, "inner.limits": [1, 2], "weights.a": 3, "name": "y"}, error=_Bad)
    assert got == Outer(Inner(2.0, (1.0, 2.0)), {"a": 3.0}, "y") and isinstance(got.inner.rate, float)
    for over, message in [({"inner.rat": 1}, "unknown config key 'inner.rat': inner has no 'rat'; valid: rate"),
                          ({"inner": 1}, "'inner' is a section"), ({"weights.b": 1}, "'b' is not one of a"),
                          ({"inner.rate": "fast"}, "config key inner.rate expects a number, got 'fast'"),
                          ({"name.x": 1}, "'name' is not a section or a mapping")]:
        with pytest.raises(_Bad, match=re.escape(message)):
            override(Outer(), over, error=_Bad)
