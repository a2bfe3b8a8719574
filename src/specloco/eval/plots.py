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

DPI = 120
MAX_PANELS = 16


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
    for name, res, vx in _method_series(results):
        m = np.array([s.cot_mean for s in res.speeds])
        sd = np.nan_to_num(np.array([s.cot_std for s in res.speeds]))
        ax.errorbar(vx, m, yerr=sd, marker="o", capsize=3, label=name)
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
    for name, res, vx in _method_series(results):
        axs[0].plot(vx, [100 * s.survival_rate for s in res.speeds], marker="o", label=name)
        axs[1].plot(vx, [100 * s.success_rate for s in res.speeds], marker="o", label=name)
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


def plot_training_curves(metrics_csv: str | os.PathLike, path: str | os.PathLike, *,
                         metrics: Sequence[str] | None = None, title: str | None = None) -> PlotResult:
    """Training curves from a ``metrics.csv`` (columns ``step`` plus metric names), one panel each.

    Never raises on bad data: a missing, empty or header-only file gives a PlotResult without a path
    and a message saying so.

    Args:
      metrics_csv: the CSV file.
      path: PNG to write.
      metrics: column names or glob patterns (e.g. ``["eval/episode_reward", "stl/*"]``); default all.
      title: figure title.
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
    names = [n for n in _select(list(cols), metrics) if np.isfinite(cols[n]).any()]
    if not names:
        return PlotResult(None, f"no numeric metric columns to plot in {metrics_csv}"
                          + (f" matching {list(metrics)}" if metrics else ""))
    names, note = _at_most_panels(names, "metrics")
    notes += [note] if note else []
    fig, axs = _panels(len(names), 2.6)
    for ax, name in zip(axs, names):
        y = cols[name]
        ok = np.isfinite(y) & np.isfinite(step)
        ax.plot(step[ok], y[ok], marker="." if ok.sum() < 30 else None, lw=1.0)
        ax.set_title(name, fontsize=9)
        ax.set_xlabel(xlabel, fontsize=8)
        ax.grid(alpha=0.3)
    if title:
        fig.suptitle(title)
    return PlotResult(_save(fig, path), "; ".join(notes) or None)
