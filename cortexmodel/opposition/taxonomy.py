"""The classic prehension taxonomies re-read as oppositions (tables 3, 4 and 5, section III.3).

Tables 3-5 of Iberall (1987), section III.3: the classic prehension taxonomies re-read as
oppositions. Transcribed from the dissertation's tables (the OCR of the seed text garbles a
few cells: Schlesinger's lateral pinch reads "2-0, 2-4, 2-3, 2", taken here as the index "2"
as in tables 4 and 5; palmar and tip prehension list their VF2 mappings twice).
vf2 lists the alternative real-finger mappings of VF2 (digits 2 index ... 5 little).

The data are kept in this module (a YAML document) so that they ship with the package.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import yaml

from cortexmodel.errors import CortexmodelError
from cortexmodel.opposition.vocabulary import OPPOSITIONS, parse_digit_group

_TABLES_YAML = """\
- source: Schlesinger 1919
  table: 3
  postures:
    - posture: cylindrical grasp
      oppositions:
        - {opposition: palm, vf1: palm, vf2: [2-5, 2-4, 2-3]}
    - {posture: spherical grasp, oppositions: [{opposition: palm, vf1: palm, vf2: [2-5, 2-4, 2-3]}]}
    - {posture: hook grasp, oppositions: [{opposition: palm, vf1: palm, vf2: [2-5, 2-4, 2-3, "2"]}]}
    - posture: palmar prehension
      oppositions:
        - {opposition: pad, vf1: thumb, vf2: [2-5, 2-4, 2-3, "2"]}
    - posture: tip prehension
      oppositions:
        - {opposition: pad, vf1: thumb, vf2: [2-5, 2-4, 2-3, "2"]}
    - {posture: lateral pinch, oppositions: [{opposition: side, vf1: thumb, vf2: ["2"]}]}
- source: Napier 1956
  table: 4
  postures:
    - {posture: power grasp-a, oppositions: [{opposition: palm, vf1: palm, vf2: [2-5, 2-4, 2-3]}]}
    - posture: power grasp-b
      oppositions:
        - {opposition: palm, vf1: palm, vf2: [2-5, 2-4, 2-3]}
        - {opposition: side, vf1: thumb, vf2: ["2"]}
    - posture: precision grasp
      oppositions:
        - {opposition: pad, vf1: thumb, vf2: [2-5, 2-4, 2-3, "2"]}
    - {posture: hook grasp, oppositions: [{opposition: palm, vf1: palm, vf2: [2-5, 2-4, 2-3, "2"]}]}
- source: Cutkosky and Wright 1986
  table: 5
  postures:
    - {posture: small diameter heavy wrap, oppositions: [{opposition: palm, vf1: palm, vf2: [2-5]}]}
    - {posture: large diameter heavy wrap, oppositions: [{opposition: palm, vf1: palm, vf2: [2-5]}]}
    - {posture: medium wrap, oppositions: [{opposition: palm, vf1: palm, vf2: [2-5]}]}
    - posture: adducted thumb wrap
      oppositions:
        - {opposition: palm, vf1: palm, vf2: [2-5]}
        - {opposition: side, vf1: thumb, vf2: ["2"]}
    - posture: light tool wrap
      oppositions:
        - {opposition: palm, vf1: palm, vf2: [3-5]}
        - {opposition: pad, vf1: thumb, vf2: ["2"]}
    - {posture: disk power, oppositions: [{opposition: palm, vf1: palm, vf2: [2-5]}]}
    - {posture: spherical power, oppositions: [{opposition: palm, vf1: palm, vf2: [2-5]}]}
    - {posture: hook, oppositions: [{opposition: palm, vf1: palm, vf2: [2-5]}]}
    - {posture: 5 finger precision, oppositions: [{opposition: pad, vf1: thumb, vf2: [2-5]}]}
    - {posture: 4 finger precision, oppositions: [{opposition: pad, vf1: thumb, vf2: [2-4]}]}
    - {posture: 3 finger precision, oppositions: [{opposition: pad, vf1: thumb, vf2: [2-3]}]}
    - {posture: 2 finger precision, oppositions: [{opposition: pad, vf1: thumb, vf2: ["2"]}]}
    - {posture: disk precision, oppositions: [{opposition: pad, vf1: thumb, vf2: [2-5]}]}
    - {posture: spherical precision, oppositions: [{opposition: pad, vf1: thumb, vf2: [2-5]}]}
    - {posture: tripod precision, oppositions: [{opposition: pad, vf1: thumb, vf2: [2-3]}]}
    - posture: lateral pinch
      oppositions:
        - {opposition: side, vf1: thumb, vf2: ["2"]}
        - {opposition: palm, vf1: palm, vf2: [2-5]}
"""


@dataclass(frozen=True)
class TaxonomyOpposition:
    """One opposition of a posture: type, VF1 mapping and the alternative VF2 mappings."""

    opposition: str
    vf1: str
    vf2: tuple[str, ...]

    def as_dict(self) -> dict:
        return {"opposition": self.opposition, "vf1": self.vf1, "vf2": list(self.vf2)}


@dataclass(frozen=True)
class TaxonomyPosture:
    """One row of tables 3-5."""

    source: str
    table: int
    posture: str
    oppositions: tuple[TaxonomyOpposition, ...]

    def as_dict(self) -> dict:
        return {"source": self.source, "posture": self.posture,
                "oppositions": [o.as_dict() for o in self.oppositions]}


@lru_cache(maxsize=1)
def taxonomy() -> tuple[TaxonomyPosture, ...]:
    """All postures of tables 3-5, in the tables' order."""
    rows = []
    for table in yaml.safe_load(_TABLES_YAML):
        for row in table["postures"]:
            opps = []
            for o in row["oppositions"]:
                if o["opposition"] not in OPPOSITIONS:  # shipped data: a packaging error
                    raise ValueError(f"taxonomy table {table['table']}, {row['posture']!r}: "
                                     f"unknown opposition {o['opposition']!r}")
                for group in o["vf2"]:
                    parse_digit_group(group)  # validates the notation
                opps.append(TaxonomyOpposition(o["opposition"], o["vf1"],
                                               tuple(str(g) for g in o["vf2"])))
            rows.append(TaxonomyPosture(table["source"], int(table["table"]), row["posture"],
                                        tuple(opps)))
    return tuple(rows)


def sources() -> tuple[str, ...]:
    """Names of the taxonomies (Schlesinger 1919, Napier 1956, Cutkosky and Wright 1986)."""
    return tuple(dict.fromkeys(p.source for p in taxonomy()))


def resolve_source(name: str) -> str:
    """The full source name for ``name`` (case-insensitive; a prefix such as "napier" works)."""
    key = name.strip().lower()
    hits = [s for s in sources() if s.lower() == key] or \
        [s for s in sources() if s.lower().startswith(key)]
    if len(hits) != 1:
        raise CortexmodelError(
            f"unknown taxonomy source {name!r} (allowed: {', '.join(sources())})")
    return hits[0]


def query(source: str | None = None, opposition: str | None = None,
          vf2: str | None = None) -> list[TaxonomyPosture]:
    """Postures filtered by source, by an opposition they use, and by a VF2 mapping they allow.

    Examples
    --------
    >>> [p.posture for p in query("napier", opposition="side")]
    ['power grasp-b']
    """
    if opposition is not None and opposition not in OPPOSITIONS:
        raise CortexmodelError(
            f"unknown opposition {opposition!r} (allowed: {', '.join(OPPOSITIONS)})")
    src = resolve_source(source) if source else None
    out = []
    for p in taxonomy():
        if src and p.source != src:
            continue
        if opposition and all(o.opposition != opposition for o in p.oppositions):
            continue
        if vf2 and all(vf2 not in o.vf2 for o in p.oppositions):
            continue
        out.append(p)
    return out
