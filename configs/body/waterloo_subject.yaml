# The Waterloo subject's right arm at the table (Iberall 1987, chapter IV section 1).
# Table frame: origin on the table's near edge in front of the midline, on the table top;
# x to the subject's right, y away from him, z up. Lengths in mm, angles in rad.
#
# The dissertation gives no anthropometry for its one subject ("a right-handed graduate
# student"), so these are plausible values for an adult man of 1750 mm stature:
# - segment lengths: Drillis & Contini fractions of stature H as tabulated by Winter (2009,
#   Biomechanics and Motor Control of Human Movement, fig. 4.1): upper arm 0.186 H = 326 mm,
#   forearm 0.146 H = 256 mm (elbow centre to the wrist, where the wrist marker sits);
# - palm: wrist marker (distal radius, level with the ulnar head) to the index MP marker =
#   carpal row (~22 mm) + second metacarpal (~68 mm) = 90 mm;
# - shoulder: half the biacromial breadth (400 mm, Pheasant 1996, 50th percentile men) puts
#   the acromion at x = 200 mm and the glenohumeral centre ~20 mm medial to it; sitting
#   shoulder height ~595 mm above a ~450 mm seat, with a ~740 mm table, is ~300 mm above the
#   table top, lowered to 290 mm for the slight forward lean of a seated reach; the centre is
#   120 mm behind the table edge (trunk close to the edge, half the chest depth);
# - joint ranges: Kapandji (1982, The Physiology of the Joints, vol. 1), the source the
#   dissertation itself uses for the hand's ranges (section V.8), rounded inwards; shoulder
#   abduction is kept inside (-pi/2, pi/2), where its Euler angles are regular.
name: waterloo_subject
notes: adult man, 1750 mm stature, seated close to the table edge; see the comments above
shoulder:
  centre_mm: {x_mm: 180.0, y_mm: -120.0, z_mm: 290.0}
  acromion_x_mm: 200.0
segments:
  upper_arm_mm: 326.0
  forearm_mm: 256.0
  palm_mm: 90.0
markers:
  forearm_marker_distance_mm: 80.0     # "proximal to the wrist IRED along the radial bone"
rest:
  wrist_height_mm: 45.0                # forearm resting: wrist thickness ~55 mm, marker dorsolateral
  index_marker_height_mm: 12.0         # nail marker above the table with the finger pad on it
  hand_roll_rad: 0.35                  # a relaxed hand rests ~20 deg onto its ulnar edge
joint_limits_rad:
  shoulder_flexion:   {min_rad: -0.87, max_rad: 2.97}   # 50 deg extension .. 170 deg flexion
  shoulder_abduction: {min_rad: -0.79, max_rad: 1.50}   # 45 deg adduction (in flexion) .. 86 deg
  shoulder_rotation:  {min_rad: -1.40, max_rad: 1.57}   # 80 deg external .. 90 deg internal
  elbow_flexion:      {min_rad: 0.00, max_rad: 2.53}    # full extension .. 145 deg
  forearm_pronation:  {min_rad: -1.57, max_rad: 1.48}   # 90 deg supination .. 85 deg pronation
  wrist_deviation:    {min_rad: -0.70, max_rad: 0.26}   # 40 deg ulnar .. 15 deg radial
  wrist_flexion:      {min_rad: -1.48, max_rad: 1.48}   # 85 deg extension .. 85 deg flexion
