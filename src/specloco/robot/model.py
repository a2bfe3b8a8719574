"""Load the Barkour vB model (ours, or MuJoCo Menagerie's) and describe it.

``load_model()`` returns specloco's own MJCF. ``load_model(path)`` also accepts Menagerie's
``scene_mjx.xml`` (or ``barkour_vb_mjx.xml``): names are checked, and the actuation and timing are
overridden to the env's (kp 35 position servos, joint damping 0.5239, armature 0.011, dt 0.004), so
both files give the same dynamics up to geometry. Mesh files that are missing on disk are dropped
together with the geoms that use them (they are visual only in that model), with a warning.
"""

from __future__ import annotations

import hashlib
import warnings
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from specloco.errors import SpeclocoError
from specloco.robot import constants as C


class RobotModelError(SpeclocoError):
    """A model file is missing, does not compile, or lacks a name the env needs."""


def default_model_path() -> Path:
    """Path of specloco's bundled ``barkour_vb.xml``."""
    return C.MODEL_PATH


def _drop_missing_meshes(spec: mujoco.MjSpec, path: Path) -> int:
    """Delete mesh assets whose files do not exist, and the geoms using them. Returns the count."""
    base = Path(spec.modelfiledir or path.parent)
    meshdir = base / (spec.meshdir or "")
    missing = set()
    for mesh in list(spec.meshes):
        if not mesh.file:
            continue
        f = Path(mesh.file)
        candidates = [f] if f.is_absolute() else [meshdir / f, base / f]
        if not any(c.exists() for c in candidates):
            missing.add(mesh.name)
    if not missing:
        return 0
    for geom in list(spec.geoms):
        if geom.type == mujoco.mjtGeom.mjGEOM_MESH and geom.meshname in missing:
            spec.delete(geom)
    for mesh in list(spec.meshes):
        if mesh.name in missing:
            spec.delete(mesh)
    return len(missing)


def _require_names(m: mujoco.MjModel, path: Path) -> None:
    def need(objtype: mujoco.mjtObj, names: tuple[str, ...], what: str) -> None:
        absent = [n for n in names if mujoco.mj_name2id(m, objtype, n) < 0]
        if absent:
            raise RobotModelError(f"{path}: the model has no {what} named {', '.join(absent)}")

    need(mujoco.mjtObj.mjOBJ_JOINT, C.JOINT_NAMES, "joint")
    need(mujoco.mjtObj.mjOBJ_GEOM, C.FOOT_GEOMS, "foot geom")
    need(mujoco.mjtObj.mjOBJ_SITE, C.FOOT_SITES, "foot site")
    need(mujoco.mjtObj.mjOBJ_BODY, (C.TORSO_BODY,), "body")
    if m.nu != 12 or m.nq != 19 or m.nv != 18:
        raise RobotModelError(f"{path}: expected nq=19, nv=18, nu=12, got nq={m.nq}, nv={m.nv}, nu={m.nu}")
    order = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, m.actuator_trnid[i, 0]) for i in range(m.nu)]
    if tuple(order) != C.JOINT_NAMES:
        raise RobotModelError(f"{path}: actuators drive joints in order {order}, expected {list(C.JOINT_NAMES)}")


def _adapt(m: mujoco.MjModel) -> None:
    """Set actuation and timing to the env's values (in place)."""
    m.actuator_gainprm[:, :] = 0.0
    m.actuator_gainprm[:, 0] = C.KP
    m.actuator_biasprm[:, :] = 0.0
    m.actuator_biasprm[:, 1] = -C.KP
    m.actuator_gaintype[:] = mujoco.mjtGain.mjGAIN_FIXED
    m.actuator_biastype[:] = mujoco.mjtBias.mjBIAS_AFFINE
    m.actuator_forcerange[:] = [-C.TORQUE_LIMIT, C.TORQUE_LIMIT]
    m.actuator_forcelimited[:] = 1
    m.dof_damping[6:] = C.KD
    m.dof_armature[6:] = C.ARMATURE
    m.opt.timestep = C.SIM_DT


def _add_home_key(spec: mujoco.MjSpec) -> None:
    if any(k.name == C.HOME_KEY for k in spec.keys):
        return
    key = spec.add_key()
    key.name = C.HOME_KEY
    key.qpos = C.HOME_QPOS.tolist()
    key.ctrl = C.HOME_CTRL.tolist()


def load_model(model_path: str | Path | None = None) -> mujoco.MjModel:
    """Load the Barkour vB model.

    Args:
      model_path: ``None`` for specloco's bundled model; otherwise an MJCF file, e.g. Menagerie's
        ``scene_mjx.xml``. A foreign file is adapted: actuators, damping, armature and timestep are set
        to specloco's values, a ``home`` keyframe is added if absent, missing meshes are dropped.

    Returns:
      The compiled ``mujoco.MjModel`` (nq 19, nv 18, nu 12).

    Raises:
      RobotModelError: the file is missing, does not compile or lacks a required name.
    """
    if model_path is None:
        path = C.MODEL_PATH
        return mujoco.MjModel.from_xml_path(str(path))
    path = Path(model_path)
    if not path.is_file():
        raise RobotModelError(f"model file not found: {path}")
    try:
        spec = mujoco.MjSpec.from_file(str(path))
        dropped = _drop_missing_meshes(spec, path)
        if dropped:
            warnings.warn(f"{path}: {dropped} mesh file(s) not found; their (visual) geoms were dropped", stacklevel=2)
        _add_home_key(spec)
        m = spec.compile()
    except (ValueError, mujoco.FatalError) as err:
        raise RobotModelError(f"{path}: MuJoCo could not load the model: {err}") from err
    _require_names(m, path)
    if mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, C.FLOOR_GEOM) < 0:
        raise RobotModelError(f"{path}: no geom named {C.FLOOR_GEOM!r}; pass the scene file (scene_mjx.xml)")
    _adapt(m)
    return m


def home_key_id(m: mujoco.MjModel) -> int:
    kid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_KEY, C.HOME_KEY)
    if kid < 0:
        raise RobotModelError("the model has no 'home' keyframe")
    return kid


def _ids(m: mujoco.MjModel, objtype: mujoco.mjtObj, names: tuple[str, ...]) -> np.ndarray:
    return np.array([mujoco.mj_name2id(m, objtype, n) for n in names], dtype=np.int32)


def foot_geom_ids(m: mujoco.MjModel) -> np.ndarray:
    """(4,) geom ids of the foot spheres, in ``FEET`` order (FL, FR, HL, HR)."""
    return _ids(m, mujoco.mjtObj.mjOBJ_GEOM, C.FOOT_GEOMS)


def foot_site_ids(m: mujoco.MjModel) -> np.ndarray:
    """(4,) site ids of the feet, in ``FEET`` order (FL, FR, HL, HR)."""
    return _ids(m, mujoco.mjtObj.mjOBJ_SITE, C.FOOT_SITES)


def leg_length(m: mujoco.MjModel, knee: float | None = None) -> float:
    """Mean hip-anchor-to-foot distance over the 4 legs in the home pose (knee angle overridable)."""
    d = mujoco.MjData(m)
    d.qpos[:] = m.key_qpos[home_key_id(m)]
    if knee is not None:
        d.qpos[7 + 2 :: 3] = knee
    mujoco.mj_kinematics(m, d)
    out = []
    for leg, site in zip(("front_left", "front_right", "hind_left", "hind_right"), C.FOOT_SITES):
        jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, f"hip_{leg}")
        out.append(np.linalg.norm(d.site(site).xpos - d.xanchor[jid]))
    return float(np.mean(out))


def model_hash(m: mujoco.MjModel) -> str:
    """Short SHA-256 over the arrays that define the dynamics (masses, geometry, gains, limits, dt)."""
    h = hashlib.sha256()
    for arr in (
        m.body_mass, m.body_inertia, m.body_pos, m.body_quat, m.body_ipos, m.body_iquat, m.jnt_range,
        m.jnt_axis, m.dof_damping, m.dof_armature, m.actuator_gainprm, m.actuator_biasprm,
        m.actuator_forcerange, m.actuator_ctrlrange, m.geom_size[m.geom_contype + m.geom_conaffinity > 0],
        m.geom_friction[m.geom_contype + m.geom_conaffinity > 0], np.array([m.opt.timestep]),
    ):
        h.update(np.ascontiguousarray(arr, dtype=np.float64).tobytes())
    return h.hexdigest()[:16]


def model_info(m: mujoco.MjModel, ctrl_dt: float = C.CTRL_DT) -> dict[str, Any]:
    """A JSON-ready description of a loaded model (what ``specloco env info`` prints)."""
    feet = foot_geom_ids(m)
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, home_key_id(m))
    mujoco.mj_kinematics(m, d)
    tid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, C.TORSO_BODY)
    joints = []
    for i, name in enumerate(C.JOINT_NAMES):
        jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)
        joints.append({"name": name, "range": [float(v) for v in m.jnt_range[jid]],
                       "ctrlrange": [float(v) for v in m.actuator_ctrlrange[i]]})
    return {
        "model_hash": model_hash(m),
        "total_mass_kg": float(m.body_mass.sum()),
        "nq": int(m.nq), "nv": int(m.nv), "nu": int(m.nu),
        "joints": joints,
        "actuator_kp": [float(v) for v in m.actuator_gainprm[:, 0]],
        "actuator_bias": [[float(v) for v in row[:3]] for row in m.actuator_biasprm],
        "actuator_forcerange": [[float(v) for v in row] for row in m.actuator_forcerange],
        "joint_damping": [float(v) for v in m.dof_damping[6:]],
        "joint_armature": [float(v) for v in m.dof_armature[6:]],
        "foot_radius_m": float(m.geom_size[feet[0], 0]),
        "foot_friction": [float(v) for v in m.geom_friction[feet[0]]],
        "sim_dt_s": float(m.opt.timestep),
        "ctrl_dt_s": float(ctrl_dt),
        "home_torso_height_m": float(d.xpos[tid, 2]),
        "leg_length_home_m": leg_length(m),
        "leg_length_max_m": leg_length(m, knee=float(m.jnt_range[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "knee_front_left"), 1])),
    }
