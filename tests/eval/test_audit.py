"""``specloco audit``: the verdict logic, the scores' termination handling, typed errors, the CLI's exit
codes and (one small MJX audit, compiled once for the module) the reward's ranking of stand / fall."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from specloco.cli import main
from specloco.eval import audit as au
from specloco.eval.audit import AuditConfig, AuditError, AuditResult, Score, judge, judge_speed, score_rollouts


# ------------------------------------------------------------------------------------------------
# pure parts


def test_judge_on_a_hand_made_table():
    table = {
        0.5: {"expert": 0.010, "stand": -0.002, "fall": -0.006},
        1.0: {"expert": 0.004, "slow_0.5x": 0.007, "stand": 0.0},
        2.1: {"expert": -0.001, "stand": 0.003},
    }
    verdicts, passed, summary = judge(table, tracks={2.1: False}, reasons={2.1: "expert too slow"})
    v05, v10, v21 = verdicts
    # 0.5: expert 0.010, best other stand -0.002 -> margin 0.010 - (-0.002) = 0.012
    assert v05.status == "pass" and v05.runner_up == "stand" and v05.expert_rank == 1
    assert v05.margin == pytest.approx(0.012)
    # 1.0: slow_0.5x 0.007 beats the expert's 0.004 -> margin 0.004 - 0.007 = -0.003, rank 2
    assert v10.status == "fail" and v10.runner_up == "slow_0.5x" and v10.expert_rank == 2
    assert v10.margin == pytest.approx(-0.003) and "slow_0.5x" in v10.reason
    # 2.1: stand wins, but the expert does not track it: reported, not counted
    assert v21.status == "untracked" and v21.reason == "expert too slow" and v21.margin == pytest.approx(-0.004)
    assert not passed and "FAIL at 1 of 2 tracked speeds (1 m/s)" in summary and "left out" in summary

    verdicts, passed, summary = judge({k: table[k] for k in (0.5, 2.1)}, tracks={2.1: False})
    assert passed and summary.startswith("PASS") and "0.012 at 0.5 m/s (over stand)" in summary


def test_judge_ties_fail_and_no_tracked_speed_is_no_pass():
    v = judge_speed(1.0, {"expert": 0.01, "stand": 0.01, "fall": -1.0})
    assert v.status == "fail" and v.margin == 0 and v.expert_rank == 2 and "ties" in v.reason
    _, passed, summary = judge({1.0: {"expert": 1.0, "stand": 0.0}}, tracks={1.0: False})
    assert not passed and "tracks none" in summary
    with pytest.raises(AuditError, match="nothing to rank"):
        judge_speed(1.0, {"expert": 0.0})


def test_score_counts_the_terminating_step_and_nothing_after():
    # 2 rollouts x 4 steps; rollout 1 terminates at step 1 (reward -1.6 there, frozen after)
    reward = np.array([[0.1, 0.1], [0.1, -1.6], [0.1, -1.6], [0.1, -1.6]])
    alive = np.array([[1, 1], [1, 1], [1, 0], [1, 0]], bool)
    done = np.array([[0, 0], [0, 1], [0, 0], [0, 0]], bool)
    terms = {"stl_group/tracking": np.array([[1.0, 0.5], [1.0, -0.5], [1.0, 9.0], [1.0, 9.0]])}
    vx = np.array([[0.0, 0.0], [1.0, 0.2], [1.0, 0.2], [1.0, 0.2]])
    s = score_rollouts("x", 1.0, reward=reward, alive=alive, done=done, terms=terms, vx=vx, warmup=1, discounting=0.5)
    # per rollout: 0.4 / 4 = 0.1 and (0.1 - 1.6) / 4 = -0.375 -> mean -0.1375
    assert s.reward == pytest.approx(-0.1375) and s.reward_std == pytest.approx(0.2375)
    assert s.terms["stl_group/tracking"] == pytest.approx((1.0 + 0.0) / 2)  # rollout 1: (0.5 - 0.5) / 2 steps
    assert s.terminated == 0.5 and s.steps_to_termination == 2 and s.alive_fraction == pytest.approx((1 + 0.5) / 2)
    assert s.mean_vx == pytest.approx((1.0 + 0.2) / 2) and s.success_rate == 0.5
    # discounted: rollout 0: 0.1 (1 + .5 + .25 + .125) = 0.1875; rollout 1: 0.1 - 0.8 = -0.7
    assert s.discounted_return == pytest.approx((0.1875 - 0.7) / 2)
    # value: mean over the steps alive of G_t = r_t + 0.5 G_{t+1}. Rollout 0: G = 0.1875, 0.175, 0.15,
    # 0.1 -> mean 0.153125; rollout 1 (alive at steps 0, 1): G_1 = -1.6, G_0 = 0.1 - 0.8 = -0.7 -> -1.15
    assert s.value == pytest.approx((0.153125 - 1.15) / 2)


def test_behaviour_names_and_errors():
    assert au.behaviour_names("ga") == ("expert", "stand", "slow_0.5x", "fast_1.5x", "slow_0.8x", "fast_1.2x",
                                         "backwards", "fall")
    assert au.behaviour_names("mg")[-3:] == ("other_gait:walking_trot", "other_gait:trot", "other_gait:bound")
    assert au.resolve_behaviours(["stand", "fall"], "mg") == ("expert", "stand", "fall")
    with pytest.raises(AuditError, match=r"unknown behaviour 'jump'.*valid in setting 'mg': expert, stand"):
        au.resolve_behaviours(["stand", "jump"], "mg")
    with pytest.raises(AuditError, match="gait-aware setting only"):
        au.resolve_behaviours(["other_gait:trot"], "ga")
    with pytest.raises(AuditError, match="given twice"):
        au.resolve_behaviours(["stand", "stand"], "mg")
    with pytest.raises(AuditError, match="besides 'expert'"):
        au.resolve_behaviours(["expert"], "mg")
    for kw, match in (({"speeds": (1.0, 0.0)}, "speed 0 m/s"), ({"speeds": (-1.0,)}, "speed -1 m/s"),
                      ({"steps": 40, "warmup": 50}, "must exceed the warm-up"), ({"rollouts": 0}, "rollouts")):
        with pytest.raises(AuditError, match=match):
            AuditConfig(**kw)
    assert au.reward_reference("human-mg-fitted") == "stl:human-mg-fitted"
    assert au.reward_reference("heuristic") == "heuristic" and au.reward_reference("code:r.py") == "code:r.py"


def test_trained_policies_are_behaviours_scored_but_not_ranked(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    # canonical names: a policy by its directory, distilled by its setting
    assert au.resolve_behaviours(["stand", f"policy:{run}", "distilled"], "mg") == (
        "expert", "stand", f"policy:{run}", "distilled:mg")
    with pytest.raises(AuditError, match=r"behaviour 'policy:.*nope'.*no directory"):
        au.resolve_behaviours(["stand", f"policy:{tmp_path / 'nope'}"], "mg")
    with pytest.raises(AuditError, match="needs a training run directory"):
        au.resolve_behaviours(["stand", "policy:"], "mg")
    with pytest.raises(AuditError, match="besides 'expert'"):  # a policy alone ranks the expert against nothing
        au.resolve_behaviours(["distilled"], "mg")
    # the best value of all, yet not the runner-up: a policy is not part of the verdict
    here = [_score("expert", 1.0, 0.01), _score("stand", 1.0, -0.01), _score("distilled:mg", 1.0, 0.5)]
    assert au.ranked_values(here, track_min_success=0.5) == {"expert": 0.2, "stand": -0.2}


def test_noisy_actor_adds_clipped_gaussian_noise_from_the_step_key():
    import jax
    import jax.numpy as jnp

    from specloco.env import rollout as engine

    class State:
        obs = jnp.zeros((2000, 5))

    inner = engine.constant_actor(np.array([0.0, 0.9] + [0.0] * 10, np.float32))
    a, b = engine.noisy_actor(inner, 0.2), engine.noisy_actor(inner, 0.05)
    assert a.signature == b.signature == ("action_noise", ("constant", 12))  # one compile for every std
    key = jax.random.PRNGKey(3)
    _, x = a.act(a.consts, None, State(), key)
    x = np.asarray(x)
    assert x.shape == (2000, 12) and np.all(np.abs(x) <= 1.0)
    # about 0: N(0, 0.2²) unclipped; about 0.9: clipped at 1, so the mean falls short of 0.9 and the std of 0.2
    assert abs(x[:, 0].mean()) < 0.02 and abs(x[:, 0].std() - 0.2) < 0.01
    assert x[:, 1].max() == 1.0 and x[:, 1].mean() < 0.9 and x[:, 1].std() < 0.19
    _, again = a.act(a.consts, None, State(), key)
    np.testing.assert_array_equal(x, np.asarray(again))  # the step key decides the noise
    with pytest.raises(AuditError, match="action_noise must be a std in"):
        AuditConfig(action_noise=1.5)
    assert AuditConfig(action_noise=0.2).protocol()["action_noise_std"] == 0.2


def test_command_scaled_actor_sees_the_scaled_command_and_the_env_keeps_its_own():
    import dataclasses

    import jax.numpy as jnp

    from specloco.env import rollout as engine

    @dataclasses.dataclass(frozen=True)
    class FakeState:
        obs: jnp.ndarray
        info: dict

        def replace(self, **kw):
            return dataclasses.replace(self, **kw)

    seen = {}

    def init(consts, keys, commands, state):
        seen["init"] = commands
        return consts

    def act(consts, carry, state, key):
        seen["act"] = state.info["command"]
        return carry, jnp.zeros((state.obs.shape[0], 12)) + consts

    inner = engine.Controller(init, act, consts=jnp.float32(3.0), signature=("fake",))
    cmds = jnp.array([[1.0, 0.0, 0.0], [2.0, 0.1, 0.0]])
    state = FakeState(jnp.zeros((2, 5)), {"command": cmds})
    half, back = engine.command_scaled_actor(inner, 0.5), engine.command_scaled_actor(inner, (-1.0, 1.0, 1.0))
    assert half.signature == back.signature == ("command_scaled", ("fake",))  # one compile for every scale
    carry = half.init(half.consts, None, cmds, state)
    _, action = half.act(half.consts, carry, state, None)
    assert np.allclose(seen["init"], cmds * 0.5) and np.allclose(seen["act"], cmds * 0.5)
    assert np.allclose(state.info["command"], cmds) and np.allclose(action, 3.0)
    back.act(back.consts, carry, state, None)
    assert np.allclose(seen["act"], [[-1.0, 0.0, 0.0], [-2.0, 0.1, 0.0]])
    const = engine.constant_actor(au.FALL_ACTION)
    _, a = const.act(const.consts, None, state, None)
    assert a.shape == (2, 12) and np.allclose(a[1], au.FALL_ACTION)
    assert const.signature == engine.constant_actor(np.zeros(12)).signature  # stand and fall share a compile


def _score(b, v, r, **kw):
    base = dict(controller_vx=v, gait="trot", reward_std=0.0, terms={"stl_group/safety": 0.5}, alive_fraction=1.0,
                terminated=0.0, steps_to_termination=None, mean_vx=v, success_rate=1.0, discounted_return=r * 20,
                value=r * 20)
    return Score(behaviour=b, cmd_vx=v, reward=r, **{**base, **kw})


def _hand_made(passed: bool) -> AuditResult:
    speeds = (1.0, 2.1)
    scores = (_score("expert", 1.0, 0.01), _score("stand", 1.0, 0.02 if not passed else -0.01, controller_vx=None),
              _score("expert", 2.1, 0.0, mean_vx=1.7, success_rate=0.0), _score("stand", 2.1, 0.001, mean_vx=math.nan))
    table = {v: {s.behaviour: s.value for s in scores if s.cmd_vx == v} for v in speeds}
    verdicts, ok, summary = judge(table, {2.1: False}, {2.1: "the expert does not track 2.1 m/s itself"})
    return AuditResult(reward="stl:x", reward_name="stl:x", setting="mg", behaviours=("expert", "stand"), speeds=speeds,
                       scores=scores, verdicts=verdicts, passed=ok, summary=summary, term_names=("stl_group/safety",),
                       protocol={"rollouts": 2, "steps": 60, "seed": 0})


def test_tracking_weight_options_scale_the_termination_penalty_with_the_weights():
    # defaults w = (1, 1, 1), penalty 1.6: w_tracking 3 -> sum 5, penalty 1.6 * 5 / 3 = 2.667
    assert au.tracking_weight_options("stl:human-mg-fitted", 3.0) == {"weights.tracking": 3.0,
                                                                      "termination_penalty": 2.667}
    # w_tracking 1 changes nothing; other chosen options are kept and enter the sum (pattern 0.5:
    # sum 2.5 -> 4.5 at w 3, penalty 2 * 4.5 / 2.5 = 3.6)
    assert au.tracking_weight_options("stl:human-mg-fitted", 1.0)["termination_penalty"] == 1.6
    got = au.tracking_weight_options("stl:human-mg-fitted", 3.0, {"weights.pattern": 0.5, "termination_penalty": 2.0})
    assert got == {"weights.pattern": 0.5, "weights.tracking": 3.0, "termination_penalty": 3.6}


def test_calibration_takes_the_smallest_weight_that_passes(monkeypatch):
    seen = []

    def fake_audit(ref, setting, config, progress=False):
        w = config.reward_overrides["weights.tracking"]
        seen.append((ref, setting, w, config.reward_overrides["termination_penalty"]))
        return _hand_made(passed=w >= 2.0)

    monkeypatch.setattr(au, "audit_reward", fake_audit)
    cal = au.calibrate_tracking_weight("paper-qwen36-ga-fitted", "ga")
    assert [s[2] for s in seen] == [1.0, 2.0] and cal.weight == 2.0 and cal.passed
    assert seen[0][:2] == ("stl:paper-qwen36-ga-fitted", "ga") and seen[1][3] == pytest.approx(1.6 * 4 / 3, abs=1e-3)
    assert "w = 1: fail; w = 2: pass" in cal.note() and "`weights.tracking: 2`" in cal.note()
    monkeypatch.setattr(au, "audit_reward", lambda *a, **k: _hand_made(passed=False))
    none = au.calibrate_tracking_weight("stl:paper-qwen36-ga-fitted", "ga")
    assert not none.passed and none.weight == 3.0 and len(none.tried) == 3 and "no weight tried passes" in none.note()
    monkeypatch.setattr(au, "audit_reward", lambda *a, **k: _hand_made(passed=True))
    first = au.calibrate_tracking_weight("stl:human-mg-fitted", "mg")
    assert first.weight == 1.0 and first.note().startswith("Tracking weight: the default")
    with pytest.raises(AuditError, match="needs an STL reward, got 'heuristic'"):
        au.calibrate_tracking_weight("heuristic", "mg")


def test_result_json_markdown_and_plot(tmp_path):
    res = _hand_made(passed=False)
    paths = au.write_audit_dir(res, tmp_path / "a")
    d = json.loads(paths["json"].read_text())
    assert d["schema"] == "specloco.audit/1" and d["passed"] is False
    assert AuditResult.read_json(paths["json"]).to_dict() == res.to_dict()
    assert paths["plot"].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    md = paths["markdown"].read_text()
    assert "| stand | **+0.4000** | **+0.0200** |" in md  # the value (r * 20 here) ranks: bold
    assert "| stand | +0.0200 | +0.0010 |" in md and "untracked" in md and "stl_group/safety" in md
    assert res.matrix("reward").shape == (2, 2) and res.matrix("stl_group/safety")[0, 0] == 0.5


def test_compact_markdown_and_the_files_of_a_stem(tmp_path):
    res = _hand_made(passed=False)
    compact = res.to_markdown(title="X", level=3, detail=False)
    assert compact.startswith("### X\n\n**FAIL at 1 of 1 tracked speeds (1 m/s)")
    assert "#### Reward per step" in compact and "#### Verdict per speed" in compact
    assert "stl_group/safety" not in compact and "Share of the budget alive" not in compact
    paths = au.write_audit_files(res, tmp_path / "specs" / "gpt55.H10.audit")
    assert sorted(p.name for p in paths.values()) == ["gpt55.H10.audit.json", "gpt55.H10.audit.md",
                                                      "gpt55.H10.audit.png"]
    assert paths == au.audit_files(tmp_path / "specs" / "gpt55.H10.audit")
    assert AuditResult.read_json(paths["json"]).summary == res.summary


def test_append_audit_to_a_filter_report():
    report = "# Filter report: x\n\n- Kept 2 of 3 specs\n\n| Spec | Decision |\n|---|---|\n| `a` | kept |\n"
    res = _hand_made(passed=False)
    out = au.append_audit(report, res)
    # the filter report unchanged, then one blank line and the audit under "## Reward audit"
    assert out.startswith(report + "\n## Reward audit\n\n**FAIL at 1 of 1 tracked speeds")
    assert out.count("## Reward audit\n") == 1 and out.endswith("\n")
    assert "### Value" in out and "| stand | **+0.4000** | **+0.0200** |" in out
    assert "### Reward per step" in out and "| stand | +0.0200 | +0.0010 |" in out
    assert "### Term `stl_group/safety`" in out  # the full audit, every term
    # appending again (a re-run) replaces the section: the same text
    assert au.append_audit(out, res) == out
    passed = au.append_audit(out, _hand_made(passed=True))
    assert passed.startswith(report) and passed.count("## Reward audit\n") == 1 and "**PASS:" in passed
    assert au.append_audit("", res).startswith("## Reward audit\n")


def test_report_finds_the_audit_beside_the_evaluated_spec_set(tmp_path):
    from specloco.eval.metrics import EvalResult, SpeedResult
    from specloco.eval.report import ReportConfig, build_report

    specs = tmp_path / "run" / "mg" / "specs"
    specs.mkdir(parents=True)
    (specs / "gpt55.H10.filtered.yaml").write_text("not read by the report\n")
    au.write_audit_files(_hand_made(passed=False), specs / "gpt55.H10.audit")
    speed = SpeedResult(cmd_vx=1.0, n_rollouts=1, cot_mean=1.0, cot_std=0.0, n_cot_valid=1, survival_rate=1.0,
                        success_rate=1.0, vx_mean=1.0, vx_std=0.0, energy_mean=1.0, distance_mean=1.0, steps_mean=60.0)
    ev = tmp_path / "run" / "mg" / "eval" / "gpt55-H10"
    ev.mkdir(parents=True)
    EvalResult("GPT-MG", "mg", (speed,), horizon=10, spec_set=str(specs / "gpt55.H10.filtered.yaml")).write_json(
        ev / "metrics.json")
    out = tmp_path / "run" / "report"
    md = build_report([ev], out, config=ReportConfig(gait_speeds=(), video=False)).read_text()
    assert "## Reward audit" in md and "### ⚠ GPT-MG (mg, H = 10)" in md and "**FAIL at 1 of 1 tracked speeds" in md
    assert "[mg/specs/gpt55.H10.audit.md](../mg/specs/gpt55.H10.audit.md)" in md
    assert (out / "plots" / "audit_gpt-mg-mg-h-10.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "Reward audit" in (out / "report.html").read_text()
    # given explicitly (as specloco run does): only those, under their labels; none: no section
    md2 = build_report([ev], out, config=ReportConfig(gait_speeds=(), video=False),
                       audits=[("label A", specs / "gpt55.H10.audit.json")]).read_text()
    assert "### ⚠ label A" in md2 and "GPT-MG (mg, H = 10)\n" not in md2
    assert "Reward audit" not in build_report([ev], out, config=ReportConfig(gait_speeds=(), video=False),
                                              audits=[]).read_text()


def test_cli_strict_exit_codes(tmp_path, monkeypatch, capsys):
    for passed, strict, code in ((True, True, 0), (False, False, 0), (False, True, 1)):
        monkeypatch.setattr(au, "audit_reward", lambda *a, _p=passed, **k: _hand_made(_p))
        out = tmp_path / f"{passed}{strict}"
        assert main(["audit", "human-mg-fitted", "--out", str(out)] + ["--strict"] * strict) == code
        err = capsys.readouterr().err
        assert (out / "audit.json").is_file() and (out / "audit.png").is_file() and (out / "audit.md").is_file()
        if not passed:
            assert ("error: reward audit failed" if strict else "warning: FAIL") in err


@pytest.mark.parametrize("argv, match", [
    (["human-mg-fitted", "--behaviours", "stand,jump"], "unknown behaviour 'jump'"),
    (["human-mg-fitted", "--speeds", "0,1"], "speed 0 m/s"),
    (["human-mg-fitted", "--speeds", "1,fast"], "'fast' is not a number"),
    (["no-such-spec-set"], "no-such-spec-set"),
    (["--reward", "heuristic"], "--setting"),
    (["human-mg-fitted", "--setting", "ga"], "setting 'mg'"),
    (["human-mg-fitted", "--reward", "heuristic"], "only one of"),
    ([], "give one reward"),
    (["human-mg-fitted", "--reward-set", "nope=1"], "nope"),
    (["--run", "/no/such/run"], "not a run directory"),
])
def test_cli_bad_input_exits_2(argv, match, capsys, tmp_path):
    assert main(["audit", *argv, "--out", str(tmp_path / "a")]) == 2
    assert match in capsys.readouterr().err
    assert not (tmp_path / "a").exists()


# ------------------------------------------------------------------------------------------------
# one small audit in MJX (compiled once for the module: the trot controller and the constant action;
# about 35 s from JAX's persistent compilation cache, about 130 s cold on a loaded 2-core CPU: slow)

SMALL = AuditConfig(speeds=(1.0, 1.3), rollouts=2, steps=60, warmup=10, behaviours=("stand", "fall"))


@pytest.fixture(scope="module")
def small_audit():
    return au.audit_reward("stl:human-mg-fitted", "mg", SMALL)


@pytest.mark.slow
def test_small_audit_structure_and_ranking(small_audit, tmp_path):
    res = small_audit
    assert res.behaviours == ("expert", "stand", "fall") and res.speeds == (1.0, 1.3)
    assert [(s.behaviour, s.cmd_vx) for s in res.scores] == [(b, v) for v in (1.0, 1.3) for b in res.behaviours]
    assert res.term_names == ("stl_group/safety", "stl_group/tracking", "stl_group/pattern")
    d = json.loads(au.write_audit_dir(res, tmp_path)["json"].read_text())
    assert {"schema", "reward", "setting", "passed", "summary", "verdicts", "scores", "protocol", "reward_config",
            "train"} <= set(d)
    assert d["train"]["domain_randomization"] is False and d["train"]["env_overrides"] == {"push.enabled": False}
    assert d["reward_config"]["ref"] == "stl:human-mg-fitted"
    first = d["scores"][0]
    assert first["behaviour"] == "expert" and first["gait"] == "trot" and set(first["terms"]) == set(res.term_names)
    assert [v["cmd_vx"] for v in d["verdicts"]] == [1.0, 1.3]

    expert, stand, fall = (res.score(b, 1.0) for b in ("expert", "stand", "fall"))
    assert stand.reward < expert.reward and stand.value < expert.value and fall.value < expert.value
    assert expert.terminated == 0 and stand.terminated == 0 and expert.alive_fraction == 1
    # the crouch falls at once, reproducibly
    assert fall.terminated == 1 and fall.steps_to_termination <= 10


def test_a_wrong_speed_that_moves_within_the_band_is_not_ranked():
    # at 1.9 m/s the scripted bound tops out below 1.8: fast_1.2x (commanded 2.28) moves inside the band
    # (success 1.0) and is left out; slow_0.8x moves outside it (success 0.0) and is ranked, as are stand
    # and backwards whatever their success
    here = [_score("expert", 1.9, 0.01), _score("fast_1.2x", 1.9, 0.02, success_rate=1.0),
            _score("slow_0.8x", 1.9, 0.005, success_rate=0.0), _score("stand", 1.9, -0.01, success_rate=0.0),
            _score("backwards", 1.9, -0.02, success_rate=0.0)]
    ranked = au.ranked_values(here, track_min_success=0.5)
    assert ranked == {"expert": 0.2, "slow_0.8x": 0.1, "stand": -0.2, "backwards": -0.4}
    assert au.ranked_values([*here[:1], _score("fast_1.2x", 1.9, 0.02, success_rate=0.25)], 0.5) == {
        "expert": 0.2, "fast_1.2x": 0.4}  # a quarter of its rollouts in the band: below 0.5, ranked
