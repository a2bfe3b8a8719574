"""``specloco stl check`` and ``specloco stl robustness``."""

from __future__ import annotations

import csv
import io
import math
import sys
from pathlib import Path

import jax
import numpy as np

from specloco._cli import command_group, parse_pairs
from specloco._io import atomic_write_text
from specloco.catalog import SIGNALS
from specloco.stl import ast
from specloco.stl.errors import SpecError, TraceError, UnboundParameterError
from specloco.stl.parse import parse_formula
from specloco.stl.printer import format_formula
from specloco.stl.robustness import compile_formula, compile_spec
from specloco.stl.specset import load_spec_set, validate_spec_set
from specloco.vocab import GROUPS


def register(subparsers) -> None:
    sub = command_group(subparsers, "stl", "parse, check and evaluate STL formulas and spec sets", "stl_command")

    check = sub.add_parser("check", help="parse a formula or a spec set and report errors")
    check.add_argument("spec_set", nargs="?", help="spec-set YAML path or bundled name")
    check.add_argument("--formula", help="a formula to parse instead of a spec set")
    check.set_defaults(func=_check)

    rob = sub.add_parser("robustness", help="robustness of formulas over a CSV trace, per step")
    rob.add_argument("--formula", action="append", default=[], help="formula (repeatable); columns f0, f1, ...")
    rob.add_argument("--spec-set", help="spec-set YAML path or bundled name; columns named by spec")
    rob.add_argument("--trace", required=True, help="CSV: one row per control step, one column per signal")
    rob.add_argument("--param", action="append", default=[], metavar="NAME=NUMBER", help="parameter value")
    rob.add_argument("--horizon", type=int, default=None, help="value of the window symbol H")
    rob.add_argument("--semantics", default="exact", help="exact | softmin:BETA | lse:TEMP (default exact)")
    rob.add_argument("--out", help="output CSV (default: standard output)")
    rob.set_defaults(func=_robustness)


def _check(args) -> int:
    if bool(args.formula) == bool(args.spec_set):
        raise SpecError("give exactly one of --formula TEXT or a SPECSET path/name")
    if args.formula is not None:
        f = parse_formula(args.formula)
        names = sorted(ast.names_in(f))
        print(f"ok: {format_formula(f)}  (identifiers: {', '.join(names) or 'none'})")
        return 0
    spec_set = load_spec_set(args.spec_set)
    validate_spec_set(spec_set, SIGNALS)
    groups = {g: sum(s.group == g for s in spec_set.specs) for g in GROUPS}
    fitted = sum(all(r.value is not None for r in s.params.values()) for s in spec_set.specs)
    print(
        f"ok: spec set {spec_set.name!r} ({spec_set.setting}): {len(spec_set.specs)} specs "
        f"(safety {groups['safety']}, tracking {groups['tracking']}, pattern {groups['pattern']}), "
        f"{fitted} fully parameterised, {len(spec_set.active_specs)} active"
    )
    return 0


def read_trace_csv(path: str) -> dict[str, np.ndarray]:
    """Read a trace CSV (header row of signal names, one row per step) into name -> [T] float64."""
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise TraceError(f"{path}: cannot read trace: {exc}") from None
    rows = list(csv.reader(io.StringIO(text)))
    rows = [r for r in rows if any(cell.strip() for cell in r)]
    if not rows:
        raise TraceError(f"{path}: the trace is empty (expected a header row of signal names)")
    header = [h.strip() for h in rows[0]]
    if len(set(header)) != len(header) or any(not h for h in header):
        raise TraceError(f"{path}: the header has empty or repeated column names: {header}")
    if len(rows) < 2:
        raise TraceError(f"{path}: the trace has a header but no data rows")
    data = np.empty((len(rows) - 1, len(header)), np.float64)
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise TraceError(f"{path}: line {i} has {len(row)} values, the header has {len(header)}")
        for j, cell in enumerate(row):
            try:
                value = float(cell)
            except ValueError:
                raise TraceError(f"{path}: line {i}, column {header[j]!r}: {cell!r} is not a number") from None
            if not math.isfinite(value):
                raise TraceError(f"{path}: line {i}, column {header[j]!r}: value {cell.strip()} is not finite")
            data[i - 2, j] = value
    return {h: data[:, j] for j, h in enumerate(header)}


def _robustness(args) -> int:
    if bool(args.formula) == bool(args.spec_set):
        raise SpecError("give --formula (one or more) or --spec-set, not both and not neither")
    trace = read_trace_csv(args.trace)
    params = parse_pairs(args.param, "--param", error=SpecError, what="NAME=NUMBER", value=float)
    columns: list[tuple[str, object, dict]] = []
    if args.formula:
        for i, text in enumerate(args.formula):
            f = parse_formula(text)
            windows = {k: v for k, v in params.items() if k in ast.window_symbols(f)}
            c = compile_formula(f, list(trace), windows=windows, horizon=args.horizon, semantics=args.semantics,
                                where=f"formula f{i}")
            missing = [p for p in c.params if p not in params]
            if missing:
                raise UnboundParameterError(missing, where=f"formula f{i} (not a column of {args.trace}; pass --param)")
            columns.append((f"f{i}", c, params))
    else:
        spec_set = load_spec_set(args.spec_set)
        horizon = args.horizon if args.horizon is not None else spec_set.horizon
        for spec in spec_set.specs:
            values = {n: r.value for n, r in spec.params.items() if r.value is not None}
            values.update({k: v for k, v in params.items() if k in spec.params})
            c = compile_spec(spec, list(trace), horizon=horizon, semantics=args.semantics)
            missing = [p for p in c.params if p not in values]
            if missing:
                raise UnboundParameterError(missing, where=f"spec {spec.name!r} (fit the spec set or pass --param)")
            columns.append((spec.name, c, values))
    with jax.enable_x64(True):
        results = [(name, np.asarray(c.robustness(trace, p))) for name, c, p in columns]
    steps = trace["t"] if "t" in trace else np.arange(len(next(iter(trace.values()))))
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["t"] + [name for name, _ in results])
    for i, t in enumerate(steps):
        writer.writerow([_fmt(t)] + [_fmt(r[i]) for _, r in results])
    if args.out:
        atomic_write_text(Path(args.out), out.getvalue())
    else:
        sys.stdout.write(out.getvalue())
    return 0


def _fmt(x) -> str:
    x = float(x)
    if x.is_integer() and abs(x) < 1e15:
        return str(int(x))
    return repr(x)
