# The twin cell (see twin/cell.py for what each field means). Lengths in metres,
# angles in radians except the *_deg fields. base, home_q and look_q were chosen with
# models/choose_cell.py: base y 0.40 and 0.50 miss some top-down TCP points of the
# workspace (+2 cm margin, TCP 0.02..0.25 m up), 0.425..0.475 reach all; 0.45 is the middle.
# look_q puts the colour camera 0.70 m above the table centre looking straight down
# (image right = T +x, image down = T -y); home_q has the tool down, TCP 0.45 m above
# the workspace's back edge.
base:
  xyz: [0.0, 0.45, 0.0]
  yaw_deg: -90.0
table:
  size: [1.20, 1.10, 0.04]
  center_xy: [0.0, 0.15]
  height: 0.75
gripper:
  max_opening_m: 0.110
  min_opening_m: 0.0
  force_n: 20.0
  min_force_n: 3.0
  max_force_n: 40.0
  tcp_offset_m: 0.190
  length_m: 0.205
  # Pads and housing as models/rg2/rg2.urdf draws them (tests/cell/test_models.py checks).
  finger_thickness_m: 0.012
  finger_width_m: 0.020
  housing_along_m: 0.095
  housing_across_m: 0.058
  housing_above_tcp_m: 0.055
  min_approach_clearance_m: 0.006
  pad_friction: 1.0
  # Covers the friction/mass budget (friction 0.3-0.8, mass +-30 %): the 5th percentile
  # of the true hold ratio over the twin's was 0.57 in benchmarks/robustness.py --kinds
  # target, so 1/0.565. At 1.77 no task of paper, extra, physical4 or of the 48 whose
  # tables hold an object between 1.5 and 1.77 changed outcome (docs/results.md).
  hold_margin: 1.77
camera:
  width: 640
  height: 480
  # fx = 320 / tan(34.5 deg), fy = 240 / tan(21 deg): the 69 x 42 deg view the issue
  # states, at 640 x 480 (non-square pixels; see CameraConfig).
  fx: 465.60
  fy: 625.22
  cx: 319.5
  cy: 239.5
  depth_min_m: 0.1
  depth_max_m: 10.0
  clipping_near_m: 0.01
  clipping_far_m: 10.0
  mount_xyz: [-0.075, 0.0, 0.100]
  mount_rpy_deg: [0.0, 0.0, 90.0]
  body_size_m: [0.090, 0.025, 0.025]
home_q: [-0.72710, -2.22923, 1.56818, -0.91041, -1.57156, -0.72811]
look_q: [-0.40387, -1.49484, 0.51534, -0.59187, -1.57032, 1.16626]
velocity_limits: [3.1416, 3.1416, 3.1416, 3.1416, 3.1416, 3.1416]
acceleration_limits: [3.0, 3.0, 3.0, 3.0, 3.0, 3.0]
# Planning jerk bound (UR publishes none) and the UR5e's joint torque limits (N m).
jerk_limits: [100.0, 100.0, 100.0, 100.0, 100.0, 100.0]
torque_limits: [150.0, 150.0, 150.0, 28.0, 28.0, 28.0]
friction: 0.8
# The ChArUco board of `twin calibrate hand-eye` (twin/cell.py BoardConfig): 7 x 5 squares
# of 40 mm with 30 mm markers (a 280 x 200 mm print), lying at T's origin, below the look pose.
calibration_board:
  squares_x: 7
  squares_y: 5
  square_m: 0.040
  marker_m: 0.030
  dictionary: DICT_5X5_100
  center_xy: [0.0, 0.0]
  yaw_deg: 0.0
# Margins of verification (twin/cell.py VerificationConfig), measured, not guessed:
# position_error_m is the 95th percentile of how far moved objects ended from the twin's
# plan with perception 3 mm / 3 deg (+-6 mm in size), hand-eye 2 mm / 0.3 deg
# (benchmarks/robustness.py --kinds target, paper + stacking test + clutter dev: 6.0 mm).
verification:
  position_error_m: 0.006
