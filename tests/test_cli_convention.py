"""The one CLI convention every subcommand follows (specloco._cli): a quick start, one --setting type,
every default in --help with examples of the command itself, errors in the user's flags, one rule for
output paths, rich tables not cut in a pipe."""

from __future__ import annotations

import argparse
import json
import os
import re
import shlex
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from specloco import _cli
from specloco._cli import HelpFormatter, UsageError, name_flags, output_path, setting, settings_or_both
from specloco.cli import build_parser, main, policy_path
from specloco.vocab import Setting

SRC = Path(__file__).resolve().parents[1] / "src" / "specloco"
HEAVY = ("jax", "mujoco", "brax", "matplotlib", "numpy")


def _run(code: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True, timeout=120,
                          env=env)


def _commands(parser: argparse.ArgumentParser, path: tuple[str, ...] = ()):
    """(words, parser) of every subcommand, nested ones too, with its arguments added (a command whose
    flags need a heavy module adds them when first used)."""
    for action in parser._actions:  # noqa: SLF001
        if isinstance(action, argparse._SubParsersAction):  # noqa: SLF001
            for name, sub in action.choices.items():
                sub.format_usage()
                yield (*path, name), sub
                yield from _commands(sub, (*path, name))


# ------------------------------------------------------------------------------------------------
# 1. startup


def test_building_the_parser_loads_no_jax_mjx_numpy_or_matplotlib():
    """build_parser(), `specloco --help` and the help of the commands whose flags need no heavy config
    load none of them: the stage cli modules import them in their handlers."""
    res = _run(f"""
        import contextlib, io, sys
        from specloco.cli import build_parser
        parser = build_parser()
        parser.format_help()
        for words in (["train"], ["distill"], ["campaign", "next"], ["stl", "check"], ["env", "rollout"],
                      ["llm", "prompt"]):
            with contextlib.redirect_stdout(io.StringIO()), contextlib.suppress(SystemExit):
                parser.parse_args([*words, "--help"])
        print(sorted(m for m in {HEAVY!r} if m in sys.modules))
    """)
    assert res.returncode == 0, res.stderr
    assert res.stdout.strip() == "[]", f"loaded at parser build: {res.stdout.strip()}"


def test_version_runs_without_the_stack():
    res = subprocess.run([sys.executable, "-X", "importtime", "-m", "specloco", "--version"], capture_output=True,
                         text=True, timeout=120)
    assert res.returncode == 0 and res.stdout.startswith("specloco "), res.stderr
    loaded = {line.rsplit("|", 1)[-1].strip() for line in res.stderr.splitlines() if line.startswith("import time:")}
    assert not loaded & set(HEAVY), sorted(loaded & set(HEAVY))


def test_a_mismatched_install_is_still_an_error_before_a_heavy_command_parses():
    """The version check runs before a command's lazily added flags load JAX/MJX (and before any
    handler): one error naming the versions, exit 2, no traceback."""
    env = {k: v for k, v in os.environ.items() if k != "SPECLOCO_ALLOW_UNSUPPORTED"}
    res = _run("""
        import importlib.metadata as md, sys
        real = md.version
        md.version = lambda name: "3.17.0" if name == "mujoco-mjx" else real(name)
        from specloco.cli import main
        code = main(["evaluate", "--policy", "expert:scripted", "--out", "x"])
        print(code, sorted(m for m in ("jax", "mujoco", "brax") if m in sys.modules))
    """, env=env)
    assert res.stdout.split() == ["2", "[]"], (res.stdout, res.stderr)
    assert "mujoco-mjx 3.17.0" in res.stderr and "Traceback" not in res.stderr


# ------------------------------------------------------------------------------------------------
# 2. --setting


def test_every_setting_flag_takes_the_same_spellings():
    parser = build_parser()
    found = []
    for words, sub in _commands(parser):
        for action in sub._actions:  # noqa: SLF001
            if "--setting" in action.option_strings:
                found.append(" ".join(words))
                assert action.type in (setting, settings_or_both), (words, action.type)
    assert {"train", "collect", "distill", "evaluate", "audit", "llm prompt", "llm import", "generate",
            "generate-reward", "run", "env rollout"} <= set(found), found


@pytest.mark.parametrize("words", [
    ["train", "--out", "r"], ["collect", "--out", "d"], ["distill", "--out", "r"],
    ["evaluate", "--policy", "expert:scripted", "--out", "e"], ["audit", "human-mg"], ["llm", "prompt"],
    ["llm", "import", "f.json", "--out", "s.yaml"], ["generate", "--model", "m", "--out", "s.yaml"],
    ["generate-reward", "--model", "m", "--out", "r.py"], ["env", "rollout"],
])
def test_long_and_short_setting_names_parse_alike(words):
    parser = build_parser()
    for text, want in (("gait_aware", "mg"), ("mg", "mg"), ("gait-agnostic", "ga"), ("GA", "ga")):
        parsed = parser.parse_args([*words, "--setting", text]).setting
        assert parsed == want and isinstance(parsed, Setting), (words, text)  # parsed once, here


def test_run_takes_both_and_the_long_names(capsys):
    parser = build_parser()
    assert parser.parse_args(["run", "--out", "r", "--setting", "gait_aware"]).settings == ("mg",)
    assert parser.parse_args(["run", "--out", "r", "--setting", "both"]).settings == ("ga", "mg")
    assert all(isinstance(s, Setting) for s in parser.parse_args(["run", "--out", "r", "--setting", "both"]).settings)
    with pytest.raises(SystemExit) as exit_:
        parser.parse_args(["evaluate", "--policy", "x", "--out", "e", "--setting", "walking"])
    assert exit_.value.code == 2 and "--setting: unknown setting 'walking'" in capsys.readouterr().err


# ------------------------------------------------------------------------------------------------
# 3. --help


def test_every_command_uses_the_one_formatter_and_shows_every_default():
    for words, sub in _commands(build_parser()):
        assert sub.formatter_class is HelpFormatter, words
        text = " ".join(sub.format_help().split())
        for action in sub._actions:  # noqa: SLF001
            d = action.default
            if (not action.option_strings or d in (None, False, argparse.SUPPRESS) or isinstance(d, bool)
                    or (isinstance(d, (list, tuple)) and not d)):
                continue
            assert "default" in (action.help or "") or f"(default {d})" in text, (words, action.option_strings, d)


def _examples(parser: argparse.ArgumentParser) -> list[list[str]]:
    lines = (parser.epilog or "").replace("\\\n", " ").splitlines()
    return [shlex.split(line, comments=True) for line in map(str.strip, lines) if line.startswith("specloco ")]


def test_each_command_shows_its_own_examples_and_they_parse():
    parser = build_parser()
    commands = dict(_commands(parser))
    for name in ("refine", "generate-reward", "generate"):
        examples = _examples(commands[(name,)])
        assert examples and all(w[1] == name or w[1] == "reward" for w in examples), (name, examples)
    for words, sub in commands.items():
        for example in _examples(sub):
            if "..." in example:
                continue
            try:
                args = parser.parse_args(example[1:])
            except SystemExit:
                pytest.fail(f"{' '.join(words)} --help: the example `{shlex.join(example)}` does not parse")
            assert getattr(args, "func", None), example


# ------------------------------------------------------------------------------------------------
# 4. errors name the flag; bundled policies wherever a policy is taken


def test_a_config_error_names_the_flag_given(tmp_path, capsys):
    assert main(["train", "--steps", "-5", "--out", str(tmp_path / "r"), "--dry-run"]) == 2
    err = capsys.readouterr().err
    assert "--steps -5: must be an integer >= 1" in err and "num_timesteps" not in err


def test_name_flags_rewrites_only_given_fields():
    args = argparse.Namespace(**{_cli._GIVEN: {"num_timesteps": "--steps", "init_noise": "--init-noise"}})  # noqa: SLF001
    assert name_flags("training config num_timesteps=-5: must be an integer >= 1", args) == \
        "--steps -5: must be an integer >= 1"
    assert name_flags("init_noise must be in [0, 0.5] rad, got 0.7", args) == "--init-noise 0.7: must be in [0, 0.5] rad"
    assert name_flags("init_noise is too large", args) == "--init-noise is too large"
    assert name_flags("training config num_envs=7: must divide 128", args) == "training config num_envs=7: must divide 128"
    assert name_flags("anything", None) == "anything"


def test_train_init_takes_the_bundled_distilled_policy(tmp_path, capsys):
    from specloco.experts.reference import DISTILLED_DIR

    if not (DISTILLED_DIR / "mg" / "provenance.json").is_file():
        pytest.skip("no distilled policy bundled")
    assert main(["train", "--init", "distilled", "--setting", "gait_aware", "--out", str(tmp_path / "r"),
                 "--dry-run"]) == 0, capsys.readouterr().err
    resolved = json.loads(capsys.readouterr().out)["train"]["init"]
    assert Path(resolved) == (DISTILLED_DIR / "mg").resolve()
    assert policy_path("policy:runs/x", "mg") == "runs/x" and policy_path("runs/x", "mg") == "runs/x"


# ------------------------------------------------------------------------------------------------
# 5. output paths


def test_output_path_rule(tmp_path):
    assert output_path(tmp_path / "new" / "f.yaml", "--out") == tmp_path / "new" / "f.yaml"
    assert (tmp_path / "new").is_dir()  # a file output's folder is made
    assert output_path(tmp_path / "run", "--out", folder=True) == tmp_path / "run"
    assert not (tmp_path / "run").exists()  # a folder output is made by its command
    # missing folders on the way are made, as `--out runs/demo` needs in a fresh clone
    assert output_path(tmp_path / "a" / "b" / "f.yaml", "--out") == tmp_path / "a" / "b" / "f.yaml"
    assert (tmp_path / "a" / "b").is_dir()
    assert output_path(tmp_path / "c" / "d", "--out", folder=True) == tmp_path / "c" / "d"
    assert (tmp_path / "c").is_dir() and not (tmp_path / "c" / "d").exists()
    (tmp_path / "file").write_text("x")
    for path in (tmp_path / "file" / "f.yaml", tmp_path / "file" / "x" / "f.yaml"):
        with pytest.raises(UsageError, match=rf"--out {re.escape(str(path))}: .*file is not a folder"):
            output_path(path, "--out")
    assert not (tmp_path / "file").is_dir()


@pytest.mark.parametrize("words", [
    ["fit", "human-mg", "--data", "DATA", "--out", "{missing}/f.yaml"],
    ["filter", "human-mg", "--data", "DATA", "--out", "{missing}/f.yaml"],
    ["train", "--out", "{missing}/run"],
    ["evaluate", "--policy", "expert:scripted", "--setting", "mg", "--out", "{missing}/eval"],
    ["collect", "--out", "{missing}/data"],
    ["llm", "import", "ANSWER", "--setting", "mg", "--out", "{missing}/s.yaml"],
    ["stl", "robustness", "--formula", "vx <= 1", "--trace", "TRACE", "--out", "{missing}/r.csv"],
])
def test_an_output_behind_a_file_is_refused(words, tmp_path, capsys):
    blocker = tmp_path / "a-file"
    blocker.write_text("x")
    missing = blocker / "dir"
    argv = [w.format(missing=missing) for w in words]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert f"--out {missing}" in err and "is not a folder" in err, err


def test_report_refuses_a_missing_runs_folder(tmp_path, capsys):
    assert main(["report", str(tmp_path), "--runs", str(tmp_path / "missing"), "--out", str(tmp_path / "rep")]) == 2
    assert f"--runs {tmp_path / 'missing'}: no such folder" in capsys.readouterr().err
    assert not (tmp_path / "rep").exists()


# ------------------------------------------------------------------------------------------------
# 6. rich output


def test_tables_are_not_cut_in_a_pipe(capsys, monkeypatch):
    from specloco.catalog import SIGNALS

    monkeypatch.delenv("COLUMNS", raising=False)
    assert main(["env", "signals"]) == 0
    lines = capsys.readouterr().out.splitlines()
    for s in SIGNALS.values():  # every row on one line, its description whole
        assert any(s.name in line and s.description in line for line in lines), s.name
    assert max(map(len, lines)) > 80


def test_one_place_makes_the_console():
    for path in (*SRC.glob("*/cli.py"), SRC / "eval" / "audit_cli.py"):
        assert "Console(" not in path.read_text(encoding="utf-8"), f"{path}: use specloco._cli.console()"
