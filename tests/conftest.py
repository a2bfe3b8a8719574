"""Test-session settings shared by every area (set before JAX is imported anywhere)."""

import os
from pathlib import Path

_REPO = Path(__file__).resolve().parents[1]
os.environ.setdefault("JAX_PLATFORMS", "cpu")
os.environ.setdefault("JAX_COMPILATION_CACHE_DIR", str(_REPO / ".cache" / "jax"))

pytest_plugins = ["synthetic_datasets"]
