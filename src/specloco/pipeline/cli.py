"""``specloco run``: one command for a whole experiment."""

from __future__ import annotations

import argparse
import functools

from specloco._cli import ConfigFlags, Flag, add_command, console, output_path, parse_pairs, settings_or_both
from specloco.vocab import parse_signal_window


def _spec_file(text: str) -> str:
    if not text.strip():
        raise ValueError("no file")
    return text.strip()


@functools.cache
def _flags() -> ConfigFlags:
    """``run``'s flags (its config names the LLM providers and spec sets: loaded when ``run`` is parsed)."""
    from specloco.pipeline.config import ALL_METHODS, LLM_PROVIDERS, PRESETS, PipelineError, RunConfig
    from specloco.stl.specset import SHARED_PARAMS

    return ConfigFlags(RunConfig, {
        "preset": Flag("smoke: CPU, minutes, checks the pipeline; paper: GPU, the paper's scale", choices=sorted(PRESETS)),
        "settings": Flag("ga (gait-agnostic, also gait_agnostic), mg (gait-aware, also gait_aware) or both",
                         flag="--setting", metavar="ga|mg|both", type=settings_or_both),
        "methods": f"comma-separated subset of {','.join(ALL_METHODS)}",
        "horizons": Flag("train each STL method per robustness horizon H (e.g. 1,5,10,20,30) and report the H chosen "
                        "on validation seeds; default: each spec set's own H", metavar="H,H,..."),
        "signal_window": Flag("window of the window statistics (duty factor, flight share, sync errors) for the STL "
                              "methods: fixed (20 steps), tied (H + 1 per horizon H: expert data collected, fitted "
                              "and trained with it, as the paper's code sized them by H) or N steps",
                              metavar="fixed|tied|N", parse=parse_signal_window),
        "shared_params": Flag("gait-aware STL sets: fit a shared spec per regime (the reward uses the commanded "
                              "regime's value; ours) or once, the loosest over the regimes (the paper's code)",
                              choices=SHARED_PARAMS),
        "seeds": "training seeds per method, pooled in evaluation",
        "seed": "base seed",
        "specs": Flag("input for a method (repeatable): for an STL method a spec-set YAML or a recorded LLM JSON "
                      "output, e.g. qwen=qwen-mg.json; for t2r generated Text2Reward code (specloco generate-reward), "
                      "e.g. t2r=reward.py, used for every setting of the run. Without it t2r trains on the bundled "
                      "example code, which we wrote by hand, labelled 'T2R-<S> (hand-written stand-in)'",
                      flag="--spec", metavar="METHOD=FILE", repeat=True,
                      parse=lambda items: parse_pairs(items, "--spec", error=PipelineError, value=_spec_file,
                                                      what="METHOD=FILE (e.g. qwen=qwen-mg.json)")),
        "train_steps": "training budget per policy (default: the preset's)",
        "train_envs": "training envs (default: the preset's)",
        "speeds": "evaluation speeds (default: the preset's)",
        "rollouts": "evaluation rollouts per speed (default: the preset's)",
        "eval_steps": "evaluation steps per rollout (default: the preset's)",
        "video": "no videos in the report",
        "init": Flag("fine-tune every trained method from this policy: distilled (the bundled distilled policy) or "
                     "a run directory (specloco distill / train); rows are labelled '(fine-tuned from ...)'",
                     metavar="distilled|RUN_DIR"),
        "llm_model": Flag("the LLM to ask, as `specloco generate-reward --model` does: t2r without --spec t2r=FILE "
                          "trains on the code it generates (cached answers are replayed, the stand-in is the labelled "
                          "fallback when generation fails)", metavar="MODEL"),
        "llm_provider": Flag("connection defaults of --llm-model (default: guessed from the name)",
                             choices=sorted(LLM_PROVIDERS)),
        "llm_base_url": "OpenAI-compatible /v1 URL of the LLM server (overrides the provider's)",
        "llm_api_key_env": "environment variable holding the LLM server's API key",
        "llm_cache_dir": "LLM response cache (default: generate's, ~/.cache/specloco/llm)",
        "llm_offline": "replay cached LLM answers only; never reach the server",
        "refine": Flag("refinement rounds after the first for gpt55 and qwen: the LLM (--llm-model, else gpt-5.5 / "
                       "qwen3.6-plus) revises the spec structure from the round's filter report, training run and "
                       "evaluation; each round is fitted, trained and evaluated in <setting>/refine-<k>/", metavar="K"),
        "backend": Flag("where the stages run: local (this process) or ray (each stage a Ray task; the run "
                        "directory must be on a path every node shares)", choices=("local", "ray")),
        "address": Flag("the Ray cluster with --backend ray: host:port of its head or auto (default: start a "
                        "local one)", metavar="ADDR"),
        "strict_audit": "refuse to train an STL method whose spec set fails its reward audit (a counterfactual "
                        "behaviour, e.g. standing, scores at least as high as the expert); without it the set is "
                        "trained and flagged in the log and the report",
        "out": Flag("run directory (reused to resume)", metavar="RUN"),
    }, error=PipelineError)


def register(subparsers) -> None:
    add_command(subparsers, "run", _run,
                "run a whole experiment: specs -> expert data -> fit -> filter -> train -> evaluate [-> refine ...] "
                "-> report", arguments=lambda p: _flags().add_to(p))


def _run(args: argparse.Namespace) -> int:
    """Chains every stage for each setting and method, records each stage's inputs by content hash in
    RUN/manifest.json and skips stages that are up to date, so an interrupted run resumes (training
    continues from its last checkpoint). A method whose inputs are unavailable is skipped with the
    reason; a failing method does not stop the others. Writes RUN/report/report.md."""
    from specloco.pipeline.config import RunConfig
    from specloco.pipeline.run import run_pipeline

    cfg = RunConfig(**_flags().values(args))
    output_path(cfg.out, "--out", folder=True)
    shown = console()
    report, outcomes = run_pipeline(cfg, console=shown)
    failed = [o for o in outcomes if o.status == "failed"]
    from rich.table import Table

    table = Table(title=f"stages of {args.out}")
    for col in ("stage", "status", "seconds"):
        table.add_column(col, justify="right" if col == "seconds" else "left")
    for o in outcomes:
        table.add_row(o.key, o.status, f"{o.seconds:.1f}" if o.status == "done" else "")
    shown.print(table)
    if report is None:
        shown.print("[red]no report was written[/red] (see the failures above)")
        return 1
    shown.print(f"report: {report}")
    if failed:
        shown.print(f"[red]{len(failed)} stage(s) failed[/red]; the report lists them")
        return 1
    return 0
