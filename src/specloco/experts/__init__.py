"""Experts: the scripted gait controller, trained policies and the expert-switching oracle, as actors
of the rollout engine.

Public API:

* :class:`ScriptedExpert` (``init`` / ``act``, pure JAX, jit/vmap-able on raw ``qpos``/``qvel``) and
  its :class:`ParamTable` (:mod:`specloco.experts.scripted`);
* :class:`Actor`, :func:`scripted_actor`, :func:`policy_actor` (:mod:`specloco.experts.actors`) and
  :func:`oracle_actor` (:mod:`specloco.experts.oracle`);
* :func:`resolve_actor` / :func:`parse_actor_ref`: the one text reference (``scripted``,
  ``scripted:GAIT``, ``policy:RUN_DIR``, ``oracle[:REGIME=EXPERT,...]``, :mod:`specloco.experts.reference`);
* the expert's closed loops outside the env and their metrics (:mod:`specloco.experts.tuning`:
  :func:`~specloco.experts.tuning.rollout`, :func:`~specloco.experts.tuning.summarize`).
"""

from specloco.experts.actors import Actor, policy_actor, scripted_actor
from specloco.experts.errors import ExpertError
from specloco.experts.oracle import oracle_actor
from specloco.experts.reference import ActorRef, parse_actor_ref, reference_setting, resolve_actor
from specloco.experts.scripted import ParamTable, ScriptedExpert

__all__ = [
    "Actor",
    "ActorRef",
    "ExpertError",
    "ParamTable",
    "ScriptedExpert",
    "oracle_actor",
    "parse_actor_ref",
    "policy_actor",
    "reference_setting",
    "resolve_actor",
    "scripted_actor",
]
