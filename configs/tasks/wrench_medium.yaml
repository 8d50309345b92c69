# Figure 9b (section III.4): turn a nut with a medium wrench, power and control.
name: wrench_medium
worked_example: wrench_medium
figure: 9b
description: turn a nut with a medium wrench, power and control
surfaces:
  - {name: handle near side, length_mm: 110, radius_of_curvature_mm: 8}
  - {name: handle far side, length_mm: 110, radius_of_curvature_mm: 8}
opposition_vectors:
  - {name: across handle, between: [handle near side, handle far side], magnitude_mm: 16, orientation_rad: 1.57}
phases:
  - name: use
    functional_dofs:
      - {about: across handle, direction: rotation about the long axis, range: 360 deg, resolution: coarse}
    anticipated_forces: {weight_n: 3.0, torque_nm: 2.0, task_force_n: 0}
