"""``--backend`` / ``--address`` errors, which need no Ray cluster (nor Ray)."""

from __future__ import annotations

import sys

import pytest

from specloco.cli import main
from specloco.pipeline import RunConfig
from specloco.pipeline.config import PipelineError
from specloco.pipeline.executor import LocalExecutor, make_executor


def test_backend_and_address_errors(tmp_path, capsys):
    with pytest.raises(PipelineError, match="unknown backend"):
        RunConfig(out=str(tmp_path / "r"), backend="slurm")
    with pytest.raises(PipelineError, match="needs --backend ray"):
        RunConfig(out=str(tmp_path / "r"), address="127.0.0.1:6379")
    assert main(["run", "--address", "auto", "--out", str(tmp_path / "r")]) == 2
    assert "needs --backend ray" in capsys.readouterr().err
    assert isinstance(make_executor("local", object()), LocalExecutor)


def test_ray_backend_without_ray_says_how_to_install(monkeypatch):
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray -> ImportError
    with pytest.raises(PipelineError, match=r"specloco\[ray\]"):
        make_executor("ray", object())
