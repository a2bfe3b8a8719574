"""Regenerate the bundled fitted spec sets (``<name>-fitted``) from scripted-expert data.

    python scripts/fit_bundled.py [--trajectories 50] [--steps 500] [--seed 2026] [--names NAME ...] [--no-audit]
    python scripts/fit_bundled.py --audit-only [--names NAME ...]
    python scripts/fit_bundled.py --json-only [--names NAME ...]

For each setting it collects scripted-expert trajectories per regime, fits every bundled symbolic
spec set of that setting (human-*, paper-gpt55-*, paper-qwen36-*; or only those named by ``--names``)
and filters it (median robustness >= 0; the tracking specs from step
:data:`~specloco.fitting.expert_data.BUNDLED_TRACKING_WARMUP`, the others from step 50), then writes
``src/specloco/specs/<name>-fitted.yaml`` and the filter report beside it (``<name>-fitted.filter-report.md``
for people and ``<name>-fitted.filter-report.json``, its statistics as data, which ``specloco refine``
reads; :mod:`specloco.fitting.filter_report`). The fitted files record the
data hash, quantiles and sample counts in their provenance, and in place of the (temporary) data
folder the command that reproduces them: the paper's 50 trajectories × 500 steps per regime.

With ``--audit`` (the default) each fitted file's reward is then audited (``specloco audit
stl:<the fitted file>`` at the audit's defaults: 4 rollouts × 300 steps at the protocol's nine
speeds, :func:`specloco.eval.audit.audit_reward`) and the audit is appended to its filter report
under "## Reward audit" (:func:`specloco.eval.audit.append_audit`), beside the filter decisions, and
written as data to ``<name>-fitted.audit.json``. The
tracking group's weight is calibrated by the audit: where the default (1) fails, 2 and then 3 are
tried, and the first that passes goes into the fitted file's ``metadata.reward_defaults`` with the
termination penalty scaled to it (:func:`specloco.eval.audit.calibrate_tracking_weight`); the report
says what was tried.

``--json-only`` rewrites each fitted file's filter-report JSON from the statistics the fitted file
records (no data is collected and nothing is fitted, so the numbers are the file's).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
import tempfile
from pathlib import Path

from specloco._io import atomic_write_text
from specloco.data import load_dataset
from specloco.data.collect import CollectConfig, collect
from specloco.eval.audit import CALIBRATED_OPTIONS, AuditConfig, append_audit, calibrate_tracking_weight
from specloco.fitting import FilterConfig, FitConfig, filter_spec_set, fit_spec_set, render_report
from specloco.fitting.filter_report import json_path, report_json, write_report
from specloco.fitting.expert_data import BUNDLED_TRACKING_WARMUP
from specloco.rewards.stl import REWARD_DEFAULTS_KEY
from specloco.stl import bundled_spec_sets, load_spec_set, save_spec_set

ROOT = Path(__file__).resolve().parents[1]
SPECS = ROOT / "src" / "specloco" / "specs"
sys.path.insert(0, str(ROOT / "benchmarks"))
from _provenance import provenance  # noqa: E402



def audit_path(name: str) -> Path:
    """``<name>-fitted.audit.json``: the audit of a bundled fitted set as data (its meta records the
    tracking weights tried), from which ``benchmarks/render.py`` writes the README's audit sentence."""
    return SPECS / f"{name}-fitted.audit.json"


def audited(report: str, name: str) -> str:
    """The filter report of ``<name>-fitted`` with that file's reward audit appended (or replaced).

    The tracking weight is calibrated by the audit (:func:`calibrate_tracking_weight`: the paper's 1,
    else the smallest of 2, 3 that passes); a weight other than 1 is written, with the termination
    penalty scaled to it, into the fitted file's ``metadata.reward_defaults``."""
    path = SPECS / f"{name}-fitted.yaml"
    fitted = load_spec_set(path)
    chosen = dict(fitted.metadata.get(REWARD_DEFAULTS_KEY) or {})
    for key in CALIBRATED_OPTIONS:  # calibrated afresh from the set's other choices
        chosen.pop(key, None)
    cal = calibrate_tracking_weight(f"stl:{path}", fitted.setting, AuditConfig(reward_overrides=chosen))
    if cal.weight != 1.0:
        chosen.update({k: cal.options[k] for k in CALIBRATED_OPTIONS})
    meta = {k: v for k, v in fitted.metadata.items() if k != REWARD_DEFAULTS_KEY}
    if chosen:
        meta[REWARD_DEFAULTS_KEY] = chosen
    if meta != dict(fitted.metadata):
        save_spec_set(dataclasses.replace(fitted, metadata=meta), path)
    # the report names the bundled set, not this machine's path to it
    audit = dataclasses.replace(cal.audit, reward=f"stl:{name}-fitted", reward_config={
        **cal.audit.reward_config, "ref": f"stl:{name}-fitted"}, meta={
        **cal.audit.meta, "provenance": provenance("fit_bundled.py", sys.argv[1:], folder="scripts"),
        "tracking_weight": cal.weight,
        "tried": [{"weight": w, "passed": ok, "summary": summary} for w, ok, summary in cal.tried]})
    audit.write_json(audit_path(name))
    print(f"{name}-fitted: reward audit {audit.summary} ({cal.note()})")
    return append_audit(report, audit).rstrip() + "\n\n" + cal.note() + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trajectories", type=int, default=50)
    parser.add_argument("--steps", type=int, default=500)
    parser.add_argument("--seed", type=int, default=2026)
    parser.add_argument("--names", nargs="+", metavar="NAME",
                        help="only these bundled symbolic spec sets (default: all of them)")
    parser.add_argument("--audit", action=argparse.BooleanOptionalAction, default=True,
                        help="audit each fitted set's reward and append the audit to its filter report "
                             "(default: on)")
    parser.add_argument("--audit-only", action="store_true",
                        help="keep the fitted files; only re-run each one's audit and replace it in its filter "
                             "report (after a change of the reward's defaults)")
    parser.add_argument("--json-only", action="store_true",
                        help="keep the fitted files and Markdown reports; only rewrite each filter report's JSON "
                             "from the statistics its fitted file records")
    args = parser.parse_args()
    names = [n for n in bundled_spec_sets() if not n.endswith("-fitted")]
    if args.names:
        unknown = sorted(set(args.names) - set(names))
        if unknown:
            parser.error(f"not bundled symbolic spec sets: {', '.join(unknown)} (bundled: {', '.join(names)})")
        names = [n for n in names if n in args.names]
    if args.json_only:
        for name in names:
            report_path = SPECS / f"{name}-fitted.filter-report.md"
            atomic_write_text(json_path(report_path), report_json(load_spec_set(SPECS / f"{name}-fitted.yaml")))
        return
    if args.audit_only:
        for name in names:
            report_path = SPECS / f"{name}-fitted.filter-report.md"
            atomic_write_text(report_path, audited(report_path.read_text(encoding="utf-8"), name))
        return
    with tempfile.TemporaryDirectory() as tmp:
        for setting in ("ga", "mg"):
            todo = [n for n in names if load_spec_set(n).setting == setting]
            if not todo:
                continue
            data_dir = Path(tmp) / f"data-{setting}"
            collect(CollectConfig(setting=setting, trajectories=args.trajectories, steps=args.steps, seed=args.seed), data_dir)
            dataset = load_dataset(data_dir)
            command = (f"python scripts/fit_bundled.py --trajectories {args.trajectories} --steps {args.steps} "
                       f"--seed {args.seed}")
            source = f"scripted-expert data made by: {command}"
            for name in todo:
                fitted = fit_spec_set(load_spec_set(name), dataset, FitConfig(
                    skip_unfittable=True, tracking_warmup=BUNDLED_TRACKING_WARMUP)).spec_set
                result = filter_spec_set(fitted, dataset, FilterConfig(tracking_warmup=BUNDLED_TRACKING_WARMUP))
                meta = {k: ({**v, "data_path": source} if isinstance(v, dict) and "data_path" in v else v)
                        for k, v in result.spec_set.metadata.items()}
                result = dataclasses.replace(result, data_path=source,
                                             spec_set=dataclasses.replace(result.spec_set, metadata=meta))
                out = dataclasses.replace(
                    result.spec_set,
                    name=f"{name}-fitted",
                    description=f"{result.spec_set.description}\n\nFitted and filtered from scripted-expert data "
                    f"({args.trajectories} trajectories x {args.steps} steps per regime, seed {args.seed}) by "
                    "scripts/fit_bundled.py.",
                )
                fitted_path = SPECS / f"{name}-fitted.yaml"
                save_spec_set(out, fitted_path)
                report = render_report(result, dataset)
                kept = sum(s.active for s in out.specs)
                print(f"{name}-fitted: {kept}/{len(out.specs)} specs kept")
                if args.audit:
                    report = audited(report, name)
                write_report(SPECS / f"{name}-fitted.filter-report.md", report, out)


if __name__ == "__main__":
    main()
