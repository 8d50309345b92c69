"""The Approach Vector Selector (Iberall 1987, chapter V, sections 7-8).

A modified Amari-Arbib competition network on the (r, phi) grid of wrist placements: two
excitatory fields T (VF1, fed by the solution map I_T) and F (VF2, fed by I_F), each with a row
pool and a column pool, cross-coupled so that both peak at the same cell. It runs as a Brian2
rate network (:mod:`cortexmodel.selector.network`) and as a vectorised numpy reference of the
same equations (:mod:`cortexmodel.selector.equations`).
"""

from cortexmodel.selector.params import (
    DEFAULT_PARAMS_PATH,
    SelectorParams,
    load_selector_params,
)
from cortexmodel.selector.select import (
    SelectionResult,
    select_approach_vector,
    select_batch,
)

__all__ = [
    "DEFAULT_PARAMS_PATH",
    "SelectionResult",
    "SelectorParams",
    "load_selector_params",
    "select_approach_vector",
    "select_batch",
]
