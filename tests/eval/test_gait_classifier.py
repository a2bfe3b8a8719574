"""Gait classifier on synthetic contact sequences (clean and noisy), stand and irregular cases."""

from __future__ import annotations

import numpy as np
import pytest

from specloco.eval import gait_classifier as gc
from specloco.eval.errors import EvalError

T = 450  # a 500-step rollout after the 50-step warm-up

# name: (touchdown phases FL, FR, HL, HR; duty; stride period in s)
CASES = {
    "walk_lateral": (gc.WALK, (0, 0.5, 0.75, 0.25), 0.75, 0.8),
    "walk_diagonal": (gc.WALK, (0, 0.5, 0.25, 0.75), 0.75, 0.8),
    "walking_trot": (gc.WALKING_TROT, (0, 0.5, 0.5, 0), 0.65, 0.5),
    "trot": (gc.TROT, (0, 0.5, 0.5, 0), 0.45, 0.36),
    "pace": (gc.PACE, (0, 0.5, 0, 0.5), 0.5, 0.4),
    "bound": (gc.BOUND, (0, 0, 0.4, 0.4), 0.35, 0.3),
    "bound_half_period": (gc.BOUND, (0, 0, 0.5, 0.5), 0.35, 0.3),
    "pronk": (gc.PRONK, (0, 0, 0, 0), 0.3, 0.4),
    "transverse_gallop": (gc.GALLOP, (0, 0.2, 0.55, 0.75), 0.3, 0.3),
    "rotary_gallop": (gc.GALLOP, (0, 0.8, 0.6, 0.4), 0.3, 0.3),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_clean_templates(name):
    want, phases, duty, period = CASES[name]
    a = gc.classify_gait(gc.synthesize_contacts(phases, duty, period, T))
    assert a.label == want and a.share == 1.0
    assert a.stride_period_s == pytest.approx(period, abs=0.021)  # one sample of quantisation
    assert a.duty_factor == pytest.approx(duty, abs=0.04)


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("name", sorted(CASES))
def test_noisy_templates(name, seed):
    # Noise: ±0.03 cycles of phase jitter per stride and foot, ±5 % period jitter, 2 % flipped samples.
    want, phases, duty, period = CASES[name]
    c = gc.synthesize_contacts(phases, duty, period, T, phase_jitter=0.03, period_jitter=0.05,
                               flip_prob=0.02, seed=seed)
    a = gc.classify_gait(c)
    assert a.label == want, (a.label, a.shares)
    assert a.share >= 0.75, a.shares
    assert gc.gait_match(want, a.label, a.share, a.shares) == gc.MATCH_SUCCESS


def test_trot_duty_rule():
    # Same diagonal phases; duty below 0.6 is trot, at or above 0.6 walking_trot.
    ph = (0, 0.5, 0.5, 0)
    assert gc.classify_gait(gc.synthesize_contacts(ph, 0.55, 0.5, T)).label == gc.TROT
    assert gc.classify_gait(gc.synthesize_contacts(ph, 0.7, 0.5, T)).label == gc.WALKING_TROT
    cfg = gc.GaitConfig(walking_trot_min_duty=0.5)
    assert gc.classify_gait(gc.synthesize_contacts(ph, 0.55, 0.5, T), config=cfg).label == gc.WALKING_TROT


def test_stand():
    c = np.ones((T, 4), bool)
    a = gc.classify_gait(c)
    assert a.label == gc.STAND and a.share == 1.0 and a.strides == ()
    # A few flipped samples and one shuffle step of FL still read as standing.
    rng = np.random.default_rng(0)
    c = np.ones((T, 4), bool) ^ (rng.random((T, 4)) < 0.02)
    c[200:210, 0] = False
    assert gc.classify_gait(c).label == gc.STAND


def test_stand_pause_inside_gait_is_a_stand_stride():
    # Trot, then 3 s of standing (longer than max_stride_s = 2 s), then trot again.
    trot = gc.synthesize_contacts((0, 0.5, 0.5, 0), 0.45, 0.36, 200)
    c = np.concatenate([trot, np.ones((150, 4), bool), trot])
    a = gc.classify_gait(c)
    assert a.label == gc.TROT
    assert gc.STAND in a.shares and a.shares[gc.STAND] < 0.1


def test_lifted_foot_is_irregular_not_stand():
    c = np.ones((T, 4), bool)
    c[:, 3] = False  # HR never touches down: three-legged standing
    assert gc.classify_gait(c).label == gc.IRREGULAR


@pytest.mark.parametrize("seed", range(3))
def test_random_contacts_are_irregular(seed):
    # Each foot switches between stance and swing at random times (runs of 3–15 samples).
    rng = np.random.default_rng(seed)
    c = np.zeros((T, 4), bool)
    for i in range(4):
        t, state = 0, bool(rng.integers(2))
        while t < T:
            n = int(rng.integers(3, 16))
            c[t:t + n, i] = state
            t, state = t + n, not state
    a = gc.classify_gait(c)
    assert a.label == gc.IRREGULAR, a.shares


def test_feet_at_different_frequencies_are_irregular():
    c = gc.synthesize_contacts((0, 0.5, 0.5, 0), 0.5, 0.4, T)
    c[:, 1] = gc.synthesize_contacts((0, 0.3, 0, 0), 0.5, 0.27, T)[:, 1]  # FR steps 1.5× as often
    assert gc.classify_gait(c).label == gc.IRREGULAR


def test_phases_and_touchdowns_of_an_ideal_trot():
    # period 0.4 s = 20 samples; FL lands at 0, 20, 40, ...; FR and HL half a stride later.
    c = gc.synthesize_contacts((0, 0.5, 0.5, 0), 0.5, 0.4, 200)
    a = gc.classify_gait(c, config=gc.GaitConfig(smooth_steps=1, max_gap_steps=0))
    np.testing.assert_array_equal(a.touchdowns[0], np.arange(20, 200, 20))
    np.testing.assert_array_equal(a.touchdowns[1], np.arange(10, 200, 20))
    s = a.strides[0]
    assert (s.start, s.end, s.period_s, s.duty) == (20, 40, pytest.approx(0.4), pytest.approx(0.5))
    assert s.phases == pytest.approx((0.0, 0.5, 0.5, 0.0))
    assert s.distance == pytest.approx(0.0)


def test_match_template_and_circular_distance():
    assert gc.circular_distance(0.95, 0.05) == pytest.approx(0.1)
    assert gc.circular_distance(0.0, 0.5) == pytest.approx(0.5)
    assert gc.match_template((0.5, 0.5, 0.0)) == (gc.TROT, pytest.approx(0.0))
    assert gc.match_template((0.0, 0.0, 0.5, 0.5))[0] == gc.BOUND  # 4 phases with FL first
    assert gc.match_template((0.98, 0.02, 0.0))[0] == gc.PRONK
    label, dist = gc.match_template((0.5, 0.25, 0.25))  # halfway between trot, pace and bound
    assert dist > gc.GaitConfig().max_phase_distance
    with pytest.raises(EvalError, match="3 or 4 phases"):
        gc.match_template((0.1, 0.2))


def test_smoothing_and_gap_closing():
    x = np.zeros((9, 4), bool)
    x[4, 0] = True                      # isolated spike: removed by the median
    x[:, 1] = [1, 1, 1, 0, 0, 1, 1, 1, 1]  # two-sample gap: closed
    x[:, 2] = [1, 1, 0, 0, 0, 1, 1, 1, 1]  # three-sample gap: a real swing, kept
    y = gc.close_gaps(gc.smooth_contacts(x, 3), 2)
    assert not y[:, 0].any() and y[:, 1].all()
    assert list(y[:, 2]) == [1, 1, 0, 0, 0, 1, 1, 1, 1]


def test_input_errors():
    with pytest.raises(EvalError, match=r"\[T, 4\]"):
        gc.classify_gait(np.zeros((10, 3)))
    with pytest.raises(EvalError, match="empty"):
        gc.classify_gait(np.zeros((0, 4)))
    with pytest.raises(EvalError, match="dt"):
        gc.classify_gait(np.zeros((10, 4)), dt=0.0)
    with pytest.raises(EvalError, match="odd"):
        gc.GaitConfig(smooth_steps=2)


@pytest.mark.parametrize("vx,setting,want", [
    (0.3, "mg", gc.WALKING_TROT), (0.7, "mg", gc.WALKING_TROT), (1.0, "mg", gc.TROT), (1.7, "mg", gc.TROT),
    (1.9, "mg", gc.BOUND), (-2.1, "mg", gc.BOUND), (0.0, "mg", gc.WALKING_TROT), (1.0, "ga", None),
])
def test_prescribed_gait(vx, setting, want):
    assert gc.prescribed_gait(vx, setting) == want


def test_prescribed_gait_bad_setting():
    with pytest.raises(EvalError, match="setting"):
        gc.prescribed_gait(1.0, "both")


@pytest.mark.parametrize("prescribed,dominant,share,shares,want", [
    (gc.TROT, gc.TROT, 0.9, None, gc.MATCH_SUCCESS),
    (gc.TROT, gc.TROT, 0.6, None, gc.MATCH_SUCCESS),      # share threshold inclusive
    (gc.TROT, gc.TROT, 0.45, None, gc.MATCH_PARTIAL),     # dominant but intermittent
    (gc.TROT, gc.BOUND, 0.7, {gc.BOUND: 0.7, gc.TROT: 0.3}, gc.MATCH_PARTIAL),
    (gc.TROT, gc.BOUND, 0.9, {gc.BOUND: 0.9, gc.TROT: 0.1}, gc.MATCH_FAIL),
    (gc.TROT, gc.BOUND, 0.7, None, gc.MATCH_FAIL),
    (gc.TROT, gc.WALKING_TROT, 0.8, None, gc.MATCH_PARTIAL),   # same diagonal family, other duty
    (gc.WALKING_TROT, gc.TROT, 0.5, {gc.TROT: 0.5, gc.WALKING_TROT: 0.15, gc.BOUND: 0.35}, gc.MATCH_PARTIAL),
    (gc.WALKING_TROT, gc.TROT, 0.5, {gc.TROT: 0.5, gc.BOUND: 0.5}, gc.MATCH_FAIL),
    (gc.BOUND, gc.GALLOP, 0.9, None, gc.MATCH_FAIL),
    (gc.BOUND, None, float("nan"), None, gc.MATCH_NA),    # nothing to judge
    (None, gc.BOUND, 1.0, None, gc.NO_GAIT),              # gait-agnostic
    (gc.NO_GAIT, gc.BOUND, 1.0, None, gc.NO_GAIT),
])
def test_gait_match(prescribed, dominant, share, shares, want):
    assert gc.gait_match(prescribed, dominant, share, shares) == want


def test_gait_match_strict_trot_family():
    cfg = gc.GaitConfig(trot_family_partial=False)
    assert gc.gait_match(gc.TROT, gc.WALKING_TROT, 0.8, config=cfg) == gc.MATCH_FAIL


def test_diagonal_couplets_are_trot_singlefoot_is_walk():
    # Hind feet landing 0.15 cycles before their diagonal fore feet: a trot with diagonal couplets.
    c = gc.synthesize_contacts((0, 0.5, 0.35, 0.85), 0.45, 0.4, T)
    assert gc.classify_gait(c).label == gc.TROT
    # 0.25 cycles (evenly spaced footfalls): a diagonal-sequence singlefoot walk.
    c = gc.synthesize_contacts((0, 0.5, 0.25, 0.75), 0.45, 0.4, T)
    assert gc.classify_gait(c).label == gc.WALK


def test_gait_match_unknown_prescribed():
    with pytest.raises(EvalError, match="unknown prescribed gait 'canter'"):
        gc.gait_match("canter", gc.TROT, 1.0)


def test_pool_gaits_weights_rollouts_equally():
    trot = gc.classify_gait(gc.synthesize_contacts((0, 0.5, 0.5, 0), 0.45, 0.2, T))   # many short strides
    bound = gc.classify_gait(gc.synthesize_contacts((0, 0, 0.4, 0.4), 0.35, 0.6, T))  # few long strides
    stand = gc.classify_gait(np.ones((T, 4), bool))
    label, share, shares = gc.pool_gaits([trot, bound, bound])
    # Per-rollout shares 1, 1, 1 → trot 1/3, bound 2/3, regardless of the stride counts.
    assert label == gc.BOUND and share == pytest.approx(2 / 3) and shares[gc.TROT] == pytest.approx(1 / 3)
    assert gc.pool_gaits([stand])[0] == gc.STAND
    assert gc.pool_gaits([])[0] is None
