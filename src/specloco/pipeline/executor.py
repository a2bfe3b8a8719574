"""Where the stages of ``specloco run`` execute: :class:`LocalExecutor` (in this process, one after the
other; the default) or :class:`RayExecutor` (each stage a Ray task on a cluster, ``--backend ray``).

The :class:`~specloco.pipeline.run.Runner` keeps the manifest, decides which stages are up to date and
what each needs; a stage's work is a :class:`StageCall` (a :class:`~specloco.pipeline.stages.Stages`
method and its arguments, all plain paths and values), which an executor runs and waits for. Inputs and
outputs are files under the run folder, so with Ray that folder must be at the same path on every node
(a shared filesystem). The Ray executor is *concurrent*: the Runner then plans independent method
chains and training seeds in driver threads, each blocking on its own task.
"""

from __future__ import annotations

import abc
import dataclasses
from collections.abc import Mapping
from typing import Any

from specloco.pipeline.config import PipelineError

BACKENDS = ("local", "ray")
"""The values of ``--backend``."""

RAY_INSTALL_HINT = "pip install 'specloco[ray]' (or: pip install 'ray>=2.60,<2.61')"


@dataclasses.dataclass(frozen=True)
class StageCall:
    """One stage's work: ``stages.<method>(*args, **kwargs)``.

    Attributes:
      method: the :class:`~specloco.pipeline.stages.Stages` method.
      args, kwargs: its arguments (picklable: paths, numbers, strings, small dataclasses).
      accelerator: whether the work runs JAX on an accelerator (training, evaluation): on a cluster
        with GPUs it asks for one GPU, else for one CPU.
    """

    method: str
    args: tuple[Any, ...] = ()
    kwargs: Mapping[str, Any] = dataclasses.field(default_factory=dict)
    accelerator: bool = False

    def __call__(self, stages: Any) -> Any:
        return getattr(stages, self.method)(*self.args, **dict(self.kwargs))


class Executor(abc.ABC):
    """Runs :class:`StageCall` s of a :class:`~specloco.pipeline.stages.Stages` object."""

    concurrent: bool = False
    """Whether :meth:`run` may be called from several threads at once to run stages side by side."""

    @abc.abstractmethod
    def run(self, call: StageCall, key: str) -> Any:
        """Run ``call`` (stage ``key``) to completion; returns its result or raises its error."""

    def close(self) -> None:
        """Release what the executor holds (a Ray connection)."""

    def describe(self) -> str:
        return type(self).__name__


class LocalExecutor(Executor):
    """In this process, when asked (the behaviour of ``specloco run`` without ``--backend``)."""

    def __init__(self, stages: Any):
        self.stages = stages

    def run(self, call: StageCall, key: str) -> Any:
        return call(self.stages)

    def describe(self) -> str:
        return "local"


def _import_ray():
    try:
        import ray
    except ImportError:
        raise PipelineError(f"--backend ray needs Ray, which is not installed: {RAY_INSTALL_HINT}") from None
    return ray


def _run_remote(stages: Any, call: StageCall) -> Any:
    """The body of every Ray task (module level, so workers import it instead of unpickling a closure)."""
    return call(stages)


class RayExecutor(Executor):
    """Each stage a Ray task: one GPU for training and evaluation where the cluster has GPUs, one CPU
    otherwise and for the other stages.

    Tasks are not retried by Ray (``max_retries=0``): a task lost with its worker is recorded as failed,
    and the next ``specloco run`` resumes it from the manifest (training from its checkpoint), which a
    blind retry of the same call could not do.
    """

    concurrent = True

    def __init__(self, stages: Any, address: str | None = None, *, init_kwargs: Mapping[str, Any] | None = None):
        ray = _import_ray()
        self._ray = ray
        self._owns = not ray.is_initialized()
        if self._owns:
            try:
                ray.init(address=address, log_to_driver=False, **dict(init_kwargs or {}))
            except (ConnectionError, ValueError, RuntimeError, TimeoutError) as err:
                where = f"at --address {address}" if address else "(no --address: a new local one)"
                raise PipelineError(f"cannot connect to a Ray cluster {where}: {type(err).__name__}: {err}; "
                                    "start one with `ray start --head` and pass its address (host:port or "
                                    "'auto')") from None
        self.gpus = float(ray.cluster_resources().get("GPU", 0.0))
        self._stages_ref = ray.put(stages)
        self._task = ray.remote(_run_remote)

    def resources(self, call: StageCall) -> dict[str, float]:
        """The task's resource request."""
        if call.accelerator and self.gpus > 0:
            return {"num_cpus": 1, "num_gpus": 1}
        return {"num_cpus": 1, "num_gpus": 0}

    def run(self, call: StageCall, key: str) -> Any:
        ray = self._ray
        ref = self._task.options(name=key, max_retries=0, **self.resources(call)).remote(self._stages_ref, call)
        try:
            return ray.get(ref)
        except KeyboardInterrupt:
            ray.cancel(ref, force=True)
            raise
        except ray.exceptions.RayTaskError as err:  # the stage raised: hand on its own error
            cause = getattr(err, "cause", None)
            if isinstance(cause, BaseException):
                raise cause from None
            raise PipelineError(f"Ray task {key} failed: {err}") from None
        except ray.exceptions.TaskCancelledError:
            raise KeyboardInterrupt from None
        except ray.exceptions.RayError as err:  # worker or node died, object lost, ...
            first = str(err).strip().splitlines()[0] if str(err).strip() else ""
            raise PipelineError(f"Ray task {key} was lost ({type(err).__name__}: {first[:300]}); "
                                "run the same command again to resume it") from None

    def close(self) -> None:
        if self._owns and self._ray.is_initialized():
            self._ray.shutdown()

    def describe(self) -> str:
        return f"ray ({self._ray.cluster_resources().get('CPU', 0):.0f} CPUs, {self.gpus:.0f} GPUs)"


def make_executor(backend: str, stages: Any, address: str | None = None) -> Executor:
    """The executor of ``--backend`` (``local`` or ``ray``) for ``stages``."""
    if backend == "local":
        if address is not None:
            raise PipelineError("--address is for --backend ray")
        return LocalExecutor(stages)
    if backend == "ray":
        return RayExecutor(stages, address)
    raise PipelineError(f"unknown backend {backend!r}; use one of {', '.join(BACKENDS)}")
