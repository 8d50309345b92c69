"""The arm: a 7-dof chain from the shoulder to the hand, and its forward kinematics.

Chain (all rotations intrinsic, about segment-fixed axes; zero posture = arm hanging along
the trunk, elbow extended, forearm mid-prone with the thumb forward, wrist straight; in that
posture every segment frame is parallel to the table frame):

.. math::

    R_u &= R_x(q_\\mathrm{flex})\\,R_y(-q_\\mathrm{abd})\\,R_z(q_\\mathrm{rot})
        \\quad\\text{(shoulder, 3 dofs)}\\\\
    R_f &= R_u\\,R_x(q_\\mathrm{elbow}) \\quad\\text{(elbow flexion)}\\\\
    R_h &= R_f\\,R_z(q_\\mathrm{pron})\\,R_x(q_\\mathrm{dev})\\,R_y(q_\\mathrm{wflex})
        \\quad\\text{(forearm rotation, then the two wrist dofs)}\\\\
    E &= S + R_u\\,(0, 0, -l_u)^T, \\qquad W = E + R_f\\,(0, 0, -l_f)^T

with S the shoulder centre, E the elbow, W the wrist marker (the origin of opposition space,
reference file ``paradigm.markers.wrist``), l_u and l_f the upper-arm and forearm lengths.
The hand axes are ``H = [e_p, e_g, e_n] = R_h C`` with ``C`` mapping the zero posture's palm
vector (down, -z), palmar direction (medial, -x) and radial axis (thumb side, forward, +y).

Why this order: wrist flexion/extension turns about ``e_n``, the normal of the grasping
plane, so it moves the palm vector inside the plane and leaves the plane where it is; the
plane's orientation is set by the forearm rotation and the radial/ulnar deviation. These are
the two wrist dofs of Orient Wrist (section V.2 and V.4: psi_1 = abduction/adduction,
psi_2 = supination/pronation); the third (flexion, the dorsal wrist angle of table 9) places
opposition space inside the plane (the Preshape Schema's share, section V.4).
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from cortexmodel.body.description import JOINT_NAMES, BodyDescription
from cortexmodel.body.rotations import apply, rot_x, rot_y, rot_z

#: Hand axes in the hand segment frame: columns e_p (palm vector), e_g (palmar), e_n (radial).
HAND_AXES_IN_SEGMENT = np.array([[0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]])


@dataclass(frozen=True)
class ArmAngles:
    """Joint angles (rad) of the 7-dof arm; each field broadcasts (scalars or ``(n,)`` arrays).

    Attributes follow :data:`cortexmodel.body.description.JOINT_NAMES`; signs are documented on
    :class:`cortexmodel.body.description.JointLimits`.
    """

    shoulder_flexion: np.ndarray
    shoulder_abduction: np.ndarray
    shoulder_rotation: np.ndarray
    elbow_flexion: np.ndarray
    forearm_pronation: np.ndarray
    wrist_deviation: np.ndarray
    wrist_flexion: np.ndarray

    def as_array(self) -> np.ndarray:
        """Angles stacked on the last axis, shape ``(..., 7)`` in :data:`JOINT_NAMES` order."""
        return np.stack(np.broadcast_arrays(*(getattr(self, n) for n in JOINT_NAMES)), axis=-1)

    @classmethod
    def from_array(cls, values: np.ndarray) -> ArmAngles:
        """Build from an array ``(..., 7)`` in :data:`JOINT_NAMES` order."""
        v = np.asarray(values, dtype=float)
        if v.shape[-1] != len(JOINT_NAMES):
            raise ValueError(f"expected {len(JOINT_NAMES)} joint angles on the last axis")
        return cls(*(v[..., i] for i in range(len(JOINT_NAMES))))

    @classmethod
    def zeros(cls) -> ArmAngles:
        """The zero (reference) posture."""
        return cls(*([0.0] * len(fields(cls))))

    def __getitem__(self, index) -> ArmAngles:
        return ArmAngles.from_array(self.as_array()[index])


@dataclass(frozen=True)
class Arm:
    """Kinematic arm built from a :class:`BodyDescription` (the description is not changed)."""

    description: BodyDescription
    shoulder_mm: np.ndarray
    upper_arm_mm: float
    forearm_mm: float
    limits_rad: np.ndarray  # (7, 2): min, max per joint

    @property
    def reach_mm(self) -> tuple[float, float]:
        """Shortest and longest shoulder-to-wrist distance the elbow limits allow (mm)."""
        u, f = self.upper_arm_mm, self.forearm_mm
        lo, hi = self.limits_rad[JOINT_NAMES.index("elbow_flexion")]
        d = lambda q: float(np.sqrt(u * u + f * f + 2.0 * u * f * np.cos(q)))  # noqa: E731
        return d(min(hi, np.pi)), d(max(lo, 0.0))


def build_arm(body: BodyDescription) -> Arm:
    """Build the kinematic arm of ``body``."""
    return Arm(
        description=body,
        shoulder_mm=np.array(body.shoulder.centre_mm.as_tuple()),
        upper_arm_mm=body.segments.upper_arm_mm,
        forearm_mm=body.segments.forearm_mm,
        limits_rad=np.array(body.joint_limits_rad.as_pairs()),
    )


@dataclass(frozen=True)
class ArmPose:
    """Positions (mm, table frame) and segment rotations of the arm for some joint angles.

    ``hand_axes`` holds the columns ``e_p, e_g, e_n`` (see :func:`cortexmodel.body.hand_frame`).
    Leading dimensions follow the joint angles.
    """

    shoulder_mm: np.ndarray
    elbow_mm: np.ndarray
    wrist_mm: np.ndarray
    upper_arm_rotation: np.ndarray
    forearm_rotation: np.ndarray
    hand_axes: np.ndarray


def upper_arm_rotation(q_flex, q_abd, q_rot) -> np.ndarray:
    """Humerus rotation ``R_x(flex) R_y(-abd) R_z(rot)`` (rad in, ``(..., 3, 3)`` out)."""
    return rot_x(q_flex) @ rot_y(-np.asarray(q_abd, dtype=float)) @ rot_z(q_rot)


def arm_forward(arm: Arm, angles: ArmAngles) -> ArmPose:
    """Forward kinematics of the arm: joint positions and segment frames (module equations)."""
    q = angles.as_array()
    r_u = upper_arm_rotation(q[..., 0], q[..., 1], q[..., 2])
    r_f = r_u @ rot_x(q[..., 3])
    r_h = r_f @ rot_z(q[..., 4]) @ rot_x(q[..., 5]) @ rot_y(q[..., 6])
    down = np.array([0.0, 0.0, -1.0])
    elbow = arm.shoulder_mm + arm.upper_arm_mm * apply(r_u, down)
    wrist = elbow + arm.forearm_mm * apply(r_f, down)
    return ArmPose(
        shoulder_mm=np.broadcast_to(arm.shoulder_mm, wrist.shape).copy(),
        elbow_mm=elbow,
        wrist_mm=wrist,
        upper_arm_rotation=r_u,
        forearm_rotation=r_f,
        hand_axes=r_h @ HAND_AXES_IN_SEGMENT,
    )


def limit_violations(arm: Arm, angles: ArmAngles, *, tol_rad: float = 1e-9) -> list[str]:
    """Names (with values) of the joints outside their limits, at any sample."""
    q = np.atleast_2d(angles.as_array())
    out = []
    for i, name in enumerate(JOINT_NAMES):
        lo, hi = arm.limits_rad[i]
        bad = (q[..., i] < lo - tol_rad) | (q[..., i] > hi + tol_rad)
        if np.any(bad):
            worst = q[..., i][bad]
            out.append(
                f"{name} = {worst.flat[0]:.3f} rad outside [{lo:.3f}, {hi:.3f}]"
            )
    return out


def within_limits(arm: Arm, angles: ArmAngles, *, tol_rad: float = 1e-9) -> np.ndarray:
    """Boolean per sample: all seven joints inside their limits."""
    q = angles.as_array()
    lo, hi = arm.limits_rad[:, 0], arm.limits_rad[:, 1]
    return np.all((q >= lo - tol_rad) & (q <= hi + tol_rad), axis=-1)
