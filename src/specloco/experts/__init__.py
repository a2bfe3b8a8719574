"""Experts without weights (scripted gait controller) and policy experts.

Public API of the scripted expert: :class:`ScriptedExpert` (``init`` / ``act``, pure JAX,
jit/vmap-able on raw ``qpos``/``qvel``), :func:`rollout_mujoco` and :func:`summarize` for MuJoCo C
rollouts and protocol metrics.
"""

from specloco.experts.scripted import (
    GAITS,
    ExpertError,
    ParamTable,
    ScriptedExpert,
    contact_shares,
    gait_index,
    rollout_mujoco,
    summarize,
)

__all__ = [
    "GAITS",
    "ExpertError",
    "ParamTable",
    "ScriptedExpert",
    "contact_shares",
    "gait_index",
    "rollout_mujoco",
    "summarize",
]
