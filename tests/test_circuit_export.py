"""Exports read back with the same nodes, edges and attributes; views change the drawing data."""

import re
import shutil
import subprocess

import pytest

from cortexmodel.circuit import lesion, load_circuit
from cortexmodel.circuit.drawing import LESIONED_FACE, diagram
from cortexmodel.circuit.export import export_circuit, flat_graph, read_exported
from cortexmodel.cli import main

NODE_ATTRS = ("name", "brodmann", "kind", "system", "schemas")
EDGE_ATTRS = ("strength", "reciprocal", "citations")


@pytest.fixture(scope="module")
def circuit():
    return load_circuit()


@pytest.mark.parametrize("fmt", ["graphml", "gexf", "json"])
def test_export_round_trip(circuit, tmp_path, fmt):
    path = export_circuit(circuit, tmp_path / f"c.{fmt}")
    back = read_exported(path)
    expected = flat_graph(circuit)
    assert set(back.nodes) == set(expected.nodes)
    assert set(back.edges) == set(expected.edges)
    for node in expected.nodes:
        for attr in NODE_ATTRS:
            assert back.nodes[node][attr] == expected.nodes[node][attr], (node, attr)
    for edge in expected.edges:
        for attr in EDGE_ATTRS:
            assert back.edges[edge][attr] == expected.edges[edge][attr], (edge, attr)
    assert back.edges["APA", "SMA"]["citations"] == "SS84"
    assert back.nodes["SMA"]["schemas"] == "Preshape, Enclose"


def test_dot_lists_every_node_and_edge(circuit, tmp_path):
    text = export_circuit(circuit, tmp_path / "c.dot").read_text()
    g = circuit.graph()
    edges = set(re.findall(r'^\s*"([^"]+)" -> "([^"]+)"', text, flags=re.M))
    assert edges == set(g.edges)
    for node in g.nodes:
        assert re.search(rf'^\s*"{re.escape(node)}" \[', text, flags=re.M)


@pytest.mark.skipif(shutil.which("dot") is None, reason="Graphviz is not installed")
def test_dot_renders_with_graphviz(circuit, tmp_path):
    path = export_circuit(circuit, tmp_path / "c.dot")
    out = subprocess.run(["dot", "-Tsvg", str(path)], capture_output=True, text=True, check=True)
    assert out.stdout.count('class="node"') == len(circuit)


def test_cli_graphml_has_every_connection(tmp_path, circuit):
    out = tmp_path / "c.graphml"
    assert main(["graph", "--format", "graphml", "--out", str(out)]) == 0
    g = read_exported(out)
    assert g.number_of_nodes() >= 25
    assert set(g.edges) == {(s, c.target) for s, c in circuit.connections()}


@pytest.mark.parametrize("fmt", ["png", "svg"])
def test_cli_draws_figures(tmp_path, fmt):
    out = tmp_path / f"c.{fmt}"
    assert (
        main(["graph", "--out", str(out), "--lesion", "SMA", "--schema", "Enclose", "--citations"])
        == 0
    )
    head = out.read_bytes()[:64]
    assert head.startswith(b"\x89PNG") if fmt == "png" else b"<svg" in out.read_bytes()[:2000]
    assert not list(tmp_path.glob(".*"))  # the atomic write left no temporary file


def test_lesion_view_greys_the_area_and_its_connections(circuit):
    intact = diagram(circuit)
    lesioned = diagram(lesion(circuit, "SMA"))
    assert not intact.node("SMA").lesioned and lesioned.node("SMA").lesioned
    assert lesioned.node("SMA").face == LESIONED_FACE
    for s, t in [("SMA", "MI"), ("MI", "SMA"), ("SMA", "FEF")]:
        assert lesioned.edge(s, t).lesioned and not intact.edge(s, t).lesioned
        assert lesioned.edge(s, t).alpha < intact.edge(s, t).alpha
    assert lesioned.edge("area5", "MI") == intact.edge("area5", "MI")
    assert "SMA" in lesioned.title


def test_schema_view_highlights_contributing_areas(circuit):
    view = diagram(circuit, schema="Enclose")
    contributing = set(circuit.schema_areas("Enclose"))
    assert contributing == {"area5", "APA", "SMA", "MI", "area3a", "area3b", "area1", "area2", "RN"}
    for node in view.nodes:
        assert node.highlighted == (node.id in contributing)
        assert node.alpha == (1.0 if node.id in contributing else 0.3)
    assert view.edge("SMA", "MI").alpha > view.edge("area7", "FEF").alpha


def test_flat_graph_marks_views(circuit):
    g = flat_graph(lesion(circuit, "MI"), schema="Preshape")
    assert g.nodes["MI"]["lesioned"] and not g.nodes["SMA"]["lesioned"]
    assert g.edges["MI", "spinal"]["lesioned"] and g.edges["MI", "spinal"]["gain"] == 0.0
    assert g.nodes["APA"]["highlighted"] and not g.nodes["FEF"]["highlighted"]


def test_citation_labels_only_when_asked(circuit):
    assert diagram(circuit).edge("APA", "SMA").label == ""
    assert diagram(circuit, citations=True).edge("APA", "SMA").label == "SS84"
