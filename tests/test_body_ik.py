"""Inverse kinematics: exact round trips, joint limits, and errors that say why."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cortexmodel.body import (
    ArmAngles,
    UnreachableError,
    arm_forward,
    build_arm,
    hand_frame,
    inverse_kinematics,
    inverse_kinematics_path,
    load_body,
    swivel_of,
    within_limits,
)
from cortexmodel.body.ik import solve_arm

ARM = build_arm(load_body())
LO, HI = ARM.limits_rad[:, 0], ARM.limits_rad[:, 1]


def test_closed_form_inverts_forward_kinematics_for_every_swivel():
    rng = np.random.default_rng(11)
    q = rng.uniform(LO, HI, (3000, 7))
    pose = arm_forward(ARM, ArmAngles.from_array(q))
    back = solve_arm(ARM, pose.wrist_mm, pose.hand_axes, swivel_of(ARM, ArmAngles.from_array(q)))
    np.testing.assert_allclose(back, q, atol=1e-9)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0.02, 0.98), min_size=7, max_size=7))
def test_fk_of_ik_returns_the_target_within_a_micrometre(fractions):
    q = LO + np.array(fractions) * (HI - LO)
    target = arm_forward(ARM, ArmAngles.from_array(q))
    sol = inverse_kinematics(ARM, target.wrist_mm, target.hand_axes)
    got = arm_forward(ARM, sol.angles)
    assert np.max(np.abs(got.wrist_mm - target.wrist_mm)) < 1e-6
    assert np.max(np.abs(got.hand_axes - target.hand_axes)) < 1e-9
    assert within_limits(ARM, sol.angles)


def test_chosen_solution_is_the_least_uncomfortable_feasible_one():
    q = (LO + HI) / 2
    target = arm_forward(ARM, ArmAngles.from_array(q))
    sol = inverse_kinematics(ARM, target.wrist_mm, target.hand_axes, n_swivel=1440)
    # the mid-range posture is itself a solution of zero discomfort
    np.testing.assert_allclose(sol.angles.as_array(), q, atol=5e-3)


def test_given_swivel_is_used_and_path_ik_matches():
    rng = np.random.default_rng(2)
    q = rng.uniform(LO + 0.2 * (HI - LO), HI - 0.2 * (HI - LO), (20, 7))
    pose = arm_forward(ARM, ArmAngles.from_array(q))
    psi = swivel_of(ARM, ArmAngles.from_array(q))
    path = inverse_kinematics_path(ARM, pose.wrist_mm, pose.hand_axes, psi)
    np.testing.assert_allclose(path.as_array(), q, atol=1e-9)
    one = inverse_kinematics(ARM, pose.wrist_mm[0], pose.hand_axes[0], swivel_rad=psi[0])
    np.testing.assert_allclose(one.angles.as_array(), q[0], atol=1e-9)


def _axes():
    return hand_frame(np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0]))


def test_too_far_says_how_far():
    target = ARM.shoulder_mm + np.array([0.0, 700.0, 0.0])
    with pytest.raises(UnreachableError, match=r"700\.0 mm from the shoulder") as info:
        inverse_kinematics(ARM, target, _axes())
    assert info.value.reason == "elbow_limit"
    with pytest.raises(UnreachableError, match="beyond the arm's length") as info:
        solve_arm(ARM, target, _axes(), 0.0)
    assert info.value.reason == "too_far"


def test_too_near_and_beyond_elbow_flexion():
    with pytest.raises(UnreachableError) as info:
        solve_arm(ARM, ARM.shoulder_mm + np.array([0.0, 30.0, 0.0]), _axes(), 0.0)
    assert info.value.reason == "too_near"
    d_min = ARM.reach_mm[0]
    with pytest.raises(UnreachableError, match="flexion limit") as info:
        inverse_kinematics(ARM, ARM.shoulder_mm + np.array([0.0, d_min - 20.0, 0.0]), _axes())
    assert info.value.reason == "elbow_limit"


def test_impossible_orientation_names_the_joints():
    # in reach, but the palm turned back towards the shoulder: the wrist cannot bend that far
    wrist = ARM.shoulder_mm + np.array([0.0, 400.0, -200.0])
    axes = hand_frame(np.array([0.0, -1.0, 0.0]), np.array([0.0, 0.0, 1.0]))
    with pytest.raises(UnreachableError, match="outside") as info:
        inverse_kinematics(ARM, wrist, axes)
    assert info.value.reason == "joint_limits"
    assert any(name in str(info.value) for name in ("wrist_flexion", "wrist_deviation",
                                                    "forearm_pronation"))


def test_path_reports_the_failing_sample():
    rng = np.random.default_rng(5)
    q = rng.uniform(LO + 0.1, HI - 0.1, (5, 7))
    q[3, 6] = HI[6] + 0.3  # wrist flexion beyond its limit at sample 3
    pose = arm_forward(ARM, ArmAngles.from_array(q))
    with pytest.raises(UnreachableError, match="sample 3") as info:
        inverse_kinematics_path(ARM, pose.wrist_mm, pose.hand_axes,
                                swivel_of(ARM, ArmAngles.from_array(q)))
    assert info.value.sample == 3


def test_rejects_a_non_rotation():
    with pytest.raises(ValueError, match="rotation"):
        inverse_kinematics(ARM, ARM.shoulder_mm + np.array([0, 400, -100]),
                           np.diag([1.0, 1.0, -1.0]))
