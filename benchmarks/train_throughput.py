"""PPO training and env-step throughput with the STL reward vs the heuristic reward and vs physics.

Four figures, each measured side by side in one process:

1. **PPO training** steps/s of the same preset and run settings (``--preset``, default ``cpu``) with
   the heuristic reward and with the STL reward of the full gait-aware human spec set at H = 30.
   Each run trains ``--epochs`` epochs of ``--epoch-batches`` PPO batches (default: 20 480 env steps)
   through the same adapter as
   ``specloco train`` (no evaluation episodes); the first epoch holds the compilation and is not
   counted. The two rewards alternate for ``--ppo-repeats`` rounds and the best round counts.
2. **Env step** with the STL reward (H = 30) vs the physics-only step (the MJX substeps alone, as in
   ``env_throughput.py``); the env step with a zero reward is printed too, so the reward's own share
   is visible.
3. **Env step** with the STL reward at H = 30 vs H = 1 (the online evaluator's ring buffers make the
   cost flat in H).
4. **PPO training over physics**: the STL (H = 30) training steps/s of figure 1 over the physics-only
   steps/s (the MJX substeps alone, on domain-randomised models) at the training env count; the
   physics runs ``--ppo-physics-steps`` env steps after each training round and its best round counts.
   Everything PPO does besides stepping the physics (signals, reward, observation, policy, the PPO
   update, host syncs) is what keeps it below 1; ``train_profile.py`` breaks it down.

5. **Physics backends** (``--backends``, default both): the STL (H = 30) PPO training steps/s of
   figure 1 with the env's ``physics: mujoco_c`` (MuJoCo C on host threads, :mod:`specloco.env.physics_c`)
   in the same interleaved rounds as the MJX runs, over the MJX figure (``c_over_mjx``), and over
   MuJoCo C's physics-only steps/s: the pool stepping the training env count on the host, no JAX
   (``ppo_over_c_physics``; the CPU's limit for this model). The host stepping is also timed at 1
   thread and at every count up to the cores (``--c-threads``), and through the jitted callback the
   env uses (``c_physics_jit``: host stepping plus the callback's transfers).

The spec set is the bundled ``human-mg-fitted`` when it exists, else ``human-mg`` with placeholder
thresholds (values do not change the cost; the output says which was used). On the CPU backend the
ratios use process CPU time, which other load on a shared machine barely disturbs (``--clock``).

Last line: ``RESULT stl_over_heuristic=<x> stl_env_over_physics=<y> h30_over_h1=<z> ppo_over_physics=<w>
c_over_mjx=<u> ppo_over_c_physics=<v>``.
The raw output (every rate, those ratios and the env step with the STL reward over the env step with a
zero reward, commit, date, machine and its load, command) goes to ``results/bench/train-throughput.json``
(``train-throughput-<preset>.json`` for another preset than ``cpu``); ``--no-raw`` writes nothing.

Usage: python benchmarks/train_throughput.py [--preset cpu] [--envs N] [--epochs 3] [--epoch-batches 4]
       [--ppo-repeats 2] [--ppo-physics-steps 20000] [--env-envs 128] [--env-calls 20] [--unroll 20] [--skip-ppo]
       [--backends mjx,mujoco_c] [--c-threads 0] [--no-raw]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("JAX_PLATFORMS", "cpu")
os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "3")  # see specloco/__init__.py
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(Path(__file__).resolve().parents[1] / ".cache" / "jax"))

import dataclasses  # noqa: E402

import jax  # noqa: E402
import numpy as np  # noqa: E402
from _envbench import interleaved_rates, make_runner  # noqa: E402
from _provenance import provenance, write_raw  # noqa: E402

from specloco.env.joystick import BarkourJoystick, default_config  # noqa: E402
from specloco.env import physics_c  # noqa: E402
from specloco.env.reward import ZeroReward  # noqa: E402
from specloco.rewards import HeuristicReward  # noqa: E402
from specloco.train import preset  # noqa: E402
from specloco.train.envs import make_env  # noqa: E402
from specloco.train.brax_call import run_ppo  # noqa: E402


def stl_reward(ref: str, horizon: int):
    from specloco.rewards.registry import make_reward

    return make_reward(f"stl:{ref}", "mg", horizon=horizon)


# ------------------------------------------------------------------------------------------------
# 1. PPO training


def ppo_rate(cfg, reward, epochs: int) -> tuple[float, float, int]:
    """(steps/s wall, steps/s CPU, spec count) over epochs 2..epochs of one training run."""
    marks: list[tuple[int, float, float]] = []

    def on_params(step, make_policy, params):
        jax.block_until_ready(params)
        marks.append((int(step), time.perf_counter(), time.process_time()))

    bundle = make_env(cfg, 0, reward=reward)
    run_ppo(cfg, bundle, num_timesteps=cfg.num_timesteps, seed=cfg.seed, policy_params_fn=on_params)
    (s0, w0, c0), (s1, w1, c1) = marks[1], marks[-1]  # marks[0]: start, marks[1]: after the compiled epoch
    return (s1 - s0) / (w1 - w0), (s1 - s0) / (c1 - c0), len(getattr(reward, "metric_names", ()))


def c_host_rates(env: BarkourJoystick, num_envs: int, steps: int, threads: list[int]) -> dict[str, tuple[float, float]]:
    """(wall, CPU) steps/s of MuJoCo C stepping ``num_envs`` domain-randomised envs on the host (no JAX),
    per thread count, the counts taking turns call by call; the states are the envs' after a few
    jitted steps (the training's standing-up start)."""
    from specloco.env.randomize import randomization_fn

    run, state = make_runner(env, num_envs, 5, True)
    data = state.pipeline_state
    sys_v, _ = randomization_fn(env.sys, jax.random.split(jax.random.PRNGKey(1), num_envs), env.config.dr)
    params = {f: np.asarray(getattr(sys_v, f)) for f in physics_c.RANDOMIZED_FIELDS}
    pools = {n: physics_c.CPhysics(env.mj_model, physics_c.CPhysicsConfig(n_substeps=env._c.config.n_substeps,
                                                                          threads=n)) for n in threads}
    states = {n: {f: np.asarray(getattr(data, f)) for f in physics_c.STATE_FIELDS} for n in threads}
    wall = dict.fromkeys(threads, 0.0)
    cpu = dict.fromkeys(threads, 0.0)
    calls = max(1, steps // num_envs)
    for i in range(calls):
        for n in threads if i % 2 == 0 else threads[::-1]:
            t0, c0 = time.perf_counter(), time.process_time()
            out = pools[n].step(states[n], params)
            wall[n] += time.perf_counter() - t0
            cpu[n] += time.process_time() - c0
            states[n] = {f: out[f] for f in physics_c.STATE_FIELDS}
    return {f"c_physics_host_t{n}": (calls * num_envs / wall[n], calls * num_envs / max(cpu[n], 1e-9)) for n in threads}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--preset", default="cpu")
    p.add_argument("--envs", type=int, default=None, help="training envs (default: the preset's)")
    p.add_argument("--epochs", type=int, default=3, help="training epochs per run (the first is not counted)")
    p.add_argument("--epoch-batches", type=int, default=None,
                   help="PPO batches per epoch (default: 20 480 env steps' worth, 16 of smoke's, 4 of cpu's)")
    p.add_argument("--ppo-repeats", type=int, default=2, help="interleaved training runs per reward (best counts)")
    p.add_argument("--ppo-physics-steps", type=int, default=20_000,
                   help="env steps of the physics-only step timed after each round (at the training env count)")
    p.add_argument("--env-envs", type=int, default=128, help="envs of the env-step figures")
    p.add_argument("--env-calls", type=int, default=20, help="timed calls per env variant (interleaved)")
    p.add_argument("--unroll", type=int, default=20, help="control steps per env-step call")
    p.add_argument("--clock", choices=("auto", "wall", "cpu"), default="auto")
    p.add_argument("--skip-ppo", action="store_true", help="only the env-step figures")
    p.add_argument("--backends", default="mjx,mujoco_c",
                   help="physics backends of the STL PPO runs (mjx is figures 1 and 4's; mujoco_c adds figure 5)")
    p.add_argument("--c-threads", type=int, nargs="*", default=None,
                   help="thread counts of MuJoCo C's host stepping (default: 1 up to the cores; the PPO run uses the cores)")
    p.add_argument("--no-raw", action="store_true", help="print only: do not write results/bench/")
    args = p.parse_args()
    backends = [b.strip() for b in args.backends.split(",") if b.strip()]
    if "mjx" not in backends or not set(backends) <= {"mjx", "mujoco_c"}:
        p.error(f"--backends must hold mjx and may add mujoco_c, got {args.backends!r}")
    cores = physics_c.CPhysicsConfig().num_threads
    c_threads = sorted(set(args.c_threads or range(1, cores + 1)) | {cores})
    platform = jax.devices()[0].platform
    meta = provenance("train_throughput.py", sys.argv[1:], backend=platform)
    clock = args.clock if args.clock != "auto" else ("cpu" if platform == "cpu" else "wall")
    pick = (lambda wc: wc[1]) if clock == "cpu" else (lambda wc: wc[0])

    ref = "human-mg-fitted"
    print(f"spec set: bundled {ref}")
    stl30, stl1 = stl_reward(ref, 30), stl_reward(ref, 1)
    print(f"stl specs={len(stl30.specs)} groups={','.join(stl30.groups)} device={platform} clock={clock}", flush=True)

    ratio_train = ppo_over_physics = c_over_mjx = ppo_over_c_physics = float("nan")
    ppo_rates: dict = {}
    ppo_sizes: dict = {}
    if not args.skip_ppo:
        over = {"setting": "mg"}
        if args.envs:
            over["num_envs"] = args.envs
        base = preset(args.preset, **over)
        epoch = base.steps_per_batch * (args.epoch_batches or max(1, round(20_480 / base.steps_per_batch)))
        cfg = base.replace(eval_every=epoch, num_timesteps=epoch * args.epochs, run_evals=False,
                           log_training_metrics=False)
        with_c = "mujoco_c" in backends
        names = ["heuristic", "stl_h30"] + (["stl_h30_mujoco_c"] if with_c else []) + ["physics"]
        if with_c:
            names += ["c_physics_jit", *(f"c_physics_host_t{n}" for n in c_threads)]
        rates = {name: (0.0, 0.0) for name in names}
        physics = {"physics": make_runner(BarkourJoystick(default_config("mg"), reward=ZeroReward()), cfg.num_envs,
                                          args.unroll, True)}
        cfg_c = cfg.replace(env_overrides={**cfg.env_overrides, "physics": "mujoco_c"})
        if with_c:
            env_c = BarkourJoystick(dataclasses.replace(default_config("mg"), physics="mujoco_c"), reward=ZeroReward())
            physics["c_physics_jit"] = make_runner(env_c, cfg.num_envs, args.unroll, True)
        runs = [("heuristic", HeuristicReward(), cfg), ("stl_h30", stl30, cfg)]
        if with_c:
            runs.append(("stl_h30_mujoco_c", stl30, cfg_c))
        for r in range(args.ppo_repeats):  # interleaved runs (later ones load the compiled programs); best counts
            got = {}
            for name, reward, run_cfg in runs:
                got[name] = ppo_rate(run_cfg, reward, args.epochs)[:2]
                print(f"ppo round={r} preset={args.preset} envs={cfg.num_envs} reward={name} "
                      f"steps_per_s={got[name][0]:.0f} steps_per_cpu_s={got[name][1]:.0f}", flush=True)
            # the physics-only steps at the training env count, between the training runs
            n = cfg.num_envs * args.unroll
            got.update(interleaved_rates(physics, n, max(1, args.ppo_physics_steps // n)))
            if with_c:
                got.update(c_host_rates(env_c, cfg.num_envs, args.ppo_physics_steps, c_threads))
            for name, (w, c) in got.items():
                rates[name] = (max(rates[name][0], w), max(rates[name][1], c))
                if name not in {x[0] for x in runs}:
                    print(f"ppo round={r} preset={args.preset} envs={cfg.num_envs} variant={name} "
                          f"steps_per_s={w:.0f} steps_per_cpu_s={c:.0f}", flush=True)
        for name, (w, c) in rates.items():
            kind = "reward" if name.startswith(("heuristic", "stl")) else "variant"
            print(f"ppo preset={args.preset} envs={cfg.num_envs} {kind}={name} "
                  f"best steps_per_s={w:.0f} steps_per_cpu_s={c:.0f} device={platform}", flush=True)
        ratio_train = pick(rates["stl_h30"]) / pick(rates["heuristic"])
        ppo_rates = {name: {"steps_per_s": w, "steps_per_cpu_s": c} for name, (w, c) in rates.items()}
        ppo_sizes = {"preset": args.preset, "envs": cfg.num_envs, "epochs": args.epochs, "epoch_steps": epoch,
                     "ppo_repeats": args.ppo_repeats, "ppo_physics_steps": args.ppo_physics_steps}
        ppo_over_physics = pick(rates["stl_h30"]) / pick(rates["physics"])
        if with_c:
            ppo_sizes.update(backends=backends, c_threads=c_threads, c_threads_ppo=cores)
            c_host = rates[f"c_physics_host_t{cores}"]
            c_over_mjx = pick(rates["stl_h30_mujoco_c"]) / pick(rates["stl_h30"])
            ppo_over_c_physics = pick(rates["stl_h30_mujoco_c"]) / pick(c_host)
            for label, i in (("wall", 0), ("cpu", 1)):
                print(f"ratio backends clock={label} c_over_mjx={rates['stl_h30_mujoco_c'][i] / rates['stl_h30'][i]:.3f} "
                      f"ppo_over_c_physics={rates['stl_h30_mujoco_c'][i] / c_host[i]:.3f} "
                      f"c_physics_over_mjx_physics={c_host[i] / rates['physics'][i]:.3f} "
                      f"c_physics_jit_over_host={rates['c_physics_jit'][i] / c_host[i]:.3f}")
        print(f"ratio stl_over_heuristic wall={rates['stl_h30'][0] / rates['heuristic'][0]:.3f} "
              f"cpu={rates['stl_h30'][1] / rates['heuristic'][1]:.3f}")
        for name in ("stl_h30", "heuristic"):
            print(f"ratio ppo_over_physics reward={name} wall={rates[name][0] / rates['physics'][0]:.3f} "
                  f"cpu={rates[name][1] / rates['physics'][1]:.3f}")

    cfg_env = default_config("mg")
    variants = {
        "physics": (BarkourJoystick(cfg_env, reward=ZeroReward()), True),
        "env_zero_reward": (BarkourJoystick(cfg_env, reward=ZeroReward()), False),
        "stl_h30": (BarkourJoystick(cfg_env, reward=stl30), False),
        "stl_h1": (BarkourJoystick(cfg_env, reward=stl1), False),
    }
    runners = {name: make_runner(env, args.env_envs, args.unroll, phys) for name, (env, phys) in variants.items()}
    best = interleaved_rates(runners, args.env_envs * args.unroll, args.env_calls)
    for name, (w, c) in best.items():
        print(f"env envs={args.env_envs} variant={name} steps_per_s={w:.0f} steps_per_cpu_s={c:.0f} device={platform}")
    r = {name: pick(v) for name, v in best.items()}
    print(f"ratio stl_env_over_zero_reward_env={r['stl_h30'] / r['env_zero_reward']:.3f} "
          f"zero_reward_env_over_physics={r['env_zero_reward'] / r['physics']:.3f}")
    print(f"clock {clock}")
    result = {"stl_over_heuristic": ratio_train, "stl_env_over_physics": r["stl_h30"] / r["physics"],
              "h30_over_h1": r["stl_h30"] / r["stl_h1"], "ppo_over_physics": ppo_over_physics,
              "stl_env_over_zero_reward_env": r["stl_h30"] / r["env_zero_reward"],
              "c_over_mjx": c_over_mjx, "ppo_over_c_physics": ppo_over_c_physics}
    env_rates = {name: {"steps_per_s": w, "steps_per_cpu_s": c} for name, (w, c) in best.items()}
    if not args.no_raw:
        write_raw("train-throughput" + ("" if args.preset == "cpu" else f"-{args.preset}"), meta,
                  {"result": result, "ppo_rates": ppo_rates, "env_rates": env_rates}, clock=clock, spec_set=ref,
                  sizes={"ppo": ppo_sizes or "skipped (--skip-ppo)", "env_envs": args.env_envs,
                         "env_calls": args.env_calls, "unroll": args.unroll})
    print(f"RESULT stl_over_heuristic={ratio_train:.3f} stl_env_over_physics={r['stl_h30'] / r['physics']:.3f} "
          f"h30_over_h1={r['stl_h30'] / r['stl_h1']:.3f} ppo_over_physics={ppo_over_physics:.3f} "
          f"c_over_mjx={c_over_mjx:.3f} ppo_over_c_physics={ppo_over_c_physics:.3f}")


if __name__ == "__main__":
    main()
