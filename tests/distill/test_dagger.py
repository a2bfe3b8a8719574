"""DAgger on a toy env: a 1-D point mass whose expert is a PD controller."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
from brax.envs.base import State
from brax.training.acme import running_statistics, specs
from brax.training.agents.ppo import networks as ppo_networks

from specloco.distill.config import DaggerConfig
from specloco.distill.dagger import LabelledEnv, Student, dagger
from specloco.env import rollout as engine

DT = 0.05


class PointMass:
    """x'' = 2 a; obs (x, v); terminates when |x| > 3. The expert a* = clip(-2x - 1.5v, -1, 1) brings it to 0."""

    observation_size = 2
    action_size = 1

    def reset(self, key):
        x = jax.random.uniform(key, (), minval=-1.5, maxval=1.5)
        p = jnp.stack([x, jnp.zeros(())])
        z = jnp.zeros(())
        return State(pipeline_state=p, obs=p, reward=z, done=z, metrics={}, info={"command": jnp.zeros(3)})

    def step(self, state, action):
        x, v = state.pipeline_state
        v = v + DT * 2.0 * action[0]
        x = x + DT * v
        p = jnp.stack([x, v])
        return state.replace(pipeline_state=p, obs=p, done=(jnp.abs(x) > 3.0).astype(jnp.float32))


def pd_expert() -> engine.Controller:
    def act(consts, carry, state, key):
        x, v = state.obs[:, 0], state.obs[:, 1]
        return carry, jnp.clip(-2.0 * x - 1.5 * v, -1.0, 1.0)[:, None]

    return engine.Controller(lambda consts, keys, commands, state: jnp.zeros(keys.shape[0]), act)


def _student():
    net = ppo_networks.make_ppo_networks(2, 1, preprocess_observations_fn=running_statistics.normalize,
                                         policy_hidden_layer_sizes=(32, 32))
    norm = running_statistics.init_state(specs.Array((2,), jnp.dtype("float32")))
    return Student(net, 1), (norm, net.policy_network.init(jax.random.PRNGKey(0)))


def test_dagger_converges_to_the_expert():
    student, params = _student()
    cfg = DaggerConfig(iterations=4, envs=16, steps_per_iter=100, updates_per_iter=400, minibatch=256,
                       learning_rate=3e-3, action_std=0.1, eval_steps=100, episode_length=40, beta_min=0.0, seed=3)
    params, results = dagger(PointMass(), pd_expert(), student, params, cfg, chunk=25)
    assert [r.iteration for r in results] == [0, 1, 2, 3]
    assert [r.beta for r in results] == [1.0, 0.5, 0.25, 0.125]
    assert results[-1].pairs == 4 * 16 * 100
    # The student's action against the expert's on a grid of states around the ones it visited
    # (x, v in [-1, 1]; the expert's actions there span [-1, 1]): at this seed the mean |error| was
    # 0.017 and its 90th percentile 0.051, the largest errors on the expert's clipping kink.
    xs = jnp.stack(jnp.meshgrid(jnp.linspace(-1, 1, 11), jnp.linspace(-1, 1, 11)), -1).reshape(-1, 2)
    target = jnp.clip(-2.0 * xs[:, 0] - 1.5 * xs[:, 1], -1.0, 1.0)
    err = np.abs(np.asarray(student.act(params, xs)[:, 0] - target))
    assert err.mean() < 0.03 and np.quantile(err, 0.9) < 0.08, (err.mean(), np.quantile(err, 0.9))
    assert results[-1].survival == 1.0
    # Before its regression, iteration 0's student (untrained) was 0.24 from the expert, iteration 3's 0.0002.
    assert results[0].expert_gap > 0.1 and results[-1].expert_gap < 0.005
    std = np.asarray(student.head(params, xs)[1])
    assert abs(np.median(std) - 0.1) < 0.02, np.median(std)

def test_labelled_env_restarts_terminated_episodes_and_stores_the_pre_step_observation():
    env = LabelledEnv(PointMass(), episode_length=1000)
    s = env.reset(jax.random.PRNGKey(0))
    s = s.replace(pipeline_state=jnp.array([2.99, 1.0]), obs=jnp.array([2.99, 1.0]))
    s2 = env.step(s, jnp.array([1.0, -0.5]))  # executed 1.0, label -0.5; x leaves [-3, 3]
    assert float(s2.info["terminated"]) == 1.0
    np.testing.assert_allclose(s2.info["label_obs"], [2.99, 1.0])
    np.testing.assert_allclose(s2.info["label"], [-0.5])
    np.testing.assert_allclose(s2.pipeline_state, s.info["first_pipeline_state"])  # back at the first state
    assert int(s2.info["episode_step"]) == 0


def test_bad_loop_settings_are_refused_with_the_value():
    import pytest

    from specloco.distill.config import DistillError

    with pytest.raises(DistillError, match="envs must be an integer >= 1, got 0"):
        DaggerConfig(envs=0)
    with pytest.raises(DistillError, match="beta_min must be in \\[0, 1\\], got 1.5"):
        DaggerConfig(beta_min=1.5)
