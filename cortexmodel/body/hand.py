"""The hand on the arm: virtual-finger state to hand markers, and measures taken from markers.

The hand frame (section V.2, figure 26) has its origin at the wrist marker W, the origin of
opposition space, and three axes (columns of the hand axes ``H``):

- ``e_p``: the palm vector's direction, W to the index MP marker M (length ``palm_mm``);
- ``e_n``: the normal of the grasping plane (the hand's radio-ulnar axis, thumb side);
- ``e_g = e_n x e_p``: in the grasping plane, towards the palmar side where the VFs lie.

The virtual fingers follow the reference file's table definitions (tables 10-13): VF1 runs from
W to the thumb marker T, VF2 from M to the index marker I; each VF angle is measured at the
VF's own origin from the palm segment towards the other origin, in the grasping plane:

.. math::

    T &= W + l_1 (\\cos\\theta_1\\,e_p + \\sin\\theta_1\\,e_g)\\\\
    M &= W + p\\,e_p\\\\
    I &= M + l_2 (-\\cos\\theta_2\\,e_p + \\sin\\theta_2\\,e_g)

so theta_1 = angle(M - W, T - W) and theta_2 = angle(W - M, I - M). With the measured angles
(theta_1 ~ 0.4, theta_2 ~ 2.3 rad) both fingertips lie on the palmar side and
VF1 x VF2 = l_1 l_2 sin(theta_1 + theta_2) e_n, the grasping-plane normal of section V.2.

The mapping is pluggable: anything with a ``hand_coordinates(state)`` method returning the
markers ``index_mp``, ``thumb`` and ``index`` as ``(..., 3)`` coordinates ``(u, v, w)`` along
``(e_p, e_g, e_n)`` (mm, relative to W) is a :class:`HandModel`; a detailed hand model of the
fingers' joints can replace :class:`VirtualFingerHand` without touching the arm.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from cortexmodel.body.description import BodyDescription
from cortexmodel.body.rotations import angle_between, apply

#: The hand markers a hand model places (reference file ``paradigm.markers``).
HAND_MARKERS: tuple[str, ...] = ("index_mp", "thumb", "index")


@dataclass(frozen=True)
class VirtualFingerState:
    """Lengths (mm) and angles (rad) of VF1 and VF2; each field broadcasts (scalar or ``(n,)``).

    ``vf1``: wrist marker to thumb marker, angle from the palm vector (table 10, 11);
    ``vf2``: index MP marker to index marker, angle from the palm segment MP-to-wrist
    (tables 12, 13).
    """

    vf1_length_mm: np.ndarray
    vf1_angle_rad: np.ndarray
    vf2_length_mm: np.ndarray
    vf2_angle_rad: np.ndarray

    def as_array(self) -> np.ndarray:
        """``(..., 4)``: vf1 length, vf1 angle, vf2 length, vf2 angle."""
        return np.stack(
            np.broadcast_arrays(
                self.vf1_length_mm, self.vf1_angle_rad, self.vf2_length_mm, self.vf2_angle_rad
            ),
            axis=-1,
        )

    @classmethod
    def from_array(cls, values: np.ndarray) -> VirtualFingerState:
        v = np.asarray(values, dtype=float)
        return cls(v[..., 0], v[..., 1], v[..., 2], v[..., 3])


@runtime_checkable
class HandModel(Protocol):
    """Maps a hand state to marker coordinates in the hand frame (see the module docstring)."""

    def hand_coordinates(self, state) -> dict[str, np.ndarray]:
        """``{"index_mp", "thumb", "index"}`` -> ``(..., 3)`` (u, v, w) in mm relative to W."""
        ...


@dataclass(frozen=True)
class VirtualFingerHand:
    """The planar virtual-finger hand: the module equations, all markers in the grasping plane.

    Parameters
    ----------
    palm_mm
        Length of the palm vector, wrist marker to index MP marker (mm).
    """

    palm_mm: float

    def hand_coordinates(self, state: VirtualFingerState) -> dict[str, np.ndarray]:
        l1, t1, l2, t2 = np.moveaxis(state.as_array(), -1, 0)
        zero = np.zeros_like(l1)
        thumb = np.stack([l1 * np.cos(t1), l1 * np.sin(t1), zero], axis=-1)
        mp = np.stack([zero + self.palm_mm, zero, zero], axis=-1)
        index = np.stack([self.palm_mm - l2 * np.cos(t2), l2 * np.sin(t2), zero], axis=-1)
        return {"index_mp": mp, "thumb": thumb, "index": index}


def default_hand(body: BodyDescription) -> VirtualFingerHand:
    """The planar virtual-finger hand with the body file's palm length."""
    return VirtualFingerHand(palm_mm=body.segments.palm_mm)


def place_hand_markers(
    hand: HandModel, state, wrist_mm: np.ndarray, hand_axes: np.ndarray
) -> dict[str, np.ndarray]:
    """Hand markers in the table frame: ``W + H (u, v, w)`` for each marker of ``hand``."""
    local = hand.hand_coordinates(state)
    return {name: wrist_mm + apply(hand_axes, local[name]) for name in HAND_MARKERS}


def measure_virtual_fingers(markers: dict[str, np.ndarray]) -> VirtualFingerState:
    """VF1/VF2 lengths and angles from 3-D markers, as tables 10-13 measure them.

    VF1 = thumb - wrist, angle to the palm vector (index_mp - wrist); VF2 = index - index_mp,
    angle to (wrist - index_mp). Works on recorded or simulated markers; the inverse of
    :class:`VirtualFingerHand` when the markers lie in one plane.
    """
    w, m = markers["wrist"], markers["index_mp"]
    vf1 = markers["thumb"] - w
    vf2 = markers["index"] - m
    return VirtualFingerState(
        vf1_length_mm=np.linalg.norm(vf1, axis=-1),
        vf1_angle_rad=angle_between(vf1, m - w),
        vf2_length_mm=np.linalg.norm(vf2, axis=-1),
        vf2_angle_rad=angle_between(vf2, w - m),
    )


def aperture_mm(markers: dict[str, np.ndarray]) -> np.ndarray:
    """Grip aperture: distance between the thumb and index markers (section IV.4.1), mm."""
    return np.linalg.norm(markers["thumb"] - markers["index"], axis=-1)


def dorsal_wrist_angle_rad(markers: dict[str, np.ndarray]) -> np.ndarray:
    """Angle between the palm vector and the forearm vector at the wrist (table 9), rad.

    Palm vector = index_mp - wrist, forearm vector = forearm - wrist; pi for a straight wrist,
    the reference file's ``hand.palm_to_forearm_dorsal_angle_deg`` for the measuring posture.
    """
    w = markers["wrist"]
    return angle_between(markers["index_mp"] - w, markers["forearm"] - w)
