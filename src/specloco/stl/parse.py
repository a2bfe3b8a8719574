"""Formula text -> AST, with typed errors that point at the bad token.

The grammar (``grammar.lark``) accepts the spellings LLMs and STL tools use; see
:data:`specloco.stl.GRAMMAR_DOC` for the user-facing summary.
"""

from __future__ import annotations

import functools
from importlib import resources

import lark
from lark import Token, Transformer, v_args

from specloco.stl import ast
from specloco.stl.errors import SpecSyntaxError, WindowError
from specloco.stl.printer import format_node

MAX_FORMULA_CHARS = 100_000
MAX_NESTING = 200

_CMP_CANON = {"<=": "<=", "<": "<", ">=": ">=", ">": ">", "≤": "<=", "≥": ">="}


@functools.lru_cache(maxsize=1)
def _parser() -> lark.Lark:
    text = resources.files("specloco.stl").joinpath("grammar.lark").read_text(encoding="utf-8")
    return lark.Lark(text, parser="lalr", lexer="contextual", propagate_positions=False, maybe_placeholders=False)


class _KindError(Exception):
    """Raised inside the transformer; converted to SpecSyntaxError with the token's position."""

    def __init__(self, message: str, token: Token | None):
        super().__init__(message)
        self.token = token


def _describe(node) -> str:
    text = format_node(node)
    return text if len(text) <= 40 else text[:37] + "..."


def _need_formula(node, token: Token | None, context: str):
    if isinstance(node, ast.EXPR_TYPES):
        raise _KindError(
            f"{context} needs a formula (a comparison such as 'x <= 1'), got the expression '{_describe(node)}'", token
        )
    return node


def _need_expr(node, token: Token | None, context: str):
    if isinstance(node, ast.FORMULA_TYPES):
        raise _KindError(f"{context} needs an arithmetic expression, got the formula '{_describe(node)}'", token)
    return node


def _bound(tok: Token) -> ast.Bound:
    if tok.type == "NAME":
        return str(tok)
    value = float(tok)
    if not value.is_integer() or value < 0:
        raise _KindError(f"window bound {str(tok)!r} must be a non-negative integer (control steps)", tok)
    return int(value)


@v_args(inline=True)
class _ToAst(Transformer):
    def number(self, tok):
        return ast.Num(float(tok))

    def var(self, tok):
        return ast.Var(str(tok))

    def neg(self, minus, operand):
        operand = _need_expr(operand, minus, "unary minus")
        if isinstance(operand, ast.Num) and operand.value >= 0:  # '-2' is the number -2
            return ast.Num(-operand.value)
        return ast.Neg(operand)

    def pos(self, plus, operand):
        return _need_expr(operand, plus, "unary plus")

    def binop(self, left, op, right):
        _need_expr(left, op, f"'{op}'")
        _need_expr(right, op, f"'{op}'")
        return ast.BinOp(str(op), left, right)

    def call(self, name, *args):
        fn = str(name).lower()
        if fn not in ast.FUNCTIONS:
            known = ", ".join(sorted(ast.FUNCTIONS))
            raise _KindError(f"unknown function {str(name)!r} (known: {known})", name)
        lo, hi = ast.FUNCTIONS[fn]
        if len(args) < lo or (hi is not None and len(args) > hi):
            want = f"exactly {lo}" if lo == hi else f"at least {lo}"
            raise _KindError(f"{fn}() takes {want} argument(s), got {len(args)}", name)
        return ast.Call(fn, tuple(_need_expr(a, name, f"argument of {fn}()") for a in args))

    def compare(self, first, *rest):
        terms = [_need_expr(first, rest[0], "a comparison")]
        ops = []
        for op, term in zip(rest[0::2], rest[1::2]):
            if str(op) in ("==", "!="):
                raise _KindError(
                    f"'{op}' has no useful robustness; write a range such as 'lo <= x <= hi' instead", op
                )
            ops.append(_CMP_CANON[str(op)])
            terms.append(_need_expr(term, op, "a comparison"))
        directions = {o[0] for o in ops}
        if len(directions) > 1:
            raise _KindError("a chained comparison must point one way ('a <= b <= c' or 'a >= b >= c')", rest[0])
        return ast.Compare(tuple(terms), tuple(ops))

    def not_(self, tok, operand):
        return ast.Not(_need_formula(operand, tok, f"'{tok}'"))

    def and_(self, *items):
        operands = items[0::2]
        return ast.And(tuple(_need_formula(o, items[1], f"'{items[1]}'") for o in operands))

    def or_(self, *items):
        operands = items[0::2]
        return ast.Or(tuple(_need_formula(o, items[1], f"'{items[1]}'") for o in operands))

    def implies(self, left, tok, right):
        return ast.Implies(_need_formula(left, tok, f"'{tok}'"), _need_formula(right, tok, f"'{tok}'"))

    def interval(self, *items):
        bounds = [t for t in items if isinstance(t, Token) and t.type in ("NUMBER", "NAME")]
        lo, hi = (_bound(b) for b in bounds)
        if isinstance(lo, int) and isinstance(hi, int) and lo > hi:
            raise _KindError(f"window [{lo},{hi}] is empty: lower bound {lo} > upper bound {hi}", bounds[0])
        return (lo, hi)

    def bound(self, tok):
        return tok

    def temporal(self, tok, *rest):
        window, operand = (rest if len(rest) == 2 else ((0, "H"), rest[0]))
        kind = str(tok).split("_")[0].strip().lower()
        operand = _need_formula(operand, tok, f"'{tok}'")
        cls = ast.Always if kind in ("g", "□", "always", "historically", "alw") else ast.Eventually
        return cls(window[0], window[1], operand)


def _check_size(text: str) -> None:
    if len(text) > MAX_FORMULA_CHARS:
        raise SpecSyntaxError(f"formula is too long ({len(text)} characters; the limit is {MAX_FORMULA_CHARS})")
    depth = 0
    for i, ch in enumerate(text):
        if ch in "([{":
            depth += 1
            if depth > MAX_NESTING:
                line = text.count("\n", 0, i) + 1
                col = i - (text.rfind("\n", 0, i) + 1) + 1
                raise SpecSyntaxError(f"formula nests deeper than {MAX_NESTING} brackets", text, line, col)
        elif ch in ")]}":
            depth -= 1


def _expected(exc: lark.exceptions.UnexpectedInput) -> str:
    names = sorted(getattr(exc, "expected", None) or getattr(exc, "allowed", None) or ())
    pretty = {
        "LPAR": "'('", "RPAR": "')'", "LSQB": "'['", "RSQB": "']'", "COMMA": "','", "NAME": "a name",
        "NUMBER": "a number", "CMP": "a comparison (<=, >=, <, >)", "TEMPORAL": "a temporal operator",
        "NOT": "'not'", "MINUS": "'-'", "PLUS": "'+'", "SEP": "',' or ':'", "AND": "'and'", "OR": "'or'",
        "IMPLIES": "'->'", "STAR": "'*'", "SLASH": "'/'", "$END": "end of formula",
    }
    shown = [pretty.get(n, n) for n in names if not n.startswith("__ANON")]
    return ", ".join(dict.fromkeys(shown))


def parse_formula(text: str) -> ast.Formula:
    """Parse formula text into an AST.

    Args:
        text: formula source, e.g. ``"G[0,H](abs(vx - vx_cmd) <= eps_vx)"``.

    Returns:
        The formula's AST (see :mod:`specloco.stl.ast`).

    Raises:
        SpecSyntaxError: the text does not parse; the message shows line, column and a caret.
        WindowError: a temporal window is malformed (e.g. ``G[5,2]``).
    """
    if not isinstance(text, str):
        raise SpecSyntaxError(f"a formula must be text, got {type(text).__name__}")
    if not text.strip():
        raise SpecSyntaxError("empty formula")
    _check_size(text)
    try:
        tree = _parser().parse(text)
    except lark.exceptions.UnexpectedCharacters as exc:
        ch = text[exc.pos_in_stream] if exc.pos_in_stream is not None and exc.pos_in_stream < len(text) else "?"
        raise SpecSyntaxError(f"unexpected character {ch!r}", text, exc.line, exc.column) from None
    except lark.exceptions.UnexpectedEOF as exc:
        line = text.count("\n") + 1
        col = len(text) - (text.rfind("\n") + 1) + 1
        raise SpecSyntaxError(f"formula ends too early; expected {_expected(exc)}", text, line, col) from None
    except lark.exceptions.UnexpectedToken as exc:
        tok = exc.token
        if tok.type == "$END":
            line = text.rstrip().count("\n") + 1
            col = len(text.rstrip()) - (text.rstrip().rfind("\n") + 1) + 1
            raise SpecSyntaxError(f"formula ends too early; expected {_expected(exc)}", text, line, col) from None
        raise SpecSyntaxError(
            f"unexpected {str(tok)!r}; expected {_expected(exc)}", text, exc.line, exc.column
        ) from None
    try:
        node = _ToAst().transform(tree)
    except lark.exceptions.VisitError as exc:
        orig = exc.orig_exc
        if isinstance(orig, _KindError):
            tok = orig.token
            err_cls = WindowError if "window" in str(orig) else SpecSyntaxError
            if tok is not None and getattr(tok, "line", None) is not None:
                if err_cls is WindowError:
                    raise WindowError(str(SpecSyntaxError(str(orig), text, tok.line, tok.column))) from None
                raise SpecSyntaxError(str(orig), text, tok.line, tok.column) from None
            raise err_cls(str(orig)) from None
        raise
    if isinstance(node, ast.EXPR_TYPES):
        raise SpecSyntaxError(
            f"'{_describe(node)}' is an expression, not a formula; compare it, e.g. '{_describe(node)} <= p'",
            text, 1, 1,
        )
    return node

