"""The bundled fitted spec sets: the paper's data size, no machine paths, per-regime consistency."""

from __future__ import annotations

import re
from importlib import resources

import pytest

from specloco.stl import bundled_spec_sets, load_spec_set

FITTED = [n for n in bundled_spec_sets() if n.endswith("-fitted")]
_MACHINE_PATH = re.compile(r"(/tmp/|/home/|/root/|/work/|/Users/|[A-Za-z]:\\)")


def _files():
    specs = resources.files("specloco") / "specs"
    return [p for p in specs.iterdir() if p.name.endswith((".yaml", ".md"))]


@pytest.mark.parametrize("path", _files(), ids=lambda p: p.name)
def test_no_machine_path_in_bundled_spec_files(path):
    text = path.read_text(encoding="utf-8")
    found = _MACHINE_PATH.search(text)
    assert found is None, f"{path.name} names a machine path: ...{text[max(0, found.start() - 40):found.end() + 40]}..."


@pytest.mark.parametrize("name", FITTED)
def test_fitted_on_50_trajectories_of_500_steps_per_regime(name):
    fit = load_spec_set(name).metadata["fit"]
    assert fit["regimes"] and all(n == 50 for n in fit["regimes"].values()), fit["regimes"]
    assert "fit_bundled.py --trajectories 50 --steps 500" in fit["data_path"]


@pytest.mark.parametrize("name", [n for n in FITTED if load_spec_set(n).setting == "mg"])
def test_every_kept_shared_spec_is_consistent_in_each_mode_it_is_active_in(name):
    ss = load_spec_set(name)
    for spec in ss.active_specs:
        per_regime = spec.filter["regimes"]
        for mode in spec.modes:
            assert per_regime[mode]["median"] >= 0, (spec.name, mode, per_regime[mode])


def test_support_contacts_is_bound_consistent_in_human_mg_fitted():
    spec = load_spec_set("human-mg-fitted").spec("support_contacts")
    # either inactive in bound, or its threshold is one the bound expert (with flight phases) meets
    assert "bound" not in spec.modes or spec.filter["regimes"]["bound"]["median"] >= 0
