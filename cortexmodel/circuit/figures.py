"""Reference figures of the circuit: the whole network, and two views of it."""

from __future__ import annotations

from pathlib import Path

from cortexmodel.circuit.export import export_circuit
from cortexmodel.circuit.loader import load_circuit


def make_reference_figures(out_dir: Path) -> list[Path]:
    """Write ``circuit.png``/``.svg`` (figure 37/39 style) and two views into ``out_dir``."""
    circuit = load_circuit()
    return [
        export_circuit(circuit, out_dir / "circuit.png"),
        export_circuit(circuit, out_dir / "circuit.svg"),
        export_circuit(circuit, out_dir / "circuit_enclose_schema.png", schema="Enclose"),
        export_circuit(circuit, out_dir / "circuit_sma_lesion.png", lesions=["SMA"]),
    ]
