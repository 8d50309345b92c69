"""Synthetic grasping trials with known kinematics, to test and demonstrate the analysis.

These are NOT a model of prehension (that is the simulation's job) and not data: they are
marker trajectories built from explicit formulas, so the analysis has a ground truth. The
layout follows chapter IV, §1 (figure 16): the hand starts 150 mm from the table edge in front
of the midline or the shoulder and reaches for a dowel 450 mm from the edge, 110 mm above the
table, lying at 45 or 90 deg to the sagittal plane (positions from the reference file's
``paradigm``). Laboratory frame: x to the subject's right, y forward, z up, in mm.

The wrist follows a minimum-jerk path (Flash and Hogan 1985), s(tau) = 10 tau^3 - 15 tau^4 +
6 tau^5, with a vertical arc; the hand turns (slerp along s) from palm-down to a pose whose
grasp axis lies along the dowel; thumb and index sit symmetric about a grasp point of the hand
at the aperture A(tau), which dips, peaks at ``peak_fraction`` of the movement and closes onto
the dowel. At the end the grasp point is at the dowel's centre and the hand stays still.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.interpolate import PchipInterpolator
from scipy.spatial.transform import Rotation, Slerp

from cortexmodel.analysis.conditions import parse_condition
from cortexmodel.analysis.recording import Recording
from cortexmodel.paths import load_reference

SHOULDER_OFFSET_MM = 180.0  # right shoulder (acromion) lateral of the midline; synthetic choice


@dataclass(frozen=True)
class HandShape:
    """Hand-frame geometry of the synthetic hand (mm, rad).

    Hand frame: ``a`` along the palm (wrist to index MP), ``b`` the grasp axis (thumb to
    index), ``c = a x b``.
    """

    palm_mm: float = 85.0  # wrist to index MP
    grasp_point_a_mm: float = 150.0  # grasp point along the palm axis
    grasp_point_c_mm: float = -35.0  # grasp point below the palm (palmar side)
    forearm_mm: float = 120.0  # wrist to forearm marker
    pad_offset_mm: float = 8.0  # nail marker beyond the pad contact, each digit


def minimum_jerk(tau: np.ndarray) -> np.ndarray:
    """Minimum-jerk position profile s(tau) for tau clipped to [0, 1] (0 to 1, zero v and a)."""
    tau = np.clip(np.asarray(tau, dtype=float), 0.0, 1.0)
    return tau**3 * (10.0 - 15.0 * tau + 6.0 * tau**2)


def synthetic_trial(
    condition: str,
    seed: int,
    *,
    sampling_hz: float = 200.0,
    duration_s: float = 2.5,
    start_s: float | None = None,
    movement_s: float | None = None,
    peak_fraction: float | None = None,
    noise_mm: float = 0.0,
    shape: HandShape | None = None,
    source: str | None = None,
) -> Recording:
    """A synthetic trial of ``condition`` (module docstring); random choices from ``seed``.

    Parameters
    ----------
    condition
        Condition key, e.g. ``R-4-45-MS``.
    seed
        Seed of ``numpy.random.default_rng`` for the trial-to-trial variation (movement time,
        peak timing and size, wrist arc) and the measurement noise.
    sampling_hz, duration_s
        Sampling rate (Hz) and recording length (s).
    start_s, movement_s, peak_fraction
        Movement start (s), movement time (s) and time of peak aperture (fraction of the
        movement); drawn from the seed when ``None``.
    noise_mm
        Sd of white measurement noise added to every coordinate (mm).
    """
    cond = parse_condition(condition)
    shape = shape or HandShape()
    paradigm = load_reference()["paradigm"]
    rng = np.random.default_rng(seed)
    start_s = float(rng.uniform(0.3, 0.5)) if start_s is None else start_s
    movement_s = float(rng.normal(0.95, 0.06)) if movement_s is None else movement_s
    peak_fraction = float(rng.normal(0.73, 0.03)) if peak_fraction is None else peak_fraction
    peak_extra_mm = float(rng.normal(45.0, 3.0))
    arc_mm = float(rng.normal(50.0, 5.0))

    x_of = {"midline": 0.0, "shoulder": SHOULDER_OFFSET_MM}
    obj = np.array([x_of[cond.end], paradigm["dowel_distance_from_table_edge_mm"],
                    paradigm["dowel_height_above_table_mm"]])
    start_index = np.array([x_of[cond.start], paradigm["start_distance_from_table_edge_mm"], 20.0])

    # hand orientation: columns a, b, c in the lab frame
    theta = np.deg2rad(cond.orientation_deg)
    dowel_axis = np.array([np.sin(theta), np.cos(theta), 0.0])
    b_end = dowel_axis
    a_end = np.cross([0.0, 0.0, 1.0], b_end)  # horizontal, perpendicular to the dowel
    pitch_end = Rotation.from_rotvec(-np.deg2rad(20.0) * b_end)
    frame_end = np.column_stack([a_end, b_end, np.cross(a_end, b_end)])
    rot_end = pitch_end * Rotation.from_matrix(frame_end)
    a0, b0 = np.array([0.0, 1.0, 0.0]), np.array([1.0, 0.0, 0.0])
    rot_start = Rotation.from_rotvec(-np.deg2rad(10.0) * b0) * Rotation.from_matrix(
        np.column_stack([a0, b0, np.cross(a0, b0)])
    )

    t = np.arange(round(duration_s * sampling_hz)) / sampling_hz
    tau = np.clip((t - start_s) / movement_s, 0.0, 1.0)
    s = minimum_jerk(tau)
    rot = Slerp([0.0, 1.0], Rotation.concatenate([rot_start, rot_end]))(s)

    # aperture profile (mm): relaxed start dips first (§4.1), touching start opens from closed
    final_ap = cond.dowel_length_mm + 2 * shape.pad_offset_mm
    peak_ap = cond.dowel_length_mm + peak_extra_mm
    if cond.posture == "relaxed":
        knots_t, knots_a = [0.0, 0.15, peak_fraction, 1.0], [55.0, 48.0, peak_ap, final_ap]
    else:
        knots_t, knots_a = [0.0, peak_fraction, 1.0], [2 * shape.pad_offset_mm, peak_ap, final_ap]
    aperture = PchipInterpolator(knots_t, knots_a)(tau)

    # wrist angle (interior, rad) straightens then settles; forearm in the a-c plane
    wrist_angle = 2.95 - 0.35 * s
    grasp_local = np.array([shape.grasp_point_a_mm, 0.0, shape.grasp_point_c_mm])
    local = {
        "index_mp": np.tile([shape.palm_mm, 0.0, 0.0], (t.size, 1)),
        "thumb": grasp_local - 0.5 * aperture[:, None] * [0.0, 1.0, 0.0],
        "index": grasp_local + 0.5 * aperture[:, None] * [0.0, 1.0, 0.0],
        "forearm": shape.forearm_mm * np.column_stack(
            [np.cos(wrist_angle), np.zeros_like(t), np.sin(wrist_angle)]
        ),
    }
    wrist_end = obj - rot_end.apply(grasp_local)
    wrist_start = start_index - rot_start.apply(local["index"][0])
    wrist = wrist_start + np.outer(s, wrist_end - wrist_start)
    wrist[:, 2] += arc_mm * 4.0 * s * (1.0 - s)
    markers = {name: wrist + rot.apply(offset) for name, offset in local.items()}
    markers["wrist"] = wrist
    markers["object"] = np.tile(obj, (t.size, 1))
    if noise_mm > 0:
        markers = {k: v + rng.normal(0.0, noise_mm, v.shape) for k, v in markers.items()}
    return Recording(markers, sampling_hz, source=source or f"synthetic:{cond.key}:{seed}",
                     condition=cond.key)


def write_synthetic_trials(
    out_dir, conditions, n_trials: int, seed: int, *, noise_mm: float = 0.3
) -> list:
    """Write ``n_trials`` synthetic trials per condition as ``<key>_trial<NN>.csv`` in
    ``out_dir`` (canonical CSV layout); trial i of condition c uses seed ``seed + 1000 c + i``.

    Returns the written paths.
    """
    from pathlib import Path

    from cortexmodel.analysis.recording import write_trial_csv

    paths = []
    for c, key in enumerate(conditions):
        for i in range(n_trials):
            rec = synthetic_trial(key, seed=seed + 1000 * c + i, noise_mm=noise_mm)
            path = Path(out_dir) / f"{rec.condition}_trial{i + 1:02d}.csv"
            paths.append(write_trial_csv(path, rec.time_s, rec.markers))
    return paths
