"""Fit PSTL thresholds to expert data (quantiles) and filter specs by expert consistency.

Public API::

    from specloco.fitting import fit_spec_set, filter_spec_set, render_report, FitConfig, FilterConfig
    fitted = fit_spec_set(load_spec_set("human-mg"), load_dataset(DIR), FitConfig()).spec_set
    result = filter_spec_set(fitted, dataset, FilterConfig(rule="ge0"))
    markdown = render_report(result, dataset)

Neither needs the env: they read only a dataset folder (:mod:`specloco.data.dataset`). The names
load on first use (:mod:`specloco._lazy`), so importing a submodule stays cheap.
"""

from typing import TYPE_CHECKING

from specloco._lazy import lazy_exports

if TYPE_CHECKING:  # the public names: read by lazy_exports, loaded on first use
    from specloco.fitting.expert_data import DEFAULT_WARMUP, FitError, spec_robustness
    from specloco.fitting.filtering import (
        RULES, FilterConfig, FilterResult, RegimeStats, SpecStats, filter_spec_set, judge, render_report,
    )
    from specloco.fitting.scales import fit_scales
    from specloco.fitting.thresholds import (
        Bound, FitConfig, FitResult, FitRow, eval_expr, fit_spec, fit_spec_set, infer_bounds,
    )
    from specloco.vocab import DEFAULT_HORIZON

__all__, __getattr__, __dir__ = lazy_exports(__name__, __file__)
