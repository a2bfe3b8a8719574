"""A forgiving reader for the math and temporal logic that language models write.

It reads what the canonical STL grammar would reject and returns :mod:`specloco.stl.ast` nodes (then
printed canonically by :func:`specloco.stl.format_formula`). Two stages, one precedence table:

1. A front end rewrites the text into the canonical syntax, token by token: LaTeX and unicode
   (``\\leq``, ``≤``, ``∧``, ``θ_max`` → ``theta_max``, ``v_x^{cmd}`` → ``v_x_cmd``), word operators
   (``leq geq lt gt and or not implies``), every temporal spelling (``G F always eventually globally
   historically once □ ◇`` with windows ``[a,b]``, ``_[a,b]``, ``_{[a,b]}``, ``{a,b}``, ``[a:b]``,
   ``(a,b)``, the paper's trailing ``[t-H, t]``, a symbol ``G_H``, or none) into ``G[a,b]``/``F[a,b]``,
   absolute-value bars ``|x|`` and ``‖x‖`` into ``abs(x)``, a comma between conditions into ``and``,
   and a small power ``x^2`` into ``x*x``.
2. ``lenient.lark`` (the canonical grammar imported whole, plus four alternatives) parses the result:
   ``a <-> b``; ``x between a and b``; ``x in [a, b]`` (``∈``, open bounds read as closed); and
   ``x ≈ c ± d`` → ``c - d <= x <= c + d``. The tree is then turned into nodes, where ``x ≈ c`` and
   ``x == c`` become ``abs(x - c) <= c_tol`` (a new tolerance parameter), strict comparisons become
   non-strict, ``between(x, a, b)``/``range(...)``/``leq(x, a)`` become comparisons and
   ``sum``/``mean``/``norm`` of one vector become arithmetic.

A bare name in a boolean position (a predicate name used as an atom) becomes :class:`PredRef`, which
the caller resolves. Anything it cannot express raises :class:`LenientParseError` with the reason.
"""

from __future__ import annotations

import bisect
import functools
import itertools
import re
from dataclasses import dataclass

import lark
from lark.load_grammar import FromPackageLoader

from specloco.llm.errors import LLMError
from specloco.stl import ast
from specloco.stl.printer import format_node

MAX_TEXT_CHARS = 20_000
MAX_REWRITTEN_TOKENS = 200_000  # powers copy their base: ((x^4)^4)^4 ... must not grow without bound


class LenientParseError(LLMError):
    """The text cannot be read as a formula or expression; the message says why and where."""


@dataclass(frozen=True)
class PredRef:
    """A bare identifier used where a formula is expected (``G(pred_a ∧ pred_b)``)."""

    name: str


_GREEK = {
    "α": "alpha", "β": "beta", "γ": "gamma", "δ": "delta", "ε": "eps", "ϵ": "eps", "ζ": "zeta",
    "η": "eta", "θ": "theta", "ϑ": "theta", "ι": "iota", "κ": "kappa", "λ": "lambda", "μ": "mu",
    "ν": "nu", "ξ": "xi", "π": "pi", "ρ": "rho", "σ": "sigma", "τ": "tau", "υ": "upsilon",
    "φ": "phi", "ϕ": "phi", "χ": "chi", "ψ": "psi", "ω": "omega", "Δ": "Delta", "Θ": "Theta",
    "Φ": "Phi", "Ω": "Omega", "Σ": "Sigma",
}
_SUBSCRIPTS = str.maketrans("₀₁₂₃₄₅₆₇₈₉ₓᵧ", "0123456789xy")
_LATEX_WORDS = {
    r"\leq": " <= ", r"\le": " <= ", r"\geq": " >= ", r"\ge": " >= ", r"\neq": " != ", r"\approx": " ≈ ",
    r"\land": " ∧ ", r"\wedge": " ∧ ", r"\lor": " ∨ ", r"\vee": " ∨ ", r"\neg": " ¬ ", r"\lnot": " ¬ ",
    r"\rightarrow": " -> ", r"\Rightarrow": " -> ", r"\implies": " -> ", r"\to": " -> ",
    r"\cdot": " * ", r"\times": " * ", r"\pm": " ± ", r"\in": " ∈ ", r"\Box": " G ", r"\Diamond": " F ",
    r"\min": " min ", r"\max": " max ", r"\lvert": "|", r"\rvert": "|", r"\|": "‖", r"\mid": "|",
    r"\epsilon": "eps", r"\varepsilon": "eps", r"\varphi": "phi", r"\vartheta": "theta",
}
_GREEK_LATEX = {
    "alpha", "beta", "gamma", "delta", "zeta", "eta", "theta", "iota", "kappa", "lambda", "mu", "nu",
    "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi", "omega", "Delta", "Theta", "Phi",
    "Omega", "Sigma",
}


def preprocess(text: str) -> str:
    """Rewrite LaTeX, unicode letters/subscripts and super/subscript braces into plain tokens."""
    s = str(text)
    s = s.replace("\u2212", "-").replace("\u2013", "-").replace("\u00a0", " ").replace("\u2009", " ")
    s = s.replace("$", " ")
    s = re.sub(r"\\(?:mathbf|mathcal|mathrm|mathit|text|textbf|operatorname|boldsymbol)\s*\{([^{}]*)\}", r"\1", s)
    s = re.sub(r"\\(?:left|right|big|Big|bigg|Bigg)(?![A-Za-z])", "", s)
    for word in sorted(_LATEX_WORDS, key=len, reverse=True):
        s = re.sub(re.escape(word) + r"(?![A-Za-z])", lambda _m, w=word: _LATEX_WORDS[w], s)
    s = re.sub(r"\\(" + "|".join(sorted(_GREEK_LATEX, key=len, reverse=True)) + r")(?![A-Za-z])", r"\1", s)
    s = s.replace("\\{", "{").replace("\\}", "}").replace("\\,", " ").replace("\\;", " ").replace("\\ ", " ")
    for ch, name in _GREEK.items():
        s = s.replace(ch, name)
    s = s.translate(_SUBSCRIPTS)
    # x^{cmd} / x_{max} / x^cmd (a name-like superscript) -> x_cmd ; x^2 stays a power
    s = re.sub(r"([A-Za-z0-9_])\s*[\^_]\s*\{\s*([A-Za-z][A-Za-z0-9_, ]*)\s*\}",
               lambda m: m.group(1) + "_" + re.sub(r"[^A-Za-z0-9]+", "_", m.group(2)).strip("_"), s)
    s = re.sub(r"([A-Za-z0-9_])\^([A-Za-z][A-Za-z0-9_]*)", r"\1_\2", s)
    return s


# --------------------------------------------------------------------------------------------------
# Tokens

_TOKEN_SPEC = [
    ("WS", r"\s+"),
    ("NUMBER", r"(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?"),
    ("OP", r"<=>|<->|<=|>=|=<|=>|==|!=|->|~=|\+/-|\*\*|&&|\|\||/\\|\\/|[≤≥⩽⩾≠≈≃≅∧∨¬→⇒⟹±∈×·÷□◇<>=!~+\-*/^(),\[\]{}|‖:;&]"),
    ("NAME", r"[A-Za-z_][A-Za-z0-9_']*"),
]
_TOKEN_RE = re.compile("|".join(f"(?P<{n}>{p})" for n, p in _TOKEN_SPEC))
_OP_CANON = {
    "≤": "<=", "⩽": "<=", "=<": "<=", "≥": ">=", "⩾": ">=", "≠": "!=", "≃": "≈", "≅": "≈", "~=": "≈",
    "∧": "and", "&&": "and", "&": "and", "/\\": "and", "∨": "or", "||": "or", "\\/": "or",
    "¬": "not", "!": "not", "~": "not", "→": "->", "⇒": "->", "⟹": "->", "=>": "->",
    "×": "*", "·": "*", "÷": "/", "**": "^", "+/-": "±", "□": "G", "◇": "F", "<->": "<->", "<=>": "<->",
}
_WORD_OPS = {
    "and": "and", "AND": "and", "And": "and", "or": "or", "OR": "or", "Or": "or", "not": "not", "NOT": "not",
    "Not": "not", "implies": "->", "IMPLIES": "->", "Implies": "->", "leq": "<=", "le": "<=", "geq": ">=",
    "ge": ">=", "lt": "<", "gt": ">", "eq": "==", "neq": "!=", "between": "between", "BETWEEN": "between",
    "within": "in", "in": "in", "approx": "≈",
}
_ALWAYS_WORDS = {"always", "globally", "historically", "alw"}
_TEMPORAL_NAME = re.compile(
    r"(G|F|(?i:always|globally|historically|alw|eventually|once|finally|ev))(_([A-Za-z][A-Za-z0-9]*))?_?"
)


@dataclass(frozen=True)
class _Tok:
    kind: str  # NUMBER NAME OP END
    text: str
    pos: int


def tokenize(text: str) -> list[_Tok]:
    """The text's tokens, operators in their canonical spelling, ending with an ``END`` token."""
    toks: list[_Tok] = []
    pos = 0
    while pos < len(text):
        m = _TOKEN_RE.match(text, pos)
        if not m:
            raise LenientParseError(f"unexpected character {text[pos]!r} at position {pos + 1} in {text!r}")
        kind = m.lastgroup or ""
        value = m.group()
        if kind == "OP":
            toks.append(_Tok("OP", _OP_CANON.get(value, value), m.start()))
        elif kind == "NAME" and value in _WORD_OPS and not (
            value.lower() not in ("and", "or", "not") and text[m.end():].lstrip().startswith("(")
        ):  # ``between(x, a, b)`` / ``leq(x, a)`` are function calls
            toks.append(_Tok("OP", _WORD_OPS[value], m.start()))
        elif kind != "WS":
            toks.append(_Tok(kind, value.replace("'", "_prime"), m.start()))
        pos = m.end()
    toks.append(_Tok("END", "", len(text)))
    return toks


# --------------------------------------------------------------------------------------------------
# Front end: LLM tokens -> canonical formula text

_GROUP_CLOSERS = {"(": ")", "[": "]"}
_WINDOW_CLOSERS = {"{": ("}",), "[": ("]", ")"), "(": (")",)}
_FRAME_CLOSERS = {"call": ")", "abs": "|", "norm": "‖"}
_COMPARISONS = {"<=": "<=", ">=": ">=", "<": "<", ">": ">", "==": "==", "=": "==", "≈": "≈", "!=": "!="}
_PASSED_ON = {"and", "or", "not", "->", "<->", "+", "-", "*", "/", "±"}
# names the canonical grammar reads as a temporal operator before a bracket, although we do not
_CANONICAL_TEMPORAL = re.compile(r"(?i)(G|F|always|eventually|historically|once|alw|ev)_?")
_KEYWORDS = {"and", "or", "not", "implies"}


@dataclass(frozen=True)
class _Piece:
    """One output token: its canonical text, the source position it came from, whether it ends an operand."""

    text: str
    pos: int
    ends: bool = False


@dataclass
class _Frame:
    """An open bracket: ``kind`` is top, group, call, abs (``|``), norm (``‖``) or interval."""

    kind: str
    start: int  # output index where the operand this bracket builds begins (the call name, or ``abs``)
    closer: str = ""
    opener: str = ""
    between: bool = False  # a ``between`` at this level still waits for its ``and``


class _FrontEnd:
    """Rewrites the token list into canonical text, keeping track of brackets (not of precedence).

    ``out`` are the output tokens; ``notes`` the rewrites, keyed by the output index they belong to.
    """

    def __init__(self, source: str, default_window: tuple[ast.Bound, ast.Bound]):
        self.source = source
        self.toks = tokenize(preprocess(source))
        self.default_window = default_window
        self.out: list[_Piece] = []
        self.notes: list[tuple[int, str]] = []
        self.stack = [_Frame("top", 0)]
        self.want_operand = True
        self.operand_start: int | None = None  # output index where the last complete operand begins
        self.after_power = False

    def tok(self, i: int) -> _Tok:
        return self.toks[min(i, len(self.toks) - 1)]

    def is_op(self, i: int, *ops: str) -> bool:
        t = self.tok(i)
        return t.kind == "OP" and t.text in ops

    def fail(self, why: str, i: int):
        t = self.tok(i)
        got = "the end" if t.kind == "END" else repr(t.text)
        raise LenientParseError(f"{why} but found {got} at position {t.pos + 1} in {self.source!r}")

    def run(self) -> list[_Piece]:
        i = 0
        while self.tok(i).kind != "END":
            power = self.is_op(i, "^")
            i = self.power(i) if power else self.step(i)
            self.after_power = power
            if len(self.out) > MAX_REWRITTEN_TOKENS:
                raise LenientParseError(f"formula {self.source[:60]!r} grows too large when its powers are expanded")
        return self.out

    def emit(self, text: str, i: int, *, operand: bool = False, start: int | None = None) -> None:
        """Append ``text`` (from token ``i``); an operand (or a bracket closing one begun at ``start``)
        is followed by an operator, anything else by an operand."""
        self.out.append(_Piece(text, self.tok(i).pos, operand))
        if operand:
            self.operand_start = len(self.out) - 1 if start is None else start
        self.want_operand = not operand

    def step(self, i: int) -> int:
        """Emit the canonical form of the token at ``i``; returns the index of the next token."""
        t = self.tok(i)
        top = self.stack[-1]
        if t.kind == "NUMBER":
            self.emit(t.text, i, operand=True)
            return i + 1
        if t.kind == "NAME":
            return self.name(i)
        op = t.text
        if op in ("G", "F"):  # □ and ◇, also with a subscript: □_[0,H], ◇_{[0,H]}, □_H(...)
            sub = self.tok(i + 1)
            m = re.fullmatch(r"_([A-Za-z][A-Za-z0-9]*)?_?", sub.text) if sub.kind == "NAME" else None
            if m and self.is_op(i + 2, "[", "(", "{"):
                return self.temporal(i + 2, op, m.group(1))
            return self.temporal(i + 1, op, None)
        bar_closes = not self.want_operand and (op == "‖" or (op == "|" and top.kind == "abs"))
        if op in _GROUP_CLOSERS:
            if not self.want_operand:
                self.fail("expected an operator", i)
            self.stack.append(_Frame("group", len(self.out), closer=_GROUP_CLOSERS[op]))
            self.emit("(", i)
        elif op in (")", "]", "}") or bar_closes:
            self.close(i)
        elif op in ("|", "‖") and self.want_operand:
            self.stack.append(_Frame("abs" if op == "|" else "norm", len(self.out)))
            self.emit("abs", i)
            self.emit("(", i)
        elif op == "|":
            self.emit("or", i)
        elif op == "," or (op == ";" and top.kind == "interval"):
            # a comma between conditions is a conjunction, except between function arguments
            if top.kind == "interval":
                self.emit(",", i)
            else:
                self.emit("," if top.kind == "call" and not top.between else "and", i)
                top.between = False
        elif op in ("in", "∈", "between") and self.want_operand:
            self.fail("expected a number, a name or '('", i)
        elif op in ("in", "∈"):
            if not self.is_op(i + 1, "[", "("):
                self.fail("expected an interval [a, b] after 'in'", i + 1)
            self.emit("in", i)
            self.stack.append(_Frame("interval", len(self.out), opener=self.tok(i + 1).text))
            self.emit("[", i + 1)
            return i + 2
        elif op in _COMPARISONS or op in _PASSED_ON or op == "between":
            if op in ("between", "and"):
                top.between = op == "between"
            self.emit(_COMPARISONS.get(op, op), i)
        else:
            self.fail("expected a formula", i)
        return i + 1

    def name(self, i: int) -> int:
        t = self.tok(i)
        if not self.want_operand:
            self.fail("expected an operator", i)
        m = _TEMPORAL_NAME.fullmatch(t.text)
        bracket = self.is_op(i + 1, "[", "(", "{")
        if m and bracket:
            word = m.group(1)
            kind = "G" if word == "G" or word.lower() in _ALWAYS_WORDS else "F"
            return self.temporal(i + 1, kind, m.group(3))
        if t.text.lower() in _KEYWORDS or (bracket and _CANONICAL_TEMPORAL.fullmatch(t.text)):
            self.fail("expected a name, a function call or a temporal operator", i)
        if not self.is_op(i + 1, "("):
            self.emit(t.text, i, operand=True)
            return i + 1
        self.stack.append(_Frame("call", len(self.out)))
        self.emit(t.text, i)
        self.emit("(", i + 1)
        return i + 2

    def close(self, i: int) -> None:
        text = self.tok(i).text
        frame = self.stack[-1]
        if frame.kind == "interval" and text in ("]", ")"):
            if frame.opener == "(" or text == ")":
                self.notes.append((len(self.out), "open interval bounds read as closed (<=)"))
            self.stack.pop()
            self.emit("]", i)
            self.want_operand = False
            return
        expected = frame.closer or _FRAME_CLOSERS.get(frame.kind)
        if text != expected:
            self.fail(f"expected {expected!r}" if expected else "expected the end of the formula", i)
        self.stack.pop()
        self.emit(")", i, operand=True, start=frame.start)

    # temporal operators ------------------------------------------------------------------------

    def temporal(self, j: int, kind: str, symbol: str | None) -> int:
        """Emit ``G[lo,hi]``/``F[lo,hi]`` for a keyword whose window starts at token ``j``."""
        key = len(self.out)
        lo, hi, after = (0, symbol, j) if symbol is not None else self.window(j, key)  # G_W(...), G_H(...)
        for text in (kind, "[", str(lo), ",", str(hi), "]"):
            self.emit(text, j - 1)
        return after

    def window(self, j: int, key: int) -> tuple[ast.Bound, ast.Bound, int]:
        opened: list[str] = []
        if self.is_op(j, "{"):
            opened = ["{", "["] if self.is_op(j + 1, "[") else ["{"]
        elif self.is_op(j, "[") or (self.is_op(j, "(") and self.paren_is_window(j)):
            opened = [self.tok(j).text]
        j += len(opened)
        if not opened:
            self.notes.append((key, "temporal operator without a window read as [0, H]"))
            return (*self.default_window, j)
        lo, j = self.bound_tokens(j)
        if self.is_op(j, ",", ":", ";"):
            hi, j = self.bound_tokens(j + 1)
            bounds = self.bounds(lo, hi, key)
        else:  # a single symbol: G_[H](...) or G_{W}(...): the whole trailing window
            text = "".join(lo)
            if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", text):
                raise LenientParseError(f"window {text!r} in {self.source!r} is neither [a, b] nor a symbol")
            bounds = (0, text)
        for o in reversed(opened):
            if not self.is_op(j, *_WINDOW_CLOSERS[o]):
                self.fail(f"expected {' or '.join(repr(c) for c in _WINDOW_CLOSERS[o])}", j)
            j += 1
        return (*bounds, j)

    def bound_tokens(self, j: int) -> tuple[list[str], int]:
        parts: list[str] = []
        while not (self.is_op(j, ",", ":", ";", "]", "}", ")") or self.tok(j).kind == "END"):
            parts.append(self.tok(j).text)
            j += 1
        return parts, j

    def paren_is_window(self, j: int) -> bool:
        # G(phi) is common, G(0, H)(phi) rare: a paren is a window only for "(a, b)" followed by "("
        a, comma, b, close, nxt = (self.tok(j + k) for k in range(1, 6))
        return (
            a.kind in ("NUMBER", "NAME") and comma.text == "," and b.kind in ("NUMBER", "NAME")
            and close.text == ")" and nxt.text == "("
        )

    def bounds(self, lo: list[str], hi: list[str], key: int) -> tuple[ast.Bound, ast.Bound]:
        def one(parts: list[str]) -> ast.Bound | None:
            if len(parts) == 1:
                p = parts[0]
                if re.fullmatch(r"\d+(\.0*)?", p):
                    return int(float(p))
                if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", p):
                    return p
            return None

        text_lo, text_hi = "".join(lo), "".join(hi)
        m = re.fullmatch(r"t-([A-Za-z_][A-Za-z0-9_]*|\d+)", text_lo)
        if m and text_hi == "t":  # the paper's trailing window W_t = {t-H, ..., t}
            self.notes.append((key, f"window [{text_lo}, {text_hi}] read as [0, {m.group(1)}]"))
            return 0, one([m.group(1)])  # type: ignore[return-value]
        a, b = one(lo), one(hi)
        if a is None or b is None:
            raise LenientParseError(
                f"window [{text_lo}, {text_hi}] in {self.source!r}: bounds must be integers or single symbols"
            )
        return a, b

    # powers ------------------------------------------------------------------------------------

    def power(self, i: int) -> int:
        """``b^n`` (n an integer in 1..4, or its negative) → ``((b)*(b)...)``; the base ``b`` is the last
        operand with the unary signs written before it (``-x^2`` is ``(-x)*(-x)``)."""
        if self.want_operand or self.operand_start is None or self.after_power:
            self.fail("expected a number, a name or '('", i)
        negative = self.is_op(i + 1, "-")
        j = i + 1 + int(negative)
        if self.tok(j).kind != "NUMBER":
            self.fail("a power needs a small integer exponent", j)
        exp = float(self.tok(j).text)
        if not exp.is_integer() or not 1 <= exp <= 4:
            raise LenientParseError(f"power {exp:g} is not expressible (grammar has + - * / abs min max)")
        start = self.operand_start
        while start >= 1 and self.out[start - 1].text in ("-", "+") and (start < 2 or not self.out[start - 2].ends):
            start -= 1
        base = self.out[start:]
        del self.out[start:]
        pos = self.tok(i).pos
        product = [_Piece("(", pos)]
        for k in range(int(exp)):
            product += ([_Piece("*", pos)] if k else []) + [_Piece("(", pos), *base, _Piece(")", pos, True)]
        product.append(_Piece(")", pos, True))
        if negative:
            product = [_Piece("(", pos), _Piece("1", pos, True), _Piece("/", pos), *product, _Piece(")", pos, True)]
        self.out += product
        self.operand_start = start
        self.want_operand = False
        return j + 1


# --------------------------------------------------------------------------------------------------
# Parse tree -> AST

_CMP_FUNCTIONS = {"leq": "<=", "le": "<=", "lt": "<=", "lte": "<=", "geq": ">=", "ge": ">=", "gt": ">=", "gte": ">="}
_RANGE_FUNCTIONS = {"between", "range", "in_range", "inrange", "within", "bounded", "clamp_range"}


@functools.lru_cache(maxsize=1)
def _parser() -> lark.Lark:
    return lark.Lark.open_from_package(
        "specloco.llm", "lenient.lark", parser="lalr", lexer="contextual",
        import_paths=[FromPackageLoader("specloco.stl")],
    )


def _chain(op: str, items) -> ast.Expr:
    node = items[0]
    for item in items[1:]:
        node = ast.BinOp(op, node, item)
    return node


class _ToAst(lark.Transformer):
    """Lenient tree → AST. Rules imported from the canonical grammar arrive as ``grammar__<alias>``;
    every rule is dispatched to the method ``_<alias>``. ``notes`` holds ``(text offset, note)``."""

    def __init__(self, source: str):
        super().__init__()
        self.source = source
        self.notes: list[tuple[int, str]] = []
        self.tol_count = 0

    def __default__(self, data, children, meta):
        return getattr(self, "_" + str(data).rsplit("__", 1)[-1])(*children)

    # kinds
    def need_formula(self, node):
        if isinstance(node, ast.Var):
            return PredRef(node.name)
        if isinstance(node, ast.EXPR_TYPES):
            raise LenientParseError(
                f"the expression {format_node(node)!r} is used as a formula (it compares nothing) in {self.source!r}"
            )
        return node

    def need_expr(self, node):
        if isinstance(node, (ast.FORMULA_TYPES, PredRef)):
            raise LenientParseError(f"a formula is used inside arithmetic in {self.source!r}")
        return node

    def flatten(self, cls, items):
        flat: list = []
        for x in items[0::2]:  # operands, between their operator tokens
            x = self.need_formula(x)
            flat.extend(x.operands if isinstance(x, cls) else (x,))
        return cls(tuple(flat))

    # expressions
    def _number(self, tok):
        return ast.Num(float(tok))

    def _var(self, tok):
        return ast.Var(str(tok))

    def _neg(self, _minus, operand):
        operand = self.need_expr(operand)
        return ast.Num(-operand.value) if isinstance(operand, ast.Num) else ast.Neg(operand)

    def _pos(self, _plus, operand):
        return self.need_expr(operand)

    def _binop(self, left, op, right):
        return ast.BinOp(str(op), self.need_expr(left), self.need_expr(right))

    def _call(self, name, *args):
        fn = str(name).lower()
        if fn in ("abs", "fabs", "magnitude", "norm", "l2", "length"):
            if len(args) != 1:
                raise LenientParseError(
                    f"{fn}() of {len(args)} arguments is not expressible (no sqrt in the grammar) in {self.source!r}"
                )
            return ast.Call("abs", (self.need_expr(args[0]),))
        if fn in ("min", "max", "minimum", "maximum"):
            exprs = tuple(self.need_expr(a) for a in args)
            return exprs[0] if len(exprs) == 1 else ast.Call(fn[:3], exprs)
        if fn in ("sum", "add", "total"):
            return _chain("+", [self.need_expr(a) for a in args])
        if fn in ("mean", "avg", "average"):
            node = _chain("+", [self.need_expr(a) for a in args])
            return ast.BinOp("/", node, ast.Num(float(len(args)))) if len(args) > 1 else node
        if fn in _RANGE_FUNCTIONS and len(args) == 3:
            x, lo, hi = (self.need_expr(a) for a in args)
            return ast.Compare((lo, x, hi), ("<=", "<="))
        if fn in _CMP_FUNCTIONS and len(args) == 2:
            return ast.Compare(tuple(self.need_expr(a) for a in args), (_CMP_FUNCTIONS[fn],))
        if fn in ("all", "conj"):
            return ast.And(tuple(self.need_formula(a) for a in args))
        if fn in ("any", "disj"):
            return ast.Or(tuple(self.need_formula(a) for a in args))
        raise LenientParseError(
            f"function {str(name)!r} is not expressible in the grammar (only abs, min, max; sum/mean are rewritten)"
        )

    # comparisons
    def _compare(self, first, *rest):
        ops = [str(o) for o in rest[0::2]]
        terms = [self.need_expr(t) for t in (first, *rest[1::2])]
        if "!=" in ops:
            raise LenientParseError(f"'!=' has no robustness; write a range instead in {self.source!r}")
        if "==" in ops or "≈" in ops:
            if len(ops) != 1:
                raise LenientParseError(f"an equality or '≈' cannot be chained in {self.source!r}")
            left, right = terms
            tol = ast.Var(self.tol_name(right if isinstance(right, ast.Var) else left))
            kind = "equality" if ops[0] == "==" else "approximate equality"
            self.notes.append((rest[0].start_pos, f"{kind} written as a bounded range |a - b| <= {tol.name} "
                                                  "(new tolerance parameter)"))
            return ast.Compare((ast.Call("abs", (ast.BinOp("-", left, right),)), tol), ("<=",))
        if len({o in ("<", "<=") for o in ops}) > 1:
            raise LenientParseError(f"comparison chain mixes < and > directions in {self.source!r}")
        if "<" in ops or ">" in ops:
            self.notes.append((rest[0].start_pos, "strict comparison read as non-strict (same robustness)"))
        return ast.Compare(tuple(terms), tuple("<=" if o in ("<", "<=") else ">=" for o in ops))

    def tol_name(self, node) -> str:
        self.tol_count += 1
        base = node.name if isinstance(node, ast.Var) else "eq"
        return f"{base}_tol" if self.tol_count == 1 else f"{base}_tol{self.tol_count}"

    def _between(self, x, _kw, lo, _and, hi):
        return ast.Compare((self.need_expr(lo), self.need_expr(x), self.need_expr(hi)), ("<=", "<="))

    def _in_range(self, x, _kw, lo, hi):
        return self._between(x, _kw, lo, None, hi)

    def _approx_pm(self, x, op, centre, _pm, tol):
        if str(op) != "≈":
            raise LenientParseError(f"'±' follows {str(op)!r}; only 'x ≈ c ± d' is read, in {self.source!r}")
        self.notes.append((op.start_pos, "approximate form 'x ≈ c ± d' written as c - d <= x <= c + d"))
        centre, tol = self.need_expr(centre), self.need_expr(tol)
        return ast.Compare((ast.BinOp("-", centre, tol), self.need_expr(x), ast.BinOp("+", centre, tol)), ("<=", "<="))

    # formulas
    def _not_(self, _tok, operand):
        return ast.Not(self.need_formula(operand))

    def _and_(self, *items):
        return self.flatten(ast.And, items)

    def _or_(self, *items):
        return self.flatten(ast.Or, items)

    def _implies(self, left, _tok, right):
        return ast.Implies(self.need_formula(left), self.need_formula(right))

    def _iff(self, left, _tok, right):
        a, b = self.need_formula(left), self.need_formula(right)
        return ast.And((ast.Implies(a, b), ast.Implies(b, a)))

    def _bound(self, tok):
        return int(tok) if str(tok).isdigit() else str(tok)

    def _interval(self, lo, _sep, hi):
        return lo, hi

    def _temporal(self, tok, *rest):
        window, operand = rest if len(rest) == 2 else ((0, "H"), rest[0])  # G(f) is G[0,H](f)
        return (ast.Always if str(tok) == "G" else ast.Eventually)(*window, self.need_formula(operand))


# --------------------------------------------------------------------------------------------------
# API


@dataclass(frozen=True)
class Parsed:
    """Result of :func:`parse_lenient`: the node and the rewrites applied (human-readable notes)."""

    node: object
    notes: tuple[str, ...]


def _lark_error(err: lark.exceptions.UnexpectedInput, pieces: list[_Piece], starts: list[int], source: str):
    """The parser's complaint about the rewritten text, pointing into the source."""
    if isinstance(err, lark.exceptions.UnexpectedEOF) or getattr(getattr(err, "token", None), "type", "") == "$END":
        return LenientParseError(f"the formula ends too early in {source!r}")
    at = err.token.start_pos if isinstance(err, lark.exceptions.UnexpectedToken) else err.pos_in_stream
    piece = pieces[max(0, bisect.bisect_right(starts, at) - 1)]
    return LenientParseError(f"unexpected {piece.text!r} at position {piece.pos + 1} in {source!r}")


def parse_lenient(text: str, *, default_window: tuple[ast.Bound, ast.Bound] = (0, "H")) -> Parsed:
    """Parse LLM-written formula or expression text (see module docstring).

    Returns:
        ``Parsed(node, notes)``; ``node`` is an STL AST formula or expression; :class:`PredRef` leaves
        stand for names used as conditions.

    Raises:
        LenientParseError: with the reason.
    """
    if not isinstance(text, str) or not text.strip():
        raise LenientParseError("empty formula text")
    if len(text) > MAX_TEXT_CHARS:
        raise LenientParseError(f"formula text of {len(text)} characters is too long")
    source = text.strip()
    plain, latex_notes = _from_latex(source)
    if plain == source:
        return _parse_plain(source, default_window, ())
    try:
        return _parse_plain(plain, default_window, latex_notes)
    except LenientParseError as err:
        raise LenientParseError(f"{err} (rewritten from the LaTeX '{source}')") from None


def _from_latex(source: str) -> tuple[str, tuple[str, ...]]:
    """``(plain text, rewrites)``: the LaTeX front end's output (:mod:`specloco.llm.latex`) for text
    with a backslash or ``$``; other text unchanged.

    Raises:
        LenientParseError: the LaTeX cannot be rewritten (unknown macro, unbalanced ``\\left(`` ...),
            naming the text and its position.
    """
    from specloco.llm import latex

    if not latex.looks_like_latex(source):
        return source, ()
    try:
        rw = latex.to_plain(source)
    except latex.LatexError as err:
        raise LenientParseError(str(err)) from None
    if not rw.text:
        raise LenientParseError(f"the LaTeX '{source}' holds no formula")
    return rw.text, rw.notes


def _parse_plain(source: str, default_window: tuple[ast.Bound, ast.Bound], first_notes: tuple[str, ...]) -> Parsed:
    front = _FrontEnd(source, default_window)
    pieces = front.run()
    starts = list(itertools.accumulate((len(p.text) + 1 for p in pieces[:-1]), initial=0))
    to_ast = _ToAst(source)
    try:
        node = to_ast.transform(_parser().parse(" ".join(p.text for p in pieces)))
    except lark.exceptions.UnexpectedInput as err:
        raise _lark_error(err, pieces, starts, source) from None
    except lark.exceptions.VisitError as err:
        if isinstance(err.orig_exc, LenientParseError):
            raise err.orig_exc from None
        if isinstance(err.orig_exc, RecursionError):
            raise LenientParseError(f"formula nested too deeply: {text[:60]!r}...") from None
        raise
    except RecursionError:
        raise LenientParseError(f"formula nested too deeply: {text[:60]!r}...") from None
    # notes in the order of the text: the front end's by output token, the tree's by text offset
    notes = [(starts[min(k, len(starts) - 1)], n) for k, n in front.notes]
    ordered = sorted(notes + to_ast.notes, key=lambda kn: kn[0])
    return Parsed(node, tuple(dict.fromkeys([*first_notes, *(n for _, n in ordered)])))


def split_definition(text: str) -> tuple[str, str] | None:
    """``"e_vx = |v_x - v_x_cmd|"`` → ``("e_vx", "|v_x - v_x_cmd|")``; ``None`` if not a definition.
    LaTeX (``e_{v} = \\left| v_x - v_x^{\\mathrm{cmd}} \\right|``) is rewritten first (and read as
    before when the LaTeX front end cannot rewrite it)."""
    s = str(text)
    try:
        s = _from_latex(s.strip())[0]
    except LenientParseError:
        pass
    s = preprocess(s)
    m = re.match(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*(?::=|≔|=(?![=<>]))\s*(.+)$", s)
    if not m:
        return None
    return m.group(1), m.group(2).strip()


def definition_of(text: str) -> tuple[str, str] | None:
    """:func:`split_definition`, kept only where the right-hand side reads as an expression over some
    name (``e_vx = |v_x - v_x_cmd|``); a description (``h_min = minimum trunk height [m]``) or a value
    (``eps = 0.3``) is not a definition."""
    sd = split_definition(text)
    if sd is None:
        return None
    try:
        node = parse_lenient(sd[1]).node
    except LenientParseError:
        return None
    if isinstance(node, (ast.FORMULA_TYPES, PredRef)) or not any(isinstance(n, ast.Var) for n in ast.walk(node)):
        return None
    return sd
