# Figure 9c (section III.4): turn a large nut with a large wrench, power.
name: wrench_large
worked_example: wrench_large
figure: 9c
description: turn a large nut with a large wrench, power
surfaces:
  - {name: handle near side, length_mm: 160, radius_of_curvature_mm: 12}
  - {name: handle far side, length_mm: 160, radius_of_curvature_mm: 12}
opposition_vectors:
  - {name: across handle, between: [handle near side, handle far side], magnitude_mm: 24, orientation_rad: 1.57}
phases:
  - name: use

    anticipated_forces: {weight_n: 8.0, torque_nm: 10.0, task_force_n: 0}
