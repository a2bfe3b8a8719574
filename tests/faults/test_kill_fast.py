"""The fault-injection suite's fast sample (issue 30 item 1): ``specloco fit`` on a small synthetic
dataset (no JAX compile), SIGKILLed inside the atomic write of its output (the test-only hook holds it
there: temp file complete, target still the old version), then the same command re-run. The slow part
is test_kill_slow.py."""

from __future__ import annotations

from pathlib import Path

from faultkill import cli, make_inputs, mask_clock, pause_in_write, run

def test_fit_killed_inside_its_output_write_then_rerun(tmp_path, monkeypatch, capsys):
    from specloco.cli import main

    dataset, spec = make_inputs(tmp_path)
    args = ["fit", str(spec), "--data", str(dataset), "--out", "fitted.yaml", "--warmup", "10"]
    cmd = cli(*args)
    ref, case = tmp_path / "ref", tmp_path / "case"
    ref.mkdir()
    case.mkdir()
    monkeypatch.chdir(ref)
    assert main(args) == 0  # the uninterrupted reference, in this process (the same code, no start-up)
    monkeypatch.chdir(tmp_path)
    want = (ref / "fitted.yaml").read_text()

    old = "# an older fitted set, to be replaced whole or not at all\n"
    (case / "fitted.yaml").write_text(old)
    paused = pause_in_write(cmd, case, "fitted.yaml")
    # held inside the write: the temp file is complete, the target still the old version
    assert paused.target == case / "fitted.yaml" and paused.tmp.parent == case
    assert paused.tmp.name.startswith(".fitted.yaml.") and paused.tmp.name.endswith(".tmp")
    assert mask_clock(paused.tmp.read_text()) == mask_clock(want)
    assert paused.target.read_text() == old
    paused.kill()
    assert (case / "fitted.yaml").read_text() == old  # the kill left the old version, not a partial new one

    run(cmd, case)  # the same command, no cleanup
    got = (case / "fitted.yaml").read_text()
    assert mask_clock(got) == mask_clock(want) and "<clock>" in mask_clock(got)  # equal but for the dates
    # the killed write's temp file is left (hidden) but never taken for the output
    assert paused.tmp.exists() and sorted(p.name for p in case.glob("fitted*")) == ["fitted.yaml"]
