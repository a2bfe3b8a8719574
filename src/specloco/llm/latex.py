r"""LaTeX front end of the lenient reader: STL written in LaTeX → the plain text that
:mod:`specloco.llm.lenient` reads.

There is one grammar (``lenient.lark`` on top of the canonical one). This module parses no formula:
it rewrites LaTeX *tokens* (macros, braces, sub- and superscripts, ``\left … \right`` pairs) into the
plain spellings the lenient front end already reads, and records every rewrite, which the import
report lists beside the spec. What it reads (docs/llm-notations.md has the full table):

* temporal operators ``\square`` ``\Box`` ``\mathbf{G}`` (always), ``\lozenge`` ``\Diamond``
  ``\mathbf{F}`` (eventually), with a window as subscript: ``_{[0,H]}``, ``_{[t-H,t]}`` (the paper's
  trailing window), ``_{\mathcal{W}}`` / ``_{\mathcal{W}_t}`` (the paper's W_t = {t-H, …, t}: read as
  ``[0, H]``), ``_H`` (``[0, H]``), or none;
* ``\wedge \land \vee \lor \neg \lnot \rightarrow \Rightarrow \implies \iff``, ``\le \leq \ge \geq
  \lt \gt \neq \approx \in \pm \cdot \times``;
* ``\left( … \right)``, ``\left[ … \right]``, ``\left| … \right|``, ``\lvert … \rvert``,
  ``\lVert … \rVert`` (a magnitude), ``\frac{a}{b}``, ``\max``/``\min``, ``\abs{x}``;
* ``\bigwedge_{j=1}^{n}`` over an indexed signal (``|\tau_j| \le \tau^{\max}``: a comparison on a
  vector signal holds for every component, so the index is the vector's), and ``\bigwedge``,
  ``\bigvee``, ``\sum`` over an explicit index set (``_{i \in \{FL, FR, HL, HR\}}``: expanded);
* identifiers: Greek letters (``\psi`` → ``psi``, ``\epsilon`` → ``eps``), decorations (``\dot{q}_j``
  → ``q_dot_j``, ``\hat{x}`` → ``x_hat``), font macros (``h_{\text{body}}`` → ``h_body``,
  ``v^{\mathrm{ref}}_{y}`` → ``v_y_ref``: subscripts first, then superscripts), and a regime tag
  moved to the end (``\delta^{\mathrm{trot}}_{\mathrm{sync}}`` → ``delta_sync_trot``);
* ``$…$``, ``$$…$$``, ``\(…\)``, ``\[…\]`` delimiters, spacing (``\,`` ``\quad``), ``&`` and ``\\``
  of aligned environments, ``\displaystyle``, ``\label{…}``;
* a JSON-escape accident: an answer that wrote ``"\tau"`` in JSON has a TAB before ``au``, ``"\frac"``
  a form feed before ``rac``; those are read back as the macro (and said so).

Anything else raises :class:`LatexError`, a :class:`~specloco.llm.lenient.LenientParseError` that
names the text and its position (1-based, in the formula as written): an unknown macro, an unbalanced
``\left(`` or ``{``, a ``\bigvee`` over the components of a vector (not expressible: a comparison on a
vector holds for every component), a subscript that is not a name.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from specloco.llm.errors import LLMError
from specloco.llm.regimes import is_regime_part


class LatexError(LLMError):
    """LaTeX text that cannot be rewritten; the message names the text and its position.

    Attributes:
        fragment: the offending text; position: 1-based character position in ``text``; text: the formula.
    """

    def __init__(self, why: str, fragment: str, position: int, text: str):
        self.fragment, self.position, self.text = fragment, position, text
        super().__init__(f"{why}: '{fragment}' at position {position} in '{text}'")  # as written, unescaped


@dataclass(frozen=True)
class LatexRewrite:
    """The plain text and the rewrites applied (human-readable, in the order of the text)."""

    text: str
    notes: tuple[str, ...]


# --------------------------------------------------------------------------------------------------
# Tables (rendered in docs/llm-notations.md by notation_table_markdown)

TEMPORAL_MACROS = {"square": "G", "Box": "G", "boxdot": "G", "blacksquare": "G",
                   "lozenge": "F", "Diamond": "F", "diamond": "F", "Diamondblack": "F", "blacklozenge": "F"}
TEMPORAL_WORDS = {"G": "G", "F": "F", "always": "G", "globally": "G", "historically": "G", "Always": "G",
                  "eventually": "F", "finally": "F", "once": "F", "Eventually": "F"}
OPERATOR_MACROS = {
    "wedge": "and", "land": "and", "vee": "or", "lor": "or", "neg": "not", "lnot": "not",
    "rightarrow": "->", "Rightarrow": "->", "implies": "->", "to": "->", "longrightarrow": "->",
    "Longrightarrow": "->", "leftrightarrow": "<->", "Leftrightarrow": "<->", "iff": "<->",
    "longleftrightarrow": "<->", "Longleftrightarrow": "<->",
    "le": "<=", "leq": "<=", "leqslant": "<=", "leqq": "<=", "ge": ">=", "geq": ">=", "geqslant": ">=",
    "geqq": ">=", "lt": "<", "gt": ">", "neq": "!=", "ne": "!=", "approx": "≈", "simeq": "≈", "in": "in",
    "pm": "±", "cdot": "*", "times": "*", "ast": "*", "div": "/", "coloneqq": ":=", "triangleq": ":=",
    "eqqcolon": ":=", "doteq": ":=", "equiv": ":=",
}
GREEK = {
    "alpha": "alpha", "beta": "beta", "gamma": "gamma", "delta": "delta", "epsilon": "eps",
    "varepsilon": "eps", "zeta": "zeta", "eta": "eta", "theta": "theta", "vartheta": "theta", "iota": "iota",
    "kappa": "kappa", "lambda": "lambda", "mu": "mu", "nu": "nu", "xi": "xi", "pi": "pi", "varpi": "pi",
    "rho": "rho", "varrho": "rho", "sigma": "sigma", "varsigma": "sigma", "tau": "tau", "upsilon": "upsilon",
    "phi": "phi", "varphi": "phi", "chi": "chi", "psi": "psi", "omega": "omega", "Gamma": "Gamma",
    "Delta": "Delta", "Theta": "Theta", "Lambda": "Lambda", "Xi": "Xi", "Pi": "Pi", "Sigma": "Sigma",
    "Upsilon": "Upsilon", "Phi": "Phi", "Psi": "Psi", "Omega": "Omega", "ell": "l",
}
FONT_MACROS = frozenset({"mathrm", "text", "textrm", "textit", "textbf", "textsf", "texttt", "mathit", "mathsf",
                         "mathtt", "mathbf", "boldsymbol", "bm", "mathcal", "mathscr", "mathfrak", "operatorname",
                         "emph", "mbox", "textnormal", "mathnormal", "pmb"})
DECORATIONS = {"dot": "dot", "ddot": "ddot", "hat": "hat", "widehat": "hat", "bar": "bar", "overline": "bar",
               "tilde": "tilde", "widetilde": "tilde", "vec": "", "overrightarrow": "", "mathring": "ring",
               "check": "check", "breve": "breve", "underline": ""}
SIZE_MACROS = frozenset({"left", "right", "middle", "big", "Big", "bigg", "Bigg", "bigl", "bigr", "Bigl", "Bigr",
                         "biggl", "biggr", "Biggl", "Biggr", "bigm", "Bigm"})
IGNORED_MACROS = frozenset({"displaystyle", "textstyle", "scriptstyle", "limits", "nolimits", "nonumber", "notag",
                            "quad", "qquad", "enspace", "thinspace", "medspace", "thickspace", "negthinspace",
                            "hfill", "allowbreak", "mathstrut", "strut", "hspace", "phantom", "vphantom",
                            "hphantom"})
_IGNORED_WITH_ARG = frozenset({"label", "tag", "hspace", "vspace", "phantom", "vphantom", "hphantom"})
BIG_OPERATORS = {"bigwedge": "and", "bigvee": "or", "sum": "+"}
NOT_EXPRESSIBLE = {
    "forall": "a quantifier (write the components as a vector signal, or one formula each)",
    "exists": "a quantifier (a comparison on a vector signal holds for every component)",
    "prod": "a product over an index", "int": "an integral", "partial": "a derivative",
    "nabla": "a gradient", "infty": "an unbounded window or threshold (windows are finite: [0, H])",
    "mathbb": "a set or an indicator", "mathds": "a set or an indicator", "ldots": "an ellipsis",
    "dots": "an ellipsis", "cdots": "an ellipsis", "vdots": "an ellipsis", "log": "a logarithm",
    "exp": "an exponential", "sin": "a trigonometric function", "cos": "a trigonometric function",
    "arccos": "a trigonometric function", "mod": "a modulo", "pmod": "a modulo", "bmod": "a modulo",
    "mp": "a minus-plus", "setminus": "a set difference", "cup": "a set union", "cap": "a set intersection",
    "subset": "a set relation", "subseteq": "a set relation", "mid": "a set-builder bar",
}
_UNTIL_WHY = "an until operator (the grammar has past-time G and F only)"
_BRACKET_DELIMS = {"(": "(", ")": ")", "[": "[", "]": "]", ".": "", "lbrack": "[", "rbrack": "]",
                   "{": "(", "}": ")", "lbrace": "(", "rbrace": ")", "langle": "(", "rangle": ")"}
_BAR_DELIMS = {"|", "vert", "lvert", "rvert", "Vert", "lVert", "rVert", "\\|"}
_W_WINDOW = r"W(?:_?t)?"  # \\mathcal{W}, \\mathcal{W}_t, W_{t}: the paper's trailing window
_JSON_ESCAPES = {"\t": "t", "\b": "b", "\f": "f", "\r": "r", "\n": "n"}

_KNOWN = (set(TEMPORAL_MACROS) | set(OPERATOR_MACROS) | set(GREEK) | FONT_MACROS | set(DECORATIONS) | SIZE_MACROS
          | IGNORED_MACROS | _IGNORED_WITH_ARG | set(BIG_OPERATORS) | set(NOT_EXPRESSIBLE)
          | {"frac", "dfrac", "tfrac", "sqrt", "abs", "norm", "max", "min", "lvert", "rvert", "lVert", "rVert",
             "vert", "Vert", "begin", "end", "star", "prime", "lbrack", "rbrack", "lbrace", "rbrace", "langle",
             "rangle", "mathcal"})


def known_macros() -> frozenset[str]:
    """Every macro name this front end reads (without the backslash)."""
    return frozenset(_KNOWN)


def looks_like_latex(text: str) -> bool:
    """The text has a backslash, a ``$`` or a JSON-escape accident before a macro's letters."""
    return "\\" in text or "$" in text or _escape_accident(text) is not None


def _escape_accident(text: str):
    return re.search("[\t\b\f\r\n]([A-Za-z]+)", text) and next(
        (m for m in re.finditer("([\t\b\f\r\n])([A-Za-z]+)", text)
         if _JSON_ESCAPES[m.group(1)] + m.group(2) in _KNOWN and (m.group(1) != "\n" or "\\" in text)), None)


# --------------------------------------------------------------------------------------------------
# Tokens


@dataclass(frozen=True)
class _T:
    kind: str  # macro word num { } ^ _ $ ws char end
    text: str
    pos: int  # 0-based position in the source
    end: int


_TOKEN = re.compile(
    r"(?P<char>/\\(?![A-Za-z])|\\/|<->|<=>|<=|>=|=<|=>|==|!=|->|~=|\+/-|\*\*)|(?P<macro>\\(?:[A-Za-z]+\*?|.))|(?P<dollar>\$\$?)|(?P<brace>[{}])|(?P<script>[\^_])"
    r"|(?P<num>\d+(?:\.\d+)?)|(?P<word>[A-Za-z][A-Za-z0-9]*)|(?P<ws>\s+)|(?P<other>.)",
    re.DOTALL,
)


def _tokens(text: str) -> list[_T]:
    out = []
    for m in _TOKEN.finditer(text):
        kind = m.lastgroup or "char"
        value = m.group()
        if kind == "macro":
            value = value[1:].rstrip("*") if len(value) > 2 or value[1:].isalpha() else value[1:]
        kind = "char" if kind == "other" else kind  # ASCII /\ and \/ (and, or) are characters too
        out.append(_T({"dollar": "$", "brace": value, "script": value}.get(kind, kind), value, m.start(), m.end()))
    out.append(_T("end", "", len(text), len(text)))
    return out


# --------------------------------------------------------------------------------------------------
# The rewriter


@dataclass
class _Ctx:
    """The formula being rewritten and the rewrites so far: ``notes`` one by one, and the operator,
    name and delimiter rewrites, each listed once in one note per kind."""

    text: str
    notes: dict[str, None] = field(default_factory=dict)
    kinds: dict[str, dict[str, None]] = field(default_factory=dict)

    def note(self, n: str) -> None:
        self.notes.setdefault(n, None)

    def rewrite(self, kind: str, n: str) -> None:
        self.kinds.setdefault(kind, {}).setdefault(n, None)

    def all_notes(self) -> tuple[str, ...]:
        out = list(self.notes)
        for kind, items in self.kinds.items():
            out.append(f"LaTeX {kind}: {', '.join(items)}")
        return tuple(out)

    def fail(self, why: str, t: _T, end: int | None = None) -> LatexError:
        frag = self.text[t.pos:end if end is not None else t.end] or t.text or "the end"
        return LatexError(why, frag, t.pos + 1, self.text)


def _is_macro(t: _T, *names: str) -> bool:
    return t.kind == "macro" and t.text in names


class _Rewriter:
    """Rewrites one token list (the whole formula, or a group inside it) into plain text pieces."""

    def __init__(self, ctx: _Ctx, toks: list[_T]):
        self.ctx = ctx
        self.toks = toks if toks and toks[-1].kind == "end" else [*toks, _T("end", "", _end_of(toks), _end_of(toks))]
        self.i = 0
        self.out: list[str] = []
        self.last_closer = ""

    # token access -------------------------------------------------------------------------------
    def peek(self, k: int = 0) -> _T:
        return self.toks[min(self.i + k, len(self.toks) - 1)]

    def next(self) -> _T:
        t = self.peek()
        self.i = min(self.i + 1, len(self.toks) - 1)
        return t

    def skip_ws(self) -> None:
        while self.peek().kind == "ws":
            self.i += 1

    def next_non_ws(self) -> _T:
        j = self.i
        while self.toks[min(j, len(self.toks) - 1)].kind == "ws":
            j += 1
        return self.toks[min(j, len(self.toks) - 1)]

    def src(self, a: _T, b: _T) -> str:
        return self.ctx.text[a.pos:b.end]

    # groups ------------------------------------------------------------------------------------
    def brace_group(self) -> list[_T]:
        """The tokens inside ``{ … }`` (the ``{`` is next)."""
        open_t = self.next()
        depth, body = 1, []
        while True:
            t = self.next()
            if t.kind == "end":
                raise self.ctx.fail("unbalanced '{' (no matching '}')", open_t)
            if t.kind == "{":
                depth += 1
            elif t.kind == "}":
                depth -= 1
                if depth == 0:
                    return body
            body.append(t)

    def bracket_tokens(self) -> list[_T]:
        """``[ … ]`` as written after ``_`` (``G_[0,H]``), the brackets included."""
        out = [self.next()]
        while True:
            t = self.next()
            if t.kind == "end":
                raise self.ctx.fail("unbalanced '[' (no matching ']')", out[0])
            out.append(t)
            if t.kind == "char" and t.text == "]":
                return out

    def argument(self) -> list[_T]:
        """A macro argument: a ``{…}`` group, else one token."""
        self.skip_ws()
        t = self.peek()
        if t.kind == "{":
            return self.brace_group()
        if t.kind == "end":
            raise self.ctx.fail("a macro argument is missing", t)
        return [self.next()]

    def sub(self, toks: list[_T]) -> str:
        r = _Rewriter(self.ctx, toks)
        return r.run()

    def script_text(self, toks: list[_T], owner: _T) -> str:
        """A sub/superscript's content as text (``\\mathrm{cmd}`` → ``cmd``, ``\\max`` → ``max``)."""
        parts: list[str] = []
        r = _Rewriter(self.ctx, toks)
        while r.peek().kind != "end":
            t = r.peek()
            if t.kind == "macro" and t.text in FONT_MACROS:
                r.next()
                parts.append(r.script_text(r.argument(), owner))
            elif t.kind == "macro" and t.text in GREEK:
                r.next()
                parts.append(GREEK[t.text])
            elif t.kind == "macro" and t.text in ("max", "min", "star", "prime", "ast"):
                r.next()
                parts.append({"ast": "star"}.get(t.text, t.text))
            elif t.kind == "macro" and t.text in DECORATIONS:
                r.next()
                parts.append(r.decorated(t))
            elif t.kind == "macro" and t.text in ("{", "}", "_"):
                r.next()
                parts.append(t.text)
            elif t.kind == "macro" and t.text in ("in",):
                r.next()
                parts.append(" in ")
            elif t.kind == "macro" and t.text in (",", ";", ":", "!", " ", "quad"):
                r.next()
                parts.append(" ")
            elif t.kind == "macro" and t.text in ("ldots", "dots", "cdots"):
                r.next()
                parts.append("..")
            elif t.kind == "macro":
                raise self.ctx.fail(_unknown_why(t.text), t)
            elif t.kind in ("{", "}"):
                r.next()
            elif t.kind in ("^", "_"):
                r.next()
                parts.append("_")
            elif t.kind == "char" and t.text == "'":
                r.next()
                parts.append("prime")
            elif t.kind == "char" and t.text == "*":
                r.next()
                parts.append("star")
            else:
                r.next()
                parts.append(t.text)
        return "".join(parts).strip()

    # the main loop -----------------------------------------------------------------------------
    def run(self) -> str:
        while self.peek().kind != "end":
            self.step()
        return " ".join(p for p in self.out if p)

    def emit(self, text: str) -> None:
        self.out.append(text)

    def step(self) -> None:
        t = self.peek()
        k = t.kind
        if k == "ws":
            self.next()
        elif k == "$":
            self.next()
            self.ctx.note("LaTeX math delimiters $…$ removed")
        elif k == "{":
            body = self.brace_group()
            self.emit("(" + self.sub(body) + ")")
        elif k == "}":
            raise self.ctx.fail("unbalanced '}' (no matching '{')", t)
        elif k in ("^", "_"):
            self.next()
            arg = self.argument()
            text = self.script_text(arg, t)
            if k == "^" and re.fullmatch(r"-?\d+", text):
                self.emit("^" + text)  # a power of a parenthesised base
            else:
                raise self.ctx.fail(f"a {'superscript' if k == '^' else 'subscript'} follows no name", t,
                                    self.toks[self.i - 1].end)
        elif k == "num":
            self.next()
            self.emit(t.text)
        elif k == "word":
            self.identifier()
        elif k == "macro":
            self.macro()
        elif k == "char":
            self.next()
            if t.text in ("/\\", "\\/"):  # the ASCII spellings of and, or
                self.emit("and" if t.text == "/\\" else "or")
                self.ctx.rewrite("operators", f"{t.text} → {'and' if t.text == '/' + chr(92) else 'or'}")
            elif t.text == "&":
                self.ctx.note("LaTeX alignment '&' removed")
            elif t.text == "~":
                pass
            else:
                self.emit(t.text)
        else:  # pragma: no cover - every kind is handled above
            self.next()

    # identifiers -------------------------------------------------------------------------------
    def identifier(self, base: str | None = None, first: _T | None = None) -> None:
        """A name (a word, a Greek letter, a decorated or font-wrapped name) with its scripts; or a
        temporal operator written as a letter or word (``\\mathbf{G}_{[0,H]}``, ``F_{[0,H]}(``)."""
        if base is None:
            first = self.next()
            base = first.text
        assert first is not None
        if base in TEMPORAL_WORDS and self.temporal_follows():
            self.temporal(first, TEMPORAL_WORDS[base])
            return
        subs: list[str] = []
        sups: list[str] = []
        tags: list[str] = []
        while self.peek().kind in ("^", "_") or (self.peek().kind == "char" and self.peek().text == "'"):
            s = self.next()
            if s.kind == "char":
                sups.append("prime")
                continue
            arg = self.argument()
            if not arg:
                raise self.ctx.fail("an empty script", s)
            if s.kind == "_" and len(arg) == 1 and arg[0].kind in ("word", "num"):
                # ``p_3plus``, ``base_height``: an unbraced subscript word is all of the word
                text = arg[0].text
                while self.peek().kind in ("word", "num"):
                    text += self.next().text
            else:
                text = self.script_text(arg, s)
            if s.kind == "^" and re.fullmatch(r"-?\d+", text):
                self.emit(self.name(base, subs, sups, tags, first))
                self.emit("^" + text)  # x^2: a power
                return
            if re.fullmatch(r"[A-Za-z0-9]+\+", text):  # p_{3+}: three or more
                text = text[:-1] + "plus"
            part = re.sub(r"[^A-Za-z0-9]+", "_", text.replace("(", " ").replace(")", " ")).strip("_")
            if not part or not re.fullmatch(r"[A-Za-z0-9_]+", part) or re.search(r"[=<>+\-/\[\]]", text):
                raise self.ctx.fail("a sub- or superscript that is not a name", s, self.toks[self.i - 1].end)
            if is_regime_part(part):
                tags.append(part)
            else:
                (subs if s.kind == "_" else sups).append(part)
        self.emit(self.name(base, subs, sups, tags, first))

    def name(self, base: str, subs: list[str], sups: list[str], tags: list[str], first: _T) -> str:
        name = "_".join([base, *subs, *sups, *tags])
        written = self.ctx.text[first.pos:self.peek().pos].strip() if first is not None else base
        if (subs or sups or tags) and ("\\" in written or "{" in written or "^" in written):
            order = "; a regime tag goes last" if tags and (subs or sups) else ""
            self.ctx.rewrite("names", f"{written} → {name}{order}")
        return name

    def temporal_follows(self) -> bool:
        """After ``G``/``F`` (or a temporal word): a window subscript (``_{[0,H]}``, ``_{\\mathcal{W}}``;
        ``_H`` with an operand opening after it), or an operand opening (``(``, ``\\left(``, ``{``).
        ``F_z`` and ``G_{\\max}`` stay names."""
        if self.peek().kind != "_":
            return self.opens(self.next_non_ws())
        save = self.i
        try:
            s = self.next()
            if self.peek().kind == "char" and self.peek().text == "[":
                return True  # G_[0,H]
            text = self.script_text(self.argument(), s).replace(" ", "")
            after = self.next_non_ws()
        except LatexError:
            return False
        finally:
            self.i = save
        if re.fullmatch(r"[\[(].*[\])]", text) or re.fullmatch(_W_WINDOW, text):
            return True
        return bool(re.fullmatch(r"[A-Za-z][A-Za-z0-9]*", text)) and self.opens(after)

    @staticmethod
    def opens(n: _T) -> bool:
        return (n.kind == "char" and n.text in "([") or n.kind == "{" or (
            n.kind == "macro" and n.text in ("left", "big", "Big", "bigg", "Bigg", "bigl", "Bigl", "biggl", "Biggl"))

    def decorated(self, t: _T) -> str:
        """``\\dot{q}`` → ``q_dot``; ``\\vec{v}`` → ``v``."""
        arg = self.argument()
        written = self.ctx.text[t.pos:self.toks[self.i - 1].end]
        inner = self.script_text(arg, t)
        inner = re.sub(r"[^A-Za-z0-9]+", "_", inner).strip("_")
        if not inner:
            raise self.ctx.fail(f"\\{t.text} of nothing", t)
        suffix = DECORATIONS[t.text]
        name = f"{inner}_{suffix}" if suffix else inner
        self.ctx.rewrite("names", f"{written} → {name}")
        return name

    # temporal operators ------------------------------------------------------------------------
    def temporal(self, first: _T, op: str) -> None:
        """``op`` with its window subscript (if any) → ``G[lo,hi]``."""
        window = None
        start = first
        if self.peek().kind == "_":
            s = self.next()
            arg = self.bracket_tokens() if self.peek().kind == "char" and self.peek().text == "[" else self.argument()
            window = self.window(arg, s)
        elif self.peek().kind == "^":
            s = self.peek()
            raise self.ctx.fail("a superscript on a temporal operator", s)
        written = self.ctx.text[start.pos:self.toks[self.i - 1].end]
        if window is None and self.next_non_ws().kind == "char" and self.next_non_ws().text == "[":
            self.emit(op)  # a plain window follows: G[0,H](...) inside LaTeX text
            return
        if window is None:  # \Box \neg (...): the lenient reader wants a window or a bracket after G
            self.ctx.note(f"LaTeX {written.strip()} without a window read as {op}[0,H]")
            self.emit(f"{op}[0,H]")
            return
        self.ctx.note(f"LaTeX {written.strip()} → {op}{window}")
        self.emit(f"{op}{window}")

    def window(self, arg: list[_T], s: _T) -> str:
        text = self.script_text(arg, s).replace(" ", "")
        m = re.fullmatch(r"[\[(]([^,;:]+)[,;:]([^\])]+)[\])]", text)
        if m:
            lo, hi = m.groups()
            if "." in lo + hi and not re.fullmatch(r"[\d.]+", lo + hi):
                raise self.ctx.fail("a window bound that is neither an integer nor a symbol", s, self.toks[self.i - 1].end)
            return f"[{lo},{hi}]"
        if re.fullmatch(_W_WINDOW, text):
            self.ctx.note("LaTeX window \\mathcal{W} (the paper's trailing window W_t = {t-H, …, t}) read as [0, H]")
            return "[0,H]"
        if re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", text):
            return f"[0,{text}]"
        raise self.ctx.fail("a window that is neither [a, b] nor a symbol", s, self.toks[self.i - 1].end)

    # macros ------------------------------------------------------------------------------------
    def macro(self) -> None:
        t = self.next()
        name = t.text
        if name in TEMPORAL_MACROS:
            self.temporal(t, TEMPORAL_MACROS[name])
        elif name in OPERATOR_MACROS:
            op = OPERATOR_MACROS[name]
            self.ctx.rewrite("operators", f"\\{name} → {op}")
            self.emit(op)
        elif name in GREEK:
            self.identifier(GREEK[name], t)
        elif name in DECORATIONS:
            self.identifier(self.decorated(t), t)
        elif name in FONT_MACROS:
            arg = self.argument()
            inner = self.script_text(arg, t)
            if inner == "U" and name in ("mathcal", "mathbf", "mathsf", "mathscr"):
                raise self.ctx.fail(f"LaTeX \\{name}{{U}} is not expressible ({_UNTIL_WHY})", t,
                                    self.toks[self.i - 1].end)
            if re.fullmatch(r"[A-Za-z][A-Za-z0-9]*", inner):
                if name in ("mathcal", "mathscr") and inner == "W":
                    self.ctx.note("LaTeX \\mathcal{W} read as the window symbol W")
                self.identifier(inner, t)
            elif re.fullmatch(r"[A-Za-z][A-Za-z0-9_ ]*", inner) and name in ("text", "textrm", "mathrm", "textit"):
                words = inner.split()
                if len(words) == 1:
                    self.identifier(words[0], t)
                else:  # \text{ and } between conditions
                    self.emit(" ".join(words))
            elif inner.strip() == "":
                pass
            else:
                self.emit(self.sub(arg))
        elif name in SIZE_MACROS:
            self.sized(t)
        elif name in ("lvert", "vert", "rvert", "lVert", "Vert", "rVert", "|"):
            self.bars(t)
        elif name in ("frac", "dfrac", "tfrac"):
            a, b = self.argument(), self.argument()
            self.ctx.rewrite("operators", f"\\{name}{{a}}{{b}} → (a)/(b)")
            self.emit(f"(({self.sub(a)})/({self.sub(b)}))")
        elif name == "sqrt":
            self.skip_ws()
            if self.peek().kind == "char" and self.peek().text == "[":
                raise self.ctx.fail("a root of higher order is not expressible", t)
            self.emit(f"sqrt({self.sub(self.argument())})")
        elif name in ("abs", "norm"):
            self.ctx.rewrite("operators", f"\\{name}{{x}} → abs(x)")
            self.emit(f"abs({self.sub(self.argument())})")
        elif name in ("max", "min"):
            self.extremum(t)
        elif name in BIG_OPERATORS:
            self.big_operator(t)
        elif name in IGNORED_MACROS or name in (",", ";", ":", "!", " "):
            if name in _IGNORED_WITH_ARG:
                self.argument()
        elif name in _IGNORED_WITH_ARG:
            self.argument()
        elif name in ("begin", "end"):
            env = self.script_text(self.argument(), t)
            self.ctx.note(f"LaTeX environment {env} removed")
        elif name in ("(", ")", "[", "]"):
            self.ctx.note("LaTeX math delimiters \\( \\) / \\[ \\] removed")
        elif name == "\\":
            self.ctx.note("LaTeX line break \\\\ removed")
        elif name in ("{", "}"):
            self.emit(name)
        elif name == "_":
            self.emit("_")
        elif name in ("star", "prime"):
            raise self.ctx.fail(f"\\{name} follows no name", t)
        else:
            raise self.ctx.fail(_unknown_why(name), t)

    def delimiter(self, size: _T) -> tuple[str, _T]:
        """The delimiter after ``\\left``/``\\big``…: its kind (``(``, ``|``, ``‖``, ``""``) and token."""
        self.skip_ws()
        d = self.next()
        key = d.text if d.kind in ("char", "macro") else ""
        if d.kind == "macro" and key == "|":
            key = "\\|"
        if key in _BRACKET_DELIMS:
            return _BRACKET_DELIMS[key], d
        if key in _BAR_DELIMS:
            return ("‖" if key in ("Vert", "lVert", "rVert", "\\|") else "|"), d
        raise self.ctx.fail(f"\\{size.text} is not followed by a delimiter", size, d.end)

    def sized(self, t: _T) -> None:
        """``\\left( … \\right)`` (the pair is matched here), ``\\big(`` alone."""
        kind, d = self.delimiter(t)
        if t.text in ("right", "middle") or t.text.endswith("r"):
            raise self.ctx.fail("unbalanced \\right (no matching \\left)", t, d.end) if t.text == "right" else \
                self.ctx.fail(f"\\{t.text} without an opening \\{t.text[:-1]}l", t, d.end)
        closer = "right" if t.text == "left" else (t.text[:-1] + "r" if t.text.endswith("l") else None)
        if closer is None:  # \big( alone: just the delimiter
            self.emit({"|": "|", "‖": "‖"}.get(kind, kind))
            return
        body, close_kind = self.until_closer(t, d, closer)
        close_tok = self.last_closer
        inner = self.sub(body)
        shown = {"|": "abs(…)", "‖": "abs(…)", "(": "( … )", "[": "[ … ]"}.get(kind, "…")
        self.ctx.rewrite("delimiters", f"\\{t.text}{d.text} … \\{closer}{close_tok} → {shown}")
        if kind in ("|", "‖"):
            self.emit(f"abs({inner})")
        elif kind in ("(", "["):
            self.emit(f"{kind}{inner}{')' if kind == '(' else ']'}")
        else:  # \left. … \right)
            self.emit(f"{inner} {close_kind}")

    def until_closer(self, left: _T, d: _T, closer: str) -> tuple[list[_T], str]:
        opener = left.text
        depth, body = 1, []
        while True:
            t = self.next()
            if t.kind == "end":
                raise self.ctx.fail(f"unbalanced \\{opener}{d.text} (no matching \\{closer})", left, d.end)
            if _is_macro(t, opener):
                depth += 1
            elif _is_macro(t, closer):
                depth -= 1
                if depth == 0:
                    kind, d2 = self.delimiter(t)
                    self.last_closer = d2.text
                    return body, kind
            body.append(t)

    def bars(self, t: _T) -> None:
        """``\\lvert x \\rvert`` / ``\\lVert x \\rVert`` → ``abs(x)``; a lone ``\\vert`` → ``|``."""
        if t.text in ("lvert", "lVert"):
            closer = "rvert" if t.text == "lvert" else "rVert"
            depth, body = 1, []
            while True:
                u = self.next()
                if u.kind == "end":
                    raise self.ctx.fail(f"unbalanced \\{t.text} (no matching \\{closer})", t)
                if _is_macro(u, t.text):
                    depth += 1
                elif _is_macro(u, closer):
                    depth -= 1
                    if depth == 0:
                        break
                body.append(u)
            self.ctx.rewrite("delimiters", f"\\{t.text} … \\{closer} → abs(…)")
            self.emit(f"abs({self.sub(body)})")
        elif t.text in ("rvert", "rVert"):
            raise self.ctx.fail(f"unbalanced \\{t.text} (no matching \\l{t.text[1:]})", t)
        else:
            self.emit("‖" if t.text in ("Vert", "|") else "|")

    # indices: \max_j, \bigwedge_{j=1}^{12}, \sum_{i \in \{FL, FR\}} ----------------------------------
    def index(self, t: _T) -> tuple[str | None, list[str] | None, str]:
        """``(index variable, explicit items or None, as written)`` of a big operator's scripts."""
        start = t
        var, items, rng = None, None, ""
        while self.peek().kind in ("_", "^"):
            s = self.next()
            text = self.script_text(self.argument(), s)
            if s.kind == "^":
                rng = text
                continue
            m = re.fullmatch(r"\s*([A-Za-z])\s*(?:=\s*([A-Za-z0-9]+)\s*)?", text)
            m2 = re.fullmatch(r"\s*([A-Za-z])\s+in\s*\{(.*)\}\s*", text)
            if m:
                var = m.group(1)
            elif m2:
                var = m2.group(1)
                items = [x.strip() for x in m2.group(2).split(",") if x.strip()]
                if not items or not all(re.fullmatch(r"[A-Za-z0-9]+", x) for x in items):
                    raise self.ctx.fail("an index set that is not a list of names", s, self.toks[self.i - 1].end)
            else:
                raise self.ctx.fail(f"the index of \\{t.text} is neither 'j', 'j=1' nor 'j \\in \\{{…\\}}'", s,
                                    self.toks[self.i - 1].end)
        written = self.ctx.text[start.pos:self.toks[self.i - 1].end]
        if var is None and rng:
            raise self.ctx.fail(f"\\{t.text} has an upper index but no index variable", t, self.toks[self.i - 1].end)
        return var, items, written

    def operand_tokens(self) -> list[_T]:
        """The tokens of the next operand: a group, a bar pair, or a name with its scripts."""
        self.skip_ws()
        j0 = self.i
        t = self.peek()
        if t.kind == "{":
            self.brace_group()
        elif t.kind == "char" and t.text in "([|":
            closer = {"(": ")", "[": "]", "|": "|"}[t.text]
            self.next()
            depth = 1
            while True:
                u = self.next()
                if u.kind == "end":
                    raise self.ctx.fail(f"unbalanced {t.text!r}", t)
                if u.kind == "char" and u.text == closer and (closer != "|" or depth == 1):
                    depth -= 1
                    if depth == 0:
                        break
                elif u.kind == "char" and u.text == t.text and closer != "|":
                    depth += 1
        elif t.kind == "macro" and t.text in SIZE_MACROS:
            self.next()
            self.delimiter(t)
            closer = "right" if t.text == "left" else t.text[:-1] + "r"
            self.until_closer(t, self.toks[self.i - 1], closer)
        elif t.kind == "macro" and t.text in ("lvert", "lVert"):
            self.next()
            self.bars(t)
            self.out.pop()
        else:
            self.next()
            if t.kind == "macro" and (t.text in FONT_MACROS or t.text in DECORATIONS):
                self.argument()
            while self.peek().kind in ("^", "_"):
                self.next()
                self.argument()
        return self.toks[j0:self.i]

    def rest_of_group(self) -> list[_T]:
        """The tokens up to the end of the enclosing group (an unmatched ``)`` or ``]``)."""
        j0, depth = self.i, 0
        while self.peek().kind != "end":
            t = self.peek()
            if t.kind == "char" and t.text in "([":
                depth += 1
            elif t.kind == "char" and t.text in ")]":
                if depth == 0:
                    break
                depth -= 1
            self.next()
        return self.toks[j0:self.i]

    def substituted(self, body: list[_T], var: str, item: str) -> list[_T]:
        """``body`` with the index ``var`` (as a subscript, or alone) replaced by ``item``."""
        out: list[_T] = []
        k = 0
        while k < len(body):
            t = body[k]
            if t.kind == "_" and k + 1 < len(body) and body[k + 1].kind == "word" and body[k + 1].text == var:
                out += [t, _T("word", item, body[k + 1].pos, body[k + 1].end)]
                k += 2
                continue
            if (t.kind == "_" and k + 3 < len(body) and body[k + 1].kind == "{" and body[k + 2].text == var
                    and body[k + 3].kind == "}"):
                out += [t, _T("word", item, body[k + 2].pos, body[k + 2].end)]
                k += 4
                continue
            out.append(t)
            k += 1
        return out

    def big_operator(self, t: _T) -> None:
        op = BIG_OPERATORS[t.text]
        var, items, written = self.index(t)
        self.skip_ws()
        nxt = self.peek()
        grouped = nxt.kind == "{" or (nxt.kind == "char" and nxt.text in "([") or _is_macro(nxt, "left")
        # a sum adds the next term; a big and/or holds the rest of the group unless a bracket follows
        body = self.operand_tokens() if grouped or op == "+" else self.rest_of_group()
        if not body:
            raise self.ctx.fail(f"\\{t.text} has no operand", t)
        if items is not None and var is not None:
            parts = [self.sub(self.substituted(body, var, item)) for item in items]
            self.ctx.note(f"LaTeX {written} expanded over {', '.join(items)}")
            self.emit("(" + f" {op} ".join(f"({p})" for p in parts) + ")")
            return
        if op != "and":
            raise self.ctx.fail(
                f"LaTeX \\{t.text} over the components of an indexed signal is not expressible (a comparison on "
                "a vector signal holds for every component; write the components by name: "
                "_{i \\in \\{FL, FR, HL, HR\\}})", t)
        indexed = sorted({self.ctx.text[b.pos:b.end] for a, b in zip(body, body[1:])
                          if a.kind == "_" and b.kind == "word" and b.text == var})
        self.ctx.note(f"LaTeX {written} over the indexed signal{'s' if len(indexed) != 1 else ''} "
                      f"(index {var}) read as every component of the vector signal (a comparison on a vector "
                      "signal holds for every component)")
        self.emit("(" + self.sub(body) + ")")

    def extremum(self, t: _T) -> None:
        """``\\max``/``\\min``, with an index (``\\max_j |\\tau_j|``) or arguments (``\\max(a, b)``)."""
        if self.peek().kind not in ("_", "^"):
            self.emit(t.text)
            return
        var, items, written = self.index(t)
        body = self.operand_tokens()
        if items is not None and var is not None:
            parts = [self.sub(self.substituted(body, var, item)) for item in items]
            self.ctx.note(f"LaTeX {written} expanded over {', '.join(items)}")
            self.emit(f"{t.text}(" + ", ".join(parts) + ")")
            return
        self.ctx.note(f"LaTeX {written} over the components of a vector signal read as the signal itself "
                      "(exact under an upper bound on a max or a lower bound on a min: a comparison on a "
                      "vector signal holds for every component)")
        self.emit(f"{t.text}({self.sub(body)})")


def _end_of(toks: list[_T]) -> int:
    return toks[-1].end if toks else 0


def _unknown_why(name: str) -> str:
    if name in NOT_EXPRESSIBLE:
        return f"LaTeX \\{name} is not expressible ({NOT_EXPRESSIBLE[name]})"
    return "unknown LaTeX macro"


def _restore_escapes(text: str, ctx_notes: dict[str, None]) -> str:
    def fix(m: re.Match) -> str:
        word = _JSON_ESCAPES[m.group(1)] + m.group(2)
        if word in _KNOWN and (m.group(1) != "\n" or "\\" in text):
            ctx_notes.setdefault(f"JSON escape read back as LaTeX: \\{word} (the answer's backslash was not "
                                 "escaped in its JSON string)", None)
            return "\\" + word
        return m.group()

    return re.sub("([\t\b\f\r\n])([A-Za-z]+)", fix, text)


def to_plain(text: str) -> LatexRewrite:
    """Rewrite LaTeX formula text into the plain text :func:`specloco.llm.lenient.parse_lenient` reads.

    Raises:
        LatexError: an unknown or inexpressible macro, unbalanced ``\\left``/``\\right`` or braces,
            a script that is not a name; the message names the text and its position.
    """
    notes: dict[str, None] = {}
    source = _restore_escapes(str(text), notes)
    ctx = _Ctx(source, notes)
    plain = _Rewriter(ctx, _tokens(source)).run()
    notes = dict.fromkeys(ctx.all_notes())
    plain = re.sub(r"\s+", " ", plain).strip()
    # a formula's own name written before it: \varphi_{\tau} = \mathbf{G}(...)
    m = re.match(r"^([A-Za-z_][A-Za-z0-9_]*)\s*(?::=|=(?![=<>]))\s*(?=(?:G|F)\s*[\[(])", plain)
    if m:
        notes.setdefault(f"formula name {m.group(1)} = removed", None)
        plain = plain[m.end():]
    return LatexRewrite(plain, tuple(notes))


def notation_table_markdown() -> str:
    """The LaTeX front end's tables as Markdown (docs/llm-notations.md)."""
    def macros(names) -> str:
        return ", ".join(f"`\\{n}`" for n in names)

    lines = ["| LaTeX | Read as |", "|---|---|"]
    by_target: dict[str, list[str]] = {}
    for name, target in TEMPORAL_MACROS.items():
        by_target.setdefault(f"`{target}` (window from the subscript)", []).append(name)
    for name, target in OPERATOR_MACROS.items():
        by_target.setdefault(f"`{target}`", []).append(name)
    for target, names in by_target.items():
        lines.append(f"| {macros(names)} | {target} |")
    lines.append(f"| {macros(GREEK)} | the letter's name (`\\epsilon`, `\\varepsilon` → `eps`) |")
    lines.append(f"| {macros(sorted(FONT_MACROS))} | their content (`\\mathbf{{G}}`, `\\mathbf{{F}}`: temporal operators; "
                 "`\\mathcal{{W}}` as a window: `[0, H]`) |")
    lines.append(f"| {macros(DECORATIONS)} | the name with a suffix (`\\dot{{q}}` → `q_dot`; `\\vec`: none) |")
    lines.append(f"| {macros(sorted(SIZE_MACROS))} | the delimiter; `\\left\\| … \\right\\|` → `abs(…)` |")
    lines.append(f"| {macros(BIG_OPERATORS)} | over `_{{i \\in \\{{…\\}}}}`: expanded; `\\bigwedge_{{j=1}}^{{n}}`: every "
                 "component of the indexed vector signal |")
    lines.append(f"| {macros(sorted(IGNORED_MACROS | _IGNORED_WITH_ARG))} | removed |")
    lines += ["", "| Not expressible (reported with the reason) | Why |", "|---|---|"]
    by_why: dict[str, list[str]] = {}
    for name, why in NOT_EXPRESSIBLE.items():
        by_why.setdefault(why, []).append(f"`\\{name}`")
    by_why.setdefault(_UNTIL_WHY, []).append("`\\mathcal{U}`")
    for why, names in by_why.items():
        lines.append(f"| {', '.join(names)} | {why} |")
    return "\n".join(lines) + "\n"
