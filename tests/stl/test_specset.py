"""Spec-set files: schema validation with named errors, round trips, bundled names."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from specloco.stl import (
    SpecSetError, UnboundParameterError, UnknownSignalError, compile_spec, load_spec_set, save_spec_set,
    validate_spec_set,
)
from specloco.stl.specset import spec_set_from_dict

BASE = {
    "name": "demo",
    "setting": "mg",
    "horizon": 10,
    "specs": [
        {"name": "roll_limit", "group": "safety", "formula": "G[0,H](abs(roll) <= roll_max)",
         "params": {"roll_max": {"fit": "auto", "quantile": 0.95}}},
        {"name": "torque", "group": "safety", "formula": "G[0,H](max_abs_torque <= tau_max)",
         "params": {"tau_max": 18.0}},
        {"name": "trot_pairs", "group": "pattern", "mode": "trot", "formula": "G[0,h](p_diag2 >= d)",
         "params": {"d": {"value": 0.8, "fit": "lower"}, "h": {"value": 5, "fit": "fixed"}}},
    ],
}
SIGNALS = ["roll", "max_abs_torque", "p_diag2"]


def test_round_trip(tmp_path):
    s = spec_set_from_dict(BASE)
    path = save_spec_set(s, tmp_path / "out" / "set.yaml")
    assert load_spec_set(path) == s
    assert s.spec("torque").params["tau_max"].fit == "fixed"
    validate_spec_set(s, SIGNALS)


def _broken(path: str, value):
    raw = yaml.safe_load(yaml.safe_dump(BASE))
    target = raw
    keys = path.split(".")
    for k in keys[:-1]:
        target = target[int(k)] if k.isdigit() else target[k]
    if value is KeyError:
        del target[keys[-1]]
    else:
        target[int(keys[-1]) if keys[-1].isdigit() else keys[-1]] = value
    return raw


@pytest.mark.parametrize(
    "path, value, fragment",
    [
        ("specs.0.group", "speed", "spec 'roll_limit'.group: 'speed' is not one of"),
        ("specs.2.mode", "gallop", "spec 'trot_pairs'.mode"),
        ("specs.0.formula", "G[0,H](abs(roll) <= ", "spec 'roll_limit'.formula: formula ends too early"),
        ("specs.1.name", "roll_limit", "appears twice"),
        ("specs.0.params.roll_max.quantile", 1.5, "quantile: must be a number in [0, 1]"),
        ("specs.0.params.roll_max.fit", "median", "fit: 'median' is not one of"),
        ("specs.2.params.h", {"fit": "auto"}, "window bound 'h' needs a fixed integer value"),
        ("specs.0.colour", "red", "unknown field(s) ['colour']"),
        ("setting", "both", "unknown setting 'both'"),
        ("specs", [], "'specs' must be a non-empty list"),
        ("horizon", -3, "'horizon' must be a non-negative integer"),
        ("specs.1.params.tau_max", "eighteen", "must be a number or a mapping"),
        ("specs.0.params.roll_max", {"value": 0.2, "values": {"gallop": 0.1}},
         "spec 'roll_limit'.params.roll_max.values: unknown regime(s) ['gallop']"),
        ("specs.0.params.roll_max", {"value": 0.2, "values": {"trot": float("nan")}},
         "spec 'roll_limit'.params.roll_max.values.trot: must be a finite number"),
        ("specs.0.params.roll_max", {"values": {"trot": 0.1}}, "per-regime values needs a value too"),
        ("specs.2.params.d", {"value": 0.2, "values": {"trot": 0.1}},
         "spec 'trot_pairs'.params.d.values: only shared specs (mode: null)"),
        ("specs.0.scale", 0.0, "spec 'roll_limit'.scale: must be a finite number > 0, got 0.0"),
        ("specs.0.scale", {"value": float("inf")}, "spec 'roll_limit'.scale.value: must be a finite number > 0"),
        ("specs.0.scale", {"value": 1.0, "unit": "rad"}, "spec 'roll_limit'.scale: unknown field(s) ['unit']"),
    ],
)
def test_malformed_spec_sets_name_spec_and_field(path, value, fragment):
    with pytest.raises(SpecSetError) as info:
        spec_set_from_dict(_broken(path, value))
    assert fragment in str(info.value)


def test_mode_not_allowed_in_gait_agnostic_set():
    with pytest.raises(SpecSetError, match="gait-agnostic"):
        spec_set_from_dict(_broken("setting", "ga"))


def test_validation_against_signals():
    s = spec_set_from_dict(_broken("specs.0.formula", "G[0,H](abs(rol) <= roll_max)"))
    with pytest.raises(UnknownSignalError) as info:
        validate_spec_set(s, SIGNALS)
    assert "spec 'roll_limit'" in str(info.value) and "did you mean 'roll'" in str(info.value)
    with pytest.raises(UnboundParameterError, match="roll_limit"):
        validate_spec_set(spec_set_from_dict(BASE), SIGNALS, require_values=True)


@pytest.mark.parametrize("name", ["human-ga", "human-mg"])
def test_bundled_human_sets_track_the_command_relative_errors(name):
    from specloco.catalog import SIGNALS as CATALOGUE
    from specloco.catalog import VX_REL_FLOOR, VY_REL_FLOOR

    ss = load_spec_set(name)
    validate_spec_set(ss, CATALOGUE)
    vx, vy = ss.spec("vx_tracking"), ss.spec("vy_tracking")
    assert (vx.formula, vy.formula) == ("G[0,H](vx_window_rel_error <= eps_vx)", "G[0,H](vy_rel_error <= eps_vy)")
    assert vx.group == vy.group == "tracking" and vx.mode is None and vy.mode is None
    # the descriptions state the catalogue's floors
    assert f"max(|vx_cmd|, {VX_REL_FLOOR:g} m/s)" in vx.description
    assert f"max(|vy_cmd|, {VY_REL_FLOOR:g} m/s)" in vy.description
    assert "relative to the" in ss.description and f"{VX_REL_FLOOR:g} m/s" in ss.description


def test_bad_yaml_reports_the_line(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("name: x\nspecs: [\n  - {name: a\n")
    with pytest.raises(SpecSetError, match="line"):
        load_spec_set(p)
    with pytest.raises(SpecSetError, match="neither a file nor a bundled"):
        load_spec_set(tmp_path / "missing.yaml")


def test_compile_spec_uses_fixed_window_params_and_horizon():
    s = spec_set_from_dict(BASE)
    c = compile_spec(s.spec("trot_pairs"), SIGNALS, horizon=10)
    assert c.lookback == 5 and c.params == ("d",)
    rho = c.robustness({"p_diag2": np.array([1.0, 0.9, 0.7])}, s.spec("trot_pairs").param_values())
    np.testing.assert_allclose(np.asarray(rho), [0.2, 0.1, -0.1], atol=1e-6)


def test_resolved_horizon_given_then_the_spec_sets_then_10():
    import dataclasses

    from specloco.stl import resolved_horizon
    from specloco.vocab import DEFAULT_HORIZON

    s = spec_set_from_dict(BASE)
    own = dataclasses.replace(s, horizon=7)
    none = dataclasses.replace(s, horizon=None)
    assert resolved_horizon(3, own) == 3 and resolved_horizon(0, own) == 0
    assert resolved_horizon(None, own) == 7
    assert resolved_horizon(None, none) == resolved_horizon(None) == DEFAULT_HORIZON == 10
