"""The one text reference to a controller, shared by ``specloco collect``, ``specloco evaluate`` and
``specloco run``, and :func:`resolve_actor`, which builds the :class:`~specloco.experts.actors.Actor`.

Syntax::

    scripted                        the scripted expert, gait from |vx_cmd| (0.7 / 1.7 m/s)
    scripted:GAIT                   the scripted expert held in one gait (walking_trot | trot | bound)
    policy:RUN_DIR                  a trained policy (a training run directory)
    RUN_DIR                         the same, for an existing directory
    oracle                          the expert-switching oracle with the scripted expert in every regime
    oracle:REGIME=EXPERT,...        the oracle with, per regime, ``scripted`` or a run directory
    distilled                       the bundled policy distilled from the scripted expert (gait-aware)
    distilled:SETTING               the same for a setting (mg; ga when one is bundled)

``expert:`` before a scripted reference (``expert:scripted``) is ``specloco evaluate``'s spelling of
the same. The keywords win over a directory of the same name (write ``policy:scripted`` for that).
"""

from __future__ import annotations

import dataclasses
import json
import os
from collections.abc import Sequence
from pathlib import Path

from specloco.env.config import config_dict, default_config
from specloco.errors import SpeclocoError
from specloco.experts.actors import SCRIPTED_NAME, Actor, policy_actor, scripted_actor
from specloco.experts.errors import ExpertError
from specloco.experts.oracle import ORACLE_NAME, SCRIPTED, oracle_actor, parse_oracle_experts
from specloco.train.init import interface_hash
from specloco.train.rundir import read_train_section
from specloco.vocab import GAITS, normalize_setting

ACTOR_KINDS: tuple[str, ...] = ("scripted", "policy", "oracle", "distilled")
SYNTAX = "scripted, scripted:GAIT, policy:RUN_DIR, RUN_DIR, oracle, oracle:REGIME=EXPERT,..., distilled or distilled:SETTING"
DISTILLED_DIR = Path(__file__).parent / "distilled"
"""Bundled distilled policies: ``distilled/<setting>/`` holds a trimmed ``specloco distill`` run
directory (policy.msgpack, config.yaml, metrics.csv) and ``provenance.json`` (the command that made
it, its seed, the env-interface hash it was made for, its evaluation)."""
DISTILLED_NAME = "Distilled experts"
"""Display name of a distilled policy."""
_EXPERT_PREFIX = "expert:"


@dataclasses.dataclass(frozen=True)
class ActorRef:
    """A parsed reference (``str(ref)`` is its canonical text).

    Attributes:
      kind: one of :data:`ACTOR_KINDS`.
      gait: ``scripted``: the forced gait, None to pick it from |vx_cmd|.
      run_dir: ``policy``: the training run directory, as given.
      experts: ``oracle``: (regime, ``scripted`` or run directory) for every regime, in ``GAITS`` order.
      setting: ``distilled``: the setting of the bundled policy.
    """

    kind: str
    gait: str | None = None
    run_dir: str | None = None
    experts: tuple[tuple[str, str], ...] = ()
    setting: str | None = None

    def __str__(self) -> str:
        if self.kind == "scripted":
            return "scripted" if self.gait is None else f"scripted:{self.gait}"
        if self.kind == "policy":
            return f"policy:{self.run_dir}"
        if self.kind == "distilled":
            return f"distilled:{self.setting}"
        given = ",".join(f"{r}={e}" for r, e in self.experts if e != SCRIPTED)
        return f"oracle:{given}" if given else "oracle"


def parse_actor_ref(text: str | os.PathLike) -> ActorRef:
    """Parse a reference (see the module docstring).

    Raises:
      ExpertError: an unknown gait, expert or regime, ``policy:`` without a directory, or text that is
        neither a reference nor an existing directory.
    """
    t = str(text).strip()
    aliased = t.startswith(_EXPERT_PREFIX)
    body = t[len(_EXPERT_PREFIX):] if aliased else t
    head, sep, rest = body.partition(":")
    if head == "scripted":
        if sep and rest not in GAITS:
            raise ExpertError(f"{t}: unknown gait {rest!r}; use scripted or scripted:GAIT with GAIT one of "
                              f"{', '.join(GAITS)}")
        return ActorRef("scripted", gait=rest or None)
    if aliased:
        raise ExpertError(f"unknown expert {body!r}; use {_EXPERT_PREFIX}scripted, or one of {SYNTAX}")
    if head == "oracle":
        return ActorRef("oracle", experts=tuple(parse_oracle_experts(rest).items()))
    if head == "distilled":
        try:
            return ActorRef("distilled", setting=normalize_setting(rest or "mg"))
        except SpeclocoError as err:
            raise ExpertError(f"{t}: {err}") from None
    if head == "policy":
        if not rest:
            raise ExpertError("policy:RUN_DIR needs a training run directory after 'policy:'")
        return ActorRef("policy", run_dir=rest)
    if Path(t).is_dir():
        return ActorRef("policy", run_dir=t)
    raise ExpertError(f"unknown expert {t!r}: not one of {SYNTAX}, and not a directory (a training run directory)")


def resolve_actor(ref: str | os.PathLike | ActorRef, *, obs_size: int, rollouts: int, stochastic: bool = False,
                  name: str | None = None) -> Actor:
    """The actor a reference names.

    Args:
      ref: the reference (text, a run directory's path, or an :class:`ActorRef`).
      obs_size: the env's observation size (policies are traced on it).
      rollouts: the batch the actor drives (policies are traced on it).
      stochastic: sample policy actions.
      name: display name (default: ``Scripted expert``, the run directory's name, ``Expert Oracle``).

    Raises:
      ExpertError: a bad reference or a policy that cannot be loaded.
    """
    r = ref if isinstance(ref, ActorRef) else parse_actor_ref(ref)
    if r.kind == "scripted":
        return scripted_actor(name or SCRIPTED_NAME, gait=r.gait)
    if r.kind == "policy":
        return policy_actor(r.run_dir, obs_size=obs_size, rollouts=rollouts, stochastic=stochastic, name=name)
    if r.kind == "distilled":
        return policy_actor(distilled_policy(r.setting), obs_size=obs_size, rollouts=rollouts, stochastic=stochastic,
                            name=name or DISTILLED_NAME)
    return oracle_actor(dict(r.experts), obs_size=obs_size, rollouts=rollouts, stochastic=stochastic,
                        name=name or ORACLE_NAME)


def reference_setting(refs: Sequence[str | os.PathLike]) -> str | None:
    """The training setting recorded in the run directory of the first policy reference that has one
    (None if none does; a value that is no setting name is returned as written).

    Raises:
      ExpertError: a bad reference.
    """
    for ref in refs:
        r = parse_actor_ref(ref)
        if r.kind != "policy":
            continue
        s = read_train_section(r.run_dir).get("setting")
        if s is not None:
            return normalize_setting(s, default=str(s))
    return None


def distilled_policy(setting: str) -> Path:
    """The bundled distilled policy of ``setting`` (a run directory), checked against the env it runs in.

    Raises:
      ExpertError: none bundled for the setting, or it was made for another env interface (observation
        layout, action scale, control step): the message gives the command that re-makes it.
    """
    setting = normalize_setting(setting)
    folder = DISTILLED_DIR / setting
    provenance = folder / "provenance.json"
    if not provenance.is_file():
        raise ExpertError(f"no distilled policy is bundled for the {setting} setting; make one with "
                          f"specloco distill --setting {setting} --out RUN_DIR and use policy:RUN_DIR")
    doc = json.loads(provenance.read_text(encoding="utf-8"))
    here = interface_hash(config_dict(default_config(setting)))
    if doc.get("interface_sha256") != here:
        raise ExpertError(f"the bundled distilled policy ({folder.name}) was made for env interface "
                          f"{str(doc.get('interface_sha256'))[:12]}, this env's is {here[:12]} (observation layout, "
                          f"action scale or control step changed); re-make it with: {doc.get('command')}")
    return folder
