"""Evaluation (paper §IV): protocol metrics, gait classification, tables, plots and video.

Typical use by an evaluation loop::

    from specloco import eval as ev
    traces = ev.traces_from_batch(signals, torso_xy, done, start_xy=xy0)   # [T, B, ...] arrays
    speed = ev.evaluate_speed(cmd_vx, traces, ev.robot_mass(mj_model), setting="mg")
    result = ev.EvalResult(method="GPT-MG", setting="mg", speeds=(speed, ...))
    result.write_json(out / "metrics.json"); result.write_csv(out / "metrics.csv")
    ev.write_speed_tables([result, ...], report_dir, "table2_mg")

``plots`` (matplotlib) and ``video`` (mujoco, GL) are loaded on first use, as are the MJX evaluation
protocol (``rollout``: ``EvalConfig``, ``evaluate``, ``write_eval_dir``) and the report builder
(``report``: ``build_report``, ``ReportConfig``). The controllers are actors of
:mod:`specloco.experts`::

    from specloco.experts import resolve_actor
    env = ev.make_env("mg")
    actor = resolve_actor("scripted", obs_size=env.observation_size, rollouts=20)
    run = ev.evaluate(actor, ev.EvalConfig(setting="mg", speeds=(0.5, 1.0)), env=env)
    ev.write_eval_dir(run, "runs/x/eval/scripted")
"""

from __future__ import annotations

import importlib
from typing import Any

from specloco.eval.errors import EvalError
from specloco.eval.gait_classifier import (
    GAIT_LABELS,
    GaitAnalysis,
    GaitConfig,
    classify_gait,
    gait_match,
    pool_gaits,
    prescribed_gait,
    synthesize_contacts,
)
from specloco.eval.metrics import (
    EvalResult,
    MetricsConfig,
    RolloutMetrics,
    RolloutTrace,
    SpeedResult,
    aggregate_speed,
    evaluate_speed,
    robot_mass,
    rollout_metrics,
    traces_from_batch,
    write_results_csv,
)
from specloco.eval.tables import speed_table, window_table, write_speed_tables, write_window_tables

_LAZY = {
    "PlotResult": "specloco.eval.plots",
    "plot_cot_vs_speed": "specloco.eval.plots",
    "plot_rates_vs_speed": "specloco.eval.plots",
    "plot_gait_diagram": "specloco.eval.plots",
    "plot_robustness": "specloco.eval.plots",
    "plot_training_curves": "specloco.eval.plots",
    "VideoResult": "specloco.eval.video",
    "render_video": "specloco.eval.video",
    "gl_backend": "specloco.eval.video",
    "PAPER_SPEEDS": "specloco.eval.rollout",
    "EvalConfig": "specloco.eval.rollout",
    "EvalRun": "specloco.eval.rollout",
    "evaluate": "specloco.eval.rollout",
    "make_env": "specloco.eval.rollout",
    "write_eval_dir": "specloco.eval.rollout",
    "ReportConfig": "specloco.eval.report",
    "build_report": "specloco.eval.report",
}

__all__ = [
    "EvalError", "GAIT_LABELS", "GaitAnalysis", "GaitConfig", "classify_gait", "gait_match", "pool_gaits",
    "prescribed_gait", "synthesize_contacts", "EvalResult", "MetricsConfig", "RolloutMetrics", "RolloutTrace",
    "SpeedResult", "aggregate_speed", "evaluate_speed", "robot_mass", "rollout_metrics", "traces_from_batch",
    "write_results_csv", "speed_table", "window_table", "write_speed_tables", "write_window_tables", *_LAZY,
]


def __getattr__(name: str) -> Any:
    mod = _LAZY.get(name)
    if mod is None:
        raise AttributeError(f"module 'specloco.eval' has no attribute {name!r}")
    return getattr(importlib.import_module(mod), name)


def __dir__() -> list[str]:
    return sorted(__all__)
