"""The hand: a planar kinematic thumb and index, their pad opposition space and solution maps.

Public API::

    from cortexmodel.hand import HandModel, load_hand, DEFAULT_HAND_PATH
    from cortexmodel.hand.solution_maps import SolutionMaps, compute_solution_maps

See :mod:`cortexmodel.hand.kinematics` for the virtual-finger kinematics (forward and inverse),
:mod:`cortexmodel.hand.pad_space` for O1 and O2 (figures 14 and 29) and
:mod:`cortexmodel.hand.solution_maps` for I_T and I_F (figures 30 and 31).
"""

from cortexmodel.hand.kinematics import (
    VFPose,
    dorsal_wrist_angle_rad,
    index_forward,
    index_inverse,
    thumb_forward,
    thumb_inverse,
    vf1_from_joints,
    vf2_from_joints,
)
from cortexmodel.hand.model import DEFAULT_HAND_PATH, HandModel, load_hand

__all__ = [
    "DEFAULT_HAND_PATH",
    "HandModel",
    "VFPose",
    "dorsal_wrist_angle_rad",
    "index_forward",
    "index_inverse",
    "load_hand",
    "thumb_forward",
    "thumb_inverse",
    "vf1_from_joints",
    "vf2_from_joints",
]
