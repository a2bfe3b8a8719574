"""Tests of the scripted gait expert: parameter table, jit/vmap on a batch of states, the contact pattern of
each regime on short MuJoCo C rollouts (:mod:`specloco.experts.tuning`), and its engines."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from specloco.eval import gait_classifier as gc
from specloco.experts import ExpertError
from specloco.experts import scripted as S
from specloco.experts import tuning as T
from specloco.robot import constants as C
from specloco.robot import load_model

FL, FR, HL, HR = range(4)  # contact columns follow C.FEET = (FL, FR, HL, HR)


@pytest.fixture(scope="session")
def model():
    return load_model()


def _corr(a, b):
    a = a.astype(float) - a.mean()
    b = b.astype(float) - b.mean()
    return float((a * b).sum() / np.sqrt((a * a).sum() * (b * b).sum() + 1e-12))


# ------------------------------------------------------------------------------- gait and table
def test_gait_index_thresholds():
    speeds = jnp.asarray([0.0, 0.3, 0.7, 0.71, -1.0, 1.7, 1.71, 2.1])
    np.testing.assert_array_equal(np.asarray(S.gait_index(speeds)), [0, 0, 0, 1, 1, 1, 2, 2])


def test_gait_offsets():
    # leg order FL, HL, FR, HR: trot pairs FL+HR / HL+FR, bound pairs FL+FR / HL+HR
    np.testing.assert_allclose(np.asarray(S.gait_offsets(1, 0.5)), [0.0, 0.5, 0.5, 0.0])
    np.testing.assert_allclose(np.asarray(S.gait_offsets(2, 0.5)), [0.0, 0.5, 0.0, 0.5])


def test_table_interpolates_between_knots():
    table = S.ParamTable.from_dict(
        {"gaits": {"trot": {"knots": [{"speed": 1.0, "params": {"freq": 3.0}}, {"speed": 2.0, "params": {"freq": 5.0}}]}}}
    )
    i = S.PARAM_NAMES.index("freq")
    assert float(table.params_at(1, 1.5)[i]) == pytest.approx(4.0)  # halfway: (3 + 5) / 2
    assert float(table.params_at(1, 0.2)[i]) == pytest.approx(3.0)  # clamped below the first knot
    assert float(table.params_at(1, 3.0)[i]) == pytest.approx(5.0)  # clamped above the last knot


def test_bundled_table_loads_and_covers_all_gaits():
    table = S.ParamTable.load()
    assert table.values.shape[0] == 3 and table.values.shape[2] == len(S.PARAM_NAMES)
    assert np.all(np.isfinite(table.values))


@pytest.mark.parametrize(
    "bad, match",
    [
        ({"gaits": {"gallop": {}}}, "unknown gait"),
        ({"gaits": {"trot": {"knots": [{"speed": 1.0, "params": {"frq": 3.0}}]}}}, "unknown parameter"),
        ({"gaits": {"trot": {"knots": [{"params": {}}]}}}, "bad entry"),
        ({"gaits": 3}, "'gaits' mapping"),
    ],
)
def test_bad_tables_raise_expert_error(bad, match):
    with pytest.raises(ExpertError, match=match):
        S.ParamTable.from_dict(bad)


def test_bad_arguments_raise_expert_error(tmp_path):
    with pytest.raises(ExpertError, match="unknown gait"):
        S.ScriptedExpert(gait="pace")
    with pytest.raises(ExpertError, match="not found"):
        S.ScriptedExpert(params=tmp_path / "missing.json")
    (tmp_path / "broken.json").write_text("{")
    with pytest.raises(ExpertError, match="cannot read"):
        S.ScriptedExpert(params=tmp_path / "broken.json")


# ------------------------------------------------------------------------------- jit / vmap
def test_act_jits_and_vmaps_on_a_batch_of_states(model):
    expert = S.ScriptedExpert()
    cmds = jnp.asarray([[0.5, 0.0, 0.0], [1.2, 0.1, -0.1], [1.9, 0.0, 0.0]])
    q0 = jnp.asarray(C.HOME_QPOS, jnp.float32)
    dq = jnp.linspace(-0.05, 0.05, 3)[:, None] * jnp.ones((3, 12))
    qpos = jnp.tile(q0, (3, 1)).at[:, 7:].add(dq)  # what a batch of 3 mjx.Data holds
    qvel = jnp.zeros((3, model.nv), jnp.float32).at[:, 0].set(0.3)
    states = jax.vmap(expert.init, in_axes=(None, 0))(None, cmds)
    act = jax.jit(jax.vmap(expert.act))
    new_states, actions = act(states, qpos, qvel, cmds)
    assert actions.shape == (3, 12)
    assert bool(jnp.all(jnp.isfinite(actions))) and float(jnp.max(jnp.abs(actions))) <= 1.0
    assert jax.tree_util.tree_structure(new_states) == jax.tree_util.tree_structure(states)
    # the batched call equals the unbatched one
    st1, a1 = jax.jit(expert.act)(jax.tree_util.tree_map(lambda x: x[1], states), qpos[1], qvel[1], cmds[1])
    np.testing.assert_allclose(np.asarray(actions[1]), np.asarray(a1), atol=1e-5)
    np.testing.assert_allclose(float(new_states["phase"][1]), float(st1["phase"]), atol=1e-6)


# ------------------------------------------------------------------------------- contact patterns
@pytest.fixture(scope="session")
def rollouts(model):
    """Short rollouts (200 steps, 2 each) per regime at a speed inside its band."""
    # one batch of six rollouts (two per regime, the gait chosen from |vx|): one jit compile
    vx = np.repeat([0.5, 1.2, 1.9], 2)
    res = T.rollout(model, vx, steps=200, seed=3, n=6, expert=S.ScriptedExpert())
    out = {}
    for k, gait in enumerate(("walking_trot", "trot", "bound")):
        sl = slice(2 * k, 2 * k + 2)
        out[gait] = {key: (v[sl] if np.ndim(v) else v) for key, v in res.items()}
    return out


def _post(out, warmup=50):
    return out["contacts"][:, warmup:].reshape(-1, 4)


@pytest.mark.parametrize("gait", ["walking_trot", "trot"])
def test_trotting_gaits_alternate_diagonal_pairs(rollouts, gait):
    out = rollouts[gait]
    assert out["alive"][:, -1].all(), f"{gait} fell"
    for i in range(out["contacts"].shape[0]):
        c = out["contacts"][i, 50:]
        assert _corr(c[:, FL], c[:, HR]) > 0.3 and _corr(c[:, FR], c[:, HL]) > 0.3  # pairs in sync
        assert _corr(c[:, FL], c[:, FR]) < -0.2  # and alternating
        # touchdowns of the two diagonal pairs alternate: A, B, A, B, ...
        a_only = c[:, FL] & c[:, HR] & ~c[:, FR] & ~c[:, HL]
        b_only = c[:, FR] & c[:, HL] & ~c[:, FL] & ~c[:, HR]
        seq = [1 if a else 2 for a, b in zip(a_only, b_only) if a or b]
        phases = [k for j, k in enumerate(seq) if j == 0 or k != seq[j - 1]]
        assert len(phases) >= 6, "too few diagonal-pair support phases"
    shares = T.contact_shares(_post(out))
    assert shares["front_only"] + shares["hind_only"] + shares["lateral_only"] < 0.1
    assert shares["diagonal_only"] > 0.25


def test_bound_alternates_front_and_hind_pairs(rollouts):
    out = rollouts["bound"]
    assert out["alive"][:, -1].all(), "bound fell"
    for i in range(out["contacts"].shape[0]):
        c = out["contacts"][i, 50:]
        assert _corr(c[:, FL], c[:, FR]) > 0.3 and _corr(c[:, HL], c[:, HR]) > 0.3
        assert _corr(c[:, FL], c[:, HL]) < -0.2
    shares = T.contact_shares(_post(out))
    assert shares["front_only"] + shares["hind_only"] >= 0.4
    assert shares["diagonal_only"] <= 0.05


def test_tracking_on_short_rollouts(rollouts):
    # mean body vx after warm-up within 15 % for the trotting regimes
    for gait, vx in (("walking_trot", 0.5), ("trot", 1.2)):
        s = T.summarize(rollouts[gait])
        assert s["success"] == 1.0, (gait, s["mean_vx"], vx)


def test_contact_shares_hand_computed():
    # rows FL FR HL HR: front pair, hind pair, diagonal FL+HR, flight, three feet
    c = np.array([[1, 1, 0, 0], [0, 0, 1, 1], [1, 0, 0, 1], [0, 0, 0, 0], [1, 1, 1, 0]], bool)
    s = T.contact_shares(c)
    assert s["front_only"] == pytest.approx(0.2) and s["hind_only"] == pytest.approx(0.2)
    assert s["diagonal_only"] == pytest.approx(0.2) and s["flight"] == pytest.approx(0.2)
    assert s["three_plus"] == pytest.approx(0.2) and s["lateral_only"] == 0.0


@pytest.mark.slow
def test_mjx_rollout_agrees_with_mujoco_c(model):
    """MJX and MuJoCo C rollouts of the same controller: same survival and close mean speed."""
    mj = T.summarize(T.rollout(model, 1.0, steps=150, seed=0, n=2))
    mx = T.summarize(T.rollout(model, 1.0, steps=150, seed=0, n=2, engine="mjx"))
    assert mx["survival"] == mj["survival"] == 1.0
    assert abs(mx["mean_vx"] - mj["mean_vx"]) < 0.1


def test_gait_classifier_labels_each_regime(rollouts):
    """specloco's automatic gait classifier names the prescribed gait for each regime's rollouts."""
    for gait in ("walking_trot", "trot", "bound"):
        c = rollouts[gait]["contacts"][:, 50:]
        label, share, _ = gc.pool_gaits([gc.classify_gait(c[i], dt=0.02) for i in range(c.shape[0])])
        assert label == gait and share >= 0.5, (gait, label, share)


def test_rollout_rejects_an_unknown_engine_and_mjx_without_freezing(model):
    with pytest.raises(ExpertError, match="unknown rollout engine 'gpu'"):
        T.rollout(model, 1.0, engine="gpu")
    with pytest.raises(ExpertError, match="always freezes"):
        T.rollout(model, 1.0, engine="mjx", stop_on_done=False)
