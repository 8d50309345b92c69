"""The cortical circuit of chapter VI: area specs, loader, graph, lesions and export."""

from cortexmodel.circuit.graph import Circuit
from cortexmodel.circuit.lesions import disconnect, lesion
from cortexmodel.circuit.loader import load_circuit, read_area_file
from cortexmodel.circuit.spec import SCHEMAS, SYSTEMS, AreaSpec, Connection

__all__ = [
    "SCHEMAS",
    "SYSTEMS",
    "AreaSpec",
    "Circuit",
    "Connection",
    "disconnect",
    "lesion",
    "load_circuit",
    "read_area_file",
]
