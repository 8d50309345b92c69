"""Smooth trajectories: minimum-jerk transport of the wrist, and smooth joint trajectories.

Minimum jerk (Flash & Hogan 1985): among all paths from x0 to x1 in time T, the one that
minimises the integrated squared jerk, with zero velocity and acceleration at both ends, is

.. math::

    x(t) &= x_0 + (x_1 - x_0)\\,s(\\tau), \\qquad \\tau = t / T,\\\\
    s(\\tau) &= 10\\tau^3 - 15\\tau^4 + 6\\tau^5,\\\\
    \\dot x(t) &= \\frac{x_1 - x_0}{T}\\,30\\tau^2 (1 - \\tau)^2,\\qquad
    \\ddot x(t) = \\frac{x_1 - x_0}{T^2}\\,60\\tau (1 - \\tau)(1 - 2\\tau).

The speed is bell-shaped and symmetric, peaking at tau = 1/2 at 1.875 |x1 - x0| / T: the
transport component of Jeannerod (1981) that chapter IV recalls. With boundary velocities and
accelerations the minimiser is the general quintic (:func:`quintic`), which lets Move_fast hand
over to Move_slow (section V.6) without a stop.

Poses move along one min-jerk profile s(t): the wrist along the straight line, the elbow's
swivel angle linearly in s (plus a smooth bump ``b sin(pi s)`` if needed to stay inside the
shoulder's limits), and the hand's orientation either through its three forearm/wrist angles
blended along s (default) or along the geodesic ``R0 exp(s log(R0^T R1))``. Joint angles
follow from the closed-form IK at every sample (task-space interpolation), or directly as
min-jerk joint paths (joint-space interpolation). Samples are at the paradigm's 200 Hz
(reference file ``paradigm.sampling_hz``) unless told otherwise.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cortexmodel.body.arm import Arm, ArmAngles, arm_forward
from cortexmodel.body.description import JOINT_NAMES
from cortexmodel.body.ik import (
    UnreachableError,
    discomfort,
    inverse_kinematics,
    inverse_kinematics_path,
    limit_excess,
    solve_arm,
    swivel_of,
)
from cortexmodel.body.poses import WristPose
from cortexmodel.body.rotations import slerp
from cortexmodel.errors import CortexmodelError
from cortexmodel.paths import load_reference


def sample_times(duration_s: float, rate_hz: float | None = None) -> np.ndarray:
    """Sample times ``0, 1/rate, ..., duration`` (s); rate defaults to ``paradigm.sampling_hz``."""
    if duration_s <= 0:
        raise CortexmodelError(f"duration_s must be positive, got {duration_s}")
    rate = float(load_reference()["paradigm"]["sampling_hz"]) if rate_hz is None else rate_hz
    if rate <= 0:
        raise CortexmodelError(f"rate_hz must be positive, got {rate}")
    n = int(np.floor(duration_s * rate + 1e-9)) + 1
    return np.arange(n) / rate


def minimum_jerk_profile(tau: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Normalised min-jerk ``s, ds/dtau, d2s/dtau2, d3s/dtau3`` at ``tau`` (clipped to [0, 1]).

    Outside [0, 1] the profile holds its end values with zero derivatives.
    """
    t = np.asarray(tau, dtype=float)
    inside = (t >= 0.0) & (t <= 1.0)
    t = np.clip(t, 0.0, 1.0)
    s = t**3 * (10.0 - 15.0 * t + 6.0 * t * t)
    ds = 30.0 * t**2 * (1.0 - t) ** 2
    dds = 60.0 * t * (1.0 - t) * (1.0 - 2.0 * t)
    ddds = 60.0 - 360.0 * t + 360.0 * t * t
    return s, np.where(inside, ds, 0.0), np.where(inside, dds, 0.0), np.where(inside, ddds, 0.0)


def minimum_jerk(
    x0: np.ndarray, x1: np.ndarray, duration_s: float, t_s: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Min-jerk path from ``x0`` to ``x1`` (any shape ``(D,)``) sampled at ``t_s`` (module law).

    Returns
    -------
    position, velocity, acceleration
        ``(n, D)`` arrays in the units of ``x`` per s and per s^2.
    """
    x0 = np.asarray(x0, dtype=float)
    dx = np.asarray(x1, dtype=float) - x0
    s, ds, dds, _ = minimum_jerk_profile(np.asarray(t_s, dtype=float) / duration_s)
    return (
        x0 + s[:, None] * dx,
        ds[:, None] * dx / duration_s,
        dds[:, None] * dx / duration_s**2,
    )


def quintic(
    x0: np.ndarray, v0: np.ndarray, a0: np.ndarray,
    x1: np.ndarray, v1: np.ndarray, a1: np.ndarray,
    duration_s: float, t_s: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Minimum-jerk path with given end positions, velocities and accelerations.

    The Euler-Lagrange equation of the jerk cost is ``x^(6) = 0``, so the path is the quintic
    ``x(t) = sum_k c_k t^k`` whose six coefficients meet the six boundary conditions
    (Flash & Hogan 1985); with zero end velocities and accelerations it is
    :func:`minimum_jerk`. Shapes as in :func:`minimum_jerk`.
    """
    T = float(duration_s)
    x0, v0, a0, x1, v1, a1 = (np.atleast_1d(np.asarray(z, dtype=float)) for z in
                              (x0, v0, a0, x1, v1, a1))
    c0, c1, c2 = x0, v0, a0 / 2.0
    m = np.array([
        [T**3, T**4, T**5],
        [3 * T**2, 4 * T**3, 5 * T**4],
        [6 * T, 12 * T**2, 20 * T**3],
    ])
    rhs = np.stack([x1 - c0 - c1 * T - c2 * T**2, v1 - c1 - 2 * c2 * T, a1 - 2 * c2])
    c3, c4, c5 = np.linalg.solve(m, rhs)
    t = np.clip(np.asarray(t_s, dtype=float), 0.0, T)[:, None]
    pos = c0 + c1 * t + c2 * t**2 + c3 * t**3 + c4 * t**4 + c5 * t**5
    vel = c1 + 2 * c2 * t + 3 * c3 * t**2 + 4 * c4 * t**3 + 5 * c5 * t**4
    acc = 2 * c2 + 6 * c3 * t + 12 * c4 * t**2 + 20 * c5 * t**3
    return pos, vel, acc


@dataclass(frozen=True)
class ArmTrajectory:
    """A sampled arm movement: times (s), joint angles, wrist path and hand axes."""

    t_s: np.ndarray
    angles: ArmAngles
    wrist_mm: np.ndarray
    hand_axes: np.ndarray
    swivel_rad: np.ndarray
    progress: np.ndarray  # the min-jerk fraction s(t) in [0, 1]


def pose_path(
    start: WristPose, end: WristPose, duration_s: float, t_s: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Wrist positions ``(n, 3)``, hand axes ``(n, 3, 3)`` and progress ``s (n,)`` between poses."""
    s = minimum_jerk_profile(np.asarray(t_s, dtype=float) / duration_s)[0]
    wrist = start.wrist_mm + s[:, None] * (end.wrist_mm - start.wrist_mm)
    return wrist, slerp(start.hand_axes, end.hand_axes, s), s


def task_space_trajectory(
    arm: Arm,
    start: WristPose | ArmAngles,
    end: WristPose,
    duration_s: float,
    *,
    rate_hz: float | None = None,
    end_swivel_rad: float | None = None,
    orientation: str = "joint",
) -> ArmTrajectory:
    """Min-jerk wrist transport from ``start`` to ``end`` (straight wrist path, bell-shaped speed).

    The shoulder and elbow follow from the wrist position and the swivel angle at every
    sample (closed-form IK). The hand's orientation moves either

    - ``orientation="joint"`` (default): the forearm-rotation and two wrist angles go from
      their start to their end values along the same min-jerk profile. Being convex blends of
      two in-limit values they stay in their limits; the transport/orientation split mirrors
      Move Arm versus Orient Wrist (sections V.4, V.6);
    - ``orientation="geodesic"``: the hand axes turn along the geodesic between the end
      orientations, and all seven joints come from IK.

    Parameters
    ----------
    arm
        The built arm.
    start
        The current posture (its swivel is the start swivel) or a wrist pose (IK's
        least-discomfort posture).
    end
        Target wrist pose; reached exactly at ``t = duration_s``.
    duration_s
        Movement time T (s).
    rate_hz
        Sampling rate; default the paradigm's 200 Hz.
    end_swivel_rad
        Swivel at the end; default the IK's least-discomfort choice for ``end``.
    orientation
        ``"joint"`` or ``"geodesic"`` (see above).

    Raises
    ------
    UnreachableError
        If an end is unreachable, or a sample on the way leaves the joint limits (the message
        names the sample and the joint).
    """
    if orientation not in ("joint", "geodesic"):
        raise CortexmodelError(f"orientation must be 'joint' or 'geodesic', got {orientation!r}")
    if isinstance(start, ArmAngles):
        q0 = start.as_array()
        pose = arm_forward(arm, start)
        start_pose = WristPose(wrist_mm=pose.wrist_mm, hand_axes=pose.hand_axes)
        psi0 = float(swivel_of(arm, start))
    else:
        sol0 = inverse_kinematics(arm, start.wrist_mm, start.hand_axes)
        q0, psi0, start_pose = sol0.angles.as_array(), float(sol0.swivel_rad), start
    sol1 = inverse_kinematics(arm, end.wrist_mm, end.hand_axes, swivel_rad=end_swivel_rad)
    q1, psi1 = sol1.angles.as_array(), float(sol1.swivel_rad)
    t = sample_times(duration_s, rate_hz)
    wrist, axes, s = pose_path(start_pose, end, duration_s, t)
    if orientation == "geodesic":
        psi = _swivel_path(arm, wrist, axes, s, psi0, psi1, joints=slice(0, 7))
        angles = inverse_kinematics_path(arm, wrist, axes, psi)
    else:
        psi = _swivel_path(arm, wrist, axes, s, psi0, psi1, joints=slice(0, 4))
        q = solve_arm(arm, wrist, axes, psi)
        q[:, 4:] = q0[4:] + s[:, None] * (q1[4:] - q0[4:])
        bad = np.flatnonzero(np.sum(limit_excess(arm, q), axis=-1) > 1e-9)
        if len(bad):
            raise UnreachableError(
                f"path leaves the joint limits at sample {bad[0]}: "
                + ", ".join(f"{n} = {q[bad[0], j]:.3f} rad" for j, n in enumerate(JOINT_NAMES)),
                reason="joint_limits", sample=int(bad[0]),
            )
        angles = ArmAngles.from_array(q)
        axes = arm_forward(arm, angles).hand_axes
    return ArmTrajectory(t_s=t, angles=angles, wrist_mm=wrist, hand_axes=axes,
                         swivel_rad=psi, progress=s)


def _swivel_path(
    arm: Arm, wrist: np.ndarray, axes: np.ndarray, s: np.ndarray,
    psi0: float, psi1: float, *, joints: slice,
) -> np.ndarray:
    """Smooth swivel path ``psi0 + s dpsi + b sin(pi s)`` keeping ``joints`` inside their limits.

    The plain path (b = 0) is used when it stays inside the limits; otherwise the bump b is
    chosen on a grid for the least summed discomfort inside the limits. Falls back to the
    plain path (the caller's limit check then reports the failing sample).
    """
    dpsi = (psi1 - psi0 + np.pi) % (2 * np.pi) - np.pi  # the short way round
    plain = psi0 + s * dpsi

    def excess(path):
        return np.sum(limit_excess(arm, solve_arm(arm, wrist, axes, path))[:, joints], axis=-1)

    if np.all(excess(plain) <= 1e-9):
        return plain
    best, best_cost = plain, np.inf
    for b in np.linspace(-1.5, 1.5, 31):
        path = plain + b * np.sin(np.pi * s)
        q = solve_arm(arm, wrist, axes, path)
        if np.any(np.sum(limit_excess(arm, q)[:, joints], axis=-1) > 1e-9):
            continue
        cost = float(np.sum(discomfort(arm, q)))
        if cost < best_cost:
            best, best_cost = path, cost
    return best


def joint_space_trajectory(
    start: ArmAngles, end: ArmAngles, duration_s: float, *, rate_hz: float | None = None
) -> tuple[np.ndarray, ArmAngles]:
    """Min-jerk path of every joint from ``start`` to ``end`` (same profile for all joints).

    Both ends inside the limits imply every sample is (the path is a convex combination).
    Returns the sample times (s) and the joint angles ``(n,)`` per joint.
    """
    t = sample_times(duration_s, rate_hz)
    q, _, _ = minimum_jerk(start.as_array(), end.as_array(), duration_s, t)
    return t, ArmAngles.from_array(q)
