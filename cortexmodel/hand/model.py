"""The hand file: a planar kinematic hand in the grasping plane, as plain data.

A hand file (``configs/hands/*.yaml``) describes the thumb and index finger of one subject in
the grasping plane of pad opposition (Iberall 1987, section III.4, figures 12-14; section V.8,
figure 29). It is read into a :class:`HandModel`, an immutable pydantic description; the
kinematics (:mod:`cortexmodel.hand.kinematics`) and the maps
(:mod:`cortexmodel.hand.pad_space`, :mod:`cortexmodel.hand.solution_maps`) are computed from it
and never change it.

Hand frame (all positions in mm, all angles in rad unless a field name says ``_deg``):

* origin: the wrist marker, the origin of opposition space (section IV.1, figure 16);
* x axis: the palm vector, from the wrist to the index MP joint (``palm.palm_vector_mm`` long);
* y axis: the palmar side, towards which the index flexes and on which the thumb lies.
"""

from __future__ import annotations

import math
from pathlib import Path

import pydantic
from pydantic import Field

from cortexmodel.config import Description, load_yaml_model
from cortexmodel.paths import CONFIGS_DIR

DEFAULT_HAND_PATH = CONFIGS_DIR / "hands" / "waterloo_subject.yaml"

PositiveMm = Field(gt=0.0, description="a length in mm, > 0")


class JointRange(Description):
    """Range of one joint angle, in degrees, ``min_deg <= max_deg``."""

    min_deg: float
    max_deg: float

    @pydantic.model_validator(mode="after")
    def _ordered(self) -> JointRange:
        if self.min_deg > self.max_deg:
            raise ValueError(f"min_deg ({self.min_deg}) is above max_deg ({self.max_deg})")
        return self

    @property
    def min_rad(self) -> float:
        return math.radians(self.min_deg)

    @property
    def max_rad(self) -> float:
        return math.radians(self.max_deg)


class Interval(Description):
    """A closed interval ``[low, high]`` with ``low < high`` (units given by the owner field)."""

    low: float
    high: float

    @pydantic.model_validator(mode="after")
    def _ordered(self) -> Interval:
        if not self.low < self.high:
            raise ValueError(f"low ({self.low}) must be below high ({self.high})")
        return self


class PalmDescription(Description):
    """The palm vector and the fixed wrist posture (section III.4, figure 12).

    ``dorsal_wrist_angle_deg`` is the fixed angle between the palm vector and the forearm on
    the dorsal side; ``None`` takes the reference file's 150 deg (section III.4). It places the
    forearm in the hand frame (for the figures); the maps do not depend on it, because the
    wrist marker, the origin of opposition space, is fixed in the hand frame.
    """

    palm_vector_mm: float = PositiveMm
    palm_width_mm: float = PositiveMm
    dorsal_wrist_angle_deg: float | None = Field(default=None, gt=90.0, le=180.0)


class ThumbDescription(Description):
    """The thumb from its CM joint: metacarpal, proximal and distal phalanx (CM, MP, IP joints).

    ``cm_joint_mm`` is the CM joint in the hand frame. ``cm`` is the angle of the metacarpal
    from the palm vector (towards the palmar side); ``mp`` and ``ip`` are flexions, which turn
    the thumb back towards the palm vector (clockwise in the hand frame). The IP joint is
    coupled to the MP joint, ``ip = ip_per_mp * mp`` [Kapandji 1982, section V.8], so the
    thumb has two counted dofs (CM and MP) for the two VF1 coordinates (angle, length).
    ``pad_normal_offset_deg`` turns the pad normal from the perpendicular of the distal
    phalanx (the thumb pad faces partly across the grasping plane; section V.8 "estimated the
    direction of the thumb and index finger pads").
    """

    cm_joint_mm: tuple[float, float]
    metacarpal_mm: float = PositiveMm
    proximal_mm: float = PositiveMm
    distal_mm: float = PositiveMm
    cm: JointRange
    mp: JointRange
    ip: JointRange
    ip_per_mp: float = Field(ge=0.0, le=3.0)
    pad_normal_offset_deg: float = Field(default=0.0, ge=-180.0, le=180.0)


class IndexDescription(Description):
    """The index from its MP joint: proximal, middle and distal phalanx (MP, PIP, DIP joints).

    Flexion turns the finger towards the palmar side (counter-clockwise in the hand frame).
    The DIP joint is coupled to the PIP joint, ``dip = dip_per_pip * pip`` (Fischer 1969, the
    retinacular coupling of section III.4), so the index has two counted dofs (MP and PIP).
    """

    proximal_mm: float = PositiveMm
    middle_mm: float = PositiveMm
    distal_mm: float = PositiveMm
    mp: JointRange
    pip: JointRange
    dip: JointRange
    dip_per_pip: float = Field(ge=0.0, le=3.0)
    pad_normal_offset_deg: float = Field(default=0.0, ge=-180.0, le=180.0)


class VFSpace(Description):
    """The box ANGLES_VFi x LENGTHS_VFi that is discretised for the pad-normal map O_i."""

    angle_rad: Interval
    length_mm: Interval


class PadSpaceDescription(Description):
    """Boxes of the two VF spaces (section V.2; discretised 20 x 20 in section V.8)."""

    vf1: VFSpace
    vf2: VFSpace


class SolutionMapSettings(Description):
    """The wrist-placement grid and the alignment tolerance of the solution maps (section V.8).

    ``r_mm`` and ``phi_rad`` bound the grid of wrist placements (distance r from the centre of
    the opposition vector, angle phi between approach vector and opposition vector).
    ``epsilon_rad`` is the default alignment tolerance of the pad normals (the cone of
    friction of section III.4, footnote 2).
    """

    r_mm: Interval
    phi_rad: Interval
    epsilon_rad: float = Field(gt=0.0, le=math.pi)


class FingerWidths(Description):
    """Breadth of each finger (mm), used by the planner to fit fingers on a surface."""

    index_mm: float = PositiveMm
    middle_mm: float = PositiveMm
    ring_mm: float = PositiveMm
    little_mm: float = PositiveMm

    def by_digit(self) -> dict[int, float]:
        """Widths keyed by digit number (2 index ... 5 little), in mm."""
        return {2: self.index_mm, 3: self.middle_mm, 4: self.ring_mm, 5: self.little_mm}


class HandModel(Description):
    """A hand file: thumb and index kinematics, VF space boxes, map settings, finger widths."""

    name: str
    description: str = ""
    palm: PalmDescription
    thumb: ThumbDescription
    index: IndexDescription
    pad_space: PadSpaceDescription
    solution_maps: SolutionMapSettings
    finger_widths: FingerWidths


def load_hand(path: str | Path = DEFAULT_HAND_PATH) -> HandModel:
    """Read and validate a hand file.

    Raises
    ------
    cortexmodel.errors.ValidationError
        On a missing file, bad YAML or any invalid field; the message names the file and field.
    """
    path = Path(path)
    return load_yaml_model(HandModel, path, obj=f"hand {path.stem}")
