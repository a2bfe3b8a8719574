"""Evaluation (paper §IV): protocol metrics, gait classification, tables, plots and video.

Typical use by an evaluation loop::

    from specloco import eval as ev
    traces = ev.traces_from_batch(signals, torso_xy, done, start_xy=xy0)   # [T, B, ...] arrays
    speed = ev.evaluate_speed(cmd_vx, traces, ev.robot_mass(mj_model), setting="mg")
    result = ev.EvalResult(method="GPT-MG", setting="mg", speeds=(speed, ...))
    result.write_json(out / "metrics.json"); result.write_csv(out / "metrics.csv")
    ev.write_speed_tables([result, ...], report_dir, "table2_mg")

Every name is loaded on first use (:mod:`specloco._lazy`): ``plots`` (matplotlib), ``video`` (mujoco,
GL), the metrics and gait classifier (numpy), the MJX evaluation protocol (``rollout``:
``EvalConfig``, ``evaluate``, ``write_eval_dir``) and the report builder (``report``:
``build_report``, ``ReportConfig``). The controllers are actors of
:mod:`specloco.experts`::

    from specloco.experts import resolve_actor
    env = ev.make_env("mg")
    actor = resolve_actor("scripted", obs_size=env.observation_size, rollouts=20)
    run = ev.evaluate(actor, ev.EvalConfig(setting="mg", speeds=(0.5, 1.0)), env=env)
    ev.write_eval_dir(run, "runs/x/eval/scripted")
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from specloco._lazy import lazy_exports

if TYPE_CHECKING:  # the public names: read by lazy_exports, loaded on first use
    from specloco.eval.errors import EvalError
    from specloco.eval.gait_classifier import (
        GAIT_LABELS, GaitAnalysis, GaitClassifierConfig, classify_gait, gait_match, pool_gaits, prescribed_gait,
        synthesize_contacts,
    )
    from specloco.eval.metrics import (
        EvalResult, MetricsConfig, RolloutMetrics, RolloutTrace, SpeedResult, aggregate_speed, evaluate_speed,
        robot_mass, rollout_metrics, traces_from_batch, write_results_csv,
    )
    from specloco.eval.plots import (
        PlotResult, plot_cot_vs_speed, plot_gait_diagram, plot_rates_vs_speed, plot_robustness, plot_training_curves,
    )
    from specloco.eval.report import ReportConfig, build_report
    from specloco.eval.rollout import PAPER_SPEEDS, EvalConfig, EvalRun, evaluate, make_env, write_eval_dir
    from specloco.eval.tables import horizon_table, speed_table, write_horizon_tables, write_speed_tables
    from specloco.eval.video import VideoResult, gl_backend, render_video

__all__, __getattr__, __dir__ = lazy_exports(__name__, __file__)
