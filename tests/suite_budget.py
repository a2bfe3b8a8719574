"""Wall-clock budgets of the test suites, enforced: a pytest plugin (``conftest.py`` loads it).

The budgets are ``suite_budgets`` in pyproject.toml's ``[tool.pytest.ini_options]``: seconds of pytest
per ``-m`` expression (``make test`` runs ``-m "not slow"``, ``make test-slow`` runs ``-m slow``, both
on 2 xdist workers), for a fresh clone with a cold JAX compilation cache on the 2-core CI machine
(``.ci/run``: the slow suite starts with the cache the fast suite filled). A session whose ``-m``
expression has a budget fails (exit status 1) when it takes more than ``suite_budget_slack`` times the
budget, and the failure names its slowest tests: a slower suite is seen on the commit that made it
slower, not discovered when CI hits its time limit. Every checked session prints one line with its time
and budget. A session with another expression, or none, is not checked; a subset of a suite run with
its expression is (it can only be faster). ``SPECLOCO_SUITE_BUDGET=off`` skips the check (a machine
busy with other work; CI leaves it on).

The time is the session's, from its start (before collection, so imports count) to its end.
"""

from __future__ import annotations

import os
import time

import pytest

SLOWEST = 10
"""How many of the slowest tests a failure names."""


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addini("suite_budgets", type="linelist", default=[],
                  help="'MARKEXPR = SECONDS' lines: the wall-clock budget of the suite that -m MARKEXPR selects")
    parser.addini("suite_budget_slack", default="1.5",
                  help="a suite fails when it takes more than this many times its budget")


def _normal(expr: str) -> str:
    return " ".join(expr.split())


def budgets(config: pytest.Config) -> dict[str, float]:
    """``{markexpr: seconds}`` from the ``suite_budgets`` ini lines."""
    out = {}
    for line in config.getini("suite_budgets"):
        expr, sep, seconds = line.rpartition("=")
        if not sep or not expr.strip():
            raise pytest.UsageError(f"suite_budgets: {line!r} is not 'MARKEXPR = SECONDS'")
        out[_normal(expr)] = float(seconds)
    return out


class SuiteBudget:
    def __init__(self, expr: str, budget: float, slack: float):
        self.expr, self.budget, self.slack = expr, budget, slack
        self.limit = budget * slack
        self.t0 = time.monotonic()
        self.durations: dict[str, float] = {}
        self.failed = False
        self.session: pytest.Session | None = None

    def pytest_runtest_logreport(self, report: pytest.TestReport) -> None:
        self.durations[report.nodeid] = self.durations.get(report.nodeid, 0.0) + report.duration

    def slowest(self, n: int = SLOWEST) -> list[tuple[str, float]]:
        return sorted(self.durations.items(), key=lambda kv: -kv[1])[:n]

    def pytest_sessionstart(self, session: pytest.Session) -> None:
        self.session = session

    @pytest.hookimpl(trylast=True)
    def pytest_terminal_summary(self, terminalreporter, exitstatus) -> None:
        # here, not in pytest_sessionfinish: the time then matches the "in N s" pytest prints next, and
        # the session's exit status is still read after this hook
        elapsed = time.monotonic() - self.t0
        head = (f"suite budget: -m {self.expr!r} took {elapsed:.0f} s of pytest, budget {self.budget:.0f} s "
                f"(fails above {self.slack:g} x = {self.limit:.0f} s)")
        if elapsed <= self.limit or exitstatus == pytest.ExitCode.INTERRUPTED:
            terminalreporter.write_line(head)
            return
        self.failed = True
        terminalreporter.section("suite budget exceeded", sep="=", red=True, bold=True)
        terminalreporter.write_line(f"{head}: OVER BUDGET by {elapsed / self.budget - 1:.0%}; "
                                    f"its {SLOWEST} slowest tests:", red=True)
        for nodeid, d in self.slowest():
            terminalreporter.write_line(f"  {d:7.1f} s  {nodeid}", red=True)
        terminalreporter.write_line("  make them cheaper (share compiled programs in module- or session-scoped "
                                    "fixtures), move a test to the slow suite, or raise the budget in "
                                    "pyproject.toml with the reason", red=True)
        if self.session.exitstatus in (pytest.ExitCode.OK, pytest.ExitCode.NO_TESTS_COLLECTED):
            self.session.exitstatus = pytest.ExitCode.TESTS_FAILED


def pytest_configure(config: pytest.Config) -> None:
    if os.environ.get("SPECLOCO_SUITE_BUDGET", "").lower() in ("off", "0", "no", "false"):
        return
    if getattr(config, "workerinput", None) is not None:  # an xdist worker: the controller checks
        return
    expr = _normal(config.option.markexpr or "")
    table = budgets(config)
    if expr not in table:
        return
    config.pluginmanager.register(SuiteBudget(expr, table[expr], float(config.getini("suite_budget_slack"))),
                                  "suite-budget-check")
