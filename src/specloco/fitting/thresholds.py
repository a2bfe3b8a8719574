"""Fit PSTL thresholds to expert data by quantiles, with the direction read off the formula.

For every free parameter ``p`` of a spec (``fit: auto | upper | lower``) the fitter

1. finds each predicate margin ``p`` appears in. A comparison ``l < r`` / ``l <= r`` has margin
   ``r - l``, ``l > r`` / ``l >= r`` has ``l - r``; a chained ``a <= e <= b`` has one margin per
   adjacent pair, so ``a`` and ``b`` are fitted separately;
2. writes the margin as ``c·p + g`` with a constant ``c != 0``. This succeeds through ``+``, ``-``,
   unary minus and multiplication / division by constants (numbers or fixed parameters); ``p``
   inside ``abs``/``min``/``max``, multiplied by a signal, or in a denominator is rejected;
3. takes the polarity of the predicate in the formula (``not`` and the left side of ``->`` flip it;
   ``and``, ``or``, ``G``, ``F`` keep it). The spec's robustness then grows with ``p`` when
   ``polarity·c > 0``: ``p`` is a *ceiling* (``e <= p``) and gets the upper quantile (default 0.95)
   of the bounded expression ``e = -g/c``; otherwise ``p`` is a *floor* and gets the lower quantile
   (default 0.05). A parameter used as a ceiling in one place and a floor in another is rejected;
4. evaluates ``e`` on the expert data: only the regime of a mode-specific spec, every regime for a
   shared spec; only alive steps (not after ``done``) with ``t >= max(warmup, lookback)``; all uses
   of the parameter pooled. A predicate on a vector signal holds only if every component satisfies
   it, so each sample contributes its worst component: the largest for a ceiling, the smallest for
   a floor (pooling the components would let the worst joint exceed a 95 % ceiling far more often
   than 5 % of the steps). With ``quantile_over="window"`` (ours, the default) each sample is then
   the worst value over the window the spec needs the predicate to hold in — the enclosing ``G``
   windows, summed (``F`` under negation counts as ``G``; under an ``F`` the per-step value is used)
   — so that a 95 % ceiling in ``G[0,H](e <= p)`` is met by the *spec* at 95 % of the expert's steps.
   Per-step quantiles (``quantile_over="step"``, the paper's rule) leave the expert violating
   ``G[0,10]`` far more often: measured on the scripted walking trot, its mean per-step STL reward was negative at most
   speeds and a robot falling at once outscored it over 300 steps.
5. combines regimes for a shared spec. Gait-agnostic sets pool all regimes (the paper). Gait-aware
   sets take the quantile per regime: with ``shared_params="per-regime"`` (ours, the default) each
   regime keeps its own value (``values`` in the spec file), and the reward, the filter and
   evaluation use the commanded regime's — one tracking tolerance for every regime lets a robot
   that stands satisfy a walking-trot command's tracking spec, because the bound expert's lag sets
   the tolerance. ``value`` is then the *loosest* (the largest ceiling, the smallest floor), which
   with ``shared_params="loosest"`` is the only value written: the paper's code did this for
   predicates shared across modes. Pooling instead gave e.g. a support-contact floor of 2 that the
   bound expert, with its flight phases, violates at 87 % of its steps. The filter then decides per
   regime (``active_modes``).
6. fits each spec's robustness scale (:mod:`specloco.fitting.scales`).

Quantiles are NumPy's default (linear interpolation). Each fitted value carries provenance: data
hash, quantile level and side, regimes, sample count, bounded expression, horizon, warm-up and date.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import numpy as np

from specloco.data.dataset import Dataset, RegimeData
from specloco.fitting.expert_data import (
    DEFAULT_WARMUP,
    FitError,
    check_against_data,
    check_warmups,
    spec_regimes,
    spec_warmup,
    valid_start,
)
from specloco.fitting.scales import fit_scales
from specloco.stl import ast
from specloco.stl.parse import parse_formula
from specloco.stl.printer import format_node
from specloco.stl.specset import SHARED_PARAMS, ParamRule, Spec, SpecSet, resolved_horizon
from specloco.vocab import GAITS

QUANTILE_OVER = ("window", "step")
"""What a quantile is taken over: the worst value within the spec's window (ours), or each step."""


@dataclasses.dataclass(frozen=True)
class FitConfig:
    """Settings of ``specloco fit``.

    Attributes:
        upper_q: quantile for ceilings (``e <= p``).
        lower_q: quantile for floors (``e >= p``).
        horizon: robustness horizon H; None uses the spec set's (or 10).
        warmup: steps dropped at the start of each trajectory.
        skip_unfittable: leave a spec's parameters unfitted (with the reason in their provenance)
            instead of failing when its regime is missing from the data or has no valid samples;
            the filter then drops that spec, naming the reason.
        data_label: how the fitted set names the dataset (e.g. its path relative to it); default its path.
        shared_params: ``per-regime`` (a shared spec of a gait-aware set keeps one value per regime)
            or ``loosest`` (only the loosest of them, the paper's code); module docstring, step 5.
        tracking_warmup: steps dropped at the start of each trajectory for the specs of the tracking
            group, if more than ``warmup`` (None: ``warmup``; ours): the experts start standing and
            need seconds to reach their speed (:data:`~specloco.fitting.expert_data.BUNDLED_TRACKING_WARMUP`).
        quantile_over: ``window`` (the quantile of the bounded expression's worst value over the
            window the spec needs it to hold in; ours) or ``step`` (of its per-step values); module
            docstring, step 4.
    """

    upper_q: float = 0.95
    lower_q: float = 0.05
    horizon: int | None = None
    warmup: int = DEFAULT_WARMUP
    tracking_warmup: int | None = None
    skip_unfittable: bool = False
    data_label: str | None = None
    shared_params: str = SHARED_PARAMS[0]
    quantile_over: str = QUANTILE_OVER[0]

    def __post_init__(self):
        if self.quantile_over not in QUANTILE_OVER:
            raise FitError(f"quantile-over must be one of {', '.join(QUANTILE_OVER)}, "
                           f"got {self.quantile_over!r}")
        if self.shared_params not in SHARED_PARAMS:
            raise FitError(f"shared-params must be one of {', '.join(SHARED_PARAMS)}, got {self.shared_params!r}")
        for name in ("upper_q", "lower_q"):
            q = getattr(self, name)
            if isinstance(q, bool) or not isinstance(q, (int, float)) or not 0.0 <= q <= 1.0:
                raise FitError(f"{name.replace('_', '-')} must be a number in [0, 1], got {q!r}")
        if self.horizon is not None and (not isinstance(self.horizon, int) or self.horizon < 0):
            raise FitError(f"horizon must be a non-negative integer, got {self.horizon!r}")
        check_warmups(self.warmup, self.tracking_warmup)


@dataclasses.dataclass(frozen=True)
class Bound:
    """One use of a parameter: the predicate margin is zero where ``param == expr``.

    Attributes:
        param: parameter name.
        side: ``"upper"`` (a ceiling: robustness grows with the parameter) or ``"lower"`` (a floor).
        expr: the bounded expression (signals, numbers, fixed parameters).
        predicate: text of the comparison it comes from.
    """

    param: str
    side: str
    expr: ast.Expr
    predicate: str
    windows: tuple[tuple[ast.Bound, ast.Bound], ...] | None = ()

    @property
    def text(self) -> str:
        return format_node(self.expr)

    def window(self, resolve: Callable[[ast.Bound], int]) -> tuple[int, int] | None:
        """[lo, hi] (control steps back) of the samples a satisfied spec needs the predicate to hold at:
        the sum of the enclosing ``G`` windows (or ``F`` under negation). (0, 0): no temporal
        operator; None: an operator that does not ask the predicate to hold throughout (``F``), so
        the fit uses per-step samples."""
        if self.windows is None:
            return None
        return sum(resolve(lo) for lo, _ in self.windows), sum(resolve(hi) for _, hi in self.windows)


@dataclasses.dataclass(frozen=True)
class FitRow:
    """One fitted value (for tables and tests)."""

    spec: str
    param: str
    side: str
    quantile: float
    value: float
    samples: int
    regimes: tuple[str, ...]
    expression: str


@dataclasses.dataclass(frozen=True)
class FitResult:
    spec_set: SpecSet
    rows: tuple[FitRow, ...]
    warnings: tuple[str, ...] = ()


# ------------------------------------------------------------------------------------------
# Monotonicity / linearity analysis on the AST.


def _is_constant(e: ast.Expr, known: Mapping[str, float]) -> bool:
    return all(n.name in known for n in ast.walk(e) if isinstance(n, ast.Var))


def _const_value(e: ast.Expr, known: Mapping[str, float]) -> float:
    return float(eval_expr(e, {}, known))


def _simplify(e: ast.Expr) -> ast.Expr:
    """Fold numbers and drop neutral elements so bounded expressions print readably."""
    if isinstance(e, ast.Neg):
        x = _simplify(e.operand)
        if isinstance(x, ast.Num):
            return ast.Num(-x.value)
        if isinstance(x, ast.Neg):
            return x.operand
        return ast.Neg(x)
    if isinstance(e, ast.Call):
        return ast.Call(e.fn, tuple(_simplify(a) for a in e.args))
    if not isinstance(e, ast.BinOp):
        return e
    a, b = _simplify(e.left), _simplify(e.right)
    an = a.value if isinstance(a, ast.Num) else None
    bn = b.value if isinstance(b, ast.Num) else None
    if an is not None and bn is not None:
        if e.op == "/" and bn == 0:
            return ast.BinOp(e.op, a, b)
        return ast.Num({"+": an + bn, "-": an - bn, "*": an * bn, "/": an / bn if bn else 0.0}[e.op])
    if e.op in ("+", "-"):
        flipped = "-" if e.op == "+" else "+"  # a + -x = a - x and a - -x = a + x
        if bn == 0:
            return a
        if an == 0:
            return b if e.op == "+" else _simplify(ast.Neg(b))
        if isinstance(b, ast.Neg):
            return _simplify(ast.BinOp(flipped, a, b.operand))
        if bn is not None and bn < 0:
            return ast.BinOp(flipped, a, ast.Num(-bn))
    if e.op == "*":
        if an == 1:
            return b
        if bn == 1:
            return a
        if an == -1:
            return _simplify(ast.Neg(b))
        if bn == -1:
            return _simplify(ast.Neg(a))
    if e.op == "/":
        if bn == 1:
            return a
        if bn == -1:
            return _simplify(ast.Neg(a))
    return ast.BinOp(e.op, a, b)


def _linear(e: ast.Expr, p: str, known: Mapping[str, float], where: str) -> tuple[float, ast.Expr]:
    """Write ``e`` as ``coef * p + rest`` (``rest`` free of ``p``); raise FitError if it is not linear."""
    if not any(isinstance(n, ast.Var) and n.name == p for n in ast.walk(e)):
        return 0.0, e
    if isinstance(e, ast.Var):
        return 1.0, ast.Num(0.0)
    if isinstance(e, ast.Neg):
        a, r = _linear(e.operand, p, known, where)
        return -a, ast.Neg(r)
    if isinstance(e, ast.Call):
        raise FitError(
            f"{where}: parameter {p!r} appears inside {e.fn}(...) in '{format_node(e)}', so the margin is "
            f"not monotone in it (write the predicate with {p!r} outside {e.fn}, e.g. 'abs(x) <= {p}')"
        )
    if isinstance(e, ast.BinOp):
        al, rl = _linear(e.left, p, known, where)
        ar, rr = _linear(e.right, p, known, where)
        if e.op in "+-":
            sign = 1.0 if e.op == "+" else -1.0
            return al + sign * ar, ast.BinOp(e.op, rl, rr)
        if e.op == "*":
            if _mentions(e.left, p) and _mentions(e.right, p):
                raise FitError(f"{where}: parameter {p!r} is multiplied by itself in '{format_node(e)}' (not linear)")
            other, coef, rest = (e.right, al, rl) if _mentions(e.left, p) else (e.left, ar, rr)
            if not _is_constant(other, known):
                raise FitError(
                    f"{where}: parameter {p!r} is multiplied by '{format_node(other)}' in '{format_node(e)}'; "
                    "the margin is monotone in a parameter only when it is multiplied by constants"
                )
            k = _const_value(other, known)
            return coef * k, ast.BinOp("*", rest, ast.Num(k))
        if e.op == "/":
            if _mentions(e.right, p):
                raise FitError(
                    f"{where}: parameter {p!r} appears in the denominator of '{format_node(e)}'; "
                    "the fitter needs it linear (e.g. multiply both sides out)"
                )
            if not _is_constant(e.right, known):
                raise FitError(
                    f"{where}: parameter {p!r} is divided by '{format_node(e.right)}' in '{format_node(e)}'; "
                    "the margin is monotone in a parameter only when it is divided by constants"
                )
            k = _const_value(e.right, known)
            if k == 0:
                raise FitError(f"{where}: '{format_node(e)}' divides by zero")
            return al / k, ast.BinOp("/", rl, ast.Num(k))
    raise TypeError(e)


def _mentions(e: ast.Expr, p: str) -> bool:
    return any(isinstance(n, ast.Var) and n.name == p for n in ast.walk(e))


def infer_bounds(
    formula: ast.Formula | str,
    params: Sequence[str],
    known: Mapping[str, float] | None = None,
    where: str = "formula",
) -> dict[str, list[Bound]]:
    """The uses of each parameter in ``params`` and the direction the formula's robustness moves in it.

    Args:
        formula: AST or text.
        params: the parameters to analyse (free thresholds).
        known: values of fixed parameters (they count as constants).
        where: label for error messages (e.g. ``spec 'roll_limit'``).

    Returns:
        param -> list of :class:`Bound`, one per predicate margin it appears in.

    Raises:
        FitError: a parameter is not linear with a constant coefficient in some margin, cancels
            out, or is a ceiling in one place and a floor in another.
    """
    if isinstance(formula, str):
        formula = parse_formula(formula)
    known = dict(known or {})
    wanted = set(params)
    uses: dict[str, list[Bound]] = {p: [] for p in params}

    def visit(f: ast.Formula, polarity: float, windows: tuple | None = ()) -> None:
        if isinstance(f, ast.Compare):
            for op, lhs, rhs in zip(f.ops, f.terms, f.terms[1:]):
                names = {n.name for t in (lhs, rhs) for n in ast.walk(t) if isinstance(n, ast.Var)}
                for p in sorted(wanted & names):
                    pred = f"{format_node(lhs)} {op} {format_node(rhs)}"
                    al, rl = _linear(lhs, p, known, where)
                    ar, rr = _linear(rhs, p, known, where)
                    if op[0] == "<":  # margin = rhs - lhs = (ar - al) p + (rr - rl)
                        coef, num = ar - al, ast.BinOp("-", rl, rr)
                    else:  # margin = lhs - rhs = (al - ar) p + (rl - rr)
                        coef, num = al - ar, ast.BinOp("-", rr, rl)
                    if coef == 0:
                        raise FitError(f"{where}: parameter {p!r} cancels out of '{pred}', so it cannot be fitted")
                    others = sorted(
                        n.name for n in ast.walk(num) if isinstance(n, ast.Var) and n.name in wanted
                    )
                    if others:
                        raise FitError(
                            f"{where}: parameter {p!r} is compared with an expression that contains the free "
                            f"parameter(s) {others} in '{pred}'; fix all but one of them (fit: fixed)"
                        )
                    expr = _simplify(ast.BinOp("/", num, ast.Num(coef)))
                    side = "upper" if polarity * coef > 0 else "lower"
                    uses[p].append(Bound(p, side, expr, pred, windows))
            return
        if isinstance(f, ast.Not):
            visit(f.operand, -polarity, windows)
        elif isinstance(f, ast.Implies):
            visit(f.left, -polarity, windows)
            visit(f.right, polarity, windows)
        elif isinstance(f, (ast.Always, ast.Eventually)):
            # "holds throughout the window": G under positive polarity, F under negative (¬F¬ = G)
            throughout = isinstance(f, ast.Always) == (polarity > 0)
            inner = windows + ((f.lo, f.hi),) if throughout and windows is not None else None
            visit(f.operand, polarity, inner)
        else:
            for child in ast.children(f):
                visit(child, polarity, windows)

    visit(formula, 1.0)
    for p, bounds in uses.items():
        sides = {b.side for b in bounds}
        if len(sides) > 1:
            ups = "; ".join(f"'{b.predicate}'" for b in bounds if b.side == "upper")
            lows = "; ".join(f"'{b.predicate}'" for b in bounds if b.side == "lower")
            raise FitError(
                f"{where}: parameter {p!r} is a ceiling in {ups} but a floor in {lows}; the spec is not "
                "monotone in it (use two parameters)"
            )
    return uses


# ------------------------------------------------------------------------------------------
# Evaluating expressions on NumPy data.


def _rank(e: ast.Expr, shapes: Mapping[str, tuple[int, ...]]) -> int:
    return max((len(shapes[n.name]) for n in ast.walk(e) if isinstance(n, ast.Var) and n.name in shapes), default=0)


def eval_expr(
    e: ast.Expr,
    signals: Mapping[str, np.ndarray],
    params: Mapping[str, float],
    shapes: Mapping[str, tuple[int, ...]] | None = None,
) -> np.ndarray:
    """Value of an expression on arrays (float64).

    Args:
        e: the expression.
        signals: name -> [..., T, *shape] arrays.
        params: name -> value for parameters.
        shapes: component shape per signal (default: scalars).

    Returns:
        [..., T, *components] where components is the shape of the highest-rank signal used
        (lower-rank signals get trailing singleton axes, as in the STL engine).
    """
    shapes = shapes or {n: () for n in signals}
    rank = _rank(e, shapes)

    def go(x):
        if isinstance(x, ast.Num):
            return np.float64(x.value)
        if isinstance(x, ast.Var):
            if x.name in signals:
                a = np.asarray(signals[x.name], np.float64)
                own = len(shapes.get(x.name, ()))
                return a.reshape(a.shape + (1,) * (rank - own))
            if x.name in params:
                return np.float64(params[x.name])
            raise FitError(f"'{x.name}' is neither a signal in the data nor a parameter with a value")
        if isinstance(x, ast.Neg):
            return -go(x.operand)
        if isinstance(x, ast.BinOp):
            a, b = go(x.left), go(x.right)
            with np.errstate(divide="ignore", invalid="ignore"):
                return {"+": np.add, "-": np.subtract, "*": np.multiply, "/": np.divide}[x.op](a, b)
        if isinstance(x, ast.Call):
            args = [go(a) for a in x.args]
            if x.fn == "abs":
                return np.abs(args[0])
            fn = np.minimum if x.fn == "min" else np.maximum
            out = args[0]
            for a in args[1:]:
                out = fn(out, a)
            return out
        raise TypeError(x)

    try:
        return go(e)
    except ValueError as exc:  # broadcasting of incompatible vector signals
        raise FitError(f"cannot evaluate '{format_node(e)}': {exc}") from None


# ------------------------------------------------------------------------------------------
# Fitting a spec set.


def _no_samples_reason(spec: Spec, dataset: Dataset, regimes: Sequence[str], start: int) -> str:
    """Why the spec's regimes hold no valid sample (empty string if they hold some)."""
    parts = []
    for r in regimes:
        d = dataset.regimes[r]
        valid = d.valid(start)
        if valid.any():
            return ""
        dead = int((~valid.any(axis=1)).sum())
        parts.append(
            f"in regime {r}, {dead} of {d.num_trajectories} trajectories end before step {start}"
            if d.steps > start else f"in regime {r}, trajectories have {d.steps} steps, none at or after step {start}"
        )
    return "; ".join(parts) + " (the first step that counts is max(warmup, lookback))"


def _today() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def windowed_worst(values: np.ndarray, lo: int, hi: int, side: str) -> np.ndarray:
    """[N, T] -> [N, T]: at step t the worst value over steps t − hi .. t − lo (the largest for a
    ceiling, the smallest for a floor), over the steps that exist (an episode's first steps see a
    shorter window, as the STL engine's)."""
    worst = np.maximum if side == "upper" else np.minimum
    n, t = values.shape
    out = np.full_like(values, -np.inf if side == "upper" else np.inf)
    for k in range(lo, hi + 1):  # windows are short (tens of steps): a shifted extremum per lag
        if k < t:
            out[:, k:] = worst(out[:, k:], values[:, : t - k])
    missing = np.isinf(out)  # t < lo: no sample in the window yet; never a valid step (t >= lookback)
    out[missing] = values[missing]
    return out


def _bounded_samples(data: RegimeData, bounds: Sequence[Bound], start: int, known: Mapping[str, float],
                     shapes: Mapping[str, tuple[int, ...]], side: str, resolve: Callable[[ast.Bound], int],
                     over: str) -> np.ndarray:
    """[K] values of the bounded expressions at one regime's valid steps, all uses pooled.

    A vector expression is reduced to its worst component per sample (max for a ceiling, min for a
    floor): the predicate holds only when every component does. With ``over="window"`` each sample
    is then the worst value over the window the spec needs the predicate to hold in (:meth:`Bound.window`).
    """
    mask = data.valid(start)
    worst = np.max if side == "upper" else np.min
    out = []
    for b in bounds:
        names = {n.name for n in ast.walk(b.expr) if isinstance(n, ast.Var) and n.name in shapes}
        v = eval_expr(b.expr, {n: data.signals[n] for n in names}, known, shapes)
        components = np.shape(v)[mask.ndim:] if np.ndim(v) >= mask.ndim else ()
        v = np.broadcast_to(v, mask.shape + components)
        if components:
            v = worst(v.reshape(mask.shape + (-1,)), axis=-1)
        window = b.window(resolve) if over == "window" else None
        if window is not None and window != (0, 0):
            v = windowed_worst(np.asarray(v, np.float64), *window, side)
        out.append(v[mask])
    return np.concatenate(out)


def _window_resolver(spec: Spec, horizon: int) -> Callable[[ast.Bound], int]:
    def resolve(b: ast.Bound) -> int:
        if isinstance(b, int):
            return b
        return int(horizon) if b == "H" else int(spec.params[b].value)
    return resolve


def _over_text(bounds: Sequence[Bound], resolve, over: str) -> str:
    windows = {b.window(resolve) if over == "window" else None for b in bounds}
    if windows <= {None, (0, 0)}:
        return "per step"
    return "; ".join(sorted(f"worst over steps t-{w[1]}..t-{w[0]}" if w not in (None, (0, 0)) else "per step"
                            for w in windows))


def fit_spec(
    spec: Spec,
    dataset: Dataset,
    config: FitConfig,
    horizon: int,
    setting: str = "ga",
) -> tuple[Spec, list[FitRow], list[str]]:
    """Fit the free parameters of one spec. Returns (fitted spec, rows, warnings).

    ``setting`` (``ga`` | ``mg``) decides how a shared spec combines regimes (module docstring, step 5).
    """
    where = f"spec {spec.name!r}"
    free = [n for n, r in spec.params.items() if r.fit != "fixed"]
    if not free:
        return spec, [], []
    known = {n: float(r.value) for n, r in spec.params.items() if r.fit == "fixed"}
    uses = infer_bounds(spec.ast, free, known, where)
    shapes = dataset.signal_shapes()
    warmup = spec_warmup(spec, config.warmup, config.tracking_warmup)
    start = valid_start(spec, horizon, warmup, shapes)
    params = dict(spec.params)
    rows: list[FitRow] = []
    warnings: list[str] = []
    try:
        regimes = spec_regimes(spec, dataset)
        short = _no_samples_reason(spec, dataset, regimes, start)
        if short:
            raise FitError(f"{where}: no valid samples to fit {', '.join(repr(p) for p in free)}: {short}")
    except FitError as exc:
        if not config.skip_unfittable:
            raise
        for p in free:
            rule = spec.params[p]
            params[p] = ParamRule(value=None, fit=rule.fit, quantile=rule.quantile, provenance={
                "skipped": str(exc), "data": dataset.data_hash, "date": _today()})
        warnings.append(f"{exc} -- left unfitted (--skip-unfittable); the filter will drop this spec")
        return dataclasses.replace(spec, params=params), rows, warnings
    for p in free:
        rule = spec.params[p]
        bounds = uses[p]
        if not bounds:
            raise FitError(f"{where}: parameter {p!r} is not used in any predicate, so there is nothing to fit")
        inferred = bounds[0].side
        side = inferred
        if rule.fit in ("upper", "lower"):
            side = rule.fit
            if side != inferred:
                warnings.append(
                    f"{where}: parameter {p!r} is a {'ceiling' if inferred == 'upper' else 'floor'} in the formula, "
                    f"but fit: {rule.fit} asks for the {rule.fit} quantile; using {rule.fit} as asked"
                )
        q = rule.quantile if rule.quantile is not None else (config.upper_q if side == "upper" else config.lower_q)
        used = [r for r in regimes if dataset.regimes[r].valid(start).any()]
        resolve = _window_resolver(spec, horizon)
        per_regime = {r: _bounded_samples(dataset.regimes[r], bounds, start, known, shapes, side, resolve,
                                          config.quantile_over) for r in used}
        pooled = np.concatenate(list(per_regime.values())) if per_regime else np.zeros(0)
        bad = ~np.isfinite(pooled)
        if bad.any():
            raise FitError(
                f"{where}: the expression bounded by {p!r} ('{bounds[0].text}') is NaN/inf on {int(bad.sum())} "
                "expert samples (division by a signal that is zero?)"
            )
        exprs = sorted({b.text for b in bounds})
        provenance = {
            "data": dataset.data_hash,
            "quantile": float(q),
            "side": side,
            "expression": exprs[0] if len(exprs) == 1 else exprs,
            "regimes": used,
            "samples": int(pooled.size),
            "horizon": horizon,
            "warmup": warmup,
            "from_step": start,
            "over": _over_text(bounds, resolve, config.quantile_over),
            "date": _today(),
        }
        values = None
        if setting == "mg" and spec.mode is None and len(used) > 1:
            by_regime = {r: float(np.quantile(v, q)) for r, v in per_regime.items()}
            value = max(by_regime.values()) if side == "upper" else min(by_regime.values())
            provenance["per_regime"] = by_regime
            provenance["samples_per_regime"] = {r: int(v.size) for r, v in per_regime.items()}
            if config.shared_params == "per-regime":
                values = by_regime
                provenance["combine"] = "per regime (value: the loosest of them)"
            else:
                provenance["combine"] = "loosest of the per-regime quantiles"
        else:
            value = float(np.quantile(pooled, q))
        provenance["at_data_extreme"] = bool(value == (pooled.max() if side == "upper" else pooled.min()))
        params[p] = ParamRule(value=value, fit=rule.fit, quantile=rule.quantile, provenance=provenance,
                              values=values)
        rows.append(FitRow(spec.name, p, side, float(q), value, int(pooled.size), tuple(used), ", ".join(exprs)))
    return dataclasses.replace(spec, params=params), rows, warnings


def fit_spec_set(spec_set: SpecSet, dataset: Dataset, config: FitConfig = FitConfig()) -> FitResult:
    """Fit every free parameter of every spec (active or dropped) to ``dataset``.

    Returns:
        :class:`FitResult` with the fitted spec set (its ``horizon`` set to the one used, each spec's
        robustness ``scale``, and ``metadata.fit`` describing the run), one row per fitted value, and
        warnings.

    Raises:
        FitError: naming the spec and parameter (non-monotone use, signal missing from the data,
            no data for a spec's regime, no valid samples, NaN).
    """
    horizon = resolved_horizon(config.horizon, spec_set)
    check_against_data(spec_set, dataset)
    for spec in spec_set.specs:
        if spec.mode is not None and spec.mode not in GAITS:
            raise FitError(f"spec {spec.name!r}: unknown mode {spec.mode!r}")
    specs, rows, warnings = [], [], []
    for spec in spec_set.specs:
        fitted, r, w = fit_spec(spec, dataset, config, horizon, spec_set.setting)
        specs.append(fitted)
        rows += r
        warnings += w
    metadata: dict[str, Any] = dict(spec_set.metadata)
    metadata["fit"] = {
        "data": dataset.data_hash,
        "data_path": config.data_label or str(dataset.path),
        "expert": dict(dataset.meta.get("expert") or {}),
        "regimes": {r: d.num_trajectories for r, d in dataset.regimes.items()},
        "signal_window": dataset.signal_window,
        "upper_q": config.upper_q,
        "lower_q": config.lower_q,
        "horizon": horizon,
        "warmup": config.warmup,
        **({"tracking_warmup": config.tracking_warmup} if config.tracking_warmup is not None else {}),
        "shared_params": config.shared_params,
        "date": _today(),
    }
    fitted_set = dataclasses.replace(spec_set, specs=tuple(specs), horizon=horizon, metadata=metadata)
    fitted_set = fit_scales(fitted_set, dataset, horizon, config.warmup, config.tracking_warmup)
    return FitResult(fitted_set, tuple(rows), tuple(warnings))
