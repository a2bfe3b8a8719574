"""The scripted-expert tuner's cost (scripts/tune_scripted.py): the sway term, by hand."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

_PATH = Path(__file__).parents[2] / "scripts" / "tune_scripted.py"


@pytest.fixture(scope="module")
def tune():
    spec = importlib.util.spec_from_file_location("tune_scripted", _PATH)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _rollout(wz: float, vy: float, steps: int = 100) -> dict:
    """One rollout alive throughout at exactly 0.5 m/s on diagonal pairs, yawing at +-wz and drifting at vy."""
    contacts = np.zeros((1, steps, 4), bool)
    contacts[0, 0::2] = [True, False, False, True]  # FL + HR, then FR + HL
    contacts[0, 1::2] = [False, True, True, False]
    return {"alive": np.ones((1, steps), bool), "vx_body": np.full((1, steps), 0.5),
            "wz": np.where(np.arange(steps) % 2 == 0, wz, -wz)[None], "vy_body": np.full((1, steps), vy),
            "contacts": contacts}


def test_sway_adds_the_rms_yaw_rate_and_lateral_speed(tune):
    still, _ = tune.rollout_costs(_rollout(0.0, 0.0), "trot", 0.5, w_cls=0.0)
    # rms(+-0.3) = 0.3 rad/s, rms(0.1) = 0.1 m/s: + 1.0 * 0.4 at the default weight, + 2 * 0.4 at 2
    swaying, alive = tune.rollout_costs(_rollout(0.3, 0.1), "trot", 0.5, w_cls=0.0)
    doubled, _ = tune.rollout_costs(_rollout(0.3, 0.1), "trot", 0.5, w_cls=0.0, w_steady=2.0)
    off, _ = tune.rollout_costs(_rollout(0.3, 0.1), "trot", 0.5, w_cls=0.0, w_steady=0.0)
    assert still[0] == pytest.approx(0.0) and alive[0] == 1.0  # tracked, diagonal pairs only: no cost
    assert swaying[0] - still[0] == pytest.approx(0.4)
    assert doubled[0] - still[0] == pytest.approx(0.8)
    assert off[0] == pytest.approx(still[0])
