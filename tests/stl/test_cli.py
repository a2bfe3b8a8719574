"""The `specloco stl` CLI: exit codes, messages, CSV output (in-process, plus one subprocess run)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from specloco.cli import main


def run(argv, capsys):
    code = main(argv)
    out = capsys.readouterr()
    return code, out.out, out.err


def test_check_formula_ok(capsys):
    code, out, _ = run(["stl", "check", "--formula", "G_[0,H](abs(vx - vx_cmd) <= eps)"], capsys)
    assert code == 0 and out.startswith("ok: G[0,H](abs(vx - vx_cmd) <= eps)")


def test_check_formula_lists_signals_and_parameters_apart(capsys):
    code, out, err = run(["stl", "check", "--formula", "G_[0,H](abs(vx - vx_cmd) <= eps)"], capsys)
    assert code == 0 and err == ""
    assert out.splitlines() == ["ok: G[0,H](abs(vx - vx_cmd) <= eps)", "  signals (2): vx, vx_cmd",
                                "  parameters (1): eps", "  window symbols (1): H"]


def test_check_formula_warns_on_a_misspelled_signal(capsys):
    code, out, err = run(["stl", "check", "--formula", "G[0,H](abs(vxx - vx_cmd) <= eps_vx)"], capsys)
    assert code == 0
    assert out.splitlines()[1:3] == ["  signals (1): vx_cmd", "  parameters (2): eps_vx, vxx"]
    assert err.splitlines() == ["warning: vxx: not a signal; did you mean vx?"]


@pytest.mark.parametrize("formula, warning", [
    ("G[0,H](abs(pich) <= pitch_max)", "warning: pich: not a signal; did you mean pitch?"),
    ("duty_factr <= d_max", "warning: duty_factr: not a signal; did you mean duty_factor?"),
    ("vv <= 1", "warning: vv: not a signal; did you mean vx, vy or vz?"),
    ("vx <= k and roll <= a1", None),  # short parameter names are no misspellings
    ("tilt <= tilt_max", None),
])
def test_check_formula_warnings(capsys, formula, warning):
    code, _, err = run(["stl", "check", "--formula", formula], capsys)
    assert code == 0 and err.splitlines() == ([warning] if warning else [])


def test_check_spec_set_lists_signals_and_parameters(tmp_path, capsys):
    path = tmp_path / "s.yaml"
    path.write_text("name: s\nsetting: ga\nspecs:\n"
                    "  - {name: track, group: tracking, formula: 'G[0,H](abs(vx - vx_cmd) <= eps)',"
                    " params: {eps: 0.2}}\n"
                    "  - {name: upright, group: safety, formula: 'abs(roll) <= rol', params: {rol: 0.3}}\n")
    code, out, err = run(["stl", "check", str(path)], capsys)
    assert code == 0
    assert out.splitlines()[1:] == ["  signals (3): roll, vx, vx_cmd", "  parameters (2): eps, rol"]
    assert err.splitlines() == ["warning: spec 'upright': rol: not a signal; did you mean roll?"]


def test_check_formula_error_exit_2(capsys):
    code, out, err = run(["stl", "check", "--formula", "G[0,H](vx <= "], capsys)
    assert code == 2 and "formula ends too early" in err and "^" in err and "Traceback" not in err


@pytest.fixture
def trace(tmp_path):
    p = tmp_path / "trace.csv"
    p.write_text("vx,vx_cmd\n0.1,0.5\n0.4,0.5\n0.45,0.5\n0.9,0.5\n")
    return p


def test_robustness_formulas_to_stdout(trace, capsys):
    code, out, _ = run(
        ["stl", "robustness", "--formula", "G[0,1](abs(vx - vx_cmd) <= eps)", "--formula", "vx >= 0.2",
         "--trace", str(trace), "--param", "eps=0.2"], capsys)
    assert code == 0
    lines = out.strip().splitlines()
    assert lines[0] == "t,f0,f1"
    # t=1: min(0.2-0.4, 0.2-0.1) = -0.2 ; f1 = 0.4 - 0.2 = 0.2
    assert lines[2].split(",")[0] == "1" and float(lines[2].split(",")[1]) == pytest.approx(-0.2)
    assert float(lines[2].split(",")[2]) == pytest.approx(0.2)


def test_robustness_to_file_with_spec_set(tmp_path, trace, capsys):
    spec = tmp_path / "s.yaml"
    spec.write_text(
        "name: t\nsetting: ga\nhorizon: 1\nspecs:\n"
        "  - {name: track, group: tracking, formula: 'G[0,H](abs(vx - vx_cmd) <= eps)', params: {eps: 0.2}}\n")
    out = tmp_path / "rho.csv"
    code, _, _ = run(["stl", "robustness", "--spec-set", str(spec), "--trace", str(trace), "--out", str(out)], capsys)
    assert code == 0 and out.read_text().splitlines()[0] == "t,track"


@pytest.mark.parametrize(
    "extra, content, fragment",
    [
        (["--formula", "vz <= 1"], None, "formula f0: signal missing from the trace"),
        (["--formula", "vx <= eps"], None, "no value for parameter(s) 'eps'"),
        (["--formula", "vx <= 1"], "vx\n0.1\nnan\n", "line 3, column 'vx': value nan is not finite"),
        (["--formula", "vx <= 1"], "vx,vy\n0.1\n", "line 2 has 1 values"),
        (["--formula", "vx <= 1"], "", "the trace is empty"),
        (["--formula", "vx <= 1"], "vx\nabc\n", "'abc' is not a number"),
        (["--formula", "G[0,H](vx <= 1)"], None, "window bound: no value for parameter(s) 'H'"),
        (["--formula", "vx <= 1", "--semantics", "fuzzy"], None, "unknown semantics"),
        (["--formula", "vx <= 1", "--param", "eps"], None, "--param expects NAME=NUMBER"),
    ],
)
def test_robustness_errors_exit_2(tmp_path, trace, capsys, extra, content, fragment):
    if content is not None:
        trace = tmp_path / "bad.csv"
        trace.write_text(content)
    code, _, err = run(["stl", "robustness", "--trace", str(trace)] + extra, capsys)
    assert code == 2 and fragment in err and "Traceback" not in err


def test_robustness_tells_a_missing_signal_from_a_missing_parameter(tmp_path, trace, capsys):
    code, _, err = run(["stl", "robustness", "--formula", "vz <= 1", "--trace", str(trace)], capsys)
    assert code == 2 and err.strip() == (
        f"error: formula f0: signal missing from the trace {trace}: 'vz' (its columns: vx, vx_cmd)")
    code, _, err = run(["stl", "robustness", "--formula", "vxx <= 1", "--trace", str(trace)], capsys)
    assert code == 2 and err.strip() == (
        f"error: formula f0 (not a column of {trace}; pass --param): no value for parameter(s) 'vxx' "
        "(vxx: not a signal; did you mean vx?)")
    # a misspelled column: the signal is missing, and the column that looks like it is named
    odd = tmp_path / "odd.csv"
    odd.write_text("vx_cnd,vx\n0.5,0.1\n")
    code, _, err = run(["stl", "robustness", "--formula", "vx <= vx_cmd", "--trace", str(odd)], capsys)
    assert code == 2 and err.strip() == (
        f"error: formula f0: signal missing from the trace {odd}: 'vx_cmd' (its columns: vx_cnd, vx); "
        "did you mean column vx_cnd for vx_cmd?")
    # a signal name given as --param is a parameter, as before
    code, out, _ = run(["stl", "robustness", "--formula", "vx <= vz", "--trace", str(trace), "--param", "vz=1"],
                       capsys)
    assert code == 0 and out.splitlines()[1] == "0,0.9"


def test_robustness_spec_set_missing_signal(tmp_path, capsys):
    spec = tmp_path / "s.yaml"
    spec.write_text("name: t\nsetting: ga\nhorizon: 1\nspecs:\n"
                    "  - {name: upright, group: safety, formula: 'abs(roll) <= roll_max', params: {roll_max: 0.2}}\n"
                    "  - {name: track, group: tracking, formula: 'abs(vx - vx_cmd) <= eps',"
                    " params: {eps: {fit: upper}}}\n")
    trace = tmp_path / "t.csv"
    trace.write_text("vx,vx_cmd\n0.1,0.5\n")
    code, _, err = run(["stl", "robustness", "--spec-set", str(spec), "--trace", str(trace)], capsys)
    assert code == 2 and err.strip() == (
        f"error: spec 'upright': signal missing from the trace {trace}: 'roll' (its columns: vx, vx_cmd)")
    trace.write_text("vx,vx_cmd,roll\n0.1,0.5,0.0\n")
    code, _, err = run(["stl", "robustness", "--spec-set", str(spec), "--trace", str(trace)], capsys)
    assert code == 2 and "spec 'track' (fit the spec set or pass --param): no value for parameter(s) 'eps'" in err


def test_missing_trace_file(capsys, tmp_path):
    code, _, err = run(["stl", "robustness", "--formula", "x <= 1", "--trace", str(tmp_path / "no.csv")], capsys)
    assert code == 2 and "cannot read trace" in err


def test_console_script_subprocess():
    proc = subprocess.run(
        [sys.executable, "-m", "specloco", "stl", "check", "--formula", "G[5,2](x <= 1)"],
        capture_output=True, text=True, timeout=120,
    )
    assert proc.returncode == 2 and "window [5,2] is empty" in proc.stderr and "Traceback" not in proc.stderr


@pytest.mark.parametrize("field, fragment", [
    ("scale: -1.0", "spec 'track'.scale: must be a finite number > 0, got -1.0"),
    ("params: {eps: {value: 0.7, values: {walking_trot: 0.1, canter: 0.5}}}",
     "spec 'track'.params.eps.values: unknown regime(s) ['canter']"),
])
def test_check_rejects_bad_scales_and_regimes_exit_2(tmp_path, capsys, field, fragment):
    path = tmp_path / "bad.yaml"
    path.write_text("name: bad\nsetting: mg\nspecs:\n  - name: track\n    group: tracking\n"
                    "    formula: G[0,H](abs(vx - vx_cmd) <= eps)\n"
                    + ("    params: {eps: 0.2}\n" if not field.startswith("params") else "")
                    + f"    {field}\n")
    code, _, err = run(["stl", "check", str(path)], capsys)
    assert code == 2 and fragment in err and "Traceback" not in err
