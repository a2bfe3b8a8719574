"""The bundled distilled policies (``distilled:mg`` and ``distilled:ga`` =
``src/specloco/experts/distilled/<setting>``) for real, and the provenance of every bundled artefact
(issue 27, part 2).

Fast: each policy loads through ``resolve_actor("distilled", ...)`` (interface hash checked, the file's
parameters applied) and acts with the right shapes; its provenance records the commit that bundled it
and a command today's ``specloco`` parser accepts and that, with today's defaults, is the recipe the
bundle's config.yaml records; the fitted spec sets' recorded command is one ``scripts/fit_bundled.py``
accepts. Slow: the policy evaluated at 0.5, 1.0 and
1.6 m/s (10 rollouts x 500 steps, seed 777, the bundle's evaluation protocol) survives every rollout
and succeeds in >= 90 % of them.
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib.util
import json
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import pytest
import yaml

from specloco.env.config import config_dict, default_config
from specloco.experts import reference
from specloco.train.init import interface_hash

REPO = Path(__file__).resolve().parents[2]
SETTINGS = ("mg", "ga")
"""The settings a distilled policy is bundled for."""


def _provenance(setting: str = "mg") -> dict:
    return json.loads((reference.DISTILLED_DIR / setting / "provenance.json").read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def env():
    from specloco.eval.rollout import make_env

    return make_env("mg")


@pytest.mark.parametrize("setting", SETTINGS)
def test_the_bundled_policy_loads_checks_its_interface_and_acts(setting):
    from specloco.eval.rollout import make_env

    env = make_env(setting)
    assert reference.distilled_policy(setting) == reference.DISTILLED_DIR / setting  # checks the env interface
    assert _provenance(setting)["interface_sha256"] == interface_hash(config_dict(default_config(setting)))
    n = 3
    actor = reference.resolve_actor(f"distilled:{setting}", obs_size=env.observation_size, rollouts=n)
    assert actor.kind == "policy" and actor.setting == setting and actor.name == reference.DISTILLED_NAME
    assert actor.meta["deterministic"] is True and actor.meta["policy_step"] == _provenance(setting)["steps"]
    obs = jax.random.normal(jax.random.PRNGKey(0), (n, env.observation_size))
    state = type("S", (), {"obs": obs})()
    carry = actor.init(actor.consts, jax.random.split(jax.random.PRNGKey(1), n), jnp.zeros((n, 3)), state)
    carry, act = actor.act(actor.consts, carry, state, None)
    act = np.asarray(act)
    assert act.shape == (n, env.action_size) == (n, 12) and act.dtype == np.float32
    assert np.all(np.isfinite(act)) and np.all(np.abs(act) <= 1.0)  # tanh-squashed mean actions
    assert np.ptp(act, axis=0).max() > 0  # the observations reach the actions
    # (that the hoisted actor equals load_policy on the same file: tests/eval/test_rollout.py)


@pytest.mark.parametrize("setting", SETTINGS)
def test_the_distilled_provenance_records_its_commit_and_a_command_the_cli_accepts(setting):
    doc = _provenance(setting)
    commit = doc.get("commit")  # scripts/bundle_distilled.py's bundle_commit(), or the honest unknown
    found = re.fullmatch(r"([0-9a-f]{40})(\+changes)?", str(commit))
    assert found or str(commit).startswith("unknown ("), commit
    if found and shutil.which("git") and (REPO / ".git").exists():
        def git(*args):
            return subprocess.run(["git", "-C", str(REPO), *args], capture_output=True, text=True)

        if git("rev-parse", "--is-shallow-repository").stdout.strip() != "true":  # a shallow clone may lack it
            assert git("cat-file", "-t", found[1]).stdout.strip() == "commit", f"{commit}: no such commit here"
    words = shlex.split(doc["command"])
    assert words[:2] == ["specloco", "distill"], doc["command"]
    from specloco.cli import build_parser
    from specloco.distill.cli import LOOP_FLAGS, STAGE_FLAGS
    from specloco.distill.config import DaggerConfig, DistillConfig

    args = _parse(build_parser(), [w.replace("RUN_DIR", "/nonexistent/run") for w in words[1:]], doc["command"])
    assert args.command == "distill" and args.out == "/nonexistent/run" and args.resume is None
    # what `specloco distill` builds from these arguments today is the recipe the bundled run recorded
    cfg = DistillConfig(**STAGE_FLAGS.values(args), setting=args.setting,
                        dagger=DaggerConfig(**LOOP_FLAGS.values(args)))
    recorded = yaml.safe_load((reference.DISTILLED_DIR / setting / "config.yaml").read_text(encoding="utf-8"))["distill"]
    assert dataclasses.asdict(cfg) == recorded and cfg.setting == setting
    assert cfg.dagger.seed == doc["seed"]


def _parse(parser: argparse.ArgumentParser, argv: list[str], text: str) -> argparse.Namespace:
    try:
        return parser.parse_args(argv)
    except SystemExit as err:  # argparse's error exit (its message is on stderr)
        pytest.fail(f"the recorded command is not one the CLI accepts today (exit {err.code}): {text}")


class _Parsed(Exception):
    def __init__(self, namespace):
        self.namespace = namespace


def _fit_bundled_args(argv: list[str], monkeypatch) -> argparse.Namespace:
    """``scripts/fit_bundled.py``'s own argparse parser applied to ``argv`` (its main() builds the
    parser and parses first; it is stopped right there, before any collection)."""
    spec = importlib.util.spec_from_file_location("fit_bundled", REPO / "scripts" / "fit_bundled.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    real = argparse.ArgumentParser.parse_args

    def parse_then_stop(self, args=None, namespace=None):
        raise _Parsed(real(self, args, namespace))

    monkeypatch.setattr(argparse.ArgumentParser, "parse_args", parse_then_stop)
    monkeypatch.setattr(sys, "argv", ["fit_bundled.py", *argv])
    with pytest.raises(_Parsed) as parsed:
        mod.main()
    return parsed.value.namespace


FITTED = sorted(p.stem for p in (REPO / "src" / "specloco" / "specs").glob("*-fitted.yaml"))


@pytest.mark.parametrize("name", FITTED)
def test_a_fitted_set_records_a_command_fit_bundled_accepts(name, monkeypatch):
    from specloco.stl import load_spec_set

    meta = load_spec_set(name).metadata
    prefix = "scripted-expert data made by: "
    for section in ("fit", "filter"):
        made_by = meta[section]["data_path"]
        assert made_by.startswith(prefix), (section, made_by)
        words = shlex.split(made_by[len(prefix):])
        assert words[:2] == ["python", "scripts/fit_bundled.py"], made_by
        try:
            args = _fit_bundled_args(words[2:], monkeypatch)
        except SystemExit as err:
            pytest.fail(f"{name}: scripts/fit_bundled.py does not accept its recorded command (exit {err.code}): "
                        f"{made_by}")
        assert args.names is None or name.removesuffix("-fitted") in args.names
        if section == "fit":  # the data it describes: that many trajectories per regime
            assert set(meta["fit"]["regimes"].values()) == {args.trajectories}, meta["fit"]["regimes"]


def test_fit_bundled_refuses_a_command_it_does_not_know(monkeypatch):  # the check above can fail
    with pytest.raises(SystemExit):
        _fit_bundled_args(["--trajectories", "50", "--no-such-flag"], monkeypatch)


@pytest.mark.slow
def test_the_bundled_policy_walks_at_its_evaluated_speeds(env):
    """10 rollouts x 500 steps per speed with seed 777 (the bundle's protocol, 10 of its 20 rollouts):
    every rollout survives and >= 90 % succeed at 0.5, 1.0 and 1.6 m/s (the bundle's own evaluation:
    100 % and 100 % there)."""
    from specloco.eval.rollout import EvalConfig, evaluate

    speeds = (0.5, 1.0, 1.6)
    cfg = EvalConfig(setting="mg", speeds=speeds, rollouts=10, steps=500, seed=777)
    protocol = _provenance()["evaluation"]["protocol"]
    assert (cfg.warmup, cfg.init_noise, cfg.dr, cfg.stochastic) == (
        protocol["warmup"], protocol["init_joint_noise_rad"], protocol["domain_randomization"],
        not protocol["deterministic"])
    actor = reference.resolve_actor("distilled", obs_size=env.observation_size, rollouts=cfg.rollouts)
    result = evaluate(actor, cfg, env=env, progress=False).result
    got = {s.cmd_vx: (s.survival_rate, s.success_rate, s.n_rollouts) for s in result.speeds}
    print(got)
    assert sorted(got) == list(speeds)
    for vx, (survival, success, n) in got.items():
        assert n == 10, (vx, n)
        assert survival == 1.0, (vx, got)
        assert success >= 0.9, (vx, got)
