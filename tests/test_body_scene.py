"""The Waterloo workspace: conditions, dowel geometry, placements, and reachable poses."""

import numpy as np
import pytest

from cortexmodel.body import (
    WaterlooCondition,
    WristPose,
    build_body,
    build_scene,
    condition_from_label,
    forward_markers,
    grasp_hand_axes,
    inverse_kinematics,
    load_body,
    object_frame,
    placement_of_wrist,
    reference_vf_state,
    start_pose,
    waterloo_conditions,
    within_limits,
    wrist_from_placement,
)
from cortexmodel.config import validate_model
from cortexmodel.errors import ValidationError
from cortexmodel.paths import load_reference

REF = load_reference()
PAR = REF["paradigm"]
DESC = load_body()
BODY = build_body(DESC)
CONDITIONS = waterloo_conditions()


def test_there_are_the_papers_32_conditions_and_labels_match_the_tables():
    labels = [c.label for c in CONDITIONS]
    assert len(set(labels)) == PAR["conditions"] == len(CONDITIONS)
    assert set(REF["table6_peak_aperture"]) <= set(labels)
    for label in labels:
        assert condition_from_label(label).label == label


def test_bad_condition_values_are_rejected_with_the_allowed_values():
    with pytest.raises(ValidationError, match="R-4-45-MM"):
        condition_from_label("X-4-45-MM")
    with pytest.raises(ValidationError, match="R-8-90-SS"):
        condition_from_label("R-5-45-MM")
    data = {"object_position": "midline", "orientation_deg": 30, "dowel_length_mm": 40,
            "start_position": "midline", "start_posture": "relaxed"}
    pattern = r"not a Waterloo value \(allowed: \[45, 90\]\)"
    with pytest.raises(ValidationError, match=pattern) as info:
        validate_model(WaterlooCondition, data, file="trial.yaml", obj="condition")
    assert info.value.file == "trial.yaml" and info.value.field == "orientation_deg"


@pytest.mark.parametrize("condition", CONDITIONS, ids=lambda c: c.label)
def test_dowel_geometry_matches_the_paradigm(condition):
    sc = build_scene(condition, DESC)
    c = sc.dowel_centre_mm
    assert c[1] == PAR["dowel_distance_from_table_edge_mm"]
    assert c[2] == PAR["dowel_height_above_table_mm"]
    assert sc.start_mark_mm[1] == PAR["start_distance_from_table_edge_mm"]
    expected_x = {"midline": 0.0, "shoulder": DESC.shoulder.acromion_x_mm}
    assert c[0] == expected_x[condition.object_position]
    assert sc.start_mark_mm[0] == expected_x[condition.start_position]
    # V along the dowel, |V| = its length, horizontal, at the stated angle to the sagittal plane
    v = sc.opposition_vector_mm
    assert np.linalg.norm(v) == pytest.approx(condition.dowel_length_mm)
    assert v[2] == 0.0
    to_plane = np.degrees(np.arcsin(abs(v[0]) / np.linalg.norm(v)))
    assert to_plane == pytest.approx(condition.orientation_deg)
    np.testing.assert_allclose((sc.thumb_end_mm + sc.index_end_mm) / 2, c)
    # same sagittal plane: the dowel centre is the paradigm's sagittal reach from the mark
    if condition.start_position == condition.object_position:
        assert np.linalg.norm((c - sc.start_mark_mm)[:2]) == pytest.approx(
            PAR["sagittal_reach_mm"])
    else:
        assert np.linalg.norm((c - sc.start_mark_mm)[:2]) > PAR["sagittal_reach_mm"]


def test_scene_defaults_follow_table8_thumb_on_the_wrist_side():
    # default: the thumb takes the right end, and the near end of the 45 deg dowel
    sc90 = build_scene(condition_from_label("R-4-90-MM"), DESC)
    sc45 = build_scene(condition_from_label("R-4-45-MM"), DESC)
    assert sc90.thumb_end_mm[0] > sc90.index_end_mm[0]
    assert sc45.thumb_end_mm[1] < sc45.index_end_mm[1]
    other = build_scene(condition_from_label("R-4-45-MM"), DESC, far_end_side="right",
                        thumb_end="left")
    assert other.thumb_end_mm[1] < other.index_end_mm[1]
    assert other.thumb_end_mm[0] < other.index_end_mm[0]
    with pytest.raises(ValidationError, match="allowed: left, right"):
        build_scene(condition_from_label("R-4-45-MM"), DESC, thumb_end="top")


def test_object_frame_is_orthonormal_and_contains_the_toward_point():
    sc = build_scene(condition_from_label("R-4-45-SS"), DESC)
    fr = object_frame(sc)
    np.testing.assert_allclose(fr.rotation.T @ fr.rotation, np.eye(3), atol=1e-12)
    assert np.linalg.det(fr.rotation) == pytest.approx(1.0)
    local = fr.to_local(sc.shoulder_mm)
    assert local[2] == pytest.approx(0.0, abs=1e-9) and local[1] > 0
    np.testing.assert_allclose(fr.to_table(fr.to_local(sc.start_mark_mm)), sc.start_mark_mm,
                               atol=1e-9)
    rolled = object_frame(sc, roll_rad=0.3)
    assert np.dot(rolled.a, fr.a) == pytest.approx(np.cos(0.3))


def test_placement_round_trip_reproduces_r_and_phi():
    sc = build_scene(condition_from_label("R-4-90-SM"), DESC)
    fr = object_frame(sc)
    r = np.linspace(60, 250, 20)
    phi = np.linspace(0.05, 3.0, 20)
    wrist, approach = wrist_from_placement(fr, r, phi)
    r2, phi2 = placement_of_wrist(sc, wrist)
    np.testing.assert_allclose(r2, r, rtol=1e-12)
    np.testing.assert_allclose(phi2, phi, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(approach, axis=-1), 1.0)
    # the wrist lies in the object plane: A is orthogonal to the plane normal V x A
    np.testing.assert_allclose(fr.to_local(wrist)[:, 2], 0.0, atol=1e-9)


@pytest.mark.parametrize("condition", CONDITIONS, ids=lambda c: c.label)
def test_every_condition_has_a_reachable_grasp_and_start_pose(condition):
    sc = build_scene(condition, DESC)
    fr = object_frame(sc)
    place = REF["empirical_wrist_placement"]["summary"]
    wrist, _ = wrist_from_placement(fr, place["r_mm"], place["phi_rad"])
    final = reference_vf_state(condition, "final")
    axes = grasp_hand_axes(fr, wrist, BODY.hand, final)
    sol = inverse_kinematics(BODY.arm, wrist, axes)
    assert within_limits(BODY.arm, sol.angles)
    m = forward_markers(BODY, sol.angles, final, sc.dowel_centre_mm)
    np.testing.assert_allclose(m["wrist"], wrist, atol=1e-6)
    r, phi = placement_of_wrist(sc, m["wrist"])
    assert r == pytest.approx(place["r_mm"]) and phi == pytest.approx(place["phi_rad"])
    # Orient Wrist's goal: the grasping plane is the object plane
    normal = np.cross(m["index_mp"] - m["wrist"], m["thumb"] - m["wrist"])
    assert abs(np.dot(normal / np.linalg.norm(normal), fr.n)) == pytest.approx(1.0)
    # the fingertips' midpoint lies on the line from the wrist to V's centre
    mid = (m["thumb"] + m["index"]) / 2 - wrist
    to_c = sc.dowel_centre_mm - wrist
    assert np.linalg.norm(np.cross(mid, to_c)) / np.linalg.norm(mid) / np.linalg.norm(
        to_c) < 1e-9

    posture = "initial"
    state = reference_vf_state(condition, posture)
    if condition.start_posture == "touching":
        # pads together: keep VF1 and put the index marker on the thumb marker
        t = np.array([state.vf1_length_mm * np.cos(state.vf1_angle_rad),
                      state.vf1_length_mm * np.sin(state.vf1_angle_rad)])
        vf2 = t - [DESC.segments.palm_mm, 0.0]
        state = type(state)(state.vf1_length_mm, state.vf1_angle_rad, np.hypot(*vf2),
                            np.pi - np.arctan2(vf2[1], vf2[0]))
    start: WristPose = start_pose(sc, BODY, state)
    sol0 = inverse_kinematics(BODY.arm, start.wrist_mm, start.hand_axes)
    m0 = forward_markers(BODY, sol0.angles, state, sc.dowel_centre_mm)
    np.testing.assert_allclose(
        m0["index"], sc.start_mark_mm + np.array([0, 0, DESC.rest.index_marker_height_mm]),
        atol=1e-6)
    assert m0["wrist"][2] == pytest.approx(DESC.rest.wrist_height_mm)
    if condition.start_posture == "touching":
        assert np.linalg.norm(m0["thumb"] - m0["index"]) < 1e-9
