"""Forward kinematics of the whole body: joint angles + hand state -> the six Waterloo markers.

The markers are those of the experiment (chapter IV section 2; reference file
``paradigm.markers``): ``thumb``, ``index``, ``index_mp``, ``wrist``, ``forearm`` and
``object``. The wrist marker is the wrist point W of the arm chain (:mod:`cortexmodel.body.arm`);
the forearm marker lies ``forearm_marker_distance_mm`` proximal to it on the forearm axis; the
hand markers come from the hand model (:mod:`cortexmodel.body.hand`); the object marker is the
dowel centre, which the caller supplies (it moves once the dowel is lifted).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cortexmodel.body.arm import Arm, ArmAngles, arm_forward, build_arm
from cortexmodel.body.description import BodyDescription
from cortexmodel.body.hand import HandModel, default_hand, place_hand_markers
from cortexmodel.body.rotations import apply

#: The six markers of the experiment, in the order of :func:`markers_array`.
MARKER_NAMES: tuple[str, ...] = ("thumb", "index", "index_mp", "wrist", "forearm", "object")


@dataclass(frozen=True)
class Body:
    """An arm with a hand, ready for kinematics (built by :func:`build_body`)."""

    description: BodyDescription
    arm: Arm
    hand: HandModel
    forearm_marker_distance_mm: float


def build_body(description: BodyDescription, hand: HandModel | None = None) -> Body:
    """Build the kinematic body; ``hand`` defaults to the planar virtual-finger hand."""
    return Body(
        description=description,
        arm=build_arm(description),
        hand=default_hand(description) if hand is None else hand,
        forearm_marker_distance_mm=description.markers.forearm_marker_distance_mm,
    )


def forward_markers(
    body: Body, angles: ArmAngles, hand_state, object_mm: np.ndarray
) -> dict[str, np.ndarray]:
    """The six markers (mm, table frame) for joint angles and a hand state.

    Parameters
    ----------
    body
        The built body.
    angles
        Arm joint angles (rad); fields scalars or ``(n,)`` arrays.
    hand_state
        The hand model's state (for the default hand a
        :class:`~cortexmodel.body.hand.VirtualFingerState`), broadcastable with ``angles``.
    object_mm
        Dowel centre, ``(3,)`` or ``(n, 3)``.

    Returns
    -------
    dict
        Marker name -> ``(..., 3)`` positions, keys :data:`MARKER_NAMES`.
    """
    pose = arm_forward(body.arm, angles)
    out = place_hand_markers(body.hand, hand_state, pose.wrist_mm, pose.hand_axes)
    shape = np.broadcast_shapes(*(v.shape for v in out.values()), pose.wrist_mm.shape)
    out = {k: np.broadcast_to(v, shape) for k, v in out.items()}
    proximal = apply(pose.forearm_rotation, np.array([0.0, 0.0, 1.0]))
    out["wrist"] = np.broadcast_to(pose.wrist_mm, shape)
    out["forearm"] = np.broadcast_to(
        pose.wrist_mm + body.forearm_marker_distance_mm * proximal, shape
    )
    out["object"] = np.broadcast_to(np.asarray(object_mm, dtype=float), shape)
    return {name: np.array(out[name]) for name in MARKER_NAMES}


def markers_array(markers: dict[str, np.ndarray]) -> np.ndarray:
    """Stack a marker dict into ``(..., 6, 3)`` in :data:`MARKER_NAMES` order."""
    return np.stack([markers[name] for name in MARKER_NAMES], axis=-2)
