"""Checkpoints and the policy file of a run directory.

A checkpoint is ``checkpoints/<step:012d>/`` with

* ``params/``: the orbax PyTree of brax's ``(normalizer, policy, value)`` parameter tuple (the layout
  brax's own ``ppo.checkpoint`` writes, so :func:`brax.training.checkpoint.load` reads it too);
* ``meta.json``: the global env step, segment, reason (``eval`` / ``final`` / ``interrupt``), time and
  the network description. It is written last (atomically), so a checkpoint without it is incomplete
  and is ignored.

The folder names and the listing of checkpoints are :mod:`specloco.train.rundir`'s. The policy file
``policy.msgpack`` holds the normaliser and policy parameters plus the same meta in one
msgpack document, written atomically; :func:`specloco.train.policy.load_policy` reads it.

Brax's ``ppo.train`` does not expose its optimiser state, so checkpoints hold parameters, the
observation normaliser and the step counter; a resumed run starts with fresh Adam moments (as the
paper's code did at every curriculum stage).
"""

from __future__ import annotations

import json
import os
import shutil
import sys
import tempfile
import time
import uuid
from collections.abc import Callable
from pathlib import Path
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from specloco.versions import import_mjx_quietly

import_mjx_quietly()  # brax imports mujoco.mjx, whose absent-Warp notices would land on stdout (--json outputs)

from brax.training import checkpoint as brax_checkpoint  # noqa: E402
from flax import serialization  # noqa: E402
from flax.training import orbax_utils
from orbax import checkpoint as ocp

from specloco._io import (
    DiskFullError, atomic_write_bytes, atomic_write_text, default_mode, fault_point, is_disk_full, seal, sha256_tree,
)
from specloco.train.config import RunDirError
from specloco.train.rundir import (  # noqa: F401  (list_checkpoints, latest_checkpoint re-exported)
    CHECKPOINT_META, CHECKPOINT_PARAMS, Checkpoint, CheckpointError, checkpoint_path, latest_checkpoint,
    list_checkpoints, read_json, scan_checkpoints,
)

POLICY_FORMAT = "specloco-policy"
FORMAT_VERSION = 1


def write_json(path: Path, obj: Any) -> None:
    """Write a run's JSON document (``run.json``, a checkpoint's ``meta.json``) atomically, with its
    SHA-256 (``self_sha256``, :func:`specloco._io.seal`), which :func:`specloco.train.rundir.read_json` checks."""
    doc = seal(json.loads(json.dumps(obj, default=_json_default)))
    atomic_write_text(path, json.dumps(doc, indent=2, sort_keys=False) + "\n")


def _json_default(o: Any) -> Any:
    if isinstance(o, (np.generic,)):
        return o.item()
    if isinstance(o, (np.ndarray, jax.Array)):
        return np.asarray(o).tolist()
    if isinstance(o, (tuple, set)):
        return list(o)
    if isinstance(o, Path):
        return str(o)
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


def to_host(params: Any) -> Any:
    """Parameters as numpy arrays (scalars included), detached from devices."""
    return jax.tree_util.tree_map(lambda x: np.asarray(x), params)


def _plain_host(params: Any) -> Any:
    """(normalizer, policy, value) with the normaliser state as nested dicts of numpy arrays: the
    layout orbax writes for it anyway (brax's loader rebuilds the state from it), without the
    state's ``UInt64`` count, which wraps numpy arrays back into jax arrays — arrays orbax refuses
    to write in a multi-process run."""
    from flax import serialization

    norm, *rest = params
    plain = jax.tree_util.tree_map(np.asarray, serialization.to_state_dict(norm))
    return (plain, *to_host(tuple(rest)))


def to_device(params: Any) -> Any:
    """Parameters as strongly typed jax arrays (brax compiles once for these; Python floats would be weak)."""
    def f(x):
        a = jnp.asarray(x)
        return a.astype(a.dtype)

    return jax.tree_util.tree_map(f, params)


# ------------------------------------------------------------------------------------------------
# checkpoints


def _this_process_checkpointer() -> ocp.Checkpointer:
    """An orbax checkpointer that writes from this process alone. orbax's default waits at a barrier
    for every process of a multi-process run, but only process 0 writes the run directory (see
    specloco.train.distributed), so the others would never arrive."""
    me = jax.process_index()
    options = ocp.options.MultiprocessingOptions(primary_host=me, active_processes={me})
    return ocp.Checkpointer(ocp.PyTreeCheckpointHandler(multiprocessing_options=options), multiprocessing_options=options)


def save_checkpoint(run_dir: Path, step: int, params: Any, meta: dict[str, Any]) -> Checkpoint:
    """Write ``params`` (brax's (normalizer, policy, value)) at global env step ``step``.

    An existing checkpoint of the same step is replaced. ``meta`` gets ``step`` and ``time`` added.
    """
    folder = checkpoint_path(run_dir, step)
    root = folder.parent
    root.mkdir(parents=True, exist_ok=True)
    # Written into a fresh hidden folder and renamed into place, so an interrupted save (Ctrl-C while
    # orbax's writer threads run) never leaves a half checkpoint, nor collides with the next save.
    # orbax refuses relative paths ("Checkpoint path should be absolute"), and run dirs are often relative
    tmp = Path(tempfile.mkdtemp(dir=root.absolute(), prefix=f".{folder.name}.", suffix=".tmp"))
    try:
        os.chmod(tmp, default_mode(directory=True))
        host = _plain_host(params)
        _this_process_checkpointer().save(tmp / CHECKPOINT_PARAMS, host,
                                          save_args=orbax_utils.save_args_from_target(host))
        meta = {"format": "specloco-checkpoint", "version": FORMAT_VERSION, **meta, "step": int(step),
                "time": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
                "params_sha256": sha256_tree(tmp / CHECKPOINT_PARAMS)}  # orbax's files carry no checksum
        write_json(tmp / CHECKPOINT_META, meta)
        fault_point(folder, tmp)  # test-only pause (SPECLOCO_TEST_FAULT_PAUSE); nothing when unset
        old = None
        if folder.exists():
            old = root / f".{folder.name}.old-{uuid.uuid4().hex[:8]}"
            folder.rename(old)
        tmp.rename(folder)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
    except BaseException as err:
        shutil.rmtree(tmp, ignore_errors=True)  # the checkpoints already there are untouched
        if is_disk_full(err) and not isinstance(err, DiskFullError):  # orbax's writer says it in its own words
            raise DiskFullError(folder, err) from None
        raise
    return Checkpoint(folder, int(step), meta)


def load_checkpoint_params(ckpt: Checkpoint | Path) -> Any:
    """(normalizer, policy, value) parameters of a checkpoint (or of a ``params/`` folder), as numpy
    arrays, after checking them against the ``params_sha256`` of the checkpoint's ``meta.json`` (a
    checkpoint written before that hash existed loads unchecked).

    Raises:
      CheckpointError: the meta or the parameters are truncated, damaged or unreadable.
    """
    path = ckpt.params_path if isinstance(ckpt, Checkpoint) else Path(ckpt)
    folder = path.parent
    meta_path = folder / CHECKPOINT_META
    if meta_path.is_file():
        try:
            meta = read_json(meta_path)
        except RunDirError as err:
            raise CheckpointError(folder, str(err)) from None
        want = meta.get("params_sha256") if isinstance(meta, dict) else None
        if want is not None and path.is_dir() and sha256_tree(path) != want:
            raise CheckpointError(folder, f"the files of {path} do not match the params_sha256 of {meta_path} "
                                          "(changed or damaged after they were written)")
    try:
        params = brax_checkpoint.load(path.absolute())
    except Exception as err:  # orbax raises many kinds for a damaged folder
        raise CheckpointError(folder, f"cannot read {path}: {err}") from None
    return tuple(params)


def load_latest_intact(run_dir: Path, *, say: Callable[[str], None] | None = None) -> tuple[Checkpoint, Any]:
    """The newest checkpoint of ``run_dir`` that loads intact, and its parameters, for ``--resume``.

    A damaged newer checkpoint is said in the log (``say``, default stderr), set aside as
    ``checkpoints/.<step>.damaged-<id>`` (kept, but no longer listed), and the previous complete one is
    used: the run loses the steps after it, not the run.

    Raises:
      RunDirError: no checkpoint at all, or none intact.
    """
    say = say or (lambda text: print(text, file=sys.stderr))
    found, damaged = scan_checkpoints(run_dir)
    for ck in reversed(found):
        try:
            params = load_checkpoint_params(ck)
        except CheckpointError as err:
            damaged.append(err)
            continue
        for err in damaged:
            aside = err.folder.parent / f".{err.folder.name}.damaged-{uuid.uuid4().hex[:8]}"
            err.folder.rename(aside)
            say(f"warning: checkpoint {err.folder} is damaged ({err.problem}); set aside as {aside.name}")
        if damaged:
            say(f"resuming from the previous complete checkpoint {ck.path} (step {ck.step})")
        return ck, params
    if not damaged:
        latest_checkpoint(run_dir)  # raises its "no complete checkpoint" error
    raise RunDirError(f"{run_dir}: no intact checkpoint to resume from; every one is damaged: "
                      + "; ".join(str(e) for e in damaged))


# ------------------------------------------------------------------------------------------------
# policy file


def save_policy_file(path: Path, params: Any, meta: dict[str, Any]) -> Path:
    """Write the normaliser and policy parameters (``params[0]``, ``params[1]``) and ``meta`` atomically."""
    state = serialization.to_state_dict((to_host(params[0]), to_host(params[1])))
    doc = {"format": POLICY_FORMAT, "version": FORMAT_VERSION, "meta": json.loads(json.dumps(meta, default=_json_default)),
           "params": state}
    atomic_write_bytes(Path(path), serialization.msgpack_serialize(doc))
    return Path(path)


def read_policy_file(path: Path) -> tuple[dict[str, Any], dict[str, Any]]:
    """(meta, raw parameter state dict) of a policy file.

    Raises:
      RunDirError: unreadable or not a specloco policy file.
    """
    path = Path(path)
    try:
        doc = serialization.msgpack_restore(path.read_bytes())
    except OSError as err:
        raise RunDirError(f"cannot read policy file {path}: {err}") from None
    except Exception as err:
        raise RunDirError(f"{path} is not a policy file ({err})") from None
    if not isinstance(doc, dict) or doc.get("format") != POLICY_FORMAT:
        raise RunDirError(f"{path} is not a specloco policy file (format {doc.get('format') if isinstance(doc, dict) else None!r})")
    if doc.get("version") != FORMAT_VERSION:
        raise RunDirError(f"{path}: policy file version {doc.get('version')!r} is not supported (expected {FORMAT_VERSION})")
    return doc["meta"], doc["params"]
