"""Selector parameter files: defaults from table 14, validation errors that name the field."""

import pytest

from cortexmodel.errors import ValidationError
from cortexmodel.paths import load_reference
from cortexmodel.selector import DEFAULT_PARAMS_PATH, load_selector_params


def test_default_weights_equal_table14_of_the_reference_file():
    table = load_reference()["approach_vector_selector"]["weights"]
    params = load_selector_params()
    for field in ("T", "F"):
        got = getattr(params.weights, field).model_dump()
        assert got == {k: float(v) for k, v in table[field].items()}


def test_default_is_the_texts_four_neighbours_and_global_pool_uses_table_wg():
    params = load_selector_params()
    assert params.neighbourhood == "four"
    assert "four" in load_reference()["approach_vector_selector"]["neighbourhood"]
    assert params.global_weights() == {"T": params.weights.T.Wg, "F": params.weights.F.Wg}
    assert params.replace(model="printed").global_weights() == {"T": 0.0, "F": 0.0}


def test_partial_weight_override_keeps_the_other_table14_values(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text(DEFAULT_PARAMS_PATH.read_text().replace(
        "weights: reference", "weights: {T: {WI: 0.05}}"))
    params = load_selector_params(path)
    table = load_reference()["approach_vector_selector"]["weights"]
    assert params.weights.T.WI == 0.05
    assert params.weights.T.W0 == table["T"]["W0"]
    assert params.weights.F.model_dump() == {k: float(v) for k, v in table["F"].items()}


@pytest.mark.parametrize(
    ("old", "new", "field"),
    [
        ("neighbourhood: four", "neighbourhood: six", "neighbourhood"),
        ("h1: ", "h1: -1.0 #", None),
        ("dt_tau: ", "dt_tau: -0.1 #", "dt_tau"),
        ("seed: 0", "seed: 0\nspeed: 3", "speed"),
    ],
)
def test_bad_parameter_files_name_the_file_and_field(tmp_path, old, new, field):
    path = tmp_path / "bad.yaml"
    text = DEFAULT_PARAMS_PATH.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))
    with pytest.raises(ValidationError) as err:
        load_selector_params(path)
    assert str(path) in str(err.value)
    if field:
        assert err.value.field == field
    if field == "neighbourhood":
        assert set(err.value.allowed) == {"four", "diagonal", "eight"}
