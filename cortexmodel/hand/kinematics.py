"""Forward and inverse kinematics of the virtual fingers VF1 (thumb) and VF2 (index).

Geometry (hand frame of :mod:`cortexmodel.hand.model`: origin at the wrist marker, x along the
palm vector, y towards the palmar side; mm and rad; ``e(t) = (cos t, sin t)``):

* Thumb (VF1), from the CM joint ``c``; CM angle ``a``, MP flexion ``b``, IP = ``k_t b``::

      pad1 = c + T1 e(a) + T2 e(a - b) + T3 e(a - b - k_t b)
      normal1 = e(a - (1 + k_t) b - pi/2 + offset1)

  VF1 runs from the wrist (the origin of opposition space, as measured in table 10) to the
  thumb pad: ``l_VF1 = |pad1|``, ``theta_VF1 = atan2(pad1_y, pad1_x)``, the angle with the
  palm vector (table 11).
* Index (VF2), from the MP joint ``m = (palm_vector_mm, 0)``; MP flexion ``alpha``, PIP
  flexion ``beta``, DIP = ``k_i beta``::

      pad2 = m + L1 e(alpha) + L2 e(alpha + beta) + L3 e(alpha + (1 + k_i) beta)
      normal2 = e(alpha + (1 + k_i) beta + pi/2 + offset2)

  VF2 runs from the MP joint to the index pad: ``l_VF2 = |pad2 - m|`` (table 12), and
  ``theta_VF2`` is its angle with the palm vector seen from the MP joint, i.e. with the vector
  from the MP joint back to the wrist, so that a straight finger has ``theta_VF2 = pi``
  (table 13 reads 2.2-3.1 rad).

Because the distal joints are coupled, each VF has two counted dofs and the map from joint
angles to (angle, length) is invertible: the length depends only on the folding joint (thumb MP,
index PIP) and is strictly decreasing over its range (checked), and the proximal joint then
sets the angle (section III.4: "Driving the virtual fingers to goal locations can be
characterized as an inverse kinematic problem"; section V.9: "inverse kinematic computations").
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from cortexmodel.errors import ValidationError
from cortexmodel.hand.model import HandModel
from cortexmodel.paths import load_reference

_TABLE_SAMPLES = 4001


def dorsal_wrist_angle_rad(hand: HandModel) -> float:
    """Dorsal angle between palm vector and forearm (rad): the hand file's, else the reference's
    150 deg (section III.4, "a constant dorsal wrist angle of 150 deg")."""
    deg = hand.palm.dorsal_wrist_angle_deg
    if deg is None:
        deg = load_reference()["hand"]["palm_to_forearm_dorsal_angle_deg"]
    return float(np.radians(deg))


def index_mp_mm(hand: HandModel) -> np.ndarray:
    """The index MP joint in the hand frame (mm): the end of the palm vector."""
    return np.array([hand.palm.palm_vector_mm, 0.0])


def _e(t: np.ndarray) -> np.ndarray:
    t = np.asarray(t, dtype=float)
    return np.stack([np.cos(t), np.sin(t)], axis=-1)


@dataclass(frozen=True)
class VFPose:
    """A virtual finger's state for arrays of joint angles (all arrays broadcast together).

    Attributes
    ----------
    length_mm, angle_rad
        VF length and angle with the palm vector (tables 10-13 conventions).
    pad_mm
        Pad position in the hand frame, shape ``(..., 2)``.
    normal
        Unit pad normal in the hand frame, shape ``(..., 2)`` (the direction of O_i).
    joints_mm
        Joint positions from the chain base to the pad, shape ``(..., 4, 2)``.
    """

    length_mm: np.ndarray
    angle_rad: np.ndarray
    pad_mm: np.ndarray
    normal: np.ndarray
    joints_mm: np.ndarray


def thumb_forward(hand: HandModel, cm_rad, mp_rad) -> VFPose:
    """VF1 from thumb joint angles (CM angle and MP flexion, rad; IP is coupled).

    See the module docstring for the equations (section III.4, figure 12; tables 10-11).
    """
    t = hand.thumb
    a = np.asarray(cm_rad, dtype=float)
    b = np.asarray(mp_rad, dtype=float)
    a, b = np.broadcast_arrays(a, b)
    c = np.broadcast_to(np.asarray(t.cm_joint_mm, dtype=float), (*a.shape, 2))
    j1 = c + t.metacarpal_mm * _e(a)
    j2 = j1 + t.proximal_mm * _e(a - b)
    w3 = a - (1.0 + t.ip_per_mp) * b
    pad = j2 + t.distal_mm * _e(w3)
    normal = _e(w3 - np.pi / 2 + np.radians(t.pad_normal_offset_deg))
    length = np.hypot(pad[..., 0], pad[..., 1])
    angle = np.arctan2(pad[..., 1], pad[..., 0])
    return VFPose(length, angle, pad, normal, np.stack([c, j1, j2, pad], axis=-2))


def index_forward(hand: HandModel, mp_rad, pip_rad) -> VFPose:
    """VF2 from index joint angles (MP and PIP flexion, rad; DIP is coupled).

    See the module docstring for the equations (section III.4, figure 12; tables 12-13).
    """
    f = hand.index
    al = np.asarray(mp_rad, dtype=float)
    be = np.asarray(pip_rad, dtype=float)
    al, be = np.broadcast_arrays(al, be)
    m = np.broadcast_to(index_mp_mm(hand), (*al.shape, 2))
    j1 = m + f.proximal_mm * _e(al)
    j2 = j1 + f.middle_mm * _e(al + be)
    u3 = al + (1.0 + f.dip_per_pip) * be
    pad = j2 + f.distal_mm * _e(u3)
    normal = _e(u3 + np.pi / 2 + np.radians(f.pad_normal_offset_deg))
    vf = pad - m
    length = np.hypot(vf[..., 0], vf[..., 1])
    angle = np.pi - np.arctan2(vf[..., 1], vf[..., 0])
    return VFPose(length, angle, pad, normal, np.stack([m, j1, j2, pad], axis=-2))


def vf1_from_joints(hand: HandModel, cm_rad, mp_rad) -> tuple[np.ndarray, np.ndarray]:
    """(length_mm, angle_rad) of VF1 for thumb CM angle and MP flexion (rad)."""
    pose = thumb_forward(hand, cm_rad, mp_rad)
    return pose.length_mm, pose.angle_rad


def vf2_from_joints(hand: HandModel, mp_rad, pip_rad) -> tuple[np.ndarray, np.ndarray]:
    """(length_mm, angle_rad) of VF2 for index MP and PIP flexion (rad)."""
    pose = index_forward(hand, mp_rad, pip_rad)
    return pose.length_mm, pose.angle_rad


def _coupled_range(main, coupled, ratio: float) -> tuple[float, float]:
    """Range of a folding joint (rad) such that it and its coupled distal joint are in range."""
    lo, hi = main.min_rad, main.max_rad
    if ratio > 0:
        lo = max(lo, coupled.min_rad / ratio)
        hi = min(hi, coupled.max_rad / ratio)
    elif not coupled.min_rad <= 0.0 <= coupled.max_rad:
        hi = lo - 1.0  # the coupled joint is stuck at 0 outside its range: empty
    return lo, hi


@dataclass(frozen=True)
class _FoldTable:
    fold_rad: np.ndarray  # folding-joint angle, increasing
    reach_mm: np.ndarray  # chain length from its base, strictly decreasing
    turn_rad: np.ndarray  # angle of the chain's end seen from its base, in the base frame


@lru_cache(maxsize=32)
def _fold_table(hand: HandModel, which: str) -> _FoldTable:
    if which == "thumb":
        t = hand.thumb
        lo, hi = _coupled_range(t.mp, t.ip, t.ip_per_mp)
        lengths, sign, ratio, field = (t.metacarpal_mm, t.proximal_mm, t.distal_mm), -1.0, \
            t.ip_per_mp, "thumb.mp"
    else:
        f = hand.index
        lo, hi = _coupled_range(f.pip, f.dip, f.dip_per_pip)
        lengths, sign, ratio, field = (f.proximal_mm, f.middle_mm, f.distal_mm), 1.0, \
            f.dip_per_pip, "index.pip"
    if hi < lo:
        raise ValidationError(
            "the coupled distal joint leaves no valid range for this joint", obj=hand.name,
            field=field)
    fold = np.linspace(lo, hi, _TABLE_SAMPLES)
    tip = (lengths[0] * _e(0.0 * fold) + lengths[1] * _e(sign * fold)
           + lengths[2] * _e(sign * (1 + ratio) * fold))
    reach = np.hypot(tip[:, 0], tip[:, 1])
    if hi > lo and not np.all(np.diff(reach) < 0):
        raise ValidationError(
            "VF length must decrease strictly as this joint flexes (use a range from 0 deg "
            "to below full folding)", obj=hand.name, field=field)
    return _FoldTable(fold, reach, np.arctan2(tip[:, 1], tip[:, 0]))


def _invert(table: _FoldTable, reach_mm: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Folding angle and end-turn for wanted reaches; ``ok`` is False outside the table."""
    r_inc, f_inc, t_inc = table.reach_mm[::-1], table.fold_rad[::-1], table.turn_rad[::-1]
    ok = (reach_mm >= r_inc[0] - 1e-9) & (reach_mm <= r_inc[-1] + 1e-9)
    fold = np.interp(reach_mm, r_inc, f_inc)
    turn = np.interp(reach_mm, r_inc, t_inc)
    return fold, turn, ok


def _wrap(t: np.ndarray) -> np.ndarray:
    return (t + np.pi) % (2 * np.pi) - np.pi


def thumb_inverse(hand: HandModel, angle_rad, length_mm):
    """Thumb joint angles for a wanted VF1 (angle with the palm vector, length from the wrist).

    Returns
    -------
    cm_rad, mp_rad, valid
        Arrays broadcast from the inputs; ``valid`` is False where the configuration is outside
        the thumb's workspace (a joint out of range). IP flexion is ``ip_per_mp * mp_rad``.
    """
    th, ln = np.broadcast_arrays(np.asarray(angle_rad, float), np.asarray(length_mm, float))
    pad = ln[..., None] * _e(th)
    d = pad - np.asarray(hand.thumb.cm_joint_mm, float)
    fold, turn, ok = _invert(_fold_table(hand, "thumb"), np.hypot(d[..., 0], d[..., 1]))
    cm = _wrap(np.arctan2(d[..., 1], d[..., 0]) - turn)
    t = hand.thumb
    valid = ok & (cm >= t.cm.min_rad - 1e-9) & (cm <= t.cm.max_rad + 1e-9)
    return cm, fold, valid


def index_inverse(hand: HandModel, angle_rad, length_mm):
    """Index joint angles for a wanted VF2 (angle with the palm vector at the MP joint, length).

    Returns
    -------
    mp_rad, pip_rad, valid
        Arrays broadcast from the inputs; ``valid`` is False outside the index workspace.
        DIP flexion is ``dip_per_pip * pip_rad``.
    """
    th, ln = np.broadcast_arrays(np.asarray(angle_rad, float), np.asarray(length_mm, float))
    fold, turn, ok = _invert(_fold_table(hand, "index"), ln)
    mp = _wrap(np.pi - th - turn)
    f = hand.index
    valid = ok & (mp >= f.mp.min_rad - 1e-9) & (mp <= f.mp.max_rad + 1e-9)
    return mp, fold, valid
