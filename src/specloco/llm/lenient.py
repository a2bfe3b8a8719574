"""A forgiving parser for the math and temporal logic that language models write.

It reads what the canonical STL grammar would reject and turns it into :mod:`specloco.stl.ast`
nodes (then printed canonically by :func:`specloco.stl.format_formula`):

* absolute-value bars ``|v_x - v_x_cmd|`` and ``‖x‖``, unicode operators ``≤ ≥ ∧ ∨ ¬ → ⇒ − × ·``,
  word operators ``leq geq lt gt and or not implies``, LaTeX (``\\leq``, ``\\land``, ``\\theta_{max}``,
  ``v_x^{cmd}``, ``\\mathbf{G}_{[0,H]}``), greek letters as names (``θ_max`` → ``theta_max``);
* temporal operators ``G F always eventually globally historically once □ ◇`` with windows written
  ``[a,b]``, ``_[a,b]``, ``_{[a,b]}``, ``{a,b}``, ``[a:b]``, the paper's trailing ``[t-H, t]``, or none;
* two-sided and range forms: ``a <= x <= b``, ``x between a and b``, ``x in [a, b]``, ``x ∈ (a, b)``,
  ``between(x, a, b)``, ``range(x, a, b)``, ``leq(x, a)``;
* approximate forms as bounded ranges: ``x ≈ c ± d`` → ``c - d <= x <= c + d`` and ``x ≈ c`` /
  ``x == c`` → ``abs(x - c) <= c_tol`` (a new tolerance parameter);
* ``sum(a, b, ...)`` and ``mean(...)`` as arithmetic, ``x^2`` as ``x*x``.

A bare name in a boolean position (a predicate name used as an atom) becomes :class:`PredRef`, which
the caller resolves. Anything it cannot express raises :class:`LenientParseError` with the reason.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from specloco.llm.errors import LLMError
from specloco.stl import ast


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
_CMP = {"<=", ">=", "<", ">", "==", "≈"}
_ALWAYS_WORDS = {"always", "globally", "historically", "alw"}
_TEMPORAL_NAME = re.compile(
    r"(G|F|(?i:always|globally|historically|alw|eventually|once|finally|ev))(_([A-Za-z][A-Za-z0-9]*))?_?"
)


@dataclass(frozen=True)
class _Tok:
    kind: str  # NUMBER NAME OP END
    text: str
    pos: int
    space_before: bool = False


def tokenize(text: str) -> list[_Tok]:
    toks: list[_Tok] = []
    pos = 0
    space = False
    while pos < len(text):
        m = _TOKEN_RE.match(text, pos)
        if not m:
            raise LenientParseError(f"unexpected character {text[pos]!r} at position {pos + 1} in {text!r}")
        kind = m.lastgroup or ""
        value = m.group()
        if kind == "WS":
            space = True
        elif kind == "OP":
            toks.append(_Tok("OP", _OP_CANON.get(value, value), m.start(), space))
            space = False
        elif kind == "NAME" and value in _WORD_OPS and not (
            value.lower() not in ("and", "or", "not") and text[m.end():].lstrip().startswith("(")
        ):  # ``between(x, a, b)`` / ``leq(x, a)`` are function calls
            toks.append(_Tok("OP", _WORD_OPS[value], m.start(), space))
            space = False
        else:
            toks.append(_Tok(kind, value.replace("'", "_prime"), m.start(), space))
            space = False
        pos = m.end()
    toks.append(_Tok("END", "", len(text), space))
    return toks


# --------------------------------------------------------------------------------------------------
# Parser


class _Parser:
    def __init__(self, text: str, default_window: tuple[ast.Bound, ast.Bound] = (0, "H")):
        self.source = text
        self.toks = tokenize(preprocess(text))
        self.i = 0
        self.default_window = default_window
        self.notes: list[str] = []
        self.tol_count = 0
        self.ctx: list[str] = ["top"]  # "call" while reading function arguments (commas separate them)

    # helpers
    @property
    def tok(self) -> _Tok:
        return self.toks[self.i]

    def peek(self, k: int = 1) -> _Tok:
        return self.toks[min(self.i + k, len(self.toks) - 1)]

    def at(self, *ops: str) -> bool:
        return self.tok.kind == "OP" and self.tok.text in ops

    def take(self) -> _Tok:
        t = self.tok
        self.i += 1
        return t

    def expect(self, *ops: str) -> str:
        if not self.at(*ops):
            self.fail(f"expected {' or '.join(repr(o) for o in ops)}")
        return self.take().text

    def fail(self, why: str):
        t = self.tok
        got = "the end" if t.kind == "END" else repr(t.text)
        raise LenientParseError(f"{why} but found {got} at position {t.pos + 1} in {self.source!r}")

    # formulas
    def formula(self):
        left = self.disjunction()
        if self.at("->"):
            self.take()
            right = self.formula()
            return ast.Implies(self._need_formula(left), self._need_formula(right))
        if self.at("<->"):
            self.take()
            right = self.formula()
            a, b = self._need_formula(left), self._need_formula(right)
            return ast.And((ast.Implies(a, b), ast.Implies(b, a)))
        return left

    def disjunction(self):
        items = [self.conjunction()]
        while self.at("or", "|"):
            self.take()
            items.append(self.conjunction())
        if len(items) == 1:
            return items[0]
        flat: list = []
        for x in items:
            x = self._need_formula(x)
            flat.extend(x.operands if isinstance(x, ast.Or) else (x,))
        return ast.Or(tuple(flat))

    def conjunction(self):
        items = [self.unary()]
        # a comma between predicates reads as a conjunction, except between function arguments
        while self.at("and") or (self.at(",") and self.ctx[-1] != "call"):
            self.take()
            items.append(self.unary())
        if len(items) == 1:
            return items[0]
        flat: list = []
        for x in items:
            x = self._need_formula(x)
            flat.extend(x.operands if isinstance(x, ast.And) else (x,))
        return ast.And(tuple(flat))

    def unary(self):
        if self.at("not"):
            self.take()
            return ast.Not(self._need_formula(self.unary()))
        temporal = self._temporal_keyword()
        if temporal is not None:
            kind, symbol = temporal
            lo, hi = self._window(symbol)
            body = self._need_formula(self.unary())
            return (ast.Always if kind == "G" else ast.Eventually)(lo, hi, body)
        return self.comparison()

    def _temporal_keyword(self) -> tuple[str, str | None] | None:
        t = self.tok
        if t.kind == "OP" and t.text in ("G", "F"):
            self.take()
            return t.text, None
        if t.kind != "NAME":
            return None
        m = _TEMPORAL_NAME.fullmatch(t.text)
        if not m:
            return None
        nxt = self.peek()
        if not (nxt.kind == "OP" and nxt.text in ("[", "(", "{")):
            return None
        self.take()
        word = m.group(1)
        kind = "G" if word == "G" or word.lower() in _ALWAYS_WORDS else "F"
        return kind, m.group(3)

    def _window(self, symbol: str | None) -> tuple[ast.Bound, ast.Bound]:
        if symbol is not None:  # G_W(...), G_H(...)
            return 0, symbol
        opened: list[str] = []
        if self.at("{"):
            opened.append(self.take().text)
            if self.at("["):
                opened.append(self.take().text)
        elif self.at("["):
            opened.append(self.take().text)
        elif self.at("(") and self._paren_is_window():
            opened.append(self.take().text)
        if not opened:
            self.notes.append("temporal operator without a window read as [0, H]")
            return self.default_window
        lo = self._bound_tokens()
        if self.at(",", ":", ";"):
            self.take()
            result = self._bounds(lo, self._bound_tokens())
        else:  # a single symbol: G_[H](...) or G_{W}(...): the whole trailing window
            text = "".join(lo)
            if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", text):
                raise LenientParseError(f"window {text!r} in {self.source!r} is neither [a, b] nor a symbol")
            result = (0, text)
        for o in reversed(opened):
            self.expect({"{": "}", "[": "]", "(": ")"}[o], *((")",) if o == "[" else ()))
        return result

    def _bound_tokens(self) -> list[str]:
        parts: list[str] = []
        while not (self.at(",", ":", ";", "]", "}", ")") or self.tok.kind == "END"):
            parts.append(self.take().text)
        return parts

    def _paren_is_window(self) -> bool:
        # G(phi) is common, G(0, H)(phi) rare: a paren is a window only for "(a, b)" followed by "("
        j = self.i + 1
        toks = self.toks
        if j + 4 >= len(toks):
            return False
        a, comma, b, close, nxt = toks[j : j + 5]
        return (
            a.kind in ("NUMBER", "NAME")
            and comma.text == ","
            and b.kind in ("NUMBER", "NAME")
            and close.text == ")"
            and nxt.text == "("
        )

    def _bounds(self, lo: list[str], hi: list[str]) -> tuple[ast.Bound, ast.Bound]:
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
            self.notes.append(f"window [{text_lo}, {text_hi}] read as [0, {m.group(1)}]")
            return 0, one([m.group(1)])  # type: ignore[return-value]
        a, b = one(lo), one(hi)
        if a is None or b is None:
            raise LenientParseError(
                f"window [{text_lo}, {text_hi}] in {self.source!r}: bounds must be integers or single symbols"
            )
        return a, b

    def comparison(self):
        first = self.sum()
        if self.at("between"):
            self.take()
            lo = self.sum()
            if not self.at("and", ","):
                self.fail("expected 'and' in 'x between a and b'")
            self.take()
            hi = self.sum()
            return ast.Compare((lo, first, hi), ("<=", "<="))
        if self.at("in", "∈"):
            self.take()
            if not self.at("[", "("):
                self.fail("expected an interval [a, b] after 'in'")
            opener = self.take().text
            lo = self.sum()
            if not self.at(",", ";"):
                self.fail("expected ',' in the interval")
            self.take()
            hi = self.sum()
            if not self.at("]", ")"):
                self.fail("expected ']' or ')' closing the interval")
            closer = self.take().text
            if opener == "(" or closer == ")":
                self.notes.append("open interval bounds read as closed (<=)")
            return ast.Compare((lo, first, hi), ("<=", "<="))
        terms = [first]
        ops: list[str] = []
        while self.at(*_CMP) or self.at("="):
            op = self.take().text
            if op == "=":
                op = "=="
            term = self.sum()
            if op == "≈" and self.at("±"):
                self.take()
                tol = self.sum()
                self.notes.append("approximate form 'x ≈ c ± d' written as c - d <= x <= c + d")
                return ast.Compare((ast.BinOp("-", term, tol), first, ast.BinOp("+", term, tol)), ("<=", "<="))
            ops.append(op)
            terms.append(term)
        if not ops:
            return first
        if any(o in ("==", "≈") for o in ops):
            if len(ops) != 1:
                self.fail("an equality or '≈' cannot be chained")
            left, right = terms
            tol = ast.Var(self._tol_name(right if isinstance(right, ast.Var) else left))
            self.notes.append(
                f"{'equality' if ops[0] == '==' else 'approximate equality'} written as a bounded range "
                f"|a - b| <= {tol.name} (new tolerance parameter)"
            )
            return ast.Compare((ast.Call("abs", (ast.BinOp("-", left, right),)), tol), ("<=",))
        ups = {o in ("<", "<=") for o in ops}
        if len(ups) > 1:
            raise LenientParseError(f"comparison chain mixes < and > directions in {self.source!r}")
        if any(o in ("<", ">") for o in ops):
            self.notes.append("strict comparison read as non-strict (same robustness)")
        canon = tuple("<=" if o in ("<", "<=") else ">=" for o in ops)
        return ast.Compare(tuple(terms), canon)

    def _tol_name(self, node) -> str:
        self.tol_count += 1
        base = node.name if isinstance(node, ast.Var) else "eq"
        return f"{base}_tol" if self.tol_count == 1 else f"{base}_tol{self.tol_count}"

    # arithmetic
    def sum(self):
        left = self.product()
        while self.at("+", "-"):
            op = self.take().text
            right = self.product()
            left = ast.BinOp(op, self._need_expr(left), self._need_expr(right))
        return left

    def product(self):
        left = self.power()
        while self.at("*", "/"):
            op = self.take().text
            right = self.power()
            left = ast.BinOp(op, self._need_expr(left), self._need_expr(right))
        return left

    def power(self):
        base = self.signed()
        if self.at("^"):
            self.take()
            neg = False
            if self.at("-"):
                self.take()
                neg = True
            if self.tok.kind != "NUMBER":
                self.fail("a power needs a small integer exponent")
            exp = float(self.take().text)
            if not exp.is_integer() or not 1 <= exp <= 4:
                raise LenientParseError(f"power {exp:g} is not expressible (grammar has + - * / abs min max)")
            node = base
            for _ in range(int(exp) - 1):
                node = ast.BinOp("*", node, base)
            return ast.BinOp("/", ast.Num(1.0), node) if neg else node
        return base

    def signed(self):
        if self.at("-"):
            self.take()
            operand = self._need_expr(self.signed())
            return ast.Num(-operand.value) if isinstance(operand, ast.Num) else ast.Neg(operand)
        if self.at("+"):
            self.take()
            return self.signed()
        return self.atom()

    def atom(self):
        t = self.tok
        if t.kind == "NUMBER":
            self.take()
            return ast.Num(float(t.text))
        if t.kind == "OP" and t.text in ("|", "‖"):
            self.take()
            inner = self._need_expr(self.sum())
            self.expect(t.text)
            return ast.Call("abs", (inner,))
        if t.kind == "OP" and t.text in ("(", "["):
            self.take()
            self.ctx.append("group")
            inner = self.formula()
            self.ctx.pop()
            self.expect(")" if t.text == "(" else "]")
            return inner
        if t.kind == "OP" and t.text in ("G", "F"):
            return self.unary()
        if t.kind == "NAME":
            self.take()
            if self.at("("):
                return self.call(t.text)
            return ast.Var(t.text)
        self.fail("expected a number, a name or '('")

    def call(self, name: str):
        self.expect("(")
        self.ctx.append("call")
        args = []
        if not self.at(")"):
            args.append(self.formula())
            while self.at(","):
                self.take()
                args.append(self.formula())
        self.expect(")")
        self.ctx.pop()
        fn = name.lower()
        if fn in ("abs", "fabs", "magnitude"):
            if len(args) != 1:
                raise LenientParseError(f"abs takes one argument, got {len(args)} in {self.source!r}")
            return ast.Call("abs", (self._need_expr(args[0]),))
        if fn in ("norm", "l2", "length"):
            if len(args) == 1:
                return ast.Call("abs", (self._need_expr(args[0]),))
            raise LenientParseError(f"norm of {len(args)} components is not expressible (no sqrt in the grammar)")
        if fn in ("min", "max", "minimum", "maximum"):
            exprs = tuple(self._need_expr(a) for a in args)
            if len(exprs) == 1:
                return exprs[0]
            return ast.Call("min" if fn.startswith("min") else "max", exprs)
        if fn in ("sum", "add", "total"):
            exprs = [self._need_expr(a) for a in args]
            if not exprs:
                raise LenientParseError("sum() of nothing")
            node = exprs[0]
            for e in exprs[1:]:
                node = ast.BinOp("+", node, e)
            return node
        if fn in ("mean", "avg", "average"):
            exprs = [self._need_expr(a) for a in args]
            node = exprs[0]
            for e in exprs[1:]:
                node = ast.BinOp("+", node, e)
            return ast.BinOp("/", node, ast.Num(float(len(exprs)))) if len(exprs) > 1 else node
        if fn in ("between", "range", "in_range", "inrange", "within", "bounded", "clamp_range") and len(args) == 3:
            x, lo, hi = (self._need_expr(a) for a in args)
            return ast.Compare((lo, x, hi), ("<=", "<="))
        cmp_fns = {"leq": "<=", "le": "<=", "lt": "<", "geq": ">=", "ge": ">=", "gt": ">", "lte": "<=", "gte": ">="}
        if fn in cmp_fns and len(args) == 2:
            a, b = (self._need_expr(x) for x in args)
            op = cmp_fns[fn]
            return ast.Compare((a, b), ("<=" if op in ("<", "<=") else ">=",))
        if fn in ("and", "all", "conj"):
            return ast.And(tuple(self._need_formula(a) for a in args))
        if fn in ("or", "any", "disj"):
            return ast.Or(tuple(self._need_formula(a) for a in args))
        if fn in ("not",) and len(args) == 1:
            return ast.Not(self._need_formula(args[0]))
        raise LenientParseError(
            f"function {name!r} is not expressible in the grammar (only abs, min, max; sum/mean are rewritten)"
        )

    # kind checks
    def _need_formula(self, node):
        if isinstance(node, ast.Var):
            return PredRef(node.name)
        if isinstance(node, ast.EXPR_TYPES):
            from specloco.stl.printer import format_node

            raise LenientParseError(
                f"the expression {format_node(node)!r} is used as a formula (it compares nothing) in {self.source!r}"
            )
        return node

    def _need_expr(self, node):
        if isinstance(node, (ast.FORMULA_TYPES, PredRef)):
            raise LenientParseError(f"a formula is used inside arithmetic in {self.source!r}")
        return node


@dataclass(frozen=True)
class Parsed:
    """Result of :func:`parse_lenient`: the node and the rewrites applied (human-readable notes)."""

    node: object
    notes: tuple[str, ...]


def parse_lenient(text: str, *, default_window: tuple[ast.Bound, ast.Bound] = (0, "H")) -> Parsed:
    """Parse LLM-written formula or expression text (see module docstring).

    Returns:
        ``Parsed(node, notes)``; ``node`` is an STL AST formula, an expression, or :class:`PredRef`
        for a lone name in a boolean position at the top.

    Raises:
        LenientParseError: with the reason.
    """
    if not isinstance(text, str) or not text.strip():
        raise LenientParseError("empty formula text")
    if len(text) > 20_000:
        raise LenientParseError(f"formula text of {len(text)} characters is too long")
    p = _Parser(text.strip(), default_window)
    try:
        node = p.formula()
    except RecursionError:
        raise LenientParseError(f"formula nested too deeply: {text[:60]!r}...") from None
    if p.tok.kind != "END":
        p.fail("expected the end of the formula")
    return Parsed(node, tuple(dict.fromkeys(p.notes)))


def split_definition(text: str) -> tuple[str, str] | None:
    """``"e_vx = |v_x - v_x_cmd|"`` → ``("e_vx", "|v_x - v_x_cmd|")``; ``None`` if not a definition."""
    s = preprocess(str(text))
    m = re.match(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*(?::=|≔|=(?![=<>]))\s*(.+)$", s)
    if not m:
        return None
    return m.group(1), m.group(2).strip()
