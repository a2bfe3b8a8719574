"""``specloco run``: the whole experiment (specs -> expert data -> fit -> filter -> train -> evaluate ->
report) as resumable stages recorded in a manifest.

Public API: :class:`RunConfig`, :data:`PRESETS`, :data:`ALL_METHODS`, :func:`display_name`,
:class:`PipelineError` (:mod:`specloco.pipeline.config`); :class:`Stages` (the stage implementations,
replaceable in tests, :mod:`specloco.pipeline.stages`); :func:`run_pipeline`, :class:`Runner`,
:class:`Outcome` (:mod:`specloco.pipeline.run`).
"""

from __future__ import annotations

from specloco.pipeline.config import (
    ALL_METHODS,
    PRESETS,
    STL_METHODS,
    PipelineError,
    PipelinePreset,
    RunConfig,
    display_name,
)
from specloco.pipeline.run import Outcome, Runner, run_pipeline
from specloco.pipeline.stages import Stages

__all__ = ["ALL_METHODS", "PRESETS", "STL_METHODS", "Outcome", "PipelineError", "PipelinePreset", "RunConfig",
           "Runner", "Stages", "display_name", "run_pipeline"]
