# Figure 8a (section III.4): turn a small screw with a small screwdriver, fine control; the palm pushes the tool.
name: screwdriver_small
worked_example: screwdriver_small
figure: 8a
description: turn a small screw with a small screwdriver, fine control; the palm pushes the tool
surfaces:
  - {name: handle near side, length_mm: 60, radius_of_curvature_mm: 5}
  - {name: handle far side, length_mm: 60, radius_of_curvature_mm: 5}
opposition_vectors:
  - {name: across handle, between: [handle near side, handle far side], magnitude_mm: 10, orientation_rad: 1.57}
phases:
  - name: use
    functional_dofs:
      - {about: across handle, direction: rotation about the long axis, range: 360 deg, resolution: fine}
    anticipated_forces: {weight_n: 0.3, torque_nm: 0.05, task_force_n: 2.0}
