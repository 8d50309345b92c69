"""The body: the subject's arm and hand at the Waterloo table (chapter IV section 1, chapter V).

Plain data (:class:`BodyDescription`, :class:`WaterlooCondition`) is loaded and validated;
kinematics are built from it without changing it. See ``docs/body.md`` for frames and equations.
"""

from cortexmodel.body.arm import Arm, ArmAngles, ArmPose, arm_forward, build_arm, within_limits
from cortexmodel.body.description import JOINT_NAMES, BodyDescription, load_body
from cortexmodel.body.hand import (
    HAND_MARKERS,
    HandModel,
    VirtualFingerHand,
    VirtualFingerState,
    aperture_mm,
    dorsal_wrist_angle_rad,
    measure_virtual_fingers,
)
from cortexmodel.body.ik import (
    IKSolution,
    UnreachableError,
    inverse_kinematics,
    inverse_kinematics_path,
    swivel_of,
)
from cortexmodel.body.kinematics import (
    MARKER_NAMES,
    Body,
    build_body,
    forward_markers,
    markers_array,
)
from cortexmodel.body.poses import (
    WristPose,
    fit_hand_axes,
    grasp_hand_axes,
    reference_vf_state,
    start_pose,
)
from cortexmodel.body.rotations import hand_frame
from cortexmodel.body.scene import (
    ObjectFrame,
    Scene,
    WaterlooCondition,
    build_scene,
    condition_from_label,
    object_frame,
    placement_of_wrist,
    waterloo_conditions,
    wrist_from_placement,
)
from cortexmodel.body.trajectory import (
    ArmTrajectory,
    joint_space_trajectory,
    minimum_jerk,
    minimum_jerk_profile,
    pose_path,
    quintic,
    sample_times,
    task_space_trajectory,
)

__all__ = [
    "HAND_MARKERS",
    "JOINT_NAMES",
    "MARKER_NAMES",
    "Arm",
    "ArmAngles",
    "ArmPose",
    "ArmTrajectory",
    "Body",
    "BodyDescription",
    "HandModel",
    "IKSolution",
    "ObjectFrame",
    "Scene",
    "UnreachableError",
    "VirtualFingerHand",
    "VirtualFingerState",
    "WaterlooCondition",
    "WristPose",
    "aperture_mm",
    "arm_forward",
    "build_arm",
    "build_body",
    "build_scene",
    "condition_from_label",
    "dorsal_wrist_angle_rad",
    "fit_hand_axes",
    "forward_markers",
    "grasp_hand_axes",
    "hand_frame",
    "inverse_kinematics",
    "inverse_kinematics_path",
    "joint_space_trajectory",
    "load_body",
    "markers_array",
    "measure_virtual_fingers",
    "minimum_jerk",
    "minimum_jerk_profile",
    "object_frame",
    "placement_of_wrist",
    "pose_path",
    "quintic",
    "reference_vf_state",
    "sample_times",
    "start_pose",
    "swivel_of",
    "task_space_trajectory",
    "waterloo_conditions",
    "within_limits",
    "wrist_from_placement",
]
