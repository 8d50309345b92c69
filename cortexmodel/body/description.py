"""The body file: a typed description of the subject's arm at the Waterloo table.

A body file (``configs/body/waterloo_subject.yaml``) is plain data: where the right shoulder
sits in the table frame, the segment lengths in mm, the joint limits in rad, the marker
placements and the resting posture. :func:`load_body` reads and validates it; every problem
is a :class:`~cortexmodel.errors.ValidationError` naming the file, the body and the field.
Building kinematics from it (:func:`cortexmodel.body.arm.build_arm`) never mutates it.

The table frame (chapter IV section 1, figure 16): origin on the table's near edge, in front of
the subject's midline, on the table top; x to the subject's right, y away from the subject,
z up; lengths in mm.
"""

from __future__ import annotations

import os
from pathlib import Path

import pydantic

from cortexmodel.config import Description, load_yaml_model
from cortexmodel.paths import CONFIGS_DIR

#: Names of the seven arm joints, in chain order (shoulder to hand).
JOINT_NAMES: tuple[str, ...] = (
    "shoulder_flexion",
    "shoulder_abduction",
    "shoulder_rotation",
    "elbow_flexion",
    "forearm_pronation",
    "wrist_deviation",
    "wrist_flexion",
)

DEFAULT_BODY_FILE = CONFIGS_DIR / "body" / "waterloo_subject.yaml"

PositiveMm = pydantic.PositiveFloat
NonNegativeMm = pydantic.NonNegativeFloat


class Point3(Description):
    """A point in the table frame (mm)."""

    x_mm: float
    y_mm: float
    z_mm: float

    def as_tuple(self) -> tuple[float, float, float]:
        return (self.x_mm, self.y_mm, self.z_mm)


class JointRange(Description):
    """The range of one joint, in rad; ``min_rad`` must lie below ``max_rad``."""

    min_rad: float
    max_rad: float

    @pydantic.model_validator(mode="after")
    def _ordered(self) -> JointRange:
        if not self.min_rad < self.max_rad:
            raise ValueError(f"min_rad ({self.min_rad}) must be below max_rad ({self.max_rad})")
        return self


class JointLimits(Description):
    """Joint ranges of the right arm (rad). Zero is the anatomical reference posture.

    Zero posture: the arm hangs along the trunk, elbow extended, forearm mid-prone (thumb
    forward), wrist straight. Signs: shoulder flexion raises the arm forward, abduction raises it
    sideways (outwards), rotation is internal rotation of the humerus; elbow flexion; forearm
    pronation (negative = supination); wrist deviation radial (negative = ulnar); wrist flexion
    palmar (negative = extension, i.e. dorsiflexion).
    """

    shoulder_flexion: JointRange
    shoulder_abduction: JointRange
    shoulder_rotation: JointRange
    elbow_flexion: JointRange
    forearm_pronation: JointRange
    wrist_deviation: JointRange
    wrist_flexion: JointRange

    @pydantic.model_validator(mode="after")
    def _euler_chart(self) -> JointLimits:
        # the shoulder's X-Y'-Z'' angles are singular at +-90 deg abduction (gimbal lock)
        half_pi = 1.5707963267948966
        ab = self.shoulder_abduction
        if ab.min_rad <= -half_pi or ab.max_rad >= half_pi:
            raise ValueError(
                "shoulder_abduction must stay inside (-pi/2, pi/2): the shoulder's Euler angles "
                "(flexion, abduction, rotation) are singular at +-pi/2 abduction"
            )
        dev = self.wrist_deviation
        if dev.min_rad <= -half_pi or dev.max_rad >= half_pi:
            raise ValueError("wrist_deviation must stay inside (-pi/2, pi/2) (Euler singularity)")
        return self

    def as_pairs(self) -> tuple[tuple[float, float], ...]:
        """``(min_rad, max_rad)`` per joint, in :data:`JOINT_NAMES` order."""
        return tuple(
            (getattr(self, n).min_rad, getattr(self, n).max_rad) for n in JOINT_NAMES
        )


class Shoulder(Description):
    """Where the right shoulder is, in the table frame."""

    centre_mm: Point3 = pydantic.Field(description="glenohumeral joint centre")
    acromion_x_mm: float = pydantic.Field(
        description="x of the acromion: 'in front of the shoulder' positions lie on x = this"
    )


class Segments(Description):
    """Segment lengths (mm), joint centre to joint centre."""

    upper_arm_mm: PositiveMm = pydantic.Field(description="shoulder centre to elbow centre")
    forearm_mm: PositiveMm = pydantic.Field(description="elbow centre to the wrist marker")
    palm_mm: PositiveMm = pydantic.Field(description="wrist marker to index MP marker")


class Markers(Description):
    """Marker placements that are not at a joint centre."""

    forearm_marker_distance_mm: PositiveMm = pydantic.Field(
        description="forearm marker, proximal to the wrist marker along the forearm axis"
    )


class Rest(Description):
    """The resting posture on the table at the start of a trial (chapter IV section 1)."""

    wrist_height_mm: PositiveMm = pydantic.Field(
        description="height of the wrist marker above the table with the forearm resting"
    )
    index_marker_height_mm: NonNegativeMm = pydantic.Field(
        description="height of the index nail marker above the start mark on the table"
    )
    hand_roll_rad: float = pydantic.Field(
        ge=0.0, le=1.5707963267948966,
        description="roll of the resting hand from prone towards mid-prone (on its ulnar edge)",
    )


class BodyDescription(Description):
    """A subject's right arm at the Waterloo table (see ``docs/body.md``)."""

    name: str
    notes: str = ""
    shoulder: Shoulder
    segments: Segments
    markers: Markers
    rest: Rest
    joint_limits_rad: JointLimits

    @pydantic.model_validator(mode="after")
    def _marker_on_forearm(self) -> BodyDescription:
        if self.markers.forearm_marker_distance_mm >= self.segments.forearm_mm:
            raise ValueError(
                "markers.forearm_marker_distance_mm must be shorter than segments.forearm_mm"
            )
        return self


def load_body(path: str | os.PathLike | None = None) -> BodyDescription:
    """Read and validate a body file (default ``configs/body/waterloo_subject.yaml``).

    Raises
    ------
    cortexmodel.errors.ValidationError
        Naming the file, the body and the field at fault.
    """
    path = Path(DEFAULT_BODY_FILE if path is None else path)
    return load_yaml_model(BodyDescription, path, obj="body")
