"""Chapter IV, §4 measures on synthetic geometry, against values computed by hand."""

import math
import statistics

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from cortexmodel.analysis import (
    SNAPSHOT_MEASURES,
    Recording,
    analyze_recordings,
    compute_measures,
    summarize,
    vector_angle,
)
from cortexmodel.analysis.synthetic import minimum_jerk, synthetic_trial

# A hand drawn on paper (mm): wrist at the origin, palm along +x.
HAND = {
    "wrist": [0.0, 0.0, 0.0],
    "index_mp": [80.0, 0.0, 0.0],
    "thumb": [120.0, -50.0, 0.0],  # thumb vector (120, -50): length 130 (5-12-13 triangle)
    "index": [80.0 + 60.0, 80.0, 0.0],  # index vector (60, 80) from the MP: length 100
    "forearm": [-100.0, 0.0, 100.0],  # 45 deg above the backward palm axis
    "object": [140.0, 30.0, 0.0],
}
BY_HAND = {
    "aperture_mm": math.hypot(140 - 120, 80 + 50),  # |(20, 130)|
    "r_mm": math.hypot(140, 30),
    "vf1_length_mm": 130.0,
    "vf1_angle_rad": math.atan2(50, 120),  # thumb vector vs palm (+x)
    "vf2_length_mm": 100.0,
    # finger (60, 80) vs the palm pointing back to the wrist (-1, 0): pi - atan(80/60)
    "vf2_angle_rad": math.pi - math.atan2(80, 60),
    "wrist_angle_rad": math.pi - math.pi / 4,  # forearm (-100, 0, 100) vs palm (+x): 135 deg
    # approach vector wrist - object = (-140, -30, 0); opposition thumb - object = (-20, -80, 0)
    "phi_rad": math.acos((140 * 20 + 30 * 80) / (math.hypot(140, 30) * math.hypot(20, 80))),
}


def _frames(hand, n=1):
    return {k: np.tile(np.asarray(v, dtype=float), (n, 1)) for k, v in hand.items()}


def test_measures_equal_hand_computed_values():
    measures = compute_measures(_frames(HAND))
    assert set(measures) == set(BY_HAND)
    for name, value in BY_HAND.items():
        assert measures[name][0] == pytest.approx(value, rel=1e-12), name


def test_measures_do_not_depend_on_the_laboratory_frame():
    rng = np.random.default_rng(7)
    rot = Rotation.random(random_state=rng)
    shift = rng.normal(0, 500, 3)
    moved = {k: rot.apply(np.asarray(v, dtype=float)) + shift for k, v in HAND.items()}
    measures = compute_measures(_frames(moved))
    for name, value in BY_HAND.items():
        assert measures[name][0] == pytest.approx(value, rel=1e-9), name


def test_phi_uses_the_thumb_in_the_final_frame():
    frames = _frames(HAND, n=3)
    frames["thumb"] = frames["thumb"].copy()
    frames["thumb"][:2] = [0.0, 500.0, 0.0]  # earlier thumb positions must not matter
    phi = compute_measures(frames)["phi_rad"]
    np.testing.assert_allclose(phi, BY_HAND["phi_rad"], rtol=1e-12)


def test_vector_angle_is_accurate_near_zero_and_pi():
    tiny = 1e-9
    assert vector_angle(np.array([1.0, 0, 0]), np.array([1.0, tiny, 0])) == pytest.approx(tiny)
    assert vector_angle(np.array([1.0, 0, 0]), np.array([-1.0, tiny, 0])) == pytest.approx(
        math.pi - tiny
    )
    assert np.isnan(vector_angle(np.zeros(3), np.array([1.0, 0, 0])))


def _rigid_reach(start_s, movement_s, rate_hz=200.0, n=500):
    """The paper hand translated rigidly along a minimum-jerk path ending beside the object."""
    t = np.arange(n) / rate_hz
    s = minimum_jerk((t - start_s) / movement_s)
    travel = np.array([-60.0, -300.0, 40.0])  # the hand comes from 300 mm behind the object
    path = np.outer(1.0 - s, travel)
    markers = {k: np.asarray(v) + path for k, v in HAND.items() if k != "object"}
    markers["object"] = np.tile(HAND["object"], (n, 1))
    return markers


def test_pipeline_on_a_rigid_reach_gives_the_hand_values():
    recordings = [
        Recording(_rigid_reach(start, duration), 200.0, source=f"t{i}", condition="R-4-90-SM")
        for i, (start, duration) in enumerate([(0.3, 0.8), (0.45, 0.95), (0.5, 1.1)])
    ]
    summary = summarize(analyze_recordings(recordings))
    entry = summary["R-4-90-SM"]
    # the hand's shape never changes, so every snapshot is the paper value with sd 0
    for name in ("vf1_length_mm", "vf1_angle_rad", "vf2_length_mm", "vf2_angle_rad",
                 "wrist_angle_rad"):
        for which in ("initial", "peak", "final"):
            mean, sd = entry[name][which]
            assert mean == pytest.approx(BY_HAND[name], rel=1e-9, abs=1e-9), (name, which)
            assert sd == pytest.approx(0.0, abs=1e-9)
    assert entry["peak_aperture_mm"][0] == pytest.approx(BY_HAND["aperture_mm"], rel=1e-9)
    # the movement ends with the hand in the paper pose: r and phi there are the paper values
    # (within the end detection's one frame, where the hand moves < 0.05 mm)
    assert entry["r_mm"]["final"][0] == pytest.approx(BY_HAND["r_mm"], abs=0.05)
    assert entry["phi_rad"]["final"][0] == pytest.approx(BY_HAND["phi_rad"], abs=0.05 / 143)
    # and it starts 300 mm back: r = |wrist0 - object| with wrist0 = travel
    start_r = math.dist([-60.0, -300.0, 40.0], HAND["object"])
    assert entry["r_mm"]["initial"][0] == pytest.approx(start_r, abs=0.05)


def test_summary_is_the_mean_and_sample_sd_of_the_trials():
    recordings = [synthetic_trial("R-4-45-MM", seed=s, noise_mm=0.2) for s in range(4)]
    result = analyze_recordings(recordings)
    summary = summarize(result)["R-4-45-MM"]
    peaks = [t.peak_aperture_mm for t in result.trials]
    assert summary["peak_aperture_mm"] == pytest.approx([statistics.mean(peaks),
                                                         statistics.stdev(peaks)])
    times = [100 * t.peak_frame / 99 for t in result.trials]
    assert summary["peak_time_pct"] == pytest.approx([statistics.mean(times),
                                                      statistics.stdev(times)])
    for name in SNAPSHOT_MEASURES:
        finals = [t.measures[name][-1] for t in result.trials]
        assert summary[name]["final"] == pytest.approx([statistics.mean(finals),
                                                        statistics.stdev(finals)])
        peaks_at = [t.measures[name][t.peak_frame] for t in result.trials]
        assert summary[name]["peak"][0] == pytest.approx(statistics.mean(peaks_at))


def test_peak_aperture_of_synthetic_trials_is_where_it_was_built():
    # the synthetic aperture peaks at peak_fraction of the movement
    for seed, fraction in [(1, 0.62), (2, 0.75), (3, 0.86)]:
        rec = synthetic_trial("R-4-45-SS", seed=seed, peak_fraction=fraction)
        (trial,) = analyze_recordings([rec]).trials
        # the 10 Hz filter rounds the sharp late peak a little earlier: within 3 % of the time
        assert trial.peak_time_pct == pytest.approx(100 * fraction, abs=3.0)
