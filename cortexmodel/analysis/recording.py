"""Marker recordings of one grasping trial: the typed data, the CSV layout and C3D input.

Chapter IV, §2 tracks five infrared markers on the hand and arm and one on the object (figure
16). A :class:`Recording` holds their 3D trajectories in mm, sampled at a fixed rate.

Canonical CSV layout (one trial per file; written by :func:`write_trial_csv`)::

    time_s,thumb_x_mm,thumb_y_mm,thumb_z_mm,index_x_mm,index_y_mm,index_z_mm,
    index_mp_x_mm,index_mp_y_mm,index_mp_z_mm,wrist_x_mm,wrist_y_mm,wrist_z_mm,
    forearm_x_mm,forearm_y_mm,forearm_z_mm,object_x_mm,object_y_mm,object_z_mm

One header line, then one row per sample; time in s at a uniform rate; coordinates in mm in any
right-handed laboratory frame (every measure is a distance or an angle, so the frame does not
matter). Every column name ends with its unit, and the unit is checked: ``thumb_x_m`` is an
error naming the file and the marker. A missing sample is an empty cell or ``nan``. Columns may
come in any order; columns of other markers (``<name>_<x|y|z>_mm``) are ignored.
"""

from __future__ import annotations

import csv
import math
import os
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from cortexmodel.errors import ValidationError
from cortexmodel.io import atomic_write

MARKERS: tuple[str, ...] = ("thumb", "index", "index_mp", "wrist", "forearm", "object")
AXES = ("x", "y", "z")
LENGTH_UNIT = "mm"
TIME_COLUMN = "time_s"
CSV_COLUMNS: tuple[str, ...] = (
    TIME_COLUMN,
    *(f"{m}_{a}_{LENGTH_UNIT}" for m in MARKERS for a in AXES),
)
_COLUMN_RE = re.compile(r"^(?P<marker>[A-Za-z0-9_]+?)_(?P<axis>[xyzXYZ])_(?P<unit>[^_]+)$")
_TIME_RE = re.compile(r"^time_(?P<unit>[^_]+)$")
_RATE_DECIMALS = 6  # the sampling rate derived from a time column is rounded to 1 µHz


@dataclass(frozen=True)
class Recording:
    """Marker trajectories of one trial (chapter IV, §2).

    Attributes
    ----------
    markers
        Marker name -> (N, 3) array of positions in mm; NaN marks a missing sample. Must hold
        every name in :data:`MARKERS`.
    sampling_hz
        Sampling rate in Hz (200 Hz in the Waterloo recordings).
    source
        The file the data came from (or any label for data made in memory).
    condition
        Condition key such as ``R-4-45-MS``, or ``None`` if not yet labelled.
    start_time_s
        Time of the first sample in s.
    """

    markers: Mapping[str, np.ndarray]
    sampling_hz: float
    source: str = "<memory>"
    condition: str | None = None
    start_time_s: float = 0.0
    n_samples: int = field(init=False)

    def __post_init__(self) -> None:
        fixed = {}
        n = None
        for name in MARKERS:
            if name not in self.markers:
                raise ValidationError(
                    f"marker {name!r} is missing", file=self.source, field=name, allowed=MARKERS
                )
        for name, values in self.markers.items():
            arr = np.array(values, dtype=float)
            if arr.ndim != 2 or arr.shape[1] != 3:
                raise ValidationError(
                    f"marker {name!r} must be an (N, 3) array in mm, got shape {arr.shape}",
                    file=self.source,
                    field=name,
                )
            if n is None:
                n = arr.shape[0]
            elif arr.shape[0] != n:
                raise ValidationError(
                    f"marker {name!r} has {arr.shape[0]} samples, others have {n}",
                    file=self.source,
                    field=name,
                )
            arr[~np.isfinite(arr).all(axis=1)] = np.nan  # a sample is valid in all 3 or none
            arr.flags.writeable = False
            fixed[name] = arr
        if not (math.isfinite(self.sampling_hz) and self.sampling_hz > 0):
            raise ValidationError(
                f"sampling rate must be a positive number of Hz, got {self.sampling_hz}",
                file=self.source,
                field="sampling_hz",
            )
        if self.condition is not None:
            from cortexmodel.analysis.conditions import parse_condition

            key = parse_condition(self.condition, file=self.source).key
            object.__setattr__(self, "condition", key)
        object.__setattr__(self, "markers", fixed)
        object.__setattr__(self, "sampling_hz", float(self.sampling_hz))
        object.__setattr__(self, "n_samples", int(n or 0))

    @property
    def time_s(self) -> np.ndarray:
        """Sample times in s."""
        return self.start_time_s + np.arange(self.n_samples) / self.sampling_hz

    def with_condition(self, condition: str | None) -> Recording:
        """A copy labelled with ``condition``."""
        return Recording(
            markers=self.markers,
            sampling_hz=self.sampling_hz,
            source=self.source,
            condition=condition,
            start_time_s=self.start_time_s,
        )


def write_trial_csv(
    path: str | os.PathLike,
    time_s: np.ndarray,
    markers: Mapping[str, np.ndarray],
    *,
    decimals: int = 6,
) -> Path:
    """Write one trial in the canonical CSV layout (module docstring), atomically.

    Parameters
    ----------
    path
        Output file.
    time_s
        (N,) sample times in s, uniformly spaced.
    markers
        Marker name -> (N, 3) positions in mm; must hold every name of :data:`MARKERS` (other
        names are not written). NaN is written as an empty cell.
    decimals
        Decimals written for times (s) and coordinates (mm).

    Returns
    -------
    Path
        The written file.
    """
    time_s = np.asarray(time_s, dtype=float)
    if time_s.ndim != 1 or time_s.size < 2 or not np.isfinite(time_s).all():
        raise ValidationError("time_s must be a finite 1-D array of 2 or more times in s",
                              file=str(path), field=TIME_COLUMN)
    rec = Recording(markers, sampling_hz=_rate_from_times(time_s, path), source=str(path))
    if rec.n_samples != time_s.size:
        raise ValidationError(
            f"markers have {rec.n_samples} samples but time_s has {time_s.size}",
            file=str(path), field=TIME_COLUMN,
        )
    table = np.column_stack([time_s] + [rec.markers[m] for m in MARKERS])
    fmt = f"{{:.{decimals}f}}"

    def write(tmp: Path) -> None:
        with open(tmp, "w", newline="", encoding="utf-8") as fh:
            fh.write(",".join(CSV_COLUMNS) + "\n")
            for row in table:
                fh.write(",".join("" if math.isnan(v) else fmt.format(v) for v in row) + "\n")

    return atomic_write(path, write)


def _rate_from_times(time_s: np.ndarray, path: str | os.PathLike) -> float:
    steps = np.diff(time_s)
    step = float(np.median(steps))
    if not step > 0:
        raise ValidationError("time_s must increase", file=str(path), field=TIME_COLUMN)
    bad = np.flatnonzero(np.abs(steps - step) > 1e-3 * step)
    if bad.size:
        raise ValidationError(
            f"time_s is not uniformly sampled (step {steps[bad[0]]:.6g} s at sample "
            f"{bad[0] + 1}, median step {step:.6g} s)",
            file=str(path), field=TIME_COLUMN,
        )
    return round(1.0 / float(np.mean(steps)), _RATE_DECIMALS)


def _parse_float(text: str, path: Path, line: int, column: str) -> float:
    text = text.strip()
    if text == "" or text.lower() in ("nan", "na", "null"):
        return math.nan
    try:
        return float(text)
    except ValueError:
        raise ValidationError(
            f"line {line}: {text!r} is not a number", file=str(path), field=column
        ) from None


def read_trial_csv(path: str | os.PathLike, *, condition: str | None = None) -> Recording:
    """Read a trial in the canonical CSV layout (module docstring).

    Raises
    ------
    ValidationError
        Naming the file and the marker/column: a missing marker or axis, a unit other than mm
        (or s for time), a non-numeric cell, a ragged row or a non-uniform time column.
    """
    path = Path(path)
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            rows = [row for row in csv.reader(fh) if row and any(c.strip() for c in row)]
    except FileNotFoundError:
        raise ValidationError("file not found", file=str(path)) from None
    except (OSError, UnicodeDecodeError) as err:
        raise ValidationError(f"cannot read file ({err})", file=str(path)) from None
    if len(rows) < 3:
        raise ValidationError("needs a header line and at least 2 samples", file=str(path))
    header = [h.strip() for h in rows[0]]
    time_col, columns = _parse_header(header, path)
    data = np.empty((len(rows) - 1, len(header)))
    for i, row in enumerate(rows[1:]):
        if len(row) != len(header):
            raise ValidationError(
                f"line {i + 2} has {len(row)} cells, the header has {len(header)}",
                file=str(path),
            )
        for j in [time_col, *columns.values()]:
            data[i, j] = _parse_float(row[j], path, i + 2, header[j])
    time_s = data[:, time_col]
    if not np.isfinite(time_s).all():
        line = int(np.flatnonzero(~np.isfinite(time_s))[0]) + 2
        raise ValidationError(
            f"line {line}: time is missing", file=str(path), field=header[time_col]
        )
    rate = _rate_from_times(time_s, path)
    markers = {
        m: data[:, [columns[(m, a)] for a in AXES]] for m in MARKERS
    }
    return Recording(markers, rate, source=str(path), condition=condition,
                     start_time_s=float(time_s[0]))


def _parse_header(header: list[str], path: Path) -> tuple[int, dict[tuple[str, str], int]]:
    time_col = None
    columns: dict[tuple[str, str], int] = {}
    for j, name in enumerate(header):
        if (match := _TIME_RE.match(name)) is not None:
            if match["unit"] != "s":
                raise ValidationError(
                    f"time column {name!r} is in {match['unit']!r}; write it in s as {TIME_COLUMN}",
                    file=str(path), field=name, allowed=[TIME_COLUMN],
                )
            time_col = j
            continue
        match = _COLUMN_RE.match(name)
        if match is None:
            continue
        marker, axis, unit = match["marker"].lower(), match["axis"].lower(), match["unit"]
        if marker in MARKERS and unit != LENGTH_UNIT:
            raise ValidationError(
                f"marker {marker!r}: column {name!r} is in {unit!r}; coordinates must be in "
                f"{LENGTH_UNIT} ({marker}_{axis}_{LENGTH_UNIT})",
                file=str(path), field=marker, allowed=[LENGTH_UNIT],
            )
        if marker in MARKERS:
            if (marker, axis) in columns:
                raise ValidationError(
                    f"column {name!r} appears twice", file=str(path), field=marker
                )
            columns[(marker, axis)] = j
    if time_col is None:
        raise ValidationError(f"no {TIME_COLUMN} column", file=str(path), field=TIME_COLUMN)
    for marker in MARKERS:
        missing = [f"{marker}_{a}_{LENGTH_UNIT}" for a in AXES if (marker, a) not in columns]
        if missing:
            raise ValidationError(
                f"marker {marker!r} is missing (no column {', '.join(missing)})",
                file=str(path), field=marker, allowed=MARKERS,
            )
    return time_col, columns


def write_trial_c3d(
    path: str | os.PathLike, time_s: np.ndarray, markers: Mapping[str, np.ndarray]
) -> Path:
    """Write one trial as a C3D file (ezc3d), points in mm, NaN samples marked invalid.

    C3D stores coordinates as 32-bit floats, so values are rounded to about 1e-5 mm.
    """
    import ezc3d

    time_s = np.asarray(time_s, dtype=float)
    rec = Recording(markers, sampling_hz=_rate_from_times(time_s, path), source=str(path))
    c3d = ezc3d.c3d()
    c3d["parameters"]["POINT"]["RATE"]["value"] = [rec.sampling_hz]
    c3d["parameters"]["POINT"]["LABELS"]["value"] = tuple(MARKERS)
    c3d["parameters"]["POINT"]["UNITS"]["value"] = [LENGTH_UNIT]
    points = np.ones((4, len(MARKERS), rec.n_samples))
    for k, name in enumerate(MARKERS):
        points[:3, k, :] = rec.markers[name].T
    c3d["data"]["points"] = points
    residuals = np.where(np.isnan(points[0]), -1.0, 0.0)[np.newaxis]
    c3d["data"]["meta_points"]["residuals"] = residuals
    return atomic_write(path, lambda tmp: c3d.write(str(tmp)))


def read_trial_c3d(path: str | os.PathLike, *, condition: str | None = None) -> Recording:
    """Read a trial from a C3D file with ezc3d.

    Point labels are matched to :data:`MARKERS` ignoring case and surrounding spaces; extra
    points are ignored. ``POINT:UNITS`` must be ``mm``. Points with a negative residual (the
    C3D convention for an invalid sample) are read as missing.

    Raises
    ------
    ValidationError
        Naming the file (and the marker): unreadable file, a missing marker, wrong units.
    """
    import ezc3d

    path = Path(path)
    if not path.is_file():
        raise ValidationError("file not found", file=str(path))
    try:
        c3d = ezc3d.c3d(str(path))
    except Exception as err:  # ezc3d raises plain RuntimeError/IOError on bad files
        raise ValidationError(f"cannot read C3D file ({err})", file=str(path)) from None
    point = c3d["parameters"]["POINT"]
    units = [str(u).strip() for u in point.get("UNITS", {}).get("value", [])]
    labels = [str(lab).strip().lower() for lab in point["LABELS"]["value"]]
    for name in MARKERS:
        if name not in labels:
            raise ValidationError(
                f"marker {name!r} is missing (point labels: {', '.join(labels) or 'none'})",
                file=str(path), field=name, allowed=MARKERS,
            )
    if units != [LENGTH_UNIT]:
        raise ValidationError(
            f"POINT:UNITS is {units or 'not set'}; marker coordinates (e.g. {MARKERS[0]!r}) "
            f"must be in {LENGTH_UNIT}",
            file=str(path), field="POINT:UNITS", allowed=[LENGTH_UNIT],
        )
    rate = float(np.asarray(point["RATE"]["value"]).ravel()[0])
    points = np.array(c3d["data"]["points"], dtype=float)
    residuals = np.asarray(c3d["data"]["meta_points"]["residuals"], dtype=float)
    markers = {}
    for name in MARKERS:
        k = labels.index(name)
        xyz = points[:3, k, :].T.copy()
        if residuals.size:
            xyz[residuals[0, k, :] < 0] = np.nan
        markers[name] = xyz
    first_frame = int(c3d["header"]["points"]["first_frame"])
    return Recording(markers, rate, source=str(path), condition=condition,
                     start_time_s=first_frame / rate)


def read_trial(path: str | os.PathLike, *, condition: str | None = None) -> Recording:
    """Read one trial from CSV (canonical layout) or C3D, chosen by the file suffix.

    ``condition`` labels the trial; without it the key is taken from the file name, if any
    (see :func:`cortexmodel.analysis.conditions.condition_from_filename`).
    """
    from cortexmodel.analysis.conditions import condition_from_filename, parse_condition

    path = Path(path)
    key = parse_condition(condition, file=path).key if condition else condition_from_filename(path)
    suffix = path.suffix.lower()
    if suffix == ".csv":
        return read_trial_csv(path, condition=key)
    if suffix == ".c3d":
        return read_trial_c3d(path, condition=key)
    raise ValidationError(
        f"unknown trial file type {suffix!r}", file=str(path), field="suffix",
        allowed=[".csv", ".c3d"],
    )
