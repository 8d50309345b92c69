# Section III.2, solution 3 (and section III.3): pick up the mug to drink from it. Two
# opposition vectors, one through the top of the handle and one through its distal surface;
# the tilt to the lips changes the weight vector and the off-centre grasp makes a torque.
name: mug_task
worked_example: mug_task
figure: "4"
description: pick up the mug to drink out of it
surfaces:
  - {name: handle top, length_mm: 15, radius_of_curvature_mm: 4}
  - {name: handle opening, length_mm: 45, radius_of_curvature_mm: 4}
  - {name: handle distal surface, length_mm: 45, radius_of_curvature_mm: 4}
opposition_vectors:
  - {name: through handle top, between: [handle top, handle opening], magnitude_mm: 8, orientation_rad: 1.57}
  - {name: through handle side, between: [handle distal surface, handle opening], magnitude_mm: 30, orientation_rad: 0.0}
phases:
  - name: drink
    functional_dofs:
      - {about: through handle top, direction: rotation (tilt to the lips), range: 90 deg, resolution: coarse}
    anticipated_forces: {weight_n: 4.0, torque_nm: 0.4, off_centre: true}
