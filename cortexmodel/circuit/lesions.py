"""Lesions as pure functions of a circuit: each returns a new Circuit, the input is unchanged.

Severities compose multiplicatively on what survives: lesioning an area at 0.5 twice leaves
(1 - 0.5) * (1 - 0.5) = 0.25 of it, i.e. severity 0.75.
"""

from __future__ import annotations

from cortexmodel.circuit.graph import Circuit
from cortexmodel.errors import ValidationError


def _check_severity(severity: float) -> float:
    try:
        value = float(severity)
    except (TypeError, ValueError):
        raise ValidationError(
            f"severity must be a number, got {severity!r}", obj="lesion", field="severity"
        ) from None
    if not 0.0 <= value <= 1.0:
        raise ValidationError(
            f"severity must lie in [0, 1], got {value}", obj="lesion", field="severity"
        )
    return value


def _compose(old: float, new: float) -> float:
    return 1.0 - (1.0 - old) * (1.0 - new)


def lesion(circuit: Circuit, area: str, severity: float = 1.0) -> Circuit:
    """Return a copy of ``circuit`` with ``area`` lesioned (1.0 = complete ablation).

    A lesioned area's outputs are scaled by ``1 - severity``; its connections stay in the
    graph, marked, so that diagrams can grey them out.
    """
    area_id = circuit.resolve(area)
    value = _check_severity(severity)
    state = dict(circuit.lesions)
    state[area_id] = _compose(state.get(area_id, 0.0), value)
    return circuit.with_state(lesions=state.items())


def disconnect(circuit: Circuit, source: str, target: str, severity: float = 1.0) -> Circuit:
    """Return a copy of ``circuit`` with the connection ``source -> target`` cut."""
    s, t = circuit.resolve(source), circuit.resolve(target)
    if not any(src == s and c.target == t for src, c in circuit.connections()):
        raise ValidationError(
            f"there is no connection {s} -> {t}", obj="disconnect", field="target"
        )
    value = _check_severity(severity)
    state = dict(circuit.disconnections)
    state[(s, t)] = _compose(state.get((s, t), 0.0), value)
    return circuit.with_state(disconnections=state.items())
