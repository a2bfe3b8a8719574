"""The PPO adapter on a toy env: run directory, resume, Ctrl-C, NaN rewards, policy loading, compat shim.

The toy env compiles in seconds, so these tests exercise the real ``brax ppo.train`` call path
(wrappers, callbacks, checkpoints) without MJX; the Barkour env runs are in test_smoke_cli.py (slow).
"""

from __future__ import annotations

import csv
import json
import math
import os
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from specloco.train import RunDirError, load_policy, preset, read_policy_meta, resume, train
from specloco.train import wrappers
from specloco.train.checkpoints import list_checkpoints, load_checkpoint_params
from specloco.train.logging import MetricsLog

from train_toy import ToyEnv, toy_factory, without_device_put_replicated


# Every training here runs the toy with a NaN reward every 4th step (toy_factory(nan_every=4)): the
# runs then share their compiled programs through the persistent compilation cache.
def tiny_config(**changes):
    # one PPO batch = 8 * 2 * 5 = 80 env steps; 400 steps, eval every 200 -> 2 epochs of 3 batches = 480
    base = dict(num_envs=8, batch_size=8, num_minibatches=2, unroll_length=5, num_timesteps=400, eval_every=200,
                episode_length=20, num_eval_envs=4, policy_hidden_layer_sizes=(16, 16), value_hidden_layer_sizes=(16,))
    base.update(changes)
    return preset("smoke", **base)


@pytest.fixture(scope="module")
def toy_run(tmp_path_factory):
    """A fresh toy run (NaN reward every 4th step) and its resume to 800 steps.

    Trained and resumed through a relative run directory, as `specloco train --out runs/x` gives one
    (orbax refuses relative checkpoint paths; the README's own command once crashed on that)."""
    root = tmp_path_factory.mktemp("toy")
    run = root / "run"
    offsets: list[int] = []
    cwd = os.getcwd()
    os.chdir(root)
    try:
        first = train(tiny_config(), Path("run"), env_factory=toy_factory(nan_every=4, record=offsets), progress=False)
        snapshot = {
            "metrics": (run / "metrics.csv").read_text(),
            "checkpoints": [c.step for c in list_checkpoints(run)],
            "policy": load_policy(Path("run"))(jnp.ones(4)),
        }
        second = resume(Path("run"), num_timesteps=800, env_factory=toy_factory(nan_every=4, record=offsets),
                        progress=False)
    finally:
        os.chdir(cwd)
    return {"run": run, "first": first, "second": second, "snapshot": snapshot, "offsets": offsets}


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as fh:
        return list(csv.DictReader(fh))


def test_fresh_run_writes_the_run_directory(toy_run):
    run, first = toy_run["run"], toy_run["first"]
    assert first.status == "complete" and first.steps == 480  # 2 epochs * 3 batches * 80 steps
    for name in ("config.yaml", "run.json", "metrics.csv", "policy.msgpack"):
        assert (run / name).is_file(), name
    assert any((run / "tb").iterdir())
    assert toy_run["snapshot"]["checkpoints"] == [0, 240, 480]
    from specloco._io import default_mode

    for name in ("config.yaml", "run.json", "metrics.csv", "policy.msgpack", "checkpoints/000000000480/meta.json"):
        assert (run / name).stat().st_mode & 0o777 == default_mode(), name  # not mkstemp's 0600


def test_a_parsed_setting_is_written_as_its_plain_spelling(tmp_path):
    """`--setting` gives a Setting enum; config.yaml, run.json and the checkpoint meta hold plain ga/mg."""
    import yaml

    from specloco.vocab import Setting

    run = tmp_path / "run"
    train(tiny_config(setting=Setting.GA, num_timesteps=80, eval_every=80), run, env_factory=toy_factory(nan_every=4),
          progress=False)
    text = (run / "config.yaml").read_text()
    assert "setting: ga\n" in text and "Setting" not in text
    assert yaml.safe_load(text)["train"]["setting"] == "ga"
    for path in (run / "run.json", *sorted(run.glob("checkpoints/*/meta.json"))):
        assert "Setting" not in path.read_text(), path
    metas = [json.loads(p.read_text()) for p in run.glob("checkpoints/*/meta.json")]
    assert metas and all(m.get("setting", "ga") == "ga" for m in metas), metas
    assert read_policy_meta(run).setting == "ga"


def test_metrics_csv_has_every_eval_metric_and_no_nan(toy_run):
    rows = _rows(toy_run["run"] / "metrics.csv")
    assert [int(r["step"]) for r in rows] == [0, 240, 480, 640, 800]
    cols = rows[0].keys()
    for c in ("eval/episode_reward", "eval/avg_episode_length", "eval/episode_reward/dist", "eval/episode_stl/toy",
              "eval/episode_stl/huge"):
        assert c in cols
    assert "training/sps" in cols and "training/policy_loss" in cols
    for r in rows:
        for k, v in r.items():
            if v not in ("", None):
                assert math.isfinite(float(v)), (k, v)


def test_resume_continues_the_step_count(toy_run):
    run, second = toy_run["run"], toy_run["second"]
    # 320 steps remain: 2 epochs of ceil(320 / 160) = 2 batches -> 800
    assert second.status == "complete" and second.steps == 800
    assert [c.step for c in list_checkpoints(run)] == [0, 240, 480, 640, 800]
    state = json.loads((run / "run.json").read_text())
    assert state["steps"] == 800 and state["status"] == "complete" and state["num_timesteps"] == 800
    assert [(s["start_step"], s["end_step"], s["seed"]) for s in state["segments"]] == [(0, 480, 0), (480, 800, 1)]
    # the env factory was told where the curriculum stands
    assert toy_run["offsets"] == [0, 480]
    # resumed parameters are the first run's final ones, then trained further
    p480 = load_checkpoint_params(list_checkpoints(run)[2])
    p800 = load_checkpoint_params(list_checkpoints(run)[-1])
    assert not np.allclose(p480[1]["params"]["hidden_0"]["kernel"], p800[1]["params"]["hidden_0"]["kernel"])
    assert int(p800[0].count.lo) > int(p480[0].count.lo)  # the normaliser kept counting


def test_nan_rewards_never_reach_ppo(toy_run):
    # the toy env's reward is NaN on every 4th step; the guard zeroes it, so all parameters stay finite
    for ck in list_checkpoints(toy_run["run"]):
        for leaf in jax.tree_util.tree_leaves(load_checkpoint_params(ck)):
            assert np.all(np.isfinite(np.asarray(leaf, dtype=np.float64))), ck.path


def test_guard_replaces_non_finite_reward_obs_and_metrics():
    env = wrappers.wrap_for_training(ToyEnv(nan_every=1), episode_length=5)
    state = jax.jit(env.reset)(jax.random.split(jax.random.PRNGKey(0), 3))
    state = jax.jit(env.step)(state, jnp.ones((3, 2)))
    assert np.all(np.asarray(state.reward) == 0.0)  # NaN -> 0
    assert np.all(np.asarray(state.metrics["stl/toy"]) == 1.0)  # step 1
    assert np.all(np.asarray(state.metrics["stl/huge"]) == wrappers.METRIC_CLIP)  # 3e38 clipped
    state = jax.jit(env.step)(state, jnp.ones((3, 2)))
    assert np.all(np.asarray(state.metrics["stl/huge"]) == 0.0)  # +inf -> 0


def test_curriculum_offset_wrapper_sets_total_steps():
    env = wrappers.wrap_for_training(ToyEnv(), episode_length=5, total_steps_offset=37)
    state = jax.jit(env.reset)(jax.random.split(jax.random.PRNGKey(0), 2))
    np.testing.assert_array_equal(np.asarray(state.info["total_steps"]), [37, 37])


def _numpy_policy(params, obs):
    """Reference: normalise, swish MLP, tanh of the mean half of the last layer."""
    norm, policy = params
    x = (np.asarray(obs, np.float64) - np.asarray(norm.mean)) / np.asarray(norm.std)
    layers = policy["params"]
    names = sorted(layers, key=lambda n: int(n.split("_")[-1]))
    for i, name in enumerate(names):
        x = x @ np.asarray(layers[name]["kernel"], np.float64) + np.asarray(layers[name]["bias"], np.float64)
        if i < len(names) - 1:
            x = x / (1.0 + np.exp(-x))  # swish
    return np.tanh(x[..., : x.shape[-1] // 2])


def test_load_policy_is_deterministic_jittable_and_matches_numpy(toy_run):
    run = toy_run["run"]
    act = load_policy(run)
    obs = np.random.default_rng(0).normal(size=(5, 4)).astype(np.float32)
    a = np.asarray(jax.jit(act)(obs))
    assert a.shape == (5, 2) and np.all(np.abs(a) <= 1.0)
    np.testing.assert_array_equal(a, np.asarray(jax.jit(act)(obs)))
    np.testing.assert_allclose(np.asarray(act(obs[0])), a[0], rtol=1e-6)  # unbatched input works too
    full = load_checkpoint_params(list_checkpoints(run)[-1])
    np.testing.assert_allclose(a, _numpy_policy((full[0], full[1]), obs), rtol=1e-4, atol=1e-5)
    meta = read_policy_meta(run)
    assert meta.step == 800 and meta.observation_size == 4 and meta.action_size == 2
    assert meta.policy_hidden_layer_sizes == (16, 16)


def test_stochastic_policy_samples_around_the_mode(toy_run):
    run = toy_run["run"]
    sample = jax.jit(load_policy(run, deterministic=False))
    obs = jnp.zeros((256, 4))
    a1 = np.asarray(sample(obs, jax.random.PRNGKey(1)))
    a2 = np.asarray(sample(obs, jax.random.PRNGKey(2)))
    assert a1.shape == (256, 2) and np.all(np.abs(a1) <= 1.0) and not np.array_equal(a1, a2)
    np.testing.assert_array_equal(a1, np.asarray(sample(obs, jax.random.PRNGKey(1))))


def test_load_policy_from_a_checkpoint_folder(toy_run):
    run = toy_run["run"]
    ck = list_checkpoints(run)[2]
    act = load_policy(ck.path)
    assert act.meta.step == 480
    np.testing.assert_allclose(np.asarray(act(jnp.ones(4))), np.asarray(toy_run["snapshot"]["policy"]), rtol=1e-6)


def test_load_policy_errors(tmp_path):
    with pytest.raises(RunDirError, match="does not exist"):
        load_policy(tmp_path / "nope")
    with pytest.raises(RunDirError, match="expected a run directory"):
        load_policy(tmp_path)
    (tmp_path / "policy.msgpack").write_bytes(b"garbage")
    with pytest.raises(RunDirError, match="policy file"):
        load_policy(tmp_path)


def test_run_dir_errors(toy_run, tmp_path):
    with pytest.raises(RunDirError, match="already holds a run"):
        train(tiny_config(), toy_run["run"], env_factory=toy_factory(), progress=False)
    with pytest.raises(RunDirError, match="already reached 800"):
        resume(toy_run["run"], env_factory=toy_factory(), progress=False)
    with pytest.raises(RunDirError, match="not a run directory"):
        resume(tmp_path, env_factory=toy_factory(), progress=False)


def test_ctrl_c_writes_a_final_checkpoint_and_resume_continues(tmp_path, monkeypatch):
    run = tmp_path / "run"
    real_add = MetricsLog.add
    calls = {"n": 0}

    def interrupting_add(self, step, *a, **k):
        real_add(self, step, *a, **k)
        calls["n"] += 1
        if calls["n"] == 2:  # after the first epoch's evaluation (step 240)
            raise KeyboardInterrupt

    monkeypatch.setattr(MetricsLog, "add", interrupting_add)
    res = train(tiny_config(), run, env_factory=toy_factory(nan_every=4), progress=False)
    assert res.status == "interrupted" and res.steps == 240
    meta = json.loads((res.checkpoint / "meta.json").read_text())
    assert meta["reason"] == "interrupt" and meta["step"] == 240
    state = json.loads((run / "run.json").read_text())
    assert state["status"] == "interrupted" and state["steps"] == 240
    assert read_policy_meta(run).step == 240
    monkeypatch.setattr(MetricsLog, "add", real_add)
    # continue into a copy: the original stays as it was
    again = resume(run, out=tmp_path / "copy", env_factory=toy_factory(nan_every=4), progress=False)
    assert again.status == "complete" and again.steps == 240 + 160  # 160 remain: 2 epochs of 1 batch
    assert json.loads((run / "run.json").read_text())["steps"] == 240


def test_runs_with_the_shim_when_jax_lacks_device_put_replicated(tmp_path):
    with without_device_put_replicated():
        assert not hasattr(jax, "device_put_replicated")
        res = train(tiny_config(num_timesteps=160, eval_every=160), tmp_path / "r", env_factory=toy_factory(nan_every=4),
                    progress=False)
        assert jax.device_put_replicated.__module__ == "specloco.train.compat"
    assert res.status == "complete" and res.steps == 160
    assert "device_put_replicated" in json.loads((tmp_path / "r" / "run.json").read_text())["compat"]


def test_sigint_in_a_running_process_writes_a_final_checkpoint(tmp_path):
    import os
    import signal
    import subprocess
    import sys
    import time

    run = tmp_path / "run"
    script = Path(__file__).resolve().parent / "train_toy_main.py"
    proc = subprocess.Popen([sys.executable, str(script), str(run)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, env={**os.environ, "JAX_PLATFORMS": "cpu"})
    try:
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and len(list_checkpoints(run)) < 3:
            if proc.poll() is not None:
                break
            time.sleep(0.05)
        assert proc.poll() is None, proc.stdout.read()
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130, out
    state = json.loads((run / "run.json").read_text())
    assert state["status"] == "interrupted" and 0 < state["steps"] < 80 * 40_000  # train_toy_main.BUDGET
    last = list_checkpoints(run)[-1]
    assert last.step == state["steps"] and last.meta["reason"] == "interrupt"
    assert read_policy_meta(run).step == state["steps"]
    assert f"RESULT status=interrupted steps={state['steps']}" in out
