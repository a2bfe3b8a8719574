"""Text2Reward reward code, check 1: the AST allow-list (:func:`static_check`) and the ctx fields.

The accepted format and the three checks are described in :mod:`specloco.rewards.code`. This module
runs nothing: it parses the code and rejects anything outside the allow-list (no imports, no names or
attributes starting with ``_``, only :data:`SAFE_BUILTINS`, ``jnp.<allowed function>``, ``<x>.<ctx
field>`` and ``<array>.<allowed method>``, bounded loops and array constructors, no recursion), with
the reason and the line.
"""

from __future__ import annotations

import ast
from collections import namedtuple
from collections.abc import Collection
from typing import Any

from specloco.catalog import SIGNALS
from specloco.rewards.base import RewardError

FUNCTION_NAME = "compute_dense_reward"
MAX_SOURCE_CHARS = 30_000
MAX_LOOP = 16
MAX_LOOP_NESTING = 2
MAX_ARRAY_ELEMENTS = 100_000
MAX_STRING = 200
MAX_POW_EXPONENT = 64

#: Extra context fields (beyond the catalogued signals): name -> (shape, default value in the trial).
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



# --------------------------------------------------------------------------------------------------
# Context


def context_fields() -> tuple[tuple[str, tuple[int, ...]], ...]:
    """``(name, shape)`` of every ctx field: the catalogued signals, then :data:`EXTRA_FIELDS`."""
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
