# Figure 9a (section III.4): turn a small nut with a small wrench, fine control and some power.
name: wrench_small
worked_example: wrench_small
figure: 9a
description: turn a small nut with a small wrench, fine control and some power
surfaces:
  - {name: handle near side, length_mm: 80, radius_of_curvature_mm: 5}
  - {name: handle far side, length_mm: 80, radius_of_curvature_mm: 5}
opposition_vectors:
  - {name: across handle, between: [handle near side, handle far side], magnitude_mm: 10, orientation_rad: 1.57}
phases:
  - name: use
    functional_dofs:
      - {about: across handle, direction: rotation about the long axis, range: 360 deg, resolution: fine}
    anticipated_forces: {weight_n: 1.0, torque_nm: 0.5, task_force_n: 0}
