# The Waterloo subject's thumb and index in the grasping plane (Iberall 1987, sections III.4
# and V.8, figures 12-14 and 29). Hand frame: origin at the wrist marker (origin of opposition
# space), x along the palm vector (wrist -> index MP joint), y towards the palmar side.
# Lengths in mm, joint angles in degrees, VF angles in rad. See docs/hand.md.
#
# Calibration: segment lengths and joint ranges are set so that the VF1 and VF2 workspaces
# contain every mean VF length/angle of tables 10-13 (tests/test_hand_kinematics.py checks it).
# The segments are "marker" segments: VF lengths in chapter IV run to the nail markers, so the
# index chain (140 mm straight) is longer than the bones alone. The pad normals are the
# perpendiculars of the distal phalanges on the flexor side, turned towards the fingertip by
# pad_normal_offset_deg (section V.8: "we estimated the direction of the thumb and index
# finger pads"); these two offsets were chosen (5 deg search) so that the aligned solutions
# include the subject's contact placements of figure 33 (150-160 mm, 1.0-1.1 rad).
name: waterloo_subject
description: >-
  Planar thumb (CM, MP, IP) and index (MP, PIP, DIP) of the Waterloo subject, calibrated to the
  VF ranges of tables 10-13; wrist fixed at the 150 deg dorsal angle of section III.4.
palm:
  palm_vector_mm: 95          # wrist marker to index MP joint
  palm_width_mm: 85           # for the figures only
  dorsal_wrist_angle_deg: null  # null = reference file's 150 deg (section III.4)
thumb:
  cm_joint_mm: [32, 12]       # CM joint (base of the thumb metacarpal) in the hand frame
  metacarpal_mm: 50
  proximal_mm: 36
  distal_mm: 32
  cm: {min_deg: 20, max_deg: 75}    # metacarpal angle from the palm vector
  mp: {min_deg: 0, max_deg: 80}     # flexion [Kapandji 1982 ranges, rounded]
  ip: {min_deg: 0, max_deg: 80}
  ip_per_mp: 1.0                    # IP flexes with MP (thumb coupling)
  pad_normal_offset_deg: 35         # pad normal turned 35 deg towards the thumb tip
index:
  proximal_mm: 56
  middle_mm: 38
  distal_mm: 46
  mp: {min_deg: -30, max_deg: 90}   # -30 = hyperextension
  pip: {min_deg: 0, max_deg: 100}
  dip: {min_deg: 0, max_deg: 70}
  dip_per_pip: 0.67                 # DIP = 2/3 PIP (Fischer 1969; section III.4)
  pad_normal_offset_deg: -50        # pad normal turned 50 deg towards the index tip
pad_space:                          # boxes discretised 20 x 20 (they enclose the workspaces)
  vf1: {angle_rad: {low: -0.3, high: 1.12}, length_mm: {low: 75, high: 153}}
  vf2: {angle_rad: {low: 0.08, high: 3.68}, length_mm: {low: 48, high: 140}}
solution_maps:
  r_mm: {low: 0, high: 200}         # 10 mm cells: 150-160 mm is one cell (figure 33)
  phi_rad: {low: 0, high: 2.0}      # 0.1 rad cells: 1.0-1.1 and 0.6-0.7 rad are cells
  epsilon_rad: 0.3                  # alignment tolerance (cone of friction, III.4 footnote 2)
finger_widths:                      # assumed adult breadths at the PIP joint (not in the text)
  index_mm: 20
  middle_mm: 20
  ring_mm: 18
  little_mm: 16
