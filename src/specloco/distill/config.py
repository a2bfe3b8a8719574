"""The distillation stage's configs (no JAX: the CLI builds its flags from them)."""

from __future__ import annotations

from dataclasses import dataclass, field

from specloco.errors import SpeclocoError


class DistillError(SpeclocoError):
    """A distillation run that cannot start or continue (bad expert, bad config, foreign run directory)."""


@dataclass(frozen=True)
class DaggerConfig:
    """The DAgger loop's settings. The defaults are the measured recipe of the bundled gait-aware policy
    (docs/distillation.md): about 12 minutes on 2 CPU cores.

    Attributes:
      iterations: K, rollout + regression rounds.
      envs: B, parallel envs per rollout.
      steps_per_iter: T, control steps per rollout (the aggregate grows by B·T pairs per iteration).
      beta: probability that the expert acts at a step of iteration 0.
      beta_decay: the probability is ``max(beta * beta_decay**i, beta_min)`` at iteration i.
      beta_min: its floor. The scripted expert keeps its own gait clock, so on states the student
        reached on its own for long its label answers a clock out of step with the legs; a floor keeps
        the expert acting often enough to hold the two in step.
      updates_per_iter: gradient steps per iteration, on minibatches drawn from the whole aggregate.
      minibatch: pairs per gradient step.
      learning_rate: Adam learning rate.
      action_std: the standard deviation the student's tanh-normal head is fitted to.
      eval_steps: control steps of the student-only rollout that measures survival after each iteration.
      episode_length: an episode restarts after this many steps (as in training).
      seed: PRNG seed.
    """

    iterations: int = 8
    envs: int = 128
    steps_per_iter: int = 500
    beta: float = 1.0
    beta_decay: float = 0.5
    beta_min: float = 0.5
    updates_per_iter: int = 6000
    minibatch: int = 2048
    learning_rate: float = 1e-3
    action_std: float = 0.2
    eval_steps: int = 200
    episode_length: int = 1000
    seed: int = 0

    def __post_init__(self) -> None:
        for name in ("iterations", "envs", "steps_per_iter", "updates_per_iter", "minibatch", "eval_steps",
                     "episode_length"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise DistillError(f"{name} must be an integer >= 1, got {value!r}")
        for name in ("beta", "beta_decay", "beta_min"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise DistillError(f"{name} must be in [0, 1], got {getattr(self, name)!r}")
        if not (self.learning_rate > 0 and self.action_std > 0):
            raise DistillError(f"learning_rate and action_std must be > 0, got {self.learning_rate!r} and "
                               f"{self.action_std!r}")

    def beta_at(self, iteration: int) -> float:
        return float(max(self.beta * self.beta_decay ** iteration, self.beta_min))


@dataclass(frozen=True)
class DistillConfig:
    """``specloco distill``'s config.

    Attributes:
      expert: an expert reference (:mod:`specloco.experts.reference`): ``scripted`` (the scripted gait
        controller; it picks the gait from |vx_cmd|), ``oracle`` (the expert-switching oracle), a
        training run directory (its policy), ...
      setting: ``mg`` (gait-aware) or ``ga`` (gait-agnostic): the observation layout of the student.
      preset: the training preset whose network sizes and env the student gets.
      vx_max: largest forward command of the rollouts (m/s).
      domain_randomization: randomise friction and joint gains per env, as training does.
      dagger: the DAgger loop's settings.
    """

    expert: str = "scripted"
    setting: str = "mg"
    preset: str = "smoke"
    vx_max: float = 2.1
    domain_randomization: bool = True
    dagger: DaggerConfig = field(default_factory=DaggerConfig)
