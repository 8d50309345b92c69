"""Export a circuit as GraphML, GEXF, JSON (networkx node-link), DOT, PNG or SVG.

The file formats carry flat attributes so that Gephi, Cytoscape and networkx open them as
they are: node attributes ``name``, ``label``, ``brodmann``, ``kind``, ``system``, ``schemas``
(joined by ', '), ``lesioned``, ``lesion_severity`` and ``highlighted``; edge attributes
``strength``, ``reciprocal``, ``citations`` (codes joined by ', '), ``section``, ``status``,
``tract``, ``gain`` and ``lesioned``.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable
from pathlib import Path

import networkx as nx

from cortexmodel.circuit.graph import Circuit
from cortexmodel.circuit.lesions import lesion
from cortexmodel.errors import ValidationError
from cortexmodel.io import atomic_write

FORMATS = ("png", "svg", "dot", "graphml", "gexf", "json")


def apply_view(circuit: Circuit, lesions: Iterable[str] = ()) -> Circuit:
    """The circuit with each named area lesioned (the ``--lesion`` view)."""
    for name in lesions:
        circuit = lesion(circuit, name)
    return circuit


def flat_graph(circuit: Circuit, schema: str | None = None) -> nx.DiGraph:
    """A DiGraph with scalar attributes only (strings, numbers, booleans), for file formats."""
    highlighted = set(circuit.schema_areas(schema)) if schema else set()
    src = circuit.graph()
    g = nx.DiGraph()
    g.graph["name"] = "Iberall (1987) chapter VI circuit"
    if schema:
        g.graph["schema"] = schema
    for node, d in src.nodes(data=True):
        spec = circuit.area(node)
        g.add_node(
            node,
            name=d["name"],
            label=spec.display_label,
            brodmann=d["brodmann"] or "",
            kind=d["kind"],
            system=d["system"],
            schemas=", ".join(d["schemas"]),
            lesioned=d["lesion_severity"] > 0,
            lesion_severity=float(d["lesion_severity"]),
            highlighted=node in highlighted,
        )
    for s, t, d in src.edges(data=True):
        g.add_edge(
            s,
            t,
            strength=d["strength"],
            reciprocal=bool(d["reciprocal"]),
            citations=", ".join(d["citations"]),
            section=d["section"],
            status=d["status"],
            tract=d["tract"] or "",
            gain=float(d["gain"]),
            lesioned=d["lesion_severity"] > 0,
        )
    return g


def _dot_quote(value: object) -> str:
    text = str(value).replace("\\", "\\\\").replace('"', '\\"')
    return f'"{text}"'


def to_dot(g: nx.DiGraph) -> str:
    """Graphviz DOT text for a flat graph (written by hand, so no pydot is needed)."""
    from cortexmodel.circuit.drawing import SYSTEM_COLOURS

    lines = [
        "digraph circuit {",
        "  graph [rankdir=TB, splines=true, overlap=false, fontname=Helvetica];",
        '  node [shape=box, style="rounded,filled", fontname=Helvetica];',
        "  edge [fontname=Helvetica, fontsize=8];",
    ]
    for node, d in g.nodes(data=True):
        fill = "#dddddd" if d["lesioned"] else SYSTEM_COLOURS.get(d["system"], "#ffffff")
        attrs = {k: v for k, v in d.items()}
        attrs.update(label=d["label"], fillcolor=fill, penwidth=3 if d["highlighted"] else 1)
        body = ", ".join(f"{k}={_dot_quote(v)}" for k, v in attrs.items())
        lines.append(f"  {_dot_quote(node)} [{body}];")
    for s, t, d in g.edges(data=True):
        attrs = dict(d)
        attrs["style"] = {
            "established": "dashed" if d["strength"] == "light" else "solid",
            "unconfirmed": "dashed",
            "predicted": "dotted",
        }[d["status"]]
        attrs["penwidth"] = 2.0 if d["strength"] == "dense" else 0.8
        if d["lesioned"]:
            attrs["color"] = "#bbbbbb"
        body = ", ".join(f"{k}={_dot_quote(v)}" for k, v in attrs.items())
        lines.append(f"  {_dot_quote(s)} -> {_dot_quote(t)} [{body}];")
    lines.append("}")
    return "\n".join(lines) + "\n"


def export_circuit(
    circuit: Circuit,
    path: str | os.PathLike,
    fmt: str | None = None,
    *,
    lesions: Iterable[str] = (),
    schema: str | None = None,
    citations: bool = False,
) -> Path:
    """Write the circuit to ``path`` in ``fmt`` (default: from the suffix), atomically.

    Parameters
    ----------
    lesions
        Areas drawn lesioned (greyed out, with their connections).
    schema
        A schema whose contributing areas are highlighted (figure 40).
    citations
        Label the edges of PNG/SVG drawings with their citation codes.
    """
    path = Path(path)
    fmt = (fmt or path.suffix.lstrip(".")).lower()
    if fmt not in FORMATS:
        raise ValidationError(
            f"unknown format {fmt!r}", obj="graph", field="format", allowed=FORMATS
        )
    view = apply_view(circuit, lesions)
    if fmt in ("png", "svg"):
        from cortexmodel.circuit.drawing import draw_circuit

        def write_figure(tmp: Path) -> None:
            fig = draw_circuit(view, schema=schema, citations=citations)
            import matplotlib

            matplotlib.rcParams["svg.hashsalt"] = "cortexmodel"  # reproducible SVG ids
            meta = {"Date": None} if fmt == "svg" else {}
            fig.savefig(tmp, format=fmt, dpi=200 if fmt == "png" else None,
                        bbox_inches="tight", metadata=meta)
            import matplotlib.pyplot as plt

            plt.close(fig)

        return atomic_write(path, write_figure)
    g = flat_graph(view, schema)
    if fmt == "graphml":
        return atomic_write(path, lambda tmp: nx.write_graphml(g, tmp))
    if fmt == "gexf":
        return atomic_write(path, lambda tmp: nx.write_gexf(g, tmp))
    if fmt == "json":
        data = nx.node_link_data(g, edges="links")
        return atomic_write(
            path, lambda tmp: tmp.write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8")
        )
    return atomic_write(path, lambda tmp: tmp.write_text(to_dot(g), encoding="utf-8"))


def read_exported(path: str | os.PathLike, fmt: str | None = None) -> nx.DiGraph:
    """Read a GraphML, GEXF or JSON export back into a DiGraph (used by tests and users)."""
    path = Path(path)
    fmt = (fmt or path.suffix.lstrip(".")).lower()
    if fmt == "graphml":
        return nx.read_graphml(path)
    if fmt == "gexf":
        return nx.read_gexf(path)
    if fmt == "json":
        return nx.node_link_graph(json.loads(path.read_text(encoding="utf-8")), edges="links")
    raise ValidationError(
        f"cannot read back format {fmt!r}", field="format", allowed=("graphml", "gexf", "json")
    )
