"""Settings of ``specloco run``: the methods, the scale presets and :class:`RunConfig`.

See :mod:`specloco.pipeline.run` for what the stages do with them.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from specloco.errors import SpeclocoError
from specloco.llm.cache import ResponseCache
from specloco.llm.client import PROVIDERS as LLM_PROVIDERS
from specloco.llm.client import ChatClient, ClientConfig
from specloco.llm.errors import LLMConfigError
from specloco.stl import bundled_spec_sets
from specloco.stl.specset import SHARED_PARAMS
from specloco.vocab import SETTINGS, SettingError, resolve_signal_window


class PipelineError(SpeclocoError):
    """Bad ``specloco run`` settings (unknown method, preset, horizon, spec source)."""


ALL_METHODS: tuple[str, ...] = ("heuristic", "human", "gpt55", "qwen", "t2r", "oracle", "distilled")
STL_METHODS: tuple[str, ...] = ("human", "gpt55", "qwen")
SOURCE_METHODS: tuple[str, ...] = STL_METHODS + ("t2r",)  # the methods ``--spec METHOD=FILE`` applies to
BUNDLED_SPECS: dict[str, str] = {"human": "human-{s}", "gpt55": "paper-gpt55-{s}", "qwen": "paper-qwen36-{s}"}
"""Bundled symbolic spec set of each STL method, per setting ``{s}``; a setting may have none (then the
method is skipped with the reason), see :func:`bundled_spec_name`."""
_GENERATE_HINT = ("generate one with `specloco generate --provider dashscope|vllm|ollama --model ...` and pass it "
                  "with --spec {m}=FILE")
VALIDATION_SEED_OFFSET = 1000

REFINE_METHODS: tuple[str, ...] = ("gpt55", "qwen")
"""The LLM-backed methods ``--refine K`` revises; every other method runs once, unaffected."""
REFINE_DEFAULT_MODELS: Mapping[str, str] = {"gpt55": "gpt-5.5", "qwen": "qwen3.6-plus"}
"""The model that refines each method's specs when the run names none with ``--llm-model``."""
REFINE_DIR = "refine-{k}"
"""The folder of refinement round ``k`` (k >= 1) under ``RUN/<setting>/``; round 0 is the setting folder."""


def refine_dir(k: int) -> str:
    """``refine-<k>``: round ``k``'s folder name under ``RUN/<setting>/`` (see :data:`REFINE_DIR`)."""
    return REFINE_DIR.format(k=k)


INIT_DISTILLED = "distilled"
"""``--init distilled``: fine-tune from the bundled distilled policy of each setting."""
FINE_TUNE_OVERRIDES: Mapping[str, Any] = {"learning_rate": 3e-5, "env_overrides": {"curriculum.enabled": False},
                                          "freeze_normalizer": True, "init_action_std": 0.1}
"""TrainConfig changes for a run started with ``--init``, each measured on the bundled distilled policy
(docs/distillation.md, "Fine-tuning from it"): the preset's 3e-4 and its speed curriculum (slow commands
first) lost the trot and bound within 10⁵ steps, where 3e-5 with every speed from the start kept them;
the policy's observation statistics stay as distillation left them (``freeze_normalizer``): PPO's
updates of them alone slowed it at 1.0 m/s; and PPO explores with std 0.1 instead of the distilled
0.2 (``init_action_std``): under the wider noise every reward's fine-tuning drifted slow."""
FINE_TUNE_CPU_BATCH: Mapping[str, Any] = {"num_envs": 128, "batch_size": 128}
"""The batch shape of fine-tuning on a CPU (the ``cpu`` preset's: 128 envs, PPO batches of 128 × 4
minibatches × unroll 10), over the ``smoke`` preset's 32: ``benchmarks/learnability.py finetune``
uses it. Measured on the bundled distilled policy (seed 0; docs/distillation.md): with 32-env
batches, 10⁵ steps at 3e-5 are ~625 gradient steps on minibatches of 320 transitions, and they walked
the GPT-MG and Qwen-MG policies off the command (0 % success at 1.0 m/s); with 128 they are ~160
steps on minibatches of 1280, and those two, like the heuristic reward, kept 100 % at 0.3–1.6 m/s,
while human-mg-fitted, which had kept every speed with 32, lost 1.0 m/s (kept since by
``freeze_normalizer``, :data:`FINE_TUNE_OVERRIDES`). The campaign's ``finetune`` protocol uses it
too (:func:`specloco.campaign.protocol.train_overrides`); ``specloco run --init`` keeps its preset's
batch."""
UNTRAINED_METHODS: tuple[str, ...] = ("oracle", "distilled")
"""Methods evaluated as they are, never trained (``--init`` does not apply to them)."""


def bundled_spec_name(method: str, setting: str) -> str:
    """The bundled spec set ``method`` uses in ``setting`` when ``--spec`` gives none.

    Raises:
        PipelineError: nothing is bundled for that method and setting (the message says what to pass
            instead; ``specloco run`` reports the method as skipped with it).
    """
    if method not in BUNDLED_SPECS:
        raise PipelineError(f"method {method!r} has no bundled spec sets; " + _GENERATE_HINT.format(m=method))
    name = BUNDLED_SPECS[method].format(s=setting)
    if name not in bundled_spec_sets():
        others = [n for n in bundled_spec_sets() if n.startswith(BUNDLED_SPECS[method].format(s=""))
                  and not n.endswith("-fitted")]
        recorded = f" (bundled for this method: {', '.join(others)})" if others else ""
        raise PipelineError(f"no spec set {name!r} is bundled for setting {setting}{recorded}; "
                            + _GENERATE_HINT.format(m=method))
    return name


def display_name(method: str, setting: str, *, supplied: bool = False, init: str | None = None,
                 refine_round: int = 0) -> str:
    """The name of a method's block in the tables, plots and report (the paper's naming).

    ``supplied``: the method's input was given with ``--spec METHOD=FILE``. Only ``t2r`` depends on it:
    the bundled Text2Reward code was written by hand, not by an LLM, and the label must say so.
    ``init``: the run's ``--init``; a trained method's label then says what it was fine-tuned from, so
    those rows are never read as training from scratch.
    ``refine_round``: k >= 1 for the k-th refinement round of an LLM method (``--refine``).
    """
    if refine_round:
        return f"{display_name(method, setting, supplied=supplied, init=init)} (refine round {refine_round})"
    s = setting.upper()
    if init is not None and method not in UNTRAINED_METHODS:
        source = "distilled experts" if init == INIT_DISTILLED else Path(init).name
        return f"{display_name(method, setting, supplied=supplied)} (fine-tuned from {source})"
    if method == "t2r":
        return f"T2R-{s}" if supplied else f"T2R-{s} (hand-written stand-in)"
    return {"heuristic": "Heuristic", "human": f"Human-{s}", "gpt55": f"GPT-{s}", "qwen": f"Qwen-{s}",
            "oracle": "Expert Oracle", "distilled": "Distilled experts (bundled policy)"}[method]


@dataclasses.dataclass(frozen=True)
class PipelinePreset:
    """Scale of every stage.

    Attributes:
      name: preset name.
      collect_trajectories, collect_steps: expert trajectories per regime and their length.
      fit_warmup: steps dropped at the start of each expert trajectory when fitting and filtering.
      train_preset: the training preset (``specloco.train.PRESETS``).
      train_overrides: TrainConfig fields changed from that preset.
      eval_speeds, eval_rollouts, eval_steps, eval_warmup: the test protocol.
      val_rollouts: rollouts per speed of the validation evaluations (horizon selection).
      video_speeds: speeds rendered to video per method in the report.
      audit_rollouts, audit_steps: the reward audit's rollouts per behaviour and speed and their
        length (:class:`specloco.eval.audit.AuditConfig`), run on every STL spec set before training.
      audit_speeds: the audit's commanded speeds; None: the run's evaluation speeds (``--speeds``).
      audit_behaviours: the counterfactual behaviours audited beside the expert; None: all of the
        setting's (:func:`specloco.eval.audit.behaviour_names`).
    """

    name: str
    collect_trajectories: int
    collect_steps: int
    fit_warmup: int
    train_preset: str
    train_overrides: Mapping[str, Any]
    eval_speeds: tuple[float, ...]
    eval_rollouts: int
    eval_steps: int
    eval_warmup: int
    val_rollouts: int
    video_speeds: tuple[float, ...]
    audit_rollouts: int
    audit_steps: int
    audit_speeds: tuple[float, ...] | None
    audit_behaviours: tuple[str, ...] | None = None


PRESETS: dict[str, PipelinePreset] = {
    # CPU, minutes: proves every stage runs end to end; the policies do not learn to walk.
    "smoke": PipelinePreset(
        name="smoke", collect_trajectories=4, collect_steps=200, fit_warmup=50, train_preset="smoke",
        train_overrides={"num_timesteps": 3000, "eval_every": 1500, "run_evals": False},
        eval_speeds=(0.5, 1.0, 1.9), eval_rollouts=4, eval_steps=200, eval_warmup=50, val_rollouts=2,
        # one audit speed and three behaviours: each audited speed and behaviour compiles and rolls out
        # (all nine behaviours took 165 s per spec set of make demo's 10 minutes, cold cache, 2 cores)
        video_speeds=(1.0,), audit_rollouts=2, audit_steps=150, audit_speeds=(1.0,),
        audit_behaviours=("stand", "slow_0.5x", "fast_1.5x")),
    # GPU: the paper's protocol (50 x 500 expert steps per regime, 9 speeds x 20 rollouts x 500 steps).
    "paper": PipelinePreset(
        name="paper", collect_trajectories=50, collect_steps=500, fit_warmup=50, train_preset="paper",
        train_overrides={}, eval_speeds=(0.3, 0.5, 0.7, 1.0, 1.3, 1.6, 1.9, 2.0, 2.1), eval_rollouts=20,
        eval_steps=500, eval_warmup=50, val_rollouts=20, video_speeds=(0.5, 1.3, 1.9),
        # the audit's own defaults (specloco audit): 4 rollouts x 300 steps at the protocol's nine speeds
        audit_rollouts=4, audit_steps=300, audit_speeds=(0.3, 0.5, 0.7, 1.0, 1.3, 1.6, 1.9, 2.0, 2.1)),
}


@dataclasses.dataclass(frozen=True)
class RunConfig:
    """Settings of ``specloco run``.

    Attributes:
      out: the run directory.
      preset: ``smoke`` or ``paper`` (see :data:`PRESETS`).
      settings: ``ga`` and/or ``mg``.
      methods: subset of :data:`ALL_METHODS`, in table order.
      horizons: robustness horizons H to train each STL method with (None: the spec set's own H, else 10).
      signal_window: W of the window statistics for the STL methods: ``fixed`` (20), ``tied`` (H + 1 for
        each H: the expert data is collected, fitted and trained with that W) or an integer N.
      shared_params: how the fit stage fits a gait-aware set's shared specs: ``per-regime`` (one value per
        regime, the reward uses the commanded regime's) or ``loosest`` (the paper's code);
        :class:`specloco.fitting.FitConfig`.
      seeds: training seeds per method (seeds ``seed`` .. ``seed + seeds − 1``), pooled in evaluation.
      seed: base seed (training seeds, evaluation seed; validation uses ``seed + 1000``).
      specs: method -> source overriding the bundled one: for an STL method a spec-set YAML or a recorded
        LLM JSON, for ``t2r`` a Text2Reward code file (used for every setting of the run).
      train_steps, train_envs: override the preset's training budget / env count.
      speeds, rollouts, eval_steps: override the preset's test protocol.
      video: render videos in the report.
      collect_trajectories, collect_steps: override the preset's expert data size.
      train_command: argv prefix of the training child process (default: this Python running
        ``specloco.pipeline.worker``); it is called with ``train --run-dir D --config C.json [--resume]``.
      init: start every trained method from this policy instead of fresh parameters: ``distilled`` (the
        bundled distilled policy of each setting) or a run directory (``specloco distill`` or ``train``);
        the tables label those rows "(fine-tuned from ...)". None: from scratch.
      llm_model, llm_provider, llm_base_url, llm_api_key_env: the LLM the run asks (as ``specloco
        generate-reward`` does, :class:`specloco.llm.client.ClientConfig`); None model: no LLM is asked.
        ``t2r`` without ``--spec t2r=FILE`` then trains on code generated by that model.
      llm_cache_dir: the response cache (default: ``generate``'s, ``~/.cache/specloco/llm``).
      llm_offline: replay cached answers only, never touch the network.
      refine: refinement rounds after the first for each LLM-backed method (:data:`REFINE_METHODS`): the
        LLM revises the spec structure from the round's measured evidence (``specloco refine``), then
        the round is fitted, filtered, trained and evaluated in ``<setting>/refine-<k>/``. The model is
        ``llm_model``, else the method's own (:data:`REFINE_DEFAULT_MODELS`).
      backend: where the stages execute: ``local`` (this process, one after the other) or ``ray`` (each
        stage a Ray task; :mod:`specloco.pipeline.executor`). It changes no stage's inputs.
      address: the Ray cluster to connect to (``host:port`` or ``auto``); None with ``ray``: a new local one.
      strict_audit: refuse to train an STL method whose spec set fails its reward audit (a counterfactual
        behaviour scores at least as high as the expert at a speed the expert tracks): its training and
        evaluation stages are skipped with the reason "audit failed: ...". Without it such a set is
        trained and flagged (a warning in the run log and the report).
    """

    out: str
    preset: str = "smoke"
    settings: tuple[str, ...] = ("mg",)
    methods: tuple[str, ...] = ALL_METHODS
    horizons: tuple[int, ...] | None = None
    signal_window: str | int = "fixed"
    shared_params: str = SHARED_PARAMS[0]
    seeds: int = 1
    seed: int = 0
    specs: Mapping[str, str] = dataclasses.field(default_factory=dict)
    train_steps: int | None = None
    train_envs: int | None = None
    speeds: tuple[float, ...] | None = None
    rollouts: int | None = None
    eval_steps: int | None = None
    video: bool = True
    collect_trajectories: int | None = None
    collect_steps: int | None = None
    train_command: tuple[str, ...] | None = None
    init: str | None = None
    llm_model: str | None = None
    llm_provider: str | None = None
    llm_base_url: str | None = None
    llm_api_key_env: str | None = None
    llm_cache_dir: str | None = None
    llm_offline: bool = False
    refine: int = 0
    backend: str = "local"
    address: str | None = None
    strict_audit: bool = False

    def __post_init__(self) -> None:
        if self.shared_params not in SHARED_PARAMS:
            raise PipelineError(f"--shared-params must be one of {', '.join(SHARED_PARAMS)}, got {self.shared_params!r}")
        if self.backend not in ("local", "ray"):
            raise PipelineError(f"unknown backend {self.backend!r}; use local or ray")
        if self.address is not None and self.backend != "ray":
            raise PipelineError("--address names a Ray cluster; it needs --backend ray")
        if self.address is not None and not self.address.strip():
            raise PipelineError("--address is empty; give host:port of the Ray head, or auto")
        if self.preset not in PRESETS:
            raise PipelineError(f"unknown preset {self.preset!r}; use one of {', '.join(PRESETS)}")
        try:
            resolve_signal_window(self.signal_window, 0)
        except SettingError as err:
            raise PipelineError(f"--signal-window: {err}") from None
        if not self.settings or any(s not in SETTINGS for s in self.settings):
            raise PipelineError(f"--setting must be ga, mg or both, got {','.join(self.settings) or 'nothing'}")
        bad = [m for m in self.methods if m not in ALL_METHODS]
        if bad or not self.methods:
            raise PipelineError(f"unknown method(s) {', '.join(bad) or '(none given)'}; choose from {', '.join(ALL_METHODS)}")
        if len(set(self.methods)) != len(self.methods):
            raise PipelineError(f"--methods lists a method twice: {','.join(self.methods)}")
        if self.horizons is not None:
            if not self.horizons or any(isinstance(h, bool) or not isinstance(h, int) or h < 1 for h in self.horizons):
                raise PipelineError(f"--horizons must be integers >= 1, got {list(self.horizons)}")
            if len(set(self.horizons)) != len(self.horizons):
                raise PipelineError(f"--horizons lists a value twice: {list(self.horizons)}")
        if isinstance(self.seeds, bool) or not isinstance(self.seeds, int) or self.seeds < 1:
            raise PipelineError(f"--seeds must be an integer >= 1, got {self.seeds!r}")
        for m in self.specs:
            if m not in SOURCE_METHODS:
                raise PipelineError(f"--spec {m}=...: only the STL methods ({', '.join(STL_METHODS)}) and t2r take "
                                    "a source")
        if "t2r" in self.specs and not Path(self.specs["t2r"]).is_file():
            raise PipelineError(f"--spec t2r={self.specs['t2r']}: no such file (expected Text2Reward code, .py)")
        if self.init is not None and self.init != INIT_DISTILLED and not Path(self.init).is_dir():
            raise PipelineError(f"--init {self.init}: use 'distilled' or a run directory")
        if self.llm_model is not None and not self.llm_model.strip():
            raise PipelineError("--llm-model is empty; name the model as the server knows it")
        if self.llm_model is None:
            given = [n for n in ("llm_provider", "llm_base_url", "llm_api_key_env", "llm_cache_dir")
                     if getattr(self, n) is not None] + (["llm_offline"] if self.llm_offline else [])
            if given:
                raise PipelineError(f"--{given[0].replace('_', '-')} needs --llm-model (which model to ask)")
        if self.llm_provider is not None and self.llm_provider not in LLM_PROVIDERS:
            raise PipelineError(f"--llm-provider {self.llm_provider!r}: use one of {', '.join(sorted(LLM_PROVIDERS))}")
        if isinstance(self.refine, bool) or not isinstance(self.refine, int) or self.refine < 0:
            raise PipelineError(f"--refine must be an integer >= 0 (rounds after the first), got {self.refine!r}")
        if self.refine and not any(m in REFINE_METHODS for m in self.methods):
            raise PipelineError(f"--refine {self.refine}: none of the methods ({','.join(self.methods)}) is "
                                f"LLM-backed; refinement applies to {', '.join(REFINE_METHODS)}")
        for name in ("train_steps", "train_envs", "rollouts", "eval_steps", "collect_trajectories", "collect_steps"):
            v = getattr(self, name)
            if v is not None and (isinstance(v, bool) or not isinstance(v, int) or v < 1):
                raise PipelineError(f"{name} must be an integer >= 1, got {v!r}")

    @property
    def scale(self) -> PipelinePreset:
        p = PRESETS[self.preset]
        return dataclasses.replace(
            p,
            collect_trajectories=self.collect_trajectories or p.collect_trajectories,
            collect_steps=self.collect_steps or p.collect_steps,
            eval_speeds=tuple(self.speeds) if self.speeds else p.eval_speeds,
            eval_rollouts=self.rollouts or p.eval_rollouts,
            eval_steps=self.eval_steps or p.eval_steps,
        )

    def audit_protocol(self) -> dict[str, Any]:
        """The reward audit's protocol in this run (:class:`specloco.eval.audit.AuditConfig` fields):
        the preset's rollouts, steps and behaviours, its speeds (else the run's evaluation speeds), the
        evaluation warm-up and the run's seed."""
        sc = self.scale
        out = {"speeds": list(sc.audit_speeds if sc.audit_speeds is not None else sc.eval_speeds),
               "rollouts": sc.audit_rollouts, "steps": sc.audit_steps, "warmup": sc.eval_warmup, "seed": self.seed}
        if sc.audit_behaviours is not None:
            out["behaviours"] = list(sc.audit_behaviours)
        return out

    def to_dict(self) -> dict[str, Any]:
        d = dataclasses.asdict(self)
        d["scale"] = dataclasses.asdict(self.scale)
        return d


@dataclasses.dataclass(frozen=True)
class LLMConnection:
    """Which LLM a stage asks and where its answers are kept: the run's ``--llm-*`` flags.

    Attributes:
      model, provider, base_url, api_key_env: the connection (:class:`specloco.llm.client.ClientConfig`).
      cache_dir: the response cache folder (None: the default one).
      offline: replay from the cache only.
    """

    model: str
    provider: str | None = None
    base_url: str | None = None
    api_key_env: str | None = None
    cache_dir: str | None = None
    offline: bool = False

    @classmethod
    def from_run(cls, cfg: RunConfig, model: str) -> LLMConnection:
        """``cfg``'s connection, asking ``model``."""
        return cls(model=model, provider=cfg.llm_provider, base_url=cfg.llm_base_url,
                   api_key_env=cfg.llm_api_key_env, cache_dir=cfg.llm_cache_dir, offline=cfg.llm_offline)

    def client(self) -> ChatClient:
        """A client for the connection; a bad model or provider is a :class:`PipelineError`."""
        try:
            config = ClientConfig(model=self.model, provider=self.provider, base_url=self.base_url,
                                  api_key_env=self.api_key_env)
        except LLMConfigError as err:
            raise PipelineError(f"--llm-model {self.model!r}: {err}") from None
        return ChatClient(config, ResponseCache(self.cache_dir), offline=self.offline)
