"""Small, tested fixes that let brax 0.14.2's PPO run unchanged across jax versions.

* :func:`device_put_replicated`: brax calls ``jax.device_put_replicated``, which jax removed in 0.10
  (brax issue #671). :func:`install` puts this replacement on the ``jax`` module **only when the
  attribute is missing**, so jax 0.9 keeps its own. The replacement stacks one copy per device along
  a new leading axis and places it with a ``NamedSharding`` over a 1-D mesh named ``"i"`` — brax's
  pmap axis name, so the training state it builds has the same sharding as the pmapped epoch's
  outputs and the epoch is not compiled twice.
* :func:`install` also commits brax's evaluator state to a device. Brax creates that state from
  uncommitted inputs, while every later evaluation passes committed outputs of the previous one, so
  its evaluation program was compiled twice (minutes for an MJX env on a CPU).
* :func:`install` also makes brax's Welford observation normaliser honour ``until_count``: brax's
  ``running_statistics.update`` applies it in its EMA mode only, so ``ppo.train``'s
  ``normalize_until_count`` did nothing with the default (Welford) normaliser. Patched, an update
  whose count would exceed ``until_count`` returns the state unchanged; ``until_count=None`` (brax's
  default) is brax's own update. ``TrainConfig.freeze_normalizer`` relies on it.
* :func:`pmap_without_recompile`: under jax 0.9's default pmap (implemented with shard_map), the
  native ``device_put_replicated`` shards over a mesh axis that differs from the pmap outputs', so
  brax's first training epoch compiles twice. Inside this context the classic pmap is used when jax
  still offers it (flag ``jax_pmap_shmap_merge``) and the native function is in use.
"""

from __future__ import annotations

import contextlib
import functools
import warnings
from collections.abc import Iterator, Sequence
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

_AXIS = "i"  # brax.training.agents.ppo.train._PMAP_AXIS_NAME
_MARK = "_specloco_compat"


def device_put_replicated(x: Any, devices: Sequence[Any]) -> Any:
    """Replicate a pytree onto ``devices``: every leaf gets a new leading axis of ``len(devices)``.

    Args:
      x: pytree of arrays or scalars.
      devices: non-empty sequence of devices (e.g. ``jax.local_devices()``).

    Returns:
      The pytree with leaves of shape ``(len(devices), *leaf.shape)``, slice k on ``devices[k]``.
    """
    devices = list(devices)
    if not devices:
        raise ValueError("device_put_replicated needs a non-empty sequence of devices")
    mesh = jax.sharding.Mesh(np.array(devices), (_AXIS,))
    sharding = jax.sharding.NamedSharding(mesh, jax.sharding.PartitionSpec(_AXIS))

    def put(leaf):
        a = jnp.asarray(leaf)
        return jax.device_put(jnp.broadcast_to(a[None], (len(devices),) + a.shape), sharding)

    return jax.tree_util.tree_map(put, x)


setattr(device_put_replicated, _MARK, True)


def _patch_evaluator() -> bool:
    from brax.training import acting

    init = acting.Evaluator.__init__
    if getattr(init, _MARK, False):
        return False

    @functools.wraps(init)
    def __init__(self, *args, **kwargs):
        init(self, *args, **kwargs)
        self._eval_state_to_donate = jax.device_put(self._eval_state_to_donate, jax.local_devices()[0])

    setattr(__init__, _MARK, True)
    acting.Evaluator.__init__ = __init__
    return True


def _count_float(count: Any) -> jax.Array:
    """A running-statistics count (brax's ``UInt64`` or an integer) as float32, as brax converts it."""
    if hasattr(count, "hi"):
        return jnp.float32(count.hi) * jnp.float32(2.0**32) + jnp.float32(count.lo)
    return jnp.float32(count)


def _patch_normalizer_until_count() -> bool:
    from brax.training.acme import running_statistics

    update = running_statistics.update
    if getattr(update, _MARK, False):
        return False

    @functools.wraps(update)
    def patched(state, batch, *args, until_count=None, **kwargs):
        new = update(state, batch, *args, until_count=until_count, **kwargs)
        if until_count is None or state.mode != running_statistics.NormalizationMode.WELFORD:
            return new
        skip = _count_float(new.count) > until_count
        return jax.tree_util.tree_map(lambda old, upd: jnp.where(skip, old, upd), state, new)

    setattr(patched, _MARK, True)
    running_statistics.update = patched
    return True


def _has_device_put_replicated() -> bool:
    with warnings.catch_warnings():  # jax 0.9 serves the name with a DeprecationWarning
        warnings.simplefilter("ignore", DeprecationWarning)
        return hasattr(jax, "device_put_replicated")


def _device_put_replicated_fn():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        return getattr(jax, "device_put_replicated", None)


def install() -> list[str]:
    """Apply the fixes that this jax/brax pair needs (idempotent).

    Returns:
      Names of the fixes applied by this call: ``"device_put_replicated"`` (only when jax lacks it),
      ``"evaluator_commit"`` and ``"normalizer_until_count"`` (once per process each).
    """
    applied = []
    if not _has_device_put_replicated():
        jax.device_put_replicated = device_put_replicated
        applied.append("device_put_replicated")
    if _patch_evaluator():
        applied.append("evaluator_commit")
    if _patch_normalizer_until_count():
        applied.append("normalizer_until_count")
    return applied


def active() -> list[str]:
    """Names of the fixes in effect in this process (see :func:`install`)."""
    from brax.training import acting

    out = []
    if getattr(_device_put_replicated_fn(), _MARK, False):
        out.append("device_put_replicated")
    if getattr(acting.Evaluator.__init__, _MARK, False):
        out.append("evaluator_commit")
    from brax.training.acme import running_statistics

    if getattr(running_statistics.update, _MARK, False):
        out.append("normalizer_until_count")
    return out


@contextlib.contextmanager
def pmap_without_recompile() -> Iterator[None]:
    """Use the classic pmap while inside, when jax has the switch and its own ``device_put_replicated``."""
    native = not getattr(_device_put_replicated_fn(), _MARK, False)
    try:
        old = jax.config.jax_pmap_shmap_merge if native else None
    except AttributeError:
        old = None
    if old is None or old is False:
        yield
        return
    _set_shmap_merge(False)
    try:
        yield
    finally:
        _set_shmap_merge(old)


def _set_shmap_merge(value: bool) -> None:
    with warnings.catch_warnings():  # the switch is deprecated in jax 0.9 (and gone in 0.10)
        warnings.simplefilter("ignore", DeprecationWarning)
        jax.config.update("jax_pmap_shmap_merge", value)
