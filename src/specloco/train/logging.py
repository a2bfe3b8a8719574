"""The progress record of a run: metrics.csv and TensorBoard events (:class:`MetricsLog`), and the
progress bar on stderr (:class:`Progress`)."""

from __future__ import annotations

import csv
import io
import math
import time
from pathlib import Path
from typing import Any

from specloco._io import atomic_write_text
from specloco.train.rundir import METRICS_FILE, TB_DIR


class MetricsLog:
    """metrics.csv (rewritten atomically with the union of columns) and TensorBoard events."""

    def __init__(self, run_dir: Path):
        self.path = run_dir / METRICS_FILE
        self.rows: list[dict[str, Any]] = []
        if self.path.exists():
            with self.path.open(newline="", encoding="utf-8") as fh:
                self.rows = [dict(r) for r in csv.DictReader(fh)]
        self.tb = None
        try:
            from tensorboardX import SummaryWriter

            self.tb = SummaryWriter(str(run_dir / TB_DIR))
        except Exception:  # TensorBoard is a convenience; the CSV is the record
            self.tb = None

    def add(self, step: int, segment: int, wall_s: float, metrics: dict[str, float]) -> None:
        row = {"step": int(step), "segment": int(segment), "wall_s": round(float(wall_s), 3)}
        row.update({k: v for k, v in sorted(metrics.items())})
        self.rows.append(row)
        cols = ["step", "segment", "wall_s"]
        for r in self.rows:
            cols.extend(k for k in r if k not in cols)
        buf = io.StringIO()
        w = csv.DictWriter(buf, fieldnames=cols, extrasaction="ignore", lineterminator="\n")
        w.writeheader()
        for r in self.rows:
            w.writerow(r)
        atomic_write_text(self.path, buf.getvalue())
        if self.tb is not None:
            for k, v in metrics.items():
                if v is not None and math.isfinite(v):
                    self.tb.add_scalar(k, v, int(step))
            self.tb.flush()

    def close(self) -> None:
        if self.tb is not None:
            self.tb.close()


class Progress:
    """Rich progress bar on stderr: steps done of ``total``, steps/s and named text fields.

    Args:
      enabled: False: every method does nothing.
      total, start: the bar's length and where it starts.
      label: its description.
      fields: (field, column template) pairs shown after the steps/s, e.g. ``("loss", "loss {}")``.
    """

    def __init__(self, enabled: bool, total: int, start: int, label: str,
                 fields: tuple[tuple[str, str], ...] = (("reward", "ep reward {}"), ("length", "ep len {}"),
                                                        ("eval", "eval {}"))):
        self.bar = None
        self.last = (time.monotonic(), start)
        self.done = start
        if not enabled:
            return
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress as RichProgress, TextColumn, TimeElapsedColumn

        columns = [TextColumn(t.replace("{}", "{task.fields[%s]}" % f)) for f, t in fields]
        self.bar = RichProgress(
            TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(),
            TextColumn("{task.fields[sps]} steps/s"), *columns, TimeElapsedColumn(),
            console=Console(stderr=True), refresh_per_second=4,
        )
        self.task = self.bar.add_task(label, total=total, completed=start, sps="-", **{f: "-" for f, _ in fields})
        self.bar.start()

    def update(self, step: int, **fields: Any) -> None:
        self.done = step
        if self.bar is None:
            return
        now = time.monotonic()
        t0, s0 = self.last
        if step > s0 and now > t0:
            fields.setdefault("sps", f"{(step - s0) / (now - t0):,.0f}")
            self.last = (now, step)
        self.bar.update(self.task, completed=step, **{k: v for k, v in fields.items() if v is not None})

    def advance(self, steps: int, **fields: Any) -> None:
        self.update(self.done + steps, **fields)

    def note(self, text: str) -> None:
        if self.bar is not None:
            self.bar.console.print(text)

    def stop(self) -> None:
        if self.bar is not None:
            self.bar.stop()


__all__ = ["MetricsLog", "Progress"]
