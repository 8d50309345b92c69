"""The pad opposition space: the pad-normal maps O1 and O2 over ANGLES_VFi x LENGTHS_VFi.

Section V.2 defines, for virtual finger i, the map

    O_i : ANGLES_VFi x LENGTHS_VFi -> R^2,  (theta_VFi, l_VFi) -> normal to the pad of VFi,

and the pad opposition space as the pair (O1, O2). Section V.8 discretises each VF space into
a 20 x 20 element space (reference file ``approach_vector_selector.hand_space_grid``) and
figures 14 and 29 draw the normal at every element, with dots outside the workspace.

Here every element's centre (theta, l) is mapped back to joint angles by the inverse
kinematics (:func:`cortexmodel.hand.kinematics.thumb_inverse`, ``index_inverse``); the
element belongs to the workspace when the joints are within their ranges, and O_i is the unit
pad normal of that posture (the magnitude of force is not modelled, section V.11 item 2).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cortexmodel.hand import kinematics as kin
from cortexmodel.hand.model import HandModel, VFSpace
from cortexmodel.paths import load_reference


def default_hand_space_shape() -> tuple[int, int]:
    """(n_angles, n_lengths) of each VF space, from the reference file (20 x 20, section V.8)."""
    grid = load_reference()["approach_vector_selector"]["hand_space_grid"]
    return int(grid["angles"]), int(grid["lengths"])


def cell_centres(low: float, high: float, n: int) -> np.ndarray:
    """Centres of ``n`` equal cells tiling ``[low, high]``."""
    edges = np.linspace(low, high, n + 1)
    return 0.5 * (edges[:-1] + edges[1:])


@dataclass(frozen=True)
class PadSpaceMap:
    """One discretised pad-normal map O_i (figure 14 / 29, one panel).

    Arrays are indexed ``[length_index, angle_index]`` (ordinate = length, abscissa = angle).

    Attributes
    ----------
    vf
        ``"VF1"`` (thumb) or ``"VF2"`` (index).
    angle_rad, length_mm
        Cell centres of ANGLES_VFi and LENGTHS_VFi.
    in_workspace
        True where the element is reachable within the joint ranges.
    normal
        Unit pad normal (hand frame), NaN outside the workspace, shape ``(n_l, n_a, 2)``.
    pad_mm
        Pad position (hand frame, mm), shape ``(n_l, n_a, 2)``.
    joints_rad
        The two counted joint angles (thumb CM, MP; index MP, PIP), NaN outside.
    """

    vf: str
    angle_rad: np.ndarray
    length_mm: np.ndarray
    in_workspace: np.ndarray
    normal: np.ndarray
    pad_mm: np.ndarray
    joints_rad: np.ndarray

    @property
    def normal_angle_rad(self) -> np.ndarray:
        """Direction of O_i in the hand frame (rad from the palm vector), NaN outside."""
        return np.arctan2(self.normal[..., 1], self.normal[..., 0])


def _grid(space: VFSpace, n_angles: int, n_lengths: int) -> tuple[np.ndarray, np.ndarray]:
    ang = cell_centres(space.angle_rad.low, space.angle_rad.high, n_angles)
    ln = cell_centres(space.length_mm.low, space.length_mm.high, n_lengths)
    return ang, ln


def thumb_pad_space(hand: HandModel, n_angles: int | None = None,
                    n_lengths: int | None = None) -> PadSpaceMap:
    """O1 over ANGLES_VF1 x LENGTHS_VF1 (figure 29, left)."""
    na, nl = _shape(n_angles, n_lengths)
    ang, ln = _grid(hand.pad_space.vf1, na, nl)
    th, ll = np.meshgrid(ang, ln)
    cm, mp, ok = kin.thumb_inverse(hand, th, ll)
    pose = kin.thumb_forward(hand, cm, mp)
    return _finish("VF1", ang, ln, ok, pose, np.stack([cm, mp], axis=-1))


def index_pad_space(hand: HandModel, n_angles: int | None = None,
                    n_lengths: int | None = None) -> PadSpaceMap:
    """O2 over ANGLES_VF2 x LENGTHS_VF2 (figure 29, right)."""
    na, nl = _shape(n_angles, n_lengths)
    ang, ln = _grid(hand.pad_space.vf2, na, nl)
    th, ll = np.meshgrid(ang, ln)
    mp, pip, ok = kin.index_inverse(hand, th, ll)
    pose = kin.index_forward(hand, mp, pip)
    return _finish("VF2", ang, ln, ok, pose, np.stack([mp, pip], axis=-1))


def _shape(n_angles: int | None, n_lengths: int | None) -> tuple[int, int]:
    da, dl = default_hand_space_shape()
    na = da if n_angles is None else int(n_angles)
    return na, (dl if n_lengths is None else int(n_lengths))


def _finish(vf, ang, ln, ok, pose: kin.VFPose, joints) -> PadSpaceMap:
    mask = ok[..., None]
    return PadSpaceMap(
        vf=vf, angle_rad=ang, length_mm=ln, in_workspace=ok,
        normal=np.where(mask, pose.normal, np.nan),
        pad_mm=np.where(mask, pose.pad_mm, np.nan),
        joints_rad=np.where(mask, joints, np.nan),
    )


def pad_opposition_space(hand: HandModel, n_angles: int | None = None,
                         n_lengths: int | None = None) -> tuple[PadSpaceMap, PadSpaceMap]:
    """The pad opposition space (O1, O2) of a hand (section V.2; figures 14 and 29)."""
    return (thumb_pad_space(hand, n_angles, n_lengths),
            index_pad_space(hand, n_angles, n_lengths))
