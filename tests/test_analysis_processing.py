"""Chapter IV, §3 processing: the dual-pass Butterworth filter, movement start/end, 100 frames,
and gap handling."""

import numpy as np
import pytest

from cortexmodel.analysis import AnalysisSettings, Recording, TrialExcluded, analyze_recording
from cortexmodel.analysis.processing import (
    fill_gaps,
    find_gaps,
    lowpass,
    movement_bounds,
    normalise,
    resultant_speed,
)
from cortexmodel.analysis.synthetic import minimum_jerk
from cortexmodel.paths import load_reference

PARADIGM = load_reference()["paradigm"]
RATE_HZ = float(PARADIGM["sampling_hz"])


def _sine_response(freq_hz: float) -> tuple[float, float]:
    """Gain and phase (rad) of the analysis filter for a sine, fitted in the middle of 20 s."""
    t = np.arange(int(20 * RATE_HZ)) / RATE_HZ
    x = np.sin(2 * np.pi * freq_hz * t)
    y = lowpass(x[:, None], RATE_HZ, AnalysisSettings())[:, 0]
    mid = slice(len(t) // 4, 3 * len(t) // 4)
    phase = 2 * np.pi * freq_hz * t[mid]
    basis = np.column_stack([np.sin(phase), np.cos(phase)])
    (a_sin, a_cos), *_ = np.linalg.lstsq(basis, y[mid], rcond=None)
    return float(np.hypot(a_sin, a_cos)), float(np.arctan2(a_cos, a_sin))


def test_settings_follow_the_reference_filter():
    settings = AnalysisSettings()
    assert settings.filter_order == PARADIGM["filter"]["order"]
    assert settings.cutoff_hz == PARADIGM["filter"]["cutoff_hz"]
    assert settings.n_frames == PARADIGM["time_normalisation_frames"]
    assert PARADIGM["filter"]["passes"] == 2  # sosfiltfilt: forward and backward


def test_filter_has_zero_phase_lag_and_half_power_squared_at_cutoff():
    cutoff = float(PARADIGM["filter"]["cutoff_hz"])
    gain, phase = _sine_response(cutoff)
    # one Butterworth pass has |H(fc)| = 1/sqrt(2); the dual pass squares it
    assert gain == pytest.approx(0.5, abs=2e-3)
    assert phase == pytest.approx(0.0, abs=1e-6)
    for freq, expected in [(1.0, 1.0), (3.0, 1.0), (30.0, 0.0)]:
        g, p = _sine_response(freq)
        # digital (bilinear, pre-warped) Butterworth, squared by the dual pass:
        # |H|^2 = 1 / (1 + (tan(pi f / fs) / tan(pi fc / fs))^(2n))
        warped = np.tan(np.pi * freq / RATE_HZ) / np.tan(np.pi * cutoff / RATE_HZ)
        assert g == pytest.approx(1 / (1 + warped ** (2 * PARADIGM["filter"]["order"])),
                                  abs=1e-3)
        assert g == pytest.approx(expected, abs=0.02)
        if g > 0.01:
            assert p == pytest.approx(0.0, abs=1e-6)


def test_filter_rejects_cutoff_above_nyquist():
    with pytest.raises(TrialExcluded, match="Nyquist"):
        lowpass(np.zeros((100, 3)), 15.0, AnalysisSettings())


def _reach(start_s, movement_s, distance_mm, n=500):
    """Wrist at rest, a straight minimum-jerk reach, then rest (200 Hz)."""
    t = np.arange(n) / RATE_HZ
    s = minimum_jerk((t - start_s) / movement_s)
    direction = np.array([0.3, 0.9, 0.3]) / np.linalg.norm([0.3, 0.9, 0.3])
    return t, np.outer(s, direction * distance_mm) + np.array([10.0, 150.0, 20.0])


@pytest.mark.parametrize(
    "start_s, movement_s, distance_mm",
    [(0.3, 0.8, 300.0), (0.5, 1.0, 420.0), (0.21, 0.6, 250.0), (0.7, 1.2, 350.0),
     (0.333, 0.917, 310.0)],
)
def test_onset_and_offset_of_minimum_jerk_reach_within_one_frame(start_s, movement_s, distance_mm):
    _, wrist = _reach(start_s, movement_s, distance_mm)
    filtered = lowpass(wrist, RATE_HZ, AnalysisSettings())
    start, end = movement_bounds(resultant_speed(filtered, RATE_HZ), AnalysisSettings())
    assert abs(start - start_s * RATE_HZ) <= 1.0
    assert abs(end - (start_s + movement_s) * RATE_HZ) <= 1.0


def test_onset_with_measurement_noise_stays_close():
    rng = np.random.default_rng(4)
    _, wrist = _reach(0.4, 0.9, 320.0)
    noisy = wrist + rng.normal(0.0, 0.3, wrist.shape)
    filtered = lowpass(noisy, RATE_HZ, AnalysisSettings())
    start, end = movement_bounds(resultant_speed(filtered, RATE_HZ), AnalysisSettings())
    # noise makes local minima; the start stays within 10 ms (2 frames) of the truth here
    assert abs(start - 0.4 * RATE_HZ) <= 4
    assert abs(end - 1.3 * RATE_HZ) <= 4


def test_no_movement_and_cut_movements_are_excluded():
    settings = AnalysisSettings()
    with pytest.raises(TrialExcluded, match="no movement"):
        movement_bounds(np.full(300, 1.0), settings)
    _, wrist = _reach(-0.2, 0.8, 300.0)  # already moving at the first sample
    with pytest.raises(TrialExcluded, match="first sample"):
        movement_bounds(resultant_speed(wrist, RATE_HZ), settings)
    _, wrist = _reach(1.9, 0.8, 300.0)  # still moving at the end of 2.5 s
    with pytest.raises(TrialExcluded, match="last sample"):
        movement_bounds(resultant_speed(wrist, RATE_HZ), settings)


def test_normalise_resamples_linear_data_exactly():
    data = np.column_stack([np.arange(500.0), 2.0 * np.arange(500.0)])
    frames = normalise(data, 37, 236, 100)
    assert frames.shape == (100, 2)
    np.testing.assert_allclose(frames[:, 0], np.linspace(37, 236, 100), atol=1e-12)
    np.testing.assert_allclose(frames[:, 1], 2 * np.linspace(37, 236, 100), atol=1e-12)


def test_find_gaps():
    missing = np.array([1, 1, 0, 0, 1, 0, 1, 1, 1], dtype=bool)
    assert find_gaps(missing) == [(0, 2), (4, 1), (6, 3)]


def test_short_gap_is_filled_by_spline_and_reported():
    t = np.arange(400) / RATE_HZ
    truth = np.column_stack([100 * np.sin(2 * np.pi * t), 50 * t**2, np.cos(3 * t)])
    data = truth.copy()
    data[120:128] = np.nan  # 8 samples = 40 ms, below the 50 ms limit
    filled, gaps = fill_gaps({"wrist": data}, RATE_HZ, AnalysisSettings().max_gap_s)
    assert len(gaps) == 1
    gap = gaps[0]
    assert (gap.marker, gap.start_frame, gap.n_frames, gap.filled) == ("wrist", 120, 8, True)
    assert gap.duration_s == pytest.approx(8 / RATE_HZ)
    assert np.isfinite(filled["wrist"]).all()
    # cubic spline error bound (5/384) h^4 max|d4f/dt4| over the 9-interval hole, x = 100 sin 2 pi t
    bound_mm = 5 / 384 * (9 / RATE_HZ) ** 4 * 100 * (2 * np.pi) ** 4
    np.testing.assert_allclose(filled["wrist"][120:128], truth[120:128], atol=bound_mm)


def test_long_gap_excludes_with_reason_naming_marker():
    data = np.zeros((400, 3))
    data[100:150] = np.nan  # 0.25 s
    with pytest.raises(TrialExcluded, match=r"marker 'thumb' is missing for 0\.250 s") as info:
        fill_gaps({"thumb": data}, RATE_HZ, AnalysisSettings().max_gap_s)
    assert [(g.n_frames, g.filled) for g in info.value.gaps] == [(50, False)]


def test_gap_at_the_edge_holds_the_nearest_sample():
    data = np.tile([1.0, 2.0, 3.0], (100, 1))
    data[:5] = np.nan
    data[97:] = np.nan
    filled, gaps = fill_gaps({"object": data}, RATE_HZ, AnalysisSettings().max_gap_s)
    assert [g.n_frames for g in gaps] == [5, 3]
    np.testing.assert_array_equal(filled["object"], np.tile([1.0, 2.0, 3.0], (100, 1)))


def _rigid_reach_recording(nan_rows=None, marker="index"):
    t, wrist = _reach(0.4, 0.9, 300.0)
    offsets = {"thumb": [100, -30, 0], "index": [110, 40, 0], "index_mp": [80, 0, 0],
               "wrist": [0, 0, 0], "forearm": [-120, 0, 10]}
    markers = {k: wrist + v for k, v in offsets.items()}
    markers["object"] = np.tile([0.0, 480.0, 110.0], (t.size, 1))
    if nan_rows is not None:
        markers[marker] = markers[marker].copy()
        markers[marker][nan_rows] = np.nan
    return Recording(markers, RATE_HZ, source="mem.csv", condition="R-4-45-MM")


def test_nan_is_never_propagated_into_measures():
    trial = analyze_recording(_rigid_reach_recording(nan_rows=slice(200, 205)))
    assert len(trial.gaps) == 1 and trial.gaps[0].marker == "index"
    for values in trial.measures.values():
        assert np.isfinite(values).all()
    # a single NaN coordinate marks the whole sample as missing
    rec = _rigid_reach_recording()
    markers = dict(rec.markers)
    wrist = markers["wrist"].copy()
    wrist[250, 1] = np.nan
    markers["wrist"] = wrist
    trial = analyze_recording(Recording(markers, RATE_HZ, source="x", condition="R-4-45-MM"))
    assert [(g.marker, g.start_frame, g.n_frames) for g in trial.gaps] == [("wrist", 250, 1)]


def test_long_gap_excludes_the_trial():
    with pytest.raises(TrialExcluded, match="marker 'index' is missing"):
        analyze_recording(_rigid_reach_recording(nan_rows=slice(100, 200)))
