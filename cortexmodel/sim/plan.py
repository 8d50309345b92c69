"""Build step of a trial: the condition's scene, the selector's choice and the grasp geometry.

Nothing here depends on the circuit: the plan is what the perceptual schemas and the
Approach Vector Selector would compute for an intact brain, and the circuit's dynamics then
decide whether (and how well) the areas carry it out. Plans are cached per condition and
parameter set, so the 160 trials of the experiment run the selector and the roll search once
per condition (section V.8: the selector "converges" once per object).

Geometry (docs/trial.md): the wrist goes to ``W_d = c + r_d (cos phi_d v + sin phi_d a)`` in
the object-centred frame (V, A) of :func:`cortexmodel.body.object_frame`; the frame's turn
about V (which the selector's (r, phi) leave free) is the least-discomfort one, on a grid,
for which the arm reaches W_d with the hand axes that put the pads on the dowel's ends.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from cortexmodel import body as bd
from cortexmodel.analysis.conditions import Condition, parse_condition
from cortexmodel.body.ik import discomfort
from cortexmodel.errors import CortexmodelError, ValidationError
from cortexmodel.hand import HandModel, load_hand
from cortexmodel.hand.solution_maps import compute_solution_maps
from cortexmodel.schemas.grasp_plan import (
    GraspSolution,
    VFConfig,
    enclose_target,
    preshape_target,
    solve_desired_vf,
    synergy_open_vf,
    touching_vf,
)
from cortexmodel.selector import SelectionResult, select_approach_vector
from cortexmodel.sim.params import TrialParams

_ROLL_GRID_RAD = np.linspace(-np.pi, np.pi, 145, endpoint=False)


def as_condition(condition: Condition | str | bd.WaterlooCondition) -> Condition:
    """A condition key (``R-4-45-MS``), an analysis Condition or a body WaterlooCondition."""
    if isinstance(condition, Condition):
        return condition
    if isinstance(condition, bd.WaterlooCondition):
        return parse_condition(condition.label)
    if isinstance(condition, str):
        return parse_condition(condition)
    raise ValidationError(f"not a condition: {condition!r}", field="condition")


def body_condition(condition: Condition) -> bd.WaterlooCondition:
    return bd.WaterlooCondition(
        object_position=condition.end, orientation_deg=condition.orientation_deg,
        dowel_length_mm=condition.dowel_length_mm, start_position=condition.start,
        start_posture=condition.posture)


@lru_cache(maxsize=1)
def default_hand() -> HandModel:
    return load_hand()


@lru_cache(maxsize=1)
def default_body_description() -> bd.BodyDescription:
    return bd.load_body()


@lru_cache(maxsize=8)
def cached_selection(hand: HandModel, object_mm: float) -> SelectionResult:
    """The Approach Vector Selector on the solution maps of |V| = ``object_mm`` (cached)."""
    maps = compute_solution_maps(hand, object_mm=object_mm)
    res = select_approach_vector(maps.I_T, maps.I_F, maps.r_mm, maps.phi_rad)
    if not res.converged or res.r_mm is None:
        raise CortexmodelError(f"the Approach Vector Selector did not converge for a "
                               f"{object_mm:g} mm opposition vector")
    return res


@dataclass(frozen=True)
class TrialPlan:
    """Everything the schemas need for one condition (table frame, mm and rad)."""

    condition: Condition
    scene: bd.Scene
    body: bd.Body
    hand: HandModel
    selection: SelectionResult
    grasp: GraspSolution
    frame: bd.ObjectFrame
    desired_vf: VFConfig
    preshape_vf: VFConfig
    enclose_vf: VFConfig
    start_vf: VFConfig
    start_wrist_mm: np.ndarray
    start_axes: np.ndarray
    start_swivel_rad: float
    final_wrist_mm: np.ndarray
    final_axes: np.ndarray
    final_swivel_rad: float
    fast_wrist_mm: np.ndarray
    slow_wrist_mm: np.ndarray
    whole_hand_vf: VFConfig
    synergy_open_vf: VFConfig
    synergy_closed_vf: VFConfig

    @property
    def r_d_mm(self) -> float:
        return float(self.selection.r_mm)

    @property
    def phi_d_rad(self) -> float:
        return float(self.selection.phi_rad)


def _vf_state(vf: VFConfig) -> bd.VirtualFingerState:
    return bd.VirtualFingerState(*vf.as_array())


def _final_pose(scene, vfhand, arm, grasp_state, r, phi):
    best = None
    for roll in _ROLL_GRID_RAD:
        frame = bd.object_frame(scene, roll_rad=float(roll))
        wrist, _ = bd.wrist_from_placement(frame, r, phi)
        axes = bd.fit_hand_axes(wrist, vfhand, grasp_state, scene.thumb_end_mm,
                                scene.index_end_mm)
        try:
            sol = bd.inverse_kinematics(arm, wrist, axes, n_swivel=180)
        except bd.UnreachableError:
            continue
        cost = float(discomfort(arm, sol.angles.as_array()))
        if best is None or cost < best[0]:
            best = (cost, frame, wrist, axes, float(sol.swivel_rad))
    return best


@lru_cache(maxsize=128)
def _build_plan(key: str, params: TrialParams) -> TrialPlan:
    cond = parse_condition(key)
    hand = default_hand()
    desc = default_body_description()
    vfhand = bd.VirtualFingerHand(palm_mm=hand.palm.palm_vector_mm)  # one palm for both
    body = bd.build_body(desc, hand=vfhand)
    scene = bd.build_scene(body_condition(cond), desc)
    length = float(cond.dowel_length_mm)
    sel = cached_selection(hand, length)
    grasp = solve_desired_vf(hand, sel.r_mm, sel.phi_rad, length)
    d = grasp.desired
    best = _final_pose(scene, vfhand, body.arm, _vf_state(d), sel.r_mm, sel.phi_rad)
    if best is None:
        raise CortexmodelError(f"{key}: the arm cannot put the wrist at the selected placement "
                               f"r = {sel.r_mm:g} mm, phi = {sel.phi_rad:g} rad")
    _, frame, wrist_d, axes_d, swivel_d = best
    relaxed = VFConfig.from_array(bd.reference_vf_state(body_condition(cond), "initial")
                                  .as_array())
    start_vf = relaxed if cond.posture == "relaxed" else touching_vf(hand, relaxed)
    start = bd.start_pose(scene, body, _vf_state(start_vf))
    sol0 = bd.inverse_kinematics(body.arm, start.wrist_mm, start.hand_axes, n_swivel=360)
    fast, _ = bd.wrist_from_placement(frame, sel.r_mm + params.delta1_r_mm,
                                      sel.phi_rad + params.delta1_phi_rad)
    slow, _ = bd.wrist_from_placement(frame, sel.r_mm - params.delta2_r_mm,
                                      sel.phi_rad - params.delta2_phi_rad)
    # the object seen from the last 30 % of the straight Move_fast path, hand axes final
    path = fast + np.linspace(0.0, 0.3, 13)[:, None] * (start.wrist_mm - fast)
    seen = (scene.dowel_centre_mm - path) @ axes_d
    preshape = preshape_target(hand, grasp, length_mm=length,
                               clearance_mm=params.preshape_clearance_mm,
                               approach_centres_mm=seen[:, :2],
                               radius_mm=scene.dowel_diameter_mm / 2)
    closed = touching_vf(hand, relaxed)
    return TrialPlan(
        condition=cond, scene=scene, body=body, hand=hand, selection=sel, grasp=grasp,
        frame=frame, desired_vf=d, preshape_vf=preshape,
        enclose_vf=enclose_target(hand, grasp, length, params.delta2_r_mm), start_vf=start_vf,
        start_wrist_mm=start.wrist_mm, start_axes=start.hand_axes,
        start_swivel_rad=float(sol0.swivel_rad), final_wrist_mm=wrist_d, final_axes=axes_d,
        final_swivel_rad=swivel_d, fast_wrist_mm=fast, slow_wrist_mm=slow,
        whole_hand_vf=closed,
        synergy_open_vf=synergy_open_vf(hand, closed, params.synergy_open_aperture_mm),
        synergy_closed_vf=enclose_target(hand, grasp, length, length / 2))


def build_plan(condition, params: TrialParams) -> TrialPlan:
    """The (cached) plan of a condition; see the module docstring."""
    return _build_plan(as_condition(condition).key, params)
