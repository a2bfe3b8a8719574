"""The bundled fitted spec sets: the paper's data size, no machine paths, per-regime consistency."""

from __future__ import annotations

import functools
import re
from importlib import resources

import pytest

from specloco.stl import bundled_spec_sets, load_spec_set

FITTED = [n for n in bundled_spec_sets() if n.endswith("-fitted")]
_MACHINE_PATH = re.compile(r"(/tmp/|/home/|/root/|/work/|/Users/|[A-Za-z]:\\)")


def _files():
    specs = resources.files("specloco") / "specs"
    return [p for p in specs.iterdir() if p.name.endswith((".yaml", ".md", ".json"))]


@pytest.mark.parametrize("path", _files(), ids=lambda p: p.name)
def test_no_machine_path_in_bundled_spec_files(path):
    text = path.read_text(encoding="utf-8")
    found = _MACHINE_PATH.search(text)
    assert found is None, f"{path.name} names a machine path: ...{text[max(0, found.start() - 40):found.end() + 40]}..."


@pytest.mark.parametrize("name", FITTED)
def test_the_filter_report_json_holds_the_statistics_the_fitted_file_records(name):
    from specloco.fitting.filter_report import report_json

    specs = resources.files("specloco") / "specs"
    js = specs / f"{name}.filter-report.json"
    assert (specs / f"{name}.filter-report.md").is_file() and js.is_file(), name
    assert js.read_text(encoding="utf-8") == report_json(load_spec_set(name)), (
        f"{js.name} differs from {name}.yaml's filter records: python scripts/fit_bundled.py --json-only")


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


@functools.lru_cache(maxsize=None)
def _compute_signals():
    import jax

    from specloco.env import signals as sig

    return jax.jit(sig.compute_signals)


@functools.lru_cache(maxsize=None)
def _standing_record(cmd_vx: float, steps: int = 40):
    """A robot standing still on four feet under a forward command: every registry signal per step,
    computed by the env's own signal functions (a SpeedRecord of one rollout)."""
    import jax.numpy as jnp
    import numpy as np

    from specloco.env import signals as sig
    from specloco.eval.rollout import SpeedRecord
    from specloco.robot import constants as C

    foot_pos = jnp.asarray([[0.2, 0.1, 0.0175], [0.2, -0.1, 0.0175], [-0.2, 0.1, 0.0175], [-0.2, -0.1, 0.0175]])
    contact = sig.foot_contact(foot_pos)
    window = sig.SignalWindow.empty()
    rows = []
    for _ in range(steps):
        window = window.push(contact, jnp.float32(0.0))
        z3, z12 = jnp.zeros(3), jnp.zeros(12)
        inputs = sig.SignalInputs(
            base_pos=jnp.asarray([0.0, 0.0, 0.23]), base_rot=jnp.eye(3), lin_vel_body=z3, ang_vel_body=z3,
            com_pos=jnp.asarray([0.0, 0.0, 0.22]), joint_pos=jnp.asarray(C.HOME_JOINTS, jnp.float32),
            joint_vel=z12, joint_torque=jnp.full(12, 3.0), foot_pos=foot_pos, foot_vel=jnp.zeros((4, 3)),
            contact=contact, foot_force=jnp.full(4, 40.0), command=jnp.asarray([cmd_vx, 0.0, 0.0]),
            action=z12, last_action=z12, window=window)
        rows.append({k: np.asarray(v) for k, v in _compute_signals()(inputs).items()})
    signals = {k: np.stack([r[k] for r in rows])[:, None] for k in rows[0]}  # [T, R=1, ...]
    return SpeedRecord(cmd_vx=cmd_vx, signals=signals, qpos=np.zeros((steps, 1, 19)), done=np.zeros((steps, 1), bool),
                       start_xy=np.zeros((1, 2)))


@pytest.mark.parametrize("name", FITTED)
def test_a_robot_standing_under_a_walking_command_violates_the_tracking_group(name):
    """Issue 25's first criterion: standing still under a 0.5 or 1.0 m/s command must not satisfy the
    tracking specs (it did with one loosest tolerance for every regime: vx_tracking +0.17 at 0.5 m/s)."""
    from specloco.eval.rollout import SpecRobustness

    ss = load_spec_set(name)
    rob = SpecRobustness.load(name, ss.setting)
    tracking = {s.name for s in ss.active_specs if s.group == "tracking"}
    for cmd in (0.5, 1.0):
        rho = rob.evaluate(_standing_record(cmd))
        worst = min(float(rho[n][rob.horizon:].max()) for n in tracking if n in rho)  # its best step
        assert worst < 0, (name, cmd, {n: float(rho[n][rob.horizon:].max()) for n in tracking if n in rho})


@pytest.mark.parametrize("name", FITTED)
def test_a_fitted_set_keeps_its_symbolic_sets_reward_choices_and_the_reward_uses_them(name):
    from specloco.rewards.registry import reward_config
    from specloco.rewards.stl import REWARD_DEFAULTS_KEY

    from specloco.eval.audit import CALIBRATED_OPTIONS

    chosen = load_spec_set(name.removesuffix("-fitted")).metadata.get(REWARD_DEFAULTS_KEY) or {}
    fitted = load_spec_set(name).metadata.get(REWARD_DEFAULTS_KEY) or {}
    # the authors' choices carried over; beside them only what the audit calibrated, said in the report
    assert {k: v for k, v in fitted.items() if k not in CALIBRATED_OPTIONS} == chosen
    calibrated = {k: v for k, v in fitted.items() if k in CALIBRATED_OPTIONS}
    report = (resources.files("specloco") / "specs" / f"{name}.filter-report.md").read_text(encoding="utf-8")
    assert ("Tracking weight calibrated by the audit" in report) == bool(calibrated), name
    config = reward_config(f"stl:{name}")
    assert config.alphas["tracking"] == chosen.get("alphas.tracking", 1.0)
    assert config.weights["tracking"] == calibrated.get("weights.tracking", 1.0)
    # --reward-set overrides the set's choice
    assert reward_config(f"stl:{name}", {"alphas.tracking": 2.0}).alphas["tracking"] == 2.0
