"""The expert-switching oracle: the regime's expert, picked from the ground-truth command.

The paper's "Expert Oracle" row is an upper reference: for each command it runs the expert trained
for that command's regime (walking-trot |vx| <= 0.7, trot <= 1.7, bound above), so it never has to
infer the gait. specloco's oracle does the same with any mix of experts:

* ``scripted`` (the default for every regime): the scripted gait controller, whose gait choice from
  |vx_cmd| uses the same 0.7 / 1.7 m/s thresholds;
* a training run directory: that policy (loaded with ``specloco.train.load_policy``).

Selection uses the *commanded* speed, never the robot's state. In evaluation the command is fixed per
rollout, so the expert is picked on the host per speed (:attr:`Actor.for_speed`) and experts of one
kind share a compiled rollout; the oracle actor's own ``init``/``act`` also switch inside the graph
(every expert steps, the command's regime selects the action), for command streams that change.

Reference (:mod:`specloco.experts.reference`): ``oracle`` or ``oracle:walking_trot=RUN,trot=RUN,bound=RUN``;
CLI: ``specloco evaluate --policy oracle [--oracle-experts walking_trot=RUN,trot=RUN,bound=RUN]``.
"""

from __future__ import annotations

from collections.abc import Mapping
import jax.numpy as jnp

from specloco.experts.actors import Actor, policy_actor, scripted_actor
from specloco.experts.errors import ExpertError
from specloco.experts.scripted import gait_index
from specloco.vocab import GAITS, REGIME_THRESHOLDS, regime_of

ORACLE_NAME = "Expert Oracle"
SCRIPTED = "scripted"


def parse_oracle_experts(text: str | None) -> dict[str, str]:
    """``"walking_trot=RUN_A,trot=RUN_B"`` -> {regime: expert} for every regime; missing regimes get
    ``scripted``.

    Raises:
      ExpertError: an unknown regime, a repeated regime or an item without ``=``.
    """
    out = {r: SCRIPTED for r in GAITS}
    if not text:
        return out
    seen = set()
    for item in str(text).split(","):
        item = item.strip()
        if not item:
            continue
        regime, sep, expert = item.partition("=")
        regime, expert = regime.strip(), expert.strip()
        if not sep or not expert:
            raise ExpertError(f"oracle experts item {item!r}: expected REGIME=scripted|RUN_DIR, "
                              "e.g. trot=runs/x/trot")
        if regime not in GAITS:
            raise ExpertError(f"oracle experts: unknown regime {regime!r}; regimes are {', '.join(GAITS)}")
        if regime in seen:
            raise ExpertError(f"oracle experts: regime {regime!r} given twice")
        seen.add(regime)
        out[regime] = expert
    return out


def oracle_actor(experts: Mapping[str, str] | None = None, *, obs_size: int, rollouts: int,
                 stochastic: bool = False, name: str = ORACLE_NAME) -> Actor:
    """The oracle as an :class:`~specloco.experts.actors.Actor`.

    Args:
      experts: regime -> ``scripted`` or a training run directory (default: all scripted).
      obs_size: the env's observation size (for policy experts).
      rollouts: rollouts per speed (policy experts are traced on this batch).
      stochastic: sample the policy experts' actions.
      name: display name.

    Raises:
      ExpertError: unknown regimes, a policy expert that cannot be loaded, experts of different settings.
    """
    spec = dict(parse_oracle_experts(None))
    for r, e in (experts or {}).items():
        if r not in GAITS:
            raise ExpertError(f"oracle experts: unknown regime {r!r}; regimes are {', '.join(GAITS)}")
        spec[r] = str(e)
    # One actor per distinct expert (all-scripted -> one scripted actor for every regime).
    built: dict[str, Actor] = {}
    for e in dict.fromkeys(spec.values()):
        if e == SCRIPTED:
            built[e] = scripted_actor(name=f"{name}: scripted")
        else:
            built[e] = policy_actor(e, obs_size=obs_size, rollouts=rollouts, stochastic=stochastic,
                                    name=f"{name}: {e}")
    order = list(built)
    per_regime = [order.index(spec[r]) for r in GAITS]

    def init(consts, keys, commands, state):
        return tuple(built[e].init(c, keys, commands, state) for e, c in zip(order, consts))

    def act(consts, carry, state, key):
        outs = [built[e].act(c, cr, state, key) for e, c, cr in zip(order, consts, carry)]
        idx = jnp.asarray(per_regime)[gait_index(state.info["command"][:, 0])]  # [R] which expert acts
        actions = jnp.stack([o[1] for o in outs], 0)  # [E, R, 12]
        action = jnp.take_along_axis(actions, idx[None, :, None], axis=0)[0]
        return tuple(o[0] for o in outs), action

    def for_speed(cmd_vx: float):
        return built[spec[regime_of(cmd_vx)]]

    consts = tuple(built[e].consts for e in order)
    lo, hi = REGIME_THRESHOLDS
    meta = {"oracle": True, "selection": f"regime of the commanded |vx| ({lo:g} / {hi:g} m/s)",
            "experts": {r: (SCRIPTED if e == SCRIPTED else dict(built[e].meta)) for r, e in spec.items()}}
    settings = {built[e].setting for e in order} - {None}
    if len(settings) > 1:
        raise ExpertError(f"oracle experts were trained for different settings ({', '.join(sorted(settings))}); "
                          "use experts of one setting")
    return Actor(name=name, kind="oracle", init=init, act=act, consts=consts,
                 signature=("oracle", tuple(built[e].signature for e in order), tuple(per_regime)),
                 meta=meta, setting=settings.pop() if len(settings) == 1 else None, for_speed=for_speed)
