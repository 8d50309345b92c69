# Figure 4d (section III.1): pick up a mug by its handle. The handle opening decides how many
# fingers fit inside it (VF2); the rest stabilise the handle from below (VF3).
name: mug_handle_four_fingers
worked_example: mug_handle_four_fingers
figure: 4d
description: "beer mug: all four fingers fit in the handle"
surfaces:
  - {name: handle top, length_mm: 15, radius_of_curvature_mm: 4}
  - {name: handle opening, length_mm: 90, radius_of_curvature_mm: 4}
  - {name: handle underside, length_mm: 15, radius_of_curvature_mm: 4}
opposition_vectors:
  - {name: through handle, between: [handle top, handle opening], magnitude_mm: 8, orientation_rad: 1.57}
phases:
  - name: lift
    functional_dofs:
      - {about: through handle, direction: translation (carry), range: 300 mm, resolution: coarse}
    anticipated_forces: {weight_n: 3.0, off_centre: true}
