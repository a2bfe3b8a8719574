"""Named starting points for :class:`~specloco.train.config.TrainConfig`.

``smoke``
    For a CPU: 32 envs, PPO batches of 32 × 4 minibatches × unroll 10 = 1280 env steps, 200-step
    episodes, 16 evaluation envs, an evaluation + checkpoint every 10 000 steps, a 20 000-step budget.
    It checks that everything runs (the policy does not learn to walk in that budget); on a 2-core
    CPU the steps themselves take well under a minute, compiling the env and the PPO update takes
    longer (a few minutes cold, much less from the persistent compilation cache).

``cpu``
    The smoke preset's PPO settings with the batch shape that trains fastest on a 2-core CPU
    (``benchmarks/train_profile.py``): 128 envs, batches of 128 × 4 minibatches × unroll 10 = 5120
    env steps (each env still contributes 4 unrolls of 10 steps per batch, and each transition is
    used in 2 passes), a 400 000-step budget with an evaluation + checkpoint every 100 000 steps.
    The MJX physics costs about the same CPU time per env step at 32 and at 128 envs, while the env's
    bookkeeping per env step falls from about 22 to 9 µs (the profile: 178 vs 208 CPU µs per env step
    in all; ``train_throughput`` on a loaded machine measured the same steps per CPU second as
    ``smoke`` and 1.5× the wall-clock rate). The learning per env step differs from ``smoke`` (4×
    fewer, 4× larger gradient steps); it has not been benchmarked for learning.

``paper``
    The paper code's PPO settings (8192 envs, batch 256, 32 minibatches, 4 updates per batch, unroll
    30, discount 0.955, lr 1.5e-4, entropy 0.004, policy 4×128, Brax's default value net 5×256,
    observation normalisation, 1000-step episodes), for a GPU. The budget is a config value; the
    default 400 M env steps is what the paper's code trained per policy. One PPO batch is 245 760
    env steps; an evaluation + checkpoint every 40 M steps (10 over the default budget).
"""

from __future__ import annotations

from typing import Any

from specloco.train.config import TrainConfig, TrainConfigError, validate

PRESETS: dict[str, TrainConfig] = {
    "smoke": TrainConfig(preset="smoke"),
    "cpu": TrainConfig(preset="cpu", num_envs=128, batch_size=128, num_timesteps=400_000, eval_every=100_000),
    "paper": TrainConfig(
        preset="paper",
        num_timesteps=400_000_000,
        num_envs=8192,
        episode_length=1000,
        unroll_length=30,
        batch_size=256,
        num_minibatches=32,
        num_updates_per_batch=4,
        discounting=0.955,
        learning_rate=1.5e-4,
        entropy_cost=0.004,
        normalize_observations=True,
        policy_hidden_layer_sizes=(128, 128, 128, 128),
        value_hidden_layer_sizes=(256, 256, 256, 256, 256),
        eval_every=40_000_000,
        num_eval_envs=128,
        log_training_metrics=True,
    ),
}


def preset(name: str, **overrides: Any) -> TrainConfig:
    """The named preset with field overrides applied (and validated).

    Raises:
      TrainConfigError: unknown preset name (the message lists the valid ones) or bad override.
    """
    if name not in PRESETS:
        raise TrainConfigError(f"unknown preset {name!r}; valid: {', '.join(PRESETS)}")
    cfg = PRESETS[name]
    if overrides:
        cfg = cfg.replace(**overrides)
    validate(cfg)
    return cfg
