# Figure 5d-f (section III.2): grasp the same cylinder, lift it, then shake it vigorously
# along its long axis. The lift needs only the weight; shaking adds large inertial forces.
name: shake_cylinder
worked_example: shake_cylinder
figure: 5d-f
description: lift a cylinder and shake it vigorously along its long axis
surfaces:
  - {name: near side, length_mm: 100, radius_of_curvature_mm: 35}
  - {name: far side, length_mm: 100, radius_of_curvature_mm: 35}
opposition_vectors:
  - {name: across, between: [near side, far side], magnitude_mm: 70, orientation_rad: 1.57}
phases:
  - name: lift
    anticipated_forces: {weight_n: 4.0}
  - name: shake
    anticipated_forces: {weight_n: 4.0, inertial_n: 40.0}
