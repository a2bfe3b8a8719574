"""specloco's domain vocabulary, defined once: gaits, regime thresholds, spec groups and settings.

The bottom layer of the package: it imports nothing from specloco but :mod:`specloco.errors` (and no
JAX or numpy), so every area (env, experts, STL, LLM, data, fitting, evaluation, training) can name
these terms without importing each other.
"""

from __future__ import annotations

import enum
import math
from typing import Any

from specloco.errors import SpeclocoError

GAITS: tuple[str, ...] = ("walking_trot", "trot", "bound")
"""The gait modes of the gait-aware setting, slowest first. Their index is the gait-mode index
(``state.info["gait_mode"]``, the observation's one-hot); a dataset has one regime per gait."""

REGIME_THRESHOLDS: tuple[float, float] = (0.7, 1.7)
"""Commanded forward speeds |vx| (m/s) of the walking_trot/trot and trot/bound transitions.

They come from the paper's Froude numbers Fr = v² / (g·h): walking-trot to trot at Fr = 0.15 and trot
to bound at Fr = 0.74, with the leg length h = 0.41 m (√(Fr·g·h) is 0.78 and 1.73 m/s; the paper uses
0.7 and 1.7 m/s). Each threshold belongs to the slower regime, see :func:`regime_of`.
"""

REGIME_SPANS: dict[str, tuple[float, float]] = {
    GAITS[0]: (0.0, REGIME_THRESHOLDS[0]),
    GAITS[1]: REGIME_THRESHOLDS,
    GAITS[2]: (REGIME_THRESHOLDS[1], math.inf),
}
"""|vx| range of each regime: walking_trot [0, 0.7], trot (0.7, 1.7], bound (1.7, inf)."""

GROUPS: tuple[str, ...] = ("safety", "tracking", "pattern")
"""The groups of a spec: safety envelope, command tracking, contact pattern (gait)."""

SETTINGS: tuple[str, ...] = ("ga", "mg")
"""The two training settings, canonical spelling: ``ga`` gait-agnostic, ``mg`` gait-aware (multi-gait)."""

ENV_SETTING_NAMES: dict[str, str] = {"ga": "gait_agnostic", "mg": "gait_aware"}
"""Canonical setting -> the env's name for it (:attr:`specloco.env.config.EnvConfig.setting`)."""

_SETTING_ALIASES: dict[str, str] = {
    "ga": "ga", "gait_agnostic": "ga",
    "mg": "mg", "gait_aware": "mg", "multi_gait": "mg",
}
_RAISE: Any = object()


class SettingError(SpeclocoError):
    """An unknown setting name; the message names the value and the valid spellings."""


def regime_of(vx: float) -> str:
    """The regime of a commanded forward speed: |vx| <= 0.7 walking_trot, <= 1.7 trot, above bound.

    A speed exactly at a threshold belongs to the slower regime (a zero command is walking_trot), as
    in the env's gait modes and the scripted expert's gait choice.
    """
    s = abs(float(vx))
    lo, hi = REGIME_THRESHOLDS
    return GAITS[0] if s <= lo else GAITS[1] if s <= hi else GAITS[2]


class Setting(enum.StrEnum):
    """A training setting, parsed: ``Setting.GA`` (gait-agnostic) or ``Setting.MG`` (gait-aware, multi-gait).

    A ``str`` enum: a member equals, hashes, formats and JSON-encodes as its canonical spelling
    (``Setting.MG == "mg"``, ``f"{Setting.MG}"`` is ``mg``, ``json.dumps`` writes ``"mg"``), and its
    ``repr`` is that of the plain string, so messages read as before. ``yaml.safe_dump`` does not
    take an enum: write :attr:`value` (or :func:`normalize_setting`'s plain string) to YAML.

    Parse a setting once where it enters (the ``--setting`` option, a file, a public function's
    argument) with :meth:`parse`; code that receives a parsed setting compares it with ``"ga"``/``"mg"``
    and does not parse it again.
    """

    GA = "ga"
    MG = "mg"

    @classmethod
    def parse(cls, value: object, default: Any = _RAISE) -> Setting:
        """The setting a name means: ``ga``/``gait_agnostic`` or ``mg``/``gait_aware``/``multi_gait``,
        in any case, with ``-`` for ``_`` and surrounding whitespace ignored.

        Args:
          value: the setting as given (a :class:`Setting`, config value, CLI option, spec-set field).
          default: returned for an unknown name instead of raising.

        Raises:
          SettingError: an unknown name (and no ``default``); the message names the value.
        """
        if isinstance(value, cls):
            return value
        key = str(value).strip().lower().replace("-", "_")
        if key in _SETTING_ALIASES:
            return cls(_SETTING_ALIASES[key])
        if default is not _RAISE:
            return default
        raise SettingError(f"unknown setting {value!r}; use 'ga' (gait-agnostic) or 'mg' (gait-aware)")

    @property
    def env_name(self) -> str:
        """The env's name for the setting (:attr:`specloco.env.config.EnvConfig.setting`):
        ``gait_agnostic`` or ``gait_aware``."""
        return ENV_SETTING_NAMES[self.value]

    def __repr__(self) -> str:
        return repr(self.value)


def normalize_setting(value: object, default: Any = _RAISE) -> str:
    """The canonical spelling (``ga`` or ``mg``) of a setting name, as a plain ``str``:
    :meth:`Setting.parse`'s value (a plain string can be written to YAML as it is).

    Accepts ``ga``/``gait_agnostic`` and ``mg``/``gait_aware``/``multi_gait``, in any case and with
    ``-`` for ``_``.

    Args:
      value: the setting as given (config value, CLI option, spec-set field).
      default: returned for an unknown name instead of raising.

    Raises:
      SettingError: an unknown name (and no ``default``).
    """
    if default is _RAISE:
        return Setting.parse(value).value
    parsed = Setting.parse(value, default=None)
    return default if parsed is None else parsed.value


DEFAULT_HORIZON: int = 10
"""The robustness horizon H (control steps) of a spec set that names none."""

DEFAULT_SIGNAL_WINDOW: int = 20
"""W, control steps (0.4 s) of the signal window behind the window statistics (duty factor, flight
share, sync errors, ...), unless the signal window is tied to the robustness horizon."""


def parse_signal_window(text: str) -> str | int:
    """A signal-window choice as written on a command line: digits are the integer N, other text
    (``fixed``, ``tied``, or a mistake :func:`resolve_signal_window` reports) stays text."""
    return int(text) if text.isdigit() else text


def resolve_signal_window(choice: object, horizon: int | None) -> int:
    """The contact-window length W for a signal-window choice.

    Args:
      choice: ``"fixed"`` (or None): :data:`DEFAULT_SIGNAL_WINDOW`; ``"tied"``: ``H + 1``, the steps
        ``t − H .. t`` that ``G[0,H]`` reads (the paper's code sized its window statistics by H too);
        an integer N >= 1: N.
      horizon: the robustness horizon H (needed for ``"tied"``).

    Raises:
      SettingError: an unknown choice, N < 1, or ``"tied"`` without a horizon.
    """
    if choice is None or choice == "fixed":
        return DEFAULT_SIGNAL_WINDOW
    if choice == "tied":
        if horizon is None or int(horizon) < 0:
            raise SettingError(f"signal window 'tied' needs a robustness horizon H >= 0, got {horizon!r}")
        return int(horizon) + 1
    if isinstance(choice, int) and not isinstance(choice, bool) and choice >= 1:
        return choice
    if isinstance(choice, str) and choice.isdigit() and int(choice) >= 1:
        return int(choice)
    raise SettingError(f"signal window must be 'fixed', 'tied' or an integer >= 1, got {choice!r}")
