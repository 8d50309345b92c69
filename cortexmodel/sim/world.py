"""What the senses report to the areas each step, and the motor programs of the schemas.

:class:`World` is the interface between the body (the plant, :mod:`cortexmodel.sim.trial`)
and the area modules; modules read it, never write it. :class:`MinJerkProgram` is one motor
schema's ballistic program (section V.3: "the Preshape Schema performs a ballistic movement
from (VF1_c, VF2_c) to (VF1_p, VF2_p)"): a minimum-jerk path from the state at the schema's
onset to its goal, whose normalised time advances at the rate of the motor command that reaches
the spinal cord, ``d tau / dt = drive / T``. With drive 1 it is the minimum-jerk movement of
duration T (:func:`cortexmodel.body.minimum_jerk_profile`); a weaker drive (a partial lesion)
gives a slower movement along the same path.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cortexmodel.body import minimum_jerk_profile


@dataclass
class World:
    """Sensed state of the trial, read by the area modules.

    Attributes
    ----------
    t_s
        Time since the start of the trial (s).
    object_visible
        1 while the dowel is in view.
    kinesthetic_level
        1: muscle and joint afferents report the hand's posture.
    contact_level
        Fraction of the two pads touching the dowel (0, 0.5, 1).
    wrist_error_mm
        Distance of the wrist from the goal of the current Move Arm program (mm).
    orientation_error_rad
        Angle between the grasping plane's normal and the object plane's normal (rad).
    preshaped
        Whether the fingers have reached the preshape VF_p (latched).
    task_done
        Whether the lift is finished (area 7 then withdraws the grasp command).
    selector_converged_tau
        Time constants the Approach Vector Selector takes to converge (from its run).
    """

    t_s: float = 0.0
    object_visible: float = 1.0
    kinesthetic_level: float = 1.0
    contact_level: float = 0.0
    wrist_error_mm: float = float("inf")
    orientation_error_rad: float = float("inf")
    preshaped: bool = False
    task_done: bool = False
    selector_converged_tau: float = 30.0


class MinJerkProgram:
    """A schema's minimum-jerk program from ``start`` to ``goal`` (module docstring)."""

    def __init__(self, start: np.ndarray, goal: np.ndarray, duration_s: float) -> None:
        self.start = np.array(start, dtype=float)
        self.goal = np.array(goal, dtype=float)
        self.duration_s = float(duration_s)
        self.tau = 0.0

    def position(self) -> np.ndarray:
        s = minimum_jerk_profile(np.array(self.tau))[0]
        return self.start + float(s) * (self.goal - self.start)

    def advance(self, drive: float, dt_s: float) -> np.ndarray:
        """Advance by ``drive * dt / T`` and return the displacement of the path."""
        before = self.position()
        self.tau = min(1.0, self.tau + max(drive, 0.0) * dt_s / self.duration_s)
        return self.position() - before

    @property
    def done(self) -> bool:
        return self.tau >= 1.0

    @property
    def started(self) -> bool:
        return self.tau > 0.0


def lift_bump(tau: float) -> float:
    """Smooth up-and-down profile ``64 tau^3 (1 - tau)^3`` (0 at both ends, 1 at tau = 1/2)."""
    t = min(max(tau, 0.0), 1.0)
    return 64.0 * t**3 * (1.0 - t) ** 3
