"""``specloco run``: one command for a whole experiment, resumable stage by stage.

Per setting (``ga``, ``mg``) and method, the chain is::

    specs (import)  ->  collect (scripted expert)  ->  fit (per H)  ->  filter (per H)
        ->  train (per H and seed, in a child process)  ->  evaluate (seeds pooled)  ->  report

Methods: ``heuristic`` (hand-written reward), ``human`` (bundled human spec set), ``gpt55`` (the
paper's recorded GPT-5.5 output, bundled as ``paper-gpt55-<setting>``), ``qwen`` (no recorded output is
bundled: skipped unless ``--spec qwen=FILE`` gives one), ``t2r`` (Text2Reward code given with ``--spec
t2r=FILE``, e.g. from ``specloco generate-reward``; without one, the bundled example code, which we wrote by
hand and which is labelled "T2R-<S> (hand-written stand-in)"), ``oracle`` (expert-switching oracle with
the scripted experts; not trained).

Resumability: every stage records its inputs (parameters and content hashes of the files it reads)
in ``RUN/manifest.json`` (:mod:`specloco.pipeline.manifest`); a stage whose inputs and outputs are
unchanged is skipped. An interrupted training stage is continued from its last checkpoint
(``specloco.train.resume``) when its inputs are unchanged. A stage that fails is recorded with its
reason; the stages that need it are skipped with that reason and all other methods go on.

Window selection (``--windows``): for each STL method, a policy is trained per H; each is evaluated
on *validation* rollouts (evaluation seed ``seed + 1000``, disjoint from the test seed ``seed``) and
the reported H is the one with the highest mean success rate over the speeds, ties broken by higher
mean survival, then lower mean CoT, then the smaller H. The main tables report the selected H on the
test rollouts; the window tables (Tables III/IV) report every H on the test rollouts.

Layout of RUN::

    manifest.json  pipeline.json (the resolved run config)  logs/ (one log per training stage)
    <setting>/specs/<method>.yaml, <method>.H<h>.fitted.yaml, <method>.H<h>.filtered.{yaml,md}
    <setting>/data/                 expert dataset
    <setting>/train/<method>[-H<h>]-s<seed>/   training runs
    <setting>/val/<method>-H<h>/    validation evaluations (only with several windows)
    <setting>/eval/<method>[-H<h>]/ test evaluations
    <setting>/selection/<method>.json  the H chosen and the scores
    report/                         report.md, tables, plots, videos
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import shutil
import subprocess
import sys
import time
import traceback
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from specloco.errors import SpeclocoError
from specloco.pipeline.manifest import Manifest, content_hash, hash_inputs
from specloco.train import rundir
from specloco.vocab import DEFAULT_HORIZON, DEFAULT_SIGNAL_WINDOW, SettingError, resolve_signal_window


class PipelineError(SpeclocoError):
    """Bad ``specloco run`` settings (unknown method, preset, window, spec source)."""


ALL_METHODS: tuple[str, ...] = ("heuristic", "human", "gpt55", "qwen", "t2r", "oracle")
STL_METHODS: tuple[str, ...] = ("human", "gpt55", "qwen")
SOURCE_METHODS: tuple[str, ...] = STL_METHODS + ("t2r",)  # the methods ``--spec METHOD=FILE`` applies to
BUNDLED_SPECS: dict[str, str] = {"human": "human-{s}", "gpt55": "paper-gpt55-{s}"}
VALIDATION_SEED_OFFSET = 1000


def display_name(method: str, setting: str, *, supplied: bool = False) -> str:
    """The name of a method's block in the tables, plots and report (the paper's naming).

    ``supplied``: the method's input was given with ``--spec METHOD=FILE``. Only ``t2r`` depends on it:
    the bundled Text2Reward code was written by hand, not by an LLM, and the label must say so.
    """
    s = setting.upper()
    if method == "t2r":
        return f"T2R-{s}" if supplied else f"T2R-{s} (hand-written stand-in)"
    return {"heuristic": "Heuristic", "human": f"Human-{s}", "gpt55": f"GPT-{s}", "qwen": f"Qwen-{s}",
            "oracle": "Expert Oracle"}[method]


@dataclasses.dataclass(frozen=True)
class PipelinePreset:
    """Scale of every stage.

    Attributes:
      name: preset name.
      collect_trajectories, collect_steps: expert trajectories per regime and their length.
      fit_warmup: steps dropped at the start of each expert trajectory when fitting and filtering.
      train_preset: the training preset (``specloco.train.PRESETS``).
      train_overrides: TrainConfig fields changed from that preset.
      eval_speeds, eval_rollouts, eval_steps, eval_warmup: the test protocol.
      val_rollouts: rollouts per speed of the validation evaluations (window selection).
      video_speeds: speeds rendered to video per method in the report.
    """

    name: str
    collect_trajectories: int
    collect_steps: int
    fit_warmup: int
    train_preset: str
    train_overrides: Mapping[str, Any]
    eval_speeds: tuple[float, ...]
    eval_rollouts: int
    eval_steps: int
    eval_warmup: int
    val_rollouts: int
    video_speeds: tuple[float, ...]


PRESETS: dict[str, PipelinePreset] = {
    # CPU, minutes: proves every stage runs end to end; the policies do not learn to walk.
    "smoke": PipelinePreset(
        name="smoke", collect_trajectories=4, collect_steps=200, fit_warmup=50, train_preset="smoke",
        train_overrides={"num_timesteps": 3000, "eval_every": 1500, "run_evals": False},
        eval_speeds=(0.5, 1.0, 1.9), eval_rollouts=4, eval_steps=200, eval_warmup=50, val_rollouts=2,
        video_speeds=(1.0,)),
    # GPU: the paper's protocol (50 x 500 expert steps per regime, 9 speeds x 20 rollouts x 500 steps).
    "paper": PipelinePreset(
        name="paper", collect_trajectories=50, collect_steps=500, fit_warmup=50, train_preset="paper",
        train_overrides={}, eval_speeds=(0.3, 0.5, 0.7, 1.0, 1.3, 1.6, 1.9, 2.0, 2.1), eval_rollouts=20,
        eval_steps=500, eval_warmup=50, val_rollouts=20, video_speeds=(0.5, 1.3, 1.9)),
}


@dataclasses.dataclass(frozen=True)
class RunConfig:
    """Settings of ``specloco run``.

    Attributes:
      out: the run directory.
      preset: ``smoke`` or ``paper`` (see :data:`PRESETS`).
      settings: ``ga`` and/or ``mg``.
      methods: subset of :data:`ALL_METHODS`, in table order.
      windows: robustness horizons H to train each STL method with (None: the spec set's own H, else 10).
      signal_window: W of the window statistics for the STL methods: ``fixed`` (20), ``tied`` (H + 1 for
        each H: the expert data is collected, fitted and trained with that W) or an integer N.
      seeds: training seeds per method (seeds ``seed`` .. ``seed + seeds − 1``), pooled in evaluation.
      seed: base seed (training seeds, evaluation seed; validation uses ``seed + 1000``).
      specs: method -> source overriding the bundled one: for an STL method a spec-set YAML or a recorded
        LLM JSON, for ``t2r`` a Text2Reward code file (used for every setting of the run).
      train_steps, train_envs: override the preset's training budget / env count.
      speeds, rollouts, eval_steps: override the preset's test protocol.
      video: render videos in the report.
      collect_trajectories, collect_steps: override the preset's expert data size.
      train_command: argv prefix of the training child process (default: this Python running
        ``specloco.pipeline.worker``); it is called with ``train --run-dir D --config C.json [--resume]``.
    """

    out: str
    preset: str = "smoke"
    settings: tuple[str, ...] = ("mg",)
    methods: tuple[str, ...] = ALL_METHODS
    windows: tuple[int, ...] | None = None
    signal_window: str | int = "fixed"
    seeds: int = 1
    seed: int = 0
    specs: Mapping[str, str] = dataclasses.field(default_factory=dict)
    train_steps: int | None = None
    train_envs: int | None = None
    speeds: tuple[float, ...] | None = None
    rollouts: int | None = None
    eval_steps: int | None = None
    video: bool = True
    collect_trajectories: int | None = None
    collect_steps: int | None = None
    train_command: tuple[str, ...] | None = None

    def __post_init__(self) -> None:
        if self.preset not in PRESETS:
            raise PipelineError(f"unknown preset {self.preset!r}; use one of {', '.join(PRESETS)}")
        try:
            resolve_signal_window(self.signal_window, 0)
        except SettingError as err:
            raise PipelineError(f"--signal-window: {err}") from None
        if not self.settings or any(s not in ("ga", "mg") for s in self.settings):
            raise PipelineError(f"--setting must be ga, mg or both, got {','.join(self.settings) or 'nothing'}")
        bad = [m for m in self.methods if m not in ALL_METHODS]
        if bad or not self.methods:
            raise PipelineError(f"unknown method(s) {', '.join(bad) or '(none given)'}; choose from {', '.join(ALL_METHODS)}")
        if len(set(self.methods)) != len(self.methods):
            raise PipelineError(f"--methods lists a method twice: {','.join(self.methods)}")
        if self.windows is not None:
            if not self.windows or any(isinstance(h, bool) or not isinstance(h, int) or h < 1 for h in self.windows):
                raise PipelineError(f"--windows must be integers >= 1, got {list(self.windows)}")
            if len(set(self.windows)) != len(self.windows):
                raise PipelineError(f"--windows lists a value twice: {list(self.windows)}")
        if isinstance(self.seeds, bool) or not isinstance(self.seeds, int) or self.seeds < 1:
            raise PipelineError(f"--seeds must be an integer >= 1, got {self.seeds!r}")
        for m in self.specs:
            if m not in SOURCE_METHODS:
                raise PipelineError(f"--spec {m}=...: only the STL methods ({', '.join(STL_METHODS)}) and t2r take "
                                    "a source")
        if "t2r" in self.specs and not Path(self.specs["t2r"]).is_file():
            raise PipelineError(f"--spec t2r={self.specs['t2r']}: no such file (expected Text2Reward code, .py)")
        for name in ("train_steps", "train_envs", "rollouts", "eval_steps", "collect_trajectories", "collect_steps"):
            v = getattr(self, name)
            if v is not None and (isinstance(v, bool) or not isinstance(v, int) or v < 1):
                raise PipelineError(f"{name} must be an integer >= 1, got {v!r}")

    @property
    def scale(self) -> PipelinePreset:
        p = PRESETS[self.preset]
        return dataclasses.replace(
            p,
            collect_trajectories=self.collect_trajectories or p.collect_trajectories,
            collect_steps=self.collect_steps or p.collect_steps,
            eval_speeds=tuple(self.speeds) if self.speeds else p.eval_speeds,
            eval_rollouts=self.rollouts or p.eval_rollouts,
            eval_steps=self.eval_steps or p.eval_steps,
        )

    def to_dict(self) -> dict[str, Any]:
        d = dataclasses.asdict(self)
        d["scale"] = dataclasses.asdict(self.scale)
        return d


# ------------------------------------------------------------------------------------------
# Stage implementations (tests replace them with fakes to check the orchestration alone)


class Stages:
    """What each stage does; :class:`Runner` decides whether and in which order to run them."""

    def __init__(self, console=None):
        self.console = console

    def import_specs(self, source: str, setting: str, out: Path) -> None:
        """A spec set from a bundled name, a spec-set YAML, or a recorded LLM output (JSON) -> ``out``."""
        from specloco.stl import load_spec_set, save_spec_set

        src = Path(source)
        if src.suffix.lower() == ".json":
            from specloco.llm.importers import import_llm_output, write_import

            result = import_llm_output(src, setting, name=out.stem, metadata={"origin": str(src)})
            yaml_path, _md, _js = write_import(result, out)
            if yaml_path is None:
                raise PipelineError(f"{src}: no predicate of the LLM output could be mapped to a spec")
            return
        ss = load_spec_set(source)
        from specloco.stl import normalize_setting

        if normalize_setting(ss.setting) != setting:
            raise PipelineError(f"spec source {source}: a spec set for setting {ss.setting!r}, not {setting!r}")
        save_spec_set(ss, out)

    def collect(self, setting: str, out: Path, *, trajectories: int, steps: int, seed: int,
                window: int = DEFAULT_SIGNAL_WINDOW) -> None:
        from specloco.data.collect import CollectConfig, collect

        collect(CollectConfig(expert="scripted", setting=setting, trajectories=trajectories, steps=steps, seed=seed,
                              window=window), out, overwrite=True, progress=True)

    def fit(self, spec: Path, data: Path, out: Path, *, horizon: int, warmup: int) -> None:
        from specloco.data.dataset import load_dataset
        from specloco.fitting.thresholds import FitConfig, fit_spec_set
        from specloco.stl import load_spec_set, save_spec_set

        result = fit_spec_set(load_spec_set(spec), load_dataset(data),
                              FitConfig(horizon=horizon, warmup=warmup, skip_unfittable=True))
        save_spec_set(result.spec_set, out)

    def filter(self, fitted: Path, data: Path, out: Path, report: Path, *, horizon: int, warmup: int) -> int:
        """Returns the number of specs kept."""
        from specloco.data.dataset import load_dataset
        from specloco.eval._io import atomic_write_text
        from specloco.fitting.filtering import FilterConfig, filter_spec_set, render_report
        from specloco.stl import load_spec_set, save_spec_set

        ds = load_dataset(data)
        result = filter_spec_set(load_spec_set(fitted), ds, FilterConfig(horizon=horizon, warmup=warmup))
        kept = sum(s.kept for s in result.stats)
        atomic_write_text(report, render_report(result, ds))
        save_spec_set(result.spec_set, out)
        if kept == 0:
            raise PipelineError(f"the filter dropped every spec of {fitted.name} (see {report}); nothing to train with")
        return kept

    def train(self, run_dir: Path, train_config: Mapping[str, Any], *, resume: bool, log: Path,
              command: Sequence[str] | None = None, status: Callable[[str], None] | None = None) -> None:
        """Train (or resume) in a child process; raises PipelineError with the log's tail on failure."""
        log.parent.mkdir(parents=True, exist_ok=True)
        cfg_path = run_dir.parent / f".{run_dir.name}.train-config.json"
        cfg_path.parent.mkdir(parents=True, exist_ok=True)
        cfg_path.write_text(json.dumps(dict(train_config), indent=1), encoding="utf-8")
        argv = list(command or (sys.executable, "-m", "specloco.pipeline.worker"))
        argv += ["train", "--run-dir", str(run_dir), "--config", str(cfg_path)] + (["--resume"] if resume else [])
        env = dict(os.environ)
        with open(log, "a", encoding="utf-8") as fh:
            fh.write(f"\n$ {' '.join(argv)}\n")
            fh.flush()
            proc = subprocess.Popen(argv, stdout=fh, stderr=subprocess.STDOUT, env=env)
            try:
                code = proc.wait()
            except KeyboardInterrupt:
                # Ctrl-C reached the child too (same process group): let it write its final checkpoint.
                try:
                    proc.wait(timeout=120)
                except subprocess.TimeoutExpired:
                    proc.kill()
                raise
            except BaseException:
                proc.terminate()
                try:
                    proc.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    proc.kill()
                raise
        if code != 0:
            why = f"killed by signal {-code}" if code < 0 else f"exit code {code}"
            raise PipelineError(f"training {'(resumed) ' if resume else ''}failed ({why}): {_log_tail(log)} "
                                f"[log: {log}]")

    def evaluate(self, refs: Sequence[str], setting: str, out: Path, *, method: str, speeds: Sequence[float],
                 rollouts: int, steps: int, warmup: int, seed: int, spec_set: Path | None, window: int | None) -> None:
        from specloco.eval import rollout as ro
        from specloco.eval.cli import resolve_actor

        config = ro.EvalConfig(setting=setting, speeds=tuple(speeds), rollouts=rollouts, steps=steps, warmup=warmup,
                               seed=seed, horizon=window)
        env = ro.make_env(setting)  # cached per setting: compiled rollouts are reused across methods
        actors = [resolve_actor(str(r), obs_size=env.observation_size, rollouts=rollouts) for r in refs]
        run = ro.evaluate(actors, config, method=method, spec_set=spec_set, window=window, env=env, progress=True)
        tmp = out.with_name(f".{out.name}.partial")
        if tmp.exists():
            shutil.rmtree(tmp)
        ro.write_eval_dir(run, tmp)
        if out.exists():
            shutil.rmtree(out)
        os.replace(tmp, out)

    def report(self, eval_dirs: Sequence[Path], out: Path, *, ablation: Sequence[Path], runs: Sequence[Path],
               config) -> Path:
        from specloco.eval.report import build_report

        return build_report(eval_dirs, out, runs=runs, ablation=ablation, config=config)


def _log_tail(log: Path, n: int = 3) -> str:
    try:
        lines = [ln.strip() for ln in log.read_text(encoding="utf-8", errors="replace").splitlines() if ln.strip()]
    except OSError:
        return "(no log)"
    lines = [ln for ln in lines if not ln.startswith(("W1", "E1", "I1", "Failed to import", "$ "))]
    tail = " | ".join(lines[-n:]) if lines else "(empty log)"
    return tail[-600:]


# ------------------------------------------------------------------------------------------
# Orchestration


@dataclasses.dataclass
class Outcome:
    """What happened to one stage in this invocation.

    Attributes:
      key: stage key (``<setting>/<stage>/<method>[/H<h>][/s<seed>]``).
      status: ``done`` (ran now), ``cached`` (up to date, not run), ``failed``, ``skipped``.
      seconds: wall time of this invocation's run (0 when cached or skipped).
      reason: why it failed or was skipped.
    """

    key: str
    status: str
    seconds: float = 0.0
    reason: str | None = None

    @property
    def ok(self) -> bool:
        return self.status in ("done", "cached")


class Runner:
    """Runs the stages of one :class:`RunConfig` (see the module docstring)."""

    def __init__(self, config: RunConfig, stages: Stages | None = None, console=None):
        from rich.console import Console

        self.cfg = config
        self.root = Path(config.out).resolve()  # absolute: orbax checkpoints refuse relative paths
        self.console = console or Console(highlight=False, stderr=False)
        self.stages = stages or Stages(self.console)
        self.manifest = Manifest(self.root)
        self.outcomes: dict[str, Outcome] = {}
        self.notes: list[str] = []
        self.t0 = time.monotonic()

    # --- generic stage handling

    def _rel(self, p: Path) -> str:
        return os.path.relpath(p, self.root).replace(os.sep, "/")

    def stage(self, key: str, inputs: Mapping[str, Any], outputs: Sequence[Path], fn: Callable[[bool], Any], *,
              needs: Sequence[str] = (), label: str | None = None) -> Outcome:
        """Run ``fn(same_inputs)`` unless the stage is up to date; record the outcome.

        ``same_inputs`` tells ``fn`` whether a previous, unfinished attempt had the same inputs (so its
        partial outputs, e.g. training checkpoints, may be continued).
        """
        for n in needs:
            up = self.outcomes.get(n)
            if up is None or not up.ok:
                why = "not run" if up is None else f"{up.status}: {up.reason}" if up.reason else up.status
                out = Outcome(key, "skipped", reason=f"needs {n} ({why})")
                self.manifest.record(key, status="skipped", reason=out.reason)
                self.outcomes[key] = out
                self._say(out, label)
                return out
        full = dict(inputs, _stage=key.split("/")[1] if "/" in key else key)
        h = hash_inputs(full)
        if self.manifest.up_to_date(key, h):
            out = Outcome(key, "cached")
            self.outcomes[key] = out
            self._say(out, label)
            return out
        prev = self.manifest.get(key) or {}
        same = prev.get("inputs") == h
        self.manifest.record(key, inputs=h, status="running", reason=None, started_at=time.time())
        self.console.print(f"[bold]→[/bold] {label or key} ...")
        t = time.monotonic()
        try:
            fn(same)
        except KeyboardInterrupt:
            self.manifest.record(key, status="interrupted", seconds=round(time.monotonic() - t, 1))
            raise
        except Exception as err:  # noqa: BLE001 - one method's failure must not stop the others
            secs = time.monotonic() - t
            if isinstance(err, SpeclocoError):
                reason = str(err)
            else:
                reason = f"{type(err).__name__}: {err}"
                self._write_traceback(key)
            out = Outcome(key, "failed", secs, reason)
            self.manifest.record(key, status="failed", reason=reason, seconds=round(secs, 1))
            self.outcomes[key] = out
            self._say(out, label)
            return out
        secs = time.monotonic() - t
        self.manifest.record(key, status="done", outputs=self.manifest.output_hashes(outputs), seconds=round(secs, 1),
                             reason=None)
        out = Outcome(key, "done", secs)
        self.outcomes[key] = out
        self._say(out, label)
        return out

    def skip(self, key: str, reason: str, label: str | None = None) -> Outcome:
        out = Outcome(key, "skipped", reason=reason)
        self.manifest.record(key, status="skipped", reason=reason)
        self.outcomes[key] = out
        self._say(out, label)
        return out

    def _write_traceback(self, key: str) -> None:
        log = self.root / "logs" / (key.replace("/", "_") + ".traceback.txt")
        log.parent.mkdir(parents=True, exist_ok=True)
        log.write_text(traceback.format_exc(), encoding="utf-8")

    def _say(self, out: Outcome, label: str | None) -> None:
        name = label or out.key
        el = f"[dim]{time.monotonic() - self.t0:7.1f}s[/dim]"
        if out.status == "done":
            self.console.print(f"{el} [green]✓[/green] {name} ({out.seconds:.1f} s)")
        elif out.status == "cached":
            self.console.print(f"{el} [cyan]=[/cyan] {name} (up to date)")
        elif out.status == "failed":
            self.console.print(f"{el} [red]✗[/red] {name}: {out.reason}")
        else:
            self.console.print(f"{el} [yellow]-[/yellow] {name} skipped: {out.reason}")

    # --- the experiment

    def run(self) -> tuple[Path | None, list[Outcome]]:
        """Run everything; returns (report.md or None, outcomes)."""
        self.root.mkdir(parents=True, exist_ok=True)
        from specloco.eval._io import atomic_write_text

        atomic_write_text(self.root / "pipeline.json", json.dumps(self.cfg.to_dict(), indent=1, default=str) + "\n")
        main_evals: list[Path] = []
        ablation: list[Path] = []
        runs: list[Path] = []
        for s in self.cfg.settings:
            m_evals, abl, rs = self._setting(s)
            main_evals += m_evals
            ablation += abl
            runs += rs
        report = self._report(main_evals, ablation, runs)
        self._write_summary()
        return report, list(self.outcomes.values())

    def _collect(self, s: str, window: int) -> tuple[Path, str]:
        """The expert data of setting ``s`` with signal window ``window`` (collected once): (folder, stage key)."""
        cfg, sc = self.cfg, self.cfg.scale
        default = window == DEFAULT_SIGNAL_WINDOW
        data = self.root / s / ("data" if default else f"data-W{window}")
        key = f"{s}/collect" + ("" if default else f"/W{window}")
        if key not in self.outcomes:
            from specloco.experts import scripted

            inputs = {"setting": s, "trajectories": sc.collect_trajectories, "steps": sc.collect_steps,
                      "seed": cfg.seed, "expert": "scripted", "expert_params": content_hash(scripted.PARAMS_PATH),
                      "version": _version()}
            if not default:
                inputs["signal_window"] = window
            self.stage(key, inputs, [data], lambda same: self.stages.collect(
                s, data, trajectories=sc.collect_trajectories, steps=sc.collect_steps, seed=cfg.seed, window=window),
                label=f"{s}: collect expert data ({sc.collect_trajectories} x {sc.collect_steps} steps per regime"
                      + ("" if default else f", signal window {window}") + ")")
        return data, key

    def _setting(self, s: str) -> tuple[list[Path], list[Path], list[Path]]:
        cfg = self.cfg
        main_evals, ablation, runs = [], [], []
        for m in cfg.methods:
            name = display_name(m, s, supplied=m in cfg.specs)
            try:
                ev, abl, rs = self._method(s, m, name)
            except KeyboardInterrupt:
                raise
            except Exception as err:  # noqa: BLE001 - a bug in one method's chain must not stop the others
                reason = str(err) if isinstance(err, SpeclocoError) else f"{type(err).__name__}: {err}"
                self._write_traceback(f"{s}/{m}")
                self.skip(f"{s}/{m}", f"failed while planning: {reason}", label=name)
                ev, abl, rs = None, [], []
            if ev is not None:
                main_evals.append(ev)
            ablation += abl
            runs += rs
        return main_evals, ablation, runs

    def _method(self, s: str, m: str, name: str):
        """Run one method's chain; returns (main eval dir or None, ablation eval dirs, training run dirs)."""
        cfg, sc = self.cfg, self.cfg.scale
        base = self.root / s
        if m == "oracle":
            out = base / "eval" / "oracle"
            o = self.stage(f"{s}/eval/oracle",
                           self._eval_inputs(s, name, ["oracle"], sc.eval_rollouts, cfg.seed, None, None), [out],
                           lambda same: self.stages.evaluate(
                               ["oracle"], s, out, method=name, speeds=sc.eval_speeds, rollouts=sc.eval_rollouts,
                               steps=sc.eval_steps, warmup=sc.eval_warmup, seed=cfg.seed, spec_set=None, window=None),
                           label=f"{name}: evaluate")
            return (out if o.ok else None), [], []

        # --- the reward (and, for STL methods, specs -> fit -> filter per H)
        rewards: dict[int | None, tuple[str, Mapping[str, Any], list[str], Path | None]] = {}
        reward_code: dict[str, Any] | None = None  # provenance of t2r code, kept with each training stage
        if m == "heuristic":
            rewards[None] = ("heuristic", {"reward": "heuristic"}, [], None)
        elif m == "t2r":
            given = cfg.specs.get(m)
            if given is None:
                import specloco.rewards as _rewards

                code = Path(_rewards.__file__).parent / "examples" / f"t2r_example_{s}.py"
                if not code.is_file():
                    self.skip(f"{s}/train/{m}", f"no Text2Reward code for setting {s} ({code} is missing)", label=name)
                    return None, [], []
                given = str(code)
                self.notes.append(f"{name}: the bundled example code `rewards/examples/{code.name}` was written by "
                                  "the specloco developers, not generated by an LLM; pass generated code "
                                  "(`specloco generate-reward`) with `--spec t2r=FILE`")
            else:
                code = Path(given).resolve()
                self.notes.append(f"{name}: reward code `{given}` given with `--spec t2r`")
            sha = content_hash(code)
            reward_code = {"path": given, "sha256": sha,
                           "origin": "supplied" if m in cfg.specs else "bundled hand-written stand-in"}
            rewards[None] = (f"code:{code}", {"reward": "code", "code": sha}, [], None)
        else:
            spec_yaml = base / "specs" / f"{m}.yaml"
            src = cfg.specs.get(m) or (BUNDLED_SPECS[m].format(s=s) if m in BUNDLED_SPECS else None)
            if src is None:
                self.skip(f"{s}/specs/{m}", "no recorded Qwen output is bundled and no LLM server is configured; "
                          "generate one with `specloco generate --provider dashscope|vllm|ollama --model ...` and "
                          f"pass it with --spec {m}=FILE", label=f"{name}: specs")
                return None, [], []
            src_hash = _source_hash(src)
            imp_key = f"{s}/specs/{m}"
            o = self.stage(imp_key, {"source": src if src_hash is None else Path(src).name, "source_hash": src_hash,
                                     "setting": s, "version": _version()},
                           [spec_yaml], lambda same: self.stages.import_specs(src, s, spec_yaml),
                           label=f"{name}: import specs from {src}")
            if not o.ok:
                return None, [], []
            windows = list(cfg.windows) if cfg.windows else [_spec_horizon(spec_yaml)]
            for h in windows:
                data, collect_key = self._collect(s, resolve_signal_window(cfg.signal_window, h))
                fitted = base / "specs" / f"{m}.H{h}.fitted.yaml"
                filtered = base / "specs" / f"{m}.H{h}.filtered.yaml"
                report = base / "specs" / f"{m}.H{h}.filtered.md"
                fk, flk = f"{s}/fit/{m}/H{h}", f"{s}/filter/{m}/H{h}"
                self.stage(fk, {"spec": content_hash(spec_yaml), "data": content_hash(data), "horizon": h,
                                "warmup": sc.fit_warmup, "version": _version()}, [fitted],
                           lambda same, f=fitted, h=h: self.stages.fit(spec_yaml, data, f, horizon=h, warmup=sc.fit_warmup),
                           needs=[imp_key, collect_key], label=f"{name}: fit thresholds (H={h})")
                self.stage(flk, {"fitted": content_hash(fitted), "data": content_hash(data), "horizon": h,
                                 "warmup": sc.fit_warmup, "version": _version()}, [filtered, report],
                           lambda same, f=fitted, o2=filtered, r=report, h=h: self.stages.filter(
                               f, data, o2, r, horizon=h, warmup=sc.fit_warmup),
                           needs=[fk], label=f"{name}: expert-consistency filter (H={h})")
                rewards[h] = (f"stl:{filtered}", {"reward": "stl", "spec": content_hash(filtered)}, [flk], filtered)

        # --- train per (H, seed), evaluate per H
        evals: dict[int | None, Path] = {}
        vals: dict[int | None, Path] = {}
        all_runs: list[Path] = []
        multi = len(rewards) > 1
        for h, (ref, rinputs, needs, spec_set) in rewards.items():
            tag = m if h is None else f"{m}-H{h}"
            run_dirs, train_keys = [], []
            for k in range(cfg.seeds):
                seed = cfg.seed + k
                rd = base / "train" / f"{tag}-s{seed}"
                key = f"{s}/train/{m}" + ("" if h is None else f"/H{h}") + f"/s{seed}"
                tcfg = self._train_config(ref, s, seed, h)
                inputs = {**rinputs, "train": {k2: v for k2, v in tcfg.items() if k2 != "reward"}, "version": _version()}
                self.stage(key, inputs, [rundir.policy_path(rd)],
                           lambda same, rd=rd, tcfg=tcfg, key=key: self._train(rd, tcfg, same, key),
                           needs=needs, label=f"{name}{'' if h is None else f' (H={h})'}: train seed {seed} "
                                             f"({tcfg['num_timesteps']} steps)")
                if reward_code is not None:
                    self.manifest.record(key, reward_code=reward_code)
                run_dirs.append(rd)
                train_keys.append(key)
                all_runs.append(rd)
            ok_runs = [rd for rd, key in zip(run_dirs, train_keys) if self.outcomes[key].ok]
            hsfx = "" if h is None else f"/H{h}"
            if not ok_runs:
                bad = self.outcomes[train_keys[0]]
                for kind in (("val", "eval") if multi else ("eval",)):
                    self.skip(f"{s}/{kind}/{m}{hsfx}", f"needs {bad.key} ({bad.status}: {bad.reason})",
                              label=f"{name}{'' if h is None else f' (H={h})'}: {kind}")
                continue
            if len(ok_runs) < len(run_dirs):
                self.notes.append(f"{name}{'' if h is None else f' (H={h})'}: {len(run_dirs) - len(ok_runs)} of "
                                  f"{len(run_dirs)} training seeds failed; evaluated the others")
            okeys = [key for key in train_keys if self.outcomes[key].ok]
            if multi:
                vd = base / "val" / tag
                vk = f"{s}/val/{m}{hsfx}"
                self.stage(vk, self._eval_inputs(s, name, ok_runs, sc.val_rollouts, cfg.seed + VALIDATION_SEED_OFFSET,
                                                 spec_set, h), [vd],
                           lambda same, vd=vd, ok_runs=ok_runs, h=h, spec_set=spec_set: self.stages.evaluate(
                               ok_runs, s, vd, method=name, speeds=sc.eval_speeds, rollouts=sc.val_rollouts,
                               steps=sc.eval_steps, warmup=sc.eval_warmup, seed=cfg.seed + VALIDATION_SEED_OFFSET,
                               spec_set=spec_set, window=h),
                           needs=okeys, label=f"{name} (H={h}): validation evaluation")
                if self.outcomes[vk].ok:
                    vals[h] = vd
            ed = base / "eval" / tag
            ek = f"{s}/eval/{m}{hsfx}"
            self.stage(ek, self._eval_inputs(s, name, ok_runs, sc.eval_rollouts, cfg.seed, spec_set, h), [ed],
                       lambda same, ed=ed, ok_runs=ok_runs, h=h, spec_set=spec_set: self.stages.evaluate(
                           ok_runs, s, ed, method=name, speeds=sc.eval_speeds, rollouts=sc.eval_rollouts,
                           steps=sc.eval_steps, warmup=sc.eval_warmup, seed=cfg.seed, spec_set=spec_set, window=h),
                       needs=okeys, label=f"{name}{'' if h is None else f' (H={h})'}: evaluate")
            if self.outcomes[ek].ok:
                evals[h] = ed
        if not evals:
            return None, [], all_runs
        if not multi:
            return next(iter(evals.values())), [], all_runs
        chosen = self._select(s, m, name, vals)
        main = evals.get(chosen) if chosen is not None else None
        if main is None:
            self.notes.append(f"{name}: no validation result to choose H from; the main table omits it "
                              "(see the window table)")
        return main, list(evals.values()), all_runs

    def _train_config(self, reward: str, setting: str, seed: int, horizon: int | None) -> dict[str, Any]:
        from specloco.train import config as tconfig
        from specloco.train import preset

        sc = self.cfg.scale
        over = dict(sc.train_overrides)
        if self.cfg.train_steps:
            over["num_timesteps"] = self.cfg.train_steps
            if "eval_every" in over:
                over["eval_every"] = max(1, min(int(over["eval_every"]), self.cfg.train_steps))
        if self.cfg.train_envs:
            over["num_envs"] = self.cfg.train_envs
        if horizon is not None:  # STL methods: window statistics follow --signal-window (fit data matches)
            over["signal_window"] = self.cfg.signal_window
        cfg = preset(sc.train_preset, reward=reward, setting=setting, seed=seed, horizon=horizon, **over)
        return tconfig.to_dict(cfg)

    def _train(self, run_dir: Path, tcfg: Mapping[str, Any], same_inputs: bool, key: str) -> None:
        log = self.root / "logs" / (key.replace("/", "_") + ".log")
        try:
            state = rundir.read_run_state(run_dir)
        except rundir.RunDirError:
            state = None
        if same_inputs and state and state.get("status") == "complete" and rundir.policy_path(run_dir).is_file() \
                and int(state.get("steps", 0)) >= int(tcfg["num_timesteps"]):
            return  # finished before the previous invocation could record it
        checkpoints = rundir.list_checkpoints(run_dir)
        if same_inputs and checkpoints and state is not None:
            step = checkpoints[-1].step
            self.manifest.record(key, resumed_from=step)  # kept with the stage, so the report can say so
            self.stages.train(run_dir, tcfg, resume=True, log=log, command=self.cfg.train_command)
            return
        self.manifest.record(key, resumed_from=None)
        if run_dir.exists():
            shutil.rmtree(run_dir)
        self.stages.train(run_dir, tcfg, resume=False, log=log, command=self.cfg.train_command)

    def _eval_inputs(self, s: str, name: str, refs, rollouts: int, seed: int, spec_set: Path | None,
                     h: int | None) -> dict:
        sc = self.cfg.scale
        pol = []
        for r in refs:
            if isinstance(r, Path):
                pol.append(content_hash(rundir.policy_path(r)))
            else:
                from specloco.experts import scripted

                pol.append({"oracle": content_hash(scripted.PARAMS_PATH)})
        # the display name is written into metrics.json, so a relabelled method is evaluated again
        return {"setting": s, "method": name, "policies": pol, "speeds": list(sc.eval_speeds), "rollouts": rollouts,
                "steps": sc.eval_steps, "warmup": sc.eval_warmup, "seed": seed, "window": h,
                "spec_set": content_hash(spec_set) if spec_set else None, "version": _version()}

    def _select(self, s: str, m: str, name: str, vals: Mapping[int | None, Path]) -> int | None:
        """The H with the best validation score (see the module docstring); writes selection/<m>.json."""
        from specloco.eval.metrics import EvalResult

        scores = {}
        for h, d in vals.items():
            try:
                a = EvalResult.read_json(d / "metrics.json").averaged()
            except SpeclocoError as err:
                self.notes.append(f"{name} (H={h}): validation result unreadable: {err}")
                continue
            cot = a["cot"] if math.isfinite(a["cot"]) else math.inf
            scores[h] = {"success_rate": a["success_rate"], "survival_rate": a["survival_rate"], "cot": a["cot"],
                         "_key": (-a["success_rate"], -a["survival_rate"], cot, h)}
        if not scores:
            return None
        best = min(scores, key=lambda h: scores[h]["_key"])
        doc = {"method": m, "setting": s, "chosen_window": best,
               "criterion": "max mean success over speeds on validation seeds; ties: max survival, min CoT, "
                            "smaller H",
               "validation_seed": self.cfg.seed + VALIDATION_SEED_OFFSET,
               "scores": {str(h): {k: v for k, v in sc.items() if not k.startswith("_")} for h, sc in scores.items()}}
        from specloco.eval._io import atomic_write_text

        atomic_write_text(self.root / s / "selection" / f"{m}.json", json.dumps(doc, indent=1, allow_nan=True) + "\n")
        pretty = ", ".join(f"H={h}: success {100 * sc['success_rate']:.0f}%, survival {100 * sc['survival_rate']:.0f}%"
                           for h, sc in scores.items())
        self.notes.append(f"{name}: H = {best} chosen on validation seeds ({pretty})")
        return best

    def _report(self, main: list[Path], ablation: list[Path], runs: list[Path]) -> Path | None:
        from specloco.eval.report import ReportConfig

        sc = self.cfg.scale
        out = self.root / "report"
        existing_runs = [r for r in runs if (r / rundir.METRICS_FILE).is_file()]
        sw = self.cfg.signal_window
        notes = list(self.notes) + [
            "Signal windows of the STL methods: " + (
                f"fixed, W = {DEFAULT_SIGNAL_WINDOW} steps" if sw == "fixed" else
                "tied to the robustness horizon, W = H + 1 (expert data collected with each W)" if sw == "tied" else
                f"W = {sw} steps") + " (window statistics: duty factor, flight share, sync errors)"]
        for o in self.outcomes.values():
            rec = self.manifest.get(o.key) or {}
            if o.ok and rec.get("resumed_from") is not None:
                notes.append(f"`{o.key}`: interrupted, then resumed from the checkpoint at step {rec['resumed_from']}")
        for o in self.outcomes.values():
            if o.status in ("failed", "skipped"):
                notes.append(f"`{o.key}` {o.status}: {o.reason}")
        if not main and not ablation:
            self.console.print("[red]no evaluation succeeded; no report[/red]")
            return None
        preset_note = (f"Produced by `specloco run --preset {sc.name}`" + (
            f" (smoke scale: {self._train_config('heuristic', 'mg', 0, None)['num_timesteps']} training steps, "
            f"{sc.eval_rollouts} rollouts × {sc.eval_steps} steps per speed). Smoke-scale numbers check that the "
            "pipeline runs; they are not the paper's results." if sc.name == "smoke" else "."))
        rcfg = ReportConfig(title=f"specloco run: {self.root.name}", gait_speeds=tuple(sc.eval_speeds),
                            video_speeds=tuple(sc.video_speeds), video=self.cfg.video, notes=tuple(notes),
                            preset_note=preset_note)
        inputs = {"main": [content_hash(p) for p in main], "ablation": [content_hash(p) for p in ablation],
                  "runs": [content_hash(r / rundir.METRICS_FILE) for r in existing_runs], "notes": notes,
                  "video": self.cfg.video, "version": _version()}
        result: dict[str, Path] = {}

        def go(same):
            result["path"] = self.stages.report(main, out, ablation=ablation, runs=existing_runs, config=rcfg)

        o = self.stage("report", inputs, [out / "report.md"], go, label="report")
        if not o.ok:
            return None
        return result.get("path", out / "report.md")

    def _write_summary(self) -> None:
        from specloco.eval._io import atomic_write_text

        lines = ["| stage | status | seconds | reason |", "|:---|:---|---:|:---|"]
        for o in self.outcomes.values():
            reason = (o.reason or "").replace("|", "\\|")
            lines.append(f"| `{o.key}` | {o.status} | {o.seconds:.1f} | {reason} |")
        total = time.monotonic() - self.t0
        lines.append(f"\nTotal wall time of this invocation: {total:.1f} s\n")
        atomic_write_text(self.root / "stages.md", "\n".join(lines))


def _version() -> str:
    from specloco import __version__

    return __version__


def _source_hash(src: str) -> str | None:
    """Content hash of a spec source: a file's hash, a bundled name's file hash."""
    p = Path(src)
    if p.is_file():
        return content_hash(p)
    try:
        from specloco.stl import resolve_spec_set_path

        return content_hash(resolve_spec_set_path(src))
    except SpeclocoError:
        return None


def _spec_horizon(path: Path) -> int:
    from specloco.stl import load_spec_set

    try:
        h = load_spec_set(path).horizon
    except SpeclocoError:
        return DEFAULT_HORIZON
    return int(h) if h is not None else DEFAULT_HORIZON


def run_pipeline(config: RunConfig, *, stages: Stages | None = None, console=None) -> tuple[Path | None, list[Outcome]]:
    """Run (or resume) an experiment; see :class:`Runner`."""
    return Runner(config, stages=stages, console=console).run()
