r"""Signal names of mathematical notation, and signals an answer describes in words.

Three documented rules on top of the alias table (:mod:`specloco.llm.aliases`), applied by the
resolver (:mod:`specloco.llm.importers.resolve`) only where the alias table has no entry:

1. :data:`NOTATION_ALIASES`: the names the LaTeX front end builds for common symbols
   (``\tau_j`` → ``tau_j``, ``\dot{q}_j`` → ``q_dot_j``, ``h_{\text{body}}`` → ``h_body``,
   ``\dot{\psi}`` → ``psi_dot``) and the registry's other body rates (``v_z``, ``\omega_x``).
2. :data:`GREEK_SIGNALS`: the paper's own notation uses a bare Greek letter for a signal and the same
   letter with a subscript for its threshold (``|\phi| \leq \phi_{\max}``: φ is roll, θ pitch). A bare
   letter is read so only in a comparison that also holds such a threshold named from it (a bare
   letter alone is a threshold: answers use ``\tau`` or ``\theta`` for those too).
3. :func:`match_description`: a symbol the answer describes in a ``signals`` field
   (``"h_{\text{body}}": "trunk height above ground [m]"``) is matched to the registry by that text:
   its words against each signal's name, catalogue description and aliases, the alias names among
   its phrases counting most, and its unit (``[m]``) against the signal's. A description that matches
   no signal, or two equally, leaves the symbol unmapped with the candidates named.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Any

from specloco.catalog import SIGNALS
from specloco.llm.aliases import Alias, alias_table, lookup_alias, lookup_unmeasured, norm_key
from specloco.llm.regimes import regime_name, split_tag

# target expression -> (names, kind, note)
NOTATION_ALIASES: list[tuple[str, tuple[str, ...], str, str]] = [
    ("joint_torque", ("tau_j", "tau_i", "tau_k", "tau_joint_j", "tau_m_j", "tau_motor_j"), "exact", ""),
    ("joint_vel", ("q_dot_j", "q_dot_i", "q_dot_k", "dot_q_j", "qdot_j", "dq_j", "q_j_dot", "omega_joint_j"),
     "exact", ""),
    ("joint_pos_offset", ("delta_q_j", "dq_offset_j", "q_j_offset", "q_offset_j", "q_dev_j"), "exact", ""),
    ("base_height", ("h_body", "h_trunk", "z_trunk", "h_b", "z_b", "p_z", "h_torso_z", "z_root", "h_root",
                     "trunk_z", "body_h"), "exact", ""),
    ("com_height", ("h_com", "z_c_o_m", "com_h", "h_cog"), "exact", ""),
    ("foot_height", ("z_foot_i", "z_foot_j", "h_foot_i", "h_foot_j", "z_foot", "h_foot", "foot_z", "z_f_i",
                     "h_f_i"), "exact", ""),
    ("foot_speed", ("v_foot_i", "v_foot_j", "v_foot", "foot_velocity", "v_f_i"), "exact", ""),
    ("vz", ("v_z", "vel_z", "vertical_velocity", "base_vz", "lin_vel_z", "z_dot", "dot_z"), "exact", ""),
    ("wx", ("w_x", "omega_x", "roll_rate", "ang_vel_x", "phi_dot", "dot_phi"), "exact", ""),
    ("wy", ("w_y", "omega_y", "pitch_rate", "ang_vel_y", "theta_dot", "dot_theta"), "exact", ""),
    ("wz", ("psi_dot", "dot_psi", "omega_yaw_rate"), "exact", ""),
    ("wz_cmd", ("psi_dot_cmd", "psi_dot_ref", "psi_dot_des", "dot_psi_cmd", "dot_psi_ref", "psi_dot_star"),
     "exact", ""),
    ("contact_count", ("n_c_t", "n_contacts_t", "n_stance_t"), "exact", ""),
]

#: The paper's notation (φ roll, θ pitch) and the gait literature's (β duty factor): a bare Greek letter
#: beside a threshold named from it is this signal.
GREEK_SIGNALS: dict[str, str] = {"phi": "roll", "theta": "pitch", "beta": "duty_factor"}
_GREEK_WHAT = {"phi": "the paper's φ: the torso's roll", "theta": "the paper's θ: the torso's pitch",
               "beta": "β: the duty factor, as in the gait literature"}
#: Bare Greek letters of the same notation for quantities the registry does not measure.
GREEK_UNMEASURED: dict[str, str] = {
    "psi": "ψ (yaw angle) is a heading; the registry has velocities, not positions or headings "
           "(closest registry signal: wz_error)",
}
_THRESHOLD_WORDS = frozenset({"max", "min", "lim", "limit", "thr", "th", "thresh", "threshold", "bound", "tol",
                              "lo", "hi", "low", "high", "lower", "upper", "ref", "nom", "star", "des", "0"})


def _build() -> dict[str, Alias]:
    out: dict[str, Alias] = {}
    for expr, names, kind, note in NOTATION_ALIASES:
        for n in names:
            k = norm_key(n)
            if k in out and out[k].expr != expr:
                raise AssertionError(f"notation alias {n!r} maps to two targets")
            out[k] = Alias(expr, kind, note)
    return out


_BY_NORM = _build()


def lookup_notation(name: str) -> Alias | None:
    """The registry expression a notation name stands for (table 1), else ``None``."""
    return _BY_NORM.get(norm_key(name))


def lookup(name: str) -> tuple[Alias, str] | None:
    """``(alias, which table)``: the alias table first, then the notation table."""
    found = lookup_alias(name)
    if found is not None:
        return found, "alias"
    found = lookup_notation(name)
    return (found, "notation alias") if found is not None else None


def greek_reading(names: set[str], signals) -> dict[str, tuple[str, str]]:
    """``letter -> (signal, note)`` for the bare Greek letters of :data:`GREEK_SIGNALS` in a comparison's
    names that stand beside a threshold named from them (``phi`` and ``phi_max``), or that stand
    together (``max(|phi|, |theta|)``: roll and pitch)."""
    out: dict[str, tuple[str, str]] = {}
    together = "phi" in names and "theta" in names
    for letter, signal in GREEK_SIGNALS.items():
        if letter not in names or signal not in signals:
            continue
        threshold = next((n for n in sorted(names) if _threshold_of(n, letter)), None)
        if threshold is not None:
            out[letter] = (signal, f"{letter} read as {signal} ({_GREEK_WHAT[letter]}, beside its threshold "
                                   f"{threshold})")
        elif together and letter in ("phi", "theta"):
            out[letter] = (signal, f"{letter} read as {signal} (the paper's bare φ and θ together: the torso's roll "
                                   "and pitch)")
    return out


def greek_unmeasured(names: set[str]) -> str | None:
    for letter, why in GREEK_UNMEASURED.items():
        if letter in names and any(_threshold_of(n, letter) for n in names):
            return why
    return None


def _threshold_of(name: str, letter: str) -> bool:
    parts = name.split("_")
    return len(parts) > 1 and parts[0] == letter and any(p.lower() in _THRESHOLD_WORDS for p in parts[1:])


# --------------------------------------------------------------------------------------------------
# Signals described in words

_UNIT_ALIASES = {
    "m": "m", "meter": "m", "meters": "m", "metre": "m", "metres": "m", "m/s": "m/s", "ms^-1": "m/s",
    "m·s^-1": "m/s", "rad": "rad", "radian": "rad", "radians": "rad", "rad/s": "rad/s", "n": "N", "newton": "N",
    "newtons": "N", "nm": "N·m", "n·m": "N·m", "n m": "N·m", "n*m": "N·m", "n.m": "N·m", "w": "W", "watt": "W",
    "watts": "W", "-": "1", "1": "1", "unitless": "1", "dimensionless": "1",
}
_SYNONYMS = {
    "trunk": "torso", "body": "torso", "base": "torso", "torso": "torso", "chassis": "torso",
    "ground": "floor", "floor": "floor", "terrain": "floor",
    "commanded": "command", "command": "command", "target": "command", "desired": "command", "reference": "command",
    "ref": "command", "setpoint": "command", "cmd": "command", "joystick": "command",
    "speed": "velocity", "velocity": "velocity", "vel": "velocity",
    "longitudinal": "forward", "forward": "forward", "sideways": "lateral", "lateral": "lateral",
    "sidewise": "lateral", "yaw": "yaw", "heading": "yaw", "turning": "yaw",
    "rate": "rate", "angular": "angular",
    "feet": "foot", "foot": "foot", "legs": "foot", "leg": "foot",
    "torques": "torque", "torque": "torque", "joints": "joint", "joint": "joint", "motors": "motor",
    "motor": "motor", "contacts": "contact", "touching": "contact", "touch": "contact", "stance": "contact",
    "errors": "error", "error": "error", "deviation": "error",
    "height": "height", "altitude": "height", "elevation": "height",
    "centre": "center", "center": "center", "diag": "diagonal", "diag2": "diagonal", "diagonal": "diagonal",
    "sync": "sync", "synchronization": "sync", "synchronisation": "sync", "desync": "sync",
    "desynchronization": "sync", "desynchronisation": "sync", "desynchronised": "sync", "desynchronized": "sync",
    "asynchrony": "sync", "synchrony": "sync",
}
_DESC_STOP = frozenset({"the", "of", "a", "an", "in", "at", "on", "to", "for", "and", "or", "is", "its", "it",
                        "per", "with", "from", "by", "as", "this", "that", "each", "step", "signal", "value",
                        "measured", "current", "robot", "robot's", "s", "i", "j", "k", "t"})


def _desc_words(text: str) -> list[str]:
    words = re.findall(r"[a-z0-9]+", text.lower())
    return [_SYNONYMS.get(w, w) for w in words if w not in _DESC_STOP]


def _unit_of(text: str) -> str | None:
    m = re.search(r"[\[(]\s*([^\[\]()]{1,12}?)\s*[\])]\s*$", text.strip())
    if not m:
        m = re.search(r"\bin\s+(m/s|rad/s|rad|m|N·m|Nm|N|W)\s*$", text.strip(), re.IGNORECASE)
    if not m:
        return None
    u = m.group(1).strip().lower().replace(" ", " ").replace("^{-1}", "^-1").replace("\\cdot", "·")
    return _UNIT_ALIASES.get(u)


def _vocabulary() -> dict[str, tuple[set[str], set[str]]]:
    """signal -> (its words: name, description, aliases; its alias phrases, as normalised keys)."""
    out: dict[str, tuple[set[str], set[str]]] = {}
    phrases: dict[str, set[str]] = {}
    for expr, _kind, names, _note in alias_table() + [(e, k, n, o) for e, n, k, o in NOTATION_ALIASES]:
        if expr in SIGNALS and _kind == "exact":
            phrases.setdefault(expr, set()).update(norm_key(n) for n in names)
    for name, info in SIGNALS.items():
        words = set(_desc_words(name.replace("_", " "))) | set(_desc_words(info.description))
        for p in phrases.get(name, ()):
            words |= set(_desc_words(p.replace("_", " ")))
        out[name] = (words, phrases.get(name, set()) | {name})
    return out


_VOCAB: dict[str, tuple[set[str], set[str]]] | None = None


@dataclass(frozen=True)
class DescriptionMatch:
    """The signal a description names (``signal``) with the note, or ``None`` with the reason."""

    signal: str | None
    text: str


def match_description(symbol: str, description: str, signals) -> DescriptionMatch:
    """The registry signal (among ``signals``) that ``description`` names; see the module docstring."""
    global _VOCAB
    if _VOCAB is None:
        _VOCAB = _vocabulary()
    unit = _unit_of(description)
    text = re.sub(r"[\[(][^\[\]()]{1,12}[\])]\s*$", "", description.strip()) if unit else description
    words = set(_desc_words(text))
    raw = [w for w in re.findall(r"[a-z0-9]+", text.lower()) if w not in _DESC_STOP]
    grams = {"_".join(raw[i:j]) for i in range(len(raw)) for j in range(i + 1, min(len(raw), i + 5) + 1)}
    hits: dict[str, int] = {}  # signal -> the longest phrase of the description naming it (a name or an alias)
    for g in grams:
        found = lookup(g)
        target = g if g in SIGNALS else (found[0].expr if found and found[0].kind == "exact" else None)
        if target in SIGNALS:
            hits[target] = max(hits.get(target, 0), len(g.split("_")))
    unmeasured = [g for g in grams if lookup_unmeasured(g)]
    longest_unmeasured = max((len(g.split("_")) for g in unmeasured), default=0)
    if longest_unmeasured > max(hits.values(), default=0):
        g = max(unmeasured, key=lambda g: len(g.split("_")))
        reason, closest = lookup_unmeasured(g)
        hint = f" (closest registry signal: {closest})" if closest else ""
        return DescriptionMatch(None, f"{symbol} described as {description.strip()!r}: {reason}{hint}")
    df: dict[str, int] = {}
    for vocab, _phrases in _VOCAB.values():
        for w in vocab:
            df[w] = df.get(w, 0) + 1
    n_sig = len(_VOCAB)
    scores: dict[str, float] = {}
    for name in signals:
        if name not in _VOCAB:
            continue
        vocab, phrases = _VOCAB[name]
        if unit is not None and SIGNALS[name].unit != unit:
            continue
        own = set(_desc_words(name.replace("_", " ")))
        score = sum(math.log(1.0 + n_sig / df[w]) * (2.0 if w in own else 1.0) for w in words & vocab)
        hit = hits.get(name, 0)
        score += 3.0 * hit if hit >= 2 else 0.5 * hit
        if score:
            scores[name] = score
    said = f"{symbol} described as {description.strip()!r}"
    if not scores:
        why = f" in [{unit}]" if unit else ""
        return DescriptionMatch(None, f"{said} matches no registry signal{why}")
    ranked = sorted(scores.items(), key=lambda kv: -kv[1])
    best, top = ranked[0]
    second = ranked[1][1] if len(ranked) > 1 else 0.0
    if top - second < 1.0 or top < 3.0:
        names = ", ".join(n for n, _ in ranked[:3])
        return DescriptionMatch(None, f"{said} does not name one registry signal (closest: {names})")
    return DescriptionMatch(best, f"{said} → {best} (matched by its description)")


def described_symbols(value) -> dict[str, str]:
    """``symbol -> description`` from a ``signals`` field: a mapping, a list of mappings with a symbol
    and a description, or a list of ``"symbol: description"`` strings (``:``, `` - ``, ``—``). Symbols
    in LaTeX are rewritten to the names the formulas use; what is not a symbol is left out."""
    out: dict[str, str] = {}

    def add(sym, desc) -> None:
        if not isinstance(sym, str) or not isinstance(desc, str) or not desc.strip():
            return
        name = symbol_name(sym)
        if name:
            out.setdefault(name, desc.strip())

    if isinstance(value, dict):
        for k, v in value.items():
            if isinstance(v, dict):
                v = next((v[x] for x in v if norm_key(x) in ("description", "meaning", "desc", "definition",
                                                                   "quantity", "what")), None)
            add(k, v)
    elif isinstance(value, list):
        for item in value:
            if isinstance(item, dict):
                sym = next((item[x] for x in item if norm_key(x) in ("symbol", "name", "signal", "variable", "id")),
                           None)
                desc = next((item[x] for x in item if norm_key(x) in ("description", "meaning", "desc", "definition",
                                                                         "quantity", "what")), None)
                add(sym, desc)
            elif isinstance(item, str):
                m = re.match(r"^\s*(\$?[^:—–=]+?\$?)\s*(?::|—|–|\s-\s)\s*(.+)$", item)
                if m:
                    add(m.group(1), m.group(2))
    return out


def symbol_name(text: str) -> str | None:
    """The identifier a symbol as written (``h_{\\text{body}}``, ``$\\phi$``, ``v_x``) stands for, or ``None``."""
    from specloco.llm.latex import LatexError, looks_like_latex, to_plain
    from specloco.llm.lenient import preprocess

    s = str(text).strip().strip("`")
    if looks_like_latex(s):
        try:
            s = to_plain(s).text
        except LatexError:
            return None
    s = preprocess(s).strip()
    return s if re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", s) else None


def declared_per_regime(value: Any) -> dict[str, dict[str, tuple[str, float | None]]]:
    """Parameters a parameters field gives per regime: ``base name -> {regime: (as written, value or None)}``.

    Read from tagged names (``eps_v^{wt}``, ``eps_v_trot``; with ``= 0.3`` or a number as the value) and
    from a mapping of regimes (``eps_v: {walking_trot: 0.2, trot: 0.3, bound: 0.5}``). Numbers are kept
    for the report and the parameter's provenance only: thresholds are fitted from expert data.
    """
    out: dict[str, dict[str, tuple[str, float | None]]] = {}

    def number(v: Any) -> float | None:
        if isinstance(v, bool):
            return None
        if isinstance(v, (int, float)):
            return float(v)
        if isinstance(v, str) and re.fullmatch(r"\s*-?\d+(\.\d*)?([eE][+-]?\d+)?\s*", v):
            return float(v)
        return None

    def add(written: Any, v: Any) -> None:
        if not isinstance(written, str):
            return
        name = symbol_name(written)
        tag = split_tag(name) if name else None
        if tag is not None and tag.regime is not None:
            out.setdefault(tag.base, {})[tag.regime] = (written.strip(), number(v))

    if isinstance(value, dict):
        for k, v in value.items():
            if isinstance(v, dict) and v and all(isinstance(rk, str) and regime_name(rk) for rk in v):
                name = symbol_name(str(k)) if isinstance(k, str) else None
                if name:
                    for rk, rv in v.items():
                        out.setdefault(name, {})[regime_name(rk)] = (str(k), number(rv))
            else:
                add(k, v)
    elif isinstance(value, list):
        for item in value:
            if isinstance(item, str):
                m = re.match(r"^\s*(.+?)\s*(?:=|:)\s*(.+)$", item)
                add(m.group(1) if m else item, m.group(2) if m else None)
            elif isinstance(item, dict):
                lowered = {norm_key(k): v for k, v in item.items()}
                named = lowered.get("name") or lowered.get("symbol") or lowered.get("parameter")
                if named is not None:
                    add(named, lowered.get("value"))
                elif len(item) == 1:  # - eps_vy_walk: 0.10
                    (k, v), = item.items()
                    add(k, v)
    return out


def notation_table_markdown() -> str:
    """Tables 1 and 2 as Markdown (docs/llm-notations.md)."""
    lines = ["| Registry expression | Notation names (normalised) |", "|---|---|"]
    for expr, names, _kind, _note in NOTATION_ALIASES:
        lines.append(f"| `{expr}` | {', '.join(names)} |")
    lines += ["", "| Bare letter (beside a threshold named from it) | Read as |", "|---|---|"]
    lines += [f"| `{k}` | `{v}` |" for k, v in GREEK_SIGNALS.items()]
    lines += [f"| `{k}` | not mapped: {v} |" for k, v in GREEK_UNMEASURED.items()]
    return "\n".join(lines) + "\n"
