"""The report's training curves, reward line, gait-match legend and line styles, from a tiny run folder
made by hand: an mg evaluation with two methods that score the same (a policy distilled from the
oracle), an STL training run and a heuristic one, each with a metrics.csv shaped as training writes it.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from specloco.eval import plots
from specloco.eval.metrics import EvalResult, RolloutMetrics, aggregate_speed
from specloco.eval.report import ReportConfig, build_report, gait_match_legend, run_reward

SPECS = {"torque_limit": "safety", "roll_limit": "safety", "vx_tracking": "tracking", "vy_tracking": "tracking",
         "trot_duty": "pattern", "bound_flight": "pattern"}
TERMS = ("tracking_lin_vel", "tracking_ang_vel", "orientation", "feet_air_time")
TRAINING = ("training/entropy_loss", "training/kl_mean", "training/learning_rate", "training/policy_loss",
            "training/sps", "training/total_loss", "training/v_loss", "training/walltime")
STL_PANELS = ["eval/episode_reward", "eval/avg_episode_length", "eval/episode_stl_group/safety",
              "eval/episode_stl_group/tracking", "eval/episode_stl_group/pattern", "eval/episode_stl/vx_tracking",
              "eval/episode_stl/vy_tracking"]


def _with_std(names):
    return [c for n in names for c in (n, f"{n}_std")]


def stl_header() -> list[str]:
    """Columns in the order training's metrics.csv has them (alphabetical after step, segment, wall_s)."""
    return (["step", "segment", "wall_s", "eval/avg_episode_length", *_with_std(["eval/episode_reward"]),
             *_with_std(f"eval/episode_stl/{s}" for s in sorted(SPECS)),
             *_with_std(f"eval/episode_stl_group/{g}" for g in ("pattern", "safety", "tracking")),
             "eval/epoch_eval_time", "eval/sps", "eval/std_episode_length", "eval/walltime", *TRAINING])


def heuristic_header() -> list[str]:
    return (["step", "segment", "wall_s", "eval/avg_episode_length", "eval/episode_reward",
             *_with_std(f"eval/episode_reward/{t}" for t in sorted(TERMS)), "eval/episode_reward_std",
             "eval/sps", "eval/std_episode_length", *TRAINING])


def write_csv(path: Path, header: list[str], rows: int = 4) -> None:
    rng = np.random.default_rng(0)
    lines = [",".join(header)]
    for i in range(rows):
        lines.append(",".join(str(1000 * i) if h == "step" else f"{rng.normal():.4f}" for h in header))
    path.write_text("\n".join(lines) + "\n")


def stl_run(root: Path, *, config_horizon=None, recorded_horizon=None, with_specs: bool = True,
            ref: str = "stl:human-mg-fitted") -> Path:
    run = root / "train" / "stl-run"
    run.mkdir(parents=True)
    write_csv(run / "metrics.csv", stl_header())
    reward = {"ref": ref, "config": {"horizon": config_horizon, "spec_semantics": "exact", "step_scale": 0.02}}
    if recorded_horizon is not None:
        reward["horizon"] = recorded_horizon
    if with_specs:
        reward["specs"] = [{"spec": s, "group": g, "modes": ["walking_trot", "trot", "bound"], "scale": 1.0,
                            "params": {}} for s, g in SPECS.items()]
    (run / "config.yaml").write_text(yaml.safe_dump({"train": {"seed": 0}, "reward": reward}, sort_keys=False))
    return run


def heuristic_run(root: Path) -> Path:
    run = root / "train" / "heuristic-run"
    run.mkdir(parents=True)
    write_csv(run / "metrics.csv", heuristic_header())
    (run / "config.yaml").write_text(yaml.safe_dump({"reward": {"ref": "heuristic", "config": {
        "tracking_lin_vel": 1.5, "tracking_sigma": 0.25}}}, sort_keys=False))
    return run


def eval_dir(d: Path, method: str) -> Path:
    rolls = [RolloutMetrics(energy=10.0, distance=2.0, cot=1.0, cot_valid=True, survived=True, steps=150,
                            mean_vx=vx, success=True) for vx in (0.5,)]
    speeds = tuple(aggregate_speed(vx, rolls, setting="mg") for vx in (0.5, 1.0, 1.9))
    d.mkdir(parents=True)
    EvalResult(method=method, setting="mg", speeds=speeds,
               protocol={"rollouts": 1, "steps": 150, "warmup": 50, "seed": 0}).write_json(d / "metrics.json")
    return d


class Figures:
    """Records every figure the plots save (monkeypatched over ``plots._save``)."""

    def __init__(self, monkeypatch):
        self.saved: dict[str, object] = {}
        original = plots._save

        def save(fig, path):
            self.saved[Path(path).name] = fig
            return original(fig, path)

        monkeypatch.setattr(plots, "_save", save)

    def titles(self, name: str) -> list[str]:
        return [ax.get_title() for ax in self.saved[name].axes if ax.get_visible()]


@pytest.fixture
def figures(monkeypatch):
    return Figures(monkeypatch)


def test_training_panels_of_an_stl_run_and_a_heuristic_run():
    tracking = [s for s, g in SPECS.items() if g == "tracking"]
    assert plots.training_metrics(stl_header(), tracking_specs=tracking) == STL_PANELS
    assert plots.training_metrics(heuristic_header()) == [
        "eval/episode_reward", "eval/avg_episode_length", *(f"eval/episode_reward/{t}" for t in sorted(TERMS))]
    # Unknown tracking specs: no spec panel; never bookkeeping or spreads, whatever is asked for.
    assert plots.training_metrics(stl_header()) == STL_PANELS[:5]
    assert not [c for c in stl_header() if plots.is_panel_column(c) and re.search(r"segment|wall_s|_std|std_", c)]


def test_training_figure_draws_the_chosen_panels_with_std_bands(tmp_path, figures):
    run = stl_run(tmp_path)
    assert run_reward(run).tracking == ("vx_tracking", "vy_tracking")
    res = plots.plot_training_curves(run / "metrics.csv", tmp_path / "t.png", tracking_specs=("vx_tracking",
                                                                                              "vy_tracking"))
    assert res.ok and res.message is None
    titles = figures.titles("t.png")
    assert [t.split("\n")[1] for t in titles] == STL_PANELS
    assert titles[0].startswith("episode reward (eval)") and titles[2].startswith("STL group safety")
    # The mean's std is a band (a filled area) in the reward panel, not a panel of its own.
    assert figures.saved["t.png"].axes[0].collections
    every = plots.plot_training_curves(run / "metrics.csv", tmp_path / "all.png", metrics=["*"])
    assert every.ok and not [t for t in figures.titles("all.png") if re.search(r"segment|wall_s|_std\b|std_", t)]


def test_report_training_section_horizon_legend_and_styles(tmp_path, figures):
    evals = [eval_dir(tmp_path / "eval" / "oracle", "Expert Oracle"),
             eval_dir(tmp_path / "eval" / "distilled", "Distilled")]
    runs = [stl_run(tmp_path), heuristic_run(tmp_path)]
    report = build_report(evals, tmp_path / "report", runs=runs, config=ReportConfig(gait_speeds=(), video=False))
    md = report.read_text()
    page = (report.parent / "report.html").read_text()

    # Training curves: the chosen panels in order, the caption naming the tracking specs.
    assert [t.split("\n")[1] for t in figures.titles("training_stl-run.png")] == STL_PANELS
    assert [t.split("\n")[1] for t in figures.titles("training_heuristic-run.png")][2:] == [
        f"eval/episode_reward/{t}" for t in sorted(TERMS)]
    assert "the robustness of the tracking specs (`vx_tracking`, `vy_tracking`)" in md
    assert "the heuristic reward's terms" in md and "are in [train/stl-run/metrics.csv]" in md

    # The reward line names the horizon the reward used, not the config's None.
    assert "horizon = None" not in md and "horizon = None" not in page
    assert "Reward of `stl-run`: `stl:human-mg-fitted` (horizon = 10 (the spec set's), " in md
    assert "Specs it uses (H = 10;" in md

    # The gait-match legend under the gait-aware table, in both files.
    for label, _ in gait_match_legend():
        assert f"- **{label}**: " in md
        assert f"<li><strong>{label}</strong>: " in page
    assert "**NA**: not judged: no rollout survived" in md and "success 0 %" in page

    # Overlapping methods stay distinguishable: each its own marker and dash, the same in every plot.
    for fig_name in ("rates_vs_speed_mg.png", "cot_vs_speed_mg.png"):
        ax = figures.saved[fig_name].axes[0]
        lines = ([c.lines[0] for c in ax.containers] if ax.containers  # errorbar: the data line of each
                 else [ln for ln in ax.get_lines() if ln.get_label() in ("Expert Oracle", "Distilled")])
        assert len(lines) == 2, fig_name
        styles = [(ln.get_marker(), ln.get_linestyle(), ln.get_color(), ln.get_markersize()) for ln in lines]
        assert all(len({s[i] for s in styles}) == 2 for i in range(4)), styles
        assert styles[0][:3] == (plots.METHOD_STYLES[0]["marker"], "-", plots.METHOD_STYLES[0]["color"])
        assert styles[1][:3] == (plots.METHOD_STYLES[1]["marker"], "--", plots.METHOD_STYLES[1]["color"])


@pytest.mark.parametrize("config_h,recorded,spec_h,with_specs,expect", [
    (None, None, 7, True, (7, "the spec set's")),
    (None, 7, 7, False, (7, "the spec set's")),
    (12, None, 7, True, (12, "set for the run")),
    (None, None, None, True, (10, "the default, the spec set has none")),
])
def test_horizon_resolution(tmp_path, config_h, recorded, spec_h, with_specs, expect):
    from specloco.stl import load_spec_set, save_spec_set

    import dataclasses

    spec_set = dataclasses.replace(load_spec_set("human-mg-fitted"), horizon=spec_h)
    path = save_spec_set(spec_set, tmp_path / "specs" / "mine.yaml")
    run = stl_run(tmp_path, config_horizon=config_h, recorded_horizon=recorded, with_specs=with_specs,
                  ref=f"stl:{path}")
    info = run_reward(run)
    assert (info.horizon, info.horizon_source) == expect
    assert "vx_tracking" in info.tracking  # from config.yaml's specs, or else from the spec set
    if config_h is None:
        from specloco.eval.report import _reward_config_lines

        assert f"horizon = {expect[0]} ({expect[1]})" in _reward_config_lines(run, info)[0]
