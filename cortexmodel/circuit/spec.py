"""Typed descriptions of cortical and subcortical areas and their connections (chapter VI).

An area file (``areas/<id>.yaml``) is plain data: who the area is, what it does in the
coordinated control program (figure 40), which signals it emits and receives, its default
parameters (with units in their names), the deficit its lesion is known to produce, and its
outgoing connections as drawn in figures 36, 37 and 39.
"""

from __future__ import annotations

import re
from typing import Literal, get_args

import pydantic

from cortexmodel.config import Description

#: Schemas of the coordinated control program that areas contribute to (figures 11, 27, 40).
Schema = Literal[
    "Visual Location",
    "Visual Size",
    "Visual Orientation",
    "Approach Vector Selector",
    "Orient Trunk",
    "Move Arm",
    "Orient Wrist",
    "Preshape",
    "Enclose",
]
SCHEMAS: tuple[str, ...] = get_args(Schema)

#: Systems, used to group areas in the diagram (figure 37 layout) and in listings.
System = Literal[
    "parietal",
    "frontal",
    "motor",
    "somatosensory",
    "visual",
    "thalamus",
    "basal ganglia",
    "brainstem",
    "cerebellum",
    "spinal",
    "periphery",
]
SYSTEMS: tuple[str, ...] = get_args(System)

#: Unit suffixes a parameter name must end with. Dimensionless numbers say so (gain, ratio, ...).
UNIT_SUFFIXES = (
    "_s",
    "_ms",
    "_tau",
    "_hz",
    "_mm",
    "_rad",
    "_deg",
    "_n",
    "_g",
    "_gain",
    "_ratio",
    "_fraction",
    "_count",
)

_ID = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
_SIGNAL = re.compile(r"^[a-z][a-z0-9_]*$")
_SECTION = re.compile(r"^VI(\.\d+){0,2}$")


class Connection(Description):
    """One outgoing projection of an area.

    Attributes
    ----------
    target
        Id of the receiving area.
    strength
        ``dense`` or ``light`` ("lighter lines indicate fewer projections", figures 36, 37, 39).
    reciprocal
        Whether the target projects back (the reverse connection must then be listed too).
    citations
        Legend codes of figures 36, 37 and 39 (e.g. ``JP70``), keys of ``areas/citations.yaml``.
    section
        The section of chapter VI whose text states the connection (``VI.4``).
    status
        ``established``; ``unconfirmed`` (stated but "yet to be confirmed"); or ``predicted``
        (a connection the text predicts from the model but that "has yet to be found").
    tract
        Named pathway, where the text names one (``corticospinal``, ``rubrospinal``...).
    gain
        Dimensionless weight of the projection in simulations; by default 1.0 for dense and
        0.5 for light connections.
    """

    target: str
    strength: Literal["dense", "light"]
    reciprocal: bool
    citations: tuple[str, ...]
    section: str
    status: Literal["established", "unconfirmed", "predicted"] = "established"
    tract: str | None = None
    note: str | None = None
    gain: float | None = pydantic.Field(default=None, ge=0.0)

    @pydantic.field_validator("section")
    @classmethod
    def _section_of_chapter_vi(cls, value: str) -> str:
        if not _SECTION.match(value):
            raise ValueError(
                f"section must name a section of chapter VI such as 'VI.4', got {value!r}"
            )
        return value

    @property
    def effective_gain(self) -> float:
        """The gain used in simulations (explicit, or 1.0 dense / 0.5 light)."""
        if self.gain is not None:
            return self.gain
        return 1.0 if self.strength == "dense" else 0.5


class Signals(Description):
    """Named signals an area emits and receives (snake_case names)."""

    emits: tuple[str, ...] = ()
    receives: tuple[str, ...] = ()

    @pydantic.field_validator("emits", "receives")
    @classmethod
    def _snake_case(cls, values: tuple[str, ...]) -> tuple[str, ...]:
        for value in values:
            if not _SIGNAL.match(value):
                raise ValueError(f"signal names are snake_case, got {value!r}")
        return values


class Lesion(Description):
    """What a lesion of the area is known (or predicted) to do.

    ``literature`` lists keys of the reference file's ``lesion_literature``; ``prediction`` is
    true when chapter VI cites no ablation and the deficit is the model's prediction.
    """

    deficit: str
    literature: tuple[str, ...] = ()
    prediction: bool = False


class Behaviour(Description):
    """Which Python implementation simulates the area (chapter VI section 8, figure 40).

    ``kind`` names a module kind registered in :mod:`cortexmodel.modules`; the registry, not
    this description, decides which kinds exist, so an unknown kind is reported when a
    simulation is built from the circuit.
    """

    kind: str = "relay"

    @pydantic.field_validator("kind")
    @classmethod
    def _kind_name(cls, value: str) -> str:
        if not _SIGNAL.match(value):
            raise ValueError(f"behaviour kinds are snake_case names, got {value!r}")
        return value


class AreaSpec(Description):
    """One node of the circuit: a cortical area, a subcortical nucleus or a sensory source."""

    id: str
    name: str
    label: str | None = pydantic.Field(default=None, max_length=16)
    brodmann: str | None
    kind: Literal["cortical", "subcortical", "sensory"]
    system: System
    aliases: tuple[str, ...] = ()
    schemas: tuple[Schema, ...] = ()
    role: str = pydantic.Field(min_length=20)
    signals: Signals
    parameters: dict[str, float]
    lesion: Lesion
    behaviour: Behaviour = Behaviour()
    connections: tuple[Connection, ...] = ()

    @property
    def display_label(self) -> str:
        """Short label for diagrams (``label``, or the id)."""
        return self.label or self.id

    @pydantic.field_validator("id")
    @classmethod
    def _identifier(cls, value: str) -> str:
        if not _ID.match(value):
            raise ValueError(f"id must be an identifier (letters, digits, _), got {value!r}")
        return value

    @pydantic.field_validator("brodmann", mode="before")
    @classmethod
    def _brodmann_as_text(cls, value: object) -> object:
        return (
            str(value) if isinstance(value, int | float) and not isinstance(value, bool) else value
        )

    @pydantic.field_validator("role")
    @classmethod
    def _role_cites_section(cls, value: str) -> str:
        if not re.search(r"\bVI(\.\d+)*\b|chapter VI", value):
            raise ValueError(
                "role must cite the section of chapter VI it comes from, e.g. '(section VI.4)'"
            )
        return value

    @pydantic.field_validator("parameters", mode="before")
    @classmethod
    def _parameters_have_units(cls, value: object) -> object:
        if isinstance(value, dict):
            for name, number in value.items():
                if not isinstance(name, str) or not name.endswith(UNIT_SUFFIXES):
                    raise ValueError(
                        f"parameter {name!r} has no unit in its name; end it with one of "
                        + ", ".join(UNIT_SUFFIXES)
                    )
                if isinstance(number, bool) or not isinstance(number, int | float):
                    raise ValueError(f"parameter {name!r} must be a number, got {number!r}")
        return value
