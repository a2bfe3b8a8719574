"""Text2Reward baseline: LLM-written ``compute_dense_reward(ctx)`` code, checked, sandboxed, then used.

The accepted format (see ``rewards/examples/t2r_example_*.py``)::

    def compute_dense_reward(ctx):
        track = jnp.exp(-jnp.square(ctx.vx_cmd - ctx.vx) / 0.25)
        upright = -ctx.tilt
        reward = 1.5 * track + 0.3 * upright - 1.0 * ctx.done
        return reward, {"track": track, "upright": upright}   # or just: return reward

``ctx`` is a read-only record with one field per registry signal (:mod:`specloco.env.signals`, arrays
of the registry shapes, one robot, one control step) plus ``dt`` (s), ``done`` (1.0 on a failure
step) and ``gait_mode`` (0 walking_trot, 1 trot, 2 bound, as float). The function returns a scalar
reward, or ``(reward, terms)`` with ``terms`` a dict of named scalars that are logged as
``t2r/<name>``. The reward is used as returned: no dt scaling (the paper's Text2Reward prompt asked
for none).

Code is accepted only after three checks, in this order:

1. **AST allow-list** (:func:`static_check`): no imports, no names or attributes starting with ``_``
   (so no ``__class__``/``__import__`` escapes), only the builtins in :data:`SAFE_BUILTINS`, attribute
   access only as ``jnp.<allowed function>``, ``jnp.linalg.norm``, ``<x>.<ctx field>`` or
   ``<array>.<allowed method>``; no ``exec``/``eval``/``open``/``getattr``/``globals`` (they are not
   allowed names), no ``lambda``, ``while``, ``try``, ``with``, ``class``, ``global``, f-strings,
   decorators or nested functions; ``for`` loops and comprehensions only over ``range(<literal>)`` or
   a literal tuple of at most :data:`MAX_LOOP` items, nested at most twice; no recursion (call cycles
   between the module's functions); array constructors only with literal shapes of at most
   :data:`MAX_ARRAY_ELEMENTS` elements; no sequence repetition, no huge literal powers.
2. **Trial** (:func:`run_trial`) in a child process with ``RLIMIT_AS`` (memory), ``RLIMIT_CPU`` and a
   wall-clock timeout: the code is executed with only ``jnp`` and the safe builtins in scope and
   ``jax.jit(jax.vmap(compute_dense_reward))`` is run on sample contexts built from the registry
   shapes (including an all-zero row: zero command, zero speed). Infinite loops, huge allocations,
   Python conditions on traced arrays and wrong return shapes are caught here.
3. **Finite outputs**: every reward and term of the trial must be finite.

:func:`check_reward_code` returns a :class:`CodeCheck` (accepted or the reason);
:func:`load_code_reward` turns an accepted file into a reward source for the env
(``specloco train --reward code:REWARD.py``).
"""

from __future__ import annotations

import ast
import dataclasses
import json
import os
import subprocess
import sys
import tempfile
import time
from collections import namedtuple
from collections.abc import Collection
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Mapping

from specloco.rewards.base import RewardError

FUNCTION_NAME = "compute_dense_reward"
MAX_SOURCE_CHARS = 30_000
MAX_LOOP = 16
MAX_LOOP_NESTING = 2
MAX_ARRAY_ELEMENTS = 100_000
MAX_STRING = 200
MAX_POW_EXPONENT = 64

#: Extra context fields (beyond the registry signals): name -> (shape, default value in the trial).
EXTRA_FIELDS: dict[str, tuple[tuple[int, ...], float]] = {"dt": ((), 0.02), "done": ((), 0.0), "gait_mode": ((), 0.0)}

ALLOWED_JNP = frozenset(
    """
    abs absolute add all any arccos arcsin arctan arctan2 argmax argmin array asarray average clip concatenate
    cos cosh cumsum deg2rad divide dot exp expm1 float32 floor ceil heaviside hypot int32 isfinite isnan
    linspace arange log log1p log2 logaddexp logical_and logical_not logical_or logical_xor matmul max maximum
    mean median min minimum mod multiply nan_to_num negative ones ones_like pi power prod rad2deg reciprocal
    round e sign sin sinh sqrt square stack std subtract sum tan tanh take tile trace transpose var vdot where
    zeros zeros_like full full_like eye diag norm inf float64 bool_ greater greater_equal less less_equal
    equal not_equal exp2 fmax fmin abs clip
    """.split()
)
ALLOWED_JNP_SUBMODULES = {"linalg": frozenset({"norm"})}
ALLOWED_ARRAY_ATTRS = frozenset(
    {"sum", "mean", "max", "min", "prod", "std", "var", "clip", "shape", "ndim", "size", "T", "astype",
     "reshape", "squeeze", "ravel", "flatten", "dot", "argmax", "argmin", "any", "all", "real", "round"}
)
_CREATORS = {"zeros", "ones", "full", "eye", "arange", "linspace", "tile"}

#: Builtins visible to reward code (nothing that reaches objects, files or the interpreter).
SAFE_BUILTINS: dict[str, Any] = {
    "abs": abs, "min": min, "max": max, "float": float, "int": int, "bool": bool, "range": range,
    "len": len, "sum": sum, "round": round, "True": True, "False": False, "None": None,
}

_FORBIDDEN_NODES: dict[type, str] = {
    ast.Import: "imports are not allowed (jnp is already available)",
    ast.ImportFrom: "imports are not allowed (jnp is already available)",
    ast.Lambda: "lambda is not allowed; define a function with def",
    ast.While: "while loops are not allowed (use a for loop over range(N), N <= 16, or jnp operations)",
    ast.Try: "try/except is not allowed",
    ast.Raise: "raise is not allowed",
    ast.With: "with statements are not allowed",
    ast.AsyncWith: "async code is not allowed",
    ast.AsyncFor: "async code is not allowed",
    ast.AsyncFunctionDef: "async code is not allowed",
    ast.Await: "async code is not allowed",
    ast.ClassDef: "class definitions are not allowed",
    ast.Global: "global is not allowed",
    ast.Nonlocal: "nonlocal is not allowed",
    ast.Delete: "del is not allowed",
    ast.Yield: "generators (yield) are not allowed",
    ast.YieldFrom: "generators (yield) are not allowed",
    ast.JoinedStr: "f-strings are not allowed (strings are only for dict keys)",
    ast.Assert: "assert is not allowed (it needs a Python bool of a traced value)",
    ast.Starred: "star-unpacking is not allowed",
    ast.NamedExpr: "the walrus operator is not allowed",
}
for _name in ("TryStar", "Match", "TypeAlias"):
    if hasattr(ast, _name):
        _FORBIDDEN_NODES[getattr(ast, _name)] = f"{_name} statements are not allowed"


class RewardCodeError(RewardError):
    """Reward code that fails the checks; the message gives the reason (and the line)."""


@dataclass(frozen=True)
class TrialLimits:
    """Resource limits of the trial process.

    Attributes:
        memory_mib: address-space limit (``RLIMIT_AS``); JAX itself needs about 1 GiB of it.
        cpu_s: CPU-time limit (``RLIMIT_CPU``).
        wall_s: wall-clock limit (the child is killed after it).
        batch: sample contexts per trial (vmapped).
    """

    memory_mib: int = 3072
    cpu_s: int = 60
    wall_s: float = 90.0
    batch: int = 8


@dataclass(frozen=True)
class CodeCheck:
    """Outcome of :func:`check_reward_code`.

    Attributes:
        accepted: True when every check passed.
        stage: ``static``, ``trial`` or ``accepted``.
        reason: why it was rejected (``None`` when accepted).
        summary: trial statistics (reward range, terms, timings) when it ran.
    """

    accepted: bool
    stage: str
    reason: str | None
    summary: Mapping[str, Any] = dataclasses.field(default_factory=dict)


# --------------------------------------------------------------------------------------------------
# Context


def context_fields() -> tuple[tuple[str, tuple[int, ...]], ...]:
    """``(name, shape)`` of every ctx field: the registry signals, then :data:`EXTRA_FIELDS`."""
    from specloco.env.signals import SIGNALS

    out = [(n, tuple(s.shape)) for n, s in SIGNALS.items()]
    out += [(n, shape) for n, (shape, _) in EXTRA_FIELDS.items() if n not in SIGNALS]
    return tuple(out)


_CTX_TYPES: dict[tuple[str, ...], type] = {}


def context_type(names: tuple[str, ...] | None = None) -> type:
    """The read-only ctx record type (a NamedTuple, hence a JAX pytree that vmaps field-wise)."""
    names = names or tuple(n for n, _ in context_fields())
    if names not in _CTX_TYPES:
        _CTX_TYPES[names] = namedtuple("RewardContext", names)
    return _CTX_TYPES[names]


# --------------------------------------------------------------------------------------------------
# 1. Static check


class _Reject(Exception):
    def __init__(self, reason: str, node: ast.AST | None = None):
        line = getattr(node, "lineno", None)
        super().__init__(f"line {line}: {reason}" if line else reason)


def _int_literal(node: ast.AST) -> int | None:
    if isinstance(node, ast.Constant) and isinstance(node.value, int) and not isinstance(node.value, bool):
        return node.value
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
        v = _int_literal(node.operand)
        return -v if v is not None else None
    return None


def _shape_elements(node: ast.AST) -> int | None:
    v = _int_literal(node)
    if v is not None:
        return max(v, 0)
    if isinstance(node, (ast.Tuple, ast.List)):
        total = 1
        for e in node.elts:
            d = _int_literal(e)
            if d is None:
                return None
            total *= max(d, 0)
        return total
    return None


def _loop_count(it: ast.AST) -> int | None:
    if isinstance(it, ast.Call) and isinstance(it.func, ast.Name) and it.func.id == "range" and not it.keywords:
        vals = [_int_literal(a) for a in it.args]
        if not vals or any(v is None for v in vals) or len(vals) > 3:
            return None
        r = range(*vals)  # type: ignore[arg-type]
        return len(r)
    if isinstance(it, (ast.Tuple, ast.List)):
        return len(it.elts)
    return None


class _Checker(ast.NodeVisitor):
    def __init__(self, fields: frozenset[str], functions: frozenset[str], assigned: frozenset[str]):
        self.fields = fields
        self.functions = functions
        self.assigned = assigned
        self.loop_depth = 0
        self.calls: dict[str, set[str]] = {f: set() for f in functions}
        self.current: str | None = None

    def generic_visit(self, node: ast.AST) -> None:
        reason = _FORBIDDEN_NODES.get(type(node))
        if reason:
            raise _Reject(reason, node)
        super().generic_visit(node)

    # names and attributes
    def visit_Name(self, node: ast.Name) -> None:
        if node.id.startswith("_"):
            raise _Reject(f"name {node.id!r}: names starting with '_' are not allowed", node)
        if isinstance(node.ctx, ast.Load):
            if node.id not in self.assigned and node.id not in SAFE_BUILTINS and node.id != "jnp" and node.id not in self.functions:
                raise _Reject(f"name {node.id!r} is not allowed (only jnp, ctx fields, local variables and "
                              f"the builtins {', '.join(sorted(k for k in SAFE_BUILTINS if k[0].islower()))})", node)
        else:
            if node.id == "jnp" or node.id in SAFE_BUILTINS:
                raise _Reject(f"assigning to {node.id!r} is not allowed", node)

    def visit_Attribute(self, node: ast.Attribute) -> None:
        if node.attr.startswith("_"):
            raise _Reject(f"attribute {node.attr!r}: names starting with '_' are not allowed", node)
        if not isinstance(node.ctx, ast.Load):
            raise _Reject(f"assigning to attribute {node.attr!r} is not allowed (ctx is read-only)", node)
        base = node.value
        if isinstance(base, ast.Name) and base.id == "jnp":
            if node.attr not in ALLOWED_JNP and node.attr not in ALLOWED_JNP_SUBMODULES:
                raise _Reject(f"jnp.{node.attr} is not an allowed jnp function", node)
            return
        if isinstance(base, ast.Attribute) and isinstance(base.value, ast.Name) and base.value.id == "jnp":
            allowed = ALLOWED_JNP_SUBMODULES.get(base.attr)
            if allowed is None or node.attr not in allowed:
                raise _Reject(f"jnp.{base.attr}.{node.attr} is not allowed", node)
            return
        self.visit(base)  # innermost problems first: open('x').read() is rejected for open
        if node.attr not in self.fields and node.attr not in ALLOWED_ARRAY_ATTRS:
            raise _Reject(
                f"attribute {node.attr!r} is neither a ctx field nor an allowed array method "
                f"({', '.join(sorted(ALLOWED_ARRAY_ATTRS))})",
                node,
            )

    def visit_Subscript(self, node: ast.Subscript) -> None:
        if not isinstance(node.ctx, ast.Load):
            raise _Reject("item assignment is not allowed (arrays are immutable; build a new one)", node)
        self.generic_visit(node)

    # constants and operators
    def visit_Constant(self, node: ast.Constant) -> None:
        if isinstance(node.value, (bytes, bytearray)):
            raise _Reject("bytes literals are not allowed", node)
        if isinstance(node.value, str) and len(node.value) > MAX_STRING and not self._docstring(node):
            raise _Reject(f"string literal longer than {MAX_STRING} characters", node)
        if isinstance(node.value, int) and abs(node.value) > 10**12:
            raise _Reject(f"integer literal {node.value} is too large", node)

    def _docstring(self, node: ast.AST) -> bool:
        return getattr(node, "_is_docstring", False)

    def visit_BinOp(self, node: ast.BinOp) -> None:
        seqs = (ast.List, ast.Tuple, ast.ListComp, ast.Set, ast.Dict)
        for side in (node.left, node.right):
            if isinstance(side, seqs) or (isinstance(side, ast.Constant) and isinstance(side.value, str)):
                raise _Reject("arithmetic on Python sequences or strings is not allowed (use jnp arrays)", node)
        if isinstance(node.op, ast.Pow):
            e = node.right
            if isinstance(e, ast.Constant) and isinstance(e.value, (int, float)) and abs(e.value) > MAX_POW_EXPONENT:
                raise _Reject(f"power with exponent {e.value} is not allowed (at most {MAX_POW_EXPONENT})", node)
            if isinstance(e, ast.BinOp) and isinstance(e.op, ast.Pow):
                raise _Reject("nested powers (a ** b ** c) are not allowed", node)
        if isinstance(node.op, (ast.LShift,)):
            raise _Reject("bit shifts are not allowed", node)
        self.generic_visit(node)

    # calls
    def visit_Call(self, node: ast.Call) -> None:
        f = node.func
        if isinstance(f, ast.Name):
            if f.id.startswith("_"):
                raise _Reject(f"name {f.id!r}: names starting with '_' are not allowed", node)
            if f.id in self.functions:
                if self.current is not None:
                    self.calls[self.current].add(f.id)
            elif f.id not in SAFE_BUILTINS:
                raise _Reject(f"calling {f.id!r} is not allowed", node)
            elif f.id == "range" and self.loop_depth == 0 and not getattr(node, "_loop_iter", False):
                raise _Reject("range() is only allowed as the iterable of a for loop", node)
        elif isinstance(f, ast.Attribute):
            if isinstance(f.value, ast.Name) and f.value.id == "jnp" and f.attr in _CREATORS:
                self._check_creator(f.attr, node)
        else:
            raise _Reject("only named functions can be called", node)
        for kw in node.keywords:
            if kw.arg is None:
                raise _Reject("**kwargs unpacking is not allowed", node)
        self.generic_visit(node)

    def _check_creator(self, fn: str, node: ast.Call) -> None:
        limit = MAX_ARRAY_ELEMENTS
        if fn in ("zeros", "ones", "full", "eye"):
            size = _shape_elements(node.args[0]) if node.args else None
            if fn == "eye" and size is not None:
                size = size * size
        elif fn == "arange":
            vals = [_int_literal(a) for a in node.args]
            size = len(range(*vals)) if vals and all(v is not None for v in vals) and len(vals) <= 3 else None  # type: ignore[arg-type]
        elif fn == "linspace":
            size = _int_literal(node.args[2]) if len(node.args) >= 3 else 50
            for kw in node.keywords:
                if kw.arg == "num":
                    size = _int_literal(kw.value)
        else:  # tile
            size = _shape_elements(node.args[1]) if len(node.args) >= 2 else None
        if size is None:
            raise _Reject(f"jnp.{fn} needs a literal shape/size (so its memory is known)", node)
        if size > limit:
            raise _Reject(f"jnp.{fn} would create {size} elements (at most {limit})", node)

    # loops
    def _check_loop_iter(self, it: ast.AST, node: ast.AST) -> None:
        n = _loop_count(it)
        if n is None:
            raise _Reject(f"loops may only run over range(<literal>) or a literal tuple (at most {MAX_LOOP} items)", node)
        if n > MAX_LOOP:
            raise _Reject(f"loop of {n} iterations (at most {MAX_LOOP}; use jnp operations instead)", node)
        if isinstance(it, ast.Call):
            it._loop_iter = True  # type: ignore[attr-defined]

    def visit_For(self, node: ast.For) -> None:
        self._check_loop_iter(node.iter, node)
        if self.loop_depth + 1 > MAX_LOOP_NESTING:
            raise _Reject(f"loops nested more than {MAX_LOOP_NESTING} deep", node)
        self.loop_depth += 1
        self.generic_visit(node)
        self.loop_depth -= 1

    def _visit_comp(self, node: ast.AST) -> None:
        gens = node.generators  # type: ignore[attr-defined]
        if len(gens) + self.loop_depth > MAX_LOOP_NESTING:
            raise _Reject(f"comprehensions/loops nested more than {MAX_LOOP_NESTING} deep", node)
        for g in gens:
            if g.is_async:
                raise _Reject("async comprehensions are not allowed", node)
            self._check_loop_iter(g.iter, node)
        self.loop_depth += len(gens)
        self.generic_visit(node)
        self.loop_depth -= len(gens)

    visit_ListComp = _visit_comp
    visit_GeneratorExp = _visit_comp
    visit_DictComp = _visit_comp
    visit_SetComp = _visit_comp

    def visit_FunctionDef(self, node: ast.FunctionDef) -> None:
        if self.current is not None:
            raise _Reject("nested function definitions are not allowed; define helpers at top level", node)
        if node.decorator_list:
            raise _Reject("decorators are not allowed", node)
        a = node.args
        if a.vararg or a.kwarg or a.kwonlyargs or a.posonlyargs:
            raise _Reject(f"function {node.name!r}: only plain positional parameters are allowed", node)
        for d in a.defaults:
            if not isinstance(d, ast.Constant):
                raise _Reject(f"function {node.name!r}: default values must be literals", node)
        self.visit(node.args)
        self.current = node.name
        for stmt in node.body:
            self.visit(stmt)
        self.current = None

    def visit_arg(self, node: ast.arg) -> None:
        if node.arg.startswith("_"):
            raise _Reject(f"parameter {node.arg!r}: names starting with '_' are not allowed", node)

    def visit_Expr(self, node: ast.Expr) -> None:
        if isinstance(node.value, ast.Constant) and isinstance(node.value.value, str):
            node.value._is_docstring = True  # type: ignore[attr-defined]
        self.generic_visit(node)


def _assigned_names(tree: ast.Module) -> set[str]:
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            names.add(node.id)
        elif isinstance(node, ast.arg):
            names.add(node.arg)
    return names


def _strip_annotations(tree: ast.Module) -> None:
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef):
            node.returns = None
            for arg in node.args.args:
                arg.annotation = None
        if isinstance(node, ast.AnnAssign):
            node.annotation = ast.Constant(value=None)


def static_check(source: str, fields: Collection | None = None) -> ast.Module:
    """Parse and check ``source`` against the allow-list; returns the (annotation-free) tree.

    Raises:
        RewardCodeError: with the reason and the line.
    """
    if not isinstance(source, str) or not source.strip():
        raise RewardCodeError("the reward code is empty")
    if len(source) > MAX_SOURCE_CHARS:
        raise RewardCodeError(f"the reward code has {len(source)} characters (at most {MAX_SOURCE_CHARS})")
    if "\x00" in source:
        raise RewardCodeError("the reward code contains a NUL byte")
    try:
        tree = ast.parse(source, filename="<reward code>")
    except SyntaxError as err:
        raise RewardCodeError(f"line {err.lineno}: syntax error: {err.msg}") from None
    except (ValueError, RecursionError, MemoryError) as err:
        raise RewardCodeError(f"the reward code cannot be parsed: {type(err).__name__}") from None
    fields = frozenset(fields if fields is not None else (n for n, _ in context_fields()))
    functions: list[str] = []
    try:
        for stmt in tree.body:
            if isinstance(stmt, ast.FunctionDef):
                if stmt.name in functions:
                    raise _Reject(f"function {stmt.name!r} is defined twice", stmt)
                functions.append(stmt.name)
            elif isinstance(stmt, ast.Expr) and isinstance(stmt.value, ast.Constant) and isinstance(stmt.value.value, str):
                stmt.value._is_docstring = True  # type: ignore[attr-defined]
            elif isinstance(stmt, (ast.Assign, ast.AnnAssign)):
                value = stmt.value
                if value is None or not _is_literal(value):
                    raise _Reject("top-level assignments must be literal constants", stmt)
            elif type(stmt) in _FORBIDDEN_NODES:
                raise _Reject(_FORBIDDEN_NODES[type(stmt)], stmt)
            else:
                raise _Reject("only function definitions and literal constants are allowed at top level", stmt)
        if FUNCTION_NAME not in functions:
            raise _Reject(f"no function named {FUNCTION_NAME}(ctx) is defined")
        fn = next(s for s in tree.body if isinstance(s, ast.FunctionDef) and s.name == FUNCTION_NAME)
        if len(fn.args.args) != 1:
            raise _Reject(f"{FUNCTION_NAME} must take exactly one parameter (ctx)", fn)
        _strip_annotations(tree)
        checker = _Checker(fields, frozenset(functions), frozenset(_assigned_names(tree)))
        for stmt in tree.body:
            checker.visit(stmt)
        cycle = _find_cycle(checker.calls)
        if cycle:
            raise _Reject(f"recursion is not allowed ({' -> '.join(cycle)})")
    except _Reject as rej:
        raise RewardCodeError(str(rej)) from None
    except RecursionError:
        raise RewardCodeError("the reward code is nested too deeply") from None
    return tree


def _is_literal(node: ast.AST) -> bool:
    if isinstance(node, ast.Constant):
        return isinstance(node.value, (int, float, bool, type(None))) or (
            isinstance(node.value, str) and len(node.value) <= MAX_STRING
        )
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
        return _is_literal(node.operand)
    if isinstance(node, (ast.Tuple, ast.List)):
        return len(node.elts) <= 64 and all(_is_literal(e) for e in node.elts)
    return False


def _find_cycle(calls: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    stack: list[str] = []

    def dfs(f: str) -> list[str] | None:
        state[f] = 1
        stack.append(f)
        for g in sorted(calls.get(f, ())):
            if state.get(g) == 1:
                return stack[stack.index(g):] + [g]
            if g not in state:
                found = dfs(g)
                if found:
                    return found
        stack.pop()
        state[f] = 2
        return None

    for f in sorted(calls):
        if f not in state:
            found = dfs(f)
            if found:
                return found
    return None


def compile_reward_function(source: str, fields: Collection | None = None) -> Callable:
    """Static-check ``source`` and execute it with only ``jnp`` and :data:`SAFE_BUILTINS` in scope;
    returns ``compute_dense_reward``. Call only after :func:`check_reward_code` accepted the code."""
    import jax.numpy as jnp

    tree = static_check(source, fields)
    namespace: dict[str, Any] = {"__builtins__": dict(SAFE_BUILTINS), "jnp": jnp}
    code = compile(tree, "<reward code>", "exec")
    exec(code, namespace)  # noqa: S102 - the tree passed the allow-list; no builtins beyond SAFE_BUILTINS
    return namespace[FUNCTION_NAME]


# --------------------------------------------------------------------------------------------------
# 2./3. Trial


def sample_contexts(batch: int = 8, seed: int = 0) -> dict[str, Any]:
    """Batched sample values (numpy, ``[batch, *shape]``) for every ctx field.

    Row 0 is all zeros (zero command, robot at rest: catches unguarded divisions); row 1 holds large
    values; the rest are random within plausible ranges per unit.
    """
    import numpy as np

    from specloco.env.signals import SIGNALS

    rng = np.random.default_rng(seed)
    out: dict[str, Any] = {}
    for name, shape in context_fields():
        full = (batch, *shape)
        sig = SIGNALS.get(name)
        unit = sig.unit if sig is not None else ""
        if name == "dt":
            v = np.full(full, 0.02)
        elif name == "done":
            v = (rng.random(full) < 0.3).astype(float)
        elif name == "gait_mode":
            v = rng.integers(0, 3, full).astype(float)
        elif name.startswith("contact_") and name != "contact_count":
            v = (rng.random(full) < 0.5).astype(float)
        elif name == "contact_count":
            v = rng.integers(0, 5, full).astype(float)
        elif sig is not None and sig.kind == "window":
            v = rng.random(full)
        elif unit == "m":
            v = rng.uniform(0.0, 0.4, full)
        elif unit == "rad":
            v = rng.uniform(-0.6, 0.6, full)
        elif unit in ("m/s", "rad/s"):
            v = rng.uniform(-2.5, 2.5, full)
        elif unit.startswith("N"):
            v = rng.uniform(-18.0, 18.0, full)
        elif unit == "W":
            v = rng.uniform(0.0, 400.0, full)
        else:
            v = rng.uniform(0.0, 1.0, full)
        v = v.astype(np.float32)
        if batch > 0 and name != "dt":
            v[0] = 0.0
        if batch > 1 and name not in ("dt", "done", "gait_mode") and not name.startswith("contact_"):
            v[1] = v[1] * 4.0
        out[name] = v
    return out


def trial_in_process(source: str, batch: int = 8, seed: int = 0) -> dict[str, Any]:
    """Run the jit + vmap trial in this process (the child of :func:`run_trial` calls this).

    Returns a JSON-able dict: ``{"ok": True, ...statistics}`` or ``{"ok": False, "reason": ...}``.
    """
    import jax
    import jax.numpy as jnp
    import numpy as np

    t0 = time.perf_counter()
    try:
        fn = compile_reward_function(source)
    except RewardCodeError as err:
        return {"ok": False, "stage": "static", "reason": str(err)}
    except Exception as err:  # executing the definitions themselves failed
        return {"ok": False, "stage": "trial", "reason": f"defining the code failed: {type(err).__name__}: {err}"}
    names = tuple(n for n, _ in context_fields())
    Ctx = context_type(names)
    data = sample_contexts(batch, seed)
    ctx = Ctx(**{n: jnp.asarray(data[n]) for n in names})

    def one(c):
        out = fn(c)
        if isinstance(out, tuple):
            if len(out) != 2 or not isinstance(out[1], dict):
                raise _Shape("must return a reward or (reward, dict of terms)")
            reward, terms = out
        else:
            reward, terms = out, {}
        for k in terms:
            if not isinstance(k, str) or not k.isidentifier() or k.startswith("_"):
                raise _Shape(f"term name {k!r} is not an identifier")
        reward = jnp.asarray(reward)
        if reward.shape != ():
            raise _Shape(f"the reward has shape {reward.shape}; it must be a scalar per robot")
        tv = {}
        for k, v in terms.items():
            v = jnp.asarray(v)
            if v.shape != ():
                raise _Shape(f"term {k!r} has shape {v.shape}; terms must be scalars")
            tv[k] = v.astype(jnp.float32)
        return reward.astype(jnp.float32), tv

    try:
        reward, terms = jax.jit(jax.vmap(one))(ctx)
        reward = np.asarray(reward)
        terms = {k: np.asarray(v) for k, v in terms.items()}
    except _Shape as err:
        return {"ok": False, "stage": "trial", "reason": str(err)}
    except jax.errors.TracerBoolConversionError:
        return {"ok": False, "stage": "trial", "reason": "the code uses a Python if/and/or/min/max/bool() or a "
                "chained comparison on an array value, which cannot run under jit; use jnp.where, "
                "jnp.logical_and, jnp.minimum, jnp.maximum"}
    except (jax.errors.TracerIntegerConversionError, jax.errors.TracerArrayConversionError):
        return {"ok": False, "stage": "trial", "reason": "the code converts a traced array to a Python number "
                "(int()/float()/len()/indexing with an array); use jnp operations"}
    except jax.errors.ConcretizationTypeError:
        return {"ok": False, "stage": "trial", "reason": "the code needs a concrete value of a traced array "
                "(Python control flow on data), which cannot run under jit; use jnp.where"}
    except RecursionError:
        return {"ok": False, "stage": "trial", "reason": "recursion limit reached"}
    except MemoryError:
        return {"ok": False, "stage": "trial", "reason": "the code ran out of memory"}
    except Exception as err:
        msg = str(err).splitlines()[0][:300] if str(err) else ""
        return {"ok": False, "stage": "trial", "reason": f"running it under jit+vmap failed: {type(err).__name__}: {msg}"}
    bad = [] if np.all(np.isfinite(reward)) else ["reward"]
    bad += [f"term {k!r}" for k, v in terms.items() if not np.all(np.isfinite(v))]
    if bad:
        rows = sorted({int(i) for i in np.nonzero(~np.isfinite(reward))[0]}) if "reward" in bad else []
        where = f" (sample rows {rows}; row 0 is the all-zero context)" if rows else ""
        return {"ok": False, "stage": "trial",
                "reason": f"non-finite output (NaN or inf) in {', '.join(bad)}{where}; guard divisions and logs"}
    return {
        "ok": True,
        "terms": sorted(terms),
        "reward_min": float(reward.min()),
        "reward_max": float(reward.max()),
        "reward_mean": float(reward.mean()),
        "batch": int(batch),
        "trial_s": round(time.perf_counter() - t0, 3),
    }


class _Shape(Exception):
    pass


def _child_env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("JAX_COMPILATION_CACHE", "XLA_PYTHON_CLIENT"))}
    env["JAX_PLATFORMS"] = "cpu"
    env["JAX_ENABLE_COMPILATION_CACHE"] = "false"
    env["XLA_FLAGS"] = "--xla_force_host_platform_device_count=1"
    env["OMP_NUM_THREADS"] = "1"
    env["PYTHONHASHSEED"] = "0"
    src = str(Path(__file__).resolve().parents[2])
    env["PYTHONPATH"] = src + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    return env


def run_trial(source: str, limits: TrialLimits = TrialLimits(), *, skip_static: bool = False) -> dict[str, Any]:
    """Run :func:`trial_in_process` in a child process under the resource limits.

    Args:
        source: reward code.
        limits: memory / CPU / wall-clock limits.
        skip_static: do not repeat the static check in the child (only for testing the limits).

    Returns:
        the child's result dict, or ``{"ok": False, "reason": ...}`` when it was killed or timed out.
    """
    payload = json.dumps({"source": source, "batch": limits.batch, "skip_static": skip_static,
                          "memory_mib": limits.memory_mib, "cpu_s": limits.cpu_s})
    cmd = [sys.executable, "-I", "-c", _CHILD_BOOT]
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(
            cmd, input=payload, capture_output=True, text=True, timeout=limits.wall_s, env=_child_env(),
            cwd=tempfile.gettempdir(),
        )
    except subprocess.TimeoutExpired:
        return {"ok": False, "stage": "trial", "reason": f"the trial did not finish within {limits.wall_s:g} s "
                "(an endless loop or a very long compilation?)"}
    elapsed = time.perf_counter() - t0
    lines = [ln for ln in proc.stdout.splitlines() if ln.startswith("{")]
    if lines:
        try:
            result = json.loads(lines[-1])
            result["wall_s"] = round(elapsed, 3)
            return result
        except ValueError:
            pass
    err = proc.stderr or ""
    if proc.returncode in (-24, 152) or "SIGXCPU" in err or "CPU time limit" in err:
        reason = f"the trial exceeded the CPU-time limit of {limits.cpu_s} s (an endless loop?)"
    elif "MemoryError" in err or "bad_alloc" in err or "RESOURCE_EXHAUSTED" in err or "Cannot allocate" in err \
            or "out of memory" in err.lower() or proc.returncode in (-9, 137):
        reason = f"the trial exceeded the memory limit of {limits.memory_mib} MiB (a huge allocation?)"
    else:
        tail = err.strip().splitlines()[-1][:300] if err.strip() else f"exit code {proc.returncode}"
        reason = f"the trial process failed: {tail}"
    return {"ok": False, "stage": "trial", "reason": reason, "returncode": proc.returncode}


# The child: set limits first, then import JAX and run the trial. ``-I`` (isolated) ignores user
# site-packages and PYTHON* variables, so we add our source folder to sys.path explicitly.
_CHILD_BOOT = r"""
import json, resource, sys
cfg = json.loads(sys.stdin.read())
mem = int(cfg["memory_mib"]) * 2**20
resource.setrlimit(resource.RLIMIT_AS, (mem, mem))
resource.setrlimit(resource.RLIMIT_CPU, (int(cfg["cpu_s"]), int(cfg["cpu_s"]) + 1))
resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
import os
for p in os.environ.get("PYTHONPATH", "").split(os.pathsep):
    if p and p not in sys.path:
        sys.path.insert(0, p)
from specloco.rewards import code as _code
if cfg.get("skip_static"):
    _code.static_check = lambda source, fields=None: __import__("ast").parse(source)
try:
    result = _code.trial_in_process(cfg["source"], batch=int(cfg["batch"]))
except MemoryError:
    result = {"ok": False, "stage": "trial", "reason": "the code ran out of memory (memory limit %d MiB)" % (mem >> 20)}
except RecursionError:
    result = {"ok": False, "stage": "trial", "reason": "recursion limit reached"}
sys.stdout.write("\n" + json.dumps(result) + "\n")
sys.stdout.flush()
"""


def check_reward_code(source: str, *, trial: bool = True, limits: TrialLimits = TrialLimits()) -> CodeCheck:
    """Run every check on ``source``; never raises for bad code (the reason is in the result)."""
    try:
        static_check(source)
    except RewardCodeError as err:
        return CodeCheck(False, "static", str(err))
    if not trial:
        return CodeCheck(True, "accepted", None, {"trial": "skipped"})
    result = run_trial(source, limits)
    if not result.get("ok"):
        return CodeCheck(False, result.get("stage", "trial"), result.get("reason", "the trial failed"), result)
    return CodeCheck(True, "accepted", None, result)


def accept_reward_code(source: str, *, limits: TrialLimits = TrialLimits()) -> CodeCheck:
    """Like :func:`check_reward_code` but raises :class:`RewardCodeError` when rejected."""
    check = check_reward_code(source, limits=limits)
    if not check.accepted:
        raise RewardCodeError(f"reward code rejected ({check.stage} check): {check.reason}")
    return check


# --------------------------------------------------------------------------------------------------
# The reward source


class CodeReward:
    """A reward source wrapping accepted ``compute_dense_reward(ctx)`` code.

    Metrics: ``t2r/reward`` and ``t2r/<term>`` for each term the code returns.
    """

    def __init__(self, source: str, name: str = "code", summary: Mapping[str, Any] | None = None):
        import jax
        import jax.numpy as jnp

        self.source = source
        self.name = name
        self.summary = dict(summary or {})
        self._fields = context_fields()
        self._names = tuple(n for n, _ in self._fields)
        self._ctx = context_type(self._names)
        self._fn = compile_reward_function(source, self._names)
        sample = self._ctx(**{n: jnp.zeros(shape, jnp.float32) for n, shape in self._fields})
        try:
            shapes = jax.eval_shape(self._fn, sample)
        except Exception as err:
            raise RewardCodeError(f"reward code {name!r} cannot be traced: {type(err).__name__}: {err}") from None
        terms = sorted(shapes[1]) if isinstance(shapes, tuple) and len(shapes) == 2 and isinstance(shapes[1], dict) else []
        self.term_names = tuple(terms)
        self.metric_names = ("t2r/reward",) + tuple(f"t2r/{t}" for t in terms)

    def init(self, signals: dict[str, Any]) -> tuple:
        return ()

    def __call__(self, state: Any, signals: dict[str, Any], info: dict[str, Any]):
        import jax.numpy as jnp

        values = {}
        for n, shape in self._fields:
            if n in signals:
                values[n] = jnp.asarray(signals[n], jnp.float32).reshape(shape)
            elif n == "dt":
                values[n] = jnp.asarray(info.get("dt", EXTRA_FIELDS["dt"][1]), jnp.float32)
            elif n == "done":
                values[n] = jnp.asarray(info.get("done", 0.0), jnp.float32).reshape(())
            elif n == "gait_mode":
                values[n] = jnp.asarray(info.get("gait_mode", 0), jnp.float32).reshape(())
            else:
                raise RewardCodeError(f"reward {self.name!r}: signal {n!r} is missing from the env's signals")
        out = self._fn(self._ctx(**values))
        reward, terms = out if isinstance(out, tuple) else (out, {})
        reward = jnp.asarray(reward, jnp.float32).reshape(())
        metrics = {"t2r/reward": reward}
        for t in self.term_names:
            metrics[f"t2r/{t}"] = jnp.asarray(terms[t], jnp.float32).reshape(())
        return state, reward, metrics


def load_code_reward(path: str | os.PathLike, *, check: bool = True, limits: TrialLimits = TrialLimits()) -> CodeReward:
    """Read, check (static + sandboxed trial) and wrap a reward-code file as a reward source.

    Raises:
        RewardCodeError: unreadable file or rejected code, with the reason.
    """
    p = Path(path)
    try:
        source = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise RewardCodeError(f"cannot read reward code {p}: {err}") from None
    summary: Mapping[str, Any] = {}
    if check:
        result = check_reward_code(source, limits=limits)
        if not result.accepted:
            raise RewardCodeError(f"{p}: reward code rejected ({result.stage} check): {result.reason}")
        summary = result.summary
    else:
        try:
            static_check(source)
        except RewardCodeError as err:
            raise RewardCodeError(f"{p}: {err}") from None
    return CodeReward(source, name=f"code:{p.stem}", summary=summary)


__all__ = [
    "ALLOWED_JNP", "CodeCheck", "CodeReward", "FUNCTION_NAME", "RewardCodeError", "SAFE_BUILTINS", "TrialLimits",
    "accept_reward_code", "check_reward_code", "compile_reward_function", "context_fields", "context_type",
    "load_code_reward", "run_trial", "sample_contexts", "static_check", "trial_in_process",
]
