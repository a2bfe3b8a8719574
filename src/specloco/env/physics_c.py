"""The joystick env's ``mujoco_c`` physics backend: MuJoCo C steps the batch, called from jitted code.

With ``physics: mujoco_c`` (:class:`~specloco.env.config.EnvConfig`) the env's physics step (all
substeps of one control step) does not run MJX: :func:`physics_step` hands the batch's state to
:class:`CPhysics` through ``jax.pure_callback`` (``vmap_method="expand_dims"``, so brax's vmapped
env and the rollout engine send the whole batch in one call), which sets it on a pool of
``mujoco.MjData`` and steps them with ``mujoco.mj_step`` on threads (MuJoCo releases the GIL while it
steps). Everything else of the env (signals, observations, termination, rewards, resets, domain
randomisation's sampling) stays the same JAX code.

The state an env carries is a :class:`CData` instead of an ``mjx.Data``: the fields of ``mjx.Data``
the env reads, with the same names and shapes, so the env's code reads either backend alike:

* ``qpos`` (nq,), ``qvel`` (nv,), ``ctrl`` (nu,), ``qacc_warmstart`` (nv,): the state carried from
  one control step to the next (the solver runs one iteration, so the warm start shapes the result
  and must travel with each env, as MJX's does);
* ``site_xpos`` (nsite, 3), ``cvel`` (nbody, 6), ``subtree_com`` (nbody, 3), ``actuator_force`` (nu,):
  from the last substep's forward pass (as ``mjx.step`` leaves them);
* ``_impl``: the contacts of the last substep as :class:`ContactRecord`, one row per contact
  holding its normal force (the layout :func:`specloco.env.signals.foot_normal_force` reads from
  MJX's backend data), so the same code assigns each contact to its foot.

Domain randomisation: the model fields :mod:`specloco.env.randomize` swaps per env
(:data:`RANDOMIZED_FIELDS`) are passed to the callback from ``env.sys`` and set on the worker's
``MjModel`` before each env is stepped; any other field of ``env.sys`` is the loaded model's.

The C state is float64; what comes back is float32 (as MJX's), so each control step starts from the
float32 rounding of the last one's state.

Only on the CPU backend with one local device: the callback runs on the host, and a pool serves one
caller at a time (:func:`check_platform`).
"""

from __future__ import annotations

import copy
import os
import threading
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import Any

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
from flax import struct

from specloco.env import EnvConfigError, PhysicsBackendError

RANDOMIZED_FIELDS = ("geom_friction", "actuator_gainprm", "actuator_biasprm")
"""The ``env.sys`` fields the callback passes per env and sets on the MjModel it steps."""

STATE_FIELDS = ("qpos", "qvel", "ctrl", "qacc_warmstart")
DERIVED_FIELDS = ("site_xpos", "cvel", "subtree_com", "actuator_force")


# ------------------------------------------------------------------------------------------------
# configuration and the state an env carries


@dataclass(frozen=True)
class CPhysicsConfig:
    """How :class:`CPhysics` steps.

    Attributes:
      n_substeps: ``mj_step`` calls per control step (``ctrl_dt / sim_dt``; 0: ``mj_forward`` only).
      threads: worker threads (0: the cores this process may use).
      max_contacts: contact rows returned per env (the model's foot spheres touch the floor at one
        point each, so at most 4 are used; contacts beyond this many would be dropped).
    """

    n_substeps: int = 5
    threads: int = 0
    max_contacts: int = 8

    def __post_init__(self):
        if self.n_substeps < 0 or self.threads < 0 or self.max_contacts < 1:
            raise EnvConfigError(f"CPhysicsConfig needs n_substeps >= 0, threads >= 0 and max_contacts >= 1, got "
                                 f"{self.n_substeps}, {self.threads} and {self.max_contacts}")

    @property
    def num_threads(self) -> int:
        if self.threads:
            return self.threads
        try:
            return max(1, len(os.sched_getaffinity(0)))
        except AttributeError:  # no affinity on this OS
            return max(1, os.cpu_count() or 1)


@struct.dataclass
class ContactView:
    """Per env (K = ``max_contacts``): ``pos`` (K, 3) contact points, ``dist`` (K,) zeros (the
    penetration depth is not carried; only its shape is read), ``dim`` (K,) int32 rows per contact
    (always 1 here), ``efc_address`` (K,) int32 row of each contact in ``efc_force`` (-1: no contact in
    this row)."""

    pos: jax.Array
    dist: jax.Array
    dim: jax.Array
    efc_address: jax.Array


@struct.dataclass
class ContactRecord:
    """The last substep's contacts: ``contact`` (:class:`ContactView`), ``efc_force`` (K,) the normal
    force (N) of each row's contact, ``efc_type`` (K,) int32 (pyramidal: the normal force is the row)."""

    contact: ContactView
    efc_force: jax.Array
    efc_type: jax.Array


@struct.dataclass
class CData:
    """An env's physics state under ``mujoco_c`` (unbatched shapes; a leading batch axis when batched).

    Attributes:
      qpos: (nq,). qvel: (nv,). ctrl: (nu,). qacc_warmstart: (nv,).
      site_xpos: (nsite, 3). cvel: (nbody, 6). subtree_com: (nbody, 3). actuator_force: (nu,).
      _impl: :class:`ContactRecord`.
    """

    qpos: jax.Array
    qvel: jax.Array
    ctrl: jax.Array
    qacc_warmstart: jax.Array
    site_xpos: jax.Array
    cvel: jax.Array
    subtree_com: jax.Array
    actuator_force: jax.Array
    _impl: ContactRecord


def check_platform() -> None:
    """Raise :class:`PhysicsBackendError` unless JAX runs on the CPU with one local device."""
    platform = jax.default_backend()
    if platform != "cpu":
        raise PhysicsBackendError(
            f"physics=mujoco_c steps MuJoCo C on the host and needs JAX's CPU backend, but JAX runs on "
            f"{platform!r}; use physics=mjx on a {platform} (or set JAX_PLATFORMS=cpu)")
    n = jax.local_device_count()
    if n > 1:
        raise PhysicsBackendError(
            f"physics=mujoco_c supports one local device, but JAX has {n} (a pmap over them would call one "
            "MuJoCo pool from several devices at once); use physics=mjx, or one CPU device")


# ------------------------------------------------------------------------------------------------
# the stepping


class CPhysics:
    """A pool of ``MjData`` (one per thread, each with its own ``MjModel`` copy) stepping batches.

    Args:
      model: the env's ``mujoco.MjModel`` (its timestep and disable flags as the env set them).
      config: :class:`CPhysicsConfig`.
    """

    def __init__(self, model: mujoco.MjModel, config: CPhysicsConfig | None = None):
        self.config = config or CPhysicsConfig()
        self.model = model
        n = self.config.num_threads
        self._models = [copy.copy(model) for _ in range(n)]  # independent copies
        self._datas = [mujoco.MjData(m) for m in self._models]
        self._pool = ThreadPoolExecutor(n - 1, thread_name_prefix="specloco-mjc") if n > 1 else None
        self._lock = threading.Lock()
        m = model
        self._shapes = {"qpos": (m.nq,), "qvel": (m.nv,), "ctrl": (m.nu,), "qacc_warmstart": (m.nv,),
                        "site_xpos": (m.nsite, 3), "cvel": (m.nbody, 6), "subtree_com": (m.nbody, 3),
                        "actuator_force": (m.nu,)}
        self._param_shapes = {f: getattr(m, f).shape for f in RANDOMIZED_FIELDS}

    @property
    def num_threads(self) -> int:
        return len(self._datas)

    def step(self, state: dict[str, np.ndarray], params: dict[str, np.ndarray] | None = None,
             n_substeps: int | None = None) -> dict[str, np.ndarray]:
        """Step a batch on the host (NumPy in, NumPy out).

        Args:
          state: ``qpos`` (B, nq), ``qvel`` (B, nv), ``ctrl`` (B, nu), ``qacc_warmstart`` (B, nv); a
            leading axis of 1 is broadcast to B.
          params: :data:`RANDOMIZED_FIELDS` -> (B or 1, *field shape) per env model values (None: the
            model's own).
          n_substeps: ``mj_step`` calls (default: the config's; 0: ``mj_forward`` only).

        Returns:
          dict of float32 arrays: the state fields after the step, :data:`DERIVED_FIELDS` of the last
          substep, and ``contact_pos`` (B, K, 3), ``contact_force`` (B, K) normal forces (N) and
          ``contact_valid`` (B, K) bool of its contacts.
        """
        nsub = self.config.n_substeps if n_substeps is None else int(n_substeps)
        ins = {f: _rows(state[f], self._shapes[f]) for f in STATE_FIELDS}
        par = None if params is None else {f: _rows(params[f], self._param_shapes[f]) for f in RANDOMIZED_FIELDS}
        b = max(a.shape[0] for a in (*ins.values(), *(par or {}).values()))
        for f, a in (*ins.items(), *(par or {}).items()):
            if a.shape[0] not in (1, b):
                raise EnvConfigError(f"mujoco_c physics: {f} has {a.shape[0]} rows, the batch {b}")
        k = self.config.max_contacts
        # one state row per env in mj_setState's layout (qpos, qvel, warm start, ctrl)
        state_in = np.ascontiguousarray(np.concatenate(
            [np.broadcast_to(ins[f], (b, *self._shapes[f])) for f in _STATE_ORDER], axis=1))
        state_out = np.empty_like(state_in)
        out = {f: np.empty((b, *self._shapes[f]), np.float32) for f in DERIVED_FIELDS}
        out["contact_pos"] = np.zeros((b, k, 3), np.float32)
        out["contact_force"] = np.zeros((b, k), np.float32)
        adr = np.full((b, k), -1, np.int32)
        n = min(self.num_threads, b)
        bounds = np.linspace(0, b, n + 1).astype(int)
        with self._lock:
            futures = [self._pool.submit(self._work, i, bounds[i], bounds[i + 1], state_in, par, state_out, out, adr,
                                         nsub) for i in range(1, n)] if n > 1 else []
            self._work(0, bounds[0], bounds[1], state_in, par, state_out, out, adr, nsub)
            for fut in futures:
                fut.result()
        at = 0
        for f in _STATE_ORDER:
            width = int(np.prod(self._shapes[f]))
            out[f] = state_out[:, at:at + width].astype(np.float32)
            at += width
        out["contact_valid"] = adr >= 0
        return out

    def _work(self, w: int, lo: int, hi: int, state_in, par, state_out, out, adr, nsub: int) -> None:
        """Step envs ``lo:hi`` on worker ``w``'s model and data, writing rows ``lo:hi`` of the outputs."""
        m, d = self._models[w], self._datas[w]
        per_env = []  # the fields that differ per env; the others are set once
        for f in RANDOMIZED_FIELDS:
            if par is None:
                getattr(m, f)[:] = getattr(self.model, f)
            elif par[f].shape[0] == 1:
                getattr(m, f)[:] = par[f][0]
            else:
                per_env.append((getattr(m, f), par[f]))
        o_site, o_cvel, o_com, o_act = out["site_xpos"], out["cvel"], out["subtree_com"], out["actuator_force"]
        c_pos, c_force = out["contact_pos"], out["contact_force"]
        k = c_force.shape[1]
        buf = np.zeros(6)
        spec = _STATE_SPEC
        set_state, get_state, step, forward, contact_force = (
            mujoco.mj_setState, mujoco.mj_getState, mujoco.mj_step, mujoco.mj_forward, mujoco.mj_contactForce)
        for i in range(lo, hi):
            for dst, src in per_env:
                dst[:] = src[i]
            set_state(m, d, state_in[i], spec)
            if nsub:
                step(m, d, nsub)
            else:
                forward(m, d)
            get_state(m, d, state_out[i], spec)
            o_site[i] = d.site_xpos
            o_cvel[i] = d.cvel
            o_com[i] = d.subtree_com
            o_act[i] = d.actuator_force
            r = min(d.ncon, k)  # more contacts than rows: the first k are kept
            if r:
                con = d.contact
                c_pos[i, :r] = con.pos[:r]
                adr[i, :r] = con.efc_address[:r]
                for j in range(r):
                    contact_force(m, d, j, buf)
                    c_force[i, j] = buf[0]


_STATE_ORDER = ("qpos", "qvel", "qacc_warmstart", "ctrl")
_STATE_SPEC = int(mujoco.mjtState.mjSTATE_QPOS | mujoco.mjtState.mjSTATE_QVEL | mujoco.mjtState.mjSTATE_WARMSTART
                  | mujoco.mjtState.mjSTATE_CTRL)
"""What mj_setState / mj_getState carry, in their order (mjtState's bit order)."""


def _rows(x, shape: tuple[int, ...]) -> np.ndarray:
    """``x`` as (B or 1, *shape) float64 (a missing batch axis becomes 1)."""
    a = np.asarray(x, np.float64)
    if a.shape == shape:
        a = a[None]
    if a.ndim != len(shape) + 1 or a.shape[1:] != shape:
        raise EnvConfigError(f"mujoco_c physics expected (B, {', '.join(map(str, shape))}), got {a.shape}")
    return a


# ------------------------------------------------------------------------------------------------
# the JAX side


def init_data(physics: CPhysics, sys: Any, qpos: jax.Array, qvel: jax.Array, ctrl: jax.Array) -> CData:
    """The :class:`CData` of a state after ``mj_forward`` (an episode's first state), from jitted code.

    Args:
      physics: the env's pool. sys: the env's ``mjx.Model`` (its :data:`RANDOMIZED_FIELDS` are used).
      qpos: (nq,). qvel: (nv,). ctrl: (nu,).
    """
    m = physics.model
    state = {"qpos": qpos, "qvel": qvel, "ctrl": ctrl, "qacc_warmstart": jnp.zeros(m.nv, jnp.float32)}
    return _call(physics, state, sys, 0)


def physics_step(physics: CPhysics, sys: Any, data: CData, ctrl: jax.Array) -> CData:
    """Hold ``ctrl`` (nu,) for ``physics.config.n_substeps`` MuJoCo C steps from ``data`` (jittable, vmappable)."""
    state = {"qpos": data.qpos, "qvel": data.qvel, "ctrl": ctrl, "qacc_warmstart": data.qacc_warmstart}
    return _call(physics, state, sys, physics.config.n_substeps)


def _call(physics: CPhysics, state: dict[str, jax.Array], sys: Any, n_substeps: int) -> CData:
    params = {f: jnp.asarray(getattr(sys, f), jnp.float32) for f in RANDOMIZED_FIELDS}
    k = physics.config.max_contacts
    shapes = dict(physics._shapes)
    shapes.update(contact_pos=(k, 3), contact_force=(k,), contact_valid=(k,))
    result = {f: jax.ShapeDtypeStruct(s, jnp.bool_ if f == "contact_valid" else jnp.float32) for f, s in shapes.items()}
    core = {**{f: len(physics._shapes[f]) for f in STATE_FIELDS},
            **{f: len(physics._param_shapes[f]) for f in RANDOMIZED_FIELDS}}

    def host(state, params):
        # vmap_method="expand_dims": batched inputs carry the vmapped axes in front, unbatched ones
        # axes of 1; the pool gets one batch axis (B or 1 rows per input) and the result gets the axes back.
        lead = np.broadcast_shapes(*(np.shape(v)[: np.ndim(v) - core[f]] for f, v in (*state.items(), *params.items())))
        st = {f: _flat(v, lead, physics._shapes[f]) for f, v in state.items()}
        pa = {f: _flat(v, lead, physics._param_shapes[f]) for f, v in params.items()}
        out = physics.step(st, pa, n_substeps)
        return {f: np.reshape(v, (*lead, *shapes[f])) for f, v in out.items()}

    out = jax.pure_callback(host, result, state, params, vmap_method="expand_dims")
    b_dims = out["contact_force"].shape[:-1]
    rows = jnp.broadcast_to(jnp.arange(k, dtype=jnp.int32), (*b_dims, k))
    record = ContactRecord(
        contact=ContactView(pos=out["contact_pos"], dist=jnp.zeros_like(out["contact_force"]), dim=jnp.ones_like(rows),
                            efc_address=jnp.where(out["contact_valid"], rows, -1)),
        efc_force=out["contact_force"],
        efc_type=jnp.full_like(rows, int(mujoco.mjtConstraint.mjCNSTR_CONTACT_PYRAMIDAL)))
    return CData(**{f: out[f] for f in (*STATE_FIELDS, *DERIVED_FIELDS)}, _impl=record)


def _flat(x, lead: tuple[int, ...], shape: tuple[int, ...]) -> np.ndarray:
    """``x`` (batch axes, each ``lead``'s size or 1, then ``shape``) as (1 or prod(lead), *shape)."""
    a = np.asarray(x)
    own = a.shape[: a.ndim - len(shape)]
    if int(np.prod(own, dtype=np.int64)) == 1:
        return a.reshape(1, *shape)
    if own == tuple(lead):
        return a.reshape(-1, *shape)
    a = np.reshape(a, (*[1] * (len(lead) - len(own)), *a.shape))
    return np.broadcast_to(a, (*lead, *shape)).reshape(-1, *shape)
