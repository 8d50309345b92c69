"""Where the project's data lives: shipped areas and configs, and the dissertation reference.

The reference file ``iberall1987.yaml`` lives outside the package, in ``../shared/reference``
beside the project checkout. ``CORTEXMODEL_REFERENCE`` overrides its location.
"""

from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml

from cortexmodel.errors import CortexmodelError

PACKAGE_DIR = Path(__file__).resolve().parent
PROJECT_DIR = PACKAGE_DIR.parent
AREAS_DIR = PROJECT_DIR / "areas"
CONFIGS_DIR = PROJECT_DIR / "configs"
FIGURES_DIR = PROJECT_DIR / "figures"


def reference_path() -> Path:
    """Path of the dissertation's reference file (tables and key numbers).

    Looks at ``$CORTEXMODEL_REFERENCE`` first, then ``../shared/reference/iberall1987.yaml``
    beside the project and beside the working directory.
    """
    env = os.environ.get("CORTEXMODEL_REFERENCE")
    candidates = [Path(env)] if env else []
    for base in (PROJECT_DIR, Path.cwd()):
        candidates.append(base.parent / "shared" / "reference" / "iberall1987.yaml")
        candidates.append(base / "shared" / "reference" / "iberall1987.yaml")
    for path in candidates:
        if path.is_file():
            return path
    raise CortexmodelError(
        "reference file iberall1987.yaml not found; looked in "
        + ", ".join(str(p) for p in candidates)
        + " (set CORTEXMODEL_REFERENCE to its path)"
    )


@lru_cache(maxsize=1)
def _load_reference_cached(path: str) -> dict[str, Any]:
    with open(path, encoding="utf-8") as fh:
        return yaml.safe_load(fh)


def load_reference() -> dict[str, Any]:
    """The parsed reference file, as plain data (do not mutate it: it is cached)."""
    return _load_reference_cached(str(reference_path()))
