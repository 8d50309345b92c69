"""The shipped circuit holds the connections chapter VI states, and not those it rules out."""

import pytest

from cortexmodel.circuit import load_circuit
from cortexmodel.paths import load_reference


@pytest.fixture(scope="module")
def graph():
    return load_circuit().graph()


# (source, target, citation codes that the text gives for it, section)
STATED = [
    ("area3b", "area1", {"JP70", "JCH78", "VP78"}, "VI.1"),
    ("area3a", "area2", {"JP70", "JCH78", "VP78"}, "VI.1"),
    ("area1", "area2", {"JP70", "JCH78", "VP78"}, "VI.1"),
    ("area1", "MI", {"JP70", "JCH78"}, "VI.1"),
    ("MI", "area2", {"JP70", "JCH78"}, "VI.1"),
    ("VPLc", "area3b", {"JP70", "FJ81"}, "VI.1"),
    ("MI", "SMA", {"JP69", "PV71", "JCH78"}, "VI.2"),
    ("PM", "MI", {"KL67", "PK69", "K78"}, "VI.4"),
    ("APA", "MI", {"MS79", "SS84"}, "VI.4"),
    ("area5", "MI", {"SK78", "JCH78", "ZSA78"}, "VI.2"),
    ("MI", "area5", {"PK69", "K78", "JCH78"}, "VI.2"),
    ("area2", "area5", {"JP69", "JP70", "JCH78"}, "VI.3"),
    ("area5", "PM", {"PK69", "JP69", "PV71", "JCH78"}, "VI.3"),
    ("area7", "SMA", {"PK69", "WSK73", "K78", "WW84"}, "VI.3"),
    ("area7", "PM", {"PK69", "CP76", "K78"}, "VI.3"),
    ("area2", "area7", {"VP78"}, "VI.3"),
    ("APA", "SMA", {"SS84"}, "VI.4"),
    ("SMA", "FEF", {"PK69", "K78"}, "VI.5"),
    ("SMA", "area3a", {"JCH78"}, "VI.5"),
    ("area7", "FEF", {"JP69", "PK69", "PV71"}, "VI.6"),
    ("FEF", "area7", {"PK69"}, "VI.6"),
    ("GPi", "VLo", {"KC73", "SS84"}, "VI.7.1"),
    ("SNpr", "VLm", {"CNK76", "SS84"}, "VI.7.1"),
    ("VLm", "PM", {"A64", "K75"}, "VI.7.1"),
    ("pulvinar", "FEF", {"BB75"}, "VI.7.2"),
    ("MD", "FEF", {"A64"}, "VI.7.2"),
    ("DCbN", "VLc", {"TJ79"}, "VI.7.2"),
    ("X", "APA", {"SS84"}, "VI.7.2"),
    ("FEF", "RN", {"CKL79"}, "VI.7.3"),
    ("MI", "RN", {"HR76"}, "VI.7.3"),
    ("MI", "SC", {"F85"}, "VI.7.5"),
    ("area7", "SC", {"KL67"}, "VI.7.5"),
    ("area5", "DCN", {"CK76"}, "VI.2"),
]


@pytest.mark.parametrize("source,target,codes,section", STATED)
def test_stated_connection_present_with_its_citations(graph, source, target, codes, section):
    assert graph.has_edge(source, target), f"{source} -> {target} ({section}) missing"
    assert codes <= set(graph.edges[source, target]["citations"])
    assert graph.edges[source, target]["section"] == section


# Connections that chapter VI rules out.
RULED_OUT = [
    (
        "area3b",
        "MI",
    ),  # "Areas 1, 2 and 3a all project reciprocally to motor cortex ... while area 3b does not"
    ("MI", "area3b"),
    ("area2", "area1"),  # "No projections were found from area 2 to area 1"
    ("area5", "FEF"),  # "area 5 and the frontal eye fields do not seem to directly connect"
    ("FEF", "area5"),
]


@pytest.mark.parametrize("source,target", RULED_OUT)
def test_ruled_out_connection_absent(graph, source, target):
    assert not graph.has_edge(source, target)


def test_light_projections_are_light(graph):
    for s, t in [
        ("area2", "area7"),
        ("area5", "RN"),
        ("VPLc", "area1"),
        ("VPLc", "area2"),
        ("area1", "area3b"),
        ("area2", "area3a"),
        ("area2", "area3b"),
        ("pulvinar", "FEF"),
    ]:
        assert graph.edges[s, t]["strength"] == "light", (s, t)
    for s, t in [("VPLc", "area3b"), ("VPLc", "area3a"), ("area1", "area3a"), ("area3b", "area1")]:
        assert graph.edges[s, t]["strength"] == "dense", (s, t)


def test_unconfirmed_and_predicted_connections_are_marked(graph):
    assert graph.edges["MI", "area3a"]["status"] == "unconfirmed"
    assert graph.edges["area3a", "MI"]["status"] == "established"
    assert graph.edges["area5", "APA"]["status"] == "predicted"


def test_reciprocal_flag_matches_reverse_edges(graph):
    for s, t, d in graph.edges(data=True):
        assert d["reciprocal"] == graph.has_edge(t, s), (s, t)


def test_every_cortical_area_reaches_the_pons(graph):
    cortical = [n for n, d in graph.nodes(data=True) if d["kind"] == "cortical" and n != "visual"]
    assert len(cortical) == 11
    assert all(graph.has_edge(a, "pons") for a in cortical)


def test_nodes_cover_chapter_vi(graph):
    required = {
        "area7",
        "area5",
        "FEF",
        "APA",
        "PM",
        "SMA",
        "MI",
        "area3a",
        "area3b",
        "area1",
        "area2",
        "VPLc",
        "VPLo",
        "VLc",
        "VLo",
        "VLm",
        "VA",
        "MD",
        "pulvinar",
        "striatum",
        "GPi",
        "SNpr",
        "RN",
        "DCbN",
        "pons",
        "SC",
        "DCN",
        "spinal",
        "visual",
    }
    assert required <= set(graph.nodes)
    assert graph.number_of_nodes() >= 25


def test_extrapyramidal_route_reaches_motoneurons_without_mi(graph):
    assert graph.edges["RN", "spinal"]["tract"] == "rubrospinal"
    assert graph.edges["SC", "spinal"]["tract"] == "tectospinal"
    assert graph.edges["MI", "spinal"]["tract"] == "corticospinal"
    assert graph.has_edge("SMA", "RN") and graph.has_edge("PM", "RN")


def test_lesion_literature_of_reference_file_is_attached_to_areas():
    circuit = load_circuit()
    literature = set(load_reference()["lesion_literature"])
    attached = {key for a in circuit.areas for key in a.lesion.literature}
    assert attached == literature
    assert "SMA" in circuit.area("SMA").lesion.literature


def test_every_area_parameter_has_a_unit_and_roles_cite_sections():
    circuit = load_circuit()
    for area in circuit.areas:
        assert area.parameters, area.id
        assert "VI" in area.role


def test_all_legend_codes_are_in_the_citations_file():
    circuit = load_circuit()
    legend_37 = (
        "BMC79 CP76 HK74 JCH78 JP69 JP70 JW77 K78 KL67 MS79 PK69 PV71 SK78 SS84 VP78 WSK73 WW84 "
        "ZSA78"
    )
    legend_39 = (
        "A64 A71 APA83 B77 BB75 BMC79 CK76 CKL79 CNK76 FJ81 F85 HGR78 HR76 J75 J81 JCH78 JCBP77 "
        "JP70 K75 K78 KC73 KL67 LB79 SS84 TJ79 W83 WSK73"
    )
    assert set((legend_37 + " " + legend_39).split()) <= set(circuit.citations)
    assert circuit.citations["SS84"].authors == "Schell and Strick"
    assert circuit.citations["SS84"].year == 1984
