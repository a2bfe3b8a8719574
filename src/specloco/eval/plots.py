"""Report plots (PNG, matplotlib's Agg renderer; no display and no pyplot state needed).

Every function returns a :class:`PlotResult` instead of raising on missing or empty data, so a report
can list what it could not draw and still produce everything else.
"""

from __future__ import annotations

import csv
import dataclasses
import fnmatch
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from specloco._io import atomic_write
from specloco.eval.gait_classifier import FOOT_NAMES, smooth_contacts
from specloco.eval.metrics import EvalResult
from specloco.eval.tables import block_names
from specloco.vocab import GROUPS

DPI = 120
MAX_PANELS = 16

# One style per method, shared by every line plot of the report (speed plots, seed bands): its own
# colour, marker and dash (see method_style), so a method whose line lies exactly on another's (the
# oracle and the policy distilled from it) still shows.
METHOD_STYLES: tuple[dict, ...] = (
    {"color": "tab:blue", "marker": "o", "linestyle": "-"},
    {"color": "tab:orange", "marker": "s", "linestyle": "--"},
    {"color": "tab:green", "marker": "^", "linestyle": ":"},
    {"color": "tab:red", "marker": "D", "linestyle": "-."},
    {"color": "tab:purple", "marker": "v", "linestyle": (0, (5, 1, 1, 1, 1, 1))},
    {"color": "tab:brown", "marker": "P", "linestyle": (0, (1, 3))},
    {"color": "tab:pink", "marker": "X", "linestyle": (0, (8, 2))},
    {"color": "tab:gray", "marker": "*", "linestyle": (0, (3, 1, 1, 1))},
    {"color": "tab:olive", "marker": "<", "linestyle": (0, (1, 1))},
    {"color": "tab:cyan", "marker": ">", "linestyle": (0, (4, 2, 1, 2))},
)


def method_style(index: int) -> dict:
    """Line keywords of the ``index``-th method of a plot: colour, marker and dash from
    :data:`METHOD_STYLES` (cycled), hollow markers, the earlier methods' larger and their lines wider,
    so where lines coincide each later one is drawn inside the earlier ones."""
    k = index % len(METHOD_STYLES)
    return dict(METHOD_STYLES[k], markerfacecolor="none", markeredgewidth=1.6, markersize=max(4.0, 11.0 - 1.6 * k),
                linewidth=max(1.0, 3.0 - 0.45 * k))


@dataclasses.dataclass(frozen=True)
class PlotResult:
    """Outcome of a plot call.

    Attributes:
      path: the PNG written, or None when nothing could be drawn.
      message: why nothing (or not everything) was drawn; None when all went well.
    """

    path: Path | None
    message: str | None = None

    @property
    def ok(self) -> bool:
        return self.path is not None


def _save(fig: Figure, path: str | os.PathLike) -> Path:
    fig.tight_layout()
    return atomic_write(path, lambda fh: fig.savefig(fh, format="png", dpi=DPI), binary=True)


def _method_series(results: Sequence[EvalResult]):
    for res, name in zip(results, block_names(results)):
        yield name, res, np.array([s.cmd_vx for s in res.speeds])


def plot_cot_vs_speed(results: Sequence[EvalResult], path: str | os.PathLike, *, title: str | None = None
                      ) -> PlotResult:
    """CoT mean ± std against commanded speed, one line per method."""
    if not results or not any(r.speeds for r in results):
        return PlotResult(None, "no evaluation results to plot")
    fig = Figure(figsize=(6.4, 4.0))
    ax = fig.subplots()
    for k, (name, res, vx) in enumerate(_method_series(results)):
        m = np.array([s.cot_mean for s in res.speeds])
        sd = np.nan_to_num(np.array([s.cot_std for s in res.speeds]))
        ax.errorbar(vx, m, yerr=sd, capsize=3, label=name, **method_style(k))
    ax.set_xlabel("commanded $v_x$ (m/s)")
    ax.set_ylabel("cost of transport")
    ax.set_title(title or "Cost of transport vs speed (lower is better)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return PlotResult(_save(fig, path))


def plot_rates_vs_speed(results: Sequence[EvalResult], path: str | os.PathLike, *, title: str | None = None
                        ) -> PlotResult:
    """Survival % and success % against commanded speed (two panels), one line per method."""
    if not results or not any(r.speeds for r in results):
        return PlotResult(None, "no evaluation results to plot")
    fig = Figure(figsize=(10.0, 4.0))
    axs = fig.subplots(1, 2, sharey=True)
    for k, (name, res, vx) in enumerate(_method_series(results)):
        style = method_style(k)
        axs[0].plot(vx, [100 * s.survival_rate for s in res.speeds], label=name, **style)
        axs[1].plot(vx, [100 * s.success_rate for s in res.speeds], label=name, **style)
    for ax, what in zip(axs, ("Survival", "Success")):
        ax.set_xlabel("commanded $v_x$ (m/s)")
        ax.set_title(f"{what} (%)")
        ax.set_ylim(-5, 105)
        ax.grid(alpha=0.3)
    axs[0].set_ylabel("% of rollouts")
    axs[1].legend(fontsize=8)
    if title:
        fig.suptitle(title)
    return PlotResult(_save(fig, path))


def plot_gait_diagram(contacts, path: str | os.PathLike, *, dt: float = 0.02, title: str | None = None,
                      t0_s: float = 0.0, max_seconds: float | None = 3.0, smooth_steps: int = 1) -> PlotResult:
    """Footfall diagram: a bar per foot (FL, FR, HL, HR) wherever it is in contact.

    Args:
      contacts: [T, 4] foot contacts.
      path: PNG to write.
      dt: sample period (s).
      title: figure title.
      t0_s: time of the first sample (s), for the axis labels.
      max_seconds: draw only the first this many seconds (None = all), so strides stay readable.
      smooth_steps: optional running-median denoising (1 = raw contacts).
    """
    c = np.asarray(contacts)
    if c.ndim != 2 or c.shape[1] != 4 or c.shape[0] == 0:
        return PlotResult(None, f"contacts must have shape [T, 4] with T > 0, got {c.shape}")
    c = smooth_contacts(c, smooth_steps)
    if max_seconds is not None:
        c = c[:max(1, int(round(max_seconds / dt)))]
    fig = Figure(figsize=(8.0, 2.4))
    ax = fig.subplots()
    colors = ("tab:blue", "tab:orange", "tab:green", "tab:red")
    for i in range(4):
        col = np.concatenate([[False], c[:, i], [False]])
        edges = np.flatnonzero(col[1:] != col[:-1])
        spans = [(t0_s + a * dt, (b - a) * dt) for a, b in zip(edges[::2], edges[1::2])]
        ax.broken_barh(spans, (3 - i - 0.4, 0.8), facecolors=colors[i])
    ax.set_yticks([3, 2, 1, 0], list(FOOT_NAMES))
    ax.set_xlim(t0_s, t0_s + c.shape[0] * dt)
    ax.set_ylim(-0.6, 3.6)
    ax.set_xlabel("time (s)")
    ax.set_title(title or "Footfall pattern (bars = stance)")
    ax.grid(axis="x", alpha=0.3)
    return PlotResult(_save(fig, path))


def plot_robustness(robustness: Mapping[str, np.ndarray], path: str | os.PathLike, *, dt: float = 0.02,
                    title: str | None = None, done_step: int | None = None, specs: Sequence[str] | None = None
                    ) -> PlotResult:
    """Per-spec robustness over one episode (one panel per spec, zero line marked).

    Args:
      robustness: spec name → [T] robustness.
      path: PNG to write.
      dt: control step (s).
      title: figure title.
      done_step: step of early termination, drawn as a vertical line.
      specs: names or glob patterns to draw (default all; at most 16 panels).
    """
    names = _select(list(robustness), specs)
    if not names:
        return PlotResult(None, "no robustness signals to plot" if not robustness
                          else f"no spec matches {list(specs or [])}")
    names, note = _at_most_panels(names, "specs")
    fig, axs = _panels(len(names), 2.4)
    for ax, name in zip(axs, names):
        r = np.asarray(robustness[name], dtype=np.float64).reshape(-1)
        t = np.arange(r.size) * dt
        ax.plot(t, r, lw=1.0)
        ax.axhline(0.0, color="k", lw=0.8, ls="--")
        if done_step is not None:
            ax.axvline(done_step * dt, color="tab:red", lw=1.0)
        ax.set_title(name, fontsize=9)
        ax.set_xlabel("time (s)", fontsize=8)
        ax.grid(alpha=0.3)
    if title:
        fig.suptitle(title)
    return PlotResult(_save(fig, path), note)


def _at_most_panels(names: list[str], what: str) -> tuple[list[str], str | None]:
    """The first :data:`MAX_PANELS` names, and a note when some were left out."""
    if len(names) <= MAX_PANELS:
        return names, None
    return names[:MAX_PANELS], f"drew {MAX_PANELS} of {len(names)} {what}"


def _panels(n: int, height: float) -> tuple[Figure, np.ndarray]:
    """A figure of ``n`` panels, 4 in wide and ``height`` in tall, in up to 3 columns; its first ``n``
    axes, flat (the grid's spare axes are hidden)."""
    ncols = min(3, n)
    nrows = math.ceil(n / ncols)
    fig = Figure(figsize=(4.0 * ncols, height * nrows))
    axs = np.atleast_1d(fig.subplots(nrows, ncols, squeeze=False)).ravel()
    for ax in axs[n:]:
        ax.set_visible(False)
    return fig, axs[:n]


def _select(names: list[str], patterns: Sequence[str] | None) -> list[str]:
    if not patterns:
        return names
    return [n for n in names if any(fnmatch.fnmatchcase(n, p) for p in patterns)]


def read_metrics_csv(path: str | os.PathLike) -> tuple[dict[str, np.ndarray], str | None]:
    """Read a training ``metrics.csv`` (a header, then one row per logged step).

    Returns:
      (column → float array, message). Cells that are empty or not numbers become NaN. The message
      is None when the file has data; otherwise it says why there is nothing (missing, empty, or
      header only) and the dict is empty.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        return {}, f"no training metrics: {p} does not exist"
    except OSError as err:
        return {}, f"cannot read training metrics {p}: {err.strerror}"
    rows = list(csv.reader(line for line in text.splitlines() if line.strip()))
    if not rows:
        return {}, f"no training metrics yet: {p} is empty"
    header, body = [h.strip() for h in rows[0]], rows[1:]
    if not body:
        return {}, f"no training metrics yet: {p} has only a header ({', '.join(header)})"

    def num(x: str) -> float:
        try:
            return float(x)
        except ValueError:
            return math.nan

    cols = {h: np.array([num(r[j]) if j < len(r) else math.nan for r in body]) for j, h in enumerate(header) if h}
    return cols, None


# Columns of metrics.csv that are never a panel of their own: the bookkeeping (segment, wall-clock
# seconds) and the spreads, which are drawn as a band around their mean instead (:func:`std_column`).
BOOKKEEPING_COLUMNS: tuple[str, ...] = ("step", "segment", "wall_s")
EPISODE_REWARD, EPISODE_LENGTH = "eval/episode_reward", "eval/avg_episode_length"
GROUP_PREFIX, SPEC_PREFIX, TERM_PREFIX = "eval/episode_stl_group/", "eval/episode_stl/", "eval/episode_reward/"


def is_panel_column(name: str) -> bool:
    """Whether a metrics.csv column may be a training-curve panel (not bookkeeping, not a spread)."""
    return name not in BOOKKEEPING_COLUMNS and not name.endswith("_std") and "/std_" not in name


def std_column(name: str, columns) -> str | None:
    """The spread logged beside a mean column (``X_std``; ``eval/std_episode_length`` for the length)."""
    for cand in (f"{name}_std", "eval/std_episode_length" if name == EPISODE_LENGTH else None):
        if cand is not None and cand in columns:
            return cand
    return None


def training_metrics(columns: Sequence[str], *, tracking_specs: Sequence[str] | None = None) -> list[str]:
    """The training-curve panels of a report, in order, among ``columns`` (a metrics.csv header).

    1. the evaluation episode reward and episode length;
    2. each reward group's term: ``eval/episode_stl_group/<group>`` for an STL reward (safety, tracking,
       pattern), or the heuristic reward's components ``eval/episode_reward/<term>`` (CSV order);
    3. the robustness ``eval/episode_stl/<spec>`` of each tracking spec in ``tracking_specs`` (none when
       they are not known).

    Everything else (losses, learning rate, throughput, the other specs) stays in the CSV. Never a
    bookkeeping column or a spread (:func:`is_panel_column`).
    """
    cols = [c for c in columns if is_panel_column(c)]
    chosen = [c for c in (EPISODE_REWARD, EPISODE_LENGTH) if c in cols]
    groups = [c for c in cols if c.startswith(GROUP_PREFIX)]
    rank = {g: i for i, g in enumerate(GROUPS)}
    groups.sort(key=lambda c: rank.get(c[len(GROUP_PREFIX):], len(rank)))
    chosen += groups or [c for c in cols if c.startswith(TERM_PREFIX)]
    for spec in tracking_specs or ():
        c = SPEC_PREFIX + spec
        if c in cols and c not in chosen:
            chosen.append(c)
    return chosen


def panel_title(name: str) -> str:
    """A training-curve panel's title: what it shows, then the column."""
    if name == EPISODE_REWARD:
        what = "episode reward (eval)"
    elif name == EPISODE_LENGTH:
        what = "episode length (eval, steps)"
    elif name.startswith(GROUP_PREFIX):
        what = f"STL group {name[len(GROUP_PREFIX):]} (eval)"
    elif name.startswith(TERM_PREFIX):
        what = f"heuristic term {name[len(TERM_PREFIX):]} (eval)"
    elif name.startswith(SPEC_PREFIX):
        what = f"robustness of {name[len(SPEC_PREFIX):]} (eval)"
    else:
        return name
    return f"{what}\n{name}"


def _select_ordered(names: list[str], patterns: Sequence[str]) -> list[str]:
    """The names matching each pattern, pattern by pattern (each name once)."""
    out: list[str] = []
    for p in patterns:
        out += [n for n in names if fnmatch.fnmatchcase(n, p) and n not in out]
    return out


def plot_training_curves(metrics_csv: str | os.PathLike, path: str | os.PathLike, *,
                         metrics: Sequence[str] | None = None, title: str | None = None,
                         tracking_specs: Sequence[str] | None = None) -> PlotResult:
    """Training curves from a ``metrics.csv`` (columns ``step`` plus metric names), one panel each,
    the logged spread (``X_std``) as a band of ± one std around its mean.

    Never raises on bad data: a missing, empty or header-only file gives a PlotResult without a path
    and a message saying so.

    Args:
      metrics_csv: the CSV file.
      path: PNG to write.
      metrics: column names or glob patterns (e.g. ``["eval/episode_reward", "eval/episode_stl/*"]``),
        panels in this order; default :func:`training_metrics` (or, for a CSV with none of its
        columns, every column). Bookkeeping columns and spreads are never panels.
      title: figure title.
      tracking_specs: the reward's tracking specs, for the default panels.
    """
    cols, msg = read_metrics_csv(metrics_csv)
    if msg:
        return PlotResult(None, msg)
    notes = []
    if "step" in cols:
        step = cols.pop("step")
        xlabel = "environment steps"
    else:
        step = np.arange(len(next(iter(cols.values()))), dtype=np.float64)
        xlabel = "row"
        notes.append(f"{metrics_csv} has no 'step' column; plotted against the row number")
    candidates = [n for n in cols if is_panel_column(n) and np.isfinite(cols[n]).any()]
    if metrics is not None:
        names = _select_ordered(candidates, metrics)
    else:  # a CSV with none of the known columns: all of its panel columns
        names = [n for n in training_metrics(list(cols), tracking_specs=tracking_specs) if n in candidates] or candidates
    if not names:
        return PlotResult(None, f"no numeric metric columns to plot in {metrics_csv}"
                          + (f" matching {list(metrics)}" if metrics else ""))
    names, note = _at_most_panels(names, "metrics")
    notes += [note] if note else []
    fig, axs = _panels(len(names), 2.8)
    for ax, name in zip(axs, names):
        y = cols[name]
        ok = np.isfinite(y) & np.isfinite(step)
        ax.plot(step[ok], y[ok], marker="." if ok.sum() < 30 else None, lw=1.0, color="tab:blue")
        sd_name = std_column(name, cols)
        if sd_name is not None:
            sd = cols[sd_name]
            band = ok & np.isfinite(sd)
            if band.any():
                ax.fill_between(step[band], (y - sd)[band], (y + sd)[band], color="tab:blue", alpha=0.2,
                                linewidth=0, label="± 1 std")
        ax.set_title(panel_title(name), fontsize=8)
        ax.set_xlabel(xlabel, fontsize=8)
        ax.grid(alpha=0.3)
    if title:
        fig.suptitle(title)
    return PlotResult(_save(fig, path), "; ".join(notes) or None)
