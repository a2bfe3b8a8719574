"""Evaluate a policy and draw its gait diagram.

Runs the bundled distilled policy (gait-aware, shipped with specloco) at one commanded speed with
the evaluation protocol: a few rollouts, deterministic actions, no domain randomisation. It prints
survival, success and the classified gait, writes the evaluation directory and draws the footfall
diagram of rollout 0 after the warm-up.

    python examples/evaluate_gait.py [--out runs/examples/evaluate] [--speed 1.0] [--rollouts 2] [--steps 200]

Writes OUT/eval/ (metrics.json, metrics.csv, traces/: what `specloco evaluate` writes, so
`specloco report OUT/eval` works on it) and OUT/gait.png.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

# Keep compiled programs between runs, as the specloco commands do: a second run skips most of the compile.
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(Path.home() / ".cache" / "specloco" / "jax"))

from specloco import eval as ev  # noqa: E402 (after the cache setting)
from specloco.experts import resolve_actor  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="runs/examples/evaluate", help="output folder (default: %(default)s)")
    parser.add_argument("--speed", type=float, default=1.0, help="commanded forward speed, m/s (default: %(default)s)")
    parser.add_argument("--rollouts", type=int, default=2, help="rollouts (default: %(default)s)")
    parser.add_argument("--steps", type=int, default=200, help="control steps per rollout (default: %(default)s)")
    parser.add_argument("--warmup", type=int, default=50, help="steps left out of the metrics (default: %(default)s)")
    args = parser.parse_args(argv)
    out = Path(args.out)

    env = ev.make_env("mg")
    actor = resolve_actor("distilled", obs_size=env.observation_size, rollouts=args.rollouts)
    config = ev.EvalConfig(setting="mg", speeds=(args.speed,), rollouts=args.rollouts, steps=args.steps,
                           warmup=args.warmup)
    print(f"evaluating {actor.name} at {args.speed} m/s: {args.rollouts} rollouts x {args.steps} steps "
          "(the first call compiles the env; that takes most of the time)")
    run = ev.evaluate(actor, config, env=env, progress=False)
    ev.write_eval_dir(run, out / "eval")

    s = run.result.speeds[0]
    print(f"survival {100 * s.survival_rate:.0f} %, success {100 * s.success_rate:.0f} %, mean vx {s.vx_mean:.2f} m/s, "
          f"CoT {s.cot_mean:.2f}")
    print(f"prescribed gait {s.prescribed_gait}, dominant {s.dominant_gait} "
          f"({100 * s.gait_share:.0f} % of strides), gait match {s.gait_match}")

    trace = run.examples[0][0]  # rollout 0 at the (only) speed
    contacts = trace.contacts[args.warmup:trace.valid_steps]
    if contacts.shape[0] == 0:
        print(f"rollout 0 ended at step {trace.valid_steps}, within the warm-up: no gait diagram")
        return 1
    label = ev.classify_gait(contacts, trace.dt).label
    plot = ev.plot_gait_diagram(contacts, out / "gait.png", dt=trace.dt, t0_s=args.warmup * trace.dt,
                                title=f"{actor.name}, vx = {args.speed} m/s: {label}")
    if not plot.ok:
        print(f"no gait diagram: {plot.message}")
        return 1
    print(f"rollout 0: {label}; wrote {out / 'eval'} and {plot.path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
