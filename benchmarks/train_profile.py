"""Where one PPO training epoch's time goes on the CPU: physics, signals, reward, observation, policy,
PPO update and host syncs, at several env counts.

Method (timed sub-programs). For each env count N the preset (``--preset``, default ``smoke``) is
scaled to N envs with ``batch_size = N`` (so every env count has the smoke shape per env: 4 unrolls
of ``unroll_length`` steps per PPO batch, 4 minibatches, 2 passes), and then:

1. **measured epoch**: ``specloco.train.brax_call.run_ppo`` (the brax adapter ``specloco train`` uses, no
   evaluation episodes) trains ``--repeats + 1`` epochs of ``--epoch-batches`` PPO batches; the first
   epoch holds the compilation and is not counted, the fastest of the others is the measured epoch.
   Brax times its own epoch program (``training/walltime``); the rest of the interval between two
   epochs is the host's work (device-to-host copies of the step counter and metrics, un-replicating
   the parameters, the callbacks): the **host** row.
2. **pieces**: each piece is jitted on its own as a ``lax.scan`` of ``unroll_length`` control steps
   over N envs, on inputs taken from the training env's state after a few steps (the same
   domain-randomised models, the same reward), and timed call by call in turns with the others
   (``_envbench.interleaved_times``); a piece's epoch time is its time per step times the epoch's steps.
   A piece that does not evolve its inputs reads them through ``lax.optimization_barrier`` with the
   loop carry, so XLA cannot hoist the work out of the loop.

   * physics: the MJX substeps of ``BarkourJoystick.physics_step`` (actions drawn like a freshly
     initialised policy's, tanh of N(0, 0.69²)).
   * signals: ``BarkourJoystick.step_signals`` (every registry signal and the signal window).
   * reward: the reward source's update (the STL online monitor for ``stl:*``).
   * observation: the newest frame and the history shift of ``BarkourJoystick._observe``.
   * env bookkeeping: the whole training env step (brax's wrapper stack with DR, episode limit and
     auto-reset, the NaN guard, episode restarts, commands, termination) minus the four rows above.
   * policy inference: brax's sampling policy (normaliser, policy MLP, tanh-normal sample, log-prob).
   * PPO update: the observation-normaliser update and ``num_updates_per_batch × num_minibatches``
     Adam steps on brax's PPO loss (GAE, clipped surrogate, value loss, entropy) for one batch of
     transitions of brax's shapes (the env's observations, the policy's actions).

   The pieces' sum is printed against the measured epoch; the difference ("unaccounted") is what
   the isolated programs miss: the transitions' stacking and reshapes, the scans' own overhead and
   fusion across the pieces' boundaries. Compilation is timed apart (``compile_s``, per env count,
   served from the persistent cache on a rerun).

Both clocks are shown: wall time, and process CPU time (the sum over XLA's threads; on a shared
machine it is disturbed less). Percentages are of the measured epoch in ``--clock`` (default: CPU).

Last line: ``RESULT envs=<N> update_share=<x> env_share=<y> unaccounted=<z>`` for the largest N: the
shares of the PPO update and of the env step (physics + signals + reward + observation + bookkeeping)
in the measured epoch, and the unaccounted share.

Usage: python benchmarks/train_profile.py [--envs 32 128 512] [--preset smoke] [--reward stl:human-mg-fitted]
       [--horizon 30] [--epoch-batches 2] [--repeats 2] [--calls 4] [--clock cpu]
"""

from __future__ import annotations

import argparse
import functools
import os
import time
from pathlib import Path

os.environ.setdefault("JAX_PLATFORMS", "cpu")
os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "3")  # see specloco/__init__.py
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(Path(__file__).resolve().parents[1] / ".cache" / "jax"))

import jax  # noqa: E402
import jax.numpy as jnp  # noqa: E402
from _envbench import interleaved_times  # noqa: E402

from specloco.train import preset  # noqa: E402
from specloco.train.envs import make_env  # noqa: E402
from specloco.train.networks import network_factory  # noqa: E402
from specloco.train.brax_call import _fixed_key_randomization, run_ppo  # noqa: E402
from specloco.train.wrappers import wrap_for_training  # noqa: E402

POLICY_SCALE = 0.69  # softplus(0) + 0.001: the action std of brax's freshly initialised tanh-normal policy


def _barrier(x, carry):
    """``x`` made to depend on the loop carry (no copy), so XLA keeps the work inside the loop."""
    return jax.lax.optimization_barrier((x, carry))[0]


def _policy_actions(key, n: int, a: int):
    return jnp.tanh(POLICY_SCALE * jax.random.normal(key, (n, a)))


# ------------------------------------------------------------------------------------------------
# the measured epoch


def measured_epoch(cfg, bundle) -> dict[str, float]:
    """Fastest epoch of a ``run_ppo`` call: wall and CPU seconds, and brax's own epoch-program time."""
    marks: list[tuple[float, float]] = []
    walltimes: list[float] = []

    def on_params(step, make_policy, params):
        jax.block_until_ready(params)
        marks.append((time.perf_counter(), time.process_time()))

    def on_progress(step, metrics):
        if "training/walltime" in metrics:
            walltimes.append(float(metrics["training/walltime"]))

    t0 = time.perf_counter()
    run_ppo(cfg, bundle, num_timesteps=cfg.num_timesteps, seed=cfg.seed, policy_params_fn=on_params,
            progress_fn=on_progress)
    total = time.perf_counter() - t0
    # marks[0]: before the first epoch; marks[k]: after epoch k. walltimes: brax's cumulative epoch time.
    program = [walltimes[0]] + [b - a for a, b in zip(walltimes, walltimes[1:])]
    best = min(range(2, len(marks)), key=lambda k: marks[k][0] - marks[k - 1][0])
    wall = marks[best][0] - marks[best - 1][0]
    cpu = min(marks[k][1] - marks[k - 1][1] for k in range(2, len(marks)))
    return {"wall": wall, "cpu": cpu, "program": program[best - 1], "first": marks[1][0] - marks[0][0],
            "total": total}


# ------------------------------------------------------------------------------------------------
# the pieces


def _scan(body, length):
    """``run(carry, key) -> carry``: ``body(carry, key)`` scanned ``length`` times, jitted."""

    @jax.jit
    def run(carry, key):
        return jax.lax.scan(lambda c, k: (body(c, k), None), carry, jax.random.split(key, length))[0]

    return run


def piece_programs(cfg, bundle):
    """name -> (run, carry) of every piece program; the PPO update's carry holds the parameters and one batch."""
    from brax.training.acme import running_statistics

    from specloco.env.rollout import on_model
    from specloco.train.networks import initial_params

    env, n, t = bundle.env, cfg.num_envs, cfg.unroll_length
    # the models run_ppo trains on (brax binds the per-env keys; ours come from the seed alone)
    rand = functools.partial(_fixed_key_randomization, bundle.randomization_fn,
                             rng=jax.random.split(jax.random.PRNGKey(0), n), seed=cfg.seed)
    wenv = wrap_for_training(env, cfg.episode_length, 1, rand)
    sys_v, in_axes = rand(env.sys)

    # a realistic batched state: a few env steps after reset
    state = jax.jit(wenv.reset)(jax.random.split(jax.random.PRNGKey(cfg.seed), n))
    w_step = jax.jit(wenv.step)
    for i in range(5):
        state = w_step(state, _policy_actions(jax.random.PRNGKey(100 + i), n, env.action_size))
    state = jax.block_until_ready(state)
    info, data = state.info, state.pipeline_state
    act = _policy_actions(jax.random.PRNGKey(7), n, env.action_size)

    # physics: the MJX substeps alone, on the DR models
    v_phys = jax.vmap(on_model(env, lambda d, a: env.physics_step(d, env.action_to_targets(a))),
                      in_axes=(in_axes, 0, 0))
    physics = _scan(lambda d, k: v_phys(sys_v, d, _policy_actions(k, n, env.action_size)), t)

    # the whole training env step (wrappers included); it records what the unroll keeps per step
    def env_body(carry, k):
        s, rec = carry
        s = wenv.step(s, _policy_actions(k, n, env.action_size))
        return s, rec + s.reward + jnp.sum(s.obs, axis=-1) + s.done + s.info["truncation"]

    env_step = _scan(env_body, t)

    v_signals = jax.vmap(env.step_signals)

    def signals_body(carry, k):
        window, acc = carry
        d, a, i = _barrier((data, act, info), carry)
        sigs, window = v_signals(d, i["command"], a, i["last_act"], window)
        return window, acc + sum(jnp.sum(v.reshape(n, -1), axis=-1) for v in sigs.values())

    signals = _scan(signals_body, t)

    def reward_one(rstate, signals, info, done, action):
        rinfo = env._reward_info(info, done, action, jnp.zeros((), bool))
        return env.reward(rstate, signals, rinfo)

    v_reward = jax.vmap(reward_one)

    def reward_body(carry, k):
        rstate, acc = carry
        s_, i, a, done = _barrier((info["signals"], info, act, state.done), carry)
        rstate, r, metrics = v_reward(rstate, s_, i, done, a)
        return rstate, acc + r + sum(metrics.values())

    reward = _scan(reward_body, t)

    v_obs = jax.vmap(lambda d, c, m, a, h, k: env._observe(d, c, m, a, h, k))

    def obs_body(hist, k):
        d, i, a = _barrier((data, info, act), hist)
        return v_obs(d, i["command"], i["gait_mode"], a, hist, jax.random.split(k, n))

    observation = _scan(obs_body, t)

    # policy inference, as brax's unroll calls it
    from brax.training.agents.ppo import networks as ppo_networks

    norm = running_statistics.normalize if cfg.normalize_observations else (lambda x, y: x)
    net = network_factory(cfg)(env.observation_size, env.action_size, preprocess_observations_fn=norm)
    params = initial_params(cfg, env.observation_size, env.action_size, cfg.seed)
    make_policy = ppo_networks.make_inference_fn(net)

    def policy_body(carry, k):
        acc = carry
        obs = _barrier(state.obs, carry)
        actions, extras = make_policy(params)(obs, k)
        return acc + jnp.sum(actions, -1) + extras["log_prob"]

    policy = _scan(policy_body, t)

    zeros = jnp.zeros(n, jnp.float32)
    programs = {
        "physics": (physics, data),
        "env step": (env_step, (state, zeros)),
        "signals": (signals, (info["window"], zeros)),
        "reward": (reward, (info["reward_state"], zeros)),
        "observation": (observation, state.obs),
        "policy inference": (policy, zeros),
    }
    batch = synthetic_batch(cfg, state.obs, make_policy(params))
    update = update_program(cfg, net)
    programs["PPO update"] = (update, (params, batch))
    return programs


def synthetic_batch(cfg, obs, policy):
    """One PPO batch shaped as brax's unroll makes it: leaves (batch_size · num_minibatches, T, ...).

    The observations are the env's (``obs`` (N, obs) with a little noise per step), the actions and
    their log-probabilities the policy's; rewards are small random numbers. The update's cost does not
    depend on the values, and building the batch this way spares compiling a second env program.
    """
    from brax.training.types import Transition

    b, t = cfg.batch_size * cfg.num_minibatches, cfg.unroll_length
    k_obs, k_act, k_r = jax.random.split(jax.random.PRNGKey(3), 3)
    rows = jnp.resize(obs, (b, obs.shape[-1]))
    o = rows[:, None, :] + 0.01 * jax.random.normal(k_obs, (b, t + 1, obs.shape[-1]))
    actions, extras = jax.jit(jax.vmap(policy, in_axes=(1, 0), out_axes=1))(o[:, :t], jax.random.split(k_act, t))
    zeros = jnp.zeros((b, t), jnp.float32)
    state_extras = {"truncation": zeros, "episode_done": zeros, "episode_metrics": {"sum_reward": zeros}}
    return Transition(observation=o[:, :t], action=actions, reward=0.1 * jax.random.normal(k_r, (b, t)),
                      discount=jnp.ones((b, t), jnp.float32), next_observation=o[:, 1:],
                      extras={"policy_extras": extras, "state_extras": state_extras})


def update_program(cfg, net):
    """``run((params, batch), key)``: the normaliser update and brax's PPO loss minimised with Adam over the
    batch's minibatches, ``num_updates_per_batch`` passes (as one brax training step does)."""
    import optax
    from brax.training.acme import running_statistics
    from brax.training.agents.ppo import losses as ppo_losses

    loss = functools.partial(
        ppo_losses.compute_ppo_loss, ppo_network=net, entropy_cost=cfg.entropy_cost, discounting=cfg.discounting,
        reward_scaling=cfg.reward_scaling, gae_lambda=cfg.gae_lambda, clipping_epsilon=cfg.clipping_epsilon)
    grad = jax.value_and_grad(loss, has_aux=True)
    opt = optax.adam(cfg.learning_rate)
    if cfg.max_grad_norm is not None:
        opt = optax.chain(optax.clip_by_global_norm(cfg.max_grad_norm), opt)

    @jax.jit
    def run(carry, key):
        (norm, policy, value), batch = carry
        if cfg.normalize_observations:
            norm = running_statistics.update(norm, batch.observation)
        p = ppo_losses.PPONetworkParams(policy=policy, value=value)
        opt_state = opt.init(p)

        def minibatch(c, mb):
            p, s, k = c
            k, k_loss = jax.random.split(k)
            _, g = grad(p, norm, mb, k_loss)
            upd, s = opt.update(g, s)
            return (optax.apply_updates(p, upd), s, k), None

        def one_pass(c, k):
            k_perm, k_grad = jax.random.split(k)
            mbs = jax.tree_util.tree_map(
                lambda x: jax.random.permutation(k_perm, x).reshape((cfg.num_minibatches, -1) + x.shape[1:]), batch)
            (p, s, _), _ = jax.lax.scan(minibatch, (c[0], c[1], k_grad), mbs)
            return (p, s), None

        (p, _), _ = jax.lax.scan(one_pass, (p, opt_state), jax.random.split(key, cfg.num_updates_per_batch))
        return (norm, p.policy, p.value), batch

    return run


# ------------------------------------------------------------------------------------------------


def profile(cfg, bundle, args) -> dict[str, dict[str, float]]:
    """Rows (name -> {"wall", "cpu"} seconds per epoch) and the measured epoch of one env count."""
    steps = cfg.steps_per_batch * args.epoch_batches
    c0 = time.perf_counter()
    programs = piece_programs(cfg, bundle)
    runners = {}
    for name, (run, carry) in programs.items():
        runners[name] = (run, jax.block_until_ready(run(carry, jax.random.PRNGKey(1))))  # compile + warm up
    compile_pieces = time.perf_counter() - c0
    per_call = interleaved_times(runners, args.calls)
    step_calls = steps / (cfg.num_envs * cfg.unroll_length)  # env-step programs per epoch
    t = {name: {c: v[i] * (args.epoch_batches if name == "PPO update" else step_calls) for i, c in
                enumerate(("wall", "cpu"))} for name, v in per_call.items()}
    epoch = measured_epoch(cfg, bundle)
    rows = {name: t[name] for name in ("physics", "signals", "reward", "observation")}
    rows["env bookkeeping"] = {c: t["env step"][c] - sum(rows[r][c] for r in rows) for c in ("wall", "cpu")}
    rows["policy inference"] = t["policy inference"]
    rows["PPO update"] = t["PPO update"]
    host = max(0.0, epoch["wall"] - epoch["program"])
    rows["host"] = {"wall": host, "cpu": host}  # the host's glue runs on one thread: its CPU time ~ its wall time
    return {"rows": rows, "epoch": epoch, "steps": steps, "compile_pieces": compile_pieces,
            "compile_epoch": epoch["first"] - epoch["wall"]}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--envs", type=int, nargs="+", default=[32, 128, 512])
    p.add_argument("--preset", default="smoke")
    p.add_argument("--reward", default="stl:human-mg-fitted", help="reward reference (training's --reward)")
    p.add_argument("--horizon", type=int, default=30, help="STL robustness horizon H")
    p.add_argument("--epoch-batches", type=int, default=2, help="PPO batches per epoch")
    p.add_argument("--repeats", type=int, default=2, help="timed epochs of the measured run (fastest counts)")
    p.add_argument("--calls", type=int, default=4, help="timed calls per piece program (interleaved)")
    p.add_argument("--clock", choices=("wall", "cpu"), default="cpu", help="clock of the shares")
    args = p.parse_args()
    platform = jax.devices()[0].platform
    print(f"device={platform} cores={os.cpu_count()} reward={args.reward} H={args.horizon} preset={args.preset} "
          f"XLA_FLAGS={os.environ.get('XLA_FLAGS', '')!r}", flush=True)
    results = {}
    for n in args.envs:
        base = preset(args.preset, setting="mg", reward=args.reward, horizon=args.horizon, num_envs=n, batch_size=n)
        epoch_steps = base.steps_per_batch * args.epoch_batches
        cfg = base.replace(eval_every=epoch_steps, num_timesteps=epoch_steps * (args.repeats + 1), run_evals=False,
                           log_training_metrics=False)
        res = profile(cfg, make_env(cfg, 0), args)
        results[n] = res
        ep = res["epoch"]
        total = sum(r[args.clock] for r in res["rows"].values())
        print(f"\nenvs={n} epoch={res['steps']} env steps ({args.epoch_batches} PPO batches of {cfg.steps_per_batch}) "
              f"compile_s pieces={res['compile_pieces']:.1f} epoch={res['compile_epoch']:.1f}")
        print(f"  {'piece':<18} {'wall ms':>9} {'cpu ms':>9} {'share':>7} {'us/step':>8}")
        for name, r in res["rows"].items():
            print(f"  {name:<18} {1e3 * r['wall']:9.1f} {1e3 * r['cpu']:9.1f} {r[args.clock] / ep[args.clock]:7.1%} "
                  f"{1e6 * r[args.clock] / res['steps']:8.1f}")
        wsum = sum(r["wall"] for r in res["rows"].values())
        csum = sum(r["cpu"] for r in res["rows"].values())
        print(f"  {'sum of pieces':<18} {1e3 * wsum:9.1f} {1e3 * csum:9.1f} {total / ep[args.clock]:7.1%}")
        print(f"  {'measured epoch':<18} {1e3 * ep['wall']:9.1f} {1e3 * ep['cpu']:9.1f} {1:7.1%} "
              f"{1e6 * ep[args.clock] / res['steps']:8.1f}")
        print(f"  {'unaccounted':<18} {1e3 * (ep['wall'] - wsum):9.1f} {1e3 * (ep['cpu'] - csum):9.1f} "
              f"{1 - total / ep[args.clock]:7.1%}")
        print(f"  steps_per_s wall={res['steps'] / ep['wall']:.0f} cpu={res['steps'] / ep['cpu']:.0f} "
              f"physics_only={res['steps'] / res['rows']['physics']['wall']:.0f} "
              f"(cpu {res['steps'] / res['rows']['physics']['cpu']:.0f})", flush=True)
    n = max(results)
    res = results[n]
    ep, rows = res["epoch"][args.clock], res["rows"]
    env_rows = ("physics", "signals", "reward", "observation", "env bookkeeping")
    print(f"RESULT envs={n} update_share={rows['PPO update'][args.clock] / ep:.3f} "
          f"env_share={sum(rows[r][args.clock] for r in env_rows) / ep:.3f} "
          f"unaccounted={1 - sum(r[args.clock] for r in rows.values()) / ep:.3f}")


if __name__ == "__main__":
    main()
