"""Inverse kinematics: a wrist pose (position + hand axes) -> the seven arm joint angles.

The wrist pose fixes 6 of the 7 dofs; the seventh is the **swivel angle** psi of the elbow
about the shoulder-wrist line (the arm's redundancy). The solution is closed-form for a given
psi (positions from the triangle shoulder-elbow-wrist, then two Euler decompositions):

1. ``d = |W - S|``; elbow flexion ``q_e = arccos((d^2 - l_u^2 - l_f^2) / (2 l_u l_f))``.
2. The elbow lies on a circle about the line S-W: ``E = S + l_u (cos a w + sin a c(psi))``,
   with ``w = (W - S)/d``, ``cos a = (l_u^2 + d^2 - l_f^2)/(2 l_u d)`` and
   ``c(psi) = cos psi r + sin psi (r x w)``; ``r`` is the downward vertical made orthogonal to
   ``w``. psi = 0 puts the elbow at its lowest point, psi > 0 swings it outwards (to the right
   in a forward reach).
3. The humerus frame is ``[y x z, y, z]`` with ``z = -(E - S)/l_u`` and
   ``y = sin a w - cos a c`` (the elbow's flexion direction); shoulder angles from its
   X-Y'-Z'' Euler decomposition ``R_x(flex) R_y(-abd) R_z(rot)``.
4. The remaining rotation ``R_f^T R_h = R_z(pron) R_x(dev) R_y(wflex)`` gives the forearm and
   wrist angles (Z-X'-Y'' decomposition).

When psi is not given, it is chosen on a grid of ``n_swivel`` values over (-pi, pi]: among
the solutions inside every joint limit, the one of least discomfort
``sum_j ((q_j - mid_j) / half_range_j)^2`` (distance from the middle of each range, in the
spirit of Cruse's comfort cost). FK(IK(x)) equals x to rounding error for every psi.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cortexmodel.body.arm import HAND_AXES_IN_SEGMENT, Arm, ArmAngles, arm_forward
from cortexmodel.body.description import JOINT_NAMES
from cortexmodel.body.rotations import rot_x
from cortexmodel.errors import CortexmodelError


class UnreachableError(CortexmodelError):
    """A wrist pose the arm cannot take; the message says why (distance or which joint limit).

    Attributes
    ----------
    reason
        ``"too_far"``, ``"too_near"``, ``"elbow_limit"`` or ``"joint_limits"``.
    sample
        Index of the first failing sample of a path, or ``None`` for a single pose.
    """

    def __init__(self, message: str, *, reason: str, sample: int | None = None) -> None:
        self.reason = reason
        self.sample = sample
        super().__init__(message)


@dataclass(frozen=True)
class IKSolution:
    """Joint angles reaching a wrist pose, and the swivel angle (rad) that was used."""

    angles: ArmAngles
    swivel_rad: np.ndarray


def _swivel_basis(w_hat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    down = np.array([0.0, 0.0, -1.0])
    back = np.array([0.0, -1.0, 0.0])
    r = down - np.sum(down * w_hat, axis=-1, keepdims=True) * w_hat
    r_back = back - np.sum(back * w_hat, axis=-1, keepdims=True) * w_hat
    small = np.linalg.norm(r, axis=-1, keepdims=True) < 1e-6
    r = np.where(small, r_back, r)
    r = r / np.linalg.norm(r, axis=-1, keepdims=True)
    return r, np.cross(r, w_hat)


def _where(sample: int | None, n: int) -> str:
    return "" if n == 1 or sample is None else f" at sample {sample}"


def solve_arm(
    arm: Arm, wrist_mm: np.ndarray, hand_axes: np.ndarray, swivel_rad: np.ndarray
) -> np.ndarray:
    """Closed-form IK for given swivel angles, without limit checks (module steps 1-4).

    Shapes broadcast: ``wrist_mm (..., 3)``, ``hand_axes (..., 3, 3)``, ``swivel_rad (...)``.
    Returns joint angles ``(..., 7)`` in :data:`JOINT_NAMES` order.

    Raises
    ------
    UnreachableError
        If the wrist is farther than ``l_u + l_f`` or nearer than ``|l_u - l_f|`` (reason
        ``too_far``/``too_near``), naming the distance and the first failing sample.
    """
    w = np.asarray(wrist_mm, dtype=float)
    h = np.asarray(hand_axes, dtype=float)
    psi = np.asarray(swivel_rad, dtype=float)
    shape = np.broadcast_shapes(w.shape[:-1], h.shape[:-2], psi.shape)
    w = np.broadcast_to(w, (*shape, 3)).reshape(-1, 3)
    h = np.broadcast_to(h, (*shape, 3, 3)).reshape(-1, 3, 3)
    psi = np.broadcast_to(psi, shape).reshape(-1)
    u, f = arm.upper_arm_mm, arm.forearm_mm
    sw = w - arm.shoulder_mm
    d = np.linalg.norm(sw, axis=-1)
    n = len(d)
    far = d > u + f + 1e-9
    near = d < abs(u - f) - 1e-9
    if np.any(far):
        i = int(np.argmax(far))
        raise UnreachableError(
            f"wrist target{_where(i, n)} is {d[i]:.1f} mm from the shoulder, beyond the arm's "
            f"length {u + f:.1f} mm (upper arm {u:.0f} + forearm {f:.0f})",
            reason="too_far",
            sample=i,
        )
    if np.any(near):
        i = int(np.argmax(near))
        raise UnreachableError(
            f"wrist target{_where(i, n)} is {d[i]:.1f} mm from the shoulder, nearer than "
            f"|upper arm - forearm| = {abs(u - f):.1f} mm",
            reason="too_near",
            sample=i,
        )
    q_e = np.arccos(np.clip((d * d - u * u - f * f) / (2 * u * f), -1.0, 1.0))
    w_hat = sw / np.where(d < 1e-12, 1.0, d)[:, None]
    cos_a = np.clip((u * u + d * d - f * f) / (2 * u * np.where(d < 1e-12, 1.0, d)), -1, 1)
    sin_a = np.sqrt(1.0 - cos_a**2)
    r, b = _swivel_basis(w_hat)
    c = np.cos(psi)[:, None] * r + np.sin(psi)[:, None] * b
    e_u = cos_a[:, None] * w_hat + sin_a[:, None] * c
    y_u = sin_a[:, None] * w_hat - cos_a[:, None] * c
    z_u = -e_u
    r_u = np.stack([np.cross(y_u, z_u), y_u, z_u], axis=-1)
    # R_u = R_x(a) R_y(b) R_z(c), b = -abduction
    b_ang = np.arcsin(np.clip(r_u[:, 0, 2], -1.0, 1.0))
    flex = np.arctan2(-r_u[:, 1, 2], r_u[:, 2, 2])
    rot = np.arctan2(-r_u[:, 0, 1], r_u[:, 0, 0])
    r_f = r_u @ rot_x(q_e)
    r_h = h @ HAND_AXES_IN_SEGMENT.T
    rel = np.swapaxes(r_f, -1, -2) @ r_h
    # rel = R_z(pron) R_x(dev) R_y(wflex)
    dev = np.arcsin(np.clip(rel[:, 2, 1], -1.0, 1.0))
    pron = np.arctan2(-rel[:, 0, 1], rel[:, 1, 1])
    wflex = np.arctan2(-rel[:, 2, 0], rel[:, 2, 2])
    q = np.stack([flex, -b_ang, rot, q_e, pron, dev, wflex], axis=-1)
    return q.reshape(*shape, 7)


def discomfort(arm: Arm, q: np.ndarray) -> np.ndarray:
    """``sum_j ((q_j - mid_j) / half_range_j)^2`` over the joints, for angles ``(..., 7)``."""
    lo, hi = arm.limits_rad[:, 0], arm.limits_rad[:, 1]
    return np.sum(((q - (lo + hi) / 2) / ((hi - lo) / 2)) ** 2, axis=-1)


def limit_excess(arm: Arm, q: np.ndarray) -> np.ndarray:
    """How far (rad, >= 0) each joint of ``q (..., 7)`` lies outside its limits."""
    lo, hi = arm.limits_rad[:, 0], arm.limits_rad[:, 1]
    return np.maximum(lo - q, 0.0) + np.maximum(q - hi, 0.0)


def _limit_message(arm: Arm, q: np.ndarray) -> str:
    ex = limit_excess(arm, q)
    parts = [
        f"{JOINT_NAMES[j]} {q[j]:.3f} rad outside [{arm.limits_rad[j, 0]:.3f}, "
        f"{arm.limits_rad[j, 1]:.3f}]"
        for j in np.flatnonzero(ex > 1e-9)
    ]
    return "; ".join(parts)


def _check_elbow(arm: Arm, wrist_mm: np.ndarray) -> None:
    j = JOINT_NAMES.index("elbow_flexion")
    lo, hi = arm.limits_rad[j]
    d = float(np.linalg.norm(np.asarray(wrist_mm, dtype=float) - arm.shoulder_mm))
    d_min, d_max = arm.reach_mm
    if d > d_max + 1e-9 or d < d_min - 1e-9:
        side = "extension" if d > d_max else "flexion"
        raise UnreachableError(
            f"wrist target is {d:.1f} mm from the shoulder; the elbow's {side} limit "
            f"([{lo:.3f}, {hi:.3f}] rad) allows only {d_min:.1f}-{d_max:.1f} mm",
            reason="elbow_limit",
        )


def inverse_kinematics(
    arm: Arm,
    wrist_mm: np.ndarray,
    hand_axes: np.ndarray,
    *,
    swivel_rad: float | None = None,
    n_swivel: int = 720,
) -> IKSolution:
    """Joint angles that put the wrist marker at ``wrist_mm`` with hand axes ``hand_axes``.

    Parameters
    ----------
    arm
        The built arm (:func:`cortexmodel.body.build_arm`).
    wrist_mm
        Wrist marker target ``(3,)``, table frame, mm.
    hand_axes
        Target hand axes ``(3, 3)``, columns ``e_p, e_g, e_n``
        (:func:`cortexmodel.body.hand_frame` builds them from a palm direction and the
        grasping-plane normal).
    swivel_rad
        Elbow swivel angle; ``None`` picks the least-discomfort one inside the joint limits.
    n_swivel
        Grid size of the swivel search.

    Returns
    -------
    IKSolution
        Scalar joint angles (rad) inside every limit, and the swivel used.

    Raises
    ------
    UnreachableError
        Saying why: the distance (too far / too near / beyond the elbow's limits), or, when
        no swivel angle keeps all joints inside their limits, the joints that leave them at
        the least-violating swivel.
    """
    wrist = np.asarray(wrist_mm, dtype=float).reshape(3)
    axes = np.asarray(hand_axes, dtype=float).reshape(3, 3)
    if not np.allclose(axes.T @ axes, np.eye(3), atol=1e-6) or np.linalg.det(axes) < 0:
        raise ValueError("hand_axes must be a rotation matrix (orthonormal, det +1)")
    _check_elbow(arm, wrist)
    if swivel_rad is not None:
        psis = np.array([float(swivel_rad)])
    else:
        psis = np.linspace(-np.pi, np.pi, n_swivel, endpoint=False)
    q = solve_arm(arm, wrist, axes, psis)
    excess = np.sum(limit_excess(arm, q), axis=-1)
    ok = excess <= 1e-9
    if not np.any(ok):
        k = int(np.argmin(excess))
        where = f"swivel {psis[k]:.3f} rad" if swivel_rad is not None else (
            f"every swivel angle; closest at {psis[k]:.3f} rad"
        )
        raise UnreachableError(
            f"wrist pose needs joints beyond their limits ({where}): {_limit_message(arm, q[k])}",
            reason="joint_limits",
        )
    cost = np.where(ok, discomfort(arm, q), np.inf)
    k = int(np.argmin(cost))
    return IKSolution(angles=ArmAngles.from_array(q[k]), swivel_rad=np.asarray(psis[k]))


def inverse_kinematics_path(
    arm: Arm, wrist_mm: np.ndarray, hand_axes: np.ndarray, swivel_rad: np.ndarray
) -> ArmAngles:
    """IK along a path of wrist poses ``(n, 3)``/``(n, 3, 3)`` with given swivels ``(n,)``.

    Smooth inputs give smooth joint angles (the closed form is smooth away from the
    full-extension and Euler singularities, which the joint limits exclude).

    Raises
    ------
    UnreachableError
        At the first sample that is out of reach or outside a joint limit, naming it.
    """
    q = solve_arm(arm, wrist_mm, hand_axes, swivel_rad)
    excess = np.sum(limit_excess(arm, q), axis=-1)
    bad = np.flatnonzero(excess > 1e-9)
    if len(bad):
        i = int(bad[0])
        raise UnreachableError(
            f"path leaves the joint limits at sample {i}: {_limit_message(arm, q[i])}",
            reason="joint_limits",
            sample=i,
        )
    return ArmAngles.from_array(q)


def swivel_of(arm: Arm, angles: ArmAngles) -> np.ndarray:
    """The swivel angle (rad) of a posture: where its elbow sits about the shoulder-wrist line."""
    pose = arm_forward(arm, angles)
    sw = pose.wrist_mm - arm.shoulder_mm
    w_hat = sw / np.linalg.norm(sw, axis=-1, keepdims=True)
    se = pose.elbow_mm - arm.shoulder_mm
    perp = se - np.sum(se * w_hat, axis=-1, keepdims=True) * w_hat
    r, b = _swivel_basis(w_hat.reshape(-1, 3))
    r, b = r.reshape(w_hat.shape), b.reshape(w_hat.shape)
    return np.arctan2(np.sum(perp * b, axis=-1), np.sum(perp * r, axis=-1))
