"""The domain vocabulary (:mod:`specloco.vocab`): the setting normaliser, the regime bands, and a scan
of the package source that fails when a term is defined again outside vocab.py."""

from __future__ import annotations

import ast
import math
import re
from pathlib import Path

import pytest

from specloco import vocab
from specloco.errors import SpeclocoError
from specloco.vocab import SettingError

_PACKAGE = Path(vocab.__file__).resolve().parent
_VOCAB = Path(vocab.__file__).resolve()
# LLM-written reward code (and its bundled examples) may import nothing, so it states the bands itself.
_EXEMPT = (_PACKAGE / "rewards" / "examples",)


@pytest.mark.parametrize("value, expected", [
    ("ga", "ga"), ("gait_agnostic", "ga"), ("gait-agnostic", "ga"), ("GA", "ga"), (" Gait_Agnostic ", "ga"),
    ("mg", "mg"), ("gait_aware", "mg"), ("gait-aware", "mg"), ("multi_gait", "mg"), ("Multi-Gait", "mg"),
    ("MG", "mg"),
])
def test_normalize_setting_aliases(value, expected):
    assert vocab.normalize_setting(value) == expected
    assert expected in vocab.SETTINGS
    assert vocab.ENV_SETTING_NAMES[expected] in ("gait_agnostic", "gait_aware")
    assert vocab.normalize_setting(vocab.ENV_SETTING_NAMES[expected]) == expected


@pytest.mark.parametrize("value", ["both", "", "gait", "m g", None, 3])
def test_normalize_setting_error_names_the_value(value):
    with pytest.raises(vocab.SettingError, match=re.escape(f"unknown setting {value!r}")):
        vocab.normalize_setting(value)
    assert issubclass(vocab.SettingError, SpeclocoError)
    assert vocab.normalize_setting(value, default=None) is None


@pytest.mark.parametrize("value, expected", [
    ("ga", vocab.Setting.GA), (" Gait_Agnostic ", vocab.Setting.GA), ("gait-aware", vocab.Setting.MG),
    ("MG", vocab.Setting.MG), ("multi_gait", vocab.Setting.MG), (vocab.Setting.MG, vocab.Setting.MG),
])
def test_setting_parses_every_spelling_normalize_setting_accepts(value, expected):
    parsed = vocab.Setting.parse(value)
    assert parsed is expected and vocab.normalize_setting(value) == parsed.value
    assert type(vocab.normalize_setting(value)) is str  # plain: a dataclass field that holds it dumps to YAML


def test_setting_is_its_plain_spelling_in_comparisons_files_and_messages():
    import json

    import yaml

    mg = vocab.Setting.MG
    assert mg == "mg" and hash(mg) == hash("mg") and {"mg": 1}[mg] == 1 and mg in vocab.SETTINGS
    assert f"{mg}" == str(mg) == "mg" and repr(mg) == repr("mg") and f"{mg!r}" == "'mg'"
    assert json.dumps({"setting": mg}) == '{"setting": "mg"}'
    assert yaml.safe_dump({"setting": mg.value}) == "setting: mg\n"
    assert tuple(vocab.Setting) == vocab.SETTINGS
    assert {s.value: s.env_name for s in vocab.Setting} == vocab.ENV_SETTING_NAMES


@pytest.mark.parametrize("value", ["both", "", "gait", None, 3])
def test_setting_parse_error_names_the_value(value):
    with pytest.raises(SettingError, match=re.escape(f"unknown setting {value!r}")):
        vocab.Setting.parse(value)
    assert vocab.Setting.parse(value, default=None) is None


def test_stage_normalisers_raise_their_stage_error():
    from specloco.stl import normalize_setting as stl_normalize
    from specloco.stl.errors import SpecSetError
    from specloco.train.config import TrainConfigError, normalize_setting as train_normalize

    assert stl_normalize("gait_aware") == train_normalize("gait-aware") == "mg"
    with pytest.raises(SpecSetError, match="unknown setting 'both'"):
        stl_normalize("both")
    with pytest.raises(TrainConfigError, match="unknown setting 'both'"):
        train_normalize("both")


@pytest.mark.parametrize("vx, regime", [
    (0.0, "walking_trot"), (0.3, "walking_trot"), (0.7, "walking_trot"), (-0.7, "walking_trot"),
    (math.nextafter(0.7, 1.0), "trot"), (0.71, "trot"), (1.0, "trot"), (1.7, "trot"), (-1.7, "trot"),
    (math.nextafter(1.7, 2.0), "bound"), (1.71, "bound"), (2.5, "bound"), (-2.0, "bound"),
])
def test_regime_of_at_and_around_the_thresholds(vx, regime):
    assert vocab.regime_of(vx) == regime
    lo, hi = vocab.REGIME_SPANS[regime]
    assert (lo < abs(vx) or lo == 0.0) and abs(vx) <= hi


def test_regime_constants_agree():
    assert vocab.GAITS == ("walking_trot", "trot", "bound")
    assert vocab.REGIME_THRESHOLDS == (0.7, 1.7)
    assert tuple(vocab.REGIME_SPANS) == vocab.GAITS
    assert [vocab.regime_of(t) for t in vocab.REGIME_THRESHOLDS] == list(vocab.GAITS[:2])
    assert vocab.GROUPS == ("safety", "tracking", "pattern")


def test_vocab_is_the_bottom_layer():
    tree = ast.parse(_VOCAB.read_text(encoding="utf-8"))
    imported = {a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    imported |= {n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
    assert {m for m in imported if m.split(".")[0] == "specloco"} <= {"specloco.errors"}
    assert not {m.split(".")[0] for m in imported} & {"jax", "numpy", "mujoco", "brax"}


def _strings(node: ast.AST) -> set[str] | None:
    """The string items of a tuple/list/set literal or the string keys of a dict literal."""
    if isinstance(node, ast.Dict):
        items = node.keys
    elif isinstance(node, (ast.Tuple, ast.List, ast.Set)):
        items = node.elts
    else:
        return None
    if not items:
        return None
    return {e.value for e in items if isinstance(e, ast.Constant) and isinstance(e.value, str)}


def _copies(path: Path) -> list[str]:
    """Definitions in one source file that belong in vocab.py."""
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    found, thresholds = [], {}
    long_names = {"gait_aware", "gait_agnostic", "multi_gait", "gait-aware", "gait-agnostic", "multi-gait"}
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and type(node.value) is float and abs(node.value) in vocab.REGIME_THRESHOLDS:
            thresholds.setdefault(abs(node.value), node.lineno)
        strings = _strings(node)
        # a dict keyed by the gaits is per-gait data (bands, phase offsets), not a copy of the tuple
        if strings == set(vocab.GAITS) and not isinstance(node, ast.Dict):
            found.append(f"line {node.lineno}: the gait tuple")
        elif strings == set(vocab.GROUPS) and not isinstance(node, ast.Dict):
            found.append(f"line {node.lineno}: the spec groups")
        elif strings and strings & long_names:
            found.append(f"line {node.lineno}: a setting-alias table")
    if len(thresholds) == len(vocab.REGIME_THRESHOLDS):
        found.append(f"lines {sorted(thresholds.values())}: the regime thresholds {vocab.REGIME_THRESHOLDS}")
    return found


def test_terms_are_defined_only_in_vocab():
    sources = [p for p in sorted(_PACKAGE.rglob("*.py"))
               if p.resolve() != _VOCAB and not any(d in p.resolve().parents for d in _EXEMPT)]
    assert len(sources) > 20
    copies = {str(p.relative_to(_PACKAGE)): c for p in sources if (c := _copies(p))}
    assert not copies, f"import these from specloco.vocab instead: {copies}"
    assert _copies(_VOCAB)  # the scan does see the real definitions


def test_signal_window_choices():
    from specloco.vocab import DEFAULT_SIGNAL_WINDOW, resolve_signal_window

    assert resolve_signal_window("fixed", 30) == DEFAULT_SIGNAL_WINDOW == 20
    assert resolve_signal_window(None, None) == 20
    assert resolve_signal_window("tied", 10) == 11  # G[0,10] reads t-10 .. t: 11 steps
    assert resolve_signal_window("tied", 0) == 1
    assert resolve_signal_window(8, None) == 8 and resolve_signal_window("8", None) == 8
    for bad in ("loose", 0, -3, True, 2.5):
        with pytest.raises(SettingError, match="signal window"):
            resolve_signal_window(bad, 10)
    with pytest.raises(SettingError, match="needs a robustness horizon"):
        resolve_signal_window("tied", None)
