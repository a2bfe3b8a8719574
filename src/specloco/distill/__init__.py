"""Distillation: DAgger from an expert (scripted controller, oracle, trained policy) into the PPO policy
network, written as a training run directory."""
