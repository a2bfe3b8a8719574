"""Monotonicity inference and quantile fits on synthetic data with known quantiles."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from specloco.fitting import FitConfig, FitError, fit_spec_set, infer_bounds
from specloco.stl import SpecSet, load_spec_set
from specloco.stl.specset import spec_set_from_dict

# --------------------------------------------------------------------------------------------
# Direction inference


def _sides(formula, params, known=None):
    return {p: [(b.side, b.text) for b in bs] for p, bs in infer_bounds(formula, params, known).items()}


def test_abs_tracking_error_is_a_ceiling_on_the_abs_expression():
    assert _sides("G[0,H](abs(vx - vx_cmd) <= eps)", ["eps"]) == {"eps": [("upper", "abs(vx - vx_cmd)")]}


def test_chained_band_fits_both_ends():
    assert _sides("G[0,H](p_min <= duty <= p_max)", ["p_min", "p_max"]) == {
        "p_min": [("lower", "duty")],
        "p_max": [("upper", "duty")],
    }


def test_negated_parameter_flips_direction():
    # x >= -a  <=>  a >= -x: a larger a loosens it, so a is a ceiling on -x.
    assert _sides("x >= -a", ["a"]) == {"a": [("upper", "-x")]}
    # -a <= x written the other way round gives the same.
    assert _sides("-a <= x", ["a"]) == {"a": [("upper", "-x")]}
    # x >= a is a plain floor.
    assert _sides("G[0,H](com_height >= z_min)", ["z_min"]) == {"z_min": [("lower", "com_height")]}


def test_not_and_implies_flip_polarity():
    assert _sides("not (e > p)", ["p"]) == {"p": [("upper", "e")]}
    assert _sides("not not (e > p)", ["p"]) == {"p": [("lower", "e")]}
    # the premise of an implication has negative polarity: e > p harder to meet -> looser spec
    assert _sides("(e > p) -> (y < 1)", ["p"]) == {"p": [("upper", "e")]}
    assert _sides("(y < 1) -> (e > p)", ["p"]) == {"p": [("lower", "e")]}
    assert _sides("G[0,H](F[0,3](not (x >= p)))", ["p"]) == {"p": [("upper", "x")]}


def test_constant_factors_and_fixed_parameters():
    assert _sides("2 * p >= x", ["p"]) == {"p": [("upper", "x / 2")]}
    assert _sides("x - 3 <= p / 0.5", ["p"]) == {"p": [("upper", "(x - 3) / 2")]}
    assert _sides("x <= k * p", ["p"], {"k": 2.0}) == {"p": [("upper", "x / 2")]}
    # a negative constant factor flips the direction: x <= -2 p  <=>  p <= -x / 2
    assert _sides("x <= -2 * p", ["p"]) == {"p": [("lower", "x / -2")]}
    assert _sides("x + p - 1 <= 0", ["p"]) == {"p": [("lower", "-(x - 1)")]}


def test_each_use_of_a_shared_parameter_is_reported():
    got = _sides("G[0,H](abs(roll) <= a and abs(pitch) <= a)", ["a"])
    assert got == {"a": [("upper", "abs(roll)"), ("upper", "abs(pitch)")]}


@pytest.mark.parametrize(
    "formula, needle",
    [
        ("abs(x - p) <= 1", "inside abs"),
        ("max(x, p) <= 1", "inside max"),
        ("x * p <= 1", "multiplied by 'x'"),
        ("p * p <= x", "multiplied by itself"),
        ("1 / p <= x", "denominator"),
        ("x / y <= p / y", "divided by 'y'"),
        ("a <= p <= b", "ceiling in 'a <= p' but a floor in 'p <= b'"),
        ("x <= p and y >= p", "not monotone"),
        ("x - p <= 1 - p", "cancels out"),
        ("x <= p + q", "free parameter(s) ['q']"),
    ],
)
def test_non_monotone_uses_are_rejected_naming_spec_and_parameter(formula, needle):
    with pytest.raises(FitError) as err:
        infer_bounds(formula, ["p", "q"] if "q" in formula else ["p"], where="spec 'bad'")
    msg = str(err.value)
    assert needle in msg and "spec 'bad'" in msg and "'p'" in msg


# --------------------------------------------------------------------------------------------
# Quantile fits


def _set(specs, horizon=0, setting="mg") -> SpecSet:
    return spec_set_from_dict({"name": "t", "setting": setting, "horizon": horizon, "specs": specs})


def _ramp(n_traj, steps, offset=0.0):
    """[N, T] with values offset + 0, 1, 2, ... along time, the same for every trajectory."""
    return np.tile(np.arange(steps, dtype=np.float32) + offset, (n_traj, 1))


def test_upper_and_lower_quantiles_exact(make_dataset):
    ds = make_dataset({"trot": {"x": _ramp(2, 101)}})
    specs = [
        {"name": "ceil", "group": "safety", "formula": "G[0,H](x <= hi)", "params": {"hi": {"fit": "auto"}}},
        {"name": "floor", "group": "safety", "formula": "G[0,H](x >= lo)", "params": {"lo": {"fit": "auto"}}},
        {"name": "band", "group": "pattern", "formula": "G[0,H](b_lo <= x <= b_hi)",
         "params": {"b_lo": {"fit": "auto"}, "b_hi": {"fit": "auto", "quantile": 0.5}}},
    ]
    res = fit_spec_set(_set(specs, horizon=0), ds, FitConfig(warmup=0))
    vals = {(r.spec, r.param): r.value for r in res.rows}
    # x takes 0..100 (twice): linear quantiles are exact, q95 = 95, q05 = 5, q50 = 50.
    assert vals[("ceil", "hi")] == pytest.approx(95.0)
    assert vals[("floor", "lo")] == pytest.approx(5.0)
    assert vals[("band", "b_lo")] == pytest.approx(5.0)
    assert vals[("band", "b_hi")] == pytest.approx(50.0)
    assert all(r.samples == 202 for r in res.rows)
    fitted = res.spec_set.spec("ceil").params["hi"]
    prov = fitted.provenance
    assert prov["data"] == ds.data_hash and prov["quantile"] == 0.95 and prov["side"] == "upper"
    assert prov["samples"] == 202 and prov["regimes"] == ["trot"] and prov["expression"] == "x"
    assert {"date", "horizon", "warmup"} <= set(prov)
    assert fitted.fit == "auto"


def test_valid_times_skip_lookback_warmup_and_after_done(make_dataset):
    x = _ramp(2, 101)
    x[1, 40:] = 1e6  # trajectory 1 terminates at step 39; later values must not count
    done = np.zeros((2, 101), bool)
    done[1, 39] = True
    ds = make_dataset({"trot": {"x": x}}, dones={"trot": done})
    specs = [{"name": "ceil", "group": "safety", "formula": "G[0,H](x <= hi)", "params": {"hi": {"fit": "auto"}}}]
    res = fit_spec_set(_set(specs, horizon=10), ds, FitConfig(warmup=5, upper_q=1.0, lower_q=0.0))
    (row,) = res.rows
    # start = max(warmup 5, lookback 10) = 10; traj 0: steps 10..100 (91), traj 1: 10..39 (30, done step kept)
    assert row.samples == 91 + 30
    assert row.value == pytest.approx(100.0)  # q = 1.0: the max of the valid values
    assert res.spec_set.horizon == 10
    assert res.spec_set.spec("ceil").params["hi"].provenance["from_step"] == 10
    # an override of the horizon: H = 20 -> start 20: 81 + 20 samples
    res = fit_spec_set(_set(specs, horizon=10), ds, FitConfig(warmup=5, horizon=20))
    assert res.rows[0].samples == 81 + 20 and res.spec_set.horizon == 20


def test_tracking_warmup_drops_the_start_up_of_tracking_specs_only(make_dataset):
    from specloco.fitting import FilterConfig, filter_spec_set

    x = _ramp(2, 101)  # 0..100 per trajectory
    ds = make_dataset({"trot": {"x": x}})
    specs = [{"name": "track", "group": "tracking", "formula": "G[0,H](x <= hi)", "params": {"hi": {"fit": "auto"}}},
             {"name": "safe", "group": "safety", "formula": "G[0,H](x >= lo)", "params": {"lo": {"fit": "auto"}}}]
    cfg = FitConfig(warmup=5, tracking_warmup=60, upper_q=1.0, lower_q=0.0)
    res = fit_spec_set(_set(specs, horizon=0), ds, cfg)
    rows = {r.spec: r for r in res.rows}
    # tracking: steps 60..100 (41 per trajectory), min 60 max 100; safety: steps 5..100 (96), min 5
    assert rows["track"].samples == 2 * 41 and rows["track"].value == pytest.approx(100.0)
    assert rows["safe"].samples == 2 * 96 and rows["safe"].value == pytest.approx(5.0)
    track = res.spec_set.spec("track")
    assert track.params["hi"].provenance["warmup"] == 60 and track.params["hi"].provenance["from_step"] == 60
    assert track.scale_provenance["warmup"] == 60 and res.spec_set.spec("safe").scale_provenance["warmup"] == 5
    assert res.spec_set.metadata["fit"]["tracking_warmup"] == 60
    # a tracking warm-up below the warm-up changes nothing; None (the default) is the warm-up
    low = fit_spec_set(_set(specs, horizon=0), ds, dataclasses.replace(cfg, tracking_warmup=2))
    assert {r.spec: r.samples for r in low.rows} == {"track": 2 * 96, "safe": 2 * 96}
    assert "tracking_warmup" not in fit_spec_set(_set(specs, horizon=0), ds, FitConfig(warmup=5)).spec_set.metadata["fit"]
    # the filter judges the tracking spec on the same steps: its robustness hi - x is 0..40 from step 60
    flt = filter_spec_set(res.spec_set, ds, FilterConfig(warmup=5, tracking_warmup=60))
    stats = {s.name: s for s in flt.stats}
    assert stats["track"].samples == 2 * 41 and stats["track"].median == pytest.approx(20.0)
    assert flt.spec_set.spec("track").filter["warmup"] == 60
    for bad in (-1, 1.5, True):
        with pytest.raises(FitError, match="tracking-warmup must be a non-negative integer"):
            FitConfig(tracking_warmup=bad)
        with pytest.raises(FitError, match="tracking-warmup must be a non-negative integer"):
            FilterConfig(tracking_warmup=bad)


def test_vector_signal_fits_the_worst_component(make_dataset):
    # tau[0, t, j] = (-1)^j * (3 t + j): |tau| takes every integer 0..299 once. The predicate holds
    # only when every joint does, so each step contributes its worst joint, max_j |tau| = 3 t + 2.
    # (Pooling the components gave q95 = 284.05, which the worst joint exceeds at 5.3 % of steps
    # at the component level but far more often per step on real data.)
    t = np.arange(100)[:, None]
    j = np.arange(3)[None, :]
    tau = ((-1.0) ** j * (3 * t + j))[None].astype(np.float32)  # [1, 100, 3]
    ds = make_dataset({"walking_trot": {"tau": tau, "x": _ramp(1, 100)}})
    specs = [{"name": "torque", "group": "safety", "formula": "G[0,H](abs(tau) <= tmax)",
              "params": {"tmax": {"fit": "auto"}}},
             {"name": "torque_floor", "group": "safety", "formula": "G[0,H](abs(tau) >= tmin)",
              "params": {"tmin": {"fit": "auto"}}}]
    res = fit_spec_set(_set(specs), ds, FitConfig(warmup=0))
    rows = {r.param: r for r in res.rows}
    # 100 samples 2, 5, ..., 299: q95 at position 0.95 * 99 = 94.05 -> 3 * 94 + 2 + 0.05 * 3 = 284.15
    assert rows["tmax"].samples == 100 and rows["tmax"].value == pytest.approx(284.15, rel=1e-6)
    # floor: min_j |tau| = 3 t; q05 at position 4.95 -> 3 * 4.95 = 14.85
    assert rows["tmin"].value == pytest.approx(14.85, rel=1e-6)


def test_mode_specific_specs_use_their_regime_shared_specs_pool(make_dataset):
    ds = make_dataset({"walking_trot": {"x": _ramp(1, 101)}, "trot": {"x": _ramp(1, 101, offset=1000.0)}})
    specs = [
        {"name": "walk", "group": "pattern", "mode": "walking_trot", "formula": "G[0,H](x <= a)",
         "params": {"a": {"fit": "auto"}}},
        {"name": "trot", "group": "pattern", "mode": "trot", "formula": "G[0,H](x <= b)",
         "params": {"b": {"fit": "auto"}}},
        {"name": "shared", "group": "safety", "formula": "G[0,H](x <= c)", "params": {"c": {"fit": "auto"}}},
    ]
    res = fit_spec_set(_set(specs), ds, FitConfig(warmup=0))
    vals = {r.param: r for r in res.rows}
    assert vals["a"].value == pytest.approx(95.0) and vals["a"].regimes == ("walking_trot",)
    assert vals["b"].value == pytest.approx(1095.0) and vals["b"].regimes == ("trot",)
    # gait-aware: the shared ceiling is the loosest of the per-regime quantiles, max(95, 1095)
    assert vals["c"].value == pytest.approx(1095.0) and vals["c"].samples == 202
    assert vals["c"].regimes == ("walking_trot", "trot")
    prov = res.spec_set.spec("shared").params["c"].provenance
    assert prov["per_regime"] == pytest.approx({"walking_trot": 95.0, "trot": 1095.0})
    # per-regime (the default): each regime keeps its own quantile, and the commanded regime's is used
    rule = res.spec_set.spec("shared").params["c"]
    assert rule.values == pytest.approx({"walking_trot": 95.0, "trot": 1095.0})
    assert res.spec_set.spec("shared").param_values("walking_trot") == {"c": pytest.approx(95.0)}
    assert res.spec_set.spec("shared").param_values("trot") == {"c": pytest.approx(1095.0)}
    assert res.spec_set.spec("shared").param_values("bound") == {"c": pytest.approx(1095.0)}  # no data: value
    assert res.spec_set.spec("shared").param_values() == {"c": pytest.approx(1095.0)}  # regime unknown: value
    # loosest (the paper's code): one value, no per-regime values
    loose = fit_spec_set(_set(specs), ds, FitConfig(warmup=0, shared_params="loosest")).spec_set.spec("shared")
    assert loose.params["c"].values is None and loose.param_values("walking_trot") == {"c": pytest.approx(1095.0)}
    # gait-agnostic pools: 0..100 and 1000..1100 (202 values); position 0.95 * 201 = 190.95 between
    # the sorted values #190 = 1089 and #191 = 1090 -> 1089.95
    res = fit_spec_set(_set(specs[2:], setting="ga"), ds, FitConfig(warmup=0))
    assert res.rows[0].value == pytest.approx(1089.95) and "per_regime" not in res.spec_set.specs[0].params["c"].provenance


def test_mg_shared_floor_takes_the_smallest_regime_quantile(make_dataset):
    # walk and trot keep 2..4 feet down, the bound flies (0 feet at 40 % of steps)
    ds = make_dataset({"walking_trot": {"n": np.tile([[2, 3, 4, 2, 3]], (1, 20)).astype(np.float32)},
                       "bound": {"n": np.tile([[0, 0, 2, 2, 2]], (1, 20)).astype(np.float32)}})
    specs = [{"name": "support", "group": "safety", "formula": "G[0,H](n >= n_min)", "params": {"n_min": {"fit": "auto"}}}]
    (row,) = fit_spec_set(_set(specs), ds, FitConfig(warmup=0)).rows
    assert row.value == 0.0  # min(q05 walk = 2, q05 bound = 0): consistent with the bound expert


def test_negated_and_scaled_parameters_fit_the_solved_expression(make_dataset):
    ds = make_dataset({"trot": {"x": _ramp(1, 101)}})
    specs = [
        {"name": "neg", "group": "safety", "formula": "G[0,H](x >= -a)", "params": {"a": {"fit": "auto"}}},
        {"name": "scaled", "group": "safety", "formula": "G[0,H](x <= 2 * k + 10)", "params": {"k": {"fit": "auto"}}},
    ]
    res = fit_spec_set(_set(specs), ds, FitConfig(warmup=0))
    vals = {r.param: r.value for r in res.rows}
    assert vals["a"] == pytest.approx(-5.0)  # q95 of -x = -q05(x) = -5, so the floor -a is 5
    assert vals["k"] == pytest.approx(42.5)  # q95 of (x - 10) / 2 = (95 - 10) / 2


def test_fixed_parameters_are_untouched_and_explicit_side_is_honoured(make_dataset):
    ds = make_dataset({"trot": {"x": _ramp(1, 101)}})
    specs = [
        {"name": "fixed", "group": "safety", "formula": "G[0,H](x <= tau_max)", "params": {"tau_max": 18.0}},
        {"name": "odd", "group": "safety", "formula": "G[0,H](x <= p)", "params": {"p": {"fit": "lower"}}},
    ]
    res = fit_spec_set(_set(specs), ds, FitConfig(warmup=0))
    assert res.spec_set.spec("fixed").params["tau_max"].value == 18.0
    assert [r.param for r in res.rows] == ["p"]
    assert res.rows[0].value == pytest.approx(5.0)
    assert len(res.warnings) == 1 and "ceiling" in res.warnings[0] and "'odd'" in res.warnings[0]


def test_missing_signal_and_missing_regime_are_clear_errors(make_dataset):
    ds = make_dataset({"trot": {"x": _ramp(1, 20)}})
    missing = [{"name": "s", "group": "safety", "formula": "G[0,H](roll <= p)", "params": {"p": {"fit": "auto"}}}]
    with pytest.raises(FitError, match=r"spec 's'.*unknown signal 'roll'.*no such signal"):
        fit_spec_set(_set(missing), ds, FitConfig(warmup=0))
    wrong = [{"name": "b", "group": "pattern", "mode": "bound", "formula": "G[0,H](x <= p)",
              "params": {"p": {"fit": "auto"}}}]
    with pytest.raises(FitError, match=r"spec 'b' is for regime 'bound'.*no bound trajectories"):
        fit_spec_set(_set(wrong), ds, FitConfig(warmup=0))
    with pytest.raises(FitError, match="no valid samples"):
        fit_spec_set(_set(wrong[:0] + [dict(wrong[0], mode=None)]), ds, FitConfig(warmup=50))


def test_bad_quantile_levels_are_rejected():
    with pytest.raises(FitError, match="upper-q"):
        FitConfig(upper_q=1.5)


def test_bundled_human_sets_are_monotone_in_every_parameter():
    for name in ("human-ga", "human-mg"):
        ss = load_spec_set(name)
        for spec in ss.specs:
            free = [p for p, r in spec.params.items() if r.fit != "fixed"]
            known = {p: r.value for p, r in spec.params.items() if r.fit == "fixed"}
            uses = infer_bounds(spec.ast, free, known, where=spec.name)
            assert all(uses[p] for p in free), spec.name


def test_fit_records_the_signal_window_of_its_data(make_dataset):
    ds = make_dataset({"trot": {"x": _ramp(1, 101)}})
    specs = [{"name": "c", "group": "safety", "formula": "G[0,H](x <= hi)", "params": {"hi": {"fit": "auto"}}}]
    assert ds.signal_window is None  # synthetic data records none
    assert fit_spec_set(_set(specs), ds, FitConfig(warmup=0)).spec_set.metadata["fit"]["signal_window"] is None
    ds7 = dataclasses.replace(ds, meta={**ds.meta, "collection": {"signal_window": 7}})
    assert fit_spec_set(_set(specs), ds7, FitConfig(warmup=0)).spec_set.metadata["fit"]["signal_window"] == 7


def test_shared_params_choice_is_checked():
    with pytest.raises(FitError, match=r"shared-params must be one of per-regime, loosest, got 'pooled'"):
        FitConfig(shared_params="pooled")


def test_per_regime_values_survive_the_spec_file(make_dataset, tmp_path):
    from specloco.stl import save_spec_set

    ds = make_dataset({"walking_trot": {"x": _ramp(1, 101)}, "trot": {"x": _ramp(1, 101, offset=1000.0)}})
    specs = [{"name": "shared", "group": "safety", "formula": "G[0,H](x <= c)", "params": {"c": {"fit": "auto"}}}]
    fitted = fit_spec_set(_set(specs), ds, FitConfig(warmup=0)).spec_set
    save_spec_set(fitted, tmp_path / "f.yaml")
    again = load_spec_set(tmp_path / "f.yaml").spec("shared")
    assert again.params["c"].values == pytest.approx({"walking_trot": 95.0, "trot": 1095.0})
    assert again.scale == pytest.approx(fitted.spec("shared").scale)


def test_scale_is_the_interquartile_range_of_the_robustness_on_every_regime(make_dataset):
    # walking_trot x = 0..100, trot x = 1000..1100 (H = 0, warm-up 0). The walk-only spec x <= a is
    # fitted on walking data (a = q95 = 95) but scaled on both regimes: ρ = 95 − x takes the 202 values
    # 95..−5 and −905..−1005. Sorted ascending, q25 sits at position 0.25 · 201 = 50.25 (the trot
    # values −1005..−905 fill positions 0..100: −1005 + 50.25 = −954.75) and q75 at 150.75 (walking
    # positions 101..201 hold −5..95: −5 + 49.75 = 44.75), so the scale is 44.75 + 954.75 = 999.5.
    ds = make_dataset({"walking_trot": {"x": _ramp(1, 101)}, "trot": {"x": _ramp(1, 101, offset=1000.0)}})
    specs = [{"name": "walk", "group": "pattern", "mode": "walking_trot", "formula": "G[0,H](x <= a)",
              "params": {"a": {"fit": "auto"}}},
             {"name": "const", "group": "safety", "formula": "G[0,H](0 * x <= k)", "params": {"k": 3.0}},
             {"name": "zero", "group": "safety", "formula": "G[0,H](0 * x <= k)", "params": {"k": 0.0}}]
    out = fit_spec_set(_set(specs), ds, FitConfig(warmup=0)).spec_set
    walk = out.spec("walk")
    assert walk.scale == pytest.approx(999.5)
    assert walk.scale_provenance["rule"] == "iqr" and walk.scale_provenance["samples"] == 202
    assert walk.scale_provenance["regimes"] == ["walking_trot", "trot"]
    # ρ ≡ 3 everywhere: no spread at all, so the parameter's magnitude (3) is the unit
    assert out.spec("const").scale == pytest.approx(3.0)
    assert out.spec("const").scale_provenance["rule"] == "parameter magnitude"
    # ρ ≡ 0 and k = 0: nothing to measure a unit by, 1
    assert out.spec("zero").scale == 1.0 and out.spec("zero").scale_provenance["rule"].startswith("none")


def test_scale_falls_back_to_the_5_to_95_range_when_the_iqr_is_zero():
    from specloco.fitting.scales import scale_of

    # 100 samples: 90 zeros and 10 ones. q25 = q75 = 0, but q95 at position 94.05 is 1.
    rho = np.r_[np.zeros(90), np.ones(10)]
    assert scale_of(rho, [0.5]) == (pytest.approx(1.0), "q05-q95")


def test_quantile_over_the_window_lets_the_expert_meet_the_spec_not_each_step(make_dataset):
    # x = t mod 10 on one 100-step trajectory; G[0,3](x <= p), H = 3, so steps 3..99 count (97).
    # Per step: 0, 1, 2 nine times each and 3..9 ten times each. Sorted, position 0.6 * 96 = 57.6
    # lies in the 6s (positions 57..66) -> q60 = 6.
    # Over the window t-3..t the spec needs max(x): k = t mod 10 for k >= 3, and 9 for k = 0, 1, 2
    # (the window reaches back to the previous 7..9): 3..8 ten times each, 9 37 times. Sorted,
    # position 57.6 lies in the 8s (positions 50..59) -> q60 = 8.
    x = np.tile(np.arange(10, dtype=np.float32), (1, 10))  # [1, 100]
    ds = make_dataset({"trot": {"x": x}})
    ceiling = [{"name": "c", "group": "safety", "formula": "G[0,3](x <= p)", "params": {"p": {"fit": "auto"}}}]
    windowed = fit_spec_set(_set(ceiling, horizon=3), ds, FitConfig(warmup=0, upper_q=0.6))
    per_step = fit_spec_set(_set(ceiling, horizon=3), ds, FitConfig(warmup=0, upper_q=0.6, quantile_over="step"))
    assert windowed.rows[0].samples == per_step.rows[0].samples == 97
    assert windowed.rows[0].value == pytest.approx(8.0) and per_step.rows[0].value == pytest.approx(6.0)
    assert windowed.spec_set.spec("c").params["p"].provenance["over"] == "worst over steps t-3..t-0"
    assert per_step.spec_set.spec("c").params["p"].provenance["over"] == "per step"
    with pytest.raises(FitError, match="quantile-over must be one of window, step, got 'episode'"):
        FitConfig(quantile_over="episode")


def test_windowed_worst_reads_only_the_existing_past():
    from specloco.fitting.thresholds import windowed_worst

    v = np.asarray([[1.0, 5.0, 2.0, 0.0, 3.0]])
    # G[1,2]: steps t-2..t-1. t=0: none (own value kept, never a valid step), t=1: {1}, t=2: {1,5},
    # t=3: {5,2}, t=4: {2,0}
    np.testing.assert_array_equal(windowed_worst(v, 1, 2, "upper"), [[1.0, 1.0, 5.0, 5.0, 2.0]])
    np.testing.assert_array_equal(windowed_worst(v, 0, 1, "lower"), [[1.0, 1.0, 2.0, 0.0, 0.0]])


def test_eventually_and_negation_decide_whether_the_window_counts():
    b = infer_bounds("G[0,H](F[0,4](x <= p))", ["p"])["p"][0]
    assert b.window(lambda w: 10 if w == "H" else w) is None  # under F: some step suffices -> per step
    b = infer_bounds("not F[1,3](x > p)", ["p"])["p"][0]  # = G[1,3](x <= p)
    assert b.window(lambda w: w) == (1, 3) and b.side == "upper"
    b = infer_bounds("G[0,H](G[0,2](x <= p))", ["p"])["p"][0]
    assert b.window(lambda w: 10 if w == "H" else w) == (0, 12)
