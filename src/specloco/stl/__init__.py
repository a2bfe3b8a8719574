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

from typing import TYPE_CHECKING

from specloco._lazy import lazy_exports

if TYPE_CHECKING:  # the public names: read by lazy_exports, loaded on first use (the evaluator imports JAX,
    # which parsing and spec sets must not need; the parser builds its grammar, which `specloco --help` need not)
    from specloco.stl.ast import names_in, variables_in, window_symbols
    from specloco.stl.errors import (
        SpecError, SpecSetError, SpecSyntaxError, TraceError, UnboundParameterError, UnknownSignalError, WindowError,
    )
    from specloco.stl.parse import parse_formula
    from specloco.stl.printer import format_formula, format_node
    from specloco.stl.robustness import (
        CompiledFormula, MonitorState, compile_formula, compile_spec, lookback, resolve_windows,
    )
    from specloco.stl.semantics import Semantics
    from specloco.stl.specset import (
        GROUPS, MODES, ParamRule, Spec, SpecSet, bundled_spec_sets, load_spec_set, normalize_setting,
        resolve_spec_set_path, resolved_horizon, save_spec_set, validate_spec_set,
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


__all__, __getattr__, __dir__ = lazy_exports(__name__, __file__, also=("GRAMMAR_DOC",))
