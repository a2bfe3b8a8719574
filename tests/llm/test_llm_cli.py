"""The LLM commands through the real dispatcher: prompt, import, generate, generate-reward, reward check."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from llm_testkit import Planned

from specloco.catalog import SIGNALS
from specloco.cli import main

EXAMPLES = Path(__file__).resolve().parents[2] / "src" / "specloco" / "rewards" / "examples"
SHARED = Path(__file__).resolve().parents[2] / ".." / "shared" / "reference" / "llm-outputs"

GOOD = json.dumps({"specs": [
    {"name": "tilt_limit", "group": "safety", "mode": None, "formula": "G[0,H](tilt <= tilt_max)",
     "parameters": [{"name": "tilt_max", "meaning": "rad"}], "rationale": "upright"},
    {"name": "track_vx", "group": "tracking", "mode": None, "formula": "G[0,H](vx_error <= eps_vx)",
     "parameters": [{"name": "eps_vx", "meaning": "m/s"}], "rationale": "follow"},
], "notes": []})


def _client_args(fake_server, tmp_path, *extra):
    return ["--model", "test-model", "--base-url", fake_server.base_url, "--cache-dir", str(tmp_path / "cache"),
            "--timeout", "2", "--retries", "1", *extra]


@pytest.mark.parametrize("setting", ["ga", "mg"])
def test_prompt_lists_every_registry_signal(setting, capsys):
    assert main(["llm", "prompt", "--setting", setting]) == 0
    out = capsys.readouterr().out
    table = out.split("Signals a formula may use")[1].split("Rules:")[0]
    listed = {line.split(" | ")[0] for line in table.strip().splitlines()[2:]}
    assert listed == set(SIGNALS)
    for sig in SIGNALS.values():
        assert f"{sig.name} | {sig.unit} |" in table
    assert "G[a,b](f)" in out and "structure only" in out.lower()
    if setting == "mg":
        assert "0.7" in out and "1.7" in out and "walking_trot" in out and "bound" in out
    else:
        assert "No gait\nis prescribed" in out or "No gait is prescribed" in out


def test_prompt_json_and_reward_kind(capsys):
    assert main(["llm", "prompt", "--setting", "mg", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["schema"]["required"] == ["specs", "notes"] and len(data["sha256"]) == 64
    assert main(["llm", "prompt", "--setting", "mg", "--kind", "reward"]) == 0
    out = capsys.readouterr().out
    assert "def compute_dense_reward(ctx)" in out and "ctx.p_diag2" in out and "ctx.done" in out


def test_aliases_table(capsys):
    assert main(["llm", "aliases"]) == 0
    out = capsys.readouterr().out
    assert "velocity_tracking_error" in out and "`vel_error_norm`" in out and "energy_efficiency" in out


def test_import_cli(tmp_path, capsys):
    src = tmp_path / "out.json"
    src.write_text("```json\n" + json.dumps({"safety_specification": {"predicates": [
        {"predicate_name": "roll", "symbolic_form": "Roll <= roll_max"},
        {"predicate_name": "eff", "symbolic_form": "Energy_efficiency <= e_max"},
    ]}}) + "\n```\n")
    out = tmp_path / "set.yaml"
    assert main(["llm", "import", str(src), "--setting", "ga", "--out", str(out), "--model", "m1"]) == 0
    text = capsys.readouterr().out
    assert "1 specs imported" in text and "not mapped: eff" in text
    assert (tmp_path / "set.import-report.md").exists() and (tmp_path / "set.import-report.json").exists()
    assert main(["stl", "check", str(out)]) == 0
    # nothing mappable: report written, exit 2, no spec set
    src.write_text(json.dumps({"predicates": [{"symbolic_form": "Energy_efficiency <= e_max"}]}))
    assert main(["llm", "import", str(src), "--setting", "ga", "--out", str(tmp_path / "none.yaml")]) == 2
    assert "no predicate could be mapped" in capsys.readouterr().err and not (tmp_path / "none.yaml").exists()
    assert main(["llm", "import", str(tmp_path / "missing.json"), "--setting", "ga", "--out", str(out)]) == 2


@pytest.mark.skipif(not SHARED.is_dir(), reason="../shared not present")
def test_import_cli_paper_file(tmp_path, capsys):
    out = tmp_path / "mg.yaml"
    assert main(["llm", "import", str(SHARED / "gpt55_multi_gait.json"), "--setting", "mg", "--out", str(out)]) == 0
    assert "28 specs imported" in capsys.readouterr().out


def test_generate_cli_then_offline_replay(fake_server, tmp_path, capsys):
    fake_server.push(GOOD)
    out = tmp_path / "gen.yaml"
    args = ["generate", "--setting", "ga", *_client_args(fake_server, tmp_path, "--seed", "3"), "--out", str(out)]
    assert main(args) == 0
    assert "2 specs" in capsys.readouterr().out
    assert (tmp_path / "gen.llm-log.json").exists()
    fake_server.stop()
    out2 = tmp_path / "gen2.yaml"
    assert main([*args[:-1], str(out2), "--offline"]) == 0
    assert "0 network call(s)" in capsys.readouterr().out
    from specloco.stl import load_spec_set

    assert [s.formula for s in load_spec_set(out2).specs] == [s.formula for s in load_spec_set(out).specs]


def test_generate_cli_errors_are_clean(fake_server, tmp_path, capsys):
    fake_server.default = Planned(content="no json here")
    out = tmp_path / "x.yaml"
    args = ["generate", "--setting", "mg", *_client_args(fake_server, tmp_path, "--max-repairs", "1"), "--out", str(out)]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "no valid spec after 2 attempt(s)" in err and "Traceback" not in err and not out.exists()
    fake_server.default = Planned(status=401, content="bad key")
    assert main(["generate", "--setting", "mg", *_client_args(fake_server, tmp_path, "--temperature", "0.5"),
                 "--out", str(out)]) == 2
    assert "rejected the API key" in capsys.readouterr().err


def test_generate_reward_repairs_then_accepts(fake_server, tmp_path, capsys):
    bad = "```python\nimport os\ndef compute_dense_reward(ctx):\n    return ctx.vx\n```"
    good = "Here you go:\n```python\n" + (EXAMPLES / "t2r_example_ga.py").read_text() + "```\n"
    fake_server.push(bad, good)
    out = tmp_path / "reward.py"
    args = ["generate-reward", "--setting", "ga", *_client_args(fake_server, tmp_path), "--out", str(out)]
    assert main(args) == 0
    assert "accepted after 2 attempt(s)" in capsys.readouterr().out
    repair = fake_server.chat_requests[1]["messages"][-1]["content"]
    assert "imports are not allowed" in repair
    text = out.read_text()
    assert text.startswith("# Text2Reward reward code, generated by") and "prompt sha256" in text
    assert main(["reward", "check", str(out)]) == 0
    assert "accepted" in capsys.readouterr().out
    log = json.loads((tmp_path / "reward.llm-log.json").read_text())
    assert [a["accepted"] for a in log["attempts"]] == [False, True]


def test_generate_reward_gives_up(fake_server, tmp_path, capsys):
    fake_server.default = Planned(content="```python\nwhile True:\n    pass\n```")
    args = ["generate-reward", "--setting", "mg", *_client_args(fake_server, tmp_path, "--max-repairs", "1"),
            "--out", str(tmp_path / "r.py")]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert "no acceptable reward code" in err and "while loops are not allowed" in err


def test_reward_check_cli(tmp_path, capsys):
    bad = tmp_path / "bad.py"
    bad.write_text("def compute_dense_reward(ctx):\n    return getattr(ctx, 'vx')\n")
    assert main(["reward", "check", str(bad)]) == 2
    assert "'getattr' is not allowed" in capsys.readouterr().err
    assert main(["reward", "check", str(tmp_path / "nope.py")]) == 2
