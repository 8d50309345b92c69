"""The Circuit: the areas of chapter VI as an immutable description over a networkx graph.

A Circuit is plain data. It holds the validated area specs, the citation table and the lesions
applied to it; :meth:`Circuit.graph` builds a fresh :class:`networkx.DiGraph` on each call, so
nothing a caller does to the graph reaches the circuit. Lesions (see
:mod:`cortexmodel.circuit.lesions`) return new circuits.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import Any

import networkx as nx

from cortexmodel.circuit.spec import SCHEMAS, AreaSpec, Connection
from cortexmodel.errors import ValidationError


def _norm(name: str) -> str:
    return re.sub(r"[\s_\-]+", "", name).lower()


@dataclass(frozen=True)
class Circuit:
    """The connectivity of chapter VI (figures 36, 37, 39), with any lesions applied.

    Attributes
    ----------
    areas
        Area specs, in id order.
    citations
        Legend code -> reference (read-only mapping).
    sources
        Area id -> the file it was read from.
    lesions
        ``(area_id, severity)`` pairs, severity in [0, 1] (1 = complete ablation).
    disconnections
        ``((source, target), severity)`` pairs for cut connections.
    """

    areas: tuple[AreaSpec, ...]
    citations: Mapping[str, Any] = field(default_factory=dict)
    sources: Mapping[str, str] = field(default_factory=dict)
    lesions: tuple[tuple[str, float], ...] = ()
    disconnections: tuple[tuple[tuple[str, str], float], ...] = ()

    @classmethod
    def from_specs(cls, specs, *, citations=None, sources=None) -> Circuit:
        """Build a circuit from already validated specs (see :func:`load_circuit`)."""
        return cls(
            areas=tuple(sorted(specs, key=lambda s: s.id)),
            citations=MappingProxyType(dict(citations or {})),
            sources=MappingProxyType(dict(sources or {})),
        )

    # -- lookup ---------------------------------------------------------------------------
    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(a.id for a in self.areas)

    def area(self, name: str) -> AreaSpec:
        """The area with this id, alias or Brodmann label (``SMA``, ``area 5``, ``5``, ``3a``)."""
        return self._by_id[self.resolve(name)]

    def resolve(self, name: str) -> str:
        """Resolve a user's name for an area to its id; unknown names raise ValidationError."""
        if name in self._by_id:
            return name
        key = _norm(name)
        for spec in self.areas:
            names = [spec.id, *spec.aliases]
            if spec.brodmann and spec.kind == "cortical" and "," not in spec.brodmann:
                names += [spec.brodmann, f"area{spec.brodmann}"]
            if key in {_norm(n) for n in names}:
                return spec.id
        raise ValidationError(
            f"unknown area {name!r}", obj="circuit", field="area", allowed=self.ids
        )

    @property
    def _by_id(self) -> dict[str, AreaSpec]:
        return {a.id: a for a in self.areas}

    def connections(self) -> Iterator[tuple[str, Connection]]:
        """Every connection as ``(source_id, Connection)``."""
        for spec in self.areas:
            for conn in spec.connections:
                yield spec.id, conn

    def schema_areas(self, schema: str) -> tuple[str, ...]:
        """Ids of the areas that contribute to ``schema`` (figure 40)."""
        match = [s for s in SCHEMAS if _norm(s) == _norm(schema)]
        if not match:
            raise ValidationError(
                f"unknown schema {schema!r}", obj="circuit", field="schema", allowed=SCHEMAS
            )
        return tuple(a.id for a in self.areas if match[0] in a.schemas)

    # -- lesion state ---------------------------------------------------------------------
    def severity(self, area_id: str) -> float:
        """Lesion severity of an area (0 = intact, 1 = ablated)."""
        return dict(self.lesions).get(area_id, 0.0)

    def connection_severity(self, source: str, target: str) -> float:
        """Combined severity of a connection: a lesioned source silences its outputs."""
        cut = dict(self.disconnections).get((source, target), 0.0)
        return 1.0 - (1.0 - self.severity(source)) * (1.0 - cut)

    def with_state(self, *, lesions=None, disconnections=None) -> Circuit:
        """A copy with new lesion state (used by :mod:`cortexmodel.circuit.lesions`)."""
        return replace(
            self,
            lesions=self.lesions if lesions is None else tuple(sorted(lesions)),
            disconnections=self.disconnections
            if disconnections is None
            else tuple(sorted(disconnections)),
        )

    @property
    def is_intact(self) -> bool:
        return not any(s > 0 for _, s in self.lesions) and not any(
            s > 0 for _, s in self.disconnections
        )

    # -- graph ----------------------------------------------------------------------------
    def graph(self) -> nx.DiGraph:
        """A new DiGraph: nodes carry the area specs' data, edges the connections'.

        Node attributes: ``name``, ``brodmann``, ``kind``, ``system``, ``schemas`` (tuple),
        ``role``, ``lesion_severity``. Edge attributes: ``strength``, ``reciprocal``,
        ``citations`` (tuple), ``section``, ``status``, ``tract``, ``gain`` (effective gain
        after lesions) and ``lesion_severity``.
        """
        g = nx.DiGraph(name="Iberall 1987 chapter VI", lesioned=not self.is_intact)
        for spec in self.areas:
            g.add_node(
                spec.id,
                name=spec.name,
                brodmann=spec.brodmann,
                kind=spec.kind,
                system=spec.system,
                schemas=tuple(spec.schemas),
                role=spec.role,
                lesion_severity=self.severity(spec.id),
            )
        for source, conn in self.connections():
            sev = self.connection_severity(source, conn.target)
            g.add_edge(
                source,
                conn.target,
                strength=conn.strength,
                reciprocal=conn.reciprocal,
                citations=tuple(conn.citations),
                section=conn.section,
                status=conn.status,
                tract=conn.tract,
                gain=conn.effective_gain * (1.0 - sev),
                lesion_severity=sev,
            )
        return g

    def __len__(self) -> int:
        return len(self.areas)

    def __repr__(self) -> str:
        n_edges = sum(len(a.connections) for a in self.areas)
        state = "intact" if self.is_intact else f"lesions={dict(self.lesions)}"
        return f"Circuit({len(self.areas)} areas, {n_edges} connections, {state})"
