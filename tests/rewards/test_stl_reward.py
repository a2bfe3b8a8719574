"""The STL reward: hand-computed group terms, gating, penalty, typed rejections, online == offline."""

from __future__ import annotations

import dataclasses
import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from specloco.rewards.base import RewardError
from specloco.rewards.registry import make_reward
from specloco.rewards.stl import STLReward, STLRewardConfig
from specloco.stl import (
    ParamRule, SpecSet, UnboundParameterError, UnknownSignalError, WindowError, bundled_spec_sets,
    load_spec_set,
)
from specloco.stl.specset import spec_set_from_dict
from specloco.vocab import GAITS

SHAPES = {"roll": (), "vx": (), "vx_cmd": (), "p_diag2": (), "p_flight": (), "joint_torque": (3,)}


def small_set(**overrides) -> SpecSet:
    raw = {
        "name": "small", "setting": "mg", "horizon": 2,
        "specs": [
            {"name": "roll", "group": "safety", "formula": "G[0,H](abs(roll) <= r)", "params": {"r": 0.3}},
            {"name": "torque", "group": "safety", "formula": "abs(joint_torque) <= t", "params": {"t": 1.0}},
            {"name": "track", "group": "tracking", "formula": "abs(vx - vx_cmd) <= e", "params": {"e": 0.2}},
            {"name": "trot", "group": "pattern", "mode": "trot", "formula": "p_diag2 >= d", "params": {"d": 0.5}},
            {"name": "bound", "group": "pattern", "mode": "bound", "formula": "p_flight >= f", "params": {"f": 0.1}},
        ],
    }
    raw.update(overrides)
    return spec_set_from_dict(raw)


def signals(roll=0.0, vx=0.0, vx_cmd=0.0, p_diag2=0.0, p_flight=0.0, tau=(0.0, 0.0, 0.0)):
    return {"roll": jnp.float32(roll), "vx": jnp.float32(vx), "vx_cmd": jnp.float32(vx_cmd),
            "p_diag2": jnp.float32(p_diag2), "p_flight": jnp.float32(p_flight), "joint_torque": jnp.asarray(tau, jnp.float32)}


def test_hand_computed_reward_exact_groups():
    cfg = STLRewardConfig(group_semantics="exact", weights={"safety": 1.0, "tracking": 2.0, "pattern": 0.5},
                          alphas={"safety": 0.5, "tracking": 1.0, "pattern": 1.0}, termination_penalty=3.0,
                          step_scale=1.0)
    reward = STLReward(small_set(), cfg, signal_shapes=SHAPES)
    state = reward.init({})
    sig = signals(roll=0.1, vx=0.9, vx_cmd=1.0, p_diag2=0.8, p_flight=0.0, tau=(0.5, -0.7, 0.2))
    state, r, m = reward(state, sig, {"gait_mode": 1, "done": 0.0})
    # roll: 0.3-0.1 = 0.2 ; torque: min(1-0.5, 1-0.7, 1-0.2) = 0.3 -> safety = min = 0.2 -> 1*tanh(0.2/0.5)
    # tracking: 0.2 - 0.1 = 0.1 -> 2*tanh(0.1) ; pattern (trot mode): 0.8-0.5 = 0.3 -> 0.5*tanh(0.3)
    expected = math.tanh(0.4) + 2 * math.tanh(0.1) + 0.5 * math.tanh(0.3)
    assert float(r) == pytest.approx(expected, rel=1e-5)
    assert float(m["stl/torque"]) == pytest.approx(0.3, rel=1e-5)
    assert float(m["stl_group/pattern"]) == pytest.approx(0.5 * math.tanh(0.3), rel=1e-5)
    # bound mode: the trot spec no longer counts; p_flight 0 - 0.1 = -0.1 ; termination penalty 3
    _, r2, m2 = reward(state, sig, {"gait_mode": 2, "done": 1.0})
    assert float(m2["stl_group/pattern"]) == pytest.approx(0.5 * math.tanh(-0.1), rel=1e-5)
    assert float(r2) == pytest.approx(math.tanh(0.4) + 2 * math.tanh(0.1) + 0.5 * math.tanh(-0.1) - 3.0, rel=1e-5)
    # walking-trot mode: no pattern spec counts -> the group contributes 0
    _, _, m3 = reward(state, sig, {"gait_mode": 0, "done": 0.0})
    assert float(m3["stl_group/pattern"]) == 0.0


def test_default_scale_penalty_and_clip_are_the_paper_codes():
    # clip(0.02 * sum_g tanh(rho_g) - 1.6 * done, -100, 1000), alpha = w = 1
    reward = STLReward(small_set(), STLRewardConfig(group_semantics="exact"), signal_shapes=SHAPES)
    sig = signals(roll=0.1, vx=0.9, vx_cmd=1.0, p_diag2=0.8, tau=(0.5, -0.7, 0.2))
    _, r, _ = reward(reward.init({}), sig, {"gait_mode": 1, "done": 1.0})
    # safety min(0.2, 0.3) = 0.2, tracking 0.1, pattern 0.3
    expected = 0.02 * (math.tanh(0.2) + math.tanh(0.1) + math.tanh(0.3)) - 1.6
    assert float(r) == pytest.approx(expected, rel=1e-5)
    assert reward.step_bounds() == pytest.approx((-0.06, 0.06))
    clipped = STLReward(small_set(), STLRewardConfig(reward_clip=(-0.5, 0.5)), signal_shapes=SHAPES)
    _, r, _ = clipped(clipped.init({}), sig, {"gait_mode": 1, "done": 1.0})
    assert float(r) == -0.5


def test_survival_margin():
    from specloco.rewards.stl import survival_margin

    # worst step -0.06 at gamma 0.955: staying alive forever is worth -0.06 / 0.045 = -1.333; falling costs 1.6
    assert survival_margin(-0.06, 1.6, 0.955) == pytest.approx(1.6 - 1.3333333, rel=1e-6)
    # at gamma 0.99 it is worth -6: a penalty of 1.6 lets the policy gain by falling
    assert survival_margin(-0.06, 1.6, 0.99) == pytest.approx(-4.4, rel=1e-6)
    assert survival_margin(-0.06, 0.0, 0.955) < 0  # no penalty: falling is the best answer to negative robustness


def test_shared_spec_counts_only_in_its_active_modes():
    raw = small_set().to_dict()
    raw["specs"][0]["active_modes"] = ["walking_trot", "trot"]  # roll limit: inactive in bound
    reward = STLReward(spec_set_from_dict(raw), STLRewardConfig(group_semantics="exact", step_scale=1.0),
                       signal_shapes=SHAPES)
    sig = signals(roll=0.25, tau=(0.0, 0.0, 0.0))  # roll margin 0.05, torque margin 1
    _, _, m_trot = reward(reward.init({}), sig, {"gait_mode": 1, "done": 0.0})
    _, _, m_bound = reward(reward.init({}), sig, {"gait_mode": 2, "done": 0.0})
    assert float(m_trot["stl_group/safety"]) == pytest.approx(math.tanh(0.05), rel=1e-5)  # min(0.05, 1)
    assert float(m_bound["stl_group/safety"]) == pytest.approx(math.tanh(1.0), rel=1e-5)  # torque only


def test_per_regime_parameter_takes_the_commanded_modes_value():
    raw = small_set().to_dict()
    raw["specs"][2]["params"]["e"] = {"value": 0.7, "values": {"walking_trot": 0.1, "trot": 0.3, "bound": 0.7}}
    reward = STLReward(spec_set_from_dict(raw), STLRewardConfig(group_semantics="exact", step_scale=1.0),
                       signal_shapes=SHAPES)
    sig = signals(vx=0.0, vx_cmd=0.5)  # standing under a 0.5 m/s command: |vx - vx_cmd| = 0.5
    got = {mode: float(reward(reward.init({}), sig, {"gait_mode": mode, "done": 0.0})[2]["stl/track"])
           for mode in (-1, 0, 1, 2)}
    # walking_trot 0.1 - 0.5 = -0.4; trot 0.3 - 0.5 = -0.2; bound 0.7 - 0.5 = 0.2; no mode: value 0.7 -> 0.2
    assert got == pytest.approx({-1: 0.2, 0: -0.4, 1: -0.2, 2: 0.2}, abs=1e-6)
    assert reward.describe()[2]["params"]["e"] == pytest.approx({"walking_trot": 0.1, "trot": 0.3, "bound": 0.7})


def test_spec_scales_divide_the_robustness_before_the_groups_min():
    raw = small_set().to_dict()
    raw["specs"][0]["scale"] = 0.1   # roll: margin 0.2 rad -> 2 units
    raw["specs"][1]["scale"] = 10.0  # torque: margin 0.3 N·m -> 0.03 units
    raw["specs"][2]["scale"] = 0.5   # tracking: margin 0.1 -> 0.2 units
    spec_set = spec_set_from_dict(raw)
    sig = signals(roll=0.1, vx=0.9, vx_cmd=1.0, p_diag2=0.8, tau=(0.5, -0.7, 0.2))
    cfg = STLRewardConfig(group_semantics="exact", step_scale=1.0)
    scaled = STLReward(spec_set, cfg, signal_shapes=SHAPES)
    _, r, m = scaled(scaled.init({}), sig, {"gait_mode": 1, "done": 0.0})
    # safety = min(2, 0.03) = 0.03: the torque margin now decides, not the roll's raw 0.2 < 0.3
    assert float(m["stl_group/safety"]) == pytest.approx(math.tanh(0.03), rel=1e-5)
    assert float(m["stl_group/tracking"]) == pytest.approx(math.tanh(0.2), rel=1e-5)
    assert float(m["stl/roll"]) == pytest.approx(0.2, rel=1e-5)  # logged unscaled
    # the pattern spec has no scale: 1, so 0.8 - 0.5 = 0.3
    assert float(r) == pytest.approx(math.tanh(0.03) + math.tanh(0.2) + math.tanh(0.3), rel=1e-5)
    raw_units = STLReward(spec_set, dataclasses.replace(cfg, spec_scale="none"), signal_shapes=SHAPES)
    _, _, m = raw_units(raw_units.init({}), sig, {"gait_mode": 1, "done": 0.0})
    assert float(m["stl_group/safety"]) == pytest.approx(math.tanh(0.2), rel=1e-5)  # min(0.2, 0.3)
    assert [d["scale"] for d in scaled.describe()] == [0.1, 10.0, 0.5, 1.0, 1.0]
    with pytest.raises(RewardError, match="spec_scale must be one of fitted, none, got 'raw'"):
        STLRewardConfig(spec_scale="raw")


def test_group_softmin_matches_paper_formula():
    reward = STLReward(small_set(), STLRewardConfig(group_semantics="softmin:2"), signal_shapes=SHAPES)
    sig = signals(roll=0.1, tau=(0.5, -0.7, 0.2))
    _, _, m = reward(reward.init({}), sig, {"gait_mode": 0})
    z = np.array([0.2, 0.3])  # roll margin, torque margin
    w = np.exp(-2 * z) / np.exp(-2 * z).sum()
    assert float(m["stl_group/safety"]) == pytest.approx(math.tanh(float((w * z).sum())), rel=1e-5)


def test_window_history_and_horizon_override():
    reward = STLReward(small_set(), STLRewardConfig(group_semantics="exact", horizon=1), signal_shapes=SHAPES)
    st = reward.init({})
    values = []
    for roll in (0.0, 0.25, 0.0, 0.0):
        st, _, m = reward(st, signals(roll=roll), {"gait_mode": 0})
        values.append(float(m["stl/roll"]))
    # H=1: window of 2 samples -> 0.3, 0.05, 0.05, 0.3
    np.testing.assert_allclose(values, [0.3, 0.05, 0.05, 0.3], atol=1e-6)


def test_rejections_name_the_spec():
    with pytest.raises(UnknownSignalError, match="spec 'roll'.*'rol'"):
        bad = small_set()
        spec = dataclasses.replace(bad.spec("roll"), formula="G[0,H](abs(rol) <= r)")
        STLReward(bad.replace_spec(spec), signal_shapes=SHAPES)
    with pytest.raises(UnboundParameterError, match="spec 'track'"):
        s = small_set()
        STLReward(s.replace_spec(dataclasses.replace(s.spec("track"), params={"e": ParamRule(fit="auto")})),
                  signal_shapes=SHAPES)
    with pytest.raises(WindowError, match="spec 'roll'.*history"):
        STLReward(small_set(), STLRewardConfig(horizon=5000), signal_shapes=SHAPES)
    from specloco.rewards.base import RewardError

    with pytest.raises(RewardError, match="setting"):
        STLReward(small_set(), signal_shapes=SHAPES, setting="ga")
    with pytest.raises(RewardError, match="unknown reward"):
        make_reward("stlx:foo", "mg")


def test_nan_and_inf_robustness_never_reach_the_reward():
    raw = small_set().to_dict()
    raw["specs"][0]["formula"] = "F[3,4](abs(roll) <= r)"  # empty window for 3 steps: -inf
    reward = STLReward(spec_set_from_dict(raw), signal_shapes=SHAPES)
    _, r, m = reward(reward.init({}), signals(roll=float("nan")), {"gait_mode": 1})
    assert np.isfinite(float(r)) and all(np.isfinite(float(v)) for v in m.values())


def filled(spec_set: SpecSet, value: float = 0.3) -> SpecSet:
    """Every unfitted parameter set to ``value`` (for structural smoke tests of bundled sets)."""
    specs = []
    for s in spec_set.specs:
        params = {n: (r if r.value is not None else ParamRule(value=value, fit="auto")) for n, r in s.params.items()}
        specs.append(dataclasses.replace(s, params=params))
    return dataclasses.replace(spec_set, specs=tuple(specs))


@pytest.fixture(scope="module")
def recorded_rollout():
    """A short jitted rollout of the gait-aware env (2 envs, 30 steps) with the STL reward of human-mg.

    MuJoCo C physics: what is tested is the reward on the env's signals, and MJX's step would add
    ~35 s of compiling (the backends' equivalence is tests/env/test_physics_c.py's)."""
    from specloco.env.config import default_config, override_config
    from specloco.env.joystick import BarkourJoystick

    cfg = override_config(default_config("mg"), {"dr.enabled": False, "physics": "mujoco_c"})
    spec_set = filled(load_spec_set("human-mg"))
    per_regime = {"walking_trot": 0.1, "trot": 0.3, "bound": 0.5}  # shared specs: a value per regime
    spec_set = dataclasses.replace(spec_set, specs=tuple(
        s if s.mode is not None else dataclasses.replace(s, params={
            n: (r if r.fit == "fixed" else dataclasses.replace(r, value=0.5, values=per_regime))
            for n, r in s.params.items()})
        for s in spec_set.specs))
    reward = STLReward(spec_set, STLRewardConfig(horizon=5))
    env = BarkourJoystick(cfg, reward=reward)
    step = jax.jit(jax.vmap(env.step))
    state = jax.jit(jax.vmap(env.reset))(jax.random.split(jax.random.PRNGKey(0), 2))
    # env 0 walks (0.4 m/s: walking_trot), env 1 trots (1.2 m/s): two regimes' parameter values
    state = jax.jit(jax.vmap(env.with_command))(state, jnp.asarray([[0.4, 0.0, 0.0], [1.2, 0.0, 0.0]], jnp.float32))
    rng = np.random.default_rng(0)
    sigs, metrics, dones, modes = [], [], [], []
    for _ in range(30):
        state = step(state, jnp.asarray(rng.uniform(-0.3, 0.3, (2, 12)), jnp.float32))
        modes.append(np.asarray(state.info["gait_mode"]))  # the mode the step was rewarded under
        sigs.append(jax.tree.map(np.asarray, state.info["signals"]))
        metrics.append(jax.tree.map(np.asarray, state.metrics))
        dones.append(np.asarray(state.done))
    return reward, sigs, metrics, np.stack(dones), np.stack(modes, axis=1)


def test_env_reset_step_with_stl_reward_is_finite(recorded_rollout):
    reward, _, metrics, _, _ = recorded_rollout
    for name in reward.metric_names:
        assert np.isfinite(np.stack([m[name] for m in metrics])).all(), name


def test_online_reward_equals_offline_robustness(recorded_rollout):
    """Online robustness equals offline robustness with each step's parameters those of its mode."""
    reward, sigs, metrics, dones, modes = recorded_rollout
    assert not dones.any(), "the recorded rollout must stay in one episode"
    names = list(GAITS)
    per_step = {}
    for spec, compiled, params in zip(reward.specs, reward.compiled, reward.params):
        traces = {n: np.stack([s[n] for s in sigs], axis=1) for n in compiled.signals}  # [2, T, ...]
        assert all(traces[n].ndim == 2 for n in traces), "a scalar-signal spec: [2, T] parameters broadcast"
        values = {n: np.vectorize(lambda m, n=n: spec.param_values(names[m])[n])(modes) for n in params}  # [2, T]
        per_step.update({spec.name: values})
        offline = np.asarray(compiled.robustness(traces, values))
        online = np.stack([m[f"stl/{spec.name}"] for m in metrics], axis=1)
        np.testing.assert_allclose(np.clip(offline, -1e3, 1e3), online, rtol=1e-5, atol=1e-5, err_msg=spec.name)
    # the parameters did change with the mode: the rollout visits more than one regime's value
    assert len(np.unique(per_step["vx_tracking"]["eps_vx"])) > 1


@pytest.mark.parametrize("name", bundled_spec_sets())
def test_every_bundled_spec_set_builds_and_steps(name):
    spec_set = filled(load_spec_set(name))
    from specloco.catalog import SIGNALS

    reward = STLReward(spec_set)
    sig = {n: jnp.zeros(s.shape, jnp.float32) + 0.1 for n, s in SIGNALS.items()}
    call = jax.jit(lambda st, sg: reward(st, sg, {"gait_mode": jnp.int32(1), "done": jnp.float32(0)}))
    state = reward.init(sig)
    for _ in range(3):
        state, r, m = call(state, sig)
    assert np.isfinite(float(r)) and set(m) == set(reward.metric_names)


def test_a_spec_sets_reward_defaults_must_be_a_mapping(tmp_path):
    from specloco.rewards.registry import reward_config
    from specloco.stl import save_spec_set

    bad = dataclasses.replace(small_set(), metadata={"reward_defaults": [1, 2]})
    path = tmp_path / "bad.yaml"
    save_spec_set(bad, path)
    with pytest.raises(RewardError, match=r"metadata.reward_defaults must be a mapping of reward options"):
        reward_config(f"stl:{path}")
    save_spec_set(dataclasses.replace(small_set(), metadata={"reward_defaults": {"alphas.trackin": 3}}), path)
    with pytest.raises(RewardError, match="trackin"):
        reward_config(f"stl:{path}")
