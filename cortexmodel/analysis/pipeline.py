"""The chapter IV analysis of a set of trials, and its per-condition summary.

:func:`analyze_recordings` runs every trial through gap filling, the filter, movement
detection, time normalisation (:mod:`~cortexmodel.analysis.processing`) and the measures
(:mod:`~cortexmodel.analysis.measures`). :func:`summarize` turns the result into the
``summary.json`` document: per condition key, ``peak_aperture_mm`` and ``peak_time_pct`` as
[mean, sd], and for every other measure its [mean, sd] at the initial frame, at the frame of
peak aperture and at the final frame (the three snapshots of tables 8-13).
"""

from __future__ import annotations

import os
import sys
import warnings
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from cortexmodel.analysis.conditions import condition_for, condition_sort_key, load_manifest
from cortexmodel.analysis.measures import compute_measures
from cortexmodel.analysis.processing import (
    AnalysisSettings,
    Gap,
    TrialExcluded,
    fill_gaps,
    lowpass,
    movement_bounds,
    normalise,
    resultant_speed,
)
from cortexmodel.analysis.recording import MARKERS, Recording, read_trial
from cortexmodel.errors import ValidationError

SNAPSHOT_MEASURES: tuple[str, ...] = (
    "phi_rad",
    "wrist_angle_rad",
    "vf1_length_mm",
    "vf1_angle_rad",
    "vf2_length_mm",
    "vf2_angle_rad",
    "r_mm",
)
"""Measures summarised at the initial, peak-aperture and final frames (tables 7-13)."""

SNAPSHOTS: tuple[str, ...] = ("initial", "peak", "final")


class AnalysisWarning(UserWarning):
    """A trial was excluded from the analysis, or a summary statistic is undefined."""


@dataclass(frozen=True)
class TrialAnalysis:
    """The analysed movement of one trial.

    Attributes
    ----------
    source, condition
        The trial's file (or label) and condition key.
    sampling_hz
        Sampling rate of the recording in Hz.
    start_s, end_s
        Movement start and end in s (recording time, §3).
    measures
        Measure name -> (n_frames,) array over normalised time (frame k at k/(n-1) of the
        movement).
    peak_frame
        Frame of peak aperture (0-based).
    gaps
        The filled gaps of this trial.
    """

    source: str
    condition: str
    sampling_hz: float
    start_s: float
    end_s: float
    measures: dict[str, np.ndarray]
    peak_frame: int
    gaps: tuple[Gap, ...] = ()

    @property
    def duration_s(self) -> float:
        """Movement time in s."""
        return self.end_s - self.start_s

    @property
    def n_frames(self) -> int:
        """Number of normalised frames."""
        return int(self.measures["aperture_mm"].size)

    @property
    def peak_aperture_mm(self) -> float:
        """Peak aperture in mm (table 6)."""
        return float(self.measures["aperture_mm"][self.peak_frame])

    @property
    def peak_time_pct(self) -> float:
        """Time of peak aperture in % of movement time (table 6)."""
        return 100.0 * self.peak_frame / (self.n_frames - 1)

    def snapshot(self, measure: str, which: str) -> float:
        """Value of ``measure`` at the ``initial``, ``peak`` (aperture) or ``final`` frame."""
        frame = {"initial": 0, "peak": self.peak_frame, "final": self.n_frames - 1}[which]
        return float(self.measures[measure][frame])


@dataclass(frozen=True)
class Exclusion:
    """A trial left out of the analysis, and why."""

    source: str
    condition: str | None
    reason: str
    gaps: tuple[Gap, ...] = ()


@dataclass(frozen=True)
class AnalysisResult:
    """Every analysed trial, every excluded trial and the settings used."""

    trials: tuple[TrialAnalysis, ...]
    excluded: tuple[Exclusion, ...] = ()
    settings: AnalysisSettings = field(default_factory=AnalysisSettings)

    def conditions(self) -> list[str]:
        """Condition keys with at least one analysed trial, in table order."""
        return sorted({t.condition for t in self.trials}, key=condition_sort_key)

    def by_condition(self, condition: str) -> list[TrialAnalysis]:
        """The analysed trials of one condition, in input order."""
        return [t for t in self.trials if t.condition == condition]


def analyze_recording(
    recording: Recording, settings: AnalysisSettings | None = None
) -> TrialAnalysis:
    """Analyse one trial (chapter IV, §3-4).

    Raises
    ------
    TrialExcluded
        If it cannot be analysed (long gap, no movement, movement cut by the recording's edge).
    ValidationError
        If it has no condition label.
    """
    settings = settings or AnalysisSettings()
    if recording.condition is None:
        raise ValidationError(
            "trial has no condition; name it with a key such as R-4-45-MS or use a manifest",
            file=recording.source,
        )
    rate = recording.sampling_hz
    markers = {m: recording.markers[m] for m in MARKERS}
    filled, gaps = fill_gaps(markers, rate, settings.max_gap_s, recording.start_time_s)
    filtered = {m: lowpass(xyz, rate, settings) for m, xyz in filled.items()}
    start, end = movement_bounds(resultant_speed(filtered["wrist"], rate), settings)
    frames = {m: normalise(xyz, start, end, settings.n_frames) for m, xyz in filtered.items()}
    measures = compute_measures(frames)
    for name, values in measures.items():
        if not np.isfinite(values).all():
            frame = int(np.flatnonzero(~np.isfinite(values))[0])
            raise TrialExcluded(f"{name} is undefined at frame {frame} (coincident markers)")
    return TrialAnalysis(
        source=recording.source,
        condition=recording.condition,
        sampling_hz=rate,
        start_s=recording.start_time_s + start / rate,
        end_s=recording.start_time_s + end / rate,
        measures=measures,
        peak_frame=int(np.argmax(measures["aperture_mm"])),
        gaps=tuple(gaps),
    )


def analyze_recordings(
    recordings: Iterable[Recording],
    settings: AnalysisSettings | None = None,
    *,
    progress: Callable[[int, int, Recording, str], None] | None = None,
) -> AnalysisResult:
    """Analyse every trial; trials that cannot be analysed are excluded with a warning.

    Parameters
    ----------
    recordings
        Labelled trials (every one needs a condition).
    settings
        Analysis parameters; default :class:`AnalysisSettings` (the dissertation's).
    progress
        Called as ``progress(i, n, recording, status)`` after each trial (1-based ``i``;
        status ``"ok"`` or ``"excluded: <reason>"``).

    Returns
    -------
    AnalysisResult
        Analysed and excluded trials. Each exclusion also raises an :class:`AnalysisWarning`.
    """
    settings = settings or AnalysisSettings()
    recordings = list(recordings)
    trials, excluded = [], []
    for i, rec in enumerate(recordings, start=1):
        try:
            trials.append(analyze_recording(rec, settings))
            status = "ok"
        except TrialExcluded as err:
            excluded.append(Exclusion(rec.source, rec.condition, err.reason, err.gaps))
            status = f"excluded: {err.reason}"
            warnings.warn(f"{rec.source}: trial excluded: {err.reason}", AnalysisWarning,
                          stacklevel=2)
        if progress is not None:
            progress(i, len(recordings), rec, status)
    return AnalysisResult(tuple(trials), tuple(excluded), settings)


def load_recordings(
    paths: Sequence[str | os.PathLike], manifest: str | os.PathLike | None = None
) -> list[Recording]:
    """Read trial files (CSV or C3D; a folder means every such file in it) and label them.

    The condition comes from ``manifest`` if it lists the file, else from the file name.

    Raises
    ------
    ValidationError
        If a path does not exist, a folder holds no trials, a file is unreadable, or a trial
        has no condition.
    """
    table = load_manifest(manifest) if manifest is not None else None
    files: list[Path] = []
    for entry in paths:
        path = Path(entry)
        if path.is_dir():
            found = sorted(p for p in path.iterdir() if p.suffix.lower() in (".csv", ".c3d"))
            if not found:
                raise ValidationError("folder holds no .csv or .c3d trials", file=str(path))
            files.extend(found)
        elif path.is_file():
            files.append(path)
        else:
            raise ValidationError("file not found", file=str(path))
    recordings = []
    for path in files:
        condition = condition_for(path, table)
        if condition is None:
            where = f"in {manifest} or " if manifest is not None else ""
            raise ValidationError(
                f"no condition for this trial: not listed {where}in its file name "
                "(e.g. R-4-45-MS_trial01.csv)",
                file=str(path),
            )
        recordings.append(read_trial(path, condition=condition))
    return recordings


def _mean_sd(values: Sequence[float]) -> list[float | None]:
    arr = np.asarray(values, dtype=float)
    return [float(arr.mean()), float(arr.std(ddof=1)) if arr.size >= 2 else None]


def summarize(result: AnalysisResult) -> dict[str, dict]:
    """The per-condition summary (the ``summary.json`` schema of issue 6).

    Returns
    -------
    dict
        Condition key -> ``{"peak_aperture_mm": [mean, sd], "peak_time_pct": [mean, sd],
        "<measure>": {"initial": [mean, sd], "peak": [mean, sd], "final": [mean, sd]}}`` for
        every measure in :data:`SNAPSHOT_MEASURES`. The sd is the sample sd (n - 1), ``None``
        for a condition with one trial. Conditions without analysed trials are absent.
    """
    summary: dict[str, dict] = {}
    for key in result.conditions():
        trials = result.by_condition(key)
        if len(trials) < 2:
            warnings.warn(f"{key}: one trial only, so its sd is undefined (written as null)",
                          AnalysisWarning, stacklevel=2)
        entry: dict = {
            "peak_aperture_mm": _mean_sd([t.peak_aperture_mm for t in trials]),
            "peak_time_pct": _mean_sd([t.peak_time_pct for t in trials]),
        }
        for measure in SNAPSHOT_MEASURES:
            entry[measure] = {
                which: _mean_sd([t.snapshot(measure, which) for t in trials])
                for which in SNAPSHOTS
            }
        summary[key] = entry
    return summary


def print_progress(i: int, n: int, recording: Recording, status: str) -> None:
    """A :func:`analyze_recordings` progress callback printing one line per trial to stderr."""
    print(f"analyze [{i}/{n}] {recording.source} ({recording.condition}): {status}",
          file=sys.stderr, flush=True)
