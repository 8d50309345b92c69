"""The selector on the hand's real solution maps (issue 2/6), and the select command."""

import json

import pytest

from cortexmodel.cli import main
from cortexmodel.selector import select_approach_vector

hand = pytest.importorskip("cortexmodel.hand.solution_maps")


@pytest.fixture(scope="module")
def maps_file(tmp_path_factory):
    from cortexmodel.hand import DEFAULT_HAND_PATH, load_hand

    maps = hand.compute_solution_maps(load_hand(DEFAULT_HAND_PATH), object_mm=40.0,
                                      epsilon_rad=None)
    path = tmp_path_factory.mktemp("maps") / "solution_maps.npz"
    maps.save_npz(path)
    return path, maps


def test_real_maps_give_one_peak_inside_the_support(maps_file):
    _, maps = maps_file
    res = select_approach_vector(maps.I_T, maps.I_F, maps.r_mm, maps.phi_rad)
    assert res.converged and res.single_peak
    i, j = res.winner
    assert maps.I_T[i, j] > 0 and maps.I_F[i, j] > 0


def test_select_cli_json_from_saved_maps(maps_file, capsys):
    path, maps = maps_file
    assert main(["select", "--maps", str(path), "--backend", "numpy", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in ("r_mm", "phi_rad", "converged", "converged_tau", "winner", "active_cells_T",
                "active_cells_F", "backend"):
        assert key in out
    assert out["backend"] == "numpy"
    i, j = out["winner"]
    assert out["r_mm"] == maps.r_mm[i] and out["phi_rad"] == maps.phi_rad[j]
    assert out["converged"] is True and out["converged_tau"] > 0


def test_select_cli_bad_params_file_exits_2(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("h0: 0.5\nh1: 0.1\n")
    assert main(["select", "--params", str(bad), "--backend", "numpy"]) == 2
    assert str(bad) in capsys.readouterr().err
