"""``specloco run``: the whole experiment (specs -> expert data -> fit -> filter -> train -> evaluate ->
report) as resumable stages recorded in a manifest.

Public API: :class:`RunConfig`, :data:`PRESETS`, :func:`run_pipeline`, :class:`Runner`, :class:`Stages`
(the stage implementations, replaceable in tests), :class:`Outcome`, :class:`PipelineError`,
:data:`ALL_METHODS`, :func:`display_name`.
"""

from __future__ import annotations

from specloco.pipeline.run import (
    ALL_METHODS,
    PRESETS,
    STL_METHODS,
    Outcome,
    PipelineError,
    PipelinePreset,
    RunConfig,
    Runner,
    Stages,
    display_name,
    run_pipeline,
)

__all__ = ["ALL_METHODS", "PRESETS", "STL_METHODS", "Outcome", "PipelineError", "PipelinePreset", "RunConfig",
           "Runner", "Stages", "display_name", "run_pipeline"]
