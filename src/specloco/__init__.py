"""specloco: specification-driven locomotion learning."""

import os

# XLA:CPU logs two C++ ERROR lines for every executable it loads from the persistent compilation
# cache on hosts whose LLVM target carries tuning-only features (+prefer-no-gather, openxla/xla
# #44565); the load itself succeeds. Failures still surface as Python exceptions. Set the variable
# yourself to see XLA's C++ logs.
os.environ.setdefault("TF_CPP_MIN_LOG_LEVEL", "3")

__version__ = "0.1.0"
