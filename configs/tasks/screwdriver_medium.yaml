# Figure 8b (section III.4): turn a screw with a medium screwdriver, power and some control; the handle is longer than the hand is wide.
name: screwdriver_medium
worked_example: screwdriver_medium
figure: 8b
description: turn a screw with a medium screwdriver, power and some control; the handle is longer than the hand is wide
surfaces:
  - {name: handle near side, length_mm: 100, radius_of_curvature_mm: 14}
  - {name: handle far side, length_mm: 100, radius_of_curvature_mm: 14}
opposition_vectors:
  - {name: across handle, between: [handle near side, handle far side], magnitude_mm: 28, orientation_rad: 1.57}
phases:
  - name: use
    functional_dofs:
      - {about: across handle, direction: rotation about the long axis, range: 360 deg, resolution: coarse}
    anticipated_forces: {weight_n: 1.0, torque_nm: 1.0, task_force_n: 5.0}
