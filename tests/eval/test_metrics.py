"""Protocol metrics on hand-built trajectories; expected numbers are worked out in the comments."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import specloco.eval as ev
from specloco.eval import gait_classifier as gc
from specloco.eval.errors import EvalError
from specloco.eval.metrics import (
    EvalResult,
    MetricsConfig,
    RolloutMetrics,
    RolloutTrace,
    aggregate_speed,
    cost_of_transport,
    evaluate_speed,
    robot_mass,
    rollout_metrics,
    traces_from_batch,
)

MASS = 10.0  # kg


def make_trace(T=100, torque=2.0, vel=0.5, step_dx=0.01, vx=0.5, done_at=None, start=True, contacts=None):
    """Constant torque/velocity on all 12 joints, torso moving step_dx per step along x."""
    tau = np.full((T, 12), torque)
    qd = np.full((T, 12), vel)
    xy = np.stack([step_dx * (np.arange(T) + 1), np.zeros(T)], axis=1)
    done = np.zeros(T, bool)
    if done_at is not None:
        done[done_at:] = True  # envs keep done true after termination; only the first one matters
    vxs = np.broadcast_to(np.asarray(vx, float), (T,)).copy()
    c = np.ones((T, 4), bool) if contacts is None else contacts
    return RolloutTrace(torque=tau, joint_vel=qd, torso_xy=xy, vx_body=vxs, contacts=c, done=done,
                        start_xy=np.zeros(2) if start else None)


def test_constant_trajectory_cot_survival_success():
    tr = make_trace()
    m = rollout_metrics(tr, 0.5, MASS)
    # Per step Σ_j |τ q̇| = 12 · 2.0 · 0.5 = 12 W; E = 12 W · 100 steps · 0.02 s = 24 J.
    assert m.energy == pytest.approx(24.0)
    # 100 steps of 0.01 m from the reset position (0, 0): d = 1.0 m.
    assert m.distance == pytest.approx(1.0)
    # CoT = 24 / (10 · 9.81 · 1.0) = 0.2446483...
    assert m.cot == pytest.approx(24.0 / 98.1)
    assert m.cot == pytest.approx(0.24464832, rel=1e-7)
    assert m.cot_valid and m.survived and m.success
    assert m.steps == 100 and m.mean_vx == pytest.approx(0.5)


def test_without_start_xy_the_first_step_is_not_counted():
    m = rollout_metrics(make_trace(start=False), 0.5, MASS)
    # 99 segments between the 100 recorded positions: d = 0.99 m; CoT = 24 / (98.1 · 0.99) = 0.247119...
    assert m.distance == pytest.approx(0.99)
    assert m.cot == pytest.approx(0.24711953, rel=1e-7)


def test_negative_power_counts_as_spent_energy():
    tr = make_trace()
    tau = tr.torque.copy()
    tau[:, 6:] = -2.0  # six joints brake: signed power 6·1 − 6·1 = 0 W, absolute power still 12 W
    tr2 = RolloutTrace(torque=tau, joint_vel=tr.joint_vel, torso_xy=tr.torso_xy, vx_body=tr.vx_body,
                       contacts=tr.contacts, done=tr.done, start_xy=tr.start_xy)
    m = rollout_metrics(tr2, 0.5, MASS)
    assert m.energy == pytest.approx(24.0)  # not 0
    assert m.cot == pytest.approx(0.24464832, rel=1e-7)


def test_early_termination_stops_every_sum():
    tr = make_trace(done_at=59)
    tau = tr.torque.copy()
    tau[60:] = 1000.0  # after termination: must not count
    tr = RolloutTrace(torque=tau, joint_vel=tr.joint_vel, torso_xy=tr.torso_xy, vx_body=tr.vx_body,
                      contacts=tr.contacts, done=tr.done, start_xy=tr.start_xy)
    m = rollout_metrics(tr, 0.5, MASS)
    # Valid steps 0..59 (terminating step included): 60 steps. E = 12 · 60 · 0.02 = 14.4 J.
    assert m.steps == 60
    assert m.energy == pytest.approx(14.4)
    # d = 60 · 0.01 = 0.6 m (reset position known); CoT = 14.4 / (10 · 9.81 · 0.6) = 0.2446483...
    assert m.distance == pytest.approx(0.6)
    assert m.cot == pytest.approx(14.4 / 58.86)
    # Tracking was perfect (0.5 m/s), but the rollout fell: not survived, not a success.
    assert not m.survived and not m.success
    # Mean vx over steps 50..59 only.
    assert m.mean_vx == pytest.approx(0.5)


def test_termination_inside_warmup_gives_nan_speed():
    m = rollout_metrics(make_trace(done_at=20), 0.5, MASS)
    assert m.steps == 21 and math.isnan(m.mean_vx) and not m.success
    assert m.energy == pytest.approx(12 * 21 * 0.02)  # 5.04 J


def test_zero_distance_gives_nan_cot_with_flag():
    tr = make_trace(step_dx=0.0)
    m = rollout_metrics(tr, 0.5, MASS)
    assert m.distance == 0.0
    assert m.energy == pytest.approx(24.0)  # energy is still spent
    assert math.isnan(m.cot) and not m.cot_valid
    # The CoT flag is independent of tracking: success follows the body-frame vx alone (0.5 here).
    assert m.success


def test_cost_of_transport_edge_cases():
    assert math.isnan(cost_of_transport(5.0, 0.0, MASS))
    assert math.isnan(cost_of_transport(0.0, 0.0, MASS))
    assert math.isnan(cost_of_transport(5.0, 0.001, MASS, min_distance=0.01))
    with pytest.raises(EvalError, match="mass"):
        cost_of_transport(5.0, 1.0, 0.0)


@pytest.mark.parametrize("vx,cmd,ok", [
    (0.86, 1.0, True),    # |0.86 − 1| = 0.14 ≤ 0.15
    (0.85, 1.0, True),    # exactly on the band edge counts
    (0.84, 1.0, False),   # 0.16 > 0.15
    (2.30, 2.0, True),    # 0.30 ≤ 0.15 · 2.0 = 0.30
    (2.31, 2.0, False),
    (-0.3, -0.3, True),   # negative command: band uses |cmd|
    (0.03, 0.0, True),    # zero command: absolute band 0.05 m/s
    (0.08, 0.0, False),
])
def test_success_band(vx, cmd, ok):
    assert rollout_metrics(make_trace(vx=vx), cmd, MASS).success is ok


def test_warmup_is_excluded_from_tracking():
    vx = np.concatenate([np.zeros(50), np.ones(50)])  # accelerating during the 50 warm-up steps
    m = rollout_metrics(make_trace(vx=vx), 1.0, MASS)
    assert m.mean_vx == pytest.approx(1.0) and m.success
    # With no warm-up the mean is 0.5: a failure at 1.0 m/s.
    m0 = rollout_metrics(make_trace(vx=vx), 1.0, MASS, MetricsConfig(warmup_steps=0))
    assert m0.mean_vx == pytest.approx(0.5) and not m0.success


def test_survived_rollout_shorter_than_warmup_is_an_error():
    with pytest.raises(EvalError, match="warm-up"):
        rollout_metrics(make_trace(T=40), 0.5, MASS)


def test_robustness_mean_skips_warmup_and_nan():
    T = 100
    rob = np.full(T, -5.0)          # warm-up samples: ignored
    rob[50:] = 1.0
    rob[60:70] = np.nan             # unfilled-window samples: skipped
    rob[90:] = 3.0                  # steps 50..99 minus NaNs: 30 × 1.0 + 10 × 3.0 over 40 → 1.5
    tr = make_trace()
    tr = RolloutTrace(torque=tr.torque, joint_vel=tr.joint_vel, torso_xy=tr.torso_xy, vx_body=tr.vx_body,
                      contacts=tr.contacts, done=tr.done, robustness={"track": rob})
    assert rollout_metrics(tr, 0.5, MASS).robustness["track"] == pytest.approx(1.5)


def test_trace_shape_errors_name_the_field():
    tr = make_trace()
    with pytest.raises(EvalError, match=r"torque must have shape \(100, 12\)"):
        RolloutTrace(torque=tr.torque[:, :11], joint_vel=tr.joint_vel, torso_xy=tr.torso_xy,
                     vx_body=tr.vx_body, contacts=tr.contacts, done=tr.done)
    with pytest.raises(EvalError, match="robustness"):
        RolloutTrace(torque=tr.torque, joint_vel=tr.joint_vel, torso_xy=tr.torso_xy, vx_body=tr.vx_body,
                     contacts=tr.contacts, done=tr.done, robustness={"a": np.zeros(3)})


def _rm(cot, survived=True, success=True, vx=1.0, rob=None, flagged=False):
    return RolloutMetrics(energy=1.0, distance=2.0, cot=cot, cot_valid=math.isfinite(cot), survived=survived,
                          steps=500 if survived else 100, mean_vx=vx, success=success, cot_flagged=flagged,
                          robustness=rob or {})


def test_aggregate_speed_means_stds_rates():
    rs = [_rm(1.0, rob={"a": 1.0}), _rm(2.0, rob={"a": 3.0}), _rm(math.nan, survived=False, success=False, vx=0.2)]
    s = aggregate_speed(1.0, rs)
    # CoT over the two valid rollouts: mean 1.5, population std 0.5.
    assert (s.cot_mean, s.cot_std, s.n_cot_valid) == (pytest.approx(1.5), pytest.approx(0.5), 2)
    assert s.survival_rate == pytest.approx(2 / 3) and s.success_rate == pytest.approx(2 / 3)
    # vx: mean of 1.0, 1.0, 0.2 = 0.7333; std = sqrt(((0.2667)²·2 + 0.5333²)/3) = 0.37712
    assert s.vx_mean == pytest.approx(0.733333, rel=1e-5) and s.vx_std == pytest.approx(0.377124, rel=1e-5)
    assert s.robustness == {"a": pytest.approx(2.0)}
    assert s.steps_mean == pytest.approx(1100 / 3)
    assert s.gait_match == gc.NO_GAIT and s.prescribed_gait is None


def test_aggregate_all_invalid_cot_is_nan():
    s = aggregate_speed(0.3, [_rm(math.nan), _rm(math.nan)])
    assert math.isnan(s.cot_mean) and math.isnan(s.cot_std) and s.n_cot_valid == 0


def test_aggregate_needs_rollouts():
    with pytest.raises(EvalError, match="no rollouts"):
        aggregate_speed(1.0, [])


def test_evaluate_speed_with_gait_mg():
    trot = gc.synthesize_contacts((0, 0.5, 0.5, 0), 0.45, 0.36, 500, seed=3)
    traces = [make_trace(T=500, vx=1.0, contacts=trot), make_trace(T=500, vx=1.0, contacts=trot)]
    s = evaluate_speed(1.0, traces, MASS, setting="mg")
    assert s.prescribed_gait == gc.TROT and s.dominant_gait == gc.TROT
    assert s.gait_share == pytest.approx(1.0) and s.gait_match == gc.MATCH_SUCCESS
    assert s.success_rate == 1.0
    # Same trot at 0.5 m/s (walking_trot prescribed, and tracking fails): NA, since nothing tracked.
    s2 = evaluate_speed(0.5, traces, MASS, setting="mg")
    assert s2.prescribed_gait == gc.WALKING_TROT and s2.success_rate == 0.0 and s2.gait_match == gc.MATCH_NA
    # With the NA rule off, trot where walking_trot is prescribed is Partial (same diagonal family) ...
    s3 = evaluate_speed(0.5, traces, MASS, setting="mg", config=MetricsConfig(gait_na_without_success=False))
    assert s3.gait_match == gc.MATCH_PARTIAL
    # ... and Fail under the strict rule.
    strict = MetricsConfig(gait_na_without_success=False, gait=gc.GaitClassifierConfig(trot_family_partial=False))
    assert evaluate_speed(0.5, traces, MASS, setting="mg", config=strict).gait_match == gc.MATCH_FAIL
    # Gait-agnostic: dominant gait still reported, no match label.
    s4 = evaluate_speed(1.0, traces, MASS, setting="ga")
    assert s4.dominant_gait == gc.TROT and s4.gait_match == gc.NO_GAIT


def test_evaluate_speed_all_fallen_is_na():
    traces = [make_trace(T=500, done_at=100), make_trace(T=500, done_at=200)]
    s = evaluate_speed(1.9, traces, MASS, setting="mg")
    assert s.survival_rate == 0.0 and s.dominant_gait is None and s.gait_match == gc.MATCH_NA


def test_from_signals_and_batch_split():
    T, B = 60, 3
    rng = np.random.default_rng(0)
    sig = {"joint_torque": rng.normal(size=(T, B, 12)), "joint_vel": rng.normal(size=(T, B, 12)),
           "vx": rng.normal(size=(T, B)), "contact_fl": rng.random((T, B)) > 0.5,
           "contact_fr": np.zeros((T, B)), "contact_hl": np.ones((T, B)), "contact_hr": np.zeros((T, B)),
           "roll": np.zeros((T, B))}
    xy = rng.normal(size=(T, B, 2))
    done = np.zeros((T, B), bool)
    done[30, 1] = True
    traces = traces_from_batch(sig, xy, done, robustness={"r": np.ones((T, B))}, start_xy=np.zeros((B, 2)))
    assert len(traces) == B
    t1 = traces[1]
    np.testing.assert_array_equal(t1.torque, sig["joint_torque"][:, 1])
    np.testing.assert_array_equal(t1.contacts[:, 0], sig["contact_fl"][:, 1])
    assert t1.contacts[:, 2].all() and not t1.contacts[:, 1].any()
    assert t1.valid_steps == 31 and not t1.survived and traces[0].survived
    with pytest.raises(EvalError, match="contact_hr"):
        RolloutTrace.from_signals({k: v[:, 0] for k, v in sig.items() if k != "contact_hr"}, xy[:, 0], done[:, 0])


def test_trace_npz_roundtrip(tmp_path):
    tr = make_trace()
    tr = RolloutTrace(torque=tr.torque, joint_vel=tr.joint_vel, torso_xy=tr.torso_xy, vx_body=tr.vx_body,
                      contacts=tr.contacts, done=tr.done, robustness={"g/x": np.arange(100.0)}, start_xy=[1, 2])
    p = tr.save_npz(tmp_path / "trace.npz")
    back = RolloutTrace.load_npz(p)
    np.testing.assert_array_equal(back.torque, tr.torque)
    np.testing.assert_array_equal(back.robustness["g/x"], np.arange(100.0))
    np.testing.assert_array_equal(back.start_xy, [1, 2])
    with pytest.raises(EvalError, match="cannot read"):
        RolloutTrace.load_npz(tmp_path / "missing.npz")


class _Model:
    body_mass = np.array([0.0, 5.0, 1.0, 2.5])


def test_robot_mass_skips_world():
    assert robot_mass(_Model()) == pytest.approx(8.5)


def _result():
    s1 = aggregate_speed(0.3, [_rm(1.0, rob={"safe": 0.5}), _rm(math.nan)])
    s2 = aggregate_speed(1.9, [_rm(2.0, survived=False, success=False)], setting="mg")
    return EvalResult(method="GPT-MG", setting="mg", speeds=(s1, s2), horizon=5,
                      protocol={"rollouts": 2, "steps": 500}, meta={"policy": "runs/x"})


def test_eval_result_json_roundtrip_is_strict(tmp_path):
    res = _result()
    text = res.to_json()
    json.loads(text, parse_constant=lambda c: pytest.fail(f"non-strict JSON constant {c}"))
    back = EvalResult.read_json(res.write_json(tmp_path / "metrics.json"))
    assert back.method == "GPT-MG" and back.horizon == 5 and back.protocol["rollouts"] == 2
    assert back.speed(0.3).cot_mean == pytest.approx(1.0) and math.isnan(back.speed(0.3).cot_std) is False
    assert math.isnan(back.speed(0.3).rollouts[1].cot)
    assert back.speed(1.9).gait_match == gc.MATCH_NA
    assert back.speed(0.3).robustness == {"safe": pytest.approx(0.5)}
    assert back.averaged()["cot"] == pytest.approx(1.5)
    assert back.averaged()["survival_rate"] == pytest.approx(0.5)
    with pytest.raises(EvalError, match="no result at cmd_vx = 1"):
        back.speed(1.0)


def test_eval_result_reads_the_old_window_key(tmp_path):
    """metrics.json written before H was renamed ``horizon`` stored it as ``window``: still read."""
    doc = _result().to_dict()
    assert doc["horizon"] == 5 and "window" not in doc
    doc["window"] = doc.pop("horizon")
    assert EvalResult.from_dict(doc).horizon == 5
    (tmp_path / "metrics.json").write_text(json.dumps({**doc, "window": None}, allow_nan=True))
    assert EvalResult.read_json(tmp_path / "metrics.json").horizon is None


def test_eval_result_bad_inputs(tmp_path):
    with pytest.raises(EvalError, match="invalid JSON"):
        EvalResult.from_json("{", source="x.json")
    with pytest.raises(EvalError, match="schema"):
        EvalResult.from_json('{"method": "a"}')
    with pytest.raises(EvalError, match="setting"):
        EvalResult(method="a", setting="xx", speeds=())
    with pytest.raises(EvalError, match="cannot read"):
        EvalResult.read_json(tmp_path / "nope.json")


def test_eval_result_csv(tmp_path):
    p = _result().write_csv(tmp_path / "metrics.csv")
    lines = p.read_text().splitlines()
    assert lines[0] == ("method,setting,horizon,cmd_vx,n_rollouts,cot_mean,cot_std,n_cot_valid,n_cot_flagged,"
                        "cot_flagged,survival_rate,success_rate,vx_mean,vx_std,energy_mean,distance_mean,steps_mean,"
                        "prescribed_gait,dominant_gait,gait_share,gait_match,rob/safe")
    # 0.3 m/s: CoT 1.0 ± 0.0 from one valid rollout, none flagged; ga-prescribed gait empty; rob/safe 0.5.
    assert lines[1] == "GPT-MG,mg,5,0.3,2,1.0,0.0,1,0,False,1.0,1.0,1.0,0.0,1.0,2.0,500.0,,,,—,0.5"
    assert lines[2].startswith("GPT-MG,mg,5,1.9,1,2.0,0.0,1,0,False,0.0,0.0,")
    assert not list(tmp_path.glob(".*tmp"))  # the atomic write left no temp file


def test_public_api_names_resolve():
    for name in ev.__all__:
        assert getattr(ev, name) is not None, name
    with pytest.raises(AttributeError):
        ev.no_such_thing  # noqa: B018


def _xy_trace(xy, torque=2.0, vel=0.5, T=100):
    """Constant torque/velocity on all 12 joints (12 · |τ q̇| W per step), torso at ``xy`` [T, 2], reset at 0."""
    return RolloutTrace(torque=np.full((T, 12), torque), joint_vel=np.full((T, 12), vel), torso_xy=xy,
                        vx_body=np.full(T, 0.5), contacts=np.ones((T, 4), bool), done=np.zeros(T, bool),
                        start_xy=np.zeros(2))


def test_cot_uses_net_displacement_and_flags_out_and_back():
    # x rises 0.01 m per step for steps 0..59 (x_59 = 0.60), then falls 0.01 m per step (x_99 = 0.20).
    step = np.where(np.arange(100) < 60, 0.01, -0.01)
    tr = _xy_trace(np.stack([np.cumsum(step), np.zeros(100)], axis=1))
    m = rollout_metrics(tr, 0.5, MASS)
    # Path length 1.0 m, but the net displacement from the reset position (0, 0) is 0.20 m.
    assert ev.metrics.path_length(tr) == pytest.approx(1.0)
    assert m.distance == pytest.approx(0.20)
    # E = 12 W · 100 · 0.02 s = 24 J; CoT = 24 / (10 · 9.81 · 0.20) = 1.2232416 (the path would give 0.2446).
    assert m.cot == pytest.approx(1.2232416, rel=1e-7) and m.cot_valid
    # Commanded distance 0.5 m/s · 100 · 0.02 s = 1.0 m; 0.20 < 0.5 m: flagged.
    assert ev.metrics.commanded_distance(tr, 0.5) == pytest.approx(1.0)
    assert m.cot_flagged


def test_sway_without_progress_is_flagged():
    # Standing and swaying sideways: y = −0.02, +0.02, ... m, x still. Path: 0.02 m from the reset point
    # (0, 0), then 99 segments of 0.04 m = 3.98 m; net displacement |y_99| = 0.02 m.
    y = np.where(np.arange(100) % 2 == 0, -0.02, 0.02)
    tr = _xy_trace(np.stack([np.zeros(100), y], axis=1))
    m = rollout_metrics(tr, 0.5, MASS)
    assert ev.metrics.path_length(tr) == pytest.approx(3.98)
    assert m.distance == pytest.approx(0.02)
    # CoT = 24 / (98.1 · 0.02) = 12.232416: large, and flagged (0.02 m < half of 1.0 m).
    assert m.cot == pytest.approx(12.232416, rel=1e-7) and m.cot_flagged


def test_straight_diagonal_path_cot_by_hand():
    # τ = 3, q̇ = 0.4 on 12 joints: 14.4 W; E = 14.4 · 100 · 0.02 = 28.8 J.
    # 100 steps of (0.003, 0.004) m = 0.005 m each: d = 0.5 m (a 3-4-5 triangle).
    xy = np.stack([0.003 * (np.arange(100) + 1), 0.004 * (np.arange(100) + 1)], axis=1)
    tr = _xy_trace(xy, torque=3.0, vel=0.4)
    m = rollout_metrics(tr, 0.25, MASS)
    assert m.energy == pytest.approx(28.8) and m.distance == pytest.approx(0.5)
    # CoT = 28.8 / (10 · 9.81 · 0.5) = 0.58715596
    assert m.cot == pytest.approx(0.58715596, rel=1e-7)
    # At 0.25 m/s the commanded distance is 0.25 · 2 s = 0.5 m; 0.5 ≥ 0.25: comparable.
    assert not m.cot_flagged
    # At 0.6 m/s it is 1.2 m; 0.5 < 0.6: flagged (same CoT value).
    m2 = rollout_metrics(tr, 0.6, MASS)
    assert m2.cot == pytest.approx(m.cot) and m2.cot_flagged
    # The share is a MetricsConfig constant: at 0.4 of the commanded distance (0.48 m) 0.5 m passes.
    assert not rollout_metrics(tr, 0.6, MASS, MetricsConfig(cot_min_distance_share=0.4)).cot_flagged
    # Without the reset position the 99 segments span 1.98 s: 0.6 · 1.98 = 1.188 m commanded.
    tr0 = RolloutTrace(torque=tr.torque, joint_vel=tr.joint_vel, torso_xy=xy, vx_body=tr.vx_body,
                       contacts=tr.contacts, done=tr.done)
    assert ev.metrics.commanded_distance(tr0, 0.6) == pytest.approx(1.188)
    assert ev.metrics.commanded_distance(tr0, -0.6) == pytest.approx(1.188)  # |cmd|


def test_zero_command_is_never_flagged_and_termination_limits_the_commanded_distance():
    tr = _xy_trace(np.zeros((100, 2)) + [0.01, 0.0])
    assert not rollout_metrics(tr, 0.0, MASS).cot_flagged  # commanded distance 0
    # Terminated at step 9 (10 valid steps) after 0.1 m: commanded 1.0 · 10 · 0.02 = 0.2 m, half 0.1 m.
    xy = np.stack([0.01 * (np.arange(100) + 1), np.zeros(100)], axis=1)
    done = np.zeros(100, bool)
    done[9:] = True
    tr = RolloutTrace(torque=np.ones((100, 12)), joint_vel=np.ones((100, 12)), torso_xy=xy, vx_body=np.ones(100),
                      contacts=np.ones((100, 4), bool), done=done, start_xy=np.zeros(2))
    m = rollout_metrics(tr, 1.0, MASS)
    assert m.distance == pytest.approx(0.1) and not m.cot_flagged  # 0.1 m is not below 0.1 m
    assert rollout_metrics(tr, 1.2, MASS).cot_flagged  # half of 0.24 m is 0.12 m > 0.1 m
    with pytest.raises(EvalError, match="cmd_vx must be finite"):
        rollout_metrics(tr, math.nan, MASS)
    with pytest.raises(EvalError, match="cot_min_distance_share"):
        MetricsConfig(cot_min_distance_share=1.5)


def test_speed_cot_leaves_flagged_rollouts_out_unless_most_are_flagged():
    ok = [_rm(1.0), _rm(2.0), _rm(3.0)]
    # 3 comparable + 2 flagged: mean over the comparable ones = 2.0, std = sqrt((1 + 0 + 1) / 3) = 0.8164966.
    s = aggregate_speed(1.0, ok + [_rm(10.0, flagged=True), _rm(20.0, flagged=True)])
    assert (s.cot_mean, s.cot_std) == (pytest.approx(2.0), pytest.approx(0.8164966))
    assert (s.n_cot_valid, s.n_cot_flagged, s.cot_flagged) == (5, 2, False)
    assert s.cot_flagged_share == pytest.approx(0.4)
    # Exactly half flagged (2 of 4): still the comparable ones, mean (1 + 3) / 2 = 2.0, unmarked.
    s = aggregate_speed(1.0, [_rm(1.0), _rm(3.0), _rm(10.0, flagged=True), _rm(20.0, flagged=True)])
    assert s.cot_mean == pytest.approx(2.0) and not s.cot_flagged
    # 1 comparable + 2 flagged: most flagged, mean over all three = 31 / 3 = 10.333333, marked.
    s = aggregate_speed(1.0, [_rm(1.0), _rm(10.0, flagged=True), _rm(20.0, flagged=True)])
    assert s.cot_mean == pytest.approx(10.333333) and s.cot_flagged and s.n_cot_flagged == 2
    # A NaN CoT (no displacement at all) counts in neither.
    s = aggregate_speed(1.0, [_rm(math.nan, flagged=True), _rm(2.0)])
    assert (s.cot_mean, s.n_cot_valid, s.n_cot_flagged, s.cot_flagged) == (pytest.approx(2.0), 1, 0, False)


def test_cot_flags_roundtrip_and_old_files_load_with_defaults():
    s = aggregate_speed(1.0, [_rm(1.0), _rm(10.0, flagged=True), _rm(20.0, flagged=True)])
    res = EvalResult(method="m", setting="ga", speeds=(s,))
    d = json.loads(res.to_json())
    assert d["speeds"][0]["n_cot_flagged"] == 2 and d["speeds"][0]["cot_flagged"] is True
    assert [r["cot_flagged"] for r in d["speeds"][0]["rollouts"]] == [False, True, True]
    back = EvalResult.from_dict(d).speeds[0]
    assert back.cot_flagged and back.n_cot_flagged == 2 and back.rollouts[1].cot_flagged
    # A file written before the flag: no n_cot_flagged / cot_flagged keys → 0 and False.
    for sp in d["speeds"]:
        del sp["n_cot_flagged"], sp["cot_flagged"]
        for r in sp["rollouts"]:
            del r["cot_flagged"]
    old = EvalResult.from_dict(d).speeds[0]
    assert old.n_cot_flagged == 0 and not old.cot_flagged and not any(r.cot_flagged for r in old.rollouts)


def test_averaged_cot_flag_is_the_share_of_marked_speeds():
    marked = aggregate_speed(1.0, [_rm(10.0, flagged=True)])
    plain = aggregate_speed(0.5, [_rm(1.0)])
    empty = aggregate_speed(2.0, [_rm(math.nan)])
    a = EvalResult(method="m", setting="ga", speeds=(marked, plain, empty)).averaged()
    # CoT (10 + 1) / 2 = 5.5 over the two speeds with a CoT, one of them marked: 0.5.
    assert a["cot"] == pytest.approx(5.5) and a["cot_flagged"] == pytest.approx(0.5)
    assert math.isnan(EvalResult(method="m", setting="ga", speeds=(empty,)).averaged()["cot_flagged"])
