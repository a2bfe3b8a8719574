"""The MJX evaluation protocol on a tiny evaluation (scripted expert, 2 rollouts, 60 steps).

References: the metrics are recomputed with NumPy loops from the recorded per-step signals, and a
spec's robustness with a hand-written sliding minimum.
"""

from __future__ import annotations

import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from specloco.env import rollout as engine
from specloco.eval import rollout as ro
from specloco.eval.errors import EvalError
from specloco.eval.metrics import GRAVITY, EvalResult
from specloco.experts import ExpertError, oracle_actor, policy_actor, resolve_actor, scripted_actor
from specloco.train import load_policy, preset
from specloco.train.checkpoints import save_policy_file
from specloco.train.policy import network_meta
from specloco.train.networks import initial_params

SPEEDS = (0.5, 1.9)
CFG = ro.EvalConfig(setting="mg", speeds=SPEEDS, rollouts=2, steps=60, warmup=10, seed=3)


@pytest.fixture(scope="session")
def env():
    return ro.make_env("mg")


@pytest.fixture(scope="session")
def scripted_run(env):
    return ro.evaluate(scripted_actor(), CFG, env=env, progress=False)


@pytest.fixture(scope="session")
def records(env):
    """Raw arrays of both speeds (the same compiled rollout as ``scripted_run``)."""
    actor = scripted_actor()
    return {vx: ro.rollout_speed(env, actor, vx, CFG) for vx in SPEEDS}


def test_record_shapes_and_frozen_after_done(records):
    for vx, rec in records.items():
        assert rec.qpos.shape == (60, 2, 19)
        assert rec.done.shape == (60, 2)
        assert rec.signals["joint_torque"].shape == (60, 2, 12)
        assert rec.start_xy.shape == (2, 2)
        # done marks at most the terminating step of each rollout
        assert (rec.done.sum(axis=0) <= 1).all()
        for b in range(2):
            hit = np.flatnonzero(rec.done[:, b])
            if hit.size:  # after termination the state is frozen
                t = hit[0]
                np.testing.assert_array_equal(rec.qpos[t:, b], np.broadcast_to(rec.qpos[t, b], rec.qpos[t:, b].shape))
        np.testing.assert_allclose(rec.signals["vx_cmd"], vx, atol=1e-6)
        np.testing.assert_allclose(rec.signals["vy_cmd"], 0.0, atol=1e-6)


def test_rollouts_differ_by_seed_and_share_keys_across_speeds(records, env):
    rec = records[0.5]
    # initial joint-angle perturbation differs between rollouts (|U[-0.05, 0.05]| offsets)
    assert not np.allclose(rec.qpos[0, 0, 7:], rec.qpos[0, 1, 7:])
    # common random numbers: rollout i starts from the same perturbed pose at every speed, so the first
    # step's joint torques only differ through the command; the reset positions are identical
    np.testing.assert_array_equal(records[0.5].start_xy, records[1.9].start_xy)
    # deterministic: the same config reproduces the same rollout
    again = ro.rollout_speed(env, scripted_actor(), 0.5, CFG)
    np.testing.assert_array_equal(again.qpos, rec.qpos)


def test_metrics_match_numpy_reference(scripted_run, records, env):
    mass = float(np.sum(env.mj_model.body_mass[1:]))
    for s, vx in zip(scripted_run.result.speeds, SPEEDS):
        rec = records[vx]
        tau = rec.signals["joint_torque"].astype(np.float64)
        qd = rec.signals["joint_vel"].astype(np.float64)
        xy = rec.qpos[:, :, :2].astype(np.float64)
        assert s.n_rollouts == 2
        cots, vxs, surv = [], [], []
        for b in range(2):
            hit = np.flatnonzero(rec.done[:, b])
            n = hit[0] + 1 if hit.size else 60
            e = 0.0
            for t in range(n):
                for j in range(12):
                    e += abs(tau[t, b, j] * qd[t, b, j]) * 0.02
            # d: net displacement from the reset position to the last valid position (not the path).
            d = math.hypot(*(xy[n - 1, b] - rec.start_xy[b].astype(np.float64)))
            flagged = d < 0.5 * vx * n * 0.02  # less than half of the commanded distance
            cots.append((e / (mass * GRAVITY * d), flagged))
            vxs.append(float(np.mean(rec.signals["vx"][10:n, b])))
            surv.append(not hit.size)
            r = s.rollouts[b]
            assert r.energy == pytest.approx(e, rel=1e-6)
            assert r.distance == pytest.approx(d, rel=1e-6)
            assert r.cot_flagged is flagged
            assert r.steps == n
            assert r.success == (surv[-1] and abs(vxs[-1] - vx) <= 0.15 * vx + 1e-9)
        # The speed's CoT leaves flagged rollouts out unless most are flagged (then it averages all).
        n_flagged = sum(f for _, f in cots)
        used = [c for c, f in cots if 2 * n_flagged > len(cots) or not f]
        assert s.n_cot_flagged == n_flagged
        assert s.cot_mean == pytest.approx(np.mean(used), rel=1e-6)
        assert s.cot_std == pytest.approx(np.std(used), rel=1e-5, abs=1e-9)
        assert s.vx_mean == pytest.approx(np.mean(vxs), rel=1e-6)
        assert s.survival_rate == pytest.approx(np.mean(surv))
        assert s.prescribed_gait == ("walking_trot" if vx <= 0.7 else "bound")


def test_example_trace_is_rollout_zero(scripted_run, records):
    for (trace, qpos, signals), vx in zip(scripted_run.examples, SPEEDS):
        np.testing.assert_array_equal(qpos, records[vx].qpos[:, 0].astype(np.float32))
        np.testing.assert_allclose(trace.vx_body, records[vx].signals["vx"][:, 0])
        assert set(signals) == set(records[vx].signals)


def test_oracle_with_scripted_experts_equals_the_scripted_expert(env, scripted_run):
    oracle = oracle_actor(None, obs_size=env.observation_size, rollouts=2)
    res = ro.evaluate(oracle, CFG, env=env, progress=False).result
    assert res.method == "Expert Oracle"
    for a, b in zip(res.speeds, scripted_run.result.speeds):
        assert a.cot_mean == b.cot_mean and a.survival_rate == b.survival_rate and a.vx_mean == b.vx_mean


def test_write_and_reload_eval_dir(scripted_run, tmp_path):
    ro.write_eval_dir(scripted_run, tmp_path / "ev")
    back = EvalResult.read_json(tmp_path / "ev" / "metrics.json")
    assert [s.cmd_vx for s in back.speeds] == list(SPEEDS)
    assert back.protocol["rollouts"] == 2 and back.protocol["deterministic"] is True
    trace, qpos = ro.load_example(tmp_path / "ev", 1.9)
    assert qpos.shape == (60, 19) and trace.steps == 60
    assert (tmp_path / "ev" / "metrics.csv").read_text().startswith("method,setting,horizon,cmd_vx")


SPEC_SET = """\
specloco_spec_set: 1
name: tiny
setting: mg
horizon: 5
specs:
  - name: track
    group: tracking
    formula: "G[0,H](abs(vx - vx_cmd) <= eps)"
    params: {eps: {value: 0.3}}
  - name: bound_only
    group: pattern
    mode: bound
    formula: "G[0,H](contact_count <= k)"
    params: {k: {value: 3.0}}
"""


def test_spec_robustness_matches_sliding_minimum(records, tmp_path):
    path = tmp_path / "tiny.yaml"
    path.write_text(SPEC_SET)
    sr = ro.SpecRobustness.load(path, "mg")
    assert sr.horizon == 5
    rob = sr.evaluate(records[0.5])
    assert set(rob) == {"track"}  # the bound-mode spec is not judged at a walking-trot speed
    assert set(sr.evaluate(records[1.9])) == {"track", "bound_only"}
    sig = records[0.5].signals
    z = 0.3 - np.abs(sig["vx"] - sig["vx_cmd"])  # [T, R]
    ref = np.stack([z[max(0, t - 5): t + 1].min(axis=0) for t in range(60)])  # window [t-5, t]
    np.testing.assert_allclose(rob["track"], ref, rtol=1e-5, atol=1e-6)


def test_spec_robustness_errors(tmp_path):
    with pytest.raises(EvalError, match="not fitted"):
        ro.SpecRobustness.load("human-mg", "mg")
    with pytest.raises(EvalError, match="setting 'mg'"):
        path = tmp_path / "tiny.yaml"
        path.write_text(SPEC_SET)
        ro.SpecRobustness.load(path, "ga")


@pytest.mark.parametrize("kw, match", [
    ({"speeds": ()}, "no speeds"),
    ({"rollouts": 0}, "rollouts"),
    ({"steps": 40, "warmup": 50}, "warm-up"),
    ({"setting": "xx"}, "setting"),
    ({"init_noise": -1.0}, "init_noise"),
    ({"speeds": (float("nan"),)}, "finite"),
])
def test_config_errors(kw, match):
    with pytest.raises(EvalError, match=match):
        ro.EvalConfig(**kw)


def test_stochastic_scripted_is_an_error(env):
    with pytest.raises(EvalError, match="stochastic"):
        ro.evaluate(scripted_actor(), ro.EvalConfig(setting="mg", speeds=(0.5,), rollouts=2, steps=60, warmup=10,
                                                       stochastic=True), env=env, progress=False)


def test_regime_of():
    assert [ro.regime_of(v) for v in (0.0, 0.7, 0.71, 1.7, 1.71, -2.0)] == [
        "walking_trot", "walking_trot", "trot", "trot", "bound", "bound"]


# --- trained-policy controllers (untrained networks written in the training stage's policy format)


def _policy_dir(path, seed, setting="mg"):
    cfg = preset("smoke")
    obs = 510 if setting == "mg" else 465
    params = initial_params(cfg, obs, 12, seed)
    meta = {"network": network_meta(obs, 12, cfg.policy_hidden_layer_sizes, cfg.value_hidden_layer_sizes,
                                    cfg.normalize_observations), "setting": setting, "step": 0, "reward": "heuristic"}
    path.mkdir(parents=True)
    save_policy_file(path / "policy.msgpack", params, meta)
    return path


@pytest.fixture(scope="session")
def policy_dirs(tmp_path_factory):
    root = tmp_path_factory.mktemp("policies")
    return [_policy_dir(root / f"p{k}", k) for k in range(2)]


@pytest.mark.slow  # a pooled two-policy evaluation: ~45 s of compiling on 2 cores
def test_hoisted_policy_matches_the_policy_and_shares_one_compile(policy_dirs, env):
    a0 = policy_actor(policy_dirs[0], obs_size=env.observation_size, rollouts=2)
    a1 = policy_actor(policy_dirs[1], obs_size=env.observation_size, rollouts=2)
    assert a0.signature == a1.signature and a0.setting == "mg"
    obs = jax.random.normal(jax.random.PRNGKey(0), (2, env.observation_size))
    state = type("S", (), {"obs": obs})()
    for actor, d in zip((a0, a1), policy_dirs):
        _, act = actor.act(actor.consts, jnp.zeros(2), state, None)
        np.testing.assert_allclose(np.asarray(act), np.asarray(load_policy(d)(obs)), rtol=1e-6, atol=1e-6)
    cfg = ro.EvalConfig(setting="mg", speeds=(1.0,), rollouts=2, steps=60, warmup=10)
    before = len(engine._cache(env))
    run = ro.evaluate([a0, a1], cfg, method="pooled", env=env, progress=False)
    assert len(engine._cache(env)) == before + 1  # two policies, one compiled rollout
    s = run.result.speeds[0]
    assert s.n_rollouts == 4 and run.result.meta["controllers"][1]["name"] == "p1"


def test_policy_of_the_other_setting_is_rejected(tmp_path, env):
    d = _policy_dir(tmp_path / "ga", 0, setting="ga")
    with pytest.raises(ExpertError, match="does not accept observations"):
        policy_actor(d, obs_size=env.observation_size, rollouts=2)


def test_oracle_switches_experts_by_commanded_regime(policy_dirs, env):
    o = oracle_actor({"trot": str(policy_dirs[0])}, obs_size=env.observation_size, rollouts=3)
    assert o.resolve(0.5).kind == "scripted" and o.resolve(1.0).kind == "policy" and o.resolve(2.0).kind == "scripted"
    assert o.meta["experts"]["walking_trot"] == "scripted"
    # in-graph switching: each row gets the action of its command's regime's expert
    cmds = jnp.array([[0.5, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]])
    home = jnp.asarray(env.mj_model.key_qpos[0], jnp.float32)
    pipeline = type("D", (), {"qpos": jnp.tile(home, (3, 1)), "qvel": jnp.zeros((3, 18))})()
    state = type("S", (), {"obs": jnp.zeros((3, env.observation_size)), "pipeline_state": pipeline,
                           "info": {"command": cmds}})()
    carry = o.init(o.consts, None, cmds, state)
    _, act = o.act(o.consts, carry, state, None)
    scripted, policy = o.for_speed(0.5), o.for_speed(1.0)
    _, a_s = scripted.act(scripted.consts, scripted.init(None, None, cmds, state), state, None)
    _, a_p = policy.act(policy.consts, None, state, None)
    np.testing.assert_allclose(np.asarray(act), np.asarray(jnp.stack([a_s[0], a_p[1], a_s[2]])), atol=1e-6)
    with pytest.raises(ExpertError, match="unknown regime"):
        oracle_actor({"gallop": "scripted"}, obs_size=env.observation_size, rollouts=3)


def test_stochastic_policy_actor_samples_with_the_step_key(policy_dirs, env):
    a = policy_actor(policy_dirs[0], obs_size=env.observation_size, rollouts=2, stochastic=True)
    det = policy_actor(policy_dirs[0], obs_size=env.observation_size, rollouts=2)
    assert a.signature != det.signature and a.meta["deterministic"] is False
    state = type("S", (), {"obs": jnp.zeros((2, env.observation_size))})()
    _, x = a.act(a.consts, jnp.zeros(2), state, jax.random.PRNGKey(1))
    _, y = a.act(a.consts, jnp.zeros(2), state, jax.random.PRNGKey(2))
    _, z = det.act(det.consts, jnp.zeros(2), state, None)
    assert not np.allclose(np.asarray(x), np.asarray(y))
    assert np.all(np.abs(np.asarray(x)) <= 1.0) and not np.allclose(np.asarray(x), np.asarray(z))


def test_references_resolve_to_the_same_actors(policy_dirs, env):
    """``policy:RUN_DIR`` and a bare run directory name one policy; ``oracle:`` items set its experts."""
    a = resolve_actor(f"policy:{policy_dirs[0]}", obs_size=env.observation_size, rollouts=2)
    b = resolve_actor(str(policy_dirs[0]), obs_size=env.observation_size, rollouts=2)
    assert a.kind == b.kind == "policy" and a.signature == b.signature and a.name == policy_dirs[0].name
    o = resolve_actor(f"oracle:trot={policy_dirs[1]}", obs_size=env.observation_size, rollouts=2)
    assert o.kind == "oracle" and o.resolve(1.0).meta["policy"] == str(policy_dirs[1].resolve())
    s = resolve_actor("expert:scripted", obs_size=env.observation_size, rollouts=2)
    assert s.kind == "scripted" and s.signature == scripted_actor().signature
    with pytest.raises(ExpertError, match="not a directory"):
        policy_actor(policy_dirs[0] / "missing", obs_size=env.observation_size, rollouts=2)
