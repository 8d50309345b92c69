"""From task requirements to oppositions and virtual-finger mappings (chapter III).

Every decision is one of the rules below; each plan lists the rules it used as ``reasons``.

Needs of a phase (section III.2):

* control: the finest ``resolution`` of its functional dofs ("fine", "coarse"), or "none";
* force: "power" if the anticipated torque exceeds ``PAD_TORQUE_LIMIT_NM`` or the load
  (weight + inertial + task force) exceeds ``PAD_LOAD_LIMIT_N``, else "light". The
  dissertation says only that the force available in pad opposition "is not great" (section
  III.4); the two limits are assumptions of this implementation.

Rules:

* R1 (III.2 place-cylinder, III.3, III.4): light force, fine or no control -> pad opposition.
* R2 (III.3 side opposition "a compromise between flexibility and stability"; fig. 4): light
  force, coarse control -> side opposition.
* R3 (III.4 fig. 9a; table 5 light tool wrap): power with fine control -> pad + palm.
* R4 (III.4 fig. 8b, 9b; table 4 power grasp-b, table 5 adducted thumb wrap): power with
  coarse control -> side + palm ("only coarse resolution of control ... indicates that side
  opposition would be more useful than pad opposition").
* R5 (III.4 fig. 8c, 9c; III.2 shake-cylinder): power with no control -> palm opposition; the
  thumb presses on VF2 ("The thumb helps VF2 press against VF1").
* F1 (III.1 fig. 4): the fingers that can serve VF2 are the consecutive digits from the index
  whose summed widths fit on the VF2 surface (hand file ``finger_widths``); surfaces "longer
  than the hand is wide" (III.4) fit all four.
* F2 (III.4, Hazelton et al. 1975: index 25 %, middle 33.5 %, ring 25 %, little 16.5 %;
  reference ``hand.finger_force_share``): in pad opposition alone VF2 takes the fewest fingers
  whose share of ``PAD_LOAD_LIMIT_N`` covers the load (fine control is best done by the
  low-mass finger system, III.2).
* F3 (III.3, III.4): side opposition alone uses every finger that fits (the thumb presses on
  the sides of the fingers, fig. 4).
* F4 (III.4 fig. 8b, 9a; tables 4, 5): when palm opposition joins pad or side opposition, the
  control opposition takes the index alone; pad opposition uses the index pad, so palm
  opposition gets digits 3-5, while side opposition uses only the side of the index, so palm
  opposition keeps all digits that fit ("using as many fingers as possible in VF2").
* V1 (III.4 fig. 8a): with a task force along the object and the palm not in an opposition,
  the palm is VF3, opposing the task force.
* V2 (III.1 fig. 4; III.3 "Since the mug is grasped off-center from its center of mass, VF3
  applies an opposition to the torque"): with the grasp off the centre of mass, the digits left
  out of VF2 form VF3 (possibly none).
* P1 (III.3 "A task is a composite set of subtasks"): each phase is planned; consecutive phases
  with the same oppositions are merged.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from cortexmodel.errors import CortexmodelError
from cortexmodel.hand.model import FingerWidths
from cortexmodel.opposition.vocabulary import (
    DIGIT_NAMES,
    DIGITS,
    TaskPhase,
    TaskRequirements,
    digit_group,
)
from cortexmodel.paths import load_reference

PAD_LOAD_LIMIT_N = 10.0
"""Load (N) that pad opposition with all four fingers in VF2 is taken to hold (assumption)."""

PAD_TORQUE_LIMIT_NM = 0.2
"""Torque (N m) above which a task needs power, i.e. palm opposition (assumption)."""


def force_shares() -> dict[int, float]:
    """Hazelton et al. (1975) share of each finger in the grip force, from the reference file."""
    share = load_reference()["hand"]["finger_force_share"]
    return {d: float(share[DIGIT_NAMES[d]]) for d in DIGITS}


@dataclass
class PlannedOpposition:
    opposition: str
    vf1: str
    vf2: tuple[int, ...]

    def as_dict(self) -> dict:
        return {"opposition": self.opposition, "vf1": self.vf1, "vf2": [digit_group(self.vf2)]}


@dataclass
class PhasePlan:
    names: list[str]
    oppositions: list[PlannedOpposition]
    vf3: list[str]
    thumb_role: str
    needs: dict
    reasons: list[str] = field(default_factory=list)

    def as_dict(self) -> dict:
        return {"phase": " + ".join(self.names), "needs": self.needs,
                "oppositions": [o.as_dict() for o in self.oppositions], "vf3": self.vf3,
                "thumb": self.thumb_role, "reasons": self.reasons}


@dataclass
class Plan:
    """The plan of a task: oppositions and VF mappings per phase, with the reasons."""

    task: str
    phases: list[PhasePlan]

    def as_dict(self) -> dict:
        first = self.phases[0]
        reasons = []
        for ph in self.phases:
            reasons += [f"[{' + '.join(ph.names)}] {r}" for r in ph.reasons]
        return {"task": self.task,
                "oppositions": [o.as_dict() for o in first.oppositions],
                "vf3": first.vf3,
                "phases": [ph.as_dict() for ph in self.phases],
                "reasons": reasons}


def _needs(phase: TaskPhase) -> tuple[str, str, float]:
    res = {d.resolution for d in phase.functional_dofs}
    control = "fine" if "fine" in res else ("coarse" if "coarse" in res else "none")
    f = phase.anticipated_forces
    load = f.weight_n + f.inertial_n + f.task_force_n
    force = "power" if (f.torque_nm > PAD_TORQUE_LIMIT_NM or load > PAD_LOAD_LIMIT_N) else "light"
    return control, force, load


def _fitting_digits(length_mm: float, widths: FingerWidths) -> tuple[int, ...]:
    w = widths.by_digit()
    out, total = [], 0.0
    for d in DIGITS:
        total += w[d]
        if total > length_mm + 1e-9:
            break
        out.append(d)
    return tuple(out)


def _plan_phase(task: TaskRequirements, phase: TaskPhase, widths: FingerWidths) -> PhasePlan:
    control, force, load = _needs(phase)
    f = phase.anticipated_forces
    reasons = [f"needs: control {control}, force {force} (load {load:g} N, torque "
               f"{f.torque_nm:g} N m; limits {PAD_LOAD_LIMIT_N:g} N, {PAD_TORQUE_LIMIT_NM:g} N m)"]
    if force == "light":
        kinds = ["pad"] if control != "coarse" else ["side"]
        reasons.append("R1: light force with fine or no control -> pad opposition" if
                       kinds == ["pad"] else "R2: light force, coarse control -> side opposition")
    elif control == "fine":
        kinds = ["pad", "palm"]
        reasons.append("R3: power with fine control -> pad opposition and palm opposition")
    elif control == "coarse":
        kinds = ["side", "palm"]
        reasons.append("R4: power with coarse control -> side opposition and palm opposition")
    else:
        kinds = ["palm"]
        reasons.append("R5: power without control -> palm opposition; thumb presses on VF2")
    blocked = [k for k in kinds if k not in task.allowed_oppositions]
    if blocked:
        raise CortexmodelError(
            f"task {task.name}: phase {phase.name!r} needs {' + '.join(kinds)} opposition, but "
            f"allowed_oppositions is {', '.join(task.allowed_oppositions)}")

    vf2_surface = task.surface(task.opposition_vectors[0].between[1])
    fit = _fitting_digits(vf2_surface.length_mm, widths)
    if not fit:
        raise CortexmodelError(
            f"task {task.name}: not even the index fits on surface {vf2_surface.name!r} "
            f"({vf2_surface.length_mm:g} mm)")
    reasons.append(f"F1: digits {digit_group(fit)} fit on {vf2_surface.name!r} "
                   f"({vf2_surface.length_mm:g} mm)")
    opps: list[PlannedOpposition] = []
    if kinds == ["pad"]:
        shares, total, vf2 = force_shares(), 0.0, []
        for d in fit:
            vf2.append(d)
            total += shares[d]
            if total * PAD_LOAD_LIMIT_N >= load:
                break
        opps.append(PlannedOpposition("pad", "thumb", tuple(vf2)))
        reasons.append(f"F2: VF2 = {digit_group(vf2)}, force share {100 * total:.1f} % of "
                       f"{PAD_LOAD_LIMIT_N:g} N covers the load {load:g} N (Hazelton et al. 1975)")
    elif kinds == ["side"]:
        opps.append(PlannedOpposition("side", "thumb", fit))
        reasons.append("F3: side opposition alone, VF2 = every finger that fits, "
                       f"{digit_group(fit)}")
    elif kinds == ["palm"]:
        opps.append(PlannedOpposition("palm", "palm", fit))
        reasons.append(f"F1: palm opposition, VF2 = as many fingers as fit, {digit_group(fit)}")
    else:
        control_kind = kinds[0]
        opps.append(PlannedOpposition(control_kind, "thumb", (2,)))
        palm_digits = tuple(d for d in fit if d != 2) if control_kind == "pad" else fit
        if not palm_digits:
            raise CortexmodelError(f"task {task.name}: no finger left for palm opposition")
        opps.append(PlannedOpposition("palm", "palm", palm_digits))
        reasons.append(f"F4: {control_kind} opposition takes the index; palm opposition gets "
                       f"{digit_group(palm_digits)}")

    used = {d for o in opps for d in o.vf2}
    palm_used = any(o.vf1 == "palm" for o in opps)
    vf3: list[str] = []
    if f.task_force_n > 0 and not palm_used:
        vf3 = ["palm"]
        reasons.append(f"V1: task force {f.task_force_n:g} N and the palm is free -> VF3 = palm")
    elif f.off_centre:
        left = [d for d in DIGITS if d not in used]
        vf3 = [digit_group(left)] if left else []
        reasons.append("V2: grasped off the centre of mass -> VF3 = the digits left out of VF2 "
                       f"({digit_group(left) if left else 'none'})")
    thumb = "VF1" if any(o.vf1 == "thumb" for o in opps) else "presses on VF2"
    needs = {"control": control, "force": force, "load_n": load, "torque_nm": f.torque_nm}
    return PhasePlan([phase.name], opps, vf3, thumb, needs, reasons)


def plan(task: TaskRequirements, widths: FingerWidths) -> Plan:
    """Plan every phase of ``task`` (rules in the module docstring)."""
    merged: list[PhasePlan] = []
    for phase in task.phases:
        ph = _plan_phase(task, phase, widths)
        sig = [o.as_dict() for o in ph.oppositions]
        if merged and [o.as_dict() for o in merged[-1].oppositions] == sig \
                and merged[-1].vf3 == ph.vf3:
            merged[-1].names += ph.names
            merged[-1].reasons.append(f"P1: phase {phase.name!r} keeps the same oppositions")
            continue
        if merged:
            ph.reasons.insert(0, f"P1: the oppositions change at phase {phase.name!r}")
        merged.append(ph)
    return Plan(task.name, merged)
