"""``specloco run``: the whole experiment (specs -> expert data -> fit -> filter -> train -> evaluate ->
report) as resumable stages recorded in a manifest.

Public API: :class:`RunConfig`, :data:`PRESETS`, :data:`ALL_METHODS`, :func:`display_name`,
:class:`PipelineError` (:mod:`specloco.pipeline.config`); :class:`Stages` (the stage implementations,
replaceable in tests, :mod:`specloco.pipeline.stages`); :func:`run_pipeline`, :class:`Runner`,
:class:`Outcome` (:mod:`specloco.pipeline.run`). The names load on first use (:mod:`specloco._lazy`),
so importing the config or the CLI loads no JAX.
"""

from __future__ import annotations

from specloco._lazy import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "specloco.pipeline.config": (
        "ALL_METHODS", "PRESETS", "STL_METHODS", "PipelineError", "PipelinePreset", "RunConfig", "display_name"),
    "specloco.pipeline.run": ("Outcome", "Runner", "run_pipeline"),
    "specloco.pipeline.stages": ("Stages",),
})
