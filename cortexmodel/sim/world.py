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

from cortexmodel.body import minimum_jerk_profile, quintic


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

    def retarget(self, goal: np.ndarray) -> None:
        """Aim the rest of the program at ``goal`` without a jump: keep tau and move the start
        so that the current position stays (``start' = (x - s goal') / (1 - s)``); the path
        then runs from here to ``goal`` along the remaining minimum-jerk profile."""
        s = float(minimum_jerk_profile(np.array(self.tau))[0])
        x = self.position()
        self.goal = np.array(goal, dtype=float)
        if s < 0.95:
            self.start = (x - s * self.goal) / (1.0 - s)
        else:  # too little of the profile is left: a new short program from here
            self.start, self.tau = x, 0.0
            self.duration_s *= 0.3

    def remaining(self) -> float:
        """Fraction of the path still to go, ``1 - s(tau)`` (s the minimum-jerk profile)."""
        return 1.0 - float(minimum_jerk_profile(np.array(self.tau))[0])

    @property
    def done(self) -> bool:
        return self.tau >= 1.0

    @property
    def started(self) -> bool:
        return self.tau > 0.0


class QuinticProgram(MinJerkProgram):
    """A minimum-jerk program with given end velocities and accelerations (section V.6).

    The path is the quintic of :func:`cortexmodel.body.quintic` from ``(start, v0, a0)`` to
    ``(goal, v1, a1)`` over ``duration_s`` (velocities in mm/s, accelerations in mm/s^2 at
    drive 1); its normalised time advances like :class:`MinJerkProgram`'s. Move_fast ends with
    the velocity that Move_slow starts with, so the transport hands over without stopping.
    """

    def __init__(self, start, goal, duration_s, v0=None, a0=None, v1=None, a1=None) -> None:
        super().__init__(start, goal, duration_s)
        zero = np.zeros_like(self.start)
        self.boundary = tuple(zero if x is None else np.asarray(x, dtype=float)
                              for x in (v0, a0, v1, a1))

    def state(self, tau: float | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Position (mm), velocity (mm/s) and acceleration (mm/s^2) at drive 1."""
        v0, a0, v1, a1 = self.boundary
        t = np.array([(self.tau if tau is None else tau) * self.duration_s])
        pos, vel, acc = quintic(self.start, v0, a0, self.goal, v1, a1, self.duration_s, t)
        return pos[0], vel[0], acc[0]

    def position(self) -> np.ndarray:
        return self.state()[0]


def tail_boundary(distance_mm: float, duration_s: float) -> tuple[float, float]:
    """Speed (mm/s) and acceleration (mm/s^2) that start a tail of ``distance_mm`` over
    ``duration_s`` which decelerates monotonically to rest: the cubic ``v(t) = v0 (1 - t/T)^2``
    (the quintic with these end conditions), ``v0 = 3 d / T``, ``a0 = -2 v0 / T``."""
    v0 = 3.0 * distance_mm / duration_s
    return v0, -2.0 * v0 / duration_s


def lift_bump(tau: float) -> float:
    """Smooth up-and-down profile ``64 tau^3 (1 - tau)^3`` (0 at both ends, 1 at tau = 1/2)."""
    t = min(max(tau, 0.0), 1.0)
    return 64.0 * t**3 * (1.0 - t) ** 3
