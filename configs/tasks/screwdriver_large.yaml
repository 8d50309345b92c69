# Figure 8c (section III.4): turn a large screw with a large screwdriver, strength and no fine control.
name: screwdriver_large
worked_example: screwdriver_large
figure: 8c
description: turn a large screw with a large screwdriver, strength and no fine control
surfaces:
  - {name: handle near side, length_mm: 130, radius_of_curvature_mm: 20}
  - {name: handle far side, length_mm: 130, radius_of_curvature_mm: 20}
opposition_vectors:
  - {name: across handle, between: [handle near side, handle far side], magnitude_mm: 40, orientation_rad: 1.57}
phases:
  - name: use

    anticipated_forces: {weight_n: 3.0, torque_nm: 3.0, task_force_n: 20.0}
