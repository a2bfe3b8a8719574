"""``specloco fit`` and ``specloco filter``."""

from __future__ import annotations

import functools
import os
import tempfile
from pathlib import Path

from specloco._cli import ConfigFlags, Flag, add_command, console, output_path

_H = "robustness horizon H (default: the spec set's, or 10)"
_WARMUP = "steps dropped at the start of each trajectory"
_TRACKING_WARMUP = ("steps dropped at the start of each trajectory for the tracking specs, if more than --warmup "
                    "(default: --warmup; the bundled fitted sets use 150: the experts start standing and need "
                    "1-3 s to reach their speed; ours)")


@functools.cache
def _fit_flags() -> ConfigFlags:
    """``fit``'s flags (the fitting modules load JAX: loaded when ``fit`` is parsed)."""
    from specloco.fitting.thresholds import QUANTILE_OVER, FitConfig, FitError
    from specloco.stl.specset import SHARED_PARAMS

    return ConfigFlags(FitConfig, {
        "upper_q": "quantile for ceilings",
        "lower_q": "quantile for floors",
        "horizon": _H,
        "warmup": _WARMUP,
        "tracking_warmup": _TRACKING_WARMUP,
        "skip_unfittable": "leave specs whose regime has no valid expert samples unfitted (the filter then drops "
                           "them, with the reason) instead of failing",
        "shared_params": Flag("gait-aware sets: per-regime (a shared spec keeps one value per regime and the reward "
                              "uses the commanded regime's; ours) or loosest (one value, the loosest over the "
                              "regimes: the paper's code)", choices=list(SHARED_PARAMS)),
        "quantile_over": Flag("window: the quantile of a bounded expression's worst value over the spec's G window, "
                              "so the expert meets the spec (not each step) at the quantile's share of steps (ours); "
                              "step: of its per-step values (the paper)", choices=list(QUANTILE_OVER)),
    }, error=FitError)


@functools.cache
def _filter_flags() -> ConfigFlags:
    from specloco.fitting.filtering import RULES, FilterConfig
    from specloco.fitting.thresholds import FitError

    return ConfigFlags(FilterConfig, {
        "rule": Flag("ge0: median >= 0; gt0: > 0", choices=sorted(RULES)),
        "horizon": _H,
        "warmup": _WARMUP,
        "tracking_warmup": _TRACKING_WARMUP,
    }, error=FitError)


def register(subparsers) -> None:
    _stage(subparsers, "fit", _fit, "SPECSET", "spec-set YAML path or bundled name (e.g. human-mg)",
           "FITTED.yaml", "fit a spec set's thresholds to expert data (upper quantile for ceilings, lower for floors)",
           lambda p: _fit_flags().add_to(p))
    _stage(subparsers, "filter", _filter, "FITTED.yaml", "fitted spec set (path or bundled name)",
           "FILTERED.yaml", "expert-consistency filter: drop specs whose median robustness on expert data is "
           "negative", _filter_arguments)


def _filter_arguments(flt) -> None:
    flt.add_argument("--report", metavar="REPORT.md", help="Markdown report (default: next to --out); its statistics "
                     "also go to the JSON beside it (REPORT.json), which specloco refine reads")
    _filter_flags().add_to(flt)


def _stage(subparsers, name: str, func, spec_metavar: str, spec_help: str, out_metavar: str, help: str, more):
    """A subcommand reading a spec set and an expert dataset and writing a spec set; ``more`` adds its
    own flags."""
    def arguments(p) -> None:
        p.add_argument("spec_set", metavar=spec_metavar, help=spec_help)
        p.add_argument("--data", required=True, metavar="DATA_DIR", help="expert dataset folder (specloco collect)")
        p.add_argument("--out", required=True, metavar=out_metavar, help="output spec set")
        more(p)

    return add_command(subparsers, name, func, help, arguments=arguments)


def _fit(args) -> int:
    """Set every free parameter of SPECSET to a quantile of the expression it bounds on the expert data:
    upper for ceilings (e <= p), lower for floors (e >= p); per regime for mode-specific specs, pooled
    for shared ones."""
    from specloco.data.dataset import load_dataset
    from specloco.fitting.thresholds import FitConfig, fit_spec_set
    from specloco.stl.specset import load_spec_set, save_spec_set

    config = FitConfig(**_fit_flags().values(args))
    out = output_path(args.out, "--out")
    spec_set = load_spec_set(args.spec_set)
    dataset = load_dataset(args.data)
    result = fit_spec_set(spec_set, dataset, config)
    save_spec_set(result.spec_set, out)
    from rich.table import Table

    table = Table(title=f"fitted {spec_set.name!r} on {args.data} (H = {result.spec_set.horizon})")
    for col in ("spec", "param", "side", "q", "value", "samples", "regimes", "bounds"):
        table.add_column(col, justify="right" if col in ("q", "value", "samples") else "left")
    for r in result.rows:
        table.add_row(r.spec, r.param, "ceiling" if r.side == "upper" else "floor", f"{r.quantile:g}",
                      f"{r.value:.4g}", str(r.samples), ",".join(r.regimes), r.expression)
    shown = console()
    shown.print(table)
    for w in result.warnings:
        shown.print(f"warning: {w}")
    shown.print(f"wrote {args.out} ({len(result.rows)} value(s) fitted)")
    return 0


def _filter(args) -> int:
    """Evaluate each spec's exact robustness on the expert data at valid times and keep it iff the
    median is >= 0 (--rule ge0, the paper) or > 0 (--rule gt0). Dropped specs stay in the output,
    marked status: dropped."""
    from specloco._io import default_mode
    from specloco.data.dataset import load_dataset
    from specloco.fitting.filter_report import json_path, report_json
    from specloco.fitting.filtering import FilterConfig, filter_spec_set, render_report
    from specloco.fitting.thresholds import FitError
    from specloco.stl.specset import load_spec_set, save_spec_set

    config = FilterConfig(**_filter_flags().values(args))
    out = output_path(args.out, "--out")
    report = output_path(args.report, "--report") if args.report else out.with_suffix(".md")
    report_js = json_path(report)
    if report.resolve() == out.resolve() or report_js.resolve() == out.resolve():
        raise FitError(f"--report and --out are the same file ({out})" if report.resolve() == out.resolve()
                       else f"--out {out} is the filter report's JSON (beside --report {report}); choose another")
    spec_set = load_spec_set(args.spec_set)
    dataset = load_dataset(args.data)
    result = filter_spec_set(spec_set, dataset, config)
    texts = {report_js: report_json(result.spec_set), report: render_report(result, dataset)}
    # All outputs or none: the report and its JSON go to temp files that are renamed after the spec set is saved.
    tmps: dict[Path, str] = {}
    try:
        for path, text in texts.items():
            fd, tmps[path] = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
            os.fchmod(fd, default_mode())
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                fh.write(text)
        save_spec_set(result.spec_set, out)
        for path, tmp in tmps.items():
            os.replace(tmp, path)
    except BaseException:
        for tmp in tmps.values():
            if os.path.exists(tmp):
                os.unlink(tmp)
        raise
    shown = console()
    for s in result.stats:
        mark = "[green]kept   [/green]" if s.kept else "[red]dropped[/red]"
        if s.median is None:
            shown.print(f"{mark} {s.name:<28} {s.reason}")
        else:
            shown.print(f"{mark} {s.name:<28} median {s.median:+.4g}  q05 {s.q05:+.4g}  "
                        f"sat {100 * s.satisfaction:5.1f} %")
    kept = sum(s.kept for s in result.stats)
    shown.print(f"kept {kept} of {len(result.stats)} specs; wrote {out}, {report} and {report_js}")
    return 0
