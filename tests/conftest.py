"""Test-session settings shared by every area (set before JAX is imported anywhere)."""

import os
from pathlib import Path

import pytest

_REPO = Path(__file__).resolve().parents[1]
os.environ.setdefault("JAX_PLATFORMS", "cpu")
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(_REPO / ".cache" / "jax"))
# Every compiled program goes to the persistent cache, not only those that took over a second (JAX's
# default): brax builds new jitted functions for every training call, and the toy trainings of the
# train tests compile dozens of sub-second programs that the next call would compile again (the
# train adapter tests: 93 -> 78 s from a cold cache). Child processes inherit it.
os.environ.setdefault("JAX_PERSISTENT_CACHE_MIN_COMPILE_TIME_SECS", "0")

pytest_plugins = ["synthetic_datasets", "suite_budget"]

SHARED_WORKER = {
    "tests/pipeline/test_ray_run.py": "the Ray cluster",
    "tests/pipeline/test_ray_smoke.py": "the Ray cluster",
    "tests/campaign/test_rehearsal.py": "the smoke preset's heuristic training",
    "tests/distill/test_distill_run.py": "the smoke preset's heuristic training",
    "tests/train/test_smoke_cli.py": "the smoke preset's heuristic training",
    "tests/eval/test_cli.py": "the scripted expert's evaluation",
    "tests/eval/test_rollout.py": "the scripted expert's evaluation",
    "tests/env/test_mjx_vs_c.py": "the MJX physics-step program (env/conftest.py)",
    "tests/env/test_signals.py": "the MJX physics-step program (env/conftest.py)",
}
"""Modules that run in the same xdist worker, one after the other, by the name of what they share: a
session fixture (one two-node Ray cluster, ``pipeline/conftest.py``; one MJX step program,
``env/conftest.py``), or compiled programs that the
first of them to run puts in the persistent compilation cache for the others (two workers compiling
the same minutes-long program at once would each compile it)."""


LONG_FIRST = (
    "tests/pipeline/test_ray_run.py", "tests/pipeline/test_ray_smoke.py",  # the Ray group: ~25 min
    "tests/train/test_smoke_cli.py",  # first of the smoke-training group (SHARED_WORKER): ~28 min in all
    "tests/test_readme_tour.py",  # the README's tour: ~5.5 min
    "tests/campaign/test_cpu_rehearsal.py", "tests/test_examples.py",  # ~5 and ~3 min
)
"""Modules started first, longest first: a worker takes the next module when it is free, so a long
module started late decides the suite's wall time alone. Times: the slow suite on a fresh clone,
2 workers, the first half beside other jobs (3045 s of pytest in all; the README tour, started last,
ran after the other worker had finished)."""


def pytest_collection_modifyitems(config, items):
    """Put the modules of :data:`LONG_FIRST` first, in that order; the rest keep their order."""
    rank = {m: i for i, m in enumerate(LONG_FIRST)}
    order = {id(it): i for i, it in enumerate(items)}
    items.sort(key=lambda it: (rank.get(it.nodeid.split("::", 1)[0], len(rank)), order[id(it)]))


@pytest.hookimpl(optionalhook=True)
def pytest_xdist_make_scheduler(config, log):
    """``make test`` / ``make test-slow`` run on 2 xdist workers (``-n 2``): each module runs whole in
    one worker, so its module-scoped fixtures (compiled programs, trained runs) are built once, and the
    modules of :data:`SHARED_WORKER` share a worker. A worker takes the next module when it is free,
    in collection order (:data:`LONG_FIRST` first), not xdist's default of the most tests first."""
    from xdist.scheduler import LoadScopeScheduling

    config.option.loadscopereorder = False

    class ModuleScheduling(LoadScopeScheduling):
        def _split_scope(self, nodeid: str) -> str:
            module = nodeid.split("::", 1)[0]
            return SHARED_WORKER.get(module, module)

    return ModuleScheduling(config, log)
