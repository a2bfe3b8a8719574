"""Seed statistics: IQM, stratified bootstrap intervals (hand-computed, fixed seed), per-seed score
matrices from pooled evaluations, the report's seed tables and band plots, and agreement with rliable."""

from __future__ import annotations

import math

import numpy as np
import pytest

from specloco.eval import stats
from specloco.eval.metrics import EvalResult, RolloutMetrics, aggregate_speed
from specloco.eval.report import ReportConfig, build_report


def test_iqm_cuts_a_quarter_from_each_end_as_trim_mean():
    assert stats.iqm([[1, 2, 3, 4, 5, 6, 7, 8]]) == pytest.approx(4.5)  # mean(3, 4, 5, 6)
    assert stats.iqm([[5, 1], [3, 2], [4, 100]]) == pytest.approx(3.5)  # 6 values, cut 1 each: mean(2, 3, 4, 5)
    assert stats.iqm([[1, 2, 3, 4, 5]]) == pytest.approx(3.0)  # cut floor(1.25) = 1: mean(2, 3, 4)
    assert stats.iqm([[1, 2, 3, 4, math.nan]]) == pytest.approx(2.5)  # NaN left out: 4 values, mean(2, 3)
    assert math.isnan(stats.iqm([[math.nan]]))


def test_stratified_bootstrap_by_hand_with_a_fixed_seed():
    scores = np.array([[1.0, 10.0], [3.0, 30.0]])  # 2 seeds x 2 speeds
    idx = stats.stratified_indices(np.random.default_rng(0), 2, 2, 4)
    # the draws of default_rng(0): replicate r, column j lists the seeds drawn for speed j
    assert idx.tolist() == [[[1, 1], [1, 0]], [[0, 0], [0, 0]], [[0, 1], [1, 1]], [[1, 1], [1, 1]]]
    # replicate means: (3+30+3+10)/4 = 11.5, (1+10+1+10)/4 = 5.5, (1+30+3+30)/4 = 16, (3+30+3+30)/4 = 16.5;
    # sorted 5.5, 11.5, 16, 16.5; linear quantiles at 0.025*3 = 0.075 and 0.975*3 = 2.925:
    # 5.5 + 0.075*6 = 5.95 and 16 + 0.925*0.5 = 16.4625
    iv = stats.stratified_bootstrap(scores, stats.mean_rows, reps=4, seed=0)
    assert iv.estimate == pytest.approx(11.0) and iv.n_seeds == 2
    assert (iv.low, iv.high) == pytest.approx((5.95, 16.4625))
    assert iv.format() == "11.00 [5.95, 16.46]"


def test_bootstrap_interval_of_two_seeds_spans_both():
    # means of a resample of (0, 1) are 0, 1/2, 1 with probability 1/4, 1/2, 1/4: the 2.5 % and 97.5 %
    # quantiles are 0 and 1
    iv = stats.mean_interval([0.0, 1.0], reps=20_000, seed=1)
    assert (iv.estimate, iv.low, iv.high) == (0.5, 0.0, 1.0)
    same = stats.mean_interval([0.7, 0.7, 0.7], reps=100)
    assert (same.low, same.high) == pytest.approx((0.7, 0.7))


def test_one_seed_has_no_interval():
    iv = stats.mean_interval([0.8])
    assert iv.n_seeds == 1 and math.isnan(iv.low) and not iv.has_interval
    assert iv.format(lambda v: f"{100 * v:.0f}%") == "80% (1 seed)"
    assert stats.Interval(math.nan, math.nan, math.nan, 3).format() == "—"


def test_nan_scores_are_left_out_of_each_replicate():
    iv = stats.mean_interval([1.0, math.nan, 3.0], reps=2000, seed=0)
    assert iv.estimate == pytest.approx(2.0) and 1.0 <= iv.low <= iv.high <= 3.0


@pytest.mark.parametrize("call, match", [
    (lambda: stats.iqm([1, 2, 3]), r"shape \(n_seeds >= 1, n_speeds >= 1\), got \(3,\)"),
    (lambda: stats.mean_interval([1, 2], reps=0), "reps must be an integer >= 1, got 0"),
    (lambda: stats.mean_interval([1, 2], confidence=1.5), r"confidence must be in \(0, 1\), got 1.5"),
])
def test_errors_name_the_bad_value(call, match):
    with pytest.raises(stats.StatsError, match=match):
        call()


def _roll(cot, survived=True, success=True):
    return RolloutMetrics(energy=1.0, distance=1.0, cot=cot, cot_valid=math.isfinite(cot), survived=survived,
                          steps=10, mean_vx=1.0, success=success)


def _pooled(per_seed: list[list[list[RolloutMetrics]]], speeds=(0.5, 1.0), method="M"):
    """per_seed[i][j]: the rollouts of seed i at speed j, pooled in seed order as ``evaluate`` does."""
    n, r = len(per_seed), len(per_seed[0][0])
    sp = tuple(aggregate_speed(vx, [x for seed in per_seed for x in seed[j]]) for j, vx in enumerate(speeds))
    return EvalResult(method=method, setting="ga", speeds=sp, protocol={"rollouts": r, "pooled_controllers": n})


def test_seed_scores_split_the_pooled_rollouts_by_seed():
    res = _pooled([
        [[_roll(1.0), _roll(3.0, success=False)], [_roll(2.0), _roll(math.nan, survived=False, success=False)]],
        [[_roll(5.0), _roll(5.0)], [_roll(4.0), _roll(6.0)]],
    ])
    assert stats.seed_scores(res, "cot").tolist() == [[2.0, 2.0], [5.0, 5.0]]
    assert stats.seed_scores(res, "success").tolist() == [[0.5, 0.5], [1.0, 1.0]]
    assert stats.seed_scores(res, "survival").tolist() == [[1.0, 0.5], [1.0, 1.0]]
    st = stats.seed_stats(res, reps=200)
    assert st.n_seeds == 2 and st.per_speed["cot"][0].estimate == pytest.approx(3.5)
    assert st.iqm["success"].estimate == pytest.approx(0.75)  # 4 values, cut 1 each: mean(0.5, 1.0)
    with pytest.raises(stats.StatsError, match="unknown metric 'gait'"):
        stats.seed_scores(res, "gait")
    bad = EvalResult(method="M", setting="ga", speeds=res.speeds, protocol={"rollouts": 2, "pooled_controllers": 3})
    with pytest.raises(stats.StatsError, match=r"vx=0.5: 4 stored rollouts do not split into 3 seeds"):
        stats.seed_scores(bad, "cot")


def test_report_shows_intervals_bands_and_one_seed(tmp_path):
    rng = np.random.default_rng(0)
    three = _pooled([[[_roll(float(c)) for c in rng.uniform(1, 2, 2)] for _ in range(2)] for _ in range(3)],
                    method="Three seeds")
    one = _pooled([[[_roll(1.5), _roll(1.7, success=False)], [_roll(1.2), _roll(1.4)]]], method="One seed")
    dirs = []
    for res in (three, one):
        d = tmp_path / res.method.replace(" ", "_")
        d.mkdir()
        res.write_json(d / "metrics.json")
        dirs.append(d)
    report = build_report(dirs, tmp_path / "report", config=ReportConfig(video=False))
    text = report.read_text()
    assert "## Seed statistics" in text
    table = (tmp_path / "report" / "tables" / "seeds_ga.md").read_text()
    st = stats.seed_stats(three)
    row = [line for line in table.splitlines() if line.startswith("| Three seeds | 0.5 |")][0]
    assert st.per_speed["cot"][0].format() in row and "[" in row
    assert "| One seed | 0.5 | 1.60 (1 seed) | 100% (1 seed) | 50% (1 seed) |" in table
    assert "| One seed | IQM over speeds |" in table
    assert (tmp_path / "report" / "plots" / "seeds_vs_speed_ga.png").stat().st_size > 1000
    assert "(tables/seeds_ga.csv)" in text and "seeds_ga.json" in text


RLIABLE_SCORES_SEED = 3


def _ours_on_rliable_scores():
    scores = np.random.default_rng(RLIABLE_SCORES_SEED).normal(size=(5, 9))
    return scores, {"iqm": stats.iqm_interval(scores, reps=20_000),
                    "mean": stats.stratified_bootstrap(scores, stats.mean_rows, reps=20_000)}


def test_agrees_with_rliable():
    """rliable (locked with the test extra) on the same 5 x 9 scores: the same point estimates, and
    intervals within the spread of two 20 000-rep bootstraps with different random draws."""
    rly = pytest.importorskip("rliable.library")
    rmetrics = pytest.importorskip("rliable.metrics")
    scores, ours = _ours_on_rliable_scores()
    point, ci = rly.get_interval_estimates(
        {"m": scores}, lambda x: np.array([rmetrics.aggregate_iqm(x), rmetrics.aggregate_mean(x)]), reps=20_000)
    for k, iv in enumerate(ours.values()):
        assert iv.estimate == pytest.approx(point["m"][k], abs=1e-12)
        assert (iv.low, iv.high) == pytest.approx((ci["m"][0][k], ci["m"][1][k]), abs=0.03)
