"""Text2Reward baseline: LLM-written ``compute_dense_reward(ctx)`` code, checked, sandboxed, then used.

The accepted format (see ``rewards/examples/t2r_example_*.py``)::

    def compute_dense_reward(ctx):
        track = jnp.exp(-jnp.square(ctx.vx_cmd - ctx.vx) / 0.25)
        upright = -ctx.tilt
        reward = 1.5 * track + 0.3 * upright - 1.0 * ctx.done
        return reward, {"track": track, "upright": upright}   # or just: return reward

``ctx`` is a read-only record with one field per catalogued signal (:mod:`specloco.catalog`, arrays
of the catalogue's shapes, one robot, one control step) plus ``dt`` (s), ``done`` (1.0 on a failure
step) and ``gait_mode`` (0 walking_trot, 1 trot, 2 bound, as float). The function returns a scalar
reward, or ``(reward, terms)`` with ``terms`` a dict of named scalars that are logged as
``t2r/<name>``. The reward is used as returned: no dt scaling (the paper's Text2Reward prompt asked
for none).

Code is accepted only after three checks, in this order:

1. **AST allow-list** (:func:`~specloco.rewards.code_check.static_check`): no imports, no names or
   attributes starting with ``_`` (so no ``__class__``/``__import__`` escapes), only the builtins in
   :data:`SAFE_BUILTINS`, attribute access only as ``jnp.<allowed function>``, ``jnp.linalg.norm``,
   ``<x>.<ctx field>`` or ``<array>.<allowed method>``; no
   ``exec``/``eval``/``open``/``getattr``/``globals`` (they are not allowed names), no ``lambda``,
   ``while``, ``try``, ``with``, ``class``, ``global``, f-strings, decorators or nested functions;
   ``for`` loops and comprehensions only over ``range(<literal>)`` or a literal tuple of at most
   :data:`MAX_LOOP` items, nested at most twice; no recursion (call cycles between the module's
   functions); array constructors only with literal shapes of at most :data:`MAX_ARRAY_ELEMENTS`
   elements; no sequence repetition, no huge literal powers.
2. **Trial** (:func:`~specloco.rewards.code_trial.run_trial`) in a child process with ``RLIMIT_AS``
   (memory), ``RLIMIT_CPU`` and a wall-clock timeout: the code is executed with only ``jnp`` and the
   safe builtins in scope and ``jax.jit(jax.vmap(compute_dense_reward))`` is run on sample contexts
   built from the catalogue's shapes (including an all-zero row: zero command, zero speed). Infinite
   loops, huge allocations, Python conditions on traced arrays and wrong return shapes are caught
   here.
3. **Finite outputs**: every reward and term of the trial must be finite.

:func:`~specloco.rewards.code_trial.check_reward_code` returns a
:class:`~specloco.rewards.code_trial.CodeCheck` (accepted or the reason); :func:`load_code_reward`
turns an accepted file into a reward source for the env (``specloco train --reward code:REWARD.py``).

The static check lives in :mod:`specloco.rewards.code_check`, the sandboxed trial in
:mod:`specloco.rewards.code_trial`; this module executes accepted code (:func:`compile_reward_function`,
:func:`trial_in_process`, run by the trial's child) and wraps it as a reward source. The checks' public
names are importable from here as well (``__all__``), the baseline's one entry point.
"""

from __future__ import annotations

import os
import time
from pathlib import Path
from collections.abc import Collection
from typing import Any, Callable, Mapping

import jax
import jax.numpy as jnp
import numpy as np

from specloco.rewards.code_check import (
    ALLOWED_JNP, EXTRA_FIELDS, FUNCTION_NAME, SAFE_BUILTINS, RewardCodeError, context_fields, context_type,
    static_check,
)
from specloco.rewards.code_trial import (
    CodeCheck, TrialLimits, accept_reward_code, check_reward_code, run_trial, sample_contexts,
)


def compile_reward_function(source: str, fields: Collection | None = None) -> Callable:
    """Static-check ``source`` and execute it with only ``jnp`` and :data:`SAFE_BUILTINS` in scope;
    returns ``compute_dense_reward``. Call only after :func:`check_reward_code` accepted the code."""
    tree = static_check(source, fields)
    namespace: dict[str, Any] = {"__builtins__": dict(SAFE_BUILTINS), "jnp": jnp}
    code = compile(tree, "<reward code>", "exec")
    exec(code, namespace)  # noqa: S102 - the tree passed the allow-list; no builtins beyond SAFE_BUILTINS
    return namespace[FUNCTION_NAME]


def trial_in_process(source: str, batch: int = 8, seed: int = 0) -> dict[str, Any]:
    """Run the jit + vmap trial in this process (the child of :func:`run_trial` calls this).

    Returns a JSON-able dict: ``{"ok": True, ...statistics}`` or ``{"ok": False, "reason": ...}``.
    """
    t0 = time.perf_counter()
    try:
        fn = compile_reward_function(source)
    except RewardCodeError as err:
        return {"ok": False, "stage": "static", "reason": str(err)}
    except Exception as err:  # executing the definitions themselves failed
        return {"ok": False, "stage": "trial", "reason": f"defining the code failed: {type(err).__name__}: {err}"}
    names = tuple(n for n, _ in context_fields())
    Ctx = context_type(names)
    data = sample_contexts(batch, seed)
    ctx = Ctx(**{n: jnp.asarray(data[n]) for n in names})

    def one(c):
        out = fn(c)
        if isinstance(out, tuple):
            if len(out) != 2 or not isinstance(out[1], dict):
                raise _Shape("must return a reward or (reward, dict of terms)")
            reward, terms = out
        else:
            reward, terms = out, {}
        for k in terms:
            if not isinstance(k, str) or not k.isidentifier() or k.startswith("_"):
                raise _Shape(f"term name {k!r} is not an identifier")
        reward = jnp.asarray(reward)
        if reward.shape != ():
            raise _Shape(f"the reward has shape {reward.shape}; it must be a scalar per robot")
        tv = {}
        for k, v in terms.items():
            v = jnp.asarray(v)
            if v.shape != ():
                raise _Shape(f"term {k!r} has shape {v.shape}; terms must be scalars")
            tv[k] = v.astype(jnp.float32)
        return reward.astype(jnp.float32), tv

    try:
        reward, terms = jax.jit(jax.vmap(one))(ctx)
        reward = np.asarray(reward)
        terms = {k: np.asarray(v) for k, v in terms.items()}
    except _Shape as err:
        return {"ok": False, "stage": "trial", "reason": str(err)}
    except jax.errors.TracerBoolConversionError:
        return {"ok": False, "stage": "trial", "reason": "the code uses a Python if/and/or/min/max/bool() or a "
                "chained comparison on an array value, which cannot run under jit; use jnp.where, "
                "jnp.logical_and, jnp.minimum, jnp.maximum"}
    except (jax.errors.TracerIntegerConversionError, jax.errors.TracerArrayConversionError):
        return {"ok": False, "stage": "trial", "reason": "the code converts a traced array to a Python number "
                "(int()/float()/len()/indexing with an array); use jnp operations"}
    except jax.errors.ConcretizationTypeError:
        return {"ok": False, "stage": "trial", "reason": "the code needs a concrete value of a traced array "
                "(Python control flow on data), which cannot run under jit; use jnp.where"}
    except RecursionError:
        return {"ok": False, "stage": "trial", "reason": "recursion limit reached"}
    except MemoryError:
        return {"ok": False, "stage": "trial", "reason": "the code ran out of memory"}
    except Exception as err:
        msg = str(err).splitlines()[0][:300] if str(err) else ""
        return {"ok": False, "stage": "trial", "reason": f"running it under jit+vmap failed: {type(err).__name__}: {msg}"}
    bad = [] if np.all(np.isfinite(reward)) else ["reward"]
    bad += [f"term {k!r}" for k, v in terms.items() if not np.all(np.isfinite(v))]
    if bad:
        rows = sorted({int(i) for i in np.nonzero(~np.isfinite(reward))[0]}) if "reward" in bad else []
        where = f" (sample rows {rows}; row 0 is the all-zero context)" if rows else ""
        return {"ok": False, "stage": "trial",
                "reason": f"non-finite output (NaN or inf) in {', '.join(bad)}{where}; guard divisions and logs"}
    return {
        "ok": True,
        "terms": sorted(terms),
        "reward_min": float(reward.min()),
        "reward_max": float(reward.max()),
        "reward_mean": float(reward.mean()),
        "batch": int(batch),
        "trial_s": round(time.perf_counter() - t0, 3),
    }


class _Shape(Exception):
    pass



class CodeReward:
    """A reward source wrapping accepted ``compute_dense_reward(ctx)`` code.

    Metrics: ``t2r/reward`` and ``t2r/<term>`` for each term the code returns.
    """

    def __init__(self, source: str, name: str = "code", summary: Mapping[str, Any] | None = None):
        self.source = source
        self.name = name
        self.summary = dict(summary or {})
        self._fields = context_fields()
        self._names = tuple(n for n, _ in self._fields)
        self._ctx = context_type(self._names)
        self._fn = compile_reward_function(source, self._names)
        sample = self._ctx(**{n: jnp.zeros(shape, jnp.float32) for n, shape in self._fields})
        try:
            shapes = jax.eval_shape(self._fn, sample)
        except Exception as err:
            raise RewardCodeError(f"reward code {name!r} cannot be traced: {type(err).__name__}: {err}") from None
        terms = sorted(shapes[1]) if isinstance(shapes, tuple) and len(shapes) == 2 and isinstance(shapes[1], dict) else []
        self.term_names = tuple(terms)
        self.metric_names = ("t2r/reward",) + tuple(f"t2r/{t}" for t in terms)

    def init(self, signals: dict[str, Any]) -> tuple:
        return ()

    def __call__(self, state: Any, signals: dict[str, Any], info: dict[str, Any]):
        values = {}
        for n, shape in self._fields:
            if n in signals:
                values[n] = jnp.asarray(signals[n], jnp.float32).reshape(shape)
            elif n == "dt":
                values[n] = jnp.asarray(info.get("dt", EXTRA_FIELDS["dt"][1]), jnp.float32)
            elif n == "done":
                values[n] = jnp.asarray(info.get("done", 0.0), jnp.float32).reshape(())
            elif n == "gait_mode":
                values[n] = jnp.asarray(info.get("gait_mode", 0), jnp.float32).reshape(())
            else:
                raise RewardCodeError(f"reward {self.name!r}: signal {n!r} is missing from the env's signals")
        out = self._fn(self._ctx(**values))
        reward, terms = out if isinstance(out, tuple) else (out, {})
        reward = jnp.asarray(reward, jnp.float32).reshape(())
        metrics = {"t2r/reward": reward}
        for t in self.term_names:
            metrics[f"t2r/{t}"] = jnp.asarray(terms[t], jnp.float32).reshape(())
        return state, reward, metrics


def load_code_reward(path: str | os.PathLike, *, check: bool = True, limits: TrialLimits = TrialLimits()) -> CodeReward:
    """Read, check (static + sandboxed trial) and wrap a reward-code file as a reward source.

    Raises:
        RewardCodeError: unreadable file or rejected code, with the reason.
    """
    p = Path(path)
    try:
        source = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise RewardCodeError(f"cannot read reward code {p}: {err}") from None
    summary: Mapping[str, Any] = {}
    if check:
        result = check_reward_code(source, limits=limits)
        if not result.accepted:
            raise RewardCodeError(f"{p}: reward code rejected ({result.stage} check): {result.reason}")
        summary = result.summary
    else:
        try:
            static_check(source)
        except RewardCodeError as err:
            raise RewardCodeError(f"{p}: {err}") from None
    return CodeReward(source, name=f"code:{p.stem}", summary=summary)


__all__ = [
    "ALLOWED_JNP", "CodeCheck", "CodeReward", "FUNCTION_NAME", "RewardCodeError", "SAFE_BUILTINS", "TrialLimits",
    "accept_reward_code", "check_reward_code", "compile_reward_function", "context_fields", "context_type",
    "load_code_reward", "run_trial", "sample_contexts", "static_check", "trial_in_process",
]
