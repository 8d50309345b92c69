"""Area behaviour modules chosen by each area's ``behaviour.kind`` (chapter VI section 8).

Public API::

    from cortexmodel.modules import build_network, register, registered_kinds, AreaModule

:func:`build_network` turns a :class:`~cortexmodel.circuit.Circuit` into one module per area,
wired by the circuit's edges and gains; the circuit is not changed.
"""

from cortexmodel.modules import cortical, subcortical  # noqa: F401  (register the kinds)
from cortexmodel.modules.registry import (
    AreaModule,
    Inputs,
    Network,
    build_network,
    register,
    registered_kinds,
)

__all__ = ["AreaModule", "Inputs", "Network", "build_network", "register", "registered_kinds"]
