"""Vectorised rotation helpers (numpy): elementary rotations, log/exp maps, slerp, frames.

Every function takes arrays with arbitrary leading dimensions: angles of shape ``(...)``,
vectors ``(..., 3)`` and rotation matrices ``(..., 3, 3)``. Rotation matrices act on column
vectors and map segment-frame coordinates into the table frame.
"""

from __future__ import annotations

import numpy as np


def _elementary(angle_rad: np.ndarray, axis: int) -> np.ndarray:
    a = np.asarray(angle_rad, dtype=float)
    c, s = np.cos(a), np.sin(a)
    out = np.zeros((*a.shape, 3, 3))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    out[..., axis, axis] = 1.0
    out[..., i, i] = c
    out[..., j, j] = c
    out[..., i, j] = -s
    out[..., j, i] = s
    return out


def rot_x(angle_rad: np.ndarray) -> np.ndarray:
    """Right-handed rotation by ``angle_rad`` about the x axis, shape ``(..., 3, 3)``."""
    return _elementary(angle_rad, 0)


def rot_y(angle_rad: np.ndarray) -> np.ndarray:
    """Right-handed rotation by ``angle_rad`` about the y axis, shape ``(..., 3, 3)``."""
    return _elementary(angle_rad, 1)


def rot_z(angle_rad: np.ndarray) -> np.ndarray:
    """Right-handed rotation by ``angle_rad`` about the z axis, shape ``(..., 3, 3)``."""
    return _elementary(angle_rad, 2)


def apply(rotation: np.ndarray, vector: np.ndarray) -> np.ndarray:
    """``rotation @ vector`` for stacks: ``(..., 3, 3)`` times ``(..., 3)``."""
    return np.einsum("...ij,...j->...i", rotation, vector)


def unit(vector: np.ndarray, *, name: str = "vector") -> np.ndarray:
    """``vector`` scaled to unit length; raises ``ValueError`` on a zero vector."""
    v = np.asarray(vector, dtype=float)
    norm = np.linalg.norm(v, axis=-1, keepdims=True)
    if np.any(norm < 1e-12):
        raise ValueError(f"{name} has zero length")
    return v / norm


def angle_between(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Unsigned angle (rad, in [0, pi]) between vectors ``a`` and ``b`` (``(..., 3)``).

    Uses ``atan2(|a x b|, a . b)``, accurate at 0 and pi alike.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.sum(a * b, axis=-1))


def rotation_log(rotation: np.ndarray) -> np.ndarray:
    """Rotation vector (axis times angle, rad) of rotation matrices ``(..., 3, 3)``."""
    r = np.asarray(rotation, dtype=float)
    trace = np.trace(r, axis1=-2, axis2=-1)
    angle = np.arccos(np.clip((trace - 1.0) / 2.0, -1.0, 1.0))
    skew = np.stack(
        [r[..., 2, 1] - r[..., 1, 2], r[..., 0, 2] - r[..., 2, 0], r[..., 1, 0] - r[..., 0, 1]],
        axis=-1,
    )
    sin = np.sin(angle)
    small = sin < 1e-6
    scale = np.where(small, 0.5, angle / (2.0 * np.where(small, 1.0, sin)))
    out = skew * scale[..., None]
    near_pi = small & (angle > 1.0)
    if np.any(near_pi):
        # angle ~ pi: axis from the largest column of (R + I) / 2 = n n^T
        sym = (r[near_pi] + np.eye(3)) / 2.0
        col = np.argmax(np.diagonal(sym, axis1=-2, axis2=-1), axis=-1)
        axis = sym[np.arange(len(col)), :, col]
        axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
        out[near_pi] = axis * angle[near_pi][..., None]
    return out


def rotation_exp(rotvec: np.ndarray) -> np.ndarray:
    """Rotation matrices ``(..., 3, 3)`` of rotation vectors ``(..., 3)`` (Rodrigues)."""
    v = np.asarray(rotvec, dtype=float)
    angle = np.linalg.norm(v, axis=-1)
    safe = np.where(angle < 1e-12, 1.0, angle)
    k = v / safe[..., None]
    kx = np.zeros((*v.shape[:-1], 3, 3))
    kx[..., 0, 1], kx[..., 0, 2] = -k[..., 2], k[..., 1]
    kx[..., 1, 0], kx[..., 1, 2] = k[..., 2], -k[..., 0]
    kx[..., 2, 0], kx[..., 2, 1] = -k[..., 1], k[..., 0]
    s = np.sin(angle)[..., None, None]
    c = (1.0 - np.cos(angle))[..., None, None]
    return np.eye(3) + s * kx + c * (kx @ kx)


def slerp(r0: np.ndarray, r1: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Geodesic interpolation ``R0 exp(s log(R0^T R1))`` for fractions ``s`` of shape ``(n,)``.

    ``s = 0`` gives ``r0`` and ``s = 1`` gives ``r1``; the rotation angle grows linearly with
    ``s`` about one fixed axis, so a smooth ``s(t)`` gives a smooth rotation.
    """
    r0 = np.asarray(r0, dtype=float)
    rel = rotation_log(r0.T @ np.asarray(r1, dtype=float))
    s = np.asarray(s, dtype=float)
    return r0 @ rotation_exp(s[..., None] * rel)


def hand_frame(palm_direction: np.ndarray, plane_normal: np.ndarray) -> np.ndarray:
    """Hand axes ``H = [e_p, e_g, e_n]`` (columns, table frame) from two directions.

    Parameters
    ----------
    palm_direction
        Direction of the palm vector (wrist marker to index MP marker), ``(..., 3)``; only its
        component in the grasping plane is used.
    plane_normal
        Normal of the grasping plane, ``e_n`` (the hand's radio-ulnar axis pointing to the
        thumb side; for a pad grasp it is parallel to VF1 x VF2, section V.2), ``(..., 3)``.

    Returns
    -------
    numpy.ndarray
        ``(..., 3, 3)`` rotation whose columns are ``e_p`` (palm vector, distal), ``e_g = e_n x
        e_p`` (in the grasping plane, towards the palmar side where the virtual fingers lie)
        and ``e_n``.
    """
    n = unit(plane_normal, name="plane_normal")
    p = np.asarray(palm_direction, dtype=float)
    p = p - np.sum(p * n, axis=-1, keepdims=True) * n
    p = unit(p, name="palm_direction (after removing its component along plane_normal)")
    g = np.cross(n, p)
    return np.stack([p, g, n], axis=-1)
