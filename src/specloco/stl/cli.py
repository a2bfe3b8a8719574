"""``specloco stl check`` and ``specloco stl robustness``.

In a formula every identifier that is not a signal is a parameter. ``check`` lists the two apart and
warns on a parameter that is a few edits from a signal name (a likely misspelling, see
:mod:`specloco.stl.identifiers`); ``robustness`` tells a signal missing from the trace from a
parameter without a value.
"""

from __future__ import annotations

import csv
import io
import math
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from specloco._cli import command_group, output_path, parse_pairs
from specloco.stl.errors import SpecError, TraceError, UnboundParameterError
from specloco.vocab import GROUPS

if TYPE_CHECKING:
    import numpy as np


def register(subparsers) -> None:
    sub = command_group(subparsers, "stl", "parse, check and evaluate STL formulas and spec sets", "stl_command")

    check = sub.add_parser("check", help="parse a formula or a spec set, list its signals and parameters, "
                           "report errors and warn on likely misspelled signals")
    check.add_argument("spec_set", nargs="?", help="spec-set YAML path or bundled name")
    check.add_argument("--formula", help="a formula to parse instead of a spec set")
    check.set_defaults(func=_check)

    rob = sub.add_parser("robustness", help="robustness of formulas over a CSV trace, per step")
    rob.add_argument("--formula", action="append", default=[], help="formula (repeatable); columns f0, f1, ...")
    rob.add_argument("--spec-set", help="spec-set YAML path or bundled name; columns named by spec")
    rob.add_argument("--trace", required=True, help="CSV: one row per control step, one column per signal")
    rob.add_argument("--param", action="append", default=[], metavar="NAME=NUMBER", help="parameter value")
    rob.add_argument("--horizon", type=int, default=None, help="value of the window symbol H")
    rob.add_argument("--semantics", default="exact", help="exact | softmin:BETA | lse:TEMP")
    rob.add_argument("--out", help="output CSV (default: standard output)")
    rob.set_defaults(func=_robustness)


def _check(args) -> int:
    """Parse and check; print ``ok: ...`` with the signals and the parameters apart (standard output),
    and one ``warning: NAME: not a signal; did you mean SIGNAL?`` per likely misspelling (standard
    error; the exit code stays 0)."""
    from specloco.catalog import SIGNALS
    from specloco.stl import ast
    from specloco.stl.identifiers import classify, misspelling_note
    from specloco.stl.parse import parse_formula
    from specloco.stl.printer import format_formula
    from specloco.stl.specset import load_spec_set, validate_spec_set

    if bool(args.formula) == bool(args.spec_set):
        raise SpecError("give exactly one of --formula TEXT or a SPECSET path/name")
    if args.formula is not None:
        f = parse_formula(args.formula)
        ids = classify(f, SIGNALS)
        print(f"ok: {format_formula(f)}")
        _print_names("signals", ids.signals)
        _print_names("parameters", ids.parameters)
        if ids.windows:
            _print_names("window symbols", ids.windows)
        _warn([misspelling_note(p, SIGNALS) for p in ids.parameters])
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
    signals = sorted({n for s in spec_set.specs for n in ast.variables_in(s.ast) if n in SIGNALS})
    params = sorted({n for s in spec_set.specs for n in s.params})
    _print_names("signals", signals)
    _print_names("parameters", params)
    _warn([(f"spec {s.name!r}: {note}" if (note := misspelling_note(p, SIGNALS)) else None)
           for s in spec_set.specs for p in sorted(s.params)])
    return 0


def _print_names(label: str, names) -> None:
    print(f"  {label} ({len(names)}): {', '.join(names) or 'none'}")


def _warn(notes) -> None:
    for note in notes:
        if note:
            print(f"warning: {note}", file=sys.stderr)


def read_trace_csv(path: str) -> dict[str, np.ndarray]:
    """Read a trace CSV (header row of signal names, one row per step) into name -> [T] float64."""
    import numpy as np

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
    import jax
    import numpy as np

    from specloco._io import atomic_write_text
    from specloco.catalog import SIGNALS
    from specloco.stl import ast
    from specloco.stl.identifiers import misspelling_note
    from specloco.stl.parse import parse_formula
    from specloco.stl.robustness import compile_formula, compile_spec
    from specloco.stl.specset import load_spec_set

    if bool(args.formula) == bool(args.spec_set):
        raise SpecError("give --formula (one or more) or --spec-set, not both and not neither")
    out_csv = output_path(args.out, "--out") if args.out else None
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
            _missing_signals([p for p in missing if p in SIGNALS], trace, args.trace, f"formula f{i}")
            if missing:
                notes = [n for p in missing if (n := misspelling_note(p, SIGNALS))]
                raise UnboundParameterError(
                    missing, where=f"formula f{i} (not a column of {args.trace}; pass --param)",
                    note="; ".join(notes))
            columns.append((f"f{i}", c, params))
    else:
        spec_set = load_spec_set(args.spec_set)
        horizon = args.horizon if args.horizon is not None else spec_set.horizon
        for spec in spec_set.specs:
            values = {n: r.value for n, r in spec.params.items() if r.value is not None}
            values.update({k: v for k, v in params.items() if k in spec.params})
            c = compile_spec(spec, list(trace), horizon=horizon, semantics=args.semantics)
            missing = [p for p in c.params if p not in values]
            # in a spec set, an identifier that is not a declared parameter is a signal
            _missing_signals([p for p in missing if p not in spec.params], trace, args.trace, f"spec {spec.name!r}")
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
    if out_csv is not None:
        atomic_write_text(out_csv, out.getvalue())
    else:
        sys.stdout.write(out.getvalue())
    return 0


def _missing_signals(names: list[str], trace: dict, path: str, where: str) -> None:
    """Raise a :class:`TraceError` naming the signals the formula reads and the trace lacks, with the
    columns that look like them (a misspelled header: a column that is no known signal)."""
    from specloco.catalog import SIGNALS
    from specloco.stl.identifiers import near_signals

    if not names:
        return
    odd = [c for c in trace if c not in SIGNALS]
    hints = [f"column {', '.join(near)} for {n}?" for n in names if (near := near_signals(n, odd))]
    listed = ", ".join(repr(n) for n in names)
    raise TraceError(f"{where}: signal{'s' if len(names) > 1 else ''} missing from the trace {path}: {listed} "
                     f"(its columns: {', '.join(trace)})" + (f"; did you mean {'; '.join(hints)}" if hints else ""))


def _fmt(x) -> str:
    x = float(x)
    if x.is_integer() and abs(x) < 1e15:
        return str(int(x))
    return repr(x)
