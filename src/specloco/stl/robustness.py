"""Compile a formula once into pure JAX robustness functions, offline and online.

Time runs along the last axis of offline traces. A temporal operator ``G[a,b]`` / ``F[a,b]`` at step
t ranges over the samples t-b .. t-a **that exist**: at the start of a trace (or, online, of an
episode) a window covers only the samples since the start, and an empty window (t < a) has the
identity value, +inf for ``G`` and -inf for ``F`` — RTAMT's discrete-time rule.

Thresholds are runtime arguments (float32 array leaves), so refitting never recompiles; window
bounds are static and fixed at compile time.

Online, every temporal node keeps a delay line of ``a`` samples and a van Herk / Gil-Werman block
structure over its ``b - a + 1`` samples: blocks of ``B = ⌊W/2⌋`` samples, a running prefix of the
current block, the aggregate of the previous block and the suffix aggregates of the block before,
computed one element per step while the next block fills. Each step therefore does a fixed amount of
work, whatever the window length. Block positions follow a clock shared by a batch of streams, so a
batched step reads and writes whole buffer rows (dense slice updates, no per-stream scatter); a
stream's reset only changes which stored samples count as part of its episode.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Collection, Mapping
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from specloco.stl import ast, kernels
from specloco.stl.errors import SpecError, TraceError, UnboundParameterError, WindowError
from specloco.stl.parse import parse_formula
from specloco.stl.printer import format_formula
from specloco.stl.semantics import Semantics
from specloco.stl.specset import Spec

DEFAULT_MAX_WINDOW = 10_000


def _float():
    """float32, or float64 when JAX's x64 mode is on (used by the RTAMT reference tests)."""
    return jnp.result_type(float)


def _resolve_bound(b: ast.Bound, windows: Mapping[str, int], where: str) -> int:
    if isinstance(b, int):
        return b
    if b not in windows:
        raise UnboundParameterError([b], where=f"{where}: window bound")
    value = windows[b]
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    if not isinstance(value, (int, np.integer)) or isinstance(value, bool) or value < 0:
        raise WindowError(f"{where}: window bound {b!r} = {value!r} must be a non-negative integer (control steps)")
    return int(value)


def resolve_windows(formula: ast.Formula, windows: Mapping[str, int], where: str = "formula") -> ast.Formula:
    """Replace symbolic window bounds (``H``, ...) by integers from ``windows``."""

    def go(f):
        if isinstance(f, (ast.Always, ast.Eventually)):
            lo = _resolve_bound(f.lo, windows, where)
            hi = _resolve_bound(f.hi, windows, where)
            if lo > hi:
                raise WindowError(f"{where}: window [{lo},{hi}] is empty (lower bound > upper bound)")
            return type(f)(lo, hi, go(f.operand))
        if isinstance(f, ast.Not):
            return ast.Not(go(f.operand))
        if isinstance(f, (ast.And, ast.Or)):
            return type(f)(tuple(go(o) for o in f.operands))
        if isinstance(f, ast.Implies):
            return ast.Implies(go(f.left), go(f.right))
        return f

    return go(formula)


def lookback(formula: ast.Formula) -> int:
    """How many past steps the formula's value at t depends on (sum of nested upper bounds)."""
    if isinstance(formula, (ast.Always, ast.Eventually)):
        return int(formula.hi) + lookback(formula.operand)
    if isinstance(formula, ast.Compare):
        return 0
    return max((lookback(c) for c in ast.children(formula)), default=0)


# ------------------------------------------------------------------------------------------
# Shared (time-agnostic) evaluation of predicates and Boolean structure.


class _Evaluator:
    """Evaluates expressions and non-temporal formula nodes on arrays of shape [..., *components]."""

    def __init__(self, compiled: "CompiledFormula", signals, params, offline: bool):
        self.c = compiled
        self.signals = signals
        self.params = params
        self.offline = offline

    def min_of(self, values, sem: Semantics):
        """Semantic min of same-shape arrays. Offline: the elementwise kernel (with its gradient);
        online: stack, then reduce, which measured faster inside the step under PPO."""
        if self.offline:
            return kernels.min_of(sem, values)
        return sem.min(jnp.stack(values, -1))

    def max_of(self, values, sem: Semantics):
        return -self.min_of([-v for v in values], sem)

    def rank(self, e: ast.Expr) -> int:
        if isinstance(e, ast.Var):
            return len(self.c.signal_shapes.get(e.name, ())) if e.name in self.c.signal_shapes else 0
        return max((self.rank(x) for x in ast.children(e)), default=0)

    def expr(self, e: ast.Expr, rank: int):
        """Value of ``e`` padded with trailing singleton axes up to ``rank`` component axes."""
        if isinstance(e, ast.Num):
            return jnp.asarray(e.value, _float())
        if isinstance(e, ast.Var):
            if e.name in self.c.signal_shapes:
                x = self.signals[e.name]
                own = len(self.c.signal_shapes[e.name])
                return x.reshape(x.shape + (1,) * (rank - own))
            return self.params[e.name]
        if isinstance(e, ast.Neg):
            return -self.expr(e.operand, rank)
        if isinstance(e, ast.BinOp):
            a, b = self.expr(e.left, rank), self.expr(e.right, rank)
            return {"+": jnp.add, "-": jnp.subtract, "*": jnp.multiply, "/": jnp.divide}[e.op](a, b)
        if isinstance(e, ast.Call):
            args = [self.expr(a, rank) for a in e.args]
            if e.fn == "abs":
                return jnp.abs(args[0])
            out = args[0]
            for a in args[1:]:
                out = jnp.minimum(out, a) if e.fn == "min" else jnp.maximum(out, a)
            return out
        raise TypeError(e)

    def compare(self, f: ast.Compare, sem: Semantics):
        rank = max(self.rank(t) for t in f.terms)
        terms = [self.expr(t, rank) for t in f.terms]
        margins = []
        for op, lhs, rhs in zip(f.ops, terms, terms[1:]):
            margins.append(rhs - lhs if op[0] == "<" else lhs - rhs)
        shape = jnp.broadcast_shapes(*(jnp.shape(m) for m in margins))
        margins = [jnp.broadcast_to(m, shape).astype(_float()) for m in margins]
        value = margins[0] if len(margins) == 1 else self.min_of(margins, sem)
        if rank:  # a predicate over vector signals is the conjunction over their components
            value = sem.min(value.reshape(value.shape[: value.ndim - rank] + (-1,)))
        return value

    def boolean(self, f, values, sem: Semantics):
        """Combine child values of a non-temporal node."""
        if isinstance(f, ast.Not):
            return -values[0]
        if isinstance(f, ast.And):
            return self.min_of(values, sem)
        if isinstance(f, ast.Or):
            return self.max_of(values, sem)
        if isinstance(f, ast.Implies):
            return self.max_of([-values[0], values[1]], sem)
        raise TypeError(f)


# ------------------------------------------------------------------------------------------
# Online state.


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class MonitorState:
    """Online monitor state for one formula.

    Attributes:
        start: [*batch] int32, the clock at each stream's last reset (``clock - start`` samples of
            its episode have been seen).
        clock: [] int32, samples seen since :meth:`CompiledFormula.init`, shared by the batch. Ring
            buffer slots follow the clock (through the nodes' phases), so every stream of a batch
            reads and writes the same slot and a step is a dense slice update, not a scatter.
        nodes: per temporal node (pre-order), a dict of ring buffers [L, *batch] (ring axis first, so
            a step touches contiguous rows), block aggregates [*batch] and the shared clock's phases
            within the ring buffers, [] int32.
    """

    start: jax.Array
    clock: jax.Array
    nodes: tuple

    @property
    def count(self) -> jax.Array:
        """[*batch] int32, samples seen since each stream's last reset."""
        return self.clock - self.start


def _block_size(width: int) -> int:
    return width // 2 if width >= 2 else 0


def _node_state(sem: Semantics, lo: int, width: int) -> dict:
    """Ring buffers (delay line of ``lo``, raw and suffix rows of two blocks each), the three block
    aggregates, and the buffer values the next step reads (``next_*``, read ahead; see _window_step)."""
    b = _block_size(width)
    ident = sem.identity((), _float())
    state: dict[str, Any] = {}
    if lo:
        state.update(delay=sem.identity((lo,), _float()), next_delayed=ident)
    if b:
        state.update(raw=sem.identity((2 * b,), _float()), suffix=sem.identity((2 * b,), _float()))
        state.update(prefix=ident, block=ident, acc=ident, next_raw=ident, next_suffix=ident)
    return state


def _node_phases(lo: int, width: int) -> dict:
    """The clock modulo the delay length and modulo two blocks, kept as scalars that advance by a
    compare and select. Deriving them from the clock by integer division instead costs XLA a
    separate small kernel per quotient on every step."""
    b = _block_size(width)
    zero = jnp.zeros((), jnp.int32)
    return {**({"delay_phase": zero} if lo else {}), **({"phase": zero} if b else {})}


def _where(cond, a: tuple, b: tuple):
    return tuple(jnp.where(cond, x, y) for x, y in zip(a, b))


def _read(buf: tuple, slot) -> tuple:
    return tuple(jax.lax.dynamic_index_in_dim(x, slot, axis=0, keepdims=False) for x in buf)


def _write(buf: tuple, slot, elem: tuple) -> tuple:
    return tuple(jax.lax.dynamic_update_index_in_dim(x, v, slot, axis=0) for x, v in zip(buf, elem))


def _advance(phase, period: int):
    """(phase + 1) mod period, without an integer division (see _node_state)."""
    return jnp.where(phase == period - 1, 0, phase + 1)


def _positions(width: int, phase):
    """Block parity, position p, mirrored position q and older-suffix start ps at ``phase``."""
    b = _block_size(width)
    odd = phase >= b
    p = phase - jnp.where(odd, b, 0)
    return odd.astype(jnp.int32), p, b - 1 - p, p + 1 - (width - 2 * b)


def _window_step(sem: Semantics, lo: int, width: int, state: dict, value, n):
    """Push ``value`` (the operand at the current clock) and return (state, aggregate of the window).

    Blocks are aligned to the clock shared by the batch (its phases are in ``state``); ``n``
    [*batch] (samples since each stream's reset) decides which stored samples still belong to the
    stream's episode. A stored aggregate is used only if all its samples are valid, or if it was
    computed after the reset with the invalid ones masked out; everything else is replaced by the
    identity, so a reset costs nothing extra.

    The three buffer reads a step needs are done at the end of the previous step, after its writes
    (``next_*``): with no read before the writes, XLA updates the buffers in place instead of
    copying them every step, which would make the cost grow with the window.
    """
    b = _block_size(width)
    value = jnp.broadcast_to(value, jnp.shape(n))
    elem = sem.lift(value)
    if width == 1 and lo == 0:
        return {}, value
    ident = sem.identity((), value.dtype)
    new: dict[str, Any] = {}
    if lo > 0:
        slot, next_slot = state["delay_phase"], _advance(state["delay_phase"], lo)
        new["delay"] = _write(state["delay"], slot, elem)
        new["next_delayed"] = _read(new["delay"], next_slot)  # pushed lo - 1 steps ago
        new["delay_phase"] = next_slot
        entering = _where(n >= lo, state["next_delayed"], ident)
    else:
        entering = elem
    if b:
        odd, p, q, ps = _positions(width, state["phase"])
        raw_q, suffix_ps = state["next_raw"], state["next_suffix"]  # raw_q was pushed 2p + 1 steps ago
        starts_block = p == 0
        fresh = n == 0
        block = _where(fresh, ident, _where(starts_block, state["prefix"], state["block"]))
        prefix = sem.combine(_where(starts_block | fresh, ident, state["prefix"]), entering)
        # One more suffix aggregate of the previous block, walking backwards from its end.
        acc = sem.combine(_where(n >= 2 * p + 1, raw_q, ident), _where(starts_block, ident, state["acc"]))
        # Block k-2's suffixes were computed during block k-1: valid if block k-2 ends inside the episode.
        older = _where((ps < b) & (n >= p + b + 1), suffix_ps, ident)
        total = sem.combine(sem.combine(older, block), prefix)
        raw = _write(state["raw"], odd * b + p, entering)
        suffix = _write(state["suffix"], (1 - odd) * b + q, acc)
        phase1 = _advance(state["phase"], 2 * b)
        odd1, _, q1, ps1 = _positions(width, phase1)
        new.update(
            raw=raw, suffix=suffix, prefix=prefix, block=block, acc=acc, phase=phase1,
            next_raw=_read(raw, (1 - odd1) * b + q1),
            next_suffix=_read(suffix, odd1 * b + jnp.minimum(ps1, b - 1)),
        )
    else:
        total = entering
    return new, sem.lower(total)


# ------------------------------------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class CompiledFormula:
    """A formula with resolved windows, bound to a signal set and a semantics.

    Use :func:`compile_formula` to build one. All methods are pure and jit/vmap-able.

    Attributes:
        formula: the AST with integer windows.
        signal_shapes: component shape of each signal the formula reads (``()`` for scalars).
        params: names of the threshold parameters the formula needs, sorted.
        semantics: min/max semantics.
        lookback: number of past steps a value depends on.
    """

    formula: ast.Formula
    signal_shapes: Mapping[str, tuple]
    params: tuple[str, ...]
    semantics: Semantics
    lookback: int

    @property
    def signals(self) -> tuple[str, ...]:
        return tuple(sorted(self.signal_shapes))

    def _check_params(self, params: Mapping[str, Any]) -> dict:
        missing = [p for p in self.params if p not in params]
        if missing:
            raise UnboundParameterError(missing, where=f"formula '{_short(self.formula)}'")
        return {p: jnp.asarray(params[p], _float()) for p in self.params}

    def _check_signals(self, signals: Mapping[str, Any]) -> dict:
        out = {}
        for name in self.signal_shapes:
            if name not in signals:
                raise TraceError(f"signal {name!r} is missing from the data (formula '{_short(self.formula)}')")
            out[name] = jnp.asarray(signals[name], _float())
        return out

    # --- offline ----------------------------------------------------------------------------
    def robustness(self, signals: Mapping[str, Any], params: Mapping[str, Any] | None = None) -> jax.Array:
        """Robustness at every step of every trace.

        Args:
            signals: name -> array of shape [..., T, *signal_shape] (time on the axis before the
                signal's own components).
            params: name -> scalar threshold (a float or 0-d array).

        Returns:
            [..., T] float32 robustness.
        """
        params = self._check_params(params or {})
        signals = self._check_signals(signals)
        ev = _Evaluator(self, signals, params, offline=True)
        sem = self.semantics

        def go(f):
            if isinstance(f, ast.Compare):
                return ev.compare(f, sem)
            if isinstance(f, (ast.Always, ast.Eventually)):
                sign = 1.0 if isinstance(f, ast.Always) else -1.0
                return sign * kernels.sliding_min(sem, sign * go(f.operand), f.lo, f.hi)
            return ev.boolean(f, [go(c) for c in ast.children(f)], sem)

        return go(self.formula)

    # --- online -----------------------------------------------------------------------------
    def init(self, batch_shape: tuple[int, ...] = ()) -> MonitorState:
        """Fresh online state (no history) for a batch of independent streams."""
        temporal = (ast.Always, ast.Eventually)
        windows = [(f.lo, f.hi - f.lo + 1) for f in ast.walk(self.formula) if isinstance(f, temporal)]
        # Ring axis first, batch after: a step then reads and writes contiguous rows.
        batch, extra = tuple(batch_shape), (None,) * len(batch_shape)
        buffers = [_node_state(self.semantics, lo, w) for lo, w in windows]
        buffers = jax.tree.map(lambda x: jnp.broadcast_to(x[(..., *extra)], jnp.shape(x) + batch), buffers)
        nodes = tuple({**buf, **_node_phases(lo, w)} for buf, (lo, w) in zip(buffers, windows))
        return MonitorState(jnp.zeros(tuple(batch_shape), jnp.int32), jnp.zeros((), jnp.int32), nodes)

    def update(
        self,
        state: MonitorState,
        signals: Mapping[str, Any],
        params: Mapping[str, Any] | None = None,
        reset: jax.Array | None = None,
    ) -> tuple[MonitorState, jax.Array]:
        """Push one sample per stream and return the robustness at that sample.

        Args:
            state: from :meth:`init` or a previous update; leading axes are the batch.
            signals: name -> [*batch, *signal_shape] values at this step.
            params: name -> scalar threshold.
            reset: optional [*batch] bool; where True the history is cleared before this sample,
                so it is the first sample of a new episode.

        Returns:
            (new_state, robustness [*batch]).
        """
        params = self._check_params(params or {})
        signals = self._check_signals(signals)
        start = state.start if reset is None else jnp.where(reset, state.clock, state.start)
        n = state.clock - start
        ev = _Evaluator(self, signals, params, offline=False)
        sem = self.semantics
        new_nodes = []
        nodes = iter(state.nodes)

        def go(f):
            if isinstance(f, ast.Compare):
                return ev.compare(f, sem)
            if isinstance(f, (ast.Always, ast.Eventually)):
                node_state = next(nodes)  # pre-order: this node's state precedes its children's
                slot = len(new_nodes)
                new_nodes.append(None)
                child = go(f.operand)
                sign = 1.0 if isinstance(f, ast.Always) else -1.0
                ns, value = _window_step(sem, f.lo, f.hi - f.lo + 1, node_state, sign * child, n)
                new_nodes[slot] = ns
                return sign * value
            return ev.boolean(f, [go(c) for c in ast.children(f)], sem)

        rho = jnp.broadcast_to(go(self.formula), n.shape)
        return MonitorState(start, state.clock + 1, tuple(new_nodes)), rho


def _short(f: ast.Formula) -> str:
    text = format_formula(f)
    return text if len(text) <= 60 else text[:57] + "..."


def compile_formula(
    formula: ast.Formula | str,
    signals: Collection[str] | Mapping[str, tuple],
    *,
    windows: Mapping[str, int] | None = None,
    horizon: int | None = None,
    semantics: Semantics | str = "exact",
    max_window: int = DEFAULT_MAX_WINDOW,
    where: str = "formula",
) -> CompiledFormula:
    """Bind a formula to signals, windows and semantics.

    Args:
        formula: AST or text.
        signals: the known signals: names (all scalar) or name -> component shape (``(12,)`` for
            the joint torques). Identifiers not in ``signals`` are threshold parameters.
        windows: values of symbolic window bounds, e.g. ``{"h": 5}``.
        horizon: shorthand for ``windows["H"]``, the robustness horizon.
        semantics: ``"exact"``, ``"softmin:BETA"``, ``"lse:TEMP"`` or a :class:`Semantics`.
        max_window: reject formulas whose lookback exceeds this many steps.
        where: a label (e.g. the spec name) used in error messages.

    Raises:
        SpecSyntaxError, UnboundParameterError, WindowError: with ``where`` in the message.
    """
    if isinstance(formula, str):
        formula = parse_formula(formula)
    if not isinstance(formula, ast.FORMULA_TYPES):
        raise SpecError(f"{where}: expected a formula, got {type(formula).__name__}")
    windows = dict(windows or {})
    if horizon is not None:
        windows["H"] = horizon
    resolved = resolve_windows(formula, windows, where)
    total = lookback(resolved)
    if total > max_window:
        raise WindowError(f"{where}: needs {total} steps of history, more than the limit of {max_window}")
    shapes = dict(signals) if isinstance(signals, Mapping) else {s: () for s in signals}
    names = ast.variables_in(resolved)
    used = {n: tuple(shapes[n]) for n in sorted(names) if n in shapes}
    params = tuple(sorted(names - set(shapes)))
    return CompiledFormula(resolved, used, params, Semantics.parse(semantics), total)


def compile_spec(spec: Spec, signals, *, horizon: int | None, semantics="exact", max_window: int = 10_000):
    """Compile a spec of a spec set: its window symbols come from its fixed parameters and ``horizon``.

    Raises the engine's typed errors with the spec's name in the message.
    """
    formula = spec.ast
    windows = {s: int(spec.params[s].value) for s in ast.window_symbols(formula) - {"H"} if s in spec.params}
    compiled = compile_formula(
        formula, signals, windows=windows, horizon=horizon, semantics=semantics,
        max_window=max_window, where=f"spec {spec.name!r}",
    )
    return compiled
