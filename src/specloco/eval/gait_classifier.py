"""Automatic gait classification from foot-contact sequences.

The paper labels gait match by eye; here it is computed from contacts. Foot order everywhere is
FL, FR, HL, HR (index 0..3) and the control step is ``dt`` (0.02 s by default).

Algorithm (per contact sequence ``[T, 4]``):

1. **Denoise.** Each foot's 0/1 sequence goes through a running median of ``smooth_steps`` samples
   (3 by default), which removes isolated flipped samples without moving real edges, and swing gaps
   of at most ``max_gap_steps`` samples (2) inside stance are filled.
   **Short swings that recur are steps, not noise.** A policy can step with swings of one or two
   samples (duty 0.8–0.9 at a 0.2 s stride), which the denoising would erase and leave a robot that
   walks at the commanded speed looking like it stands. So a foot whose raw touchdowns keep a stride
   rhythm — at least ``rhythm_min_touchdowns`` of them, their median interval within
   [``min_stride_s``, ``max_stride_s``] and at least ``rhythm_min_share`` of the intervals within
   ±``rhythm_tolerance`` (relative, at least one sample) of that median — keeps its raw contacts
   when the denoising would leave at most ``rhythm_max_kept`` of those touchdowns. Contact chatter
   flips samples at random times: its intervals are spread out and it keeps the denoised contacts;
   a gait whose swings survive the denoising keeps them too.
2. **Touchdowns** are rising edges (swing → stance).
3. **Strides** are the intervals ``[a, b)`` between consecutive touchdowns of the reference foot FL.
   For each stride: period ``b − a``; duty factor = mean contact over the four feet and the stride;
   phase of foot i = ``(touchdown_i − a) / (b − a)`` mod 1. Foot i's touchdown is looked up in a
   one-period window centred on where that foot usually lands (the circular mean of its phases over
   the sequence), so jitter of feet that land together with FL cannot push a touchdown across a
   window edge. Strides whose window runs past the ends of the data and miss a touchdown are
   dropped (that touchdown may lie outside the recording).
4. **Stride label.**
   - period longer than ``max_stride_s``: ``stand`` if the stride's duty ≥ ``stand_duty``, else
     ``irregular`` (the robot paused or shuffled);
   - period shorter than ``min_stride_s``, or some foot with zero or several touchdowns in its window:
     ``irregular``;
   - otherwise the nearest template by the RMS circular distance of the phases of FR, HL, HR
     (circular distance of phases p, q = min(|p − q| mod 1, 1 − |p − q| mod 1), at most 0.5).
     If the nearest template is farther than ``max_phase_distance`` the stride is ``irregular``.
     A stride matching the trot family is ``walking_trot`` when its duty ≥ ``walking_trot_min_duty``
     and ``trot`` otherwise (two-beat diagonal gaits share the phases and differ in stance time).
   - a stride with duty ≥ ``shuffle_min_duty`` (0.75: at least three feet down on average) whose
     phases match no walking template (walk, the trot family, pace) is ``shuffle``: every foot
     stepped once, but in no named order (farther than ``max_phase_distance`` from every template),
     or in the order of a gait with flight phases (bound, pronk, gallop), which a stride that keeps
     the body supported does not have.
5. **Sequence label.** Fewer than ``min_strides`` strides (the robot hardly lifted FL): ``stand`` if
   the mean contact of all feet ≥ ``stand_duty`` **and no foot steps** — no foot has more than
   ``stand_max_touchdowns`` (1) touchdowns, or, in a window longer than ``max_stride_s``, more than
   one per ``max_stride_s`` (a foot landing less often than the slowest stride repositions itself,
   the same cut that makes a long FL stride a stand stride) — else ``irregular`` (share 1). High
   stance alone is not standing: a robot stepping with short swings keeps its feet down most of
   the time. Otherwise the dominant label is the label of most strides and its share is that count
   over all strides.

Templates (phases of FR, HL, HR relative to FL; families are sampled on a fine grid):

==============  ======================================================================
pronk           (0, 0, 0) — all four feet together
trot            symmetric (0.5, h, h + 0.5) with |h − 0.5| ≤ 3/16 (diagonal pairs FL+HR and
                FR+HL, including diagonal couplets, where a hind foot lands a little before
                or after its diagonal fore foot), or skewed (x, x, 0), x ∈ [0.4, 0.6]
(walking_trot)  same phases as trot, duty ≥ ``walking_trot_min_duty``
(shuffle)       no walking template, duty ≥ ``shuffle_min_duty``
pace            symmetric with |h| ≤ 3/16 (lateral pairs FL+HL and FR+HR, including lateral
                couplets), or skewed (x, 0, x), x ∈ [0.4, 0.6]
walk            symmetric with h in between (four-beat singlefoot: diagonal sequence around
                h = 0.25, lateral sequence around h = 0.75)
bound           (0, x, x), x ∈ [0.2, 0.8] — front pair, then hind pair
gallop          (±f, x, x ± h), f, h ∈ [0.15, 0.3], x ∈ [0.3, 0.7] — transverse or rotary
==============  ======================================================================

For symmetric gaits, h is the phase of HL after FL, and 1 − h is Hildebrand's limb phase (the
part of a stride by which a fore foot follows the hind foot of its side: trot 50 %, pace 0 %,
singlefoot walks 25 % and 75 %); the category limits follow Hildebrand's classes (trot ± 1/16,
couplets up to ± 3/16). Lead offsets below 0.15 cycles are not called gallop: at a 0.3 s
bound stride one 0.02 s sample is already 0.067 cycles, so smaller offsets are indistinguishable
from contact timing noise.

Gait match (see :func:`gait_match`):

- ``Success``: the prescribed gait is the dominant label with share ≥ ``success_share`` (0.6);
- ``Partial``: the prescribed gait is dominant with a smaller share, or holds at least
  ``partial_share`` (0.2) of the strides ("intermittent matching"), or a walking_trot is shown
  where trot is prescribed or the reverse (same diagonal coordination, other stance time;
  ``trot_family_partial``);
- ``Fail``: otherwise;
- ``NA``: nothing to judge (no rollout to classify; the evaluation also uses NA where no rollout
  tracked the command, as the paper's Table II does);
- ``—``: no gait prescribed (gait-agnostic setting).
"""

from __future__ import annotations

import dataclasses
import itertools
from collections import Counter
from collections.abc import Mapping, Sequence

import numpy as np

from specloco.eval.errors import EvalError
from specloco.vocab import REGIME_THRESHOLDS

FOOT_NAMES: tuple[str, ...] = ("FL", "FR", "HL", "HR")
WALK, WALKING_TROT, TROT, PACE, BOUND, PRONK, GALLOP = (
    "walk", "walking_trot", "trot", "pace", "bound", "pronk", "gallop")
SHUFFLE, STAND, IRREGULAR = "shuffle", "stand", "irregular"
TROT_FAMILY: tuple[str, ...] = (WALKING_TROT, TROT)
# Template families that keep their name at a duty of shuffle_min_duty and above (match_template
# returns the trot family as TROT).
WALKING_FAMILIES: tuple[str, ...] = (WALK, TROT, PACE)
GAIT_LABELS: tuple[str, ...] = (WALK, WALKING_TROT, TROT, PACE, BOUND, PRONK, GALLOP, SHUFFLE, STAND, IRREGULAR)

MATCH_SUCCESS, MATCH_PARTIAL, MATCH_FAIL, MATCH_NA, NO_GAIT = "Success", "Partial", "Fail", "NA", "—"
MATCH_LABELS: tuple[str, ...] = (MATCH_SUCCESS, MATCH_PARTIAL, MATCH_FAIL, MATCH_NA, NO_GAIT)

# Half-width (cycles) of the trot and pace categories around h = 0.5 and h = 0 (Hildebrand: trot
# 1/16 plus the diagonal-couplet band 1/8 on each side; the singlefoot walk lies between).
SYMMETRIC_COUPLET_WIDTH = 0.1875


@dataclasses.dataclass(frozen=True)
class GaitClassifierConfig:
    """Thresholds of the classifier and of the gait-match rule.

    Attributes:
      smooth_steps: window of the running median applied to each foot's contacts (odd; 1 = off).
      max_gap_steps: swing gaps of at most this many samples inside stance are filled (0 = off).
      min_stride_s: strides shorter than this are ``irregular`` (contact chatter).
      max_stride_s: strides longer than this are ``stand`` (duty ≥ stand_duty) or ``irregular``.
      min_strides: a sequence with fewer strides is labelled ``stand`` or ``irregular`` as a whole.
      stand_duty: mean contact at or above which a pause (or a stride-less sequence) is ``stand``.
      stand_max_touchdowns: a stride-less sequence is ``stand`` only when no foot touches down more
        than this many times (or more than once per ``max_stride_s`` in a longer window).
      rhythm_min_touchdowns: raw touchdowns a foot needs before its short swings can count as a
        stride rhythm (see the module docstring, step 1).
      rhythm_tolerance: relative deviation from the median interval within which an interval between
        raw touchdowns is regular (at least one sample).
      rhythm_min_share: share of regular intervals a rhythm needs; random chatter at a 2 % flip rate
        has about 15 %, a stepping foot close to 100 %.
      rhythm_max_kept: a rhythmic foot keeps its raw contacts when the denoising keeps at most this
        share of its raw touchdowns (it erased the steps rather than a few chatter flips).
      shuffle_min_duty: duty at or above which a stride matching no walking template (walk, trot
        family, pace) is ``shuffle`` rather than ``irregular`` or a gait with flight phases.
      max_phase_distance: RMS circular phase distance beyond which a stride matches no template.
      walking_trot_min_duty: duty at or above which a trot-phased stride is ``walking_trot``. The
        paper code's walking-trot specs ask duty ≥ 0.62 and its trot specs duty ≥ 0.52; 0.6 separates them.
      success_share: share of the dominant, prescribed gait needed for ``Success``.
      partial_share: share of the prescribed gait needed for ``Partial`` when it is not dominant.
      trot_family_partial: a walking_trot where trot is prescribed (or the reverse) is ``Partial``
        rather than ``Fail`` when the two together hold ``success_share`` of the strides.
    """

    smooth_steps: int = 3
    max_gap_steps: int = 2
    min_stride_s: float = 0.1
    max_stride_s: float = 2.0
    min_strides: int = 2
    stand_duty: float = 0.9
    stand_max_touchdowns: int = 1
    rhythm_min_touchdowns: int = 5
    rhythm_tolerance: float = 0.2
    rhythm_min_share: float = 0.6
    rhythm_max_kept: float = 0.5
    shuffle_min_duty: float = 0.75
    max_phase_distance: float = 0.1
    walking_trot_min_duty: float = 0.6
    success_share: float = 0.6
    partial_share: float = 0.2
    trot_family_partial: bool = True

    def __post_init__(self) -> None:
        if self.smooth_steps < 1 or self.smooth_steps % 2 == 0:
            raise EvalError(
                f"GaitClassifierConfig.smooth_steps must be a positive odd integer, got {self.smooth_steps}")
        if not 0.0 < self.min_stride_s < self.max_stride_s:
            raise EvalError(f"GaitClassifierConfig needs 0 < min_stride_s < max_stride_s, got "
                            f"{self.min_stride_s} and {self.max_stride_s}")
        if not 0.0 <= self.partial_share <= self.success_share <= 1.0:
            raise EvalError(f"GaitClassifierConfig needs 0 <= partial_share <= success_share <= 1, got "
                            f"{self.partial_share} and {self.success_share}")
        if self.stand_max_touchdowns < 0:
            raise EvalError(f"GaitClassifierConfig.stand_max_touchdowns must be >= 0, got {self.stand_max_touchdowns}")
        if self.rhythm_min_touchdowns < 3:
            raise EvalError("GaitClassifierConfig.rhythm_min_touchdowns must be >= 3 (a rhythm needs two intervals), "
                            f"got {self.rhythm_min_touchdowns}")
        for name in ("rhythm_tolerance", "rhythm_min_share", "rhythm_max_kept", "shuffle_min_duty"):
            v = getattr(self, name)
            if not 0.0 <= v <= 1.0:
                raise EvalError(f"GaitClassifierConfig.{name} must be in [0, 1], got {v}")


@dataclasses.dataclass(frozen=True)
class Stride:
    """One stride of the reference foot FL: samples ``[start, end)``.

    Attributes:
      start, end: sample indices of two consecutive FL touchdowns.
      period_s: stride period in seconds.
      duty: mean contact of all four feet over the stride.
      duty_per_foot: (4,) mean contact of each foot over the stride.
      phases: (4,) touchdown phase of each foot relative to FL in [0, 1) (NaN where a foot has no
        single touchdown in the stride); phases[0] is 0.
      label: one of GAIT_LABELS.
      distance: RMS circular distance to the nearest template (NaN when not matched).
    """

    start: int
    end: int
    period_s: float
    duty: float
    duty_per_foot: tuple[float, ...]
    phases: tuple[float, ...]
    label: str
    distance: float


@dataclasses.dataclass(frozen=True)
class GaitAnalysis:
    """Classification of one contact sequence.

    Attributes:
      label: dominant label (one of GAIT_LABELS).
      share: fraction of strides with that label (1.0 for stride-less sequences).
      shares: label → fraction of strides, over all labels seen.
      strides: the classified strides (empty for stride-less sequences).
      touchdowns: per foot, the sample indices of touchdowns (after denoising).
      stride_period_s: median stride period (NaN without strides).
      duty_factor: mean contact of all feet over the whole (denoised) sequence.
      raw_feet: (4,) per foot, whether its raw contacts were kept because its short swings keep a
        stride rhythm (step 1 of the module docstring).
    """

    label: str
    share: float
    shares: Mapping[str, float]
    strides: tuple[Stride, ...]
    touchdowns: tuple[np.ndarray, ...]
    stride_period_s: float
    duty_factor: float
    raw_feet: tuple[bool, ...] = (False, False, False, False)


def _grid(lo: float, hi: float, step: float = 0.025) -> np.ndarray:
    return np.round(np.arange(lo, hi + step / 2, step), 6)


def _build_templates() -> tuple[np.ndarray, tuple[str, ...]]:
    rows: list[tuple[float, float, float]] = []
    labels: list[str] = []

    def add(label: str, pts) -> None:
        for p in pts:
            rows.append(tuple(float(v) % 1.0 for v in p))
            labels.append(label)

    add(PRONK, [(0.0, 0.0, 0.0)])
    # Symmetric gaits (right feet half a cycle after the left ones), by the phase h of HL:
    # Hildebrand's limb phase is 1 − h. Trot and diagonal couplets |h − 0.5| ≤ 3/16, pace and
    # lateral couplets |h| ≤ 3/16, singlefoot walks in between.
    h = _grid(0.0, 0.9875, 0.0125)
    d_trot = np.abs(h - 0.5)
    d_pace = np.minimum(h, 1.0 - h)
    sym = [(0.5, hh, hh + 0.5) for hh in h]
    add(TROT, [p for p, d in zip(sym, d_trot) if d <= SYMMETRIC_COUPLET_WIDTH + 1e-9])
    add(PACE, [p for p, d in zip(sym, d_pace) if d <= SYMMETRIC_COUPLET_WIDTH + 1e-9])
    add(WALK, [p for p, dt_, dp in zip(sym, d_trot, d_pace)
               if dt_ > SYMMETRIC_COUPLET_WIDTH + 1e-9 and dp > SYMMETRIC_COUPLET_WIDTH + 1e-9])
    # Skewed two-beat gaits: the pairs stay together but are not exactly half a cycle apart.
    add(TROT, [(x, x, 0.0) for x in _grid(0.4, 0.6)])
    add(PACE, [(x, 0.0, x) for x in _grid(0.4, 0.6)])
    add(BOUND, [(0.0, x, x) for x in _grid(0.2, 0.8)])
    offs = _grid(0.15, 0.3)
    add(GALLOP, [(sf * f, x, x + sh * h_) for f, h_, x, sf, sh
                 in itertools.product(offs, offs, _grid(0.3, 0.7), (1, -1), (1, -1))])
    return np.asarray(rows, dtype=np.float64), tuple(labels)


_TEMPLATES, _TEMPLATE_LABELS = _build_templates()


def circular_distance(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Elementwise circular distance of phases in cycles: in [0, 0.5]."""
    d = np.mod(np.asarray(p, dtype=np.float64) - np.asarray(q, dtype=np.float64), 1.0)
    return np.minimum(d, 1.0 - d)


def match_template(phases: Sequence[float]) -> tuple[str, float]:
    """Nearest template family for the phases of FR, HL, HR relative to FL.

    Args:
      phases: (3,) touchdown phases of FR, HL, HR in cycles (or (4,) with FL's 0 first).

    Returns:
      (family label, RMS circular distance). The trot family is returned as ``trot``; the duty rule
      that turns it into ``walking_trot`` is applied by the caller.
    """
    p = np.asarray(phases, dtype=np.float64).reshape(-1)
    if p.shape[0] == 4:
        p = p[1:] - p[0]
    if p.shape != (3,):
        raise EvalError(f"match_template expects 3 or 4 phases, got shape {np.shape(phases)}")
    d = np.sqrt(np.mean(circular_distance(_TEMPLATES, p[None, :]) ** 2, axis=1))
    i = int(np.argmin(d))
    return _TEMPLATE_LABELS[i], float(d[i])


def _as_contacts(contacts) -> np.ndarray:
    c = np.asarray(contacts)
    if c.ndim != 2 or c.shape[1] != 4:
        raise EvalError(f"contacts must have shape [T, 4] (feet FL, FR, HL, HR), got {c.shape}")
    if c.shape[0] == 0:
        raise EvalError("contacts is empty (T = 0): nothing to classify")
    if c.dtype != bool:
        if not np.all(np.isfinite(c)):
            raise EvalError("contacts contains NaN or inf")
        c = c > 0.5
    return c


def smooth_contacts(contacts, window: int = 3) -> np.ndarray:
    """Running median (majority vote) of each foot's contacts over ``window`` samples.

    Args:
      contacts: [T, 4] booleans (or 0/1 numbers).
      window: odd window length; 1 returns the input. Edges use the samples that exist.

    Returns:
      [T, 4] booleans.
    """
    c = _as_contacts(contacts)
    if window <= 1:
        return c.copy()
    half = window // 2
    cs = np.concatenate([np.zeros((1, 4), np.int64), np.cumsum(c, axis=0, dtype=np.int64)])
    t = np.arange(c.shape[0])
    lo, hi = np.maximum(t - half, 0), np.minimum(t + half + 1, c.shape[0])
    ones = cs[hi] - cs[lo]
    return 2 * ones > (hi - lo)[:, None]


def close_gaps(contacts, max_gap: int = 2) -> np.ndarray:
    """Fill swing gaps of at most ``max_gap`` samples that lie between two stance samples of a foot.

    Real swing phases last ≥ ~0.1 s (5 samples at 0.02 s), so shorter gaps are contact chatter.
    """
    c = _as_contacts(contacts).copy()
    if max_gap <= 0:
        return c
    for i in range(4):
        col = c[:, i]
        on = np.flatnonzero(col)
        if on.size < 2:
            continue
        gaps = np.diff(on) - 1
        for k in np.flatnonzero((gaps > 0) & (gaps <= max_gap)):
            col[on[k] + 1:on[k + 1]] = True
    return c


def touchdowns(contacts) -> tuple[np.ndarray, ...]:
    """Touchdown (swing → stance) sample indices of each foot; no smoothing is applied here."""
    c = _as_contacts(contacts)
    rise = ~c[:-1] & c[1:]
    return tuple(np.flatnonzero(rise[:, i]) + 1 for i in range(4))


def has_rhythm(foot_touchdowns: np.ndarray, dt: float = 0.02,
               config: GaitClassifierConfig = GaitClassifierConfig()) -> bool:
    """Whether one foot's touchdowns recur at a stride rhythm (module docstring, step 1).

    Args:
      foot_touchdowns: (K,) increasing sample indices of the foot's touchdowns.
      dt: sample period in seconds.
      config: ``rhythm_*`` thresholds and the stride period bounds.
    """
    td = np.asarray(foot_touchdowns).reshape(-1)
    if td.size < config.rhythm_min_touchdowns:
        return False
    gaps = np.diff(td)
    median = float(np.median(gaps))
    if not config.min_stride_s <= median * dt <= config.max_stride_s:
        return False
    tol = max(1.0, config.rhythm_tolerance * median)
    return bool(np.mean(np.abs(gaps - median) <= tol) >= config.rhythm_min_share)


def denoise_contacts(contacts, dt: float = 0.02, config: GaitClassifierConfig = GaitClassifierConfig()
                     ) -> tuple[np.ndarray, tuple[bool, ...]]:
    """Step 1 of the classifier: smoothed, gap-closed contacts, except rhythmic short-swing feet.

    Args:
      contacts: [T, 4] foot contacts (FL, FR, HL, HR).
      dt: sample period in seconds.
      config: smoothing, gap and rhythm thresholds.

    Returns:
      ([T, 4] booleans, (4,) whether each foot kept its raw contacts).
    """
    raw = _as_contacts(contacts)
    out = close_gaps(smooth_contacts(raw, config.smooth_steps), config.max_gap_steps)
    raw_td, den_td = touchdowns(raw), touchdowns(out)
    kept = []
    for i in range(4):
        keep = (has_rhythm(raw_td[i], dt, config)
                and den_td[i].size <= config.rhythm_max_kept * raw_td[i].size)
        if keep:
            out[:, i] = raw[:, i]
        kept.append(bool(keep))
    return out, tuple(kept)


def stand_touchdown_limit(steps: int, dt: float = 0.02, config: GaitClassifierConfig = GaitClassifierConfig()) -> int:
    """Most touchdowns per foot a stride-less sequence of ``steps`` samples may have and be ``stand``:
    ``stand_max_touchdowns``, or one per ``max_stride_s`` when the window holds more of those."""
    return max(config.stand_max_touchdowns, int(np.floor(steps * dt / config.max_stride_s + 1e-9)))


def _typical_phases(tds: tuple[np.ndarray, ...]) -> np.ndarray:
    """Circular mean phase of each foot's touchdowns within the FL strides containing them."""
    ref = tds[0]
    out = np.zeros(4)
    if ref.size < 2:
        return out
    for i in range(1, 4):
        s = tds[i][(tds[i] >= ref[0]) & (tds[i] < ref[-1])]
        if s.size == 0:
            continue
        k = np.searchsorted(ref, s, side="right") - 1
        ph = (s - ref[k]) / (ref[k + 1] - ref[k])
        ang = 2 * np.pi * ph
        out[i] = (np.arctan2(np.sin(ang).mean(), np.cos(ang).mean()) / (2 * np.pi)) % 1.0
    return out


def classify_gait(contacts, dt: float = 0.02, config: GaitClassifierConfig = GaitClassifierConfig()) -> GaitAnalysis:
    """Classify a contact sequence into a dominant gait.

    Args:
      contacts: [T, 4] foot contacts (FL, FR, HL, HR), booleans or 0/1 numbers.
      dt: sample period in seconds.
      config: classifier thresholds.

    Returns:
      The :class:`GaitAnalysis` (dominant label, its share, all strides).
    """
    if not dt > 0:
        raise EvalError(f"dt must be positive, got {dt}")
    c, raw_feet = denoise_contacts(contacts, dt, config)
    tds = touchdowns(c)
    ref = tds[0]
    n = c.shape[0]
    typical = _typical_phases(tds)
    strides: list[Stride] = []
    min_len, max_len = config.min_stride_s / dt, config.max_stride_s / dt
    for a, b in zip(ref[:-1], ref[1:]):
        a, b = int(a), int(b)
        period = b - a
        seg = c[a:b]
        duty_foot = seg.mean(axis=0)
        duty = float(duty_foot.mean())
        phases = [0.0]
        clipped = False
        for i in range(1, 4):
            # Look for foot i's touchdown in a one-period window centred on where it usually lands,
            # so that jitter around a window edge cannot split or drop a touchdown.
            lo = a + (typical[i] - 0.5) * period
            hi = lo + period
            clipped |= lo < 1 or hi > n
            inside = tds[i][(tds[i] >= lo) & (tds[i] < hi)]
            phases.append(float(((inside[0] - a) / period) % 1.0) if inside.size == 1 else float("nan"))
        if clipped and period <= max_len and not np.all(np.isfinite(phases)):
            continue  # the window runs past the data: this foot's touchdown may simply be unobserved
        label, dist = IRREGULAR, float("nan")
        if period > max_len:
            label = STAND if duty >= config.stand_duty else IRREGULAR
        elif period >= min_len and np.all(np.isfinite(phases)):
            fam, dist = match_template(phases[1:])
            if duty >= config.shuffle_min_duty and (dist > config.max_phase_distance or fam not in WALKING_FAMILIES):
                label = SHUFFLE
            elif dist <= config.max_phase_distance:
                label = fam
                if fam == TROT and duty >= config.walking_trot_min_duty:
                    label = WALKING_TROT
        strides.append(Stride(start=a, end=b, period_s=period * dt, duty=duty,
                              duty_per_foot=tuple(float(v) for v in duty_foot),
                              phases=tuple(phases), label=label, distance=dist))
    duty_all = float(c.mean())
    if len(strides) < config.min_strides:
        still = max(t.size for t in tds) <= stand_touchdown_limit(n, dt, config)
        label = STAND if duty_all >= config.stand_duty and still else IRREGULAR
        return GaitAnalysis(label=label, share=1.0, shares={label: 1.0}, strides=tuple(strides),
                            touchdowns=tds, stride_period_s=float("nan"), duty_factor=duty_all, raw_feet=raw_feet)
    counts = Counter(s.label for s in strides)
    shares = {k: v / len(strides) for k, v in counts.most_common()}
    label = _argmax_label(shares)
    return GaitAnalysis(label=label, share=shares[label], shares=shares, strides=tuple(strides),
                        touchdowns=tds, stride_period_s=float(np.median([s.period_s for s in strides])),
                        duty_factor=duty_all, raw_feet=raw_feet)


def _argmax_label(shares: Mapping[str, float]) -> str:
    # Ties break by GAIT_LABELS order (locomotion labels before stand/irregular) so results are stable.
    order = {g: i for i, g in enumerate(GAIT_LABELS)}
    return min(shares, key=lambda g: (-shares[g], order.get(g, len(order)), g))


def pool_gaits(analyses: Sequence[GaitAnalysis]) -> tuple[str | None, float, dict[str, float]]:
    """Dominant gait over several rollouts; each rollout weighs equally.

    Each rollout contributes its stride-label shares; the shares are averaged over rollouts, so a
    rollout with more (shorter) strides does not outweigh the others.

    Returns:
      (dominant label or None when ``analyses`` is empty, its pooled share, pooled shares).
    """
    if not analyses:
        return None, float("nan"), {}
    total: dict[str, float] = {}
    for a in analyses:
        for k, v in a.shares.items():
            total[k] = total.get(k, 0.0) + v / len(analyses)
    label = _argmax_label(total)
    return label, total[label], dict(sorted(total.items(), key=lambda kv: -kv[1]))


def prescribed_gait(cmd_vx: float, setting: str) -> str | None:
    """The gait the gait-aware setting prescribes for a forward command; None in the gait-agnostic one.

    Bands on |vx| (m/s): walking_trot ≤ 0.7 < trot ≤ 1.7 < bound. A zero command falls in the
    walking_trot band, like the env's regime bands.

    Args:
      cmd_vx: commanded forward speed.
      setting: ``"mg"`` (multi-gait, gait-aware) or ``"ga"`` (gait-agnostic).
    """
    if setting == "ga":
        return None
    if setting != "mg":
        raise EvalError(f"setting must be 'ga' or 'mg', got {setting!r}")
    v = abs(float(cmd_vx))
    lo, hi = REGIME_THRESHOLDS
    if v <= lo + 1e-9:
        return WALKING_TROT
    if v <= hi + 1e-9:
        return TROT
    return BOUND


def gait_match(prescribed: str | None, dominant: str | None, share: float,
               shares: Mapping[str, float] | None = None, config: GaitClassifierConfig = GaitClassifierConfig()) -> str:
    """Success / Partial / Fail label of a dominant gait against the prescribed one.

    Args:
      prescribed: the prescribed gait, or None / "—" when none is prescribed (returns "—").
      dominant: the dominant label, or None when there is nothing to judge (returns "NA").
      share: the dominant label's share in [0, 1].
      shares: optional label → share; lets a non-dominant prescribed gait with share ≥
        ``partial_share`` count as Partial.
      config: the share thresholds.
    """
    if prescribed is None or prescribed == NO_GAIT:
        return NO_GAIT
    if prescribed not in GAIT_LABELS:
        raise EvalError(f"unknown prescribed gait {prescribed!r}; expected one of {', '.join(GAIT_LABELS)}")
    if dominant is None:
        return MATCH_NA
    if dominant == prescribed:
        return MATCH_SUCCESS if share >= config.success_share else MATCH_PARTIAL
    if shares is not None and shares.get(prescribed, 0.0) >= config.partial_share:
        return MATCH_PARTIAL
    if config.trot_family_partial and prescribed in TROT_FAMILY and dominant in TROT_FAMILY:
        family = sum((shares or {dominant: share}).get(g, 0.0) for g in TROT_FAMILY)
        if family >= config.success_share:
            return MATCH_PARTIAL  # right diagonal coordination, other stance time
    return MATCH_FAIL


def synthesize_contacts(phases: Sequence[float], duty: float | Sequence[float], period_s: float, steps: int,
                        dt: float = 0.02, *, phase_jitter: float = 0.0, period_jitter: float = 0.0,
                        flip_prob: float = 0.0, seed: int = 0) -> np.ndarray:
    """An ideal periodic contact sequence, optionally noisy (for tests and sanity checks).

    Foot i touches down at (k + phases[i] + ε) · P and stays down for duty · P, for stride k.

    Args:
      phases: (4,) touchdown phases (FL, FR, HL, HR) in cycles.
      duty: stance fraction, scalar or per foot.
      period_s: stride period P in seconds.
      steps: number of samples T.
      dt: sample period.
      phase_jitter: ε ~ U(−j, j) per stride and foot, in cycles.
      period_jitter: relative jitter of each stride's period, U(−j, j).
      flip_prob: probability that a sample is flipped after generation.
      seed: RNG seed.

    Returns:
      [steps, 4] booleans.
    """
    rng = np.random.default_rng(seed)
    duty_f = np.broadcast_to(np.asarray(duty, dtype=np.float64), (4,))
    out = np.zeros((steps, 4), dtype=bool)
    t_end = steps * dt
    t0 = -2.0 * period_s
    while t0 < t_end + period_s:
        p = period_s * (1.0 + rng.uniform(-period_jitter, period_jitter))
        for i in range(4):
            td = t0 + (phases[i] + rng.uniform(-phase_jitter, phase_jitter)) * p
            lo, hi = int(np.floor(td / dt + 0.5 + 1e-9)), int(np.floor((td + duty_f[i] * p) / dt + 0.5 + 1e-9))
            out[max(lo, 0):max(min(hi, steps), 0), i] = True
        t0 += p
    if flip_prob > 0:
        out ^= rng.random(out.shape) < flip_prob
    return out
