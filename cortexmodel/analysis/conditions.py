"""Condition keys of the Waterloo experiment and the labelling of trials (chapter IV, §1).

A condition key reads ``R-4-45-MS``: start posture (``R`` relaxed, ``T`` thumb and index pads
touching), dowel length in cm (``4`` or ``8``), dowel angle to the sagittal plane in degrees
(``45`` or ``90``), then the hand's start position and the object (end) position, each ``M``
(in front of the midline) or ``S`` (in front of the right shoulder). ``R-4-45-MS`` is a
relaxed "midline to shoulder" reach for the 4 cm dowel at 45 degrees (§4.1, figure 17).

A trial gets its condition from a manifest (CSV with columns ``file,condition``, or YAML mapping
file names to keys) or, failing that, from a key embedded in its file name
(``R-4-45-MS_trial03.csv``).
"""

from __future__ import annotations

import csv
import os
import re
from dataclasses import dataclass
from pathlib import Path

from cortexmodel.config import read_yaml
from cortexmodel.errors import ValidationError

CONDITION_PATTERN = r"[RT]-[48]-(?:45|90)-[MS][MS]"
_CONDITION_RE = re.compile(rf"^{CONDITION_PATTERN}$")
_CONDITION_IN_NAME_RE = re.compile(rf"(?<![A-Za-z0-9])({CONDITION_PATTERN})(?![A-Za-z0-9])")

POSTURES = {"R": "relaxed", "T": "touching"}
POSITIONS = {"M": "midline", "S": "shoulder"}


@dataclass(frozen=True)
class Condition:
    """One of the 32 conditions of chapter IV, §1 (figure 16).

    Attributes
    ----------
    key
        The condition key, e.g. ``R-4-45-MS``.
    posture
        ``relaxed`` or ``touching`` (thumb pad on index pad).
    dowel_length_mm
        40 or 80.
    orientation_deg
        Dowel angle to the sagittal plane, 45 or 90.
    start
        Hand start position, ``midline`` or ``shoulder``.
    end
        Object (end) position, ``midline`` or ``shoulder``.
    """

    key: str
    posture: str
    dowel_length_mm: float
    orientation_deg: int
    start: str
    end: str


def parse_condition(key: str, *, file: str | os.PathLike | None = None) -> Condition:
    """Parse and validate a condition key such as ``R-4-45-MS``.

    Raises
    ------
    ValidationError
        If ``key`` is not of the form posture-dowel-orientation-start/end.
    """
    text = str(key).strip()
    if not _CONDITION_RE.match(text):
        raise ValidationError(
            f"bad condition key {key!r}; expected posture-dowel_cm-orientation_deg-start end, "
            "e.g. R-4-45-MS",
            file=None if file is None else str(file),
            field="condition",
            allowed=["R|T", "4|8", "45|90", "MM|MS|SM|SS"],
        )
    posture, dowel, orientation, ends = text.split("-")
    return Condition(
        key=text,
        posture=POSTURES[posture],
        dowel_length_mm=10.0 * float(dowel),
        orientation_deg=int(orientation),
        start=POSITIONS[ends[0]],
        end=POSITIONS[ends[1]],
    )


def condition_sort_key(key: str) -> tuple:
    """Order conditions as the dissertation's tables do (45 before 90, then MM, MS, SM, SS)."""
    posture, dowel, orientation, ends = key.split("-")
    return (posture != "R", int(dowel), int(orientation), ends)


def condition_from_filename(path: str | os.PathLike) -> str | None:
    """The condition key embedded in a file name, or ``None`` if there is none.

    Raises
    ------
    ValidationError
        If the name holds two different keys (ambiguous).
    """
    found = set(_CONDITION_IN_NAME_RE.findall(Path(path).name))
    if len(found) > 1:
        raise ValidationError(
            f"file name holds several condition keys {sorted(found)}; use a manifest",
            file=str(path),
        )
    return found.pop() if found else None


def load_manifest(path: str | os.PathLike) -> dict[str, str]:
    """Read a manifest mapping trial files to condition keys.

    A ``.csv`` manifest has a header with the columns ``file`` and ``condition``; a ``.yaml`` /
    ``.yml`` manifest is a mapping ``file: condition``. File entries are resolved relative to the
    manifest's folder; a bare file name also matches a trial of that name in any folder.

    Returns
    -------
    dict
        Resolved absolute path (as a string) -> condition key, plus bare names -> key.

    Raises
    ------
    ValidationError
        On a missing file, bad columns, a bad condition key or a file listed twice.
    """
    path = Path(path)
    if not path.is_file():
        raise ValidationError("manifest file not found", file=str(path))
    entries: list[tuple[str, object, str]] = []  # (file, condition, where)
    if path.suffix.lower() == ".csv":
        with open(path, newline="", encoding="utf-8") as fh:
            reader = csv.DictReader(fh)
            columns = [c.strip() for c in (reader.fieldnames or [])]
            if "file" not in columns or "condition" not in columns:
                raise ValidationError(
                    f"manifest needs the columns file and condition, got {columns}",
                    file=str(path),
                    field="header",
                )
            for line, row in enumerate(reader, start=2):
                row = {k.strip(): (v or "").strip() for k, v in row.items() if k is not None}
                if not row.get("file") and not row.get("condition"):
                    continue
                entries.append((row["file"], row["condition"], f"line {line}"))
    elif path.suffix.lower() in (".yaml", ".yml"):
        data = read_yaml(path)
        if not isinstance(data, dict):
            raise ValidationError(
                "manifest must be a mapping 'file: condition'", file=str(path)
            )
        entries = [(str(k), v, str(k)) for k, v in data.items()]
    else:
        raise ValidationError(
            "unknown manifest format", file=str(path), field="suffix", allowed=[".csv", ".yaml"]
        )
    by_path: dict[str, str] = {}
    by_name: dict[str, str | None] = {}
    for name, condition, where in entries:
        if not name:
            raise ValidationError("empty file entry", file=str(path), field=where)
        if condition is None or str(condition).strip() == "":
            raise ValidationError("missing condition", file=str(path), field=where)
        key = parse_condition(str(condition), file=path).key
        resolved = str((path.parent / name).resolve())
        if resolved in by_path:
            raise ValidationError(f"{name} is listed twice", file=str(path), field=where)
        by_path[resolved] = key
        bare = Path(name).name
        # a bare name matching two different conditions is ambiguous: full paths only
        by_name[bare] = key if by_name.get(bare, key) == key else None
    mapping = {name: key for name, key in by_name.items() if key is not None}
    mapping.update(by_path)
    return mapping


def condition_for(
    path: str | os.PathLike, manifest: dict[str, str] | None = None
) -> str | None:
    """The condition of a trial file: from ``manifest`` if it lists the file, else its name."""
    if manifest:
        resolved = str(Path(path).resolve())
        if resolved in manifest:
            return manifest[resolved]
        if Path(path).name in manifest:
            return manifest[Path(path).name]
    return condition_from_filename(path)
