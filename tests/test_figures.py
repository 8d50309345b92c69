"""Every part listed by `cortexmodel figures` provides make_reference_figures."""

import importlib

import pytest

from cortexmodel.figures import FIGURE_MODULES


@pytest.mark.parametrize("name", FIGURE_MODULES)
def test_figure_modules_provide_make_reference_figures(name):
    module = importlib.import_module(name)
    assert callable(module.make_reference_figures)


def test_circuit_svg_is_reproducible(tmp_path):
    from cortexmodel.circuit import load_circuit
    from cortexmodel.circuit.export import export_circuit

    a = export_circuit(load_circuit(), tmp_path / "a.svg").read_bytes()
    b = export_circuit(load_circuit(), tmp_path / "b.svg").read_bytes()
    assert a == b
