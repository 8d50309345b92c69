"""Task files (``configs/tasks/*.yaml``): task requirements as plain data (section III.2)."""

from __future__ import annotations

from pathlib import Path

from cortexmodel.config import load_yaml_model
from cortexmodel.opposition.vocabulary import TaskRequirements
from cortexmodel.paths import CONFIGS_DIR

TASKS_DIR = CONFIGS_DIR / "tasks"


def load_task(path: str | Path) -> TaskRequirements:
    """Read and validate a task file; errors name the file and the field."""
    path = Path(path)
    return load_yaml_model(TaskRequirements, path, obj=f"task {path.stem}")


def task_files() -> list[Path]:
    """The shipped task files, one per worked example of chapter III."""
    return sorted(TASKS_DIR.glob("*.yaml"))
