"""Lesions are pure functions of the circuit: they return new circuits and compose."""

import pytest

from cortexmodel.circuit import disconnect, lesion, load_circuit
from cortexmodel.errors import ValidationError


@pytest.fixture(scope="module")
def circuit():
    return load_circuit()


def test_lesion_returns_new_circuit_and_leaves_original(circuit):
    before = circuit.graph()
    lesioned = lesion(circuit, "SMA")
    assert lesioned is not circuit
    assert circuit.is_intact and circuit.severity("SMA") == 0.0
    assert lesioned.severity("SMA") == 1.0 and not lesioned.is_intact
    after = circuit.graph()
    assert dict(before.nodes(data=True)) == dict(after.nodes(data=True))
    assert list(before.edges(data=True)) == list(after.edges(data=True))


def test_lesion_silences_outputs_not_inputs(circuit):
    g = lesion(circuit, "SMA").graph()
    assert g.edges["SMA", "MI"]["gain"] == 0.0
    assert g.edges["MI", "SMA"]["gain"] == circuit.graph().edges["MI", "SMA"]["gain"] == 1.0
    assert g.edges["area2", "area7"]["gain"] == 0.5  # light connections default to half gain


def test_partial_lesions_compose(circuit):
    twice = lesion(lesion(circuit, "area 5", 0.5), "area5", 0.5)
    assert twice.severity("area5") == pytest.approx(0.75)
    assert twice.graph().edges["area5", "MI"]["gain"] == pytest.approx(0.25)
    both = lesion(lesion(circuit, "SMA"), "FEF", 0.3)
    assert both.severity("SMA") == 1.0 and both.severity("FEF") == pytest.approx(0.3)


def test_disconnect_cuts_one_connection(circuit):
    cut = disconnect(circuit, "area5", "MI", 0.6)
    g = cut.graph()
    assert g.edges["area5", "MI"]["gain"] == pytest.approx(0.4)
    assert g.edges["area5", "SMA"]["gain"] == 1.0
    assert cut.severity("area5") == 0.0
    with pytest.raises(ValidationError, match="no connection"):
        disconnect(circuit, "area3b", "MI")


def test_bad_lesions_are_named(circuit):
    with pytest.raises(ValidationError) as info:
        lesion(circuit, "area 99")
    assert "SMA" in info.value.allowed
    with pytest.raises(ValidationError, match=r"\[0, 1\]"):
        lesion(circuit, "SMA", 1.5)


def test_names_resolve_like_a_neuroscientist_writes_them(circuit):
    assert circuit.resolve("area 5") == "area5"
    assert circuit.resolve("3a") == "area3a"
    assert circuit.resolve("red nucleus") == "RN"
    assert circuit.resolve("sma") == "SMA"
