"""Minimum-jerk transport (Flash & Hogan 1985) and smooth arm/marker trajectories."""

import numpy as np
import pytest

from cortexmodel.body import (
    WristPose,
    build_body,
    build_scene,
    condition_from_label,
    forward_markers,
    grasp_hand_axes,
    inverse_kinematics,
    joint_space_trajectory,
    load_body,
    minimum_jerk,
    minimum_jerk_profile,
    object_frame,
    quintic,
    reference_vf_state,
    sample_times,
    start_pose,
    task_space_trajectory,
    waterloo_conditions,
    within_limits,
    wrist_from_placement,
)
from cortexmodel.errors import CortexmodelError
from cortexmodel.paths import load_reference

REF = load_reference()
DESC = load_body()
BODY = build_body(DESC)


def test_samples_at_the_paradigms_rate():
    t = sample_times(REF["paradigm"]["trial_duration_s"])
    assert len(t) == REF["paradigm"]["trial_duration_s"] * REF["paradigm"]["sampling_hz"] + 1
    np.testing.assert_allclose(np.diff(t), 1 / REF["paradigm"]["sampling_hz"])
    with pytest.raises(CortexmodelError):
        sample_times(-1.0)


def test_minimum_jerk_law():
    tau = np.linspace(0, 1, 2001)
    s, ds, dds, ddds = minimum_jerk_profile(tau)
    assert s[0] == 0 and s[-1] == 1
    assert ds[0] == ds[-1] == 0 and dds[0] == dds[-1] == 0
    # peak speed at 50 % of the movement, 1.875 times the mean speed
    assert tau[np.argmax(ds)] == pytest.approx(0.5)
    assert ds.max() == pytest.approx(1.875)
    # bell: rises monotonically, then falls monotonically, symmetric about the middle
    half = len(tau) // 2
    assert np.all(np.diff(ds[: half + 1]) >= 0) and np.all(np.diff(ds[half:]) <= 0)
    np.testing.assert_allclose(ds, ds[::-1], atol=1e-12)
    # derivatives agree with finite differences of s
    np.testing.assert_allclose(np.gradient(s, tau)[1:-1], ds[1:-1], atol=1e-5)
    np.testing.assert_allclose(np.gradient(ds, tau)[1:-1], dds[1:-1], atol=1e-3)
    np.testing.assert_allclose(np.gradient(dds, tau)[5:-5], ddds[5:-5], atol=1e-2)


def test_minimum_jerk_has_the_least_jerk_among_quintic_competitors():
    # any other path with the same rest-to-rest ends adds a bump c t^3 (1-t)^3 and more jerk
    tau = np.linspace(0, 1, 4001)
    _, _, _, jerk = minimum_jerk_profile(tau)
    base = np.trapezoid(jerk**2, tau)
    assert base == pytest.approx(720.0, rel=1e-6)  # the integral of jerk^2 is 720 exactly
    bump_jerk = 6 - 72 * tau + 180 * tau**2 - 120 * tau**3  # d3/dt3 of t^3 (1 - t)^3
    for c in (-2.0, -0.5, 0.5, 2.0):
        other = np.trapezoid((jerk + c * bump_jerk) ** 2, tau)
        # the cross term vanishes (Euler-Lagrange), so every competitor costs more
        assert other == pytest.approx(base + c**2 * np.trapezoid(bump_jerk**2, tau), rel=1e-6)
        assert other > base


def test_vector_minimum_jerk_scales_with_distance_and_time():
    t = sample_times(0.8, 200.0)
    pos, vel, acc = minimum_jerk([0, 0, 0], [300.0, 0, -40.0], 0.8, t)
    np.testing.assert_allclose(pos[-1], [300, 0, -40])
    speed = np.linalg.norm(vel, axis=1)
    assert speed.max() == pytest.approx(1.875 * np.hypot(300, 40) / 0.8, rel=1e-3)
    assert t[np.argmax(speed)] == pytest.approx(0.4, abs=1 / 200)
    np.testing.assert_allclose(vel[[0, -1]], 0, atol=1e-12)
    np.testing.assert_allclose(acc[[0, -1]], 0, atol=1e-9)


def test_quintic_meets_its_boundary_conditions_and_reduces_to_minimum_jerk():
    t = np.linspace(0, 0.5, 101)
    pos, vel, acc = quintic([1.0], [20.0], [-5.0], [50.0], [-3.0], [7.0], 0.5, t)
    np.testing.assert_allclose([pos[0, 0], vel[0, 0], acc[0, 0]], [1, 20, -5], atol=1e-9)
    np.testing.assert_allclose([pos[-1, 0], vel[-1, 0], acc[-1, 0]], [50, -3, 7], atol=1e-8)
    rest = quintic([2.0], [0.0], [0.0], [9.0], [0.0], [0.0], 0.5, t)
    mj = minimum_jerk([2.0], [9.0], 0.5, t)
    for a, b in zip(rest, mj, strict=True):
        np.testing.assert_allclose(a, b, atol=1e-9)


def _reach(label, duration_s=1.0, orientation="joint"):
    cond = condition_from_label(label)
    sc = build_scene(cond, DESC)
    fr = object_frame(sc)
    place = REF["empirical_wrist_placement"]["summary"]
    wrist, _ = wrist_from_placement(fr, place["r_mm"], place["phi_rad"])
    final = reference_vf_state(cond, "final")
    end = WristPose(wrist, grasp_hand_axes(fr, wrist, BODY.hand, final))
    start = start_pose(sc, BODY, reference_vf_state(cond, "initial"))
    q0 = inverse_kinematics(BODY.arm, start.wrist_mm, start.hand_axes).angles
    return sc, end, q0, task_space_trajectory(BODY.arm, q0, end, duration_s,
                                              orientation=orientation)


@pytest.mark.parametrize("orientation", ["joint", "geodesic"])
def test_task_space_reach_is_bell_shaped_smooth_and_rigid(orientation):
    sc, end, q0, tr = _reach("R-4-90-MM", orientation=orientation)
    q = tr.angles.as_array()
    assert within_limits(BODY.arm, tr.angles).all()
    np.testing.assert_allclose(q[0], q0.as_array(), atol=1e-9)  # starts where the arm is
    # ends exactly at the target pose
    markers = forward_markers(BODY, tr.angles, reference_vf_state(sc.condition, "final"),
                              sc.dowel_centre_mm)
    np.testing.assert_allclose(markers["wrist"][-1], end.wrist_mm, atol=1e-6)
    np.testing.assert_allclose(tr.hand_axes[-1], end.hand_axes, atol=1e-9)
    # wrist speed: bell with its peak at 50 % and zero at both ends
    speed = np.linalg.norm(np.gradient(markers["wrist"], tr.t_s, axis=0), axis=1)
    assert tr.t_s[np.argmax(speed)] == pytest.approx(0.5, abs=0.01)
    assert speed[0] < 0.02 * speed.max() and speed[-1] < 0.02 * speed.max()
    # no jumps: joint velocity and acceleration bounded and continuous
    dq = np.diff(q, axis=0)
    assert np.abs(dq).max() < 0.05
    assert np.abs(np.diff(dq, axis=0)).max() < 1e-3
    # rigid-body invariants along the trajectory
    lengths = {
        "palm": np.linalg.norm(markers["index_mp"] - markers["wrist"], axis=1),
        "forearm marker": np.linalg.norm(markers["forearm"] - markers["wrist"], axis=1),
        "vf1": np.linalg.norm(markers["thumb"] - markers["wrist"], axis=1),
    }
    for value in lengths.values():
        np.testing.assert_allclose(value, value[0], atol=1e-9)
    assert lengths["palm"][0] == pytest.approx(DESC.segments.palm_mm)


def test_all_conditions_have_a_smooth_transport_inside_the_limits():
    for label in sorted({c.label[2:] for c in waterloo_conditions()}):
        _, _, _, tr = _reach("R-" + label, duration_s=0.6)
        assert within_limits(BODY.arm, tr.angles).all()
        assert np.abs(np.diff(tr.angles.as_array(), axis=0)).max() < 0.08


def test_joint_space_trajectory_blends_every_joint_along_one_profile():
    _, _, q0, tr = _reach("R-4-45-SS")
    t, q = joint_space_trajectory(q0, tr.angles[-1], 0.7, rate_hz=200.0)
    a = q.as_array()
    np.testing.assert_allclose(a[0], q0.as_array())
    np.testing.assert_allclose(a[-1], tr.angles[-1].as_array())
    frac = (a - a[0]) / (a[-1] - a[0])
    np.testing.assert_allclose(frac, np.broadcast_to(
        minimum_jerk_profile(t / 0.7)[0][:, None], frac.shape), atol=1e-9)
    assert within_limits(BODY.arm, q).all()


def test_bad_orientation_mode():
    _, end, q0, _ = _reach("R-4-90-SS")
    with pytest.raises(CortexmodelError, match="orientation"):
        task_space_trajectory(BODY.arm, q0, end, 1.0, orientation="spline")
