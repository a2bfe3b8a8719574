"""Numbers of every rollout caller on fixed seeds, pinned across the move to one rollout engine.

The reference values were recorded from the code before the refactor (commit 8f736cd, four separate
jitted loops: ``env.joystick.rollout``, ``data.collect``, ``eval.rollout`` and
``experts.scripted.rollout_mjx``, now ``experts.tuning.rollout(engine="mjx")``); any change of these
numbers is a change of behaviour. The scripted expert runs on ``scripted_params_pinned.json`` (the
bundled parameter table of 29da495, the last one these numbers hold for), so that retuning the
bundled expert does not move the engine's references.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

PINNED_PARAMS = Path(__file__).with_name("scripted_params_pinned.json")


@pytest.fixture(autouse=True)
def _pinned_scripted_params(monkeypatch):
    from specloco.experts import scripted

    monkeypatch.setattr(scripted, "PARAMS_PATH", PINNED_PARAMS)

RTOL = 1e-5
ATOL = 1e-6
# env.joystick.rollout and experts.scripted.rollout_mjx used to trace reset and steps as one program
# (vmap of a scan); on the engine XLA rounds some float32 operations differently from the first step
# on (~1 ulp, grown by the contact dynamics to ~2e-6 per value over 40 steps), so their sums of
# ~100 signed per-step values get an absolute tolerance that covers that. Collection and evaluation
# are bit-identical on the machine that recorded them.
ATOL_SUMS = {"joystick": 1e-4, "scripted_mjx": 1e-4}
# XLA compiles for the host CPU's instruction set (vector width, fused multiply-adds), so float32
# results differ between CPU models by an ulp or so, which the contact dynamics grow. Measured
# between the recording machine and an AMD EPYC with AVX2: up to 6e-5 relative in collect, 2.1e-4 in
# scripted_mjx, 4.3e-3 in joystick's random policy under DR. There a termination came 3 steps earlier,
# and done_sum and reward_sum include the steps after it: 29 vs 32 and 0.120 vs 0.114.
RTOL_CROSS_CPU = {"collect": 5e-4, "scripted_mjx": 5e-4, "joystick": 1e-2}
# References recorded per CPU for the values that count the steps after a termination (issue 27; they
# replace +-20 % on done_sum and +-10 % on reward_sum, which let done_sum be anything in 23..34).
# env.joystick.rollout steps on after a termination, so a termination a few steps earlier moves
# done_sum by whole steps and reward_sum by the rewards of those steps, far more than float noise: a
# run must equal one CPU's pair, done_sum exactly and reward_sum within the case's RTOL_CROSS_CPU
# (float noise; the two pairs are 4.6 % apart). Measured: the recording machine (its CPU model was not
# recorded) and an AMD EPYC with AVX2 and FMA, no AVX-512 (2026-12-24, joystick_values(); the same
# numbers as 5ae1087 measured there). Another CPU model that fails only here: add its pair, with its
# CPU model and instruction set.
AFTER_TERMINATION = {"joystick": {
    "recording machine (8f736cd; CPU not recorded)": {"random.done_sum": 29.0, "random.reward_sum": 0.11976024249452166},
    "AMD EPYC, AVX2 + FMA, no AVX-512": {"random.done_sum": 32.0, "random.reward_sum": 0.11425844382756623},
}}
# Termination heights above the defaults (0.18 m), so that some rollouts terminate and the freezing
# (or, for env.joystick.rollout, the stepping on) after a termination is pinned as well.
EARLY_END = {"termination.min_height": 0.25}

NAN = float("nan")  # a speed where no rollout survived has no mean speed
# Recorded from commit 8f736cd (before the rollout engine) with this module's __main__.
REF: dict[str, dict[str, float]] = {'collect': {'bound.base_height_mean': 0.24397515455881755,
             'bound.command_sum': 110.00674724578857,
             'bound.contacts_sum': 224.0,
             'bound.done_sum': 2.0,
             'bound.joint_torque_abs_sum': 1693.624071482569,
             'bound.vx_sum': 12.965876556932926,
             'trot.base_height_mean': 0.2477151910463969,
             'trot.command_sum': 62.38697648048401,
             'trot.contacts_sum': 116.0,
             'trot.done_sum': 2.0,
             'trot.joint_torque_abs_sum': 3441.5897815823555,
             'trot.vx_sum': 0.4765513848979026,
             'walking_trot.base_height_mean': 0.2759832362333933,
             'walking_trot.command_sum': 37.35532522201538,
             'walking_trot.contacts_sum': 184.0,
             'walking_trot.done_sum': 0.0,
             'walking_trot.joint_torque_abs_sum': 3359.0399423912168,
             'walking_trot.vx_sum': 5.718969330191612},
 'evaluate': {'dr.vx1.cot_mean': 22.654334904754307,
              'dr.vx1.distance_sum': 0.01367785869409424,
              'dr.vx1.energy_sum': 39.03922077326595,
              'dr.vx1.qpos0_sum': 330.44198284129834,
              'dr.vx1.survival': 0.0,
              'dr.vx1.vx_mean': NAN,
              'nodr.vx0.5.cot_mean': 2.225459093496347,
              'nodr.vx0.5.distance_sum': 0.7940948673171696,
              'nodr.vx0.5.energy_sum': 251.28638164355914,
              'nodr.vx0.5.qpos0_sum': 432.186038439424,
              'nodr.vx0.5.survival': 1.0,
              'nodr.vx0.5.vx_mean': 0.3106802903255448,
              'nodr.vx1.9.cot_mean': 3.274268466169245,
              'nodr.vx1.9.distance_sum': 0.02631548859539174,
              'nodr.vx1.9.energy_sum': 11.876132206770457,
              'nodr.vx1.9.qpos0_sum': 350.189100716736,
              'nodr.vx1.9.survival': 0.0,
              'nodr.vx1.9.vx_mean': NAN},
 'evaluate_policy': {'energy_sum': 31.476918665205304,
                     'qpos0_sum': 416.2417733790953,
                     'steps_sum': 11.0,
                     'survival': 0.0,
                     'vx_mean': NAN},
 'joystick': {'random.alive_sum': 59.0,
              'random.command_sum': 120.0,
              'random.done_sum': 29.0,
              'random.gait_mode_sum': 120.0,
              'random.mean_base_height': 0.24306027591228485,
              'random.mean_reward': 0.0014679485466331244,
              'random.mean_vx': -0.2135007530450821,
              'random.mean_vx_cmd': 1.0,
              'random.min_base_height': 0.21558649837970734,
              'random.qpos_sum': 758.3041442262224,
              'random.reward_sum': 0.11976024249452166,
              'random.survival_rate': 0.0,
              'random.vx_sum': -28.295539510785602,
              'zero.alive_sum': 71.0,
              'zero.command_sum': 35.3948730295524,
              'zero.done_sum': 37.0,
              'zero.gait_mode_sum': 0.0,
              'zero.mean_base_height': 0.23676206171512604,
              'zero.mean_reward': 0.024197878316044807,
              'zero.mean_vx': -0.1684870719909668,
              'zero.mean_vx_cmd': 0.2979075312614441,
              'zero.min_base_height': 0.21841727197170258,
              'zero.qpos_sum': 759.0028039329261,
              'zero.reward_sum': 2.5983009284100262,
              'zero.survival_rate': 0.0,
              'zero.vx_sum': -11.947407620376907},
 'scripted_mjx': {'alive_sum': 82.0,
                  'contacts_sum': 248.0,
                  'cot': 5.917013645172119,
                  'height_sum': 32.006672501564026,
                  'mean_vx': 0.20603719353675842,
                  'path_sum': 0.38203969970345497,
                  'pitch_sum': 5.5939110980252735,
                  'power_sum': 72413.81741333008,
                  'survival': 0.6666666666666666,
                  'vx_body_sum': 6.735071852308465,
                  'vy_body_sum': 6.828725463361479,
                  'wz_sum': -14.970996960997581}}
# Recorded at commit ade07eb (before the actors moved from eval/ to experts/ and the expert's tuning
# loops out of experts/scripted.py) with this module's __main__.
REF.update({
    'collect_policy': {'contacts_sum': 240.0,
                       'done_sum': 2.0,
                       'joint_torque_abs_sum': 1516.4370068246499,
                       'vx_sum': -5.758650250732899},
    'oracle_eval': {'vx0.5.energy_sum': 244.72632312106057,
                    'vx0.5.qpos0_sum': 433.77591446001406,
                    'vx0.5.steps_sum': 120.0,
                    'vx0.5.survival': 1.0,
                    'vx1.energy_sum': 4.8565543271737255,
                    'vx1.qpos0_sum': 383.44473959429524,
                    'vx1.steps_sum': 11.0,
                    'vx1.survival': 0.0},
    'scripted_mujoco': {'actions_sum': -60.0787006412599,
                        'alive_sum': 120.0,
                        'contacts_sum': 336.0,
                        'cot': 3.688442715799308,
                        'height_sum': 30.631325128467374,
                        'mean_vx': 0.18894758624215344,
                        'params.actions_sum': -187.03644422096033,
                        'params.alive_sum': 80.0,
                        'params.contacts_sum': 197.0,
                        'params.power_sum': 7861.293163015516,
                        'params.vx_body_sum': 9.448361506446634,
                        'path_sum': 0.5085805191801874,
                        'pitch_sum': -0.10369253521367575,
                        'power_sum': 12941.341575108658,
                        'saturation_sum': 0.8270833333333334,
                        'survival': 1.0,
                        'tune.cost0': 0.2171106186191053,
                        'tune.cost1': 0.6760974740992947,
                        'vx_body_sum': 15.737901120863398,
                        'vy_body_sum': 4.67968836388903,
                        'wz_sum': -2.301453442842402}})
# The evaluation's CoT divides by the torso's net displacement instead of its path length since
# issue 25, so its distance and CoT changed (the rollouts did not: energy, qpos, survival and speed
# are still the 8f736cd numbers). Recorded with eval_values() on an AMD EPYC (AVX2).
REF["evaluate"].update({'dr.vx1.cot_mean': 25.316892632234627,
                        'dr.vx1.distance_sum': 0.012937761620284361,
                        'nodr.vx0.5.cot_mean': 3.4221556717891417,
                        'nodr.vx0.5.distance_sum': 0.5163619881201642,
                        'nodr.vx1.9.cot_mean': 3.2758249853439265,
                        'nodr.vx1.9.distance_sum': 0.02630395064396063})


def _check(name: str, got: dict[str, float]) -> None:
    ref = REF[name]
    assert set(got) == set(ref)
    rel, atol = RTOL_CROSS_CPU.get(name, RTOL), ATOL_SUMS.get(name, ATOL)
    per_cpu = AFTER_TERMINATION.get(name, {})
    after = {k for pair in per_cpu.values() for k in pair}
    for k, v in ref.items():
        if k not in after:
            assert got[k] == pytest.approx(v, rel=rel, abs=atol, nan_ok=True), (name, k, got[k], v)
    if per_cpu:
        def matches(pair):
            return all(got[k] == (v if k.endswith("done_sum") else pytest.approx(v, rel=rel, abs=atol))
                       for k, v in pair.items())

        mine = {k: got[k] for k in sorted(after)}
        assert any(matches(p) for p in per_cpu.values()), (name, mine, "matches no CPU's references", per_cpu)


def collect_values() -> dict[str, float]:
    from specloco.data.collect import CollectConfig, _env_config, collect_arrays
    from specloco.env.config import override_config
    from specloco.env.joystick import BarkourJoystick

    env = BarkourJoystick(override_config(_env_config("mg"), EARLY_END))
    regimes, _ = collect_arrays(CollectConfig(trajectories=2, steps=30, seed=5), env=env)
    out = {}
    for r, d in regimes.items():
        out[f"{r}.vx_sum"] = float(d.signals["vx"].astype(np.float64).sum())
        out[f"{r}.base_height_mean"] = float(d.signals["base_height"].astype(np.float64).mean())
        out[f"{r}.joint_torque_abs_sum"] = float(np.abs(d.signals["joint_torque"].astype(np.float64)).sum())
        out[f"{r}.contacts_sum"] = float(d.contacts.sum())
        out[f"{r}.command_sum"] = float(d.command.astype(np.float64).sum())
        out[f"{r}.done_sum"] = float(d.done.sum())
    return out


def _eval_env():
    from specloco.env.config import default_config, override_config
    from specloco.env.joystick import BarkourJoystick

    return BarkourJoystick(override_config(default_config("mg"), {"push.enabled": False, **EARLY_END}))


def eval_values() -> dict[str, float]:
    from specloco.eval import rollout as ro
    from specloco.experts.actors import scripted_actor

    env = _eval_env()
    out = {}
    for tag, cfg in (
        ("nodr", ro.EvalConfig(setting="mg", speeds=(0.5, 1.9), rollouts=2, steps=60, warmup=10, seed=3)),
        ("dr", ro.EvalConfig(setting="mg", speeds=(1.0,), rollouts=2, steps=60, warmup=10, seed=4, dr=True)),
    ):
        run = ro.evaluate(scripted_actor(), cfg, env=env, progress=False)
        for s in run.result.speeds:
            p = f"{tag}.vx{s.cmd_vx:g}"
            out[f"{p}.survival"] = float(s.survival_rate)
            out[f"{p}.vx_mean"] = float(s.vx_mean)
            out[f"{p}.cot_mean"] = float(s.cot_mean)
            out[f"{p}.energy_sum"] = float(sum(r.energy for r in s.rollouts))
            out[f"{p}.distance_sum"] = float(sum(r.distance for r in s.rollouts))
        for (trace, qpos, _), s in zip(run.examples, run.result.speeds):
            out[f"{tag}.vx{s.cmd_vx:g}.qpos0_sum"] = float(qpos.astype(np.float64).sum())
    return out


def _policy_dir(tmp_dir):
    """An untrained network of the smoke preset written in the training stage's policy format."""
    from specloco.train import preset
    from specloco.train.checkpoints import save_policy_file
    from specloco.train.policy import network_meta
    from specloco.train.networks import initial_params

    cfg = preset("smoke")
    meta = {"network": network_meta(510, 12, cfg.policy_hidden_layer_sizes, cfg.value_hidden_layer_sizes,
                                    cfg.normalize_observations), "setting": "mg", "step": 0, "reward": "heuristic"}
    save_policy_file(tmp_dir / "policy.msgpack", initial_params(cfg, 510, 12, 0), meta)
    return tmp_dir


def policy_eval_values(tmp_dir) -> dict[str, float]:
    """A trained-policy actor (an untrained network in the training stage's format), sampled actions."""
    from specloco.eval import rollout as ro
    from specloco.experts.actors import policy_actor

    _policy_dir(tmp_dir)
    env = _eval_env()
    actor = policy_actor(tmp_dir, obs_size=env.observation_size, rollouts=2, stochastic=True)
    cfg = ro.EvalConfig(setting="mg", speeds=(1.0,), rollouts=2, steps=60, warmup=10, seed=6, stochastic=True)
    run = ro.evaluate(actor, cfg, env=env, progress=False)
    s = run.result.speeds[0]
    qpos = run.examples[0][1]
    return {"survival": float(s.survival_rate), "vx_mean": float(s.vx_mean),
            "energy_sum": float(sum(r.energy for r in s.rollouts)),
            "steps_sum": float(sum(r.steps for r in s.rollouts)), "qpos0_sum": float(qpos.astype(np.float64).sum())}


def oracle_eval_values(tmp_dir) -> dict[str, float]:
    """The oracle with a policy expert for the trot regime and the scripted expert elsewhere."""
    from specloco.eval import rollout as ro
    from specloco.experts.oracle import oracle_actor

    env = _eval_env()
    actor = oracle_actor({"trot": str(_policy_dir(tmp_dir))}, obs_size=env.observation_size, rollouts=2)
    cfg = ro.EvalConfig(setting="mg", speeds=(0.5, 1.0), rollouts=2, steps=60, warmup=10, seed=7)
    run = ro.evaluate(actor, cfg, env=env, progress=False)
    out = {}
    for s, (_, qpos, _) in zip(run.result.speeds, run.examples):
        p = f"vx{s.cmd_vx:g}"
        out[f"{p}.survival"] = float(s.survival_rate)
        out[f"{p}.energy_sum"] = float(sum(r.energy for r in s.rollouts))
        out[f"{p}.steps_sum"] = float(sum(r.steps for r in s.rollouts))
        out[f"{p}.qpos0_sum"] = float(qpos.astype(np.float64).sum())
    return out


def collect_policy_values(tmp_dir) -> dict[str, float]:
    """Collection with a policy expert (``policy:RUN_DIR``, the untrained network of ``_policy_dir``)."""
    from specloco.data.collect import CollectConfig, _env_config, collect_arrays
    from specloco.env.config import override_config
    from specloco.env.joystick import BarkourJoystick

    env = BarkourJoystick(override_config(_env_config("mg"), EARLY_END))
    config = CollectConfig(expert=f"policy:{_policy_dir(tmp_dir)}", regime="trot", trajectories=2, steps=30, seed=5)
    d = collect_arrays(config, env=env)[0]["trot"]
    return {"vx_sum": float(d.signals["vx"].astype(np.float64).sum()),
            "joint_torque_abs_sum": float(np.abs(d.signals["joint_torque"].astype(np.float64)).sum()),
            "contacts_sum": float(d.contacts.sum()), "done_sum": float(d.done.sum())}


def scripted_mujoco_values() -> dict[str, float]:
    """The MuJoCo C loops of the expert tools: the scripted expert, one explicit parameter vector
    per rollout (the tuner's path) and the tuner's cost of it."""
    import importlib.util
    from pathlib import Path

    from specloco.experts import scripted as S
    from specloco.experts import tuning as T
    from specloco.robot import load_model

    model = load_model()
    out = T.rollout(model, [0.5, 1.2, 1.9], steps=40, seed=1, n=3, perturb=0.2)
    res = {f"{k}_sum": float(np.asarray(out[k], np.float64).sum())
           for k in ("vx_body", "vy_body", "wz", "alive", "contacts", "height", "pitch", "power", "path",
                     "actions", "saturation")}
    s = T.summarize(out, warmup=10)
    res.update(survival=s["survival"], mean_vx=s["mean_vx"], cot=s["cot"])
    table = S.ParamTable.load()
    pvecs = np.stack([np.asarray(table.params_at(1, 1.0)), np.asarray(table.params_at(1, 1.4))])
    par = T.rollout_params(model, pvecs, 1, 1.0, steps=40, seed=2)
    res.update({f"params.{k}_sum": float(np.asarray(par[k], np.float64).sum())
                for k in ("vx_body", "alive", "contacts", "power", "actions")})
    path = Path(__file__).parents[2] / "scripts" / "tune_scripted.py"
    spec = importlib.util.spec_from_file_location("tune_scripted", path)
    tune = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tune)
    cost = tune.evaluate(model, pvecs, "trot", 1.0, 2, 120, 3, 0.3, w_steady=0.0)  # the cost before its sway term
    res.update({"tune.cost0": float(cost[0]), "tune.cost1": float(cost[1])})
    return res


def joystick_values() -> dict[str, float]:
    from specloco.env.config import default_config, override_config
    from specloco.env.joystick import BarkourJoystick, rollout
    from specloco.rewards import HeuristicReward

    env = BarkourJoystick(override_config(default_config("mg"), {"termination.min_height": 0.22}), HeuristicReward())
    out = {}
    for policy, kw in (("zero", {}), ("random", {"command": (1.0, 0.0, 0.0)})):
        res = rollout(env, policy, num_envs=3, steps=40, seed=2, dr=True, **kw)
        s = res.summary()
        for k in ("survival_rate", "mean_base_height", "min_base_height", "mean_vx", "mean_vx_cmd"):
            out[f"{policy}.{k}"] = float(s[k])
        out[f"{policy}.mean_reward"] = float(res.reward[res.alive].mean())
        # the raw arrays too, including the steps after a termination (--out writes them)
        out[f"{policy}.qpos_sum"] = float(res.qpos.astype(np.float64).sum())
        out[f"{policy}.done_sum"] = float(res.done.sum())
        out[f"{policy}.alive_sum"] = float(res.alive.sum())
        out[f"{policy}.reward_sum"] = float(res.reward.astype(np.float64).sum())
        out[f"{policy}.command_sum"] = float(res.command.astype(np.float64).sum())
        out[f"{policy}.gait_mode_sum"] = float(res.gait_mode.sum())
        out[f"{policy}.vx_sum"] = float(res.signals["vx"].astype(np.float64).sum())
    return out


def scripted_mjx_values() -> dict[str, float]:
    from specloco.experts import tuning as T
    from specloco.robot import load_model

    out = T.rollout(load_model(), [2.5, 3.0, 0.2], steps=40, seed=1, n=3, perturb=0.5, engine="mjx")
    res = {f"{k}_sum": float(np.asarray(out[k], np.float64).sum())
           for k in ("vx_body", "vy_body", "wz", "alive", "contacts", "height", "pitch", "power", "path")}
    s = T.summarize(out, warmup=10)
    res.update(survival=s["survival"], mean_vx=s["mean_vx"], cot=s["cot"])
    return res


# Every MJX case compiles for 30-50 s on 2 cores: they run in `make test-slow` (CI runs both), which
# keeps `make test` inside its budget (pyproject.toml, suite_budgets); the MuJoCo C case stays fast.
_NEEDS_DIR = (policy_eval_values, oracle_eval_values, collect_policy_values)  # they write a policy folder
_SLOW = pytest.mark.slow


@pytest.mark.parametrize("name, values", [
    pytest.param("collect", collect_values, marks=_SLOW),
    pytest.param("evaluate", eval_values, marks=_SLOW),
    pytest.param("evaluate_policy", policy_eval_values, marks=_SLOW),
    pytest.param("joystick", joystick_values, marks=_SLOW),
    pytest.param("scripted_mjx", scripted_mjx_values, marks=_SLOW),
    ("scripted_mujoco", scripted_mujoco_values),
    pytest.param("oracle_eval", oracle_eval_values, marks=_SLOW),
    pytest.param("collect_policy", collect_policy_values, marks=_SLOW),
])
def test_numbers(name, values, tmp_path):
    _check(name, values(tmp_path) if values in _NEEDS_DIR else values())


if __name__ == "__main__":  # print the values (how REF was recorded)
    import pprint
    import tempfile

    from specloco.experts import scripted

    scripted.PARAMS_PATH = PINNED_PARAMS
    with tempfile.TemporaryDirectory() as tmp:
        dirs = [Path(tmp) / n for n in ("policy", "oracle", "collect")]
        for d in dirs:
            d.mkdir()
        pprint.pprint({"collect": collect_values(), "evaluate": eval_values(),
                       "evaluate_policy": policy_eval_values(dirs[0]), "joystick": joystick_values(),
                       "scripted_mjx": scripted_mjx_values(), "scripted_mujoco": scripted_mujoco_values(),
                       "oracle_eval": oracle_eval_values(dirs[1]), "collect_policy": collect_policy_values(dirs[2])},
                      width=120)
