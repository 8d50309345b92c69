"""Lesioned trials (chapter VI): each deficit follows from edge gains through the dynamics."""

import numpy as np
import pytest

from cortexmodel.circuit import lesion, load_circuit
from cortexmodel.schemas import aperture_of, vf_valid
from cortexmodel.schemas.grasp_plan import synergy_open_vf, widest_vf
from cortexmodel.sim import run_trial
from cortexmodel.sim.plan import build_plan, default_hand
from cortexmodel.sim.trial import _Pads, default_params
from cortexmodel.sim.world import MinJerkProgram

KEY = "R-4-45-MM"


@pytest.fixture(scope="module")
def intact():
    return run_trial(KEY, seed=0)


def lesioned(area, severity=1.0, key=KEY, seed=0):
    return run_trial(key, circuit=lesion(load_circuit(), area, severity), seed=seed)


def test_severity_zero_is_the_intact_trial(intact):
    for area in ("area7", "area5", "FEF", "APA", "SMA", "MI"):
        r = lesioned(area, 0.0)
        assert r.outcome == intact.outcome and r.events == intact.events
        np.testing.assert_array_equal(r.series["aperture_mm"], intact.series["aperture_mm"])


def test_sma_lesion_closes_early_grasps_and_never_lets_go(intact):
    r = lesioned("SMA")
    onset, end = r.events["reach_onset"], r.summary["transport_end_s"]
    # Enclose starts well before the wrist is located (the intact circuit: ~0.9 of the transport)
    assert (r.events["enclose_onset"] - onset) / (end - onset) < 0.8
    assert r.events["enclose_onset"] < intact.events["enclose_onset"] - 0.1
    # the grasp reflex holds the dowel: contact and lift, but no release at the end
    assert r.events["contact"] is not None and r.events["lift"] is not None
    assert not r.outcome["released"] and intact.outcome["released"]
    assert r.series["internal_MI_hold"][-1] > 0.5


def test_area5_lesion_preshapes_by_vision_and_withdraws_on_contact(intact):
    r = lesioned("area5")
    # no kinesthetic gate reaches MI, yet the hand opens (visual feedforward route)
    assert r.series["gate_kinesthetic"].max() == 0.0
    assert r.summary["peak_aperture_mm"] is not None
    # ungated contact: avoidance and withdrawal, no lift
    assert r.series["internal_spinal_avoidance"].max() > 0.5
    assert r.outcome["withdrew"] and r.events["lift"] is None
    # intact: only a brief residue while the gate switches, below the 0.5 that starts avoidance
    assert intact.series["internal_spinal_avoidance"].max() < 0.5 and not intact.outcome["withdrew"]


def test_area5_lesion_preshape_is_noisier_than_the_intact_one():
    """Open-loop (visual) preshape: the peak aperture varies with the seed by about the
    visual_preshape_noise_mm of the two VF lengths; with area 5 the kinesthetic loop removes it."""
    def spread(circuit):
        ap = [run_trial(KEY, circuit=circuit, seed=s).series["aperture_mm"][150:230].max()
              for s in range(5)]
        return float(np.std(ap, ddof=1))

    assert spread(lesion(load_circuit(), "area5")) > 3 * spread(load_circuit())


def test_mi_lesion_leaves_a_whole_hand_palm_grasp():
    r = lesioned("MI")
    assert r.series["internal_spinal_finger_corticospinal"].max() == 0.0
    # undifferentiated extension during the transport, then flexion onto the dowel
    k_peak = int(np.argmax(r.series["aperture_mm"]))
    assert r.series["aperture_mm"][k_peak] > default_params().synergy_open_aperture_mm - 25
    assert r.series["internal_spinal_synergy_flexion"][k_peak] < 0.5
    assert r.events["contact"] is not None and r.outcome["opposition"] == "palm"
    assert not r.outcome["success"]  # success needs pad opposition


def test_apa_lesion_reaches_and_touches_with_a_misoriented_hand():
    key = "R-8-45-MM"
    intact_r, r = run_trial(key, seed=0), lesioned("APA", key=key)
    assert r.events["reach_onset"] is not None and r.events["enclose_onset"] is not None
    # APA's Orient Wrist command no longer reaches MI: the wrist is not turned
    assert r.series["schema_orient_wrist"].max() == 0.0
    plan = build_plan(key, default_params())
    swing = np.arccos(np.clip(plan.start_axes[:, 2] @ plan.final_axes[:, 2], -1, 1))
    # the grasping plane keeps its start orientation: the error at the touch is the full swing
    err = r.summary["orientation_error_at_contact_rad"]
    assert err == pytest.approx(swing, abs=1e-6)
    assert err > intact_r.summary["orientation_error_at_contact_rad"] + 0.15


def test_half_lesions_halve_what_reaches_the_targets(intact):
    """Severity 0.5 scales the area's outgoing gains by 1/2: the signals it sends arrive at
    half strength, and the deficits lie between intact and full lesion."""
    mi = lesioned("MI", 0.5)
    assert mi.series["internal_spinal_finger_corticospinal"].max() == pytest.approx(0.5, abs=0.02)
    assert mi.series["internal_spinal_whole_hand_synergy"].max() < 0.1  # cs still overrides it
    area5 = lesioned("area5", 0.5)
    assert area5.series["gate_kinesthetic"].max() == pytest.approx(0.5, abs=0.02)
    apa = lesioned("APA", 0.5)
    assert apa.series["schema_orient_wrist"].max() == pytest.approx(0.5, abs=0.02)
    sma = lesioned("SMA", 0.5)
    assert sma.series["enclose_inhibition"].max() == pytest.approx(0.5, abs=0.02)
    # half the inhibition: Enclose on time, but it no longer ends the tactile following
    full = lesioned("SMA", 1.0)
    assert full.events["enclose_onset"] < sma.events["enclose_onset"]
    assert not sma.outcome["released"] and intact.outcome["released"]


def test_side_of_the_dowel_is_a_contact_and_deeper_is_inside():
    params = default_params()
    plan = build_plan(KEY, params)
    pads = _Pads(plan, params)
    c = plan.scene.dowel_centre_mm
    normal = np.cross(pads.u, [0.0, 0.0, 1.0])
    normal /= np.linalg.norm(normal)
    on_side = c + 5.0 * pads.u + pads.radius * normal
    assert pads.state(on_side, c, +1.0) == (True, False)
    deep = c + 5.0 * pads.u + 0.2 * pads.radius * normal
    assert pads.state(deep, c, +1.0) == (False, True)
    clear = c + 5.0 * pads.u + (pads.radius + 3 * pads.tol) * normal
    assert pads.state(clear, c, +1.0) == (False, False)
    end_face = c + pads.half * pads.u + 0.5 * pads.lat * normal
    assert pads.state(end_face, c, +1.0)[0]


def test_synergy_opening_has_the_requested_aperture_inside_the_workspace():
    hand = default_hand()
    plan = build_plan(KEY, default_params())
    widest = aperture_of(hand, widest_vf(hand).as_array())
    for target in (100.0, 130.0):
        vf = synergy_open_vf(hand, plan.whole_hand_vf, target).as_array()
        assert aperture_of(hand, vf) == pytest.approx(target, abs=1e-6)
        assert vf_valid(hand, vf) and target < widest


def test_retarget_keeps_the_position_and_ends_at_the_new_goal():
    prog = MinJerkProgram(np.zeros(2), np.array([10.0, 0.0]), 1.0)
    prog.advance(1.0, 0.4)
    x = prog.position()
    prog.retarget(np.array([12.0, 3.0]))
    np.testing.assert_allclose(prog.position(), x)
    prog.advance(1.0, 0.6)
    np.testing.assert_allclose(prog.position(), [12.0, 3.0])
