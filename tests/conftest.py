"""Test-wide settings: a non-interactive matplotlib, and caches kept inside the project."""

import os
from pathlib import Path

PROJECT = Path(__file__).resolve().parent.parent
os.environ.setdefault("MPLBACKEND", "Agg")
os.environ.setdefault("MPLCONFIGDIR", str(PROJECT / ".mplconfig"))
