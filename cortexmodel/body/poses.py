"""Hand poses for a trial: the resting start pose, and hand axes that put the pads on the dowel.

A *wrist pose* is a wrist-marker position (mm, table frame) and the hand axes
``H = [e_p, e_g, e_n]`` (:mod:`cortexmodel.body.hand`); :func:`cortexmodel.body.inverse_kinematics`
turns it into joint angles.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cortexmodel.body.hand import HandModel, VirtualFingerState
from cortexmodel.body.ik import UnreachableError, discomfort, limit_excess, solve_arm
from cortexmodel.body.kinematics import Body
from cortexmodel.body.rotations import apply, hand_frame, rotation_exp
from cortexmodel.body.scene import ObjectFrame, Scene, WaterlooCondition
from cortexmodel.errors import CortexmodelError
from cortexmodel.paths import load_reference


@dataclass(frozen=True)
class WristPose:
    """Wrist marker position ``(3,)`` mm and hand axes ``(3, 3)`` (columns e_p, e_g, e_n)."""

    wrist_mm: np.ndarray
    hand_axes: np.ndarray


def _rest_axes(body: Body, hand_state, heading: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Resting hand axes and wrist for one horizontal heading (see :func:`start_pose`)."""
    rest = body.description.rest
    f = np.array([heading[0], heading[1], 0.0], dtype=float)
    f /= np.linalg.norm(f)
    z = np.array([0.0, 0.0, 1.0])
    u, v, w = np.asarray(body.hand.hand_coordinates(hand_state)["index"], dtype=float)
    rho = rest.hand_roll_rad
    v_eff = v * np.cos(rho) - w * np.sin(rho)
    k = rest.wrist_height_mm - rest.index_marker_height_mm
    radius = float(np.hypot(u, v_eff))
    if abs(k) > radius:
        raise CortexmodelError(
            f"start_pose: the index marker is {radius:.1f} mm from the wrist in the grasping "
            f"plane, less than the {abs(k):.1f} mm height difference the rest posture asks"
        )
    gamma = np.arctan2(u, v_eff)
    roots = gamma + np.array([1.0, -1.0]) * np.arccos(k / radius)
    roots = (roots + np.pi) % (2 * np.pi) - np.pi
    beta = float(roots[np.argmin(np.abs(roots))])
    e_p = np.cos(beta) * f - np.sin(beta) * z
    e_n0 = np.cross(z, f)
    e_g0 = np.cross(e_n0, e_p)
    e_g = np.cos(rho) * e_g0 + np.sin(rho) * e_n0
    e_n = np.cos(rho) * e_n0 - np.sin(rho) * e_g0
    axes = np.stack([e_p, e_g, e_n], axis=-1)
    return axes, apply(axes, np.array([u, v, w]))


def start_pose(
    scene: Scene,
    body: Body,
    hand_state,
    *,
    heading: np.ndarray | None = None,
    heading_search_rad: float = 1.0,
    n_headings: int = 41,
) -> WristPose:
    """The resting start pose: index marker above the start mark, the hand resting on the table.

    Chapter IV section 1: the subject began each trial "with the IRED on his index finger
    (VF2) positioned above a marker on the table", the hand resting (relaxed) or with the pads
    pinched (touching; pass the matching ``hand_state``). The model puts the index marker
    ``rest.index_marker_height_mm`` above the mark. The hand is prone (grasping-plane normal
    ``e_n`` horizontal, to the left of the heading: thumb side left, palm down), rolled by
    ``rest.hand_roll_rad`` about the palm vector onto its ulnar edge; the palm vector lies in
    the vertical plane of the heading, pitched by the angle beta that puts the wrist marker at
    ``rest.wrist_height_mm``. With (u, v, w) the index marker's hand-frame coordinates and
    ``v' = v cos(roll) - w sin(roll)``: ``u sin beta + v' cos beta = h_wrist - h_index``, root
    of least ``|beta|``.

    Parameters
    ----------
    heading
        Horizontal direction the hand points in. Default: the most comfortable one (least
        :func:`~cortexmodel.body.ik.discomfort` of the arm inside its limits) among
        ``n_headings`` within ``heading_search_rad`` of the shoulder-to-mark direction.
    """
    rest = body.description.rest
    index_mm = scene.start_mark_mm + np.array([0.0, 0.0, rest.index_marker_height_mm])
    if heading is not None:
        axes, offset = _rest_axes(body, hand_state, np.asarray(heading, dtype=float))
        return WristPose(wrist_mm=index_mm - offset, hand_axes=axes)
    base = scene.start_mark_mm - scene.shoulder_mm
    base_angle = np.arctan2(base[1], base[0])
    angles = base_angle + np.linspace(-heading_search_rad, heading_search_rad, n_headings)
    psis = np.linspace(-np.pi, np.pi, 360, endpoint=False)
    best, best_cost = None, np.inf
    for a in angles:
        axes, offset = _rest_axes(body, hand_state, np.array([np.cos(a), np.sin(a), 0.0]))
        wrist = index_mm - offset
        try:
            q = solve_arm(body.arm, wrist, axes, psis)
        except UnreachableError:
            continue
        ok = np.sum(limit_excess(body.arm, q), axis=-1) <= 1e-9
        cost = float(np.min(np.where(ok, discomfort(body.arm, q), np.inf)))
        if cost < best_cost:
            best, best_cost = WristPose(wrist_mm=wrist, hand_axes=axes), cost
    if best is None:
        axes, offset = _rest_axes(body, hand_state, base)
        best = WristPose(wrist_mm=index_mm - offset, hand_axes=axes)
    return best


def grasp_hand_axes(
    frame: ObjectFrame,
    wrist_mm: np.ndarray,
    hand: HandModel,
    hand_state,
    *,
    sense: int = -1,
) -> np.ndarray:
    """Hand axes with the grasping plane on the object plane and opposition space centred on V.

    Orient Wrist's goal (section V.4): the grasping plane coincides with the object plane,
    ``e_n = sense * n`` (n = V x A / |V x A| of the object frame; ``sense=-1``, the default, is
    the measured hand's: with the tables' VF angles the index tip lies farther from the palm
    line than the thumb tip, so VF1 x VF2 points against V x A for the thumb on its end of V).
    Inside the plane, the third wrist dof turns the palm vector so that the midpoint of the
    thumb and index markers lies on the line from the wrist to V's centre (Preshape's share,
    "aligning opposition space relative to the center of the opposition vector", V.4).
    """
    if sense not in (-1, 1):
        raise CortexmodelError(f"sense must be -1 or +1, got {sense!r}")
    local = hand.hand_coordinates(hand_state)
    mid = (np.asarray(local["thumb"], float) + np.asarray(local["index"], float)) / 2
    offset = np.arctan2(mid[1], mid[0])  # polar angle of the midpoint from e_p towards e_g
    e_n = sense * frame.n
    to_centre = frame.origin_mm - np.asarray(wrist_mm, dtype=float)
    axes0 = hand_frame(to_centre, e_n)
    turn = rotation_exp(e_n * -offset)
    return turn @ axes0


def fit_hand_axes(
    wrist_mm: np.ndarray,
    hand: HandModel,
    hand_state,
    thumb_target_mm: np.ndarray,
    index_target_mm: np.ndarray,
) -> np.ndarray:
    """Hand axes that best put the thumb and index markers on two targets, the wrist fixed.

    Least squares over rotations H (Kabsch): minimise ``|H t - (T* - W)|^2 + |H i - (I* - W)|^2``
    with t, i the markers' hand-frame coordinates. When the hand's geometry matches the targets
    (same distances from the wrist and between the fingertips) the fit is exact.
    """
    local = hand.hand_coordinates(hand_state)
    x = np.stack([local["thumb"], local["index"]])
    y = np.stack([np.asarray(thumb_target_mm, float), np.asarray(index_target_mm, float)])
    y = y - np.asarray(wrist_mm, dtype=float)
    m = y.T @ x
    u_, _, vt = np.linalg.svd(m)
    fix = np.diag([1.0, 1.0, np.sign(np.linalg.det(u_ @ vt)) or 1.0])
    return u_ @ fix @ vt


def reference_vf_state(condition: WaterlooCondition, frame: str) -> VirtualFingerState:
    """VF1/VF2 means of tables 10-13 for a condition's orientation and start/end positions.

    The tables hold only the relaxed 4 cm conditions (``R-4-..``); other postures and lengths
    map to the R-4 entry with the same orientation and positions. ``frame`` is ``initial``,
    ``peak`` or ``final``.
    """
    ref = load_reference()
    key = (
        f"R-4-{round(condition.orientation_deg)}-{condition.start_position[0].upper()}"
        f"{condition.object_position[0].upper()}"
    )
    if frame not in ("initial", "peak", "final"):
        raise CortexmodelError(f"frame must be initial, peak or final, got {frame!r}")
    mean = lambda table: float(ref[table][key][frame][0])  # noqa: E731
    return VirtualFingerState(
        vf1_length_mm=mean("table10_vf1_length"),
        vf1_angle_rad=mean("table11_vf1_angle"),
        vf2_length_mm=mean("table12_vf2_length"),
        vf2_angle_rad=mean("table13_vf2_angle"),
    )
