"""The jax/brax compatibility shim: a replacement for the removed ``jax.device_put_replicated``."""

from __future__ import annotations


import jax
import jax.numpy as jnp
import numpy as np
import pytest

from specloco.train import compat
from train_toy import without_device_put_replicated


@pytest.fixture
def jax_without_device_put_replicated():
    with without_device_put_replicated():
        yield


def test_installed_only_when_missing(jax_without_device_put_replicated):
    assert not hasattr(jax, "device_put_replicated")
    applied = compat.install()
    assert "device_put_replicated" in applied
    assert jax.device_put_replicated is compat.device_put_replicated
    assert "device_put_replicated" not in compat.install()  # idempotent


def test_native_function_is_kept():
    with without_device_put_replicated():
        native = object()
        jax.device_put_replicated = native
        assert "device_put_replicated" not in compat.install()
        assert jax.device_put_replicated is native


def test_simulation_restores_jax():
    before = hasattr(jax, "device_put_replicated")
    with without_device_put_replicated():
        assert not hasattr(jax, "device_put_replicated")
    assert hasattr(jax, "device_put_replicated") == before


def test_replacement_semantics():
    devices = jax.local_devices()
    tree = {"a": np.arange(6, dtype=np.float32).reshape(2, 3), "b": (jnp.int32(7), 1.5)}
    out = compat.device_put_replicated(tree, devices)
    n = len(devices)
    assert out["a"].shape == (n, 2, 3) and out["b"][0].shape == (n,) and out["b"][1].shape == (n,)
    np.testing.assert_array_equal(np.asarray(out["a"])[0], tree["a"])
    assert out["b"][0].dtype == jnp.int32 and int(out["b"][0][0]) == 7
    # one slice per device, on that device
    assert sorted(d.id for d in out["a"].sharding.device_set) == sorted(d.id for d in devices)
    # usable as a pmap input, like the native function's output
    doubled = jax.pmap(lambda x: 2 * x, axis_name="i")(out["a"])
    np.testing.assert_array_equal(np.asarray(doubled)[0], 2 * tree["a"])
    # brax reads replicated state back with addressable_shards[0] (ppo.train._unpmap)
    np.testing.assert_array_equal(np.asarray(out["a"].addressable_shards[0].data.squeeze(0)), tree["a"])


def test_replacement_matches_native_when_available():
    native = getattr(jax, "device_put_replicated", None)
    if native is None or getattr(native, "_specloco_compat", False):
        pytest.skip("this jax has no native device_put_replicated")
    x = {"w": np.random.default_rng(0).normal(size=(4, 5)).astype(np.float32)}
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        a = native(x, jax.local_devices())
    b = compat.device_put_replicated(x, jax.local_devices())
    np.testing.assert_array_equal(np.asarray(a["w"]), np.asarray(b["w"]))
    assert a["w"].shape == b["w"].shape


def test_empty_device_list_is_an_error():
    with pytest.raises(ValueError, match="non-empty"):
        compat.device_put_replicated({"a": 1.0}, [])


def test_brax_bcast_works_with_the_replacement(jax_without_device_put_replicated):
    from brax.training import pmap

    compat.install()
    out = pmap.bcast_local_devices({"x": jnp.ones(3)})
    assert out["x"].shape == (jax.local_device_count(), 3)


def test_pmap_without_recompile_restores_the_flag():
    try:
        before = jax.config.jax_pmap_shmap_merge
    except AttributeError:
        pytest.skip("this jax has no jax_pmap_shmap_merge switch")
    with compat.pmap_without_recompile():
        inside = jax.config.jax_pmap_shmap_merge
    assert jax.config.jax_pmap_shmap_merge == before
    assert inside is False



def _stats(values: np.ndarray):
    from brax.training.acme import running_statistics, specs

    state = running_statistics.init_state(specs.Array((values.shape[-1],), jnp.dtype("float32")))
    return running_statistics.update(state, jnp.asarray(values))


def test_welford_normaliser_honours_until_count():
    """brax 0.14.2 applies ``until_count`` to its EMA normaliser only; patched, a Welford update past the
    count keeps the state as it was, and without ``until_count`` it is brax's own update."""
    from brax.training.acme import running_statistics

    compat.install()
    assert getattr(running_statistics.update, "_specloco_compat", False)
    assert "normalizer_until_count" in compat.active()
    rng = np.random.default_rng(0)
    first = rng.normal(size=(6, 3)).astype(np.float32)
    batch = rng.normal(loc=5.0, size=(4, 3)).astype(np.float32)
    state = _stats(first)  # 6 observations
    kept = running_statistics.update(state, jnp.asarray(batch), until_count=0)
    for old, new in zip(jax.tree_util.tree_leaves(state), jax.tree_util.tree_leaves(kept)):
        np.testing.assert_array_equal(np.asarray(old), np.asarray(new))
    # 6 + 4 = 10 observations: an until_count of 10 still updates (skipped only past it), as None does
    moved = running_statistics.update(state, jnp.asarray(batch), until_count=10)
    plain = running_statistics.update(state, jnp.asarray(batch))
    both = np.concatenate([first, batch])
    np.testing.assert_allclose(np.asarray(moved.mean), both.mean(axis=0), rtol=1e-5)
    np.testing.assert_allclose(np.asarray(plain.std), both.std(axis=0), rtol=1e-4)
    assert int(moved.count.lo) == int(plain.count.lo) == 10
