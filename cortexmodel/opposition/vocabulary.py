"""The vocabulary of chapter III: task requirements, oppositions and virtual fingers.

Plain, immutable data (pydantic :class:`~cortexmodel.config.Description`):

* task requirements, section III.2 and figure 6: opposable surfaces (length, radius of
  curvature, compliance), opposition vectors (magnitude, orientation relative to the approach
  vector), functional dofs about an opposition vector (direction, range, resolution of
  control) and anticipated forces (weight, inertial forces, torques);
* the three oppositions, section III.3 and figure 7, with their functional capabilities;
* virtual fingers VF1, VF2, VF3 and their real-finger mappings (digits 2-5, thumb, palm), in
  the notation of tables 3-5 ("2-5" = digits 2 to 5, "2" = the index alone).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import pydantic
from pydantic import Field

from cortexmodel.config import Description

OppositionName = Literal["pad", "palm", "side"]
OPPOSITIONS: tuple[str, ...] = ("pad", "palm", "side")
VF1Mapping = Literal["thumb", "palm"]
Resolution = Literal["fine", "coarse"]
DIGITS = (2, 3, 4, 5)
DIGIT_NAMES = {2: "index", 3: "middle", 4: "ring", 5: "little"}


@dataclass(frozen=True)
class OppositionCapabilities:
    """Functional description of one opposition (section III.3, figure 7; section III.4)."""

    name: str
    axis: str
    vf1: str
    vf2: str
    force: str
    control: str
    stability: str


CAPABILITIES: dict[str, OppositionCapabilities] = {
    "pad": OppositionCapabilities(
        "pad", "roughly parallel to the palm", "thumb pad", "finger pads",
        force="low (not great; grip force mirrors slip force, Westling and Johansson 1984)",
        control="fine (low-mass finger system; translation and rotation in the fingers)",
        stability="low (translational stability grows with the fingers in VF2)"),
    "palm": OppositionCapabilities(
        "palm", "roughly normal to the palm", "palm (palmar surface)",
        "volar surfaces of the fingers",
        force="high (palmar friction, proximal finger forces, passive torque cancelling)",
        control="none (object fixed in hand coordinates)", stability="high"),
    "side": OppositionCapabilities(
        "side", "transverse to the palm", "thumb pad", "side of the index (or of the fingers)",
        force="medium (extra frictional component of the thumb pad)",
        control="coarse (a compromise between flexibility and stability)", stability="medium"),
}


def digit_group(digits: list[int] | tuple[int, ...]) -> str:
    """Tables 3-5 notation of a contiguous set of digits: ``[2, 3, 4]`` -> ``"2-4"``."""
    ds = sorted(set(digits))
    if not ds:
        return ""
    if ds != list(range(ds[0], ds[-1] + 1)):
        raise ValueError(f"digits {ds} are not contiguous")
    return str(ds[0]) if len(ds) == 1 else f"{ds[0]}-{ds[-1]}"


def parse_digit_group(text: str) -> tuple[int, ...]:
    """Inverse of :func:`digit_group`: ``"2-4"`` -> ``(2, 3, 4)``; raises ValueError."""
    text = str(text).strip()
    lo, _, hi = text.partition("-")
    first, last = int(lo), int(hi or lo)
    if not (2 <= first <= last <= 5):
        raise ValueError(f"{text!r} is not a digit group of digits 2-5 (e.g. 2-5, 2-3, 2)")
    return tuple(range(first, last + 1))


class OpposableSurface(Description):
    """An opposable surface of the object (section III.2)."""

    name: str
    length_mm: float = Field(gt=0.0)
    radius_of_curvature_mm: float | None = Field(default=None, gt=0.0)  # None = flat
    compliance: Literal["rigid", "compliant"] = "rigid"


class OppositionVector(Description):
    """An opposition vector between two opposable surfaces (section III.2).

    ``between`` names the surface for VF1 and the surface for VF2; ``orientation_rad`` is the
    angle of V relative to the approach vector A.
    """

    name: str
    between: tuple[str, str]
    magnitude_mm: float = Field(gt=0.0)
    orientation_rad: float = Field(default=0.0, ge=-3.1416, le=3.1416)


class FunctionalDof(Description):
    """A functional dof about an opposition vector (section III.2)."""

    about: str
    direction: str
    range: str = ""
    resolution: Resolution


class AnticipatedForces(Description):
    """Forces the posture must overcome in a phase (section III.2).

    ``task_force_n`` is a task-related force along the tool (e.g. pushing a screwdriver),
    ``torque_nm`` the torque at the opposition vector (e.g. turning), and ``off_centre`` says
    whether the opposition vectors are off the object's centre of mass, so that its weight
    makes a torque that a third virtual finger can oppose (sections III.2 and III.3).
    """

    weight_n: float = Field(default=0.0, ge=0.0)
    inertial_n: float = Field(default=0.0, ge=0.0)
    torque_nm: float = Field(default=0.0, ge=0.0)
    task_force_n: float = Field(default=0.0, ge=0.0)
    off_centre: bool = False


class TaskPhase(Description):
    """One phase of a task (lift, use, replace; section III.3) with its requirements."""

    name: str
    functional_dofs: tuple[FunctionalDof, ...] = ()
    anticipated_forces: AnticipatedForces = AnticipatedForces()


class TaskRequirements(Description):
    """A task file (``configs/tasks/*.yaml``): the object's features and the task's phases.

    ``allowed_oppositions`` restricts what the hand may use (default: all three).
    """

    name: str
    worked_example: str | None = None
    figure: str | None = None
    description: str = ""
    surfaces: tuple[OpposableSurface, ...] = Field(min_length=1)
    opposition_vectors: tuple[OppositionVector, ...] = Field(min_length=1)
    phases: tuple[TaskPhase, ...] = Field(min_length=1)
    allowed_oppositions: tuple[OppositionName, ...] = ("pad", "palm", "side")

    @pydantic.model_validator(mode="after")
    def _references(self) -> TaskRequirements:
        surfaces = {s.name for s in self.surfaces}
        for k, vec in enumerate(self.opposition_vectors):
            for name in vec.between:
                if name not in surfaces:
                    raise ValueError(
                        f"opposition_vectors[{k}].between names unknown surface {name!r} "
                        f"(surfaces: {', '.join(sorted(surfaces))})")
        vectors = {v.name for v in self.opposition_vectors}
        for p, phase in enumerate(self.phases):
            for d, dof in enumerate(phase.functional_dofs):
                if dof.about not in vectors:
                    raise ValueError(
                        f"phases[{p}].functional_dofs[{d}].about names unknown opposition "
                        f"vector {dof.about!r} (vectors: {', '.join(sorted(vectors))})")
        return self

    def surface(self, name: str) -> OpposableSurface:
        return next(s for s in self.surfaces if s.name == name)
