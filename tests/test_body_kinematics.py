"""Forward kinematics against geometry worked out by hand, and the marker measures."""

import numpy as np
import pytest

from cortexmodel.body import (
    ArmAngles,
    VirtualFingerState,
    aperture_mm,
    arm_forward,
    build_body,
    dorsal_wrist_angle_rad,
    forward_markers,
    load_body,
    markers_array,
    measure_virtual_fingers,
)
from cortexmodel.body.arm import upper_arm_rotation
from cortexmodel.paths import load_reference

BODY = build_body(load_body())
ARM = BODY.arm
U, F = ARM.upper_arm_mm, ARM.forearm_mm
P = BODY.description.segments.palm_mm
D = BODY.forearm_marker_distance_mm
S = ARM.shoulder_mm
OBJ = np.array([0.0, 450.0, 110.0])


def angles(**kw):
    base = dict.fromkeys(ArmAngles.__dataclass_fields__, 0.0)
    base.update(kw)
    return ArmAngles(**base)


def vf(l1=130.0, t1=0.4, l2=120.0, t2=2.3):
    return VirtualFingerState(l1, t1, l2, t2)


def test_zero_posture_hangs_straight_down():
    pose = arm_forward(ARM, angles())
    np.testing.assert_allclose(pose.elbow_mm, S + np.array([0, 0, -U]), atol=1e-12)
    np.testing.assert_allclose(pose.wrist_mm, S + np.array([0, 0, -U - F]), atol=1e-12)
    # hand axes: palm vector down, palmar side medial (-x), radial side forward (+y)
    np.testing.assert_allclose(pose.hand_axes, [[0, -1, 0], [0, 0, 1], [-1, 0, 0]], atol=1e-12)


def test_elbow_at_right_angle_points_the_forearm_forward():
    pose = arm_forward(ARM, angles(elbow_flexion=np.pi / 2))
    np.testing.assert_allclose(pose.wrist_mm, S + np.array([0, F, -U]), atol=1e-9)


def test_shoulder_flexion_and_abduction_by_hand():
    pose = arm_forward(ARM, angles(shoulder_flexion=np.pi / 2))
    np.testing.assert_allclose(pose.wrist_mm, S + np.array([0, U + F, 0]), atol=1e-9)
    a = 0.6
    pose = arm_forward(ARM, angles(shoulder_abduction=a))
    np.testing.assert_allclose(pose.wrist_mm, S + (U + F) * np.array([np.sin(a), 0, -np.cos(a)]),
                               atol=1e-9)
    # internal rotation of 90 deg swings a forward-pointing forearm medially (-x)
    pose = arm_forward(ARM, angles(shoulder_rotation=np.pi / 2, elbow_flexion=np.pi / 2))
    np.testing.assert_allclose(pose.wrist_mm, S + np.array([-F, 0, -U]), atol=1e-9)


def test_upper_arm_rotation_is_orthonormal():
    r = upper_arm_rotation(np.array([0.3, -1.0]), np.array([0.2, 0.5]), np.array([1.0, -0.4]))
    np.testing.assert_allclose(r @ np.swapaxes(r, -1, -2), np.broadcast_to(np.eye(3), r.shape),
                               atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(r), 1.0)


def test_hand_markers_by_hand_in_the_zero_posture():
    state = vf()
    m = forward_markers(BODY, angles(), state, OBJ)
    w = S + np.array([0, 0, -U - F])
    e_p, e_g = np.array([0, 0, -1.0]), np.array([-1.0, 0, 0])
    np.testing.assert_allclose(m["wrist"], w)
    np.testing.assert_allclose(m["forearm"], w + np.array([0, 0, D]))
    np.testing.assert_allclose(m["index_mp"], w + P * e_p)
    np.testing.assert_allclose(m["thumb"], w + 130 * (np.cos(0.4) * e_p + np.sin(0.4) * e_g))
    np.testing.assert_allclose(
        m["index"], w + P * e_p + 120 * (-np.cos(2.3) * e_p + np.sin(2.3) * e_g))
    np.testing.assert_allclose(m["object"], OBJ)
    assert markers_array(m).shape == (6, 3)


def test_pronation_turns_the_palm_backwards_with_the_forearm_forward():
    q = angles(elbow_flexion=np.pi / 2, forearm_pronation=np.pi / 2)
    pose = arm_forward(ARM, q)
    # forearm forward: palm vector +y; pronated 90 deg: palmar side down, thumb side medial
    np.testing.assert_allclose(pose.hand_axes[:, 0], [0, 1, 0], atol=1e-12)
    np.testing.assert_allclose(pose.hand_axes[:, 1], [0, 0, -1], atol=1e-12)
    np.testing.assert_allclose(pose.hand_axes[:, 2], [-1, 0, 0], atol=1e-12)


def test_wrist_flexion_turns_the_palm_inside_the_grasping_plane():
    base = arm_forward(ARM, angles(forearm_pronation=0.4, wrist_deviation=-0.2))
    bent = arm_forward(ARM, angles(forearm_pronation=0.4, wrist_deviation=-0.2, wrist_flexion=0.7))
    np.testing.assert_allclose(bent.hand_axes[:, 2], base.hand_axes[:, 2], atol=1e-12)
    assert not np.allclose(bent.hand_axes[:, 0], base.hand_axes[:, 0])


def test_dorsal_wrist_angle_of_the_measuring_posture():
    # the reference's measuring posture: palm vector 150 deg (dorsal) from the forearm
    dorsal = np.deg2rad(load_reference()["hand"]["palm_to_forearm_dorsal_angle_deg"])
    m = forward_markers(BODY, angles(wrist_flexion=-(np.pi - dorsal)), vf(), OBJ)
    assert dorsal_wrist_angle_rad(m) == pytest.approx(dorsal)
    straight = forward_markers(BODY, angles(), vf(), OBJ)
    assert dorsal_wrist_angle_rad(straight) == pytest.approx(np.pi)


def test_measures_invert_the_virtual_finger_hand():
    ref = load_reference()
    rng = np.random.default_rng(3)
    q = ArmAngles.from_array(rng.uniform(ARM.limits_rad[:, 0], ARM.limits_rad[:, 1], (50, 7)))
    for key in ref["table10_vf1_length"]:
        state = VirtualFingerState(*(ref[t][key]["final"][0] for t in (
            "table10_vf1_length", "table11_vf1_angle", "table12_vf2_length",
            "table13_vf2_angle")))
        m = forward_markers(BODY, q, state, OBJ)
        back = measure_virtual_fingers(m)
        np.testing.assert_allclose(back.as_array(), np.broadcast_to(state.as_array(), (50, 4)),
                                   atol=1e-9)
        # aperture by the law of cosines in the grasping plane
        t = state.vf1_length_mm * np.array([np.cos(state.vf1_angle_rad),
                                            np.sin(state.vf1_angle_rad)])
        i = np.array([P - state.vf2_length_mm * np.cos(state.vf2_angle_rad),
                      state.vf2_length_mm * np.sin(state.vf2_angle_rad)])
        np.testing.assert_allclose(aperture_mm(m), np.linalg.norm(t - i), rtol=1e-12)


def test_segment_lengths_are_rigid_over_random_postures():
    rng = np.random.default_rng(7)
    q = ArmAngles.from_array(rng.uniform(-3, 3, (200, 7)))
    state = VirtualFingerState(rng.uniform(100, 150, 200), rng.uniform(0, 1, 200), 120.0, 2.3)
    m = forward_markers(BODY, q, state, OBJ)
    pose = arm_forward(ARM, q)
    np.testing.assert_allclose(np.linalg.norm(pose.elbow_mm - S, axis=-1), U)
    np.testing.assert_allclose(np.linalg.norm(m["wrist"] - pose.elbow_mm, axis=-1), F)
    np.testing.assert_allclose(np.linalg.norm(m["index_mp"] - m["wrist"], axis=-1), P)
    np.testing.assert_allclose(np.linalg.norm(m["forearm"] - m["wrist"], axis=-1), D)
    # the four hand markers lie in one plane: the grasping plane
    normal = pose.hand_axes[..., 2]
    for name in ("thumb", "index", "index_mp"):
        np.testing.assert_allclose(np.sum((m[name] - m["wrist"]) * normal, axis=-1), 0,
                                   atol=1e-9)
    # VF1 x VF2 = l1 l2 sin(theta1 + theta2) e_n: the grasping-plane normal of section V.2
    cross = np.cross(m["thumb"] - m["wrist"], m["index"] - m["index_mp"])
    expected = (state.vf1_length_mm * state.vf2_length_mm
                * np.sin(state.vf1_angle_rad + state.vf2_angle_rad))[:, None] * normal
    np.testing.assert_allclose(cross, expected, atol=1e-8)
