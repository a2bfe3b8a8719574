"""A formula's robustness on a hand-made trace, with specloco's STL engine.

Parses a past-time STL formula, binds it to two signals and a horizon, and evaluates it on a
3-second trace written by hand: the robot tracks 1.0 m/s, then slows to 0.7 m/s. Robustness is
how far the formula is from failing. Positive means it holds, negative means it is violated.

    python examples/formula_robustness.py [--out runs/examples/formula] [--eps 0.1] [--horizon 10]

Writes OUT/robustness.csv (time, vx, robustness per step) and OUT/summary.json.
"""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

import numpy as np

from specloco import stl

# "Over the last H steps, |vx - vx_cmd| stayed within eps": vx and vx_cmd are signals, eps is a
# threshold parameter (any identifier that is not a signal), H the robustness horizon.
FORMULA = "G[0,H](abs(vx - vx_cmd) <= eps)"
DT = 0.02  # one control step, s


def hand_made_trace(seconds: float = 3.0) -> dict[str, np.ndarray]:
    """Commanded 1.0 m/s; the robot tracks it with a small wobble for 2 s, then slows to 0.7 m/s."""
    t = np.arange(int(round(seconds / DT))) * DT
    vx = np.where(t < 2.0, 1.0 + 0.04 * np.sin(2 * np.pi * 2.5 * t), 0.7)
    return {"t": t, "vx": vx.astype(np.float32), "vx_cmd": np.full(t.shape, 1.0, np.float32)}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="runs/examples/formula", help="output folder (default: %(default)s)")
    parser.add_argument("--eps", type=float, default=0.1, help="tracking tolerance, m/s (default: %(default)s)")
    parser.add_argument("--horizon", type=int, default=10, help="robustness horizon H, steps (default: %(default)s)")
    args = parser.parse_args(argv)

    formula = stl.parse_formula(FORMULA)
    print(f"formula:    {stl.format_formula(formula)}")
    print(f"names:      {sorted(stl.variables_in(formula))} (signals: vx, vx_cmd; the rest are thresholds)")

    trace = hand_made_trace()
    compiled = stl.compile_formula(formula, signals=["vx", "vx_cmd"], horizon=args.horizon)
    rho = np.asarray(compiled.robustness({"vx": trace["vx"], "vx_cmd": trace["vx_cmd"]}, {"eps": args.eps}))

    violated = np.flatnonzero(rho < 0)
    first = float(trace["t"][violated[0]]) if violated.size else None
    summary = {"formula": stl.format_formula(formula), "eps": args.eps, "horizon": args.horizon,
               "steps": int(rho.size), "robustness_at_1s": float(rho[int(1.0 / DT)]),
               "robustness_last": float(rho[-1]), "robustness_min": float(rho.min()),
               "first_violation_s": first}
    for when, key in (("t = 1.0 s", "robustness_at_1s"), ("the end", "robustness_last")):
        print(f"robustness at {when + ':':10} {summary[key]:+.3f} ({'holds' if summary[key] >= 0 else 'violated'})")
    print("first violated at t = " + (f"{first:.2f} s" if first is not None else "never"))

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "robustness.csv", "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["t_s", "vx", "vx_cmd", "robustness"])
        for row in zip(trace["t"], trace["vx"], trace["vx_cmd"], rho):
            w.writerow([f"{v:.4f}" for v in row])
    (out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {out / 'robustness.csv'} and {out / 'summary.json'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
