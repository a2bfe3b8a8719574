"""``specloco report``: paper-style tables, plots and videos from evaluation directories.

Inputs are evaluation directories written by ``specloco evaluate`` (``metrics.json`` plus the saved
rollout of each speed under ``traces/``) and, optionally, training run directories (their
``metrics.csv``). Output layout (REPORT_DIR)::

    report.md                         links everything below, lists what could not be made and why
    tables/table1_ga.{md,tex,csv}     Table I shape: gait-agnostic methods × speeds
    tables/table2_mg.{md,tex,csv}     Table II shape: gait-aware methods × speeds (with gait match)
    tables/table3_ga_windows.*        Table III shape: method × H, averaged over speeds (if windows)
    tables/table4_mg_windows.*        Table IV shape
    tables/seeds_<s>.{md,csv,json}    mean over training seeds per speed, 95 % stratified-bootstrap CI, IQM
    plots/cot_vs_speed_<s>.png        CoT mean ± std vs commanded speed
    plots/rates_vs_speed_<s>.png      survival and success vs commanded speed
    plots/seeds_vs_speed_<s>.png      seed means vs speed, the 95 % CI as a band
    plots/gait_<method>_<vx>.png      footfall diagram of the saved rollout (after the warm-up)
    plots/robustness_<method>_<vx>.png  per-spec robustness over the saved rollout (if evaluated)
    plots/training_<run>.png          training curves
    videos/<method>_<vx>.mp4          the saved rollout rendered offscreen (if GL is available)

Main tables hold the evaluations given as EVAL_DIR; the window tables hold ``ablation`` evaluations
(or, when none are given, the main evaluations of methods that were evaluated with several windows H).
"""

from __future__ import annotations

import dataclasses
import os
import re
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from specloco._io import atomic_write_text
from specloco.eval.errors import EvalError
from specloco.eval.gait_classifier import classify_gait
from specloco.eval.metrics import EvalResult
from specloco.eval.rollout import load_example, speed_tag
from specloco.eval.tables import (
    block_names, fmt_speed, speed_table, window_table, write_speed_tables, write_window_tables,
)
from specloco.robot.model import load_model
from specloco.train.rundir import METRICS_FILE, read_config

SETTING_TITLES = {"ga": "gait-agnostic", "mg": "gait-aware (multi-gait)"}
MAIN_TABLES = {"ga": "table1_ga", "mg": "table2_mg"}
WINDOW_TABLES = {"ga": "table3_ga_windows", "mg": "table4_mg_windows"}


@dataclasses.dataclass(frozen=True)
class ReportConfig:
    """Settings of a report.

    Attributes:
      title: heading of report.md.
      gait_speeds: speeds of the gait diagrams and robustness plots (default: up to 3 spread over the
        evaluated speeds).
      video_speeds: speeds rendered to video per method (default: as gait_speeds); empty = none.
      video: render videos at all.
      video_every, video_fps, video_size: frame stride, frame rate and (width, height) of the videos.
      notes: extra lines for report.md (e.g. skipped methods and why).
      preset_note: a line saying which preset produced the numbers.
    """

    title: str = "specloco evaluation report"
    gait_speeds: tuple[float, ...] | None = None
    video_speeds: tuple[float, ...] | None = None
    video: bool = True
    video_every: int = 2
    video_fps: float = 25.0
    video_size: tuple[int, int] = (480, 352)
    notes: tuple[str, ...] = ()
    preset_note: str | None = None


@dataclasses.dataclass(frozen=True)
class Loaded:
    path: Path
    result: EvalResult


def slug(text: str) -> str:
    """File-name-safe form of a method name: "GPT-MG (H=10)" -> "gpt-mg-h-10"."""
    s = re.sub(r"[^A-Za-z0-9]+", "-", text).strip("-").lower()
    return s or "method"


def load_eval_dirs(dirs: Sequence[str | os.PathLike]) -> list[Loaded]:
    """Read ``metrics.json`` of each evaluation directory.

    Raises:
      EvalError: a directory without (or with a corrupt) metrics.json.
    """
    out = []
    for d in dirs:
        p = Path(d)
        f = p / "metrics.json" if p.is_dir() else p
        if not f.is_file():
            raise EvalError(f"{d}: no metrics.json (expected an evaluation directory from `specloco evaluate`)")
        out.append(Loaded(f.parent, EvalResult.read_json(f)))
    return out


def _default_speeds(results: Sequence[EvalResult], n: int = 3) -> tuple[float, ...]:
    speeds = sorted({s.cmd_vx for r in results for s in r.speeds})
    if len(speeds) <= n:
        return tuple(speeds)
    idx = np.unique(np.round(np.linspace(0, len(speeds) - 1, n)).astype(int))
    return tuple(speeds[i] for i in idx)


def _rel(path: Path, root: Path) -> str:
    return os.path.relpath(path, root).replace(os.sep, "/")


def _reward_config_lines(run_dir: Path) -> list[str]:
    """The reward and its resolved config, as the run's config.yaml records them (nothing if absent)."""
    reward = read_config(run_dir, required=False).get("reward") or {}
    if not reward.get("ref"):
        return []
    config = reward.get("config") or {}
    shown = ", ".join(f"{k} = {v}" for k, v in config.items() if k != "max_window") or "no options"
    kind, sep, target = str(reward["ref"]).partition(":")
    ref = f"{kind}:{Path(target).name}" if sep and ("/" in target or "\\" in target) else reward["ref"]
    return [f"Reward of `{run_dir.name}`: `{ref}` ({shown}).", ""]


def build_report(eval_dirs: Sequence[str | os.PathLike], out_dir: str | os.PathLike, *,
                 runs: Sequence[str | os.PathLike] = (), ablation: Sequence[str | os.PathLike] = (),
                 config: ReportConfig = ReportConfig(), progress: bool = False) -> Path:
    """Write a report directory; returns the path of report.md.

    Nothing missing (no GL, a run without metrics, an evaluation without traces) stops the report:
    each is listed in report.md with the reason.

    Raises:
      EvalError: no evaluation directory given, or one that cannot be read.
    """
    from specloco.eval import plots  # matplotlib, loaded only when a report is built

    main = load_eval_dirs(eval_dirs)
    abl = load_eval_dirs(ablation)
    if not main and not abl:
        raise EvalError("no evaluation directories given to the report")
    out = Path(out_dir)
    (out / "tables").mkdir(parents=True, exist_ok=True)
    (out / "plots").mkdir(parents=True, exist_ok=True)
    md: list[str] = [f"# {config.title}", ""]
    if config.preset_note:
        md += [f"> {config.preset_note}", ""]
    problems: list[str] = []
    settings = [s for s in ("ga", "mg") if any(x.result.setting == s for x in main + abl)]

    # --- protocol
    md += ["## Protocol", ""]
    seen = set()
    for x in main + abl:
        p = x.result.protocol
        key = (x.result.setting, p.get("rollouts"), p.get("steps"), p.get("warmup"), p.get("seed"),
               p.get("deterministic"), p.get("domain_randomization"))
        if key in seen:
            continue
        seen.add(key)
        md.append(f"- {SETTING_TITLES[x.result.setting]}: {p.get('rollouts', '?')} rollouts × {p.get('steps', '?')} "
                  f"steps per speed, warm-up {p.get('warmup', '?')} steps, seed {p.get('seed', '?')}, "
                  f"{'deterministic' if p.get('deterministic', True) else 'stochastic'} actions, "
                  f"domain randomisation {'on' if p.get('domain_randomization') else 'off'}, "
                  f"initial joint noise ±{p.get('init_joint_noise_rad', '?')} rad, obs noise {p.get('obs_noise', '?')}.")
    md += ["- CoT = Σ|τ·q̇|·Δt / (m·g·d) up to termination; survival = no early termination; success = survived "
           "and |mean vx after warm-up − cmd| ≤ 15 % of cmd; gait = automatic classifier on the survived rollouts' "
           "foot contacts after the warm-up (Success / Partial / Fail / NA, see `specloco.eval.gait_classifier`).", ""]

    # --- tables
    md += ["## Results", ""]
    for s in settings:
        res = [x.result for x in main if x.result.setting == s]
        if not res:
            continue
        stem = MAIN_TABLES[s]
        write_speed_tables(res, out / "tables", stem, dominant_column=True,
                           caption=f"Locomotion performance, {SETTING_TITLES[s]} setting.", label=f"tab:{stem}")
        md += [f"### {'Table I' if s == 'ga' else 'Table II'} shape — {SETTING_TITLES[s]}", "",
               speed_table(res, "markdown", dominant_column=True).rstrip(), "",
               f"Files: [{stem}.md](tables/{stem}.md), [{stem}.tex](tables/{stem}.tex), "
               f"[{stem}.csv](tables/{stem}.csv)", ""]
    for s in settings:
        res = [x.result for x in (abl if abl else main) if x.result.setting == s and x.result.window is not None]
        if not abl:  # from the main evaluations, only methods evaluated with several windows form an ablation
            n_windows: dict[str, set] = {}
            for r in res:
                n_windows.setdefault(r.method, set()).add(r.window)
            res = [r for r in res if len(n_windows[r.method]) > 1]
        if not res:
            continue
        stem = WINDOW_TABLES[s]
        write_window_tables(res, out / "tables", stem, caption=f"Effect of the robustness horizon H, "
                            f"{SETTING_TITLES[s]} setting (averaged over speeds).", label=f"tab:{stem}")
        which = "validation-seed ablation" if abl else "evaluations"
        md += [f"### {'Table III' if s == 'ga' else 'Table IV'} shape — horizon H, {SETTING_TITLES[s]} ({which})", "",
               window_table(res, "markdown").rstrip(), "",
               f"Files: [{stem}.md](tables/{stem}.md), [{stem}.tex](tables/{stem}.tex), "
               f"[{stem}.csv](tables/{stem}.csv)", ""]

    # --- seed statistics
    md += _seed_sections(main, settings, out, problems)

    # --- speed plots
    md += ["## Plots", ""]
    for s in settings:
        res = [x.result for x in main if x.result.setting == s]
        if not res:
            continue
        for kind, fn, label in (("cot_vs_speed", plots.plot_cot_vs_speed, "Cost of transport vs speed"),
                                ("rates_vs_speed", plots.plot_rates_vs_speed, "Survival and success vs speed")):
            r = fn(res, out / "plots" / f"{kind}_{s}.png", title=f"{label} ({SETTING_TITLES[s]})")
            if r.ok:
                md += [f"![{label} ({s})](plots/{kind}_{s}.png)", ""]
            else:
                problems.append(f"{kind}_{s}: {r.message}")

    # --- gait diagrams and robustness, per method
    gait_speeds = config.gait_speeds if config.gait_speeds is not None else _default_speeds([x.result for x in main])
    gait_lines, rob_lines = [], []
    for x in main:
        res = x.result
        name = f"{res.setting}-{slug(res.method)}"
        dt_warm = int(res.protocol.get("warmup", 50))
        for vx in gait_speeds:
            if not any(abs(s.cmd_vx - vx) < 1e-6 for s in res.speeds):
                continue
            try:
                trace, _ = load_example(x.path, vx)
            except EvalError as err:
                problems.append(str(err))
                continue
            if trace is None:
                problems.append(f"{res.method} ({res.setting}) vx={fmt_speed(vx)}: no saved rollout in {x.path}/traces")
                continue
            n = trace.valid_steps
            c = trace.contacts[dt_warm:n]
            tag = speed_tag(vx)
            if c.shape[0] > 0:
                label = classify_gait(c, trace.dt).label
                end = "survived" if trace.survived else f"fell at step {n}"
                r = plots.plot_gait_diagram(c, out / "plots" / f"gait_{name}_{tag}.png", dt=trace.dt,
                                            t0_s=dt_warm * trace.dt,
                                            title=f"{res.method} ({res.setting}), vx = {fmt_speed(vx)} m/s: "
                                                  f"{label}, {end}")
                if r.ok:
                    gait_lines.append(f"| {res.method} ({res.setting}) | {fmt_speed(vx)} | {label} | "
                                      f"![gait](plots/gait_{name}_{tag}.png) |")
                else:
                    problems.append(f"gait diagram {res.method} vx={fmt_speed(vx)}: {r.message}")
            else:
                problems.append(f"gait diagram {res.method} ({res.setting}) vx={fmt_speed(vx)}: the saved rollout "
                                f"ended at step {n}, within the warm-up")
            if trace.robustness:
                r = plots.plot_robustness(trace.robustness, out / "plots" / f"robustness_{name}_{tag}.png",
                                          dt=trace.dt, done_step=None if trace.survived else n - 1,
                                          title=f"{res.method}: per-spec robustness ({res.spec_set}), vx = "
                                                f"{fmt_speed(vx)} m/s")
                if r.ok:
                    rob_lines += [f"![robustness {res.method} {fmt_speed(vx)}](plots/robustness_{name}_{tag}.png)", ""]
                else:
                    problems.append(f"robustness plot {res.method}: {r.message}")
    if gait_lines:
        md += ["### Gait diagrams (saved rollout 0 of each speed, after the warm-up; bars = stance)", "",
               "| Method | vx (m/s) | Classified | Footfalls |", "|:---|---:|:---|:---|", *gait_lines, ""]
    if rob_lines:
        md += ["### Per-spec robustness over an episode", "", *rob_lines]

    # --- training curves
    if runs:
        md += ["### Training curves", ""]
    for run in runs:
        rd = Path(run)
        stem = slug(rd.name if rd.name not in ("", ".") else str(rd))
        r = plots.plot_training_curves(rd / METRICS_FILE, out / "plots" / f"training_{stem}.png",
                                       title=f"training: {rd}")
        if r.ok:
            md += [f"![training {rd.name}](plots/training_{stem}.png)", ""]
            if r.message:
                problems.append(r.message)
        else:
            problems.append(f"training curves of {rd}: {r.message}")
        md += _reward_config_lines(rd)

    # --- videos
    video_speeds = config.video_speeds if config.video_speeds is not None else gait_speeds
    video_lines = []
    if config.video and video_speeds:
        from specloco.eval import video  # the GL rendering stack, loaded only for videos

        backend, why = video.gl_backend()
        if backend is None:
            md += ["## Videos", "", f"No videos: {why}. Install EGL (libegl1 libegl-mesa0) or OSMesa (libosmesa6) "
                   "and PyOpenGL, then run `specloco report` again.", ""]
        else:
            model = load_model()
            (out / "videos").mkdir(exist_ok=True)
            for x in main:
                res = x.result
                for vx in video_speeds:
                    if not any(abs(s.cmd_vx - vx) < 1e-6 for s in res.speeds):
                        continue
                    try:
                        trace, qpos = load_example(x.path, vx)
                    except EvalError as err:
                        problems.append(str(err))
                        continue
                    if qpos is None:
                        problems.append(f"video {res.method} vx={fmt_speed(vx)}: no saved qpos in {x.path}/traces")
                        continue
                    n = trace.valid_steps if trace is not None else qpos.shape[0]
                    name = f"{res.setting}-{slug(res.method)}_{speed_tag(vx)}.mp4"
                    w, h = config.video_size
                    vr = video.render_video(model, qpos[:n], out / "videos" / name, fps=config.video_fps,
                                            every=config.video_every, width=w, height=h)
                    if vr.ok:
                        video_lines.append(f"- [{res.method} ({res.setting}), vx = {fmt_speed(vx)} m/s]"
                                           f"(videos/{name}) ({vr.frames} frames, {vr.backend})")
                    else:
                        problems.append(f"video {res.method} vx={fmt_speed(vx)}: {vr.message}")
            md += ["## Videos", "", *(video_lines or ["No video was rendered (see below)."]), ""]
    elif not config.video:
        md += ["## Videos", "", "Videos were not requested (--no-video).", ""]

    # --- sources and notes
    md += ["## Sources", ""]
    for x in main:
        r = x.result
        extra = f", H = {r.window}" if r.window is not None else ""
        md.append(f"- {r.method} ({r.setting}{extra}): `{x.path}`" + (f", robustness of `{r.spec_set}`" if r.spec_set else ""))
    for x in abl:
        md.append(f"- ablation {x.result.method} ({x.result.setting}, H = {x.result.window}): `{x.path}`")
    md.append("")
    if config.notes:
        md += ["## Notes", "", *[f"- {n}" for n in config.notes], ""]
    if problems:
        md += ["## Not produced", "", *[f"- {p}" for p in problems], ""]
    path = atomic_write_text(out / "report.md", "\n".join(md).rstrip() + "\n")
    return path


_SEED_FORMATS = {"cot": lambda v: f"{v:.2f}", "survival": lambda v: f"{100 * v:.0f}%",
                 "success": lambda v: f"{100 * v:.0f}%"}
_SEED_HEADS = {"cot": "CoT ↓", "survival": "Survival ↑", "success": "Success ↑"}


def _seed_sections(main: Sequence[Loaded], settings: Sequence[str], out: Path, problems: list[str]) -> list[str]:
    """Per setting: the seed-statistics table (Markdown, CSV, JSON) and its band plot; report.md lines."""
    import json

    from specloco.eval import stats

    md: list[str] = []
    for s in settings:
        res = [x.result for x in main if x.result.setting == s]
        computed: list[tuple[str, stats.SeedStats]] = []
        for r, name in zip(res, block_names(res)):
            try:
                computed.append((name, stats.seed_stats(r)))
            except stats.StatsError as err:
                problems.append(f"seed statistics: {err}")
        if not computed:
            continue
        if not md:
            md += ["## Seed statistics", "",
                   f"Mean over training seeds (each seed scored on its own rollouts) with the "
                   f"{100 * stats.DEFAULT_CONFIDENCE:.0f} % stratified-bootstrap confidence interval "
                   f"({stats.DEFAULT_REPS} resamples, seed {stats.DEFAULT_SEED}), as \"mean [low, high]\"; "
                   "the last row "
                   "of each method is the interquartile mean over seeds × speeds. A method with one seed shows "
                   "\"(1 seed)\": no interval. The tables above pool all seeds' rollouts instead.", ""]
        stem = f"seeds_{s}"
        lines = ["| Method | vx (m/s) | " + " | ".join(_SEED_HEADS[m] for m in stats.METRICS) + " |",
                 "|:---|---:|" + "---:|" * len(stats.METRICS)]
        rows = [["method", "n_seeds", "cmd_vx", *(f"{m}_{k}" for m in stats.METRICS for k in ("mean", "low", "high"))]]

        def row(name: str, n: int, vx: str, ivs: list[stats.Interval]) -> None:
            lines.append(f"| {name} | {vx} | " + " | ".join(iv.format(_SEED_FORMATS[m])
                                                           for m, iv in zip(stats.METRICS, ivs)) + " |")
            rows.append([name, str(n), vx, *(_num(v) for iv in ivs for v in (iv.estimate, iv.low, iv.high))])

        for name, st in computed:
            for j, vx in enumerate(st.speeds):
                row(name, st.n_seeds, fmt_speed(vx), [st.per_speed[m][j] for m in stats.METRICS])
            row(name, st.n_seeds, "IQM over speeds", [st.iqm[m] for m in stats.METRICS])
        atomic_write_text(out / "tables" / f"{stem}.md", "\n".join(lines) + "\n")
        csv_text = "\n".join(",".join(_csv_cell(c) for c in r) for r in rows) + "\n"
        atomic_write_text(out / "tables" / f"{stem}.csv", csv_text)
        atomic_write_text(out / "tables" / f"{stem}.json", json.dumps(
            [dict(st.to_dict(), name=name) for name, st in computed], indent=1) + "\n")
        md += [f"### Seeds — {SETTING_TITLES[s]}", "", *lines, "",
               f"Files: [{stem}.md](tables/{stem}.md), [{stem}.csv](tables/{stem}.csv), "
               f"[{stem}.json](tables/{stem}.json)", ""]
        try:
            _plot_seed_bands(computed, out / "plots" / f"seeds_vs_speed_{s}.png", title=SETTING_TITLES[s])
            md += [f"![Seed means and 95 % intervals ({s})](plots/seeds_vs_speed_{s}.png)", ""]
        except (OSError, ValueError) as err:
            problems.append(f"seeds_vs_speed_{s}: {err}")
    return md


def _num(v: float) -> str:
    return repr(round(float(v), 6)) if np.isfinite(v) else ""


def _csv_cell(text: str) -> str:
    return f'"{text}"' if any(c in text for c in ',"') else text


def _plot_seed_bands(computed, path: Path, *, title: str) -> Path:
    """One panel per metric: each method's mean over seeds vs speed, its interval as a shaded band."""
    from matplotlib.figure import Figure

    from specloco.eval import plots, stats

    fig = Figure(figsize=(12.0, 3.8))
    axs = fig.subplots(1, len(stats.METRICS))
    for name, st in computed:
        vx = np.asarray(st.speeds)
        for ax, m in zip(axs, stats.METRICS):
            scale = 1.0 if m == "cot" else 100.0
            ivs = st.per_speed[m]
            mean = scale * np.array([i.estimate for i in ivs])
            (line,) = ax.plot(vx, mean, marker="o", label=name if st.n_seeds > 1 else f"{name} (1 seed)")
            if st.n_seeds > 1:
                ax.fill_between(vx, scale * np.array([i.low for i in ivs]), scale * np.array([i.high for i in ivs]),
                                color=line.get_color(), alpha=0.25, linewidth=0)
    for ax, m in zip(axs, stats.METRICS):
        ax.set_xlabel("commanded $v_x$ (m/s)")
        ax.set_title({"cot": "CoT", "survival": "Survival (%)", "success": "Success (%)"}[m])
        ax.grid(alpha=0.3)
        if m != "cot":
            ax.set_ylim(-5, 105)
    axs[-1].legend(fontsize=8)
    fig.suptitle(f"Mean over training seeds, 95 % stratified-bootstrap interval ({title})")
    return plots._save(fig, path)


def count_outputs(report_dir: str | os.PathLike) -> dict[str, int]:
    """Numbers of tables (Markdown), plots (PNG) and videos (MP4) in a report directory."""
    d = Path(report_dir)
    return {"tables": len(list((d / "tables").glob("*.md"))), "plots": len(list((d / "plots").glob("*.png"))),
            "videos": len(list((d / "videos").glob("*.mp4")))}
