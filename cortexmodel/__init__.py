"""cortexmodel: a runnable model of Iberall (1987), *A Neural Model of Human Prehension*.

The package follows the dissertation's chain: the cortical circuit of chapter VI
(:mod:`cortexmodel.circuit`), opposition space of chapter III (:mod:`cortexmodel.opposition`),
the hand's pad opposition space (:mod:`cortexmodel.hand`), the Approach Vector Selector of
chapter V (:mod:`cortexmodel.selector`) and the kinematic analysis of chapter IV
(:mod:`cortexmodel.analysis`).
"""

from cortexmodel.errors import CortexmodelError, ValidationError

__version__ = "0.1.0"

__all__ = ["CortexmodelError", "ValidationError", "__version__"]
