# Figure 5a-c (section III.2): grasp a medium cylinder, lift it and set it onto a circle on
# which it just fits. Fine control of the placement.
name: place_cylinder
worked_example: place_cylinder
figure: 5a-c
description: lift a cylinder and place it carefully onto a circle
surfaces:
  - {name: near side, length_mm: 100, radius_of_curvature_mm: 35}
  - {name: far side, length_mm: 100, radius_of_curvature_mm: 35}
opposition_vectors:
  - {name: across, between: [near side, far side], magnitude_mm: 70, orientation_rad: 1.57}
phases:
  - name: lift
    anticipated_forces: {weight_n: 4.0}
  - name: place
    functional_dofs:
      - {about: across, direction: translation onto the circle, range: 10 mm, resolution: fine}
      - {about: across, direction: rotation to fit the circle, range: 10 deg, resolution: fine}
    anticipated_forces: {weight_n: 4.0}
