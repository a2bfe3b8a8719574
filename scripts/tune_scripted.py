#!/usr/bin/env python
"""Offline CMA-ES tuner of the scripted gait expert's parameter table (MuJoCo C rollouts).

For one gait regime and one knot speed it searches a box of controller parameters
(``SEARCH_SPACE[gait]``; the rest stay at the table's / default values) minimising

    cost = mean_i [ 4 (1 - alive_i) + e_i + 3 max(0, e_i - 0.1) + pattern_i + 1.5 (1 - gait_i)
                    + w_steady (rms_i(wz) + rms_i(vy)) ] + 2 max_i (1 - alive_i)

over ``--rollouts`` rollouts per candidate (alive_i: share of the steps before termination;
e_i: |mean body vx after the 50-step warm-up - cmd| / cmd; pattern_i: deviation from the gait's
contact-set pattern, see ``pattern_penalty``; gait_i: share of the strides that specloco's gait
classifier, ``specloco.eval.gait_classifier``, labels as the regime's gait; rms_i(wz), rms_i(vy): the
root-mean-square yaw rate (rad/s) and body-frame lateral speed (m/s) after the warm-up, which the
command asks to be zero: without them a knot can track vx while the body sways and yaws at every step,
as the walking trot did at 0.6-0.7 m/s, rms yaw rate 0.7 rad/s; ``--w-steady``, default 1). All candidates of a generation share their initial
perturbation seed (common random numbers) and the seed changes every generation, so the search
does not overfit one start. The best mean of a generation is re-evaluated on fresh seeds before it
is accepted as the incumbent, and the incumbent is written to the table after every improvement
(atomic write), so an interrupted run keeps its progress.

Examples::

    python scripts/tune_scripted.py --report --rollouts 20 --steps 500 --seed 777 --out runs/scripted
    python scripts/tune_scripted.py --report --engine mjx --rollouts 4 --seed 777
    python scripts/tune_scripted.py --gait trot --speed 1.0 --gens 40
    python scripts/tune_scripted.py --gait walking_trot --speed 0.3 --gens 30 --rollouts 4 --steps 300

The search is the ``cma`` package's CMA-ES (``pip install 'specloco[tune]'``) in normalised [0, 1]
coordinates of the search box: a candidate outside the box is evaluated at its clipped point and
penalised by its squared distance to the box. The rollouts are :mod:`specloco.experts.tuning`'s.
"""

from __future__ import annotations

import argparse
import csv
import datetime as _dt
import json
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("JAX_PLATFORMS", "cpu")

import cma  # noqa: E402
import numpy as np  # noqa: E402

from specloco._io import atomic_write, atomic_write_text  # noqa: E402
from specloco.eval import gait_classifier as gc  # noqa: E402
from specloco.experts import scripted as S  # noqa: E402
from specloco.experts import tuning  # noqa: E402
from specloco.robot import load_model  # noqa: E402
from specloco.vocab import GAITS  # noqa: E402

SEARCH_SPACE: dict[str, dict[str, tuple[float, float]]] = {
    "walking_trot": {
        "fh_offset": (0.35, 0.65),
        "freq": (1.5, 4.5), "duty": (0.5, 0.75), "step_gain": (0.5, 2.5), "swing_h": (0.03, 0.10),
        "body_h": (0.21, 0.29), "x_nom": (-0.05, 0.05), "k_raibert": (0.0, 0.15),
        "k_grav": (0.5, 1.3), "k_thrust": (0.0, 60.0), "kv_thrust": (0.0, 80.0),
        "kp_pitch": (0.0, 200.0), "kd_pitch": (0.0, 15.0), "kp_roll": (0.0, 200.0), "kd_roll": (0.0, 15.0),
        "k_amp": (0.0, 1.5), "lead": (0.0, 0.06), "k_int": (0.0, 2.0),
    },
    "trot": {
        "fh_offset": (0.35, 0.65),
        "freq": (2.0, 5.0), "duty": (0.3, 0.6), "step_gain": (0.5, 2.5), "swing_h": (0.03, 0.12),
        "body_h": (0.21, 0.29), "x_nom": (-0.05, 0.05), "k_raibert": (0.0, 0.15),
        "k_grav": (0.5, 1.3), "k_thrust": (0.0, 60.0), "kv_thrust": (0.0, 80.0),
        "kp_pitch": (0.0, 200.0), "kd_pitch": (0.0, 15.0), "kp_roll": (0.0, 200.0), "kd_roll": (0.0, 15.0),
        "k_amp": (0.0, 1.5), "lead": (0.0, 0.06), "k_int": (0.0, 2.0),
    },
    "bound": {
        "freq": (2.0, 5.0), "duty": (0.25, 0.55), "step_gain": (0.5, 2.5), "swing_h": (0.03, 0.12),
        "body_h": (0.21, 0.29), "x_nom": (-0.05, 0.05), "k_raibert": (0.0, 0.15),
        "k_grav": (0.5, 1.5), "k_thrust": (0.0, 60.0), "kv_thrust": (0.0, 80.0),
        "kp_pitch": (0.0, 300.0), "kd_pitch": (0.0, 30.0), "kp_roll": (0.0, 200.0), "kd_roll": (0.0, 15.0),
        "k_amp": (0.0, 1.5), "lead": (0.0, 0.06), "k_int": (0.0, 2.0), "fh_offset": (0.3, 0.7),
        "pitch_ref": (-0.1, 0.1), "kh_pitch": (0.0, 80.0), "kh_pitch_d": (0.0, 6.0), "ramp_t": (0.2, 1.2),
        "k_height": (0.0, 1500.0),
    },
}


def pattern_penalty(gait: str, shares: dict[str, float]) -> float:
    """Deviation of a rollout's contact shares from the gait's pattern (0 when it matches)."""
    if gait == "bound":
        pair = shares["front_only"] + shares["hind_only"]
        return max(0.0, 0.55 - pair) + 3.0 * max(0.0, shares["diagonal_only"] - 0.03)
    # trotting gaits: diagonal pairs carry the body; lateral or single-pair support is a defect
    bad = shares["front_only"] + shares["hind_only"] + shares["lateral_only"]
    return max(0.0, bad - 0.15)


def classifier_share(gait: str, contacts: np.ndarray) -> float:
    """Share of strides that specloco's gait classifier labels as ``gait``."""
    return float(gc.classify_gait(contacts, dt=0.02).shares.get(gait, 0.0))


def rollout_costs(out: dict, gait: str, speed: float, warmup: int = 50, w_pat: float = 1.0,
                  w_cls: float = 1.5, w_steady: float = 1.0) -> np.ndarray:
    """Per-rollout cost terms (see the module docstring)."""
    alive = out["alive"]
    T = alive.shape[1]
    n_alive = alive.sum(1)
    costs = []
    for i in range(alive.shape[0]):
        f = n_alive[i] / T
        end = int(n_alive[i])
        if end > warmup + 10:
            vx = out["vx_body"][i, warmup:end].mean()
            e = abs(vx - speed) / max(abs(speed), 0.1)
            valid = np.zeros(T, bool)
            valid[warmup:end] = True
            pat = pattern_penalty(gait, tuning.contact_shares(out["contacts"][i], valid))
            if w_cls:
                pat += (w_cls / w_pat) * (1.0 - classifier_share(gait, out["contacts"][i, warmup:end]))
            sway = np.sqrt(np.mean(out["wz"][i, warmup:end] ** 2)) + np.sqrt(np.mean(out["vy_body"][i, warmup:end] ** 2))
        else:
            e, pat, sway = 1.0, 1.0, 1.0
        costs.append(4 * (1 - f) + e + 3 * max(0.0, e - 0.1) + w_pat * pat + w_steady * sway)
    return np.asarray(costs), n_alive / T


def evaluate(model, pvecs, gait, speed, rollouts, steps, seed, action_scale, w_steady=1.0):
    """Cost of each parameter vector (rows of pvecs) over ``rollouts`` seeded rollouts."""
    k = len(pvecs)
    rep = np.repeat(pvecs, rollouts, axis=0)
    out = tuning.rollout_params(model, rep, GAITS.index(gait), speed, steps=steps, seed=seed,
                                action_scale=action_scale)
    c, f = rollout_costs(out, gait, speed, w_steady=w_steady)
    c = c.reshape(k, rollouts)
    f = f.reshape(k, rollouts)
    return c.mean(1) + 2 * (1 - f).max(1)


def load_table_json(path: Path) -> dict:
    if path.exists():
        return json.loads(path.read_text())
    return {"format": S.TABLE_FORMAT, "gaits": {}}


def save_knot(path: Path, gait: str, speed: float, params: dict, meta: dict) -> None:
    data = load_table_json(path)
    data.setdefault("format", S.TABLE_FORMAT)
    data.setdefault(
        "description",
        "Scripted-expert parameters per gait at tuned |vx| knots (interpolated linearly between "
        "knots). Produced by scripts/tune_scripted.py (CMA-ES on MuJoCo C rollouts of "
        "specloco/robot/barkour_vb.xml).",
    )
    knots = data.setdefault("gaits", {}).setdefault(gait, {}).setdefault("knots", [])
    knots[:] = [k for k in knots if abs(float(k["speed"]) - speed) > 1e-9]
    knots.append({"speed": speed, "params": {k: round(float(v), 6) for k, v in params.items()}, "tuning": meta})
    knots.sort(key=lambda k: float(k["speed"]))
    atomic_write_text(path, json.dumps(data, indent=1) + "\n")


REPORT_COLUMNS = (
    "engine", "cmd_vx", "gait", "rollouts", "steps", "survival", "success", "mean_vx", "std_vx", "cot",
    "front_only", "hind_only", "diagonal_only", "three_plus", "flight", "dominant", "classified_gait",
    "classified_share", "action_saturation",
)


def classified_gait(out: dict, warmup: int) -> tuple[str, float]:
    """Pooled label of specloco's gait classifier over the rollouts (post-warm-up, alive steps)."""
    analyses = []
    for i in range(out["contacts"].shape[0]):
        end = int(out["alive"][i].sum())
        if end > warmup + 25:
            analyses.append(gc.classify_gait(out["contacts"][i, warmup:end], dt=0.02))
    label, share, _ = gc.pool_gaits(analyses)
    return (label or "n/a"), float(share)


def report(args) -> int:
    """Protocol table of the bundled (or --table) expert: one row per engine and speed -> metrics.csv."""
    model = load_model()
    expert = S.ScriptedExpert(params=args.table if args.table.exists() else None)
    speeds = [float(v) for v in args.speeds.split(",")]
    engines = list(tuning.ENGINES) if args.engine == "both" else [args.engine]
    rows = []
    for engine in engines:
        t0 = time.time()
        if engine == "c":
            outs = {v: tuning.rollout(model, v, steps=args.steps, seed=args.seed, n=args.rollouts, expert=expert)
                    for v in speeds}
        else:
            n = args.mjx_rollouts or args.rollouts
            big = tuning.rollout(model, np.repeat(speeds, n), steps=args.steps, seed=args.seed, n=n * len(speeds),
                                 expert=expert, engine="mjx")
            outs = {v: {k: (a[i * n:(i + 1) * n] if np.ndim(a) else a) for k, a in big.items()} for i, v in enumerate(speeds)}
        for v in speeds:
            o = outs[v]
            sm = tuning.summarize(o, warmup=args.warmup)
            vx_mean = o["vx_body"][:, args.warmup:].mean(1)
            rows.append({
                "engine": engine, "cmd_vx": v, "gait": GAITS[int(S.gait_index(v))], "rollouts": len(o["cmd"]),
                "steps": args.steps, "survival": sm["survival"], "success": sm["success"], "mean_vx": sm["mean_vx"],
                "std_vx": float(vx_mean.std()), "cot": sm["cot"], **{k: sm["shares"][k] for k in
                ("front_only", "hind_only", "diagonal_only", "three_plus", "flight")},
                "dominant": sm["dominant"], "action_saturation": sm["saturation"],
            })
            rows[-1]["classified_gait"], rows[-1]["classified_share"] = classified_gait(o, args.warmup)
            r = rows[-1]
            print(f"{engine:4s} vx {v:4.2f} {r['gait']:12s} survival {100 * r['survival']:5.1f}%  success "
                  f"{100 * r['success']:5.1f}%  mean vx {r['mean_vx']:.3f}  cot {r['cot']:.2f}  front+hind "
                  f"{r['front_only'] + r['hind_only']:.2f}  diag {r['diagonal_only']:.2f}  contacts {r['dominant']}  "
                  f"gait {r['classified_gait']} ({100 * r['classified_share']:.0f}%)",
                  flush=True)
        print(f"{engine}: {time.time() - t0:.0f}s", flush=True)
    if args.out:
        def write(f):
            w = csv.DictWriter(f, fieldnames=REPORT_COLUMNS)
            w.writeheader()
            for r in rows:
                w.writerow({k: (round(x, 4) if isinstance(x, float) else x) for k, x in r.items()})

        atomic_write(args.out / "metrics.csv", write)
        print(f"wrote {args.out / 'metrics.csv'}")
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--report", action="store_true",
                    help="instead of tuning, measure the protocol table (--speeds, --rollouts, --steps, --engine)")
    ap.add_argument("--speeds", default="0.3,0.5,0.7,1.0,1.3,1.6,1.9,2.0,2.1")
    ap.add_argument("--engine", choices=(*tuning.ENGINES, "both"), default="c")
    ap.add_argument("--mjx-rollouts", type=int, default=None, help="rollouts per speed in MJX (default --rollouts)")
    ap.add_argument("--warmup", type=int, default=50)
    ap.add_argument("--out", type=Path, default=None, help="report: folder for metrics.csv")
    ap.add_argument("--gait", choices=GAITS)
    ap.add_argument("--speed", type=float, help="knot speed |vx|, m/s")
    ap.add_argument("--gens", type=int, default=40)
    ap.add_argument("--time-budget", type=float, default=600.0, help="seconds; stop after this")
    ap.add_argument("--rollouts", type=int, default=4)
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--sigma", type=float, default=0.15, help="initial step size in box units")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--popsize", type=int, default=None)
    ap.add_argument("--table", type=Path, default=S.PARAMS_PATH)
    ap.add_argument("--start", choices=("table", "default"), default="table",
                    help="start from the table interpolated at --speed, or from DEFAULT_PARAMS")
    ap.add_argument("--start-at", type=float, default=None,
                    help="with --start table: interpolate the start point at this speed instead of --speed")
    ap.add_argument("--action-scale", type=float, default=0.3)
    ap.add_argument("--w-steady", type=float, default=1.0,
                    help="weight of the rms yaw rate + lateral speed term of the cost (0: the cost before it)")
    ap.add_argument("--only", default=None, help="comma-separated subset of the search space to tune")
    args = ap.parse_args(argv)
    if args.report:
        return report(args)
    if args.gait is None or args.speed is None:
        ap.error("--gait and --speed are required unless --report is given")

    model = load_model()
    gait, speed = args.gait, args.speed
    space = dict(SEARCH_SPACE[gait])
    if args.only:
        space = {k: space[k] for k in args.only.split(",")}
    names = list(space)
    lo = np.array([space[k][0] for k in names])
    hi = np.array([space[k][1] for k in names])
    if args.start == "table" and args.table.exists():
        table = S.ParamTable.load(args.table)
        at = speed if args.start_at is None else args.start_at
        base = np.asarray(table.params_at(GAITS.index(gait), at), dtype=np.float64)
    else:
        base = np.array([S.DEFAULT_PARAMS[gait][k] for k in S.PARAM_NAMES], dtype=np.float64)
    idx = [S.PARAM_NAMES.index(k) for k in names]

    def to_pvec(u):
        p = np.tile(base, (len(u), 1))
        p[:, idx] = lo + np.clip(u, 0, 1) * (hi - lo)
        return p

    u0 = np.clip((base[idx] - lo) / (hi - lo), 0, 1)
    # cma's seed 0 would mean "from the clock"; maxstd keeps the search within the box's scale
    opts = {"seed": args.seed + 1, "maxstd": 1.0, "verbose": -9}
    if args.popsize:
        opts["popsize"] = args.popsize
    es = cma.CMAEvolutionStrategy(u0, args.sigma, opts)
    t0 = time.time()
    eval_seed = 10_000 * (args.seed + 1)
    best_u = u0
    best_cost = float(evaluate(model, to_pvec(u0[None]), gait, speed, 2 * args.rollouts, args.steps, eval_seed, args.action_scale, args.w_steady)[0])
    print(f"start cost {best_cost:.3f} ({gait} @ {speed} m/s, {len(names)} params, lambda={es.popsize})", flush=True)
    for gen in range(args.gens):
        if time.time() - t0 > args.time_budget:
            print("time budget reached", flush=True)
            break
        u = np.asarray(es.ask())
        pen = np.sum((u - np.clip(u, 0, 1)) ** 2, axis=1)  # keep the mean inside the box
        costs = evaluate(model, to_pvec(u), gait, speed, args.rollouts, args.steps, args.seed * 1000 + gen, args.action_scale, args.w_steady)
        es.tell(list(u), list(costs + 10 * pen))
        cand = np.clip(u[int(np.argmin(costs))], 0, 1)
        both = np.stack([cand, np.clip(es.mean, 0, 1)])
        recheck = evaluate(model, to_pvec(both), gait, speed, 2 * args.rollouts, args.steps, eval_seed + gen + 1, args.action_scale, args.w_steady)
        j = int(np.argmin(recheck))
        improved = recheck[j] < best_cost
        if improved:
            # confirm on the incumbent's seed too, so a lucky seed does not win
            ref = evaluate(model, to_pvec(np.stack([best_u, both[j]])), gait, speed, 2 * args.rollouts, args.steps, eval_seed, args.action_scale, args.w_steady)
            improved = ref[1] <= ref[0]
            if improved:
                best_u, best_cost = both[j], float(max(recheck[j], ref[1]))
                params = dict(zip(S.PARAM_NAMES, to_pvec(best_u[None])[0]))
                meta = {
                    "cost": round(best_cost, 4), "generation": gen, "rollouts": args.rollouts,
                    "steps": args.steps, "seed": args.seed, "tuned": sorted(names),
                    "date": _dt.date.today().isoformat(), "action_scale": args.action_scale,
                    "w_steady": args.w_steady,
                }
                save_knot(args.table, gait, speed, params, meta)
        print(
            f"gen {gen:3d}  min {costs.min():.3f}  median {np.median(costs):.3f}  recheck {recheck.min():.3f}"
            f"  best {best_cost:.3f}{' *' if improved else ''}  sigma {es.sigma:.3f}  t {time.time() - t0:.0f}s",
            flush=True,
        )
    final = dict(zip(names, to_pvec(best_u[None])[0][idx]))
    print("best", json.dumps({k: round(float(v), 4) for k, v in final.items()}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
