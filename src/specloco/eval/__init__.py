"""Evaluation: protocol metrics, gait classification, tables, plots and video (paper §IV)."""
