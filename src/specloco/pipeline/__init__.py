"""``specloco run``: the whole experiment (specs -> expert data -> fit -> filter -> train -> evaluate ->
report) as resumable stages recorded in a manifest.

Public API: :class:`RunConfig`, :data:`PRESETS`, :data:`ALL_METHODS`, :func:`display_name`,
:class:`PipelineError` (:mod:`specloco.pipeline.config`); :class:`Stages` (the stage implementations,
replaceable in tests, :mod:`specloco.pipeline.stages`); :func:`run_pipeline`, :class:`Runner`,
:class:`Outcome` (:mod:`specloco.pipeline.run`). The names load on first use (:mod:`specloco._lazy`),
so importing the config or the CLI loads no JAX.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from specloco._lazy import lazy_exports

if TYPE_CHECKING:  # the public names: read by lazy_exports, loaded on first use
    from specloco.pipeline.config import (
        ALL_METHODS, PRESETS, STL_METHODS, PipelineError, PipelinePreset, RunConfig, display_name,
    )
    from specloco.pipeline.run import Outcome, Runner, run_pipeline
    from specloco.pipeline.stages import Stages

__all__, __getattr__, __dir__ = lazy_exports(__name__, __file__)
