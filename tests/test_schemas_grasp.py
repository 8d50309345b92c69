"""Grasp geometry of the Preshape and Enclose schemas (sections V.3, V.5, V.9)."""

import numpy as np
import pytest

from cortexmodel.hand import index_forward, index_inverse, thumb_forward, thumb_inverse
from cortexmodel.paths import load_reference
from cortexmodel.schemas import (
    aperture_of,
    enclose_target,
    preshape_target,
    solve_desired_vf,
    touching_vf,
    vf_valid,
)
from cortexmodel.sim.params import TrialParams, reference_deltas
from cortexmodel.sim.plan import cached_selection, default_hand


@pytest.fixture(scope="module")
def hand():
    return default_hand()


@pytest.mark.parametrize("length_mm", [40.0, 80.0])
def test_desired_vf_puts_the_pads_on_the_ends_of_v(hand, length_mm):
    sel = cached_selection(hand, length_mm)
    sol = solve_desired_vf(hand, sel.r_mm, sel.phi_rad, length_mm)
    d = sol.desired.as_array()
    assert aperture_of(hand, d) == pytest.approx(length_mm, abs=1e-6)
    assert vf_valid(hand, d[None])[0]
    # the wrist is at (r_d, phi_d) from the centre of V (figure 25 geometry)
    p1, p2 = sol.pads_mm(length_mm / 2)
    centre = (p1 + p2) / 2
    approach = -centre  # from the centre to the wrist at the origin
    assert np.linalg.norm(approach) == pytest.approx(sel.r_mm, abs=1e-9)
    cos_phi = approach @ (p1 - centre) / (np.linalg.norm(approach) * length_mm / 2)
    assert np.arccos(cos_phi) == pytest.approx(sel.phi_rad, abs=1e-9)
    # O1 = -O2 along V within the hand's alignment tolerance (figure 31 condition)
    cm, mp, _ = thumb_inverse(hand, d[1], d[0])
    a, b, _ = index_inverse(hand, d[3], d[2])
    n1, n2 = thumb_forward(hand, cm, mp).normal, index_forward(hand, a, b).normal
    assert np.degrees(np.arccos(np.clip(n1 @ -n2, -1, 1))) <= np.degrees(
        hand.solution_maps.epsilon_rad) + 1e-9
    assert sol.alignment_error_rad <= hand.solution_maps.epsilon_rad


def test_preshape_is_larger_than_the_object_and_enclose_aims_inside(hand):
    params = TrialParams()
    for length in (40.0, 80.0):
        sel = cached_selection(hand, length)
        sol = solve_desired_vf(hand, sel.r_mm, sel.phi_rad, length)
        pre = preshape_target(hand, sol, length_mm=length,
                              clearance_mm=params.preshape_clearance_mm)
        assert vf_valid(hand, pre.as_array()[None])[0]
        assert aperture_of(hand, pre.as_array()) >= length + params.preshape_clearance_mm - 1e-6
        enc = enclose_target(hand, sol, length, params.delta2_r_mm)
        assert aperture_of(hand, enc.as_array()) == pytest.approx(
            length - 2 * params.delta2_r_mm, abs=1e-6)


def test_touching_posture_has_the_pads_together(hand):
    ref = load_reference()
    relaxed = np.array([ref[t]["R-4-45-MM"]["initial"][0] for t in (
        "table10_vf1_length", "table11_vf1_angle", "table12_vf2_length", "table13_vf2_angle")])
    from cortexmodel.schemas import VFConfig

    touch = touching_vf(hand, VFConfig.from_array(relaxed)).as_array()
    assert aperture_of(hand, touch) == pytest.approx(0.0, abs=1e-9)
    assert vf_valid(hand, touch[None])[0]


def test_deltas_come_from_the_reference_file():
    kin = load_reference()["kinematic_findings"]
    radius = load_reference()["paradigm"]["dowel_diameter_mm"] / 2
    d = reference_deltas()
    p = TrialParams()
    assert p.delta1_r_mm == d["delta1_r_mm"] == pytest.approx(np.mean(kin["r_ballpark_at_peak_mm"]))
    assert p.delta1_phi_rad == pytest.approx(max(kin["phi_change_after_peak_rad"]))
    assert p.delta2_r_mm == pytest.approx(min(kin["r_ballpark_at_peak_mm"]))
    assert p.delta2_phi_rad == pytest.approx(np.mean(kin["phi_change_after_peak_rad"]))
    assert p.preshape_clearance_mm == pytest.approx(
        2 * (max(kin["r_ballpark_at_peak_mm"]) + radius))
    assert TrialParams(delta1_r_mm=5.0).delta1_r_mm == 5.0  # a parameter, not a constant
