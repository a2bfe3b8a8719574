"""The heuristic reward on hand-built signal dicts (values worked out in the comments)."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest

from specloco.env.reward import ZeroReward, check_reward_source
from specloco.env.signals import zero_signals
from specloco.rewards import HeuristicReward, RewardError
from specloco.rewards.heuristic import with_overrides

DT = 0.02


def info(cmd=(0.5, 0.0, 0.0), done=0.0, step=10):
    return {"command": jnp.asarray(cmd, jnp.float32), "gait_mode": jnp.int32(0), "step": jnp.int32(step),
            "done": jnp.float32(done), "first": jnp.float32(0), "action": jnp.zeros(12), "last_action": jnp.zeros(12),
            "dt": DT, "setting": "gait_aware"}


def signals(**kw):
    s = zero_signals()
    s.update({k: jnp.asarray(v, jnp.float32) for k, v in kw.items()})
    return s


def test_interface():
    r = HeuristicReward()
    check_reward_source(r)
    check_reward_source(ZeroReward())
    assert r.metric_names[0] == "reward/tracking_lin_vel" and len(r.metric_names) == 11
    with pytest.raises(RewardError, match="unknown key"):
        with_overrides({"slip": 0.0})


def test_perfect_tracking():
    r = HeuristicReward()
    st = r.init(zero_signals())
    s = signals(vx=0.5, contact_fl=1, contact_fr=1, contact_hl=1, contact_hr=1)
    _, rew, m = r(st, s, info())
    assert float(m["reward/tracking_lin_vel"]) == pytest.approx(DT * 1.5)  # exp(0) = 1
    assert float(m["reward/tracking_ang_vel"]) == pytest.approx(DT * 0.8)
    assert float(rew) == pytest.approx(DT * (1.5 + 0.8))  # 0.046, every penalty is 0
    assert set(m) == set(r.metric_names)


def test_tracking_error_and_penalties():
    r = HeuristicReward()
    st = r.init(zero_signals())
    tau = jnp.zeros(12).at[0].set(3.0).at[1].set(-4.0)
    s = signals(vx=0.0, vz=0.5, wx=0.1, wy=0.2, roll=0.1, joint_torque=tau, action_rate=2.0)
    _, rew, m = r(st, s, info(cmd=(0.5, 0.0, 0.0)))
    assert float(m["reward/tracking_lin_vel"]) == pytest.approx(DT * 1.5 * np.exp(-0.25 / 0.25))  # exp(-1)
    assert float(m["reward/lin_vel_z"]) == pytest.approx(DT * -2.0 * 0.25)
    assert float(m["reward/ang_vel_xy"]) == pytest.approx(DT * -0.05 * 0.05)
    assert float(m["reward/orientation"]) == pytest.approx(DT * -5.0 * (1 - np.cos(0.1) ** 2), rel=1e-4)
    assert float(m["reward/torques"]) == pytest.approx(DT * -2e-4 * (5.0 + 7.0))  # ||tau||_2 + ||tau||_1
    assert float(m["reward/action_rate"]) == pytest.approx(DT * -0.01 * 2.0)
    # a termination costs dt * 1; the total is clipped at 0
    _, rew, m = r(st, signals(), info(cmd=(0.0, 0.0, 0.0), done=1.0, step=10))
    assert float(m["reward/termination"]) == pytest.approx(-DT)
    _, rew, _ = r(st, signals(vz=5.0), info(cmd=(0.0, 0.0, 0.0)))
    assert float(rew) == 0.0


def test_termination_late_in_the_episode():
    """A fall in the second half of a 1000-step episode costs as much as an early one."""
    r = HeuristicReward()
    st = r.init(zero_signals())
    _, _, m = r(st, signals(), info(done=1.0, step=700))
    # weighted term = dt * scale * done = 0.02 * -1.0 * 1 = -0.02
    assert float(m["reward/termination"]) == pytest.approx(DT * -1.0 * 1.0)
    _, _, m = r(st, signals(), info(done=0.0, step=700))
    assert float(m["reward/termination"]) == 0.0


def test_air_time_at_touchdown():
    r = HeuristicReward()
    st = r.init(zero_signals())
    down = dict(contact_fr=1, contact_hl=1, contact_hr=1)
    for _ in range(9):  # FL in the air for 9 steps
        st, _, m = r(st, signals(**down), info())
        assert float(m["reward/feet_air_time"]) == 0.0
    st, _, m = r(st, signals(contact_fl=1, **down), info())
    # air time at touchdown = 10 steps * 0.02 = 0.2 s; term = 0.2 - 0.1 = 0.1; weighted dt * 0.2 * 0.1
    assert float(m["reward/feet_air_time"]) == pytest.approx(DT * 0.2 * 0.1)
    assert float(st["feet_air_time"][0]) == 0.0


def test_stand_still_and_slip():
    r = HeuristicReward()
    st = r.init(zero_signals())
    off = jnp.zeros(12).at[2].set(0.3).at[4].set(-0.2)
    _, _, m = r(st, signals(joint_pos_offset=off), info(cmd=(0.0, 0.05, 0.0)))  # |cmd_xy| < 0.1
    assert float(m["reward/stand_still"]) == pytest.approx(DT * -0.5 * 0.5)
    _, _, m = r(st, signals(joint_pos_offset=off), info(cmd=(0.5, 0.0, 0.0)))
    assert float(m["reward/stand_still"]) == 0.0
    # slip counts feet lower than 3 cm: FL (1 cm, 0.5 m/s) yes, FR (10 cm, 2 m/s) no
    s = signals(foot_height=[0.01, 0.10, 0.10, 0.10], foot_speed=[0.5, 2.0, 0.0, 0.0])
    _, _, m = r(st, s, info())
    assert float(m["reward/foot_slip"]) == pytest.approx(DT * -0.1 * 0.25)
