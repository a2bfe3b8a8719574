"""Spec-set files: named PSTL specs with groups, gait modes, parameters and provenance.

Schema (YAML, format version 1)::

    specloco_spec_set: 1
    name: human-mg
    setting: mg                  # ga (gait-agnostic) | mg (gait-aware / multi-gait)
    description: free text
    horizon: 10                  # default robustness horizon H (control steps); optional
    metadata: {source: human, ...}
    specs:
      - name: roll_limit         # [A-Za-z_][A-Za-z0-9_]*, unique; used in metric names stl/<name>
        group: safety            # safety | tracking | pattern
        mode: null               # walking_trot | trot | bound (gait-aware sets only), or null
        active_modes: [walking_trot, trot]   # mg sets, shared specs only: modes it counts in (filter)
        formula: G[0,H](abs(roll) <= roll_max)
        description: free text
        params:
          roll_max: {fit: auto, quantile: 0.95}   # to be fitted from expert data
          tau_max: {value: 18.0, fit: fixed}      # fixed value
          eps_vx:                                 # a shared spec of an mg set, fitted per regime:
            value: 0.69                           #   the loosest of the per-regime values
            values: {walking_trot: 0.28, trot: 0.22, bound: 0.69}
        scale: {value: 0.21, provenance: {...}}   # robustness unit (written by the fitter); optional
        status: active           # active | dropped (set by the expert-consistency filter)
        filter: {}               # filter statistics and the reason of the decision

A parameter rule has ``value`` (float or null), ``fit`` (auto | upper | lower | fixed), an
optional ``quantile`` and ``provenance`` (a mapping written by the fitter). Window symbols other than
``H`` must be declared as fixed integer parameters.

``values`` (shared specs of gait-aware sets only) holds one value per regime: wherever the reward,
the filter or evaluation knows the commanded regime it uses that regime's value, and ``value``
where it does not (or for a regime missing from ``values``). A file without ``values`` uses
``value`` everywhere, which is the paper's code's rule for shared predicates (the loosest over the
regimes; ``specloco fit --shared-params loosest`` writes such files).

``scale`` (> 0) is the unit of the spec's robustness in the reward: the reward divides the spec's
robustness by it before the groups' soft-min, so that margins in N·m, rad, m and shares compare
(:mod:`specloco.fitting.scales` says how it is fitted). Absent means 1 (robustness in the signal's
own units, as before scales existed).

``active_modes`` exists only for shared specs (``mode: null``) of gait-aware sets: the filter judges
such a spec on each regime's expert data separately and lists the modes where it is consistent; the
reward counts it only while the commanded gait mode is one of them. Absent means every mode.
"""

from __future__ import annotations

import dataclasses
import enum
import math
import os
import re
from collections.abc import Collection, Mapping
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from specloco import vocab
from specloco._io import atomic_write_text
from specloco.stl import ast
from specloco.stl.errors import SpecError, SpecSetError, UnboundParameterError, UnknownSignalError
from specloco.stl.parse import parse_formula
from specloco.vocab import GAITS as MODES  # re-exported as specloco.stl.MODES
from specloco.vocab import GROUPS, SettingError

FORMAT_VERSION = 1
FIT_RULES = ("auto", "upper", "lower", "fixed")
STATUSES = ("active", "dropped")
_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def normalize_setting(value: str) -> str:
    """:func:`specloco.vocab.normalize_setting` (``ga`` or ``mg``), raising :class:`SpecSetError`."""
    try:
        return vocab.normalize_setting(value)
    except SettingError as err:
        raise SpecSetError(str(err)) from None


SHARED_PARAMS = ("per-regime", "loosest")
"""How a gait-aware set's shared spec is fitted: one value per regime (``values``; ours, the default),
or the loosest of the per-regime quantiles only (the paper's code)."""


@dataclasses.dataclass(frozen=True)
class ParamRule:
    """How a parameter gets its value.

    Attributes:
        value: the value (None until fitted); for a per-regime parameter the loosest of ``values``.
        fit: ``auto`` | ``upper`` | ``lower`` | ``fixed``.
        quantile: the quantile level, None for the fitter's default.
        provenance: written by the fitter.
        values: regime -> value, for a shared spec of a gait-aware set fitted per regime; None otherwise.
    """

    value: float | None = None
    fit: str = "auto"
    quantile: float | None = None
    provenance: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    values: Mapping[str, float] | None = None

    def value_for(self, mode: str | None) -> float | None:
        """The value used while the commanded regime is ``mode`` (None: regime unknown)."""
        if mode is not None and self.values and mode in self.values:
            return float(self.values[mode])
        return self.value

    def to_dict(self) -> dict:
        out: dict[str, Any] = {"value": self.value}
        if self.values:
            out["values"] = {m: float(self.values[m]) for m in MODES if m in self.values}
        out["fit"] = self.fit
        if self.quantile is not None:
            out["quantile"] = self.quantile
        if self.provenance:
            out["provenance"] = _plain(self.provenance)
        return out


@dataclasses.dataclass(frozen=True)
class Spec:
    """One PSTL specification."""

    name: str
    group: str
    formula: str
    mode: str | None = None
    params: Mapping[str, ParamRule] = dataclasses.field(default_factory=dict)
    description: str = ""
    status: str = "active"
    filter: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    active_modes: tuple[str, ...] | None = None
    scale: float | None = None
    scale_provenance: Mapping[str, Any] = dataclasses.field(default_factory=dict)

    @property
    def ast(self) -> ast.Formula:
        return parse_formula(self.formula)

    @property
    def active(self) -> bool:
        return self.status == "active"

    @property
    def modes(self) -> tuple[str, ...]:
        """The gait modes in which the spec counts (its own mode, its ``active_modes``, or all)."""
        if self.mode is not None:
            return (self.mode,)
        return self.active_modes if self.active_modes is not None else MODES

    @property
    def robustness_scale(self) -> float:
        """The unit of the spec's robustness in the reward (1 where the file gives none)."""
        return 1.0 if self.scale is None else float(self.scale)

    def param_values(self, mode: str | None = None) -> dict[str, float]:
        """Values of all parameters while the commanded regime is ``mode`` (None: unknown, so each
        parameter's ``value``); raises UnboundParameterError naming the spec if any is unfitted."""
        missing = [n for n, r in self.params.items() if r.value is None]
        if missing:
            raise UnboundParameterError(missing, where=f"spec {self.name!r} (not fitted yet; run `specloco fit`)")
        return {n: float(r.value_for(mode)) for n, r in self.params.items()}

    @property
    def per_regime(self) -> bool:
        """Whether some parameter has a value per regime."""
        return any(r.values for r in self.params.values())

    def to_dict(self) -> dict:
        out: dict[str, Any] = {"name": self.name, "group": self.group, "mode": self.mode}
        if self.active_modes is not None:
            out["active_modes"] = list(self.active_modes)
        out["formula"] = self.formula
        if self.description:
            out["description"] = self.description
        out["params"] = {n: r.to_dict() for n, r in self.params.items()}
        if self.scale is not None:
            out["scale"] = {"value": float(self.scale), **({"provenance": _plain(self.scale_provenance)}
                                                          if self.scale_provenance else {})}
        out["status"] = self.status
        if self.filter:
            out["filter"] = _plain(self.filter)
        return out


@dataclasses.dataclass(frozen=True)
class SpecSet:
    """A named collection of specs for one setting."""

    name: str
    setting: str
    specs: tuple[Spec, ...]
    horizon: int | None = None
    description: str = ""
    metadata: Mapping[str, Any] = dataclasses.field(default_factory=dict)

    def spec(self, name: str) -> Spec:
        for s in self.specs:
            if s.name == name:
                return s
        raise SpecSetError(f"spec set {self.name!r} has no spec named {name!r}")

    @property
    def active_specs(self) -> tuple[Spec, ...]:
        return tuple(s for s in self.specs if s.active)

    def replace_spec(self, spec: Spec) -> "SpecSet":
        return dataclasses.replace(self, specs=tuple(spec if s.name == spec.name else s for s in self.specs))

    def to_dict(self) -> dict:
        out: dict[str, Any] = {"specloco_spec_set": FORMAT_VERSION, "name": self.name, "setting": _plain(self.setting)}
        if self.description:
            out["description"] = self.description
        out["horizon"] = self.horizon
        out["metadata"] = _plain(self.metadata)
        out["specs"] = [s.to_dict() for s in self.specs]
        return out


def resolved_horizon(horizon: int | None, spec_set: SpecSet | None = None) -> int:
    """The robustness horizon H a run uses: ``horizon`` if given, else ``spec_set``'s own, else
    :data:`specloco.vocab.DEFAULT_HORIZON` (10).

    The one place this rule is written: the STL reward, the fitting, the evaluation's robustness, the
    training's tied signal window and the pipeline resolve H through it.

    Args:
      horizon: H as given (a config field, a command-line option); None: not given.
      spec_set: the spec set whose ``horizon`` applies when none is given (None: no spec set).
    """
    if horizon is not None:
        return int(horizon)
    if spec_set is not None and spec_set.horizon is not None:
        return int(spec_set.horizon)
    return vocab.DEFAULT_HORIZON


def _plain(value):
    """Mappings/tuples -> dicts/lists and ``str`` enums (a parsed setting) -> their plain string, so
    that yaml.safe_dump accepts them."""
    if isinstance(value, enum.Enum) and isinstance(value, str):
        return value.value
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if hasattr(value, "item") and callable(value.item):  # numpy scalars
        return value.item()
    return value


# ------------------------------------------------------------------------------------------
# Parsing from plain data (with errors that name the spec and the field).


def _err(where: str, message: str) -> SpecSetError:
    return SpecSetError(f"{where}: {message}")


def _param_rule(raw: Any, where: str) -> ParamRule:
    if raw is None:
        return ParamRule()
    if isinstance(raw, (int, float)) and not isinstance(raw, bool):
        return ParamRule(value=float(raw), fit="fixed")
    if not isinstance(raw, Mapping):
        raise _err(where, f"must be a number or a mapping with value/fit/quantile, got {raw!r}")
    unknown = set(raw) - {"value", "values", "fit", "quantile", "provenance"}
    if unknown:
        raise _err(where, f"unknown field(s) {sorted(unknown)}; allowed: value, values, fit, quantile, provenance")
    value = raw.get("value")
    if value is not None:
        value = _finite(value, f"{where}.value", "a finite number or null")
    values = raw.get("values")
    if values is not None:
        if not isinstance(values, Mapping) or not values:
            raise _err(f"{where}.values", f"must be a mapping of regime to value, got {values!r}")
        bad = [str(m) for m in values if m not in MODES]
        if bad:
            raise _err(f"{where}.values", f"unknown regime(s) {bad}; regimes are {', '.join(MODES)}")
        values = {m: _finite(values[m], f"{where}.values.{m}", "a finite number") for m in MODES if m in values}
        if value is None:
            raise _err(f"{where}.value", "a parameter with per-regime values needs a value too (the loosest of them)")
    fit = str(raw.get("fit", "fixed" if value is not None and "fit" not in raw else "auto"))
    if fit not in FIT_RULES:
        raise _err(f"{where}.fit", f"{fit!r} is not one of {', '.join(FIT_RULES)}")
    if fit == "fixed" and value is None:
        raise _err(where, "fit: fixed needs a value")
    quantile = raw.get("quantile")
    if quantile is not None:
        if isinstance(quantile, bool) or not isinstance(quantile, (int, float)) or not 0.0 <= quantile <= 1.0:
            raise _err(f"{where}.quantile", f"must be a number in [0, 1], got {quantile!r}")
        quantile = float(quantile)
    provenance = raw.get("provenance") or {}
    if not isinstance(provenance, Mapping):
        raise _err(f"{where}.provenance", "must be a mapping")
    return ParamRule(value, fit, quantile, dict(provenance), values)


def _finite(value: Any, where: str, what: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise _err(where, f"must be {what}, got {value!r}")
    return float(value)


def _scale(raw: Any, where: str) -> tuple[float | None, dict]:
    """(scale, provenance) from a spec's ``scale`` field: a number or ``{value, provenance}``."""
    if raw is None:
        return None, {}
    if isinstance(raw, Mapping):
        unknown = set(raw) - {"value", "provenance"}
        if unknown:
            raise _err(where, f"unknown field(s) {sorted(unknown)}; allowed: value, provenance")
        provenance = raw.get("provenance") or {}
        if not isinstance(provenance, Mapping):
            raise _err(f"{where}.provenance", "must be a mapping")
        value, where = raw.get("value"), f"{where}.value"
    else:
        value, provenance = raw, {}
    value = _finite(value, where, "a finite number > 0")
    if value <= 0:
        raise _err(where, f"must be a finite number > 0, got {value!r}")
    return value, dict(provenance)


def spec_from_dict(raw: Any, setting: str, where: str) -> Spec:
    if not isinstance(raw, Mapping):
        raise _err(where, f"each spec must be a mapping, got {type(raw).__name__}")
    name = raw.get("name")
    if not isinstance(name, str) or not _NAME.match(name):
        raise _err(f"{where}.name", f"{name!r} is not a valid spec name (letters, digits, underscores)")
    where = f"spec {name!r}"
    unknown = set(raw) - {"name", "group", "mode", "active_modes", "formula", "description", "params", "scale",
                          "status", "filter"}
    if unknown:
        raise _err(where, f"unknown field(s) {sorted(unknown)}")
    group = raw.get("group")
    if group not in GROUPS:
        raise _err(f"{where}.group", f"{group!r} is not one of {', '.join(GROUPS)}")
    mode = raw.get("mode")
    if mode is not None and mode not in MODES:
        raise _err(f"{where}.mode", f"{mode!r} is not one of {', '.join(MODES)} (or null)")
    if mode is not None and setting == "ga":
        raise _err(f"{where}.mode", "a gait-agnostic (ga) spec set cannot have gait-specific specs")
    active_modes = raw.get("active_modes")
    if active_modes is not None:
        if setting == "ga" or mode is not None:
            raise _err(f"{where}.active_modes", "only shared specs (mode: null) of a gait-aware (mg) set have it")
        if not isinstance(active_modes, (list, tuple)) or not active_modes:
            raise _err(f"{where}.active_modes", f"must be a non-empty list of modes, got {active_modes!r}")
        bad = [m for m in active_modes if m not in MODES]
        if bad:
            raise _err(f"{where}.active_modes", f"{bad} not in {', '.join(MODES)}")
        active_modes = tuple(m for m in MODES if m in active_modes)
    formula = raw.get("formula")
    if not isinstance(formula, str):
        raise _err(f"{where}.formula", "missing or not text")
    try:
        parsed = parse_formula(formula)
    except SpecError as exc:
        raise SpecSetError(f"{where}.formula: {exc}") from None
    params_raw = raw.get("params") or {}
    if not isinstance(params_raw, Mapping):
        raise _err(f"{where}.params", "must be a mapping of parameter name to rule")
    params = {str(k): _param_rule(v, f"{where}.params.{k}") for k, v in params_raw.items()}
    for k, rule in params.items():
        if rule.values is not None and (setting == "ga" or mode is not None):
            raise _err(f"{where}.params.{k}.values",
                       "only shared specs (mode: null) of a gait-aware (mg) set have per-regime values")
    scale, scale_provenance = _scale(raw.get("scale"), f"{where}.scale")
    for sym in ast.window_symbols(parsed) - {"H"}:
        rule = params.get(sym)
        if rule is None or rule.value is None or not float(rule.value).is_integer():
            raise _err(f"{where}.params.{sym}", f"window bound {sym!r} needs a fixed integer value")
    status = raw.get("status", "active")
    if status not in STATUSES:
        raise _err(f"{where}.status", f"{status!r} is not one of {', '.join(STATUSES)}")
    filt = raw.get("filter") or {}
    if not isinstance(filt, Mapping):
        raise _err(f"{where}.filter", "must be a mapping")
    return Spec(name, group, formula, mode, params, str(raw.get("description") or ""), status, dict(filt),
                active_modes, scale, scale_provenance)


def spec_set_from_dict(raw: Any, source: str = "spec set") -> SpecSet:
    if not isinstance(raw, Mapping):
        raise SpecSetError(f"{source}: the top level must be a mapping, got {type(raw).__name__}")
    version = raw.get("specloco_spec_set", FORMAT_VERSION)
    if version != FORMAT_VERSION:
        raise SpecSetError(f"{source}: unsupported format version {version!r} (this specloco reads {FORMAT_VERSION})")
    name = raw.get("name")
    if not isinstance(name, str) or not name:
        raise SpecSetError(f"{source}: 'name' is missing")
    setting = normalize_setting(raw.get("setting", ""))
    horizon = raw.get("horizon")
    if horizon is not None and (isinstance(horizon, bool) or not isinstance(horizon, int) or horizon < 0):
        raise SpecSetError(f"{source}: 'horizon' must be a non-negative integer, got {horizon!r}")
    specs_raw = raw.get("specs")
    if not isinstance(specs_raw, list) or not specs_raw:
        raise SpecSetError(f"{source}: 'specs' must be a non-empty list")
    specs = tuple(spec_from_dict(s, setting, f"{source}: specs[{i}]") for i, s in enumerate(specs_raw))
    seen: set[str] = set()
    for s in specs:
        if s.name in seen:
            raise SpecSetError(f"{source}: spec name {s.name!r} appears twice")
        seen.add(s.name)
    metadata = raw.get("metadata") or {}
    if not isinstance(metadata, Mapping):
        raise SpecSetError(f"{source}: 'metadata' must be a mapping")
    return SpecSet(name, setting, specs, horizon, str(raw.get("description") or ""), dict(metadata))


# ------------------------------------------------------------------------------------------
# Files and bundled sets.


def bundled_spec_sets() -> tuple[str, ...]:
    """Names of the spec sets shipped with specloco (``human-mg``, ``paper-gpt55-ga``, ...)."""
    folder = resources.files("specloco").joinpath("specs")
    if not folder.is_dir():
        return ()
    return tuple(sorted(p.name[: -len(".yaml")] for p in folder.iterdir() if p.name.endswith(".yaml")))


def resolve_spec_set_path(ref: str | os.PathLike) -> Path:
    """A path, or a bundled name (``human-mg``, also ``stl:human-mg``) -> the file to read."""
    text = str(ref)
    if text.startswith("stl:"):
        text = text[4:]
    path = Path(text)
    if path.is_file():
        return path
    bundled = resources.files("specloco").joinpath("specs", f"{text}.yaml")
    if bundled.is_file():
        return Path(str(bundled))
    names = ", ".join(bundled_spec_sets()) or "none"
    raise SpecSetError(f"spec set {text!r} is neither a file nor a bundled spec set (bundled: {names})")


def load_spec_set(ref: str | os.PathLike) -> SpecSet:
    """Load and validate a spec set from a path or a bundled name."""
    path = resolve_spec_set_path(ref)
    try:
        raw = yaml.safe_load(path.read_text(encoding="utf-8"))
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise SpecSetError(f"{path}: not valid YAML{where}: {problem}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise SpecSetError(f"{path}: cannot read: {exc}") from None
    return spec_set_from_dict(raw, source=str(path))


def save_spec_set(spec_set: SpecSet, path: str | os.PathLike) -> Path:
    """Write ``spec_set`` as YAML atomically (temp file + rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    text = yaml.safe_dump(spec_set.to_dict(), sort_keys=False, allow_unicode=True, width=100)
    atomic_write_text(path, text)
    return path


# ------------------------------------------------------------------------------------------
# Validation against a signal set.


def validate_spec_set(spec_set: SpecSet, signals: Collection[str], *, require_values: bool = False) -> None:
    """Check every spec against the known signals.

    An identifier in a formula that is neither a signal nor a declared parameter is reported as an
    unknown signal (with the closest signal names); a declared parameter that the formula does not use
    is an error too. With ``require_values``, every parameter of an active spec must have a value.

    Raises:
        UnknownSignalError, SpecSetError, UnboundParameterError: naming the spec.
    """
    known = set(signals)
    for spec in spec_set.specs:
        formula = spec.ast
        used = ast.variables_in(formula) | (ast.window_symbols(formula) - {"H"})
        for name in sorted(used):
            if name not in known and name not in spec.params:
                raise UnknownSignalError(name, known, where=f"spec {spec.name!r}")
        clash = sorted(set(spec.params) & known)
        if clash:
            raise SpecSetError(f"spec {spec.name!r}: parameter(s) {clash} have the names of signals")
        unused = sorted(set(spec.params) - used)
        if unused:
            raise SpecSetError(f"spec {spec.name!r}: parameter(s) {unused} are declared but not used in the formula")
        if require_values and spec.active:
            spec.param_values()
