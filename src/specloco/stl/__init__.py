"""specloco's STL engine: parse, print, and evaluate past-time STL robustness (offline and online).

Public API::

    from specloco import stl
    f = stl.parse_formula("G[0,H](abs(vx - vx_cmd) <= eps)")
    c = stl.compile_formula(f, signals=["vx", "vx_cmd"], horizon=10, semantics="softmin:5")
    rho = c.robustness({"vx": vx, "vx_cmd": cmd}, {"eps": 0.2})      # [..., T]
    state = c.init((num_envs,)); state, rho_t = c.update(state, signals_t, params, reset)

Parsing, printing and spec sets need no JAX (the LLM stage and the catalogue's users import them
without it); the JAX evaluator (:mod:`specloco.stl.robustness`, :mod:`specloco.stl.semantics`) loads
on first use of one of its names here.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

from specloco.stl.ast import names_in, variables_in, window_symbols
from specloco.stl.errors import (
    SpecError,
    SpecSetError,
    SpecSyntaxError,
    TraceError,
    UnboundParameterError,
    UnknownSignalError,
    WindowError,
)
from specloco.stl.parse import parse_formula
from specloco.stl.printer import format_formula, format_node
from specloco.stl.specset import (
    GROUPS,
    MODES,
    ParamRule,
    Spec,
    SpecSet,
    bundled_spec_sets,
    load_spec_set,
    normalize_setting,
    resolve_spec_set_path,
    save_spec_set,
    validate_spec_set,
)

GRAMMAR_DOC = """\
Formulas (past-time STL over control steps of 0.02 s):
  predicate   e1 <= e2 | e1 >= e2 | e1 < e2 | e1 > e2 | lo <= e <= hi (chained, one direction)
  expression  numbers, signal names, parameter names, + - * /, unary -, abs(e), min(e1, e2, ...),
              max(e1, e2, ...), parentheses
  boolean     not f | f and g | f or g | f -> g   (also: ! ¬, & && ∧, | || ∨, => ⇒ implies)
  temporal    G[a,b](f)  f held at every step from t-b to t-a   (also always, historically, □, G_[a,b])
              F[a,b](f)  f held at some step from t-b to t-a    (also eventually, once, ◇, F_[a,b])
              a, b: integers or symbols; H is the robustness horizon; G(f) means G[0,H](f)
Identifiers that are not signals are parameters (thresholds) fitted from expert data.
A predicate over a vector signal (e.g. joint_torque, 12 values) must hold for every component.
Precedence, loosest first: ->, or, and, not/G/F, comparisons, + -, * /, unary -.
"""


# why lazy: the evaluator imports JAX, which parsing and spec sets must not need
_EVALUATOR = {
    "CompiledFormula": "robustness", "MonitorState": "robustness", "compile_formula": "robustness",
    "compile_spec": "robustness", "lookback": "robustness", "resolve_windows": "robustness",
    "Semantics": "semantics",
}

if TYPE_CHECKING:
    from specloco.stl.robustness import (
        CompiledFormula, MonitorState, compile_formula, compile_spec, lookback, resolve_windows,
    )
    from specloco.stl.semantics import Semantics


def __getattr__(name: str) -> Any:
    if name in _EVALUATOR:
        return getattr(importlib.import_module(f"specloco.stl.{_EVALUATOR[name]}"), name)
    raise AttributeError(f"module 'specloco.stl' has no attribute {name!r}")


__all__ = [
    "GRAMMAR_DOC", "GROUPS", "MODES", "CompiledFormula", "MonitorState", "ParamRule", "Semantics", "Spec",
    "SpecError", "SpecSet", "SpecSetError", "SpecSyntaxError", "TraceError", "UnboundParameterError",
    "UnknownSignalError", "WindowError", "bundled_spec_sets", "compile_formula", "compile_spec", "format_formula",
    "format_node", "load_spec_set", "lookback", "names_in", "normalize_setting", "parse_formula", "resolve_spec_set_path",
    "resolve_windows", "save_spec_set", "validate_spec_set", "variables_in", "window_symbols",
]
