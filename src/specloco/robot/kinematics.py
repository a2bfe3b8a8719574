"""Leg kinematics of the Barkour vB in the torso frame: forward, inverse and the leg Jacobian.

Pure JAX (jit/vmap-able). Each leg is an abduction joint, then a planar hip/knee two-link in the leg
plane, which sits ``LATERAL`` outwards of the abduction axis. Angles are (abduction, hip, knee) per leg
in ``LEGS`` order (front_left, hind_left, front_right, hind_right); positions are foot centres in
metres. The geometry was measured on specloco's ``barkour_vb.xml`` (tests/experts check the forward
kinematics against MuJoCo's foot sites).
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np

from specloco.robot import constants as C

ABD_ANCHOR: np.ndarray = np.array(
    [
        [0.171671, 0.0892493, -0.0000098],
        [-0.171829, 0.0892493, -0.0000098],
        [0.171671, -0.0907507, -0.0000098],
        [-0.171829, -0.0907507, -0.0000098],
    ]
)
"""(4, 3) abduction-axis anchor of each leg in the torso frame, m."""
HIP_X: np.ndarray = np.array([0.065, -0.065, 0.065, -0.0648])
"""(4,) hip-axis point along x from the abduction anchor (front legs ahead, hind legs behind), m."""
LATERAL: np.ndarray = np.array([0.03085 + 0.069575, 0.03085 + 0.069925, 0.03085 + 0.069575, 0.03085 + 0.069575])
"""(4,) outward offset of the leg plane from the abduction anchor, m."""
SIDE: np.ndarray = np.array([1.0, 1.0, -1.0, -1.0])
"""(4,) +1 for left legs, -1 for right legs."""
SHANK_VEC: np.ndarray = np.array([0.21425, -0.0779806])
"""Knee axis to foot centre in the thigh's sagittal frame at knee = hip = 0 (x forward, z up), m."""
_SHANK = float(np.hypot(*SHANK_VEC))
_SHANK_ANGLE0 = float(np.arctan2(SHANK_VEC[1], SHANK_VEC[0]))


def _rot2(theta, x, z):
    c, s = jnp.cos(theta), jnp.sin(theta)
    return x * c - z * s, x * s + z * c


def leg_fk(q: jax.Array) -> jax.Array:
    """Foot centres relative to the abduction anchors, in the torso frame.

    Args:
        q: (4, 3) joint angles (abduction, hip, knee) per leg in ``C.LEGS`` order.

    Returns:
        (4, 3) foot positions, m.
    """
    qa, qh, qk = q[:, 0], q[:, 1], q[:, 2]
    tx, tz = _rot2(qh, -C.THIGH_LENGTH, 0.0)
    sx, sz = _rot2(qh - qk, SHANK_VEC[0], SHANK_VEC[1])
    x = HIP_X + tx + sx
    z = tz + sz
    y_loc = jnp.asarray(LATERAL) + 0.0 * z
    y2 = y_loc * jnp.cos(qa) + z * jnp.sin(qa)
    z2 = -y_loc * jnp.sin(qa) + z * jnp.cos(qa)
    return jnp.stack([x, SIDE * y2, z2], axis=-1)


def foot_positions_body(q: jax.Array) -> jax.Array:
    """(4, 3) foot centres in the torso frame for joint angles ``q`` (4, 3)."""
    return leg_fk(q) + ABD_ANCHOR


def leg_ik(p: jax.Array) -> jax.Array:
    """Analytic inverse of :func:`leg_fk` (unreachable targets are pulled onto the workspace).

    Args:
        p: (4, 3) desired foot positions relative to the abduction anchors, torso frame.

    Returns:
        (4, 3) joint angles (abduction, hip, knee).
    """
    x, y, z = p[:, 0], p[:, 1], p[:, 2]
    y_loc = SIDE * y
    d = jnp.asarray(LATERAL)
    r2 = y_loc**2 + z**2
    zs = -jnp.sqrt(jnp.maximum(r2 - d**2, 1e-6))
    qa = jnp.arctan2(zs, d) - jnp.arctan2(z, y_loc)
    qa = jnp.arctan2(jnp.sin(qa), jnp.cos(qa))
    xs = x - HIP_X
    l1, l2 = C.THIGH_LENGTH, _SHANK
    length2 = jnp.clip(xs**2 + zs**2, (l2 - l1 + 1e-3) ** 2, (l1 + l2 - 1e-3) ** 2)
    cos_k = jnp.clip((l1**2 + l2**2 - length2) / (2 * l1 * l2), -1.0, 1.0)
    qk = _SHANK_ANGLE0 + jnp.arccos(cos_k)
    vx = -l1 + l2 * jnp.cos(_SHANK_ANGLE0 - qk)
    vz = l2 * jnp.sin(_SHANK_ANGLE0 - qk)
    qh = jnp.arctan2(zs, xs) - jnp.arctan2(vz, vx)
    qh = jnp.arctan2(jnp.sin(qh), jnp.cos(qh))
    return jnp.stack([qa, qh, qk], axis=-1)


def leg_jacobians(q: jax.Array) -> jax.Array:
    """(4, 3, 3) d foot / d (abduction, hip, knee) per leg, torso frame, at joint angles ``q`` (4, 3)."""

    def one(qi, hx, lat, side):
        def fk(qq):
            tx, tz = _rot2(qq[1], -C.THIGH_LENGTH, 0.0)
            sx, sz = _rot2(qq[1] - qq[2], SHANK_VEC[0], SHANK_VEC[1])
            zz = tz + sz
            y2 = lat * jnp.cos(qq[0]) + zz * jnp.sin(qq[0])
            z2 = -lat * jnp.sin(qq[0]) + zz * jnp.cos(qq[0])
            return jnp.stack([hx + tx + sx, side * y2, z2])

        return jax.jacfwd(fk)(qi)

    return jax.vmap(one)(q, jnp.asarray(HIP_X), jnp.asarray(LATERAL), jnp.asarray(SIDE))
