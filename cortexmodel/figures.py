"""Regenerate the reference figures in ``figures/`` (``cortexmodel figures``).

Each part of the framework that draws reference figures exposes
``make_reference_figures(out_dir) -> list[Path]``; this module calls them in the order of the
dissertation's chain.
"""

from __future__ import annotations

import importlib
from pathlib import Path

from cortexmodel.paths import FIGURES_DIR

FIGURE_MODULES = (
    "cortexmodel.circuit.figures",
    "cortexmodel.hand.figures",
    "cortexmodel.body.figures",
    "cortexmodel.selector.figures",
    "cortexmodel.sim.figures",
)


def make_all(out_dir: Path = FIGURES_DIR, only: tuple[str, ...] = ()) -> list[Path]:
    """Regenerate every reference figure into ``out_dir``; returns the written paths."""
    written: list[Path] = []
    for name in FIGURE_MODULES:
        short = name.split(".")[1]
        if only and short not in only:
            continue
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as err:
            if err.name is not None and name.startswith(err.name):
                continue
            raise
        written += module.make_reference_figures(Path(out_dir))
    return written
