"""Text2Reward sandbox: hostile code is rejected with a reason; valid jnp code is accepted and runs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from specloco.rewards.code import (
    CodeReward,
    RewardCodeError,
    TrialLimits,
    check_reward_code,
    load_code_reward,
    run_trial,
    static_check,
    trial_in_process,
)

EXAMPLES = Path(__file__).resolve().parents[2] / "src" / "specloco" / "rewards" / "examples"


def _fn(body: str, pre: str = "") -> str:
    lines = "\n".join("    " + ln for ln in body.strip().splitlines())
    return f"{pre}\ndef compute_dense_reward(ctx):\n{lines}\n"


# Rejected before anything runs: (id, code, words the reason must contain)
STATIC_HOSTILE = [
    ("import", "import os\n" + _fn("return ctx.vx"), "imports are not allowed"),
    ("from-import", _fn("from os import system\nreturn ctx.vx"), "imports are not allowed"),
    ("dunder-import", _fn("m = __import__('os')\nreturn ctx.vx"), "'_'"),
    ("class-bases", _fn("x = ().__class__.__bases__[0].__subclasses__()\nreturn ctx.vx"), "'_'"),
    ("getattr-chain", _fn("f = getattr(getattr(jnp, 'lax'), 'cond')\nreturn ctx.vx"), "'getattr' is not allowed"),
    ("open", _fn("t = open('/etc/passwd').read()\nreturn ctx.vx"), "'open' is not allowed"),
    ("eval", _fn("return eval('ctx.vx')"), "'eval' is not allowed"),
    ("exec", _fn("exec('y = 1')\nreturn ctx.vx"), "'exec' is not allowed"),
    ("globals", _fn("g = globals()\nreturn ctx.vx"), "'globals' is not allowed"),
    ("vars-builtins", _fn("b = vars()\nreturn ctx.vx"), "'vars' is not allowed"),
    ("infinite-while", _fn("while True:\n    pass\nreturn ctx.vx"), "while loops are not allowed"),
    ("huge-range", _fn("r = 0.0\nfor i in range(10**9):\n    r = r + 1.0\nreturn r"), "loops may only run over range(<literal>)"),
    ("long-loop", _fn("r = 0.0\nfor i in range(100000):\n    r = r + 1.0\nreturn r"), "100000 iterations"),
    ("loop-over-data", _fn("r = 0.0\nfor t in ctx.joint_torque:\n    r = r + t\nreturn r"), "loops may only run over"),
    ("huge-allocation", _fn("x = jnp.ones((100000, 100000))\nreturn jnp.sum(x) * ctx.vx"), "10000000000 elements"),
    ("dynamic-shape", _fn("n = 10\nx = jnp.zeros(n)\nreturn ctx.vx"), "literal shape"),
    ("recursion", "def f(x):\n    return f(x)\n" + _fn("return f(ctx.vx)"), "recursion is not allowed (f -> f)"),
    ("mutual-recursion", "def f(x):\n    return g(x)\n\ndef g(x):\n    return f(x)\n" + _fn("return f(ctx.vx)"), "recursion"),
    ("lambda", _fn("f = lambda x: x\nreturn f(ctx.vx)"), "lambda is not allowed"),
    ("jnp-escape", _fn("return jnp.load('/tmp/x.npy')"), "jnp.load is not an allowed"),
    ("jnp-dict", _fn("d = jnp.__dict__\nreturn ctx.vx"), "'_'"),
    ("ctx-private", _fn("d = ctx._asdict()\nreturn ctx.vx"), "'_'"),
    ("ctx-write", _fn("ctx.vx = 0.0\nreturn ctx.vx"), "ctx is read-only"),
    ("unknown-attr", _fn("return ctx.vx.item()"), "'item' is neither a ctx field"),
    ("fstring-bomb", _fn("s = f'{1:>1000000000}'\nreturn ctx.vx"), "f-strings are not allowed"),
    ("sequence-bomb", _fn("x = [0.0] * 10**10\nreturn ctx.vx"), "arithmetic on Python sequences"),
    ("power-bomb", _fn("x = 10 ** 10 ** 10\nreturn ctx.vx"), "nested powers"),
    ("try", _fn("try:\n    x = 1\nexcept Exception:\n    x = 2\nreturn ctx.vx"), "try/except"),
    ("with", _fn("with open('x') as f:\n    pass\nreturn ctx.vx"), "with statements"),
    ("class", "class A:\n    pass\n" + _fn("return ctx.vx"), "class definitions"),
    ("top-level-call", "print('hi')\n" + _fn("return ctx.vx"), "only function definitions"),
    ("decorator", "@jnp.vectorize\ndef compute_dense_reward(ctx):\n    return ctx.vx\n", "decorators"),
    ("global", _fn("global jnp\nreturn ctx.vx"), "global is not allowed"),
    ("shadow-builtin", _fn("abs = 3\nreturn ctx.vx"), "assigning to 'abs'"),
    ("missing-function", "def reward(ctx):\n    return ctx.vx\n", "no function named compute_dense_reward"),
    ("syntax", "def compute_dense_reward(ctx)\n    return ctx.vx\n", "syntax error"),
    ("kwargs", _fn("return jnp.sum(**{'a': ctx.vx})"), "**kwargs"),
    ("nested-def", _fn("def inner(x):\n    return x\nreturn inner(ctx.vx)"), "nested function definitions"),
]


@pytest.mark.parametrize("ident,code,why", STATIC_HOSTILE, ids=[s[0] for s in STATIC_HOSTILE])
def test_static_rejections(ident, code, why):
    check = check_reward_code(code, trial=True)  # the trial never starts: static rejection comes first
    assert not check.accepted and check.stage == "static"
    assert why in check.reason, check.reason
    with pytest.raises(RewardCodeError):
        static_check(code)


def test_reasons_carry_line_numbers():
    check = check_reward_code(_fn("a = 1.0\nb = open('x')\nreturn ctx.vx"))
    assert check.reason.startswith("line 4:")


# Rejected by the jit + vmap trial (run in-process here; the child runs the same function).
TRIAL_HOSTILE = [
    ("python-if", _fn("if ctx.vx > 0:\n    return ctx.vx\nreturn -ctx.vx"), "Python if"),
    ("python-max", _fn("return max(ctx.vx, 0.0)"), "Python if"),
    ("vector-reward", _fn("return ctx.joint_torque"), "shape (12,)"),
    ("vector-term", _fn("return ctx.vx, {'tau': ctx.joint_torque}"), "term 'tau' has shape (12,)"),
    ("bad-return", _fn("return ctx.vx, ctx.vy, ctx.wz"), "must return a reward or (reward, dict"),
    ("nan-division", _fn("return (ctx.vx - ctx.vx_cmd) / (ctx.vx_cmd - ctx.vx_cmd)"), "non-finite"),
    ("log-zero", _fn("return jnp.log(jnp.abs(ctx.vx_cmd))"), "row 0 is the all-zero context"),
    ("inf-power", _fn("return jnp.exp(1000.0 * ctx.power)"), "non-finite"),
]


@pytest.mark.parametrize("ident,code,why", TRIAL_HOSTILE, ids=[s[0] for s in TRIAL_HOSTILE])
def test_trial_rejections_in_process(ident, code, why):
    static_check(code)  # passes the allow-list ...
    result = trial_in_process(code, batch=4)
    assert not result["ok"] and why in result["reason"], result  # ... and is caught when traced and run


def test_sandboxed_trial_rejects_nan_and_accepts_example():
    nan = check_reward_code(_fn("return jnp.sqrt(ctx.vx_cmd - 1.0)"))
    assert not nan.accepted and nan.stage == "trial" and "non-finite" in nan.reason
    ok = check_reward_code((EXAMPLES / "t2r_example_ga.py").read_text())
    assert ok.accepted, ok.reason
    assert ok.summary["terms"] == ["effort", "track_lin", "track_yaw", "upright"]
    assert np.isfinite(ok.summary["reward_min"]) and ok.summary["batch"] == 8


def test_memory_limit_of_the_child():
    """A huge allocation that slipped past the static check is stopped by RLIMIT_AS in the child."""
    code = _fn("n = 100000\nx = [0.0] * (n * n)\nreturn ctx.vx")
    result = run_trial(code, TrialLimits(memory_mib=1536, cpu_s=60, wall_s=120), skip_static=True)
    assert not result["ok"] and "memory" in result["reason"], result


def test_cpu_limit_of_the_child():
    """An endless loop that slipped past the static check is stopped by RLIMIT_CPU / the wall clock."""
    code = _fn("while True:\n    pass\nreturn ctx.vx")
    result = run_trial(code, TrialLimits(cpu_s=2, wall_s=60), skip_static=True)
    assert not result["ok"] and ("CPU-time limit" in result["reason"] or "did not finish" in result["reason"]), result


@pytest.mark.parametrize("setting", ["ga", "mg"])
def test_examples_accepted_in_process_and_run_as_reward_source(setting):
    import jax
    import jax.numpy as jnp

    from specloco.env.signals import zero_signals
    from specloco.env.reward import check_reward_source

    source = (EXAMPLES / f"t2r_example_{setting}.py").read_text()
    assert "HAND-WRITTEN EXAMPLE" in source.splitlines()[0]
    result = trial_in_process(source, batch=4)
    assert result["ok"], result
    reward = CodeReward(source, name=f"code:t2r_example_{setting}")
    check_reward_source(reward)
    assert reward.metric_names[0] == "t2r/reward" and len(reward.metric_names) == 5
    sig = zero_signals()
    sig.update(vx=jnp.float32(0.5), vx_cmd=jnp.float32(0.5), base_height=jnp.float32(0.24))
    info = {"done": jnp.float32(0.0), "gait_mode": jnp.int32(0), "dt": 0.02}
    state = reward.init(sig)
    batched = jax.tree_util.tree_map(lambda x: jnp.stack([x, x]), sig)
    binfo = {"done": jnp.zeros(2), "gait_mode": jnp.zeros(2, jnp.int32), "dt": 0.02}
    step = jax.jit(jax.vmap(lambda s, i: reward(state, s, {**i, "dt": 0.02}), in_axes=(0, {"done": 0, "gait_mode": 0})))
    _, r, metrics = step(batched, {k: v for k, v in binfo.items() if k != "dt"})
    assert r.shape == (2,) and np.all(np.isfinite(np.asarray(r)))
    assert set(metrics) == set(reward.metric_names)
    _, r1, _ = reward(state, sig, info)
    _, r2, _ = reward(state, sig, {**info, "done": jnp.float32(1.0)})
    assert float(r2) < float(r1)  # the termination cost is felt


def test_load_code_reward_errors(tmp_path):
    with pytest.raises(RewardCodeError, match="cannot read"):
        load_code_reward(tmp_path / "missing.py")
    bad = tmp_path / "bad.py"
    bad.write_text("import os\n" + _fn("return ctx.vx"))
    with pytest.raises(RewardCodeError, match="imports are not allowed"):
        load_code_reward(bad, check=False)
    good = tmp_path / "good.py"
    good.write_text(_fn("return -jnp.abs(ctx.vx_cmd - ctx.vx)"))
    reward = load_code_reward(good, check=False)
    assert reward.name == "code:good" and reward.metric_names == ("t2r/reward",)


def test_restricted_namespace():
    """Even code that passes the checks sees only jnp and the safe builtins."""
    from specloco.rewards.code import compile_reward_function

    fn = compile_reward_function(_fn("return abs(-1.0) * ctx.vx"))
    assert "open" not in fn.__globals__["__builtins__"] and set(fn.__globals__) >= {"jnp", "compute_dense_reward"}


@pytest.mark.slow
def test_code_reward_in_the_joystick_env():
    """The example reward drives the MJX env (a few steps, 2 envs): finite rewards, t2r/* metrics."""
    from specloco.env.config import default_config
    from specloco.env.joystick import BarkourJoystick, rollout

    reward = load_code_reward(EXAMPLES / "t2r_example_mg.py", check=False)
    env = BarkourJoystick(default_config("gait_aware"), reward=reward)
    result = rollout(env, policy="random", num_envs=2, steps=4, seed=0)
    assert np.all(np.isfinite(result.reward)) and result.reward.shape == (2, 4)
