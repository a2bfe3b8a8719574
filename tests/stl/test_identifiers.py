"""Signals vs parameters in a formula, and the edit distance that spots a misspelled signal."""

from __future__ import annotations

import pytest

from specloco.catalog import SIGNALS
from specloco.stl.identifiers import Identifiers, classify, edit_distance, misspelling_note, near_signals
from specloco.stl.parse import parse_formula
from specloco.stl.specset import load_spec_set


@pytest.mark.parametrize("a, b, d", [
    ("", "", 0), ("vx", "vx", 0), ("vxx", "vx", 1), ("vx", "vxx", 1), ("pich", "pitch", 1),
    ("ptich", "pitch", 2), ("kitten", "sitting", 3), ("", "abc", 3), ("eps_vx", "vx", 4),
])
def test_edit_distance(a, b, d):
    assert edit_distance(a, b) == d == edit_distance(b, a)


def test_classify_splits_signals_parameters_and_windows():
    f = parse_formula("G[0,H](abs(vxx - vx_cmd) <= eps_vx) and F[0,h](roll <= roll_max)")
    assert classify(f, SIGNALS) == Identifiers(signals=("roll", "vx_cmd"), parameters=("eps_vx", "roll_max", "vxx"),
                                               windows=("H", "h"))


@pytest.mark.parametrize("name, near", [
    ("vxx", ("vx",)),                       # only the nearest: wx is two edits away
    ("v_x", ("vx",)),
    ("duty_factr", ("duty_factor",)),
    ("contact_f", ("contact_fl", "contact_fr")),
    ("vx", ()),                             # a signal is not near itself
    ("eps_vx", ()), ("roll_max", ()), ("H", ()), ("k", ()), ("a1", ()),
])
def test_near_signals(name, near):
    assert near_signals(name, SIGNALS) == near


def test_misspelling_note():
    assert misspelling_note("vxx", SIGNALS) == "vxx: not a signal; did you mean vx?"
    assert misspelling_note("contact_f", SIGNALS) == "contact_f: not a signal; did you mean contact_fl or contact_fr?"
    assert misspelling_note("eps_vx", SIGNALS) is None


@pytest.mark.parametrize("name", ["human-mg", "human-ga", "paper-gpt55-mg", "paper-qwen36-mg-fitted"])
def test_no_bundled_parameter_looks_like_a_signal(name):
    spec_set = load_spec_set(name)
    assert [p for s in spec_set.specs for p in s.params if near_signals(p, SIGNALS)] == []
