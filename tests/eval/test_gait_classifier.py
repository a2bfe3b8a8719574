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
    cfg = gc.GaitClassifierConfig(walking_trot_min_duty=0.5)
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
    a = gc.classify_gait(c, config=gc.GaitClassifierConfig(smooth_steps=1, max_gap_steps=0))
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
    assert dist > gc.GaitClassifierConfig().max_phase_distance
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
        gc.GaitClassifierConfig(smooth_steps=2)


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
    cfg = gc.GaitClassifierConfig(trot_family_partial=False)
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


# --- stepping with short swings vs standing -------------------------------------------------------

# A 0.2 s stride (10 samples) at duty 0.85: the generator rounds the 8.5-sample stance to 9 samples,
# so every swing is one sample long (duty 0.9), which the running median (3) removes. At duty 0.8 the
# swings are two samples, which the median keeps and the gap closing (≤ 2) fills. Either way the
# denoised contacts never lift a foot.
SHORT_SWING = dict(duty=0.85, period_s=0.2, steps=T)


@pytest.mark.parametrize("duty,want_duty", [(0.85, 0.9), (0.8, 0.8)])
def test_high_duty_stepping_is_not_stand(duty, want_duty):
    c = gc.synthesize_contacts((0, 0.5, 0.5, 0), duty, 0.2, T)
    # The denoising alone (the rhythm rule off) erases every step: what classified this as stand.
    off = gc.GaitClassifierConfig(rhythm_min_touchdowns=10 ** 6)
    assert gc.classify_gait(c, config=off).label == gc.STAND
    a = gc.classify_gait(c)
    assert a.label != gc.STAND
    # Trot phases at duty ≥ 0.6: a walking trot, every stride; each foot keeps its raw contacts.
    assert a.label == gc.WALKING_TROT and a.share == 1.0
    assert a.raw_feet == (True, True, True, True)
    assert a.stride_period_s == pytest.approx(0.2)
    # 450 samples / 10 = 45 strides; a touchdown needs a swing before it inside the window: FL's first
    # landing at sample 0 is not one, so 44 for FL and HR, 45 for FR and HL (landing at 5, 15, ...).
    assert [t.size for t in a.touchdowns] == [44, 45, 45, 44]
    assert a.duty_factor == pytest.approx(want_duty)


def test_high_duty_stepping_with_jitter_and_walk_phases():
    # ±0.03 cycles of phase jitter (±0.3 samples) and ±5 % period jitter: still a rhythm.
    c = gc.synthesize_contacts((0, 0.5, 0.5, 0), **SHORT_SWING, phase_jitter=0.03, period_jitter=0.05, seed=1)
    a = gc.classify_gait(c)
    assert a.label == gc.WALKING_TROT and a.share >= 0.9, a.shares
    # Four-beat phases: a walk.
    assert gc.classify_gait(gc.synthesize_contacts((0, 0.5, 0.25, 0.75), **SHORT_SWING)).label == gc.WALK


@pytest.mark.parametrize("phases", [
    (0, 0.3, 0.6, 0.1),  # no template within max_phase_distance
    (0, 0, 0, 0),        # pronk phases, but a pronk has a flight phase and this stride keeps 3.4 feet down
    (0, 0, 0.5, 0.5),    # bound phases, same
])
def test_high_duty_stepping_outside_the_walking_templates_is_shuffle(phases):
    a = gc.classify_gait(gc.synthesize_contacts(phases, **SHORT_SWING))
    assert a.label == gc.SHUFFLE and a.share == 1.0
    # Below shuffle_min_duty the same phases keep their old labels (a bound at duty 0.35 stays a bound).
    if phases == (0, 0, 0.5, 0.5):
        assert gc.classify_gait(gc.synthesize_contacts(phases, 0.35, 0.3, T)).label == gc.BOUND


def test_all_feet_always_down_is_stand():
    a = gc.classify_gait(np.ones((T, 4), bool))
    assert a.label == gc.STAND and a.share == 1.0
    assert [t.size for t in a.touchdowns] == [0, 0, 0, 0] and a.raw_feet == (False, False, False, False)


def test_one_touchdown_per_foot_in_a_long_window_is_stand():
    # Each foot lifts once for 5 samples (a real swing, kept by the denoising), at its own time.
    c = np.ones((T, 4), bool)
    for i, t0 in enumerate((60, 150, 240, 330)):
        c[t0:t0 + 5, i] = False
    a = gc.classify_gait(c)
    assert [t.size for t in a.touchdowns] == [1, 1, 1, 1]
    assert a.label == gc.STAND


def test_stand_touchdown_limit_scales_with_the_window():
    # 450 samples · 0.02 s = 9 s; one touchdown per max_stride_s = 2 s allows floor(4.5) = 4 per foot.
    assert gc.stand_touchdown_limit(T) == 4
    assert gc.stand_touchdown_limit(50) == 1  # 1 s: the stand_max_touchdowns floor
    c = np.ones((T, 4), bool)
    c[100:105, 0] = c[300:305, 0] = False  # FL: 2 touchdowns, a single (stand) stride: too few strides
    for t0 in (50, 150, 250, 350):         # the other feet reposition 4 times
        c[t0:t0 + 5, 1:] = False
    assert gc.classify_gait(c).label == gc.STAND
    c[420:425, 1:] = False                 # a fifth touchdown: more than one per 2 s
    assert gc.classify_gait(c).label == gc.IRREGULAR


def test_planted_fore_foot_with_stepping_feet_is_not_stand():
    # FL never lifts; FR, HL, HR lift for 3 samples every 30 (kept by the denoising): mean contact
    # (1 + 3 · 0.9) / 4 = 0.925 ≥ stand_duty, but 15 touchdowns per stepping foot > 4.
    c = np.ones((T, 4), bool)
    for t0 in range(10, T, 30):
        c[t0:t0 + 3, 1:] = False
    a = gc.classify_gait(c)
    assert a.duty_factor == pytest.approx(0.925) and a.label == gc.IRREGULAR


@pytest.mark.parametrize("seed", range(6))
def test_contact_chatter_is_denoised_not_taken_for_a_rhythm(seed):
    # 2 % of the samples flipped at random: one-sample gaps at geometric intervals (mean 50 samples).
    rng = np.random.default_rng(seed)
    c = np.ones((T, 4), bool) ^ (rng.random((T, 4)) < 0.02)
    a = gc.classify_gait(c)
    assert a.label == gc.STAND and a.raw_feet == (False, False, False, False)


def test_has_rhythm():
    assert gc.has_rhythm(np.arange(5, T, 10))              # every 10 samples = 0.2 s
    assert not gc.has_rhythm(np.arange(5, 45, 10))         # 4 touchdowns < rhythm_min_touchdowns = 5
    assert not gc.has_rhythm(np.arange(0, T, 2))           # 0.04 s < min_stride_s = 0.1 s: chatter
    # Intervals 10, 10, 30, 10, 40, 10: median 10, tolerance max(1, 2) samples, 4 of 6 regular ≥ 0.6.
    td = np.cumsum([0, 10, 10, 30, 10, 40, 10])
    assert gc.has_rhythm(td)
    assert not gc.has_rhythm(td, config=gc.GaitClassifierConfig(rhythm_min_share=0.7))


def test_denoise_keeps_raw_feet_only_where_the_denoising_erased_a_rhythm():
    # A trot whose swings survive the denoising keeps the denoised contacts on every foot.
    c = gc.synthesize_contacts((0, 0.5, 0.5, 0), 0.45, 0.36, T)
    assert gc.denoise_contacts(c)[1] == (False, False, False, False)
    # Short swings on FL only: FL keeps its raw contacts, the still feet their denoised ones.
    c = np.ones((T, 4), bool)
    c[:, 0] = gc.synthesize_contacts((0, 0, 0, 0), **SHORT_SWING)[:, 0]
    out, kept = gc.denoise_contacts(c)
    assert kept == (True, False, False, False)
    np.testing.assert_array_equal(out[:, 0], c[:, 0])


def test_shuffle_label_reaches_every_consumer():
    assert gc.SHUFFLE in gc.GAIT_LABELS
    shuffle = gc.classify_gait(gc.synthesize_contacts((0, 0.3, 0.6, 0.1), **SHORT_SWING))
    stand = gc.classify_gait(np.ones((T, 4), bool))
    label, share, shares = gc.pool_gaits([shuffle, shuffle, stand])
    assert label == gc.SHUFFLE and share == pytest.approx(2 / 3)
    assert gc.gait_match(gc.WALKING_TROT, gc.SHUFFLE, 1.0, shares) == gc.MATCH_FAIL
    assert gc.gait_match(gc.SHUFFLE, gc.SHUFFLE, 1.0) == gc.MATCH_SUCCESS  # a known label, not an error


@pytest.mark.parametrize("kw,match", [
    ({"stand_max_touchdowns": -1}, "stand_max_touchdowns"),
    ({"rhythm_min_touchdowns": 2}, "rhythm_min_touchdowns"),
    ({"rhythm_tolerance": 1.5}, "rhythm_tolerance"),
    ({"shuffle_min_duty": -0.1}, "shuffle_min_duty"),
])
def test_gait_config_errors(kw, match):
    with pytest.raises(EvalError, match=match):
        gc.GaitClassifierConfig(**kw)
