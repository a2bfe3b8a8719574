"""``specloco run``: one command for a whole experiment, resumable stage by stage.

Per setting (``ga``, ``mg``) and method, the chain is::

    specs (import)  ->  collect (scripted expert)  ->  fit (per H)  ->  filter (per H)
        ->  train (per H and seed, in a child process)  ->  evaluate (seeds pooled)  ->  report

Methods: ``heuristic`` (hand-written reward), ``human`` (bundled human spec set), ``gpt55`` (the
paper's recorded GPT-5.5 output, bundled as ``paper-gpt55-<setting>``), ``qwen`` (the paper's recorded
Qwen 3.6 gait-aware output, bundled as ``paper-qwen36-mg``; skipped for ``ga``, where none is recorded,
unless ``--spec qwen=FILE`` gives one), ``t2r`` (Text2Reward code given with ``--spec
t2r=FILE``, e.g. from ``specloco generate-reward``; without one, the bundled example code, which we wrote by
hand and which is labelled "T2R-<S> (hand-written stand-in)"), ``oracle`` (expert-switching oracle with
the scripted experts; not trained), ``distilled`` (the policy bundled in ``experts/distilled/<setting>/``,
distilled from the scripted expert by ``specloco distill``; not trained in the run; skipped for a
setting with none bundled).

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
import shutil
import time
import traceback
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from rich.console import Console

import specloco.rewards
from specloco import __version__
from specloco._io import atomic_write_text
from specloco.errors import SpeclocoError
from specloco.eval.metrics import EvalResult
from specloco.eval.report import ReportConfig
from specloco.experts.reference import distilled_policy
from specloco.experts.scripted import PARAMS_PATH
from specloco.pipeline.config import (  # noqa: F401  (ALL_METHODS, PRESETS, PipelineError: the CLI's names here)
    ALL_METHODS, FINE_TUNE_OVERRIDES, INIT_DISTILLED, PRESETS, VALIDATION_SEED_OFFSET, PipelineError, RunConfig,
    bundled_spec_name, display_name,
)
from specloco.pipeline.manifest import Manifest, content_hash, hash_inputs
from specloco.pipeline.stages import Stages
from specloco.stl import load_spec_set, resolve_spec_set_path
from specloco.train import config as train_config
from specloco.train import preset, rundir
from specloco.vocab import DEFAULT_HORIZON, DEFAULT_SIGNAL_WINDOW, resolve_signal_window

ORACLE = "oracle"
"""The oracle's method name and actor reference (:mod:`specloco.experts.reference`)."""
DISTILLED = "distilled"
"""The distilled policy's method name; its actor reference is ``distilled:<setting>`` (the bundled policy)."""
T2R_EXAMPLES: Path = Path(specloco.rewards.__file__).parent / "examples"
"""The bundled Text2Reward code per setting, ``t2r_example_<setting>.py`` (written by hand)."""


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
        self.cfg = config
        self.root = Path(config.out).resolve()  # absolute: orbax checkpoints refuse relative paths
        self.console = console or Console(highlight=False, stderr=False)
        self.stages = stages or Stages(self.console)
        self.manifest = Manifest(self.root)
        self.outcomes: dict[str, Outcome] = {}
        self.notes: list[str] = []
        self.t0 = time.monotonic()

    # --- generic stage handling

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
            inputs = {"setting": s, "trajectories": sc.collect_trajectories, "steps": sc.collect_steps,
                      "seed": cfg.seed, "expert": "scripted", "expert_params": content_hash(PARAMS_PATH),
                      "version": __version__}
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
            name = display_name(m, s, supplied=m in cfg.specs, init=cfg.init)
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
        if m == ORACLE:
            out = base / "eval" / "oracle"
            o = self._evaluate(f"{s}/eval/oracle", out, s, name, [ORACLE], rollouts=sc.eval_rollouts, seed=cfg.seed,
                               spec_set=None, window=None, label=f"{name}: evaluate")
            return (out if o.ok else None), [], []
        if m == DISTILLED:
            ref = f"{DISTILLED}:{s}"
            try:
                folder = distilled_policy(s)
            except SpeclocoError as err:
                self.skip(f"{s}/eval/{m}", str(err), label=name)
                return None, [], []
            self.notes.append(f"{name}: the policy bundled in `experts/distilled/{s}/`, made by "
                              f"`{json.loads((folder / 'provenance.json').read_text())['command']}` "
                              "(DAgger from the scripted expert), not trained in this run")
            out = base / "eval" / m
            o = self._evaluate(f"{s}/eval/{m}", out, s, name, [ref], rollouts=sc.eval_rollouts, seed=cfg.seed,
                               spec_set=None, window=None, label=f"{name}: evaluate")
            return (out if o.ok else None), [], []

        # --- the reward (and, for STL methods, specs -> fit -> filter per H)
        rewards: dict[int | None, tuple[str, Mapping[str, Any], list[str], Path | None]] = {}
        reward_code: dict[str, Any] | None = None  # provenance of t2r code, kept with each training stage
        if m == "heuristic":
            rewards[None] = ("heuristic", {"reward": "heuristic"}, [], None)
        elif m == "t2r":
            given = cfg.specs.get(m)
            if given is None:
                code = T2R_EXAMPLES / f"t2r_example_{s}.py"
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
            src = cfg.specs.get(m)
            if src is None:
                try:
                    src = bundled_spec_name(m, s)
                except PipelineError as err:
                    self.skip(f"{s}/specs/{m}", str(err), label=f"{name}: specs")
                    return None, [], []
            src_hash = _source_hash(src)
            imp_key = f"{s}/specs/{m}"
            o = self.stage(imp_key, {"source": src if src_hash is None else Path(src).name, "source_hash": src_hash,
                                     "setting": s, "version": __version__},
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
                                "warmup": sc.fit_warmup, "version": __version__}, [fitted],
                           lambda same, f=fitted, h=h: self.stages.fit(spec_yaml, data, f, horizon=h, warmup=sc.fit_warmup),
                           needs=[imp_key, collect_key], label=f"{name}: fit thresholds (H={h})")
                self.stage(flk, {"fitted": content_hash(fitted), "data": content_hash(data), "horizon": h,
                                 "warmup": sc.fit_warmup, "version": __version__}, [filtered, report],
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
                inputs = {**rinputs, "train": {k2: v for k2, v in tcfg.items() if k2 != "reward"}, "version": __version__}
                if tcfg.get("init"):  # a re-made starting policy retrains the method
                    inputs["init_policy"] = content_hash(rundir.policy_path(tcfg["init"]))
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
                self._evaluate(vk, vd, s, name, ok_runs, rollouts=sc.val_rollouts,
                               seed=cfg.seed + VALIDATION_SEED_OFFSET, spec_set=spec_set, window=h, needs=okeys,
                               label=f"{name} (H={h}): validation evaluation")
                if self.outcomes[vk].ok:
                    vals[h] = vd
            ed = base / "eval" / tag
            ek = f"{s}/eval/{m}{hsfx}"
            self._evaluate(ek, ed, s, name, ok_runs, rollouts=sc.eval_rollouts, seed=cfg.seed, spec_set=spec_set,
                           window=h, needs=okeys, label=f"{name}{'' if h is None else f' (H={h})'}: evaluate")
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
        if self.cfg.init is not None:
            init = distilled_policy(setting) if self.cfg.init == INIT_DISTILLED else Path(self.cfg.init)
            over["init"] = str(init.resolve())
            over.update(FINE_TUNE_OVERRIDES)
        cfg = preset(sc.train_preset, reward=reward, setting=setting, seed=seed, horizon=horizon, **over)
        return train_config.to_dict(cfg)

    def _train(self, run_dir: Path, tcfg: Mapping[str, Any], same_inputs: bool, key: str) -> None:
        log = self.root / "logs" / (key.replace("/", "_") + ".log")
        try:
            state = rundir.read_run_state(run_dir)
        except rundir.RunDirError:
            state = None
        if same_inputs and state and state.get("status") == "complete" and rundir.policy_path(run_dir).is_file() \
                and int(state.get("steps", 0)) >= int(tcfg["num_timesteps"]):
            return  # finished before the previous invocation could record it
        latest = rundir.latest_checkpoint(run_dir, required=False)
        if same_inputs and latest is not None and state is not None:
            self.manifest.record(key, resumed_from=latest.step)  # kept with the stage, so the report can say so
            self.stages.train(run_dir, tcfg, resume=True, log=log, command=self.cfg.train_command)
            return
        self.manifest.record(key, resumed_from=None)
        if run_dir.exists():
            shutil.rmtree(run_dir)
        self.stages.train(run_dir, tcfg, resume=False, log=log, command=self.cfg.train_command)

    def _evaluate(self, key: str, out: Path, s: str, name: str, controllers: Sequence[Path | str], *, rollouts: int,
                  seed: int, spec_set: Path | None, window: int | None, needs: Sequence[str] = (),
                  label: str) -> Outcome:
        """The evaluation stage ``key`` of ``controllers`` (training run directories, pooled, or
        :data:`ORACLE`) into ``out``."""
        sc = self.cfg.scale
        refs = [c if _is_reference(c) else f"policy:{c}" for c in controllers]
        return self.stage(key, self._eval_inputs(s, name, controllers, rollouts, seed, spec_set, window), [out],
                          lambda same: self.stages.evaluate(
                              refs, s, out, method=name, speeds=sc.eval_speeds, rollouts=rollouts, steps=sc.eval_steps,
                              warmup=sc.eval_warmup, seed=seed, spec_set=spec_set, window=window),
                          needs=needs, label=label)

    def _eval_inputs(self, s: str, name: str, controllers: Sequence[Path | str], rollouts: int, seed: int,
                     spec_set: Path | None, h: int | None) -> dict:
        sc = self.cfg.scale
        pol = [{"oracle": content_hash(PARAMS_PATH)} if c == ORACLE
               else {"distilled": content_hash(rundir.policy_path(distilled_policy(s)))} if _is_reference(c)
               else content_hash(rundir.policy_path(c)) for c in controllers]
        # the display name is written into metrics.json, so a relabelled method is evaluated again
        return {"setting": s, "method": name, "policies": pol, "speeds": list(sc.eval_speeds), "rollouts": rollouts,
                "steps": sc.eval_steps, "warmup": sc.eval_warmup, "seed": seed, "window": h,
                "spec_set": content_hash(spec_set) if spec_set else None, "version": __version__}

    def _select(self, s: str, m: str, name: str, vals: Mapping[int | None, Path]) -> int | None:
        """The H with the best validation score (see the module docstring); writes selection/<m>.json."""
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
        atomic_write_text(self.root / s / "selection" / f"{m}.json", json.dumps(doc, indent=1, allow_nan=True) + "\n")
        pretty = ", ".join(f"H={h}: success {100 * sc['success_rate']:.0f}%, survival {100 * sc['survival_rate']:.0f}%"
                           for h, sc in scores.items())
        self.notes.append(f"{name}: H = {best} chosen on validation seeds ({pretty})")
        return best

    def _report(self, main: list[Path], ablation: list[Path], runs: list[Path]) -> Path | None:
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
                  "video": self.cfg.video, "version": __version__}
        result: dict[str, Path] = {}

        def go(same):
            result["path"] = self.stages.report(main, out, ablation=ablation, runs=existing_runs, config=rcfg)

        o = self.stage("report", inputs, [out / "report.md"], go, label="report")
        if not o.ok:
            return None
        return result.get("path", out / "report.md")

    def _write_summary(self) -> None:
        lines = ["| stage | status | seconds | reason |", "|:---|:---|---:|:---|"]
        for o in self.outcomes.values():
            reason = (o.reason or "").replace("|", "\\|")
            lines.append(f"| `{o.key}` | {o.status} | {o.seconds:.1f} | {reason} |")
        total = time.monotonic() - self.t0
        lines.append(f"\nTotal wall time of this invocation: {total:.1f} s\n")
        atomic_write_text(self.root / "stages.md", "\n".join(lines))


def _source_hash(src: str) -> str | None:
    """Content hash of a spec source: a file's hash, a bundled name's file hash."""
    p = Path(src)
    if p.is_file():
        return content_hash(p)
    try:
        return content_hash(resolve_spec_set_path(src))
    except SpeclocoError:
        return None


def _spec_horizon(path: Path) -> int:
    try:
        h = load_spec_set(path).horizon
    except SpeclocoError:
        return DEFAULT_HORIZON
    return int(h) if h is not None else DEFAULT_HORIZON


def run_pipeline(config: RunConfig, *, stages: Stages | None = None, console=None) -> tuple[Path | None, list[Outcome]]:
    """Run (or resume) an experiment; see :class:`Runner`."""
    return Runner(config, stages=stages, console=console).run()


def _is_reference(controller: Path | str) -> bool:
    """Whether an evaluated controller is an actor reference (the oracle, a bundled policy), not a run."""
    return isinstance(controller, str) and (controller == ORACLE or controller.startswith(DISTILLED + ":"))
