"""Area behaviour modules: the registry, edge-gain inputs, the first-order law, purity."""

import math

import pytest

from cortexmodel.circuit import lesion, load_circuit
from cortexmodel.errors import ValidationError
from cortexmodel.modules import Inputs, build_network, registered_kinds
from cortexmodel.sim.world import World


@pytest.fixture(scope="module")
def circuit():
    return load_circuit()


def test_every_area_kind_is_registered(circuit):
    kinds = set(registered_kinds())
    for spec in circuit.areas:
        assert spec.behaviour.kind in kinds, spec.id
    # the coordinated control program's areas have their own behaviour, not the relay
    for area in ("area7", "FEF", "PM", "area5", "APA", "SMA", "MI", "RN", "spinal"):
        assert circuit.area(area).behaviour.kind != "relay"


def test_unknown_kind_is_a_named_error(circuit):
    bad = circuit.area("SMA").model_copy(
        update={"behaviour": circuit.area("SMA").behaviour.model_copy(update={"kind": "nope"})})
    broken = type(circuit).from_specs(
        [bad if a.id == "SMA" else a for a in circuit.areas], citations=circuit.citations,
        sources=circuit.sources)
    with pytest.raises(ValidationError) as err:
        build_network(broken, 0.005)
    assert err.value.field == "behaviour.kind" and "SMA" in str(err.value)
    assert "enclose_inhibitor" in str(err.value)


def test_building_does_not_change_the_circuit(circuit):
    before = [a.model_dump() for a in circuit.areas]
    gains = {(s, t): d["gain"] for s, t, d in circuit.graph().edges(data=True)}
    net = build_network(circuit, 0.005)
    net.modules["SMA"].params["location_tolerance_mm"] = -1.0  # a module's copy only
    assert [a.model_dump() for a in circuit.areas] == before
    assert gains == {(s, t): d["gain"] for s, t, d in circuit.graph().edges(data=True)}
    assert circuit.area("SMA").parameters["location_tolerance_mm"] > 0


def test_inputs_sum_gain_weighted_outputs():
    outputs = {"a": {"x": 0.8, "y": 0.1}, "b": {"x": 0.5}, "c": {"z": 1.0}}
    inputs = Inputs((("a", 1.0), ("b", 0.5), ("c", 0.0)), outputs)
    assert inputs.signal("x") == pytest.approx(0.8 * 1.0 + 0.5 * 0.5)
    assert inputs.mean_signal("x") == pytest.approx((0.8 + 0.25) / 2)
    assert inputs.signal("z") == 0.0  # the lesioned (gain 0) source is silent
    assert inputs.from_area("b", "x") == pytest.approx(0.25)
    assert inputs.raw("b", "x") == pytest.approx(0.5)
    assert inputs.drive() == pytest.approx((0.8 + 0.25 + 0.0) / 3)


def test_a_lesioned_area_is_silent_along_its_edges(circuit):
    net = build_network(lesion(circuit, "SMA"), 0.005)
    out_edges = [(s, t) for (s, t) in net.edge_gain if s == "SMA"]
    assert out_edges and all(net.edge_gain[e] == 0.0 for e in out_edges)
    world = World()
    for _ in range(40):
        net.step(world)
    assert net.modules["SMA"].output["enclose_inhibition"] > 0.5  # it computes ...
    assert net.edge_signal("SMA", "MI", "enclose_inhibition") == 0.0  # ... but sends nothing


def test_first_order_step_follows_the_exponential_law(circuit):
    net = build_network(circuit, 0.005)
    retina = net.modules["retina"]
    tau = retina.params["time_constant_s"]
    world = World(object_visible=1.0)
    values = []
    for _ in range(3):
        net.step(world)
        values.append(retina.output["retinal_image"])
    for k, v in enumerate(values, start=1):
        assert v == pytest.approx(1.0 - math.exp(-k * 0.005 / tau), rel=1e-12)
