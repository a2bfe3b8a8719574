"""What each stage of ``specloco run`` does (:class:`Stages`); :class:`specloco.pipeline.run.Runner`
decides whether and in which order the stages run, and tests replace them with fakes to check the
orchestration alone. Training runs in a child process (:mod:`specloco.pipeline.worker`).
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from specloco.data.collect import CollectConfig, collect
from specloco.data.dataset import load_dataset
from specloco.eval import rollout as ro
from specloco.eval.report import ReportConfig, build_report
from specloco.experts.reference import resolve_actor
from specloco.fitting.filter_report import write_report
from specloco.fitting.filtering import FilterConfig, filter_spec_set, render_report
from specloco.fitting.thresholds import FitConfig, fit_spec_set
from specloco.llm.importers import import_llm_output, write_import
from specloco.pipeline.config import PipelineError
from specloco.stl import load_spec_set, save_spec_set
from specloco.vocab import DEFAULT_SIGNAL_WINDOW


def _relative(path: Path, start: Path) -> str:
    """``path`` as the files in ``start`` name it: relative, so no machine path lands in a run folder."""
    return Path(os.path.relpath(Path(path).resolve(), Path(start).resolve())).as_posix()


class Stages:
    """What each stage does (see the module docstring)."""

    def __init__(self, console=None):
        self.console = console

    def __getstate__(self) -> dict[str, Any]:
        # Ray ships this object to its workers; a terminal console does not travel (nor is it used there)
        return {**self.__dict__, "console": None}

    def import_specs(self, source: str, setting: str, out: Path) -> None:
        """A spec set from a bundled name, a spec-set YAML, or a recorded LLM output (JSON) -> ``out``."""
        src = Path(source)
        if src.suffix.lower() == ".json":
            result = import_llm_output(src, setting, name=out.stem, metadata={"origin": str(src)})
            yaml_path, _md, _js = write_import(result, out)
            if yaml_path is None:
                raise PipelineError(f"{src}: no predicate of the LLM output could be mapped to a spec")
            return
        ss = load_spec_set(source)
        if ss.setting != setting:  # both parsed: load_spec_set's and the run's
            raise PipelineError(f"spec source {source}: a spec set for setting {ss.setting!r}, not {setting!r}")
        save_spec_set(ss, out)

    def refine(self, evidence, request, out: Path, *, name: str) -> None:
        """A revised spec set named ``name`` from a round's evidence
        (:class:`specloco.pipeline.refine.RoundEvidence`), asked as
        :class:`specloco.pipeline.refine.RefineRequest` says -> ``out`` (+ refine report, attempt log)."""
        import dataclasses

        from specloco.llm.evidence import gather_evidence
        from specloco.llm.refine import load_for_refine, refine_spec_set, write_refinement

        old = load_for_refine(evidence.filtered)
        found = gather_evidence(old, filter_report=evidence.report, train_run=evidence.train_run,
                                eval_dir=evidence.eval_dir)
        result = refine_spec_set(old, found, dataclasses.replace(request.refine, name=name), request.connection.client(),
                                 source=str(evidence.filtered))
        write_refinement(result, out)

    def collect(self, setting: str, out: Path, *, trajectories: int, steps: int, seed: int,
                window: int = DEFAULT_SIGNAL_WINDOW) -> None:
        collect(CollectConfig(expert="scripted", setting=setting, trajectories=trajectories, steps=steps, seed=seed,
                              window=window), out, overwrite=True, progress=True)

    def fit(self, spec: Path, data: Path, out: Path, *, horizon: int, warmup: int, shared_params: str) -> None:
        result = fit_spec_set(load_spec_set(spec), load_dataset(data),
                              FitConfig(horizon=horizon, warmup=warmup, skip_unfittable=True,
                                        data_label=_relative(data, out.parent), shared_params=shared_params))
        save_spec_set(result.spec_set, out)

    def filter(self, fitted: Path, data: Path, out: Path, report: Path, *, horizon: int, warmup: int) -> int:
        """Returns the number of specs kept."""
        ds = load_dataset(data)
        result = filter_spec_set(load_spec_set(fitted), ds,
                                 FilterConfig(horizon=horizon, warmup=warmup, data_label=_relative(data, out.parent)))
        kept = sum(s.kept for s in result.stats)
        write_report(report, render_report(result, ds), result.spec_set)  # the Markdown and its JSON beside it
        save_spec_set(result.spec_set, out)
        if kept == 0:
            raise PipelineError(f"the filter dropped every spec of {fitted.name} (see {report}); nothing to train with")
        return kept

    def train(self, run_dir: Path, train_config: Mapping[str, Any], *, resume: bool, log: Path,
              command: Sequence[str] | None = None) -> None:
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
                 rollouts: int, steps: int, warmup: int, seed: int, spec_set: Path | None, horizon: int | None) -> None:
        """Evaluate the actors of ``refs`` (references of :mod:`specloco.experts.reference`, pooled) into ``out``;
        ``horizon``: H of the robustness and the H recorded in the result (None: the spec set's / the actors')."""
        config = ro.EvalConfig(setting=setting, speeds=tuple(speeds), rollouts=rollouts, steps=steps, warmup=warmup,
                               seed=seed, horizon=horizon)
        env = ro.make_env(setting)  # cached per setting: compiled rollouts are reused across methods
        actors = [resolve_actor(r, obs_size=env.observation_size, rollouts=rollouts) for r in refs]
        run = ro.evaluate(actors, config, method=method, spec_set=spec_set, env=env, progress=True)
        tmp = out.with_name(f".{out.name}.partial")
        if tmp.exists():
            shutil.rmtree(tmp)
        ro.write_eval_dir(run, tmp)
        if out.exists():
            shutil.rmtree(out)
        os.replace(tmp, out)

    def audit(self, train_config: Mapping[str, Any], out: Path, *, config: Mapping[str, Any]) -> bool:
        """Audit the reward of ``train_config`` (a TrainConfig as a dict: the reward exactly as the
        method's training builds it; :func:`specloco.eval.audit.audit_reward`) with the protocol
        ``config`` (:class:`~specloco.eval.audit.AuditConfig` fields) -> ``<out>.json``, ``<out>.png``,
        ``<out>.md``; the spec set's path in them is relative to their folder. Returns whether the
        audit passed (the Runner reads the verdict from the JSON)."""
        import dataclasses

        from specloco.eval.audit import AuditConfig, audit_reward, write_audit_files
        from specloco.train import config as tconfig

        base = tconfig.from_dict(dict(train_config), where=f"{out.name} (training config)")
        config = dict(config)
        if config.get("behaviours") is not None:
            config["behaviours"] = tuple(config["behaviours"])
        result = audit_reward(None, None, AuditConfig(**config), base_config=base, progress=True)
        kind, sep, target = result.reward.partition(":")
        if sep and Path(target).is_absolute():  # no machine path in the run folder
            ref = f"{kind}:{_relative(Path(target), out.parent)}"
            result = dataclasses.replace(result, reward=ref, reward_config={**result.reward_config, "ref": ref})
        write_audit_files(result, out)
        return result.passed

    def report(self, eval_dirs: Sequence[Path], out: Path, *, ablation: Sequence[Path], runs: Sequence[Path],
               config: ReportConfig, audits: Sequence[tuple[str, Path]] = ()) -> Path:
        return build_report(eval_dirs, out, runs=runs, ablation=ablation, config=config, audits=audits)


def _log_tail(log: Path, n: int = 3) -> str:
    try:
        lines = [ln.strip() for ln in log.read_text(encoding="utf-8", errors="replace").splitlines() if ln.strip()]
    except OSError:
        return "(no log)"
    lines = [ln for ln in lines if not ln.startswith(("W1", "E1", "I1", "Failed to import", "$ "))]
    tail = " | ".join(lines[-n:]) if lines else "(empty log)"
    return tail[-600:]
