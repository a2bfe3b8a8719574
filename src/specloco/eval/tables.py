"""Paper-style result tables in Markdown, LaTeX (booktabs) and CSV.

- **Speed tables** (the shape of the paper's Tables I and II): one block per method, one row per
  commanded speed with CoT mean ± std, survival %, success % and — in the gait-aware setting — the
  gait-match label.
- **Window tables** (Tables III and IV): method × robustness horizon H, with CoT, survival and success
  averaged over the evaluated speeds (:meth:`EvalResult.averaged`).

Formatting rules: CoT with two decimals (``—`` when undefined), followed by ``†`` when it is not
comparable (:data:`COT_FLAG_NOTE`: a speed where most rollouts covered less than half the commanded
distance, or a speed average that includes such a speed); rates as percentages, whole numbers
when they are whole (``95%``) and one decimal otherwise (``55.6%``); speeds with at least one decimal.
The LaTeX output needs ``\\usepackage{booktabs}`` (and ``multirow`` for horizon tables).
"""

from __future__ import annotations

import csv
import io
import math
import os
from collections.abc import Sequence
from pathlib import Path

from specloco._io import atomic_write_text
from specloco.eval.errors import EvalError
from specloco.eval.metrics import EvalResult, SpeedResult

FORMATS = ("markdown", "latex", "csv")
_SUFFIX = {"markdown": ".md", "latex": ".tex", "csv": ".csv"}
DASH = "—"
COT_FLAG = "†"
COT_FLAG_NOTE = (f"{COT_FLAG} the robot covered less than half the commanded distance; its CoT divides by a small "
                 "distance and is not comparable.")


def fmt_speed(v: float) -> str:
    """0.3 → "0.3", 1.0 → "1.0", 0.25 → "0.25"."""
    s = f"{v:.3f}".rstrip("0")
    return s + "0" if s.endswith(".") else s


def fmt_pct(rate: float, *, latex: bool = False) -> str:
    """Fraction → percentage: 1.0 → "100%", 0.556 → "55.6%", NaN → "—"."""
    if not math.isfinite(rate):
        return DASH
    v = 100.0 * rate
    s = f"{round(v):d}" if abs(v - round(v)) < 0.05 else f"{v:.1f}"
    return f"${s}\\%$" if latex else f"{s}%"


def fmt_cot(mean: float, std: float | None = None, *, latex: bool = False, flagged: bool = False) -> str:
    """CoT as "1.20 ± 0.01" (or "1.20" without a std), "1.20 ± 0.01†" when ``flagged`` (not
    comparable, see :data:`COT_FLAG_NOTE`); "—" when undefined."""
    if not math.isfinite(mean):
        return DASH
    mark = (r"^{\dagger}" if latex else COT_FLAG) if flagged else ""
    if std is None:
        return f"${mean:.2f}{mark}$" if latex else f"{mean:.2f}{mark}"
    sd = std if math.isfinite(std) else 0.0
    return f"${mean:.2f} \\pm {sd:.2f}{mark}$" if latex else f"{mean:.2f} ± {sd:.2f}{mark}"


def speed_cot(s: SpeedResult, *, latex: bool = False) -> str:
    """A speed's CoT cell: mean ± std, marked † when most of its rollouts are flagged."""
    return fmt_cot(s.cot_mean, s.cot_std, latex=latex, flagged=s.cot_flagged)


def averaged_cot(a: dict[str, float], *, latex: bool = False) -> str:
    """The CoT cell of :meth:`EvalResult.averaged`: marked † when any averaged speed is."""
    return fmt_cot(a["cot"], latex=latex, flagged=a.get("cot_flagged", 0.0) > 0)


def any_cot_flagged(results: Sequence[EvalResult]) -> bool:
    """Whether a speed table of these results marks some CoT † (so it needs :data:`COT_FLAG_NOTE`)."""
    return any(s.cot_flagged and math.isfinite(s.cot_mean) for r in results for s in r.speeds)


def any_averaged_cot_flagged(results: Sequence[EvalResult]) -> bool:
    """Whether a horizon table of these results marks some averaged CoT †."""
    return any(math.isfinite(a["cot"]) and a["cot_flagged"] > 0 for a in (r.averaged() for r in results))


def _flag_note(flagged: bool, *, latex: bool = False) -> list[str]:
    """The lines that explain † under a table that uses it (none otherwise)."""
    if not flagged:
        return []
    if latex:
        return [r"\par\smallskip{\footnotesize $^{\dagger}$" + latex_escape(COT_FLAG_NOTE[1:]) + "}"]
    return ["", COT_FLAG_NOTE]


def fmt_dominant(s: SpeedResult) -> str:
    """Dominant gait and its share, e.g. "bound (85%)"."""
    if s.dominant_gait is None:
        return DASH
    return f"{s.dominant_gait} ({fmt_pct(s.gait_share)})"


def latex_escape(text: str) -> str:
    """Escape LaTeX's special characters in plain text."""
    rep = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
           "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}"}
    return "".join(rep.get(ch, ch) for ch in text)


def _check_fmt(fmt: str) -> None:
    if fmt not in FORMATS:
        raise EvalError(f"unknown table format {fmt!r}; expected one of {', '.join(FORMATS)}")


def block_names(results: Sequence[EvalResult]) -> list[str]:
    """Display names of the method blocks: the method, plus "(H=…)" when a method appears with
    several horizons."""
    counts: dict[str, int] = {}
    for r in results:
        counts[r.method] = counts.get(r.method, 0) + 1
    return [f"{r.method} (H={r.horizon})" if counts[r.method] > 1 and r.horizon is not None else r.method
            for r in results]


def speed_table(results: Sequence[EvalResult], fmt: str = "markdown", *, gait_column: bool | None = None,
                dominant_column: bool = False, caption: str | None = None, label: str | None = None) -> str:
    """Tables I/II: method blocks × speeds.

    Args:
      results: one EvalResult per method block, in display order.
      fmt: "markdown", "latex" or "csv".
      gait_column: include the gait-match column; default: when any result is gait-aware ("mg").
      dominant_column: include the classified dominant gait and its share.
      caption, label: LaTeX caption and label (LaTeX only).
    """
    _check_fmt(fmt)
    if not results:
        raise EvalError("no evaluation results to tabulate")
    if gait_column is None:
        gait_column = any(r.setting == "mg" for r in results)
    names = block_names(results)
    if fmt == "csv":
        return _speed_csv(results, names)
    heads = ["CoT ↓", "Survival ↑", "Success ↑"] + (["Gait match ↑"] if gait_column else []) \
        + (["Dominant gait"] if dominant_column else [])
    if fmt == "markdown":
        lines = ["| vx (m/s) | " + " | ".join(heads) + " |",
                 "|" + "---:|" * 4 + (":---|" if gait_column else "") + (":---|" if dominant_column else "")]
        blank = " |" * len(heads)
        for res, name in zip(results, names):
            lines.append(f"| **{name}** |{blank}")
            for s in res.speeds:
                cells = [fmt_speed(s.cmd_vx), speed_cot(s), fmt_pct(s.survival_rate),
                         fmt_pct(s.success_rate)]
                cells += [s.gait_match] if gait_column else []
                cells += [fmt_dominant(s)] if dominant_column else []
                lines.append("| " + " | ".join(cells) + " |")
        return "\n".join(lines + _flag_note(any_cot_flagged(results))) + "\n"
    ncol = 1 + len(heads)
    tex_heads = [r"$v_x$ (m/s)", r"CoT $\downarrow$", r"Survival $\uparrow$", r"Success $\uparrow$"] \
        + ([r"Gait Match $\uparrow$"] if gait_column else []) + (["Dominant gait"] if dominant_column else [])
    out = [r"\begin{table}[t]", r"\centering"]
    if caption:
        out.append(rf"\caption{{{latex_escape(caption)}}}")
    if label:
        out.append(rf"\label{{{label}}}")
    out += [rf"\begin{{tabular}}{{{' '.join('c' * ncol)}}}", r"\toprule", " & ".join(tex_heads) + r" \\",
            r"\midrule"]
    for k, (res, name) in enumerate(zip(results, names)):
        if k:
            out.append(r"\midrule")
        out.append(rf"\multicolumn{{{ncol}}}{{l}}{{\textbf{{{latex_escape(name)}}}}} \\")
        for s in res.speeds:
            cells = [fmt_speed(s.cmd_vx), speed_cot(s, latex=True),
                     fmt_pct(s.survival_rate, latex=True), fmt_pct(s.success_rate, latex=True)]
            cells += [s.gait_match] if gait_column else []
            cells += [latex_escape(fmt_dominant(s))] if dominant_column else []
            out.append(" & ".join(cells) + r" \\")
    out += [r"\bottomrule", r"\end{tabular}", *_flag_note(any_cot_flagged(results), latex=True), r"\end{table}"]
    return "\n".join(out) + "\n"


def _csv_num(v: float | None) -> str:
    return "" if v is None or not math.isfinite(v) else repr(round(float(v), 6))


def _speed_csv(results: Sequence[EvalResult], names: Sequence[str]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["method", "horizon", "setting", "cmd_vx", "cot_mean", "cot_std", "cot_flagged", "cot_flagged_pct",
                "survival_pct", "success_pct", "gait_match", "prescribed_gait", "dominant_gait", "gait_share_pct"])
    for res, name in zip(results, names):
        for s in res.speeds:
            w.writerow([name, "" if res.horizon is None else res.horizon, res.setting, fmt_speed(s.cmd_vx),
                        _csv_num(s.cot_mean), _csv_num(s.cot_std), int(s.cot_flagged),
                        _csv_num(100 * s.cot_flagged_share), _csv_num(100 * s.survival_rate),
                        _csv_num(100 * s.success_rate), s.gait_match, s.prescribed_gait or "",
                        s.dominant_gait or "", _csv_num(100 * s.gait_share)])
    return buf.getvalue()


def horizon_groups(results: Sequence[EvalResult]) -> list[tuple[str, list[EvalResult]]]:
    """Results grouped by method (first-appearance order), each group sorted by horizon H."""
    groups: dict[str, list[EvalResult]] = {}
    for r in results:
        groups.setdefault(r.method, []).append(r)
    big = 10 ** 9
    return [(m, sorted(g, key=lambda r: big if r.horizon is None else r.horizon)) for m, g in groups.items()]


def horizon_table(results: Sequence[EvalResult], fmt: str = "markdown", *, caption: str | None = None,
                 label: str | None = None) -> str:
    """Tables III/IV: method × H, metrics averaged over speeds.

    Args:
      results: EvalResults of the horizon ablation (one per method and H).
      fmt: "markdown", "latex" or "csv".
      caption, label: LaTeX caption and label (LaTeX only).
    """
    _check_fmt(fmt)
    if not results:
        raise EvalError("no evaluation results to tabulate")
    groups = horizon_groups(results)
    if fmt == "csv":
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(["method", "horizon", "setting", "n_speeds", "cot", "cot_flagged_pct", "survival_pct",
                    "success_pct"])
        for m, g in groups:
            for r in g:
                a = r.averaged()
                w.writerow([m, "" if r.horizon is None else r.horizon, r.setting, len(r.speeds), _csv_num(a["cot"]),
                            _csv_num(100 * a["cot_flagged"]), _csv_num(100 * a["survival_rate"]),
                            _csv_num(100 * a["success_rate"])])
        return buf.getvalue()
    if fmt == "markdown":
        lines = ["| Method | H | CoT ↓ | Survival ↑ | Success ↑ |", "|:---|---:|---:|---:|---:|"]
        for m, g in groups:
            for k, r in enumerate(g):
                a = r.averaged()
                lines.append(f"| {m if k == 0 else ''} | {DASH if r.horizon is None else r.horizon} | "
                             f"{averaged_cot(a)} | {fmt_pct(a['survival_rate'])} | {fmt_pct(a['success_rate'])} |")
        return "\n".join(lines + _flag_note(any_averaged_cot_flagged(results))) + "\n"
    out = [r"\begin{table}[t]", r"\centering"]
    if caption:
        out.append(rf"\caption{{{latex_escape(caption)}}}")
    if label:
        out.append(rf"\label{{{label}}}")
    out += [r"\begin{tabular}{@{}l c c c c@{}}", r"\toprule",
            r"Method & $H$ & CoT $\downarrow$ & Survival $\uparrow$ & Success $\uparrow$ \\", r"\midrule"]
    for j, (m, g) in enumerate(groups):
        if j:
            out.append(r"\midrule")
        for k, r in enumerate(g):
            a = r.averaged()
            first = rf"\multirow{{{len(g)}}}{{*}}{{{latex_escape(m)}}}" if k == 0 else ""
            out.append(f"{first} & {DASH if r.horizon is None else r.horizon} & {averaged_cot(a, latex=True)} & "
                       f"{fmt_pct(a['survival_rate'], latex=True)} & {fmt_pct(a['success_rate'], latex=True)} \\\\")
    out += [r"\bottomrule", r"\end{tabular}", *_flag_note(any_averaged_cot_flagged(results), latex=True),
            r"\end{table}"]
    return "\n".join(out) + "\n"


def write_speed_tables(results: Sequence[EvalResult], out_dir: str | os.PathLike, stem: str, **kw
                       ) -> dict[str, Path]:
    """Write ``<stem>.md``, ``<stem>.tex`` and ``<stem>.csv`` (atomic); returns format → path.

    Keyword arguments go to :func:`speed_table` (``caption`` and ``label`` only reach LaTeX).
    """
    out = {}
    for fmt in FORMATS:
        opts = dict(kw) if fmt == "latex" else {k: v for k, v in kw.items() if k not in ("caption", "label")}
        out[fmt] = atomic_write_text(Path(out_dir) / f"{stem}{_SUFFIX[fmt]}", speed_table(results, fmt, **opts))
    return out


def write_horizon_tables(results: Sequence[EvalResult], out_dir: str | os.PathLike, stem: str, *,
                        caption: str | None = None, label: str | None = None) -> dict[str, Path]:
    """Write ``<stem>.md``, ``<stem>.tex`` and ``<stem>.csv`` of the horizon table (atomic)."""
    out = {}
    for fmt in FORMATS:
        opts = {"caption": caption, "label": label} if fmt == "latex" else {}
        out[fmt] = atomic_write_text(Path(out_dir) / f"{stem}{_SUFFIX[fmt]}", horizon_table(results, fmt, **opts))
    return out
