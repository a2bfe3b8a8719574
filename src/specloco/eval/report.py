"""``specloco report``: paper-style tables, plots and videos from evaluation directories.

Inputs are evaluation directories written by ``specloco evaluate`` (``metrics.json`` plus the saved
rollout of each speed under ``traces/``) and, optionally, training run directories (their
``metrics.csv``). Output layout (REPORT_DIR)::

    report.md                         links everything below, lists what could not be made and why
    tables/table1_ga.{md,tex,csv}     Table I shape: gait-agnostic methods × speeds
    tables/table2_mg.{md,tex,csv}     Table II shape: gait-aware methods × speeds (with gait match)
    tables/table3_ga_horizons.*       Table III shape: method × H, averaged over speeds (if several H)
    tables/table4_mg_horizons.*       Table IV shape
    tables/seeds_<s>.{md,csv,json}    mean over training seeds per speed, 95 % stratified-bootstrap CI, IQM
    plots/cot_vs_speed_<s>.png        CoT mean ± std vs commanded speed
    plots/rates_vs_speed_<s>.png      survival and success vs commanded speed
    plots/seeds_vs_speed_<s>.png      seed means vs speed, the 95 % CI as a band
    plots/gait_<method>_<vx>.png      footfall diagram of the saved rollout (after the warm-up)
    plots/robustness_<method>_<vx>.png  per-spec robustness over the saved rollout (if evaluated)
    plots/training_<run>.png          training curves (eval reward and length, reward groups, tracking specs)
    plots/audit_<method>.png          reward audit heat map of each audited spec set (copied)
    videos/<method>_<vx>.mp4          the saved rollout rendered offscreen (if GL is available)

Main tables hold the evaluations given as EVAL_DIR; the horizon tables hold ``ablation`` evaluations
(or, when none are given, the main evaluations of methods that were evaluated with several horizons H).
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
import shutil
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from specloco._io import atomic_write_text
from specloco.eval import html
from specloco.eval.errors import EvalError
from specloco.eval import gait_classifier as gc
from specloco.eval.gait_classifier import classify_gait
from specloco.eval.metrics import EvalResult
from specloco.eval.rollout import load_example, speed_tag
from specloco.eval.tables import (
    block_names, fmt_speed, horizon_table, speed_table, write_horizon_tables, write_speed_tables,
)
from specloco.robot.model import load_model
from specloco.stl import resolved_horizon
from specloco.train.rundir import METRICS_FILE, read_config
from specloco.vocab import DEFAULT_HORIZON, GAITS, REGIME_THRESHOLDS

SETTING_TITLES = {"ga": "gait-agnostic", "mg": "gait-aware (multi-gait)"}
MAIN_TABLES = {"ga": "table1_ga", "mg": "table2_mg"}
HORIZON_TABLES = {"ga": "table3_ga_horizons", "mg": "table4_mg_horizons"}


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


class PathNames:
    """Shows paths relative to the run folder, so no report names a machine's folders.

    The run folder is the deepest folder holding the report folder and every input (for ``specloco
    run``: RUN, holding RUN/report and RUN/<setting>/...). Files of the installed package show as
    ``specloco/...``. :meth:`scrub` applies the same to free text (notes, error messages).
    """

    def __init__(self, out: Path, inputs: Sequence[Path]):
        given = [Path(p).absolute() for p in [out, *inputs]]
        common = Path(os.path.commonpath([str(p.resolve()) for p in given]))
        self.root = common if common.parent != common else out.resolve()  # never the filesystem root
        self.out = out.resolve()
        prefixes = {str(self.root): "", str(Path(__file__).resolve().parents[1]): "specloco"}
        as_given = Path(os.path.commonpath([str(p) for p in given]))
        if as_given.parent != as_given:
            prefixes.setdefault(str(as_given), "")  # the run folder as named, before symlinks resolve
        # Longest first, so a run folder inside the package checkout is not shown as specloco/...
        self._prefixes = sorted(prefixes.items(), key=lambda kv: -len(kv[0]))

    def show(self, path: str | os.PathLike) -> str:
        """``path`` relative to the run folder (or as ``specloco/...``); scrubbed text otherwise."""
        p = Path(path)
        try:
            return _rel(p.resolve(), self.root) if p.resolve().is_relative_to(self.root) else self.scrub(str(path))
        except (OSError, ValueError):
            return self.scrub(str(path))

    def link(self, path: str | os.PathLike) -> str:
        """A link target from the report folder to ``path`` (relative)."""
        return _rel(Path(path).resolve(), self.out)

    def scrub(self, text: str) -> str:
        """``text`` with every known machine prefix replaced by its run-relative form."""
        for prefix, short in self._prefixes:
            text = re.sub(re.escape(prefix) + r"(/|(?![\w.-]))", lambda m, s=short: (s + "/" if s else "")
                          if m.group(1) == "/" else (s or "."), text)
        return text


@dataclasses.dataclass(frozen=True)
class RunReward:
    """What a training run's config.yaml says of its reward, resolved as the reward resolves it.

    Attributes:
      record: the ``reward`` block of config.yaml (empty when absent).
      horizon: the robustness horizon H the STL reward used (None: not an STL reward, or unknown).
      horizon_source: where H comes from ("set for the run", "the spec set's", "the default ...").
      specs: (spec, group) of the reward's specs, from config.yaml or else its spec set.
      tracking: names of the tracking group's specs.
    """

    record: Mapping
    horizon: int | None = None
    horizon_source: str = ""
    specs: tuple[tuple[str, str], ...] = ()

    @property
    def tracking(self) -> tuple[str, ...]:
        return tuple(name for name, group in self.specs if group == "tracking")


def _spec_set_of(ref: str):
    """The spec set an ``stl:`` reference names, or None when it cannot be read now."""
    from specloco.errors import SpeclocoError
    from specloco.stl import load_spec_set

    try:
        return load_spec_set(ref.removeprefix("stl:"))
    except (SpeclocoError, OSError, ValueError, TypeError, AttributeError):
        return None


def run_reward(run_dir: str | os.PathLike) -> RunReward:
    """The reward of a training run directory, from its config.yaml (:class:`RunReward`).

    H as :class:`specloco.rewards.stl.STLReward` resolves it (:func:`specloco.stl.resolved_horizon`):
    the run's ``horizon`` when set, else the spec set's, else :data:`specloco.vocab.DEFAULT_HORIZON`;
    the value config.yaml recorded (``reward.horizon``) is the one training used.
    """
    record = read_config(Path(run_dir), required=False).get("reward") or {}
    ref = str(record.get("ref") or "")
    if not ref.startswith("stl:"):
        return RunReward(record)
    config = record.get("config") or {}
    listed = tuple((str(sp["spec"]), str(sp.get("group", ""))) for sp in record.get("specs") or [] if "spec" in sp)
    spec_set = None
    if config.get("horizon") is None or not listed:
        spec_set = _spec_set_of(ref)
    specs = listed or (tuple((sp.name, sp.group) for sp in spec_set.active_specs) if spec_set is not None else ())
    specs = tuple(dict.fromkeys(specs))  # a spec listed once per mode counts once
    if config.get("horizon") is not None:
        return RunReward(record, int(config["horizon"]), "set for the run", specs)
    set_h = spec_set.horizon if spec_set is not None else None
    recorded = record.get("horizon")
    if recorded is not None:
        source = ("the spec set's" if set_h == recorded else
                  "the default, the spec set has none" if spec_set is not None and set_h is None
                  and recorded == DEFAULT_HORIZON else "as the run recorded it")
        return RunReward(record, int(recorded), source, specs)
    if spec_set is not None:
        return RunReward(record, resolved_horizon(None, spec_set),
                         "the spec set's" if set_h is not None else "the default, the spec set has none", specs)
    return RunReward(record, None, "unknown: the spec set cannot be read and config.yaml records none", specs)


def _reward_config_lines(run_dir: Path, info: RunReward | None = None) -> list[str]:
    """The reward and its resolved config, as the run's config.yaml records them (nothing if absent);
    an STL reward's horizon is the one it used (:func:`run_reward`), not the config's ``None``."""
    info = info if info is not None else run_reward(run_dir)
    reward = info.record
    if not reward.get("ref"):
        return []
    config = reward.get("config") or {}

    def value(k, v):
        if k == "horizon" and v is None and str(reward["ref"]).startswith("stl:"):
            return f"{info.horizon} ({info.horizon_source})" if info.horizon is not None else f"? ({info.horizon_source})"
        return v

    shown = ", ".join(f"{k} = {value(k, v)}" for k, v in config.items() if k != "max_window") or "no options"
    kind, sep, target = str(reward["ref"]).partition(":")
    ref = f"{kind}:{Path(target).name}" if sep and ("/" in target or "\\" in target) else reward["ref"]
    lines = [f"Reward of `{run_dir.name}`: `{ref}` ({shown}).", ""]
    specs = reward.get("specs") or []
    if specs:
        h = info.horizon if info.horizon is not None else reward.get("horizon", "?")
        lines += [f"Specs it uses (H = {h}; robustness divided by the scale; a per-regime "
                  "parameter takes the commanded regime's value):", "",
                  "| Spec | Group | Modes | Scale | Parameters |", "|---|---|---|---:|---|"]
        for sp in specs:
            params = ", ".join(f"{n} = {_param_value(v)}" for n, v in (sp.get("params") or {}).items()) or "—"
            lines.append(f"| `{sp['spec']}` | {sp['group']} | {', '.join(sp['modes'])} | {sp['scale']:.4g} | {params} |")
        lines.append("")
    return lines


def _training_panels(metrics_csv: Path, info: RunReward, names: PathNames) -> tuple[list[str] | None, str | None]:
    """The training-curve panels of a run (:func:`specloco.eval.plots.training_metrics`, None when its
    CSV has none of them: then the plot draws every column) and a caption saying what they are."""
    from specloco.eval import plots

    cols, msg = plots.read_metrics_csv(metrics_csv)
    if msg:
        return None, None
    panels = plots.training_metrics(list(cols), tracking_specs=info.tracking)
    if not panels:
        return None, None
    kinds = ["the evaluation episodes' reward and length"]
    if any(p.startswith(plots.GROUP_PREFIX) for p in panels):
        kinds.append("each STL group's term")
    elif any(p.startswith(plots.TERM_PREFIX) for p in panels):
        kinds.append("the heuristic reward's terms")
    tracking = [p.removeprefix(plots.SPEC_PREFIX) for p in panels if p.startswith(plots.SPEC_PREFIX)]
    if tracking:
        kinds.append("the robustness of the tracking specs (" + ", ".join(f"`{t}`" for t in tracking) + ")")
    elif str(info.record.get("ref", "")).startswith("stl:"):
        kinds.append("no tracking spec (" + ("none in its metrics.csv" if info.tracking else
                                             "the reward's tracking specs are not known") + ")")
    bands = {plots.std_column(p, cols) for p in panels} - {None}
    rest = sum(1 for c in cols if c != "step" and c not in panels and c not in bands)
    banded = bool(bands)
    caption = (f"Panels: {', '.join(kinds)}" + ("; shaded: ± 1 std over the evaluation episodes" if banded else "")
               + f". The other {rest} columns are in [{names.show(metrics_csv)}]({names.link(metrics_csv)}).")
    return panels, caption


def gait_match_legend(config: gc.GaitClassifierConfig = gc.GaitClassifierConfig()) -> list[tuple[str, str]]:
    """(label, meaning) of each gait-match value a table shows (see :func:`specloco.eval.gait_match`)."""
    lo, hi = REGIME_THRESHOLDS
    succ, part = f"{100 * config.success_share:.0f} %", f"{100 * config.partial_share:.0f} %"
    trot_family = (f", or {GAITS[0]} where {GAITS[1]} is prescribed (or the reverse) with the two together in "
                   f"≥ {succ}") if config.trot_family_partial else ""
    return [
        (gc.MATCH_SUCCESS, f"the prescribed gait ({GAITS[0]} up to {lo} m/s, {GAITS[1]} up to {hi} m/s, {GAITS[2]} "
                           f"above) is the dominant gait of the survived rollouts, in ≥ {succ} of their strides"),
        (gc.MATCH_PARTIAL, f"the prescribed gait is dominant in fewer strides, or holds ≥ {part} of them without "
                           f"being dominant{trot_family}"),
        (gc.MATCH_FAIL, "another gait dominates"),
        (gc.MATCH_NA, "not judged: no rollout survived to be classified, or none tracked the command "
                      "(success 0 %), as in the paper's Table II"),
        (gc.NO_GAIT, "no gait prescribed (gait-agnostic setting)"),
    ]


GAIT_MATCH_INTRO = ("Gait match (automatic classifier on the survived rollouts' foot contacts after the warm-up, "
                    "against the gait the commanded speed prescribes):")


def _legend_lines() -> list[str]:
    return [f"**{label}**: {meaning}" for label, meaning in gait_match_legend()]


def _param_value(value) -> str:
    """``0.2`` or ``walking_trot 0.08 / trot 0.22 / bound 0.69``."""
    if isinstance(value, Mapping):
        return " / ".join(f"{r} {v:.4g}" for r, v in value.items())
    return f"{value:.4g}"


def _filter_report_of(spec_set: str | None) -> tuple[Path | None, Path | None]:
    """(spec set file, its filter report) where they exist: ``X.filtered.yaml`` has ``X.filtered.md``."""
    if not spec_set:
        return None, None
    p = Path(spec_set)
    if not p.is_file():
        return None, None
    rep = p.with_suffix(".md")
    return p, (rep if rep.is_file() else None)


def _audit_of(spec_set: str | None) -> Path | None:
    """The reward audit of a filtered spec set, where it exists: ``X.filtered.yaml`` has
    ``X.audit.json`` (with ``X.audit.md`` and ``X.audit.png``; what ``specloco run`` writes)."""
    if not spec_set:
        return None
    p = Path(spec_set)
    name = p.name.removesuffix(".yaml").removesuffix(".filtered")
    audit = p.with_name(f"{name}.audit.json")
    return audit if audit.is_file() else None


def _audit_section(audits: Sequence[tuple[str, Path]], out: Path, names: PathNames, page: html.Page,
                   problems: list[str]) -> list[str]:
    """The "Reward audit" section: per audit its verdict, the reward-per-step and verdict tables, and
    its heat map (copied into ``plots/audit_<label>.png``)."""
    from specloco.eval.audit import AuditError, AuditResult

    loaded = []
    for label, path in audits:
        try:
            loaded.append((label, Path(path), AuditResult.read_json(path)))
        except AuditError as err:
            problems.append(f"reward audit of {label}: {err}")
    if not loaded:
        return []
    intro = ("Before training, each STL spec set's reward (built as its training builds it) scored the scripted "
             "expert and counterfactual behaviours (standing, the expert commanded at 0.5× / 1.5× / −1× the "
             "speed, a fall, in MG the other regimes' gaits) per commanded speed: the return per step over the budget. "
             "A set passes when the expert ranks first at every speed it tracks itself; a flagged (⚠) set rewards a "
             "behaviour it should not teach at least as much as the expert.")
    md = ["## Reward audit", "", intro, ""]
    page.heading("Reward audit")
    page.para(intro)
    for label, path, res in loaded:
        flag = "" if res.passed else "⚠ "
        body = names.scrub(res.to_markdown(title=f"{flag}{label}", level=3, detail=False)).rstrip().split("\n")
        full = path.with_suffix(".md")
        links = [f"[{names.show(full)}]({names.link(full)})"] if full.is_file() else []
        links.append(f"[{path.name}]({names.link(path)})")
        md += body + ["", "Full audit (every term, share of the budget alive): " + ", ".join(links), ""]
        page.heading(f"{flag}{label}", 3)
        page.para(f"**{res.summary}**")
        png = path.with_suffix(".png")
        if png.is_file():
            target = out / "plots" / f"audit_{slug(label)}.png"
            shutil.copyfile(png, target)
            md += [f"![reward audit {label}](plots/{target.name})", ""]
            page.image(f"plots/{target.name}", f"Reward audit of {label}: reward per step, behaviours × speeds")
        else:
            problems.append(f"reward audit of {label}: no heat map {names.show(png)}")
        page.details(f"Audit tables of {label}", markdown="\n".join(body[3:]))
    return md


@dataclasses.dataclass
class _Build:
    """What the sections of one report read (the evaluations, the config, the output folder) and write
    to besides their report.md lines (the HTML page, the list of what could not be made)."""

    main: list[Loaded]
    abl: list[Loaded]
    settings: list[str]
    out: Path
    names: PathNames
    page: html.Page
    problems: list[str]
    config: ReportConfig
    runs: Sequence[str | os.PathLike]
    gait_speeds: tuple[float, ...]  # the speeds of the gait diagrams (and, by default, of the videos)


def build_report(eval_dirs: Sequence[str | os.PathLike], out_dir: str | os.PathLike, *,
                 runs: Sequence[str | os.PathLike] = (), ablation: Sequence[str | os.PathLike] = (),
                 config: ReportConfig = ReportConfig(), progress: bool = False,
                 audits: Sequence[tuple[str, str | os.PathLike]] | None = None) -> Path:
    """Write a report directory (report.md and report.html); returns the path of report.md.

    Nothing missing (no GL, a run without metrics, an evaluation without traces) stops the report:
    each is listed in report.md with the reason. Paths in the report are relative to the run folder
    (see :class:`PathNames`).

    ``audits``: (label, audit.json) of the reward audits for the "Reward audit" section (the heat map
    ``.png`` and full ``.md`` beside each); None: those found beside the evaluated spec sets
    (``X.audit.json`` beside ``X.filtered.yaml``).

    Raises:
      EvalError: no evaluation directory given, or one that cannot be read.
    """
    main = load_eval_dirs(eval_dirs)
    abl = load_eval_dirs(ablation)
    if not main and not abl:
        raise EvalError("no evaluation directories given to the report")
    out = Path(out_dir)
    (out / "tables").mkdir(parents=True, exist_ok=True)
    (out / "plots").mkdir(parents=True, exist_ok=True)
    names = PathNames(out, [x.path for x in main + abl] + [Path(r) for r in runs])
    page = html.Page(config.title)
    md: list[str] = [f"# {config.title}", ""]
    if config.preset_note:
        md += [f"> {config.preset_note}", ""]
        page.para(config.preset_note, cls="note")
    problems: list[str] = []
    settings = [s for s in ("ga", "mg") if any(x.result.setting == s for x in main + abl)]
    gait_speeds = config.gait_speeds if config.gait_speeds is not None else _default_speeds([x.result for x in main])
    b = _Build(main, abl, settings, out, names, page, problems, config, runs, gait_speeds)
    md += _protocol_section(b)
    md += _results_section(b)
    md += _horizon_section(b)
    md += _seed_sections(main, settings, out, problems, page)
    md += _plots_section(b)
    md += _gait_section(b)
    md += _training_section(b)
    md += _video_section(b)
    md += _spec_sets_section(b)
    if audits is None:
        audits = _audits_beside(main + abl)
    md += _audit_section([(label, Path(a)) for label, a in audits], out, names, page, problems)
    md += _configs_section(b)
    md += _sources_section(b)
    md += ["The same report as one page: [report.html](report.html).", ""]
    page.para("The same report in Markdown: [report.md](report.md).")
    page.write(out / "report.html")
    path = atomic_write_text(out / "report.md", "\n".join(md).rstrip() + "\n")
    return path


def _protocol_section(b: _Build) -> list[str]:
    """## Protocol: the evaluation protocol of each setting and what CoT, survival, success and gait mean."""
    main, abl, page = b.main, b.abl, b.page
    md: list[str] = []
    md += ["## Protocol", ""]
    page.heading("Protocol")
    seen = set()
    protocol: list[str] = []
    for x in main + abl:
        p = x.result.protocol
        key = (x.result.setting, p.get("rollouts"), p.get("steps"), p.get("warmup"), p.get("seed"),
               p.get("deterministic"), p.get("domain_randomization"))
        if key in seen:
            continue
        seen.add(key)
        protocol.append(f"{SETTING_TITLES[x.result.setting]}: {p.get('rollouts', '?')} rollouts × {p.get('steps', '?')} "
                        f"steps per speed, warm-up {p.get('warmup', '?')} steps, seed {p.get('seed', '?')}, "
                        f"{'deterministic' if p.get('deterministic', True) else 'stochastic'} actions, "
                        f"domain randomisation {'on' if p.get('domain_randomization') else 'off'}, "
                        f"initial joint noise ±{p.get('init_joint_noise_rad', '?')} rad, obs noise {p.get('obs_noise', '?')}.")
    protocol.append("CoT = Σ|τ·q̇|·Δt / (m·g·d) up to termination, d = the torso's net planar displacement "
                    "(first to last position, not the path length; a CoT marked † is not comparable, see the "
                    "note under its table); survival = no early termination; success = survived "
                    "and |mean vx after warm-up − cmd| ≤ 15 % of cmd; gait = automatic classifier on the survived "
                    "rollouts' foot contacts after the warm-up (Success / Partial / Fail / NA, see "
                    "`specloco.eval.gait_classifier`).")
    md += [f"- {line}" for line in protocol] + [""]
    page.bullets(protocol)
    return md


def _results_section(b: _Build) -> list[str]:
    """## Results: the Table I / II shape tables of the main evaluations, per setting (and their files)."""
    main, settings, out, page = b.main, b.settings, b.out, b.page
    md: list[str] = []
    md += ["## Results", ""]
    page.heading("Results")
    for s in settings:
        res = [x.result for x in main if x.result.setting == s]
        if not res:
            continue
        stem = MAIN_TABLES[s]
        write_speed_tables(res, out / "tables", stem, dominant_column=True,
                           caption=f"Locomotion performance, {SETTING_TITLES[s]} setting.", label=f"tab:{stem}")
        heading = f"{'Table I' if s == 'ga' else 'Table II'} shape — {SETTING_TITLES[s]}"
        md += [f"### {heading}", "", speed_table(res, "markdown", dominant_column=True).rstrip(), "",
               f"Files: [{stem}.md](tables/{stem}.md), [{stem}.tex](tables/{stem}.tex), "
               f"[{stem}.csv](tables/{stem}.csv)", ""]
        page.heading(heading, 3)
        t = html.speed_table(res, dominant_column=True)
        t.files = [(f"{stem}{e}", f"tables/{stem}{e}") for e in (".md", ".tex", ".csv")]
        page.table(t)
        if any(r.setting == "mg" for r in res):  # the table has the gait-match column
            md += [GAIT_MATCH_INTRO, "", *[f"- {line}" for line in _legend_lines()], ""]
            page.para(GAIT_MATCH_INTRO)
            page.bullets(_legend_lines())
    return md


def _horizon_section(b: _Build) -> list[str]:
    """The Table III / IV shape tables (horizon H) of the ablation evaluations, or of the main ones
    evaluated with several H, per setting."""
    main, abl, settings, out, page = b.main, b.abl, b.settings, b.out, b.page
    md: list[str] = []
    for s in settings:
        res = [x.result for x in (abl if abl else main) if x.result.setting == s and x.result.horizon is not None]
        if not abl:  # from the main evaluations, only methods evaluated with several horizons form an ablation
            n_horizons: dict[str, set] = {}
            for r in res:
                n_horizons.setdefault(r.method, set()).add(r.horizon)
            res = [r for r in res if len(n_horizons[r.method]) > 1]
        if not res:
            continue
        stem = HORIZON_TABLES[s]
        write_horizon_tables(res, out / "tables", stem, caption=f"Effect of the robustness horizon H, "
                            f"{SETTING_TITLES[s]} setting (averaged over speeds).", label=f"tab:{stem}")
        which = "validation-seed ablation" if abl else "evaluations"
        heading = f"{'Table III' if s == 'ga' else 'Table IV'} shape — horizon H, {SETTING_TITLES[s]} ({which})"
        md += [f"### {heading}", "", horizon_table(res, "markdown").rstrip(), "",
               f"Files: [{stem}.md](tables/{stem}.md), [{stem}.tex](tables/{stem}.tex), "
               f"[{stem}.csv](tables/{stem}.csv)", ""]
        page.heading(heading, 3)
        t = html.horizon_table(res)
        t.files = [(f"{stem}{e}", f"tables/{stem}{e}") for e in (".md", ".tex", ".csv")]
        page.table(t)
    return md


def _plots_section(b: _Build) -> list[str]:
    """## Plots: CoT and survival/success against the commanded speed, per setting."""
    from specloco.eval import plots  # matplotlib, loaded only when a report is built

    main, settings, out, page, problems = b.main, b.settings, b.out, b.page, b.problems
    md: list[str] = []
    md += ["## Plots", ""]
    page.heading("Plots")
    for s in settings:
        res = [x.result for x in main if x.result.setting == s]
        if not res:
            continue
        for kind, fn, label in (("cot_vs_speed", plots.plot_cot_vs_speed, "Cost of transport vs speed"),
                                ("rates_vs_speed", plots.plot_rates_vs_speed, "Survival and success vs speed")):
            r = fn(res, out / "plots" / f"{kind}_{s}.png", title=f"{label} ({SETTING_TITLES[s]})")
            if r.ok:
                md += [f"![{label} ({s})](plots/{kind}_{s}.png)", ""]
                page.image(f"plots/{kind}_{s}.png", f"{label} ({SETTING_TITLES[s]})")
            else:
                problems.append(f"{kind}_{s}: {r.message}")
    return md


def _gait_section(b: _Build) -> list[str]:
    """Gait diagrams and per-spec robustness plots of the saved rollouts, per method and speed."""
    from specloco.eval import plots  # matplotlib, loaded only when a report is built

    main, out, names, page, problems, gait_speeds = b.main, b.out, b.names, b.page, b.problems, b.gait_speeds
    md: list[str] = []
    gait_lines, rob_lines = [], []
    gait_rows: list[tuple[list[str], str]] = []
    rob_figs: list[tuple[str, str]] = []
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
                problems.append(f"{res.method} ({res.setting}) vx={fmt_speed(vx)}: no saved rollout in "
                                f"{names.show(x.path)}/traces")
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
                    gait_rows.append(([f"{res.method} ({res.setting})", fmt_speed(vx), label],
                                      f"plots/gait_{name}_{tag}.png"))
                else:
                    problems.append(f"gait diagram {res.method} vx={fmt_speed(vx)}: {r.message}")
            else:
                problems.append(f"gait diagram {res.method} ({res.setting}) vx={fmt_speed(vx)}: the saved rollout "
                                f"ended at step {n}, within the warm-up")
            if trace.robustness:
                r = plots.plot_robustness(trace.robustness, out / "plots" / f"robustness_{name}_{tag}.png",
                                          dt=trace.dt, done_step=None if trace.survived else n - 1,
                                          title=f"{res.method}: per-spec robustness "
                                                f"({Path(res.spec_set).name if res.spec_set else 'specs'}), vx = "
                                                f"{fmt_speed(vx)} m/s")
                if r.ok:
                    rob_lines += [f"![robustness {res.method} {fmt_speed(vx)}](plots/robustness_{name}_{tag}.png)", ""]
                    rob_figs.append((f"plots/robustness_{name}_{tag}.png",
                                     f"{res.method} ({res.setting}): per-spec robustness, vx = {fmt_speed(vx)} m/s"))
                else:
                    problems.append(f"robustness plot {res.method}: {r.message}")
    gait_title = "Gait diagrams (saved rollout 0 of each speed, after the warm-up; bars = stance)"
    if gait_lines:
        md += [f"### {gait_title}", "",
               "| Method | vx (m/s) | Classified | Footfalls |", "|:---|---:|:---|:---|", *gait_lines, ""]
        page.heading(gait_title, 3)
        page.gallery(gait_rows, ["Method", "vx (m/s)", "Classified", "Footfalls"])
    if rob_lines:
        md += ["### Per-spec robustness over an episode", "", *rob_lines]
        page.heading("Per-spec robustness over an episode", 3)
        for src, cap in rob_figs:
            page.image(src, cap)
    return md


def _training_section(b: _Build) -> list[str]:
    """Training curves and the reward config of each training run."""
    from specloco.eval import plots  # matplotlib, loaded only when a report is built

    out, names, page, problems, runs = b.out, b.names, b.page, b.problems, b.runs
    md: list[str] = []
    if runs:
        md += ["### Training curves", ""]
        page.heading("Training curves", 3)
    for run in runs:
        rd = Path(run)
        stem = slug(rd.name if rd.name not in ("", ".") else str(rd))
        info = run_reward(rd)
        panels, caption = _training_panels(rd / METRICS_FILE, info, names)
        r = plots.plot_training_curves(rd / METRICS_FILE, out / "plots" / f"training_{stem}.png",
                                       title=f"training: {names.show(rd)}", metrics=panels,
                                       tracking_specs=info.tracking)
        if r.ok:
            md += [f"![training {rd.name}](plots/training_{stem}.png)", ""] + ([caption, ""] if caption else [])
            page.image(f"plots/training_{stem}.png", f"training: {names.show(rd)}")
            if caption:
                page.para(caption)
            if r.message:
                problems.append(names.scrub(r.message))
        else:
            problems.append(f"training curves of {names.show(rd)}: {names.scrub(str(r.message))}")
        reward_lines = _reward_config_lines(rd, info)
        md += reward_lines
        if reward_lines:
            page.para(reward_lines[0])
        if len(reward_lines) > 2:
            page.details(f"specs of {rd.name}'s reward", markdown="\n".join(reward_lines[2:]))
    return md


def _video_section(b: _Build) -> list[str]:
    """## Videos: the saved rollouts rendered offscreen (or why none were)."""
    main, out, names, page, problems = b.main, b.out, b.names, b.page, b.problems
    config, gait_speeds = b.config, b.gait_speeds
    md: list[str] = []
    video_speeds = config.video_speeds if config.video_speeds is not None else gait_speeds
    video_lines = []
    if config.video and video_speeds:
        from specloco.eval import video  # the GL rendering stack, loaded only for videos

        backend, why = video.gl_backend()
        page.heading("Videos")
        if backend is None:
            line = (f"No videos: {why}. Install EGL (libegl1 libegl-mesa0) or OSMesa (libosmesa6) "
                    "and PyOpenGL, then run `specloco report` again.")
            md += ["## Videos", "", line, ""]
            page.para(line)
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
                        problems.append(f"video {res.method} vx={fmt_speed(vx)}: no saved qpos in "
                                        f"{names.show(x.path)}/traces")
                        continue
                    n = trace.valid_steps if trace is not None else qpos.shape[0]
                    name = f"{res.setting}-{slug(res.method)}_{speed_tag(vx)}.mp4"
                    w, h = config.video_size
                    vr = video.render_video(model, qpos[:n], out / "videos" / name, fps=config.video_fps,
                                            every=config.video_every, width=w, height=h)
                    if vr.ok:
                        video_lines.append(f"- [{res.method} ({res.setting}), vx = {fmt_speed(vx)} m/s]"
                                           f"(videos/{name}) ({vr.frames} frames, {vr.backend})")
                        page.video(f"videos/{name}", f"{res.method} ({res.setting}), vx = {fmt_speed(vx)} m/s, "
                                                     f"{vr.frames} frames, {vr.backend}")
                    else:
                        problems.append(f"video {res.method} vx={fmt_speed(vx)}: {vr.message}")
            md += ["## Videos", "", *(video_lines or ["No video was rendered (see below)."]), ""]
            if not video_lines:
                page.para("No video was rendered (see below).")
    elif not config.video:
        md += ["## Videos", "", "Videos were not requested (--no-video).", ""]
        page.heading("Videos")
        page.para("Videos were not requested (--no-video).")
    return md


def _spec_sets_section(b: _Build) -> list[str]:
    """## Spec sets: each STL method's filtered spec set and its filter report."""
    main, names, page = b.main, b.names, b.page
    md: list[str] = []
    spec_lines = []
    page_specs: list[tuple[str, Path | None, Path | None]] = []
    for x in main:
        r = x.result
        spec, rep = _filter_report_of(r.spec_set)
        if spec is None:
            continue
        extra = f", H = {r.horizon}" if r.horizon is not None else ""
        kept = _kept_line(rep)
        spec_lines.append(f"- {r.method} ({r.setting}{extra}): [{names.show(spec)}]({names.link(spec)})"
                          + (f", filter report [{names.show(rep)}]({names.link(rep)})" if rep else "")
                          + (f" — {kept}" if kept else ""))
        page_specs.append((f"{r.method} ({r.setting}{extra})", spec, rep))
    if spec_lines:
        md += ["## Spec sets", "", *spec_lines, ""]
        page.heading("Spec sets")
        page.para("Each STL method's spec set after the expert-consistency filter, with the filter's decision "
                  "per spec.")
        for label, spec, rep in page_specs:
            kept = _kept_line(rep)
            page.para(f"**{label}**: [{names.show(spec)}]({names.link(spec)})" + (f" — {kept}" if kept else ""))
            if rep is not None:
                page.details(f"Filter report of {label}", markdown=names.scrub(rep.read_text(encoding="utf-8")))
    return md


def _configs_section(b: _Build) -> list[str]:
    """## Run configs: the pipeline's and the training runs' configs."""
    names, page, runs = b.names, b.page, b.runs
    md: list[str] = []
    configs = [(names.show(p), p) for p in ([names.root / "pipeline.json"] + [Path(r) / "config.yaml" for r in runs])
               if p.is_file()]
    if configs:
        md += ["## Run configs", "", *[f"- [{shown}]({names.link(p)})" for shown, p in configs], ""]
        page.heading("Run configs")
        for shown, p in configs:
            page.details(shown, text=names.scrub(p.read_text(encoding="utf-8")))
    return md


def _sources_section(b: _Build) -> list[str]:
    """## Sources, ## Notes and ## Not produced: where each result comes from, the notes, what could not be made."""
    main, abl, names, page, problems, config = b.main, b.abl, b.names, b.page, b.problems, b.config
    md: list[str] = []
    md += ["## Sources", ""]
    sources = []
    for x in main:
        r = x.result
        extra = f", H = {r.horizon}" if r.horizon is not None else ""
        sources.append(f"{r.method} ({r.setting}{extra}): `{names.show(x.path)}`"
                       + (f", robustness of `{names.show(r.spec_set)}`" if r.spec_set else ""))
    for x in abl:
        sources.append(f"ablation {x.result.method} ({x.result.setting}, H = {x.result.horizon}): "
                       f"`{names.show(x.path)}`")
    md += [f"- {line}" for line in sources] + ["", f"Paths are relative to the run folder `{names.root.name}`.", ""]
    page.heading("Sources")
    page.bullets(sources)
    page.para(f"Paths are relative to the run folder `{names.root.name}`.")
    notes = [names.scrub(n) for n in config.notes]
    problems = [names.scrub(p) for p in problems]
    if notes:
        md += ["## Notes", "", *[f"- {n}" for n in notes], ""]
        page.heading("Notes")
        page.bullets(notes)
    if problems:
        md += ["## Not produced", "", *[f"- {p}" for p in problems], ""]
        page.heading("Not produced")
        page.bullets(problems)
    return md


def _audits_beside(loaded: Sequence[Loaded]) -> list[tuple[str, Path]]:
    """(label, audit.json) of the reward audits found beside the evaluated spec sets."""
    found: dict[Path, str] = {}
    for x in loaded:
        a = _audit_of(x.result.spec_set)
        if a is not None:
            extra = f", H = {x.result.horizon}" if x.result.horizon is not None else ""
            found.setdefault(a, f"{x.result.method} ({x.result.setting}{extra})")
    return [(label, a) for a, label in found.items()]


def _kept_line(filter_report: Path | None) -> str | None:
    """The filter report's "Kept N of M specs" line, if it has one."""
    if filter_report is None:
        return None
    m = re.search(r"^- (Kept \d+ of \d+ specs[^\n]*)", filter_report.read_text(encoding="utf-8"), re.M)
    return m.group(1) if m else None


_SEED_FORMATS = {"cot": lambda v: f"{v:.2f}", "survival": lambda v: f"{100 * v:.0f}%",
                 "success": lambda v: f"{100 * v:.0f}%"}
_SEED_HEADS = {"cot": "CoT ↓", "survival": "Survival ↑", "success": "Success ↑"}


def _seed_sections(main: Sequence[Loaded], settings: Sequence[str], out: Path, problems: list[str],
                   page: html.Page) -> list[str]:
    """Per setting: the seed-statistics table (Markdown, CSV, JSON) and its band plot; report.md lines
    (returned) and the same on ``page``."""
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
            page.heading("Seed statistics")
            page.para(md[2])
        stem = f"seeds_{s}"
        lines = ["| Method | vx (m/s) | " + " | ".join(_SEED_HEADS[m] for m in stats.METRICS) + " |",
                 "|:---|---:|" + "---:|" * len(stats.METRICS)]
        rows = [["method", "n_seeds", "cmd_vx", *(f"{m}_{k}" for m in stats.METRICS for k in ("mean", "low", "high"))]]

        table = html.Table(["Method", "vx (m/s)", *(_SEED_HEADS[m] for m in stats.METRICS)], [],
                           files=[(f"{stem}{e}", f"tables/{stem}{e}") for e in (".md", ".csv", ".json")])

        def row(name: str, n: int, vx: str, ivs: list[stats.Interval], vx_value: float) -> None:
            cells = [iv.format(_SEED_FORMATS[m]) for m, iv in zip(stats.METRICS, ivs)]
            lines.append(f"| {name} | {vx} | " + " | ".join(cells) + " |")
            table.rows.append([name, (vx, vx_value), *((c, iv.estimate) for c, iv in zip(cells, ivs))])
            rows.append([name, str(n), vx, *(_num(v) for iv in ivs for v in (iv.estimate, iv.low, iv.high))])

        for name, st in computed:
            for j, vx in enumerate(st.speeds):
                row(name, st.n_seeds, fmt_speed(vx), [st.per_speed[m][j] for m in stats.METRICS], vx)
            row(name, st.n_seeds, "IQM over speeds", [st.iqm[m] for m in stats.METRICS], math.inf)
        atomic_write_text(out / "tables" / f"{stem}.md", "\n".join(lines) + "\n")
        csv_text = "\n".join(",".join(_csv_cell(c) for c in r) for r in rows) + "\n"
        atomic_write_text(out / "tables" / f"{stem}.csv", csv_text)
        atomic_write_text(out / "tables" / f"{stem}.json", json.dumps(
            [dict(st.to_dict(), name=name) for name, st in computed], indent=1) + "\n")
        page.heading(f"Seeds — {SETTING_TITLES[s]}", 3)
        page.table(table)
        md += [f"### Seeds — {SETTING_TITLES[s]}", "", *lines, "",
               f"Files: [{stem}.md](tables/{stem}.md), [{stem}.csv](tables/{stem}.csv), "
               f"[{stem}.json](tables/{stem}.json)", ""]
        try:
            _plot_seed_bands(computed, out / "plots" / f"seeds_vs_speed_{s}.png", title=SETTING_TITLES[s],
                             styles={name: k for k, name in enumerate(block_names(res))})
            md += [f"![Seed means and 95 % intervals ({s})](plots/seeds_vs_speed_{s}.png)", ""]
            page.image(f"plots/seeds_vs_speed_{s}.png", f"Seed means and 95 % intervals ({SETTING_TITLES[s]})")
        except (OSError, ValueError) as err:
            problems.append(f"seeds_vs_speed_{s}: {err}")
    return md


def _num(v: float) -> str:
    return repr(round(float(v), 6)) if np.isfinite(v) else ""


def _csv_cell(text: str) -> str:
    return f'"{text}"' if any(c in text for c in ',"') else text


def _plot_seed_bands(computed, path: Path, *, title: str, styles: Mapping[str, int] | None = None) -> Path:
    """One panel per metric: each method's mean over seeds vs speed, its interval as a shaded band;
    ``styles``: method name → its index in :func:`specloco.eval.plots.method_style` (default: its
    position), so a method keeps the style of the other plots when another one could not be computed."""
    from matplotlib.figure import Figure

    from specloco.eval import plots, stats

    fig = Figure(figsize=(12.0, 3.8))
    axs = fig.subplots(1, len(stats.METRICS))
    for k, (name, st) in enumerate(computed):
        vx = np.asarray(st.speeds)
        style = plots.method_style(styles.get(name, k) if styles else k)
        for ax, m in zip(axs, stats.METRICS):
            scale = 1.0 if m == "cot" else 100.0
            ivs = st.per_speed[m]
            mean = scale * np.array([i.estimate for i in ivs])
            (line,) = ax.plot(vx, mean, label=name if st.n_seeds > 1 else f"{name} (1 seed)", **style)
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
