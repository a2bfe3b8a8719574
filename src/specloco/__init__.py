"""specloco: specification-driven locomotion learning."""

__version__ = "0.1.0"
