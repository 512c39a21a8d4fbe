name: toy_corner
workspace:
  size: [0.7, 0.5]
objects:
- id: yellow_block
  label: block
  shape: box
  size: [0.0606, 0.0606, 0.0599]
  pose: [0.2788, -0.0993, 15.0]
  z: 0.0079
  'on': coaster
  color: [0.95, 0.85, 0.1]
- id: white_block
  label: block
  shape: box
  size: [0.0399, 0.04, 0.0399]
  pose: [-0.2938, -0.0994, 15.16]
  color: [0.95, 0.95, 0.95]
- id: orange_block
  label: block
  shape: box
  size: [0.0549, 0.055, 0.0499]
  pose: [-0.0005, -0.1493, 0.4]
  color: [0.95, 0.5, 0.1]
- id: purple_block
  label: block
  shape: box
  size: [0.045, 0.0449, 0.0449]
  pose: [0.1293, -0.1594, -20.0]
  color: [0.5, 0.2, 0.7]
- id: toy_box
  label: toy box
  shape: box
  size: [0.2111, 0.1526, 0.0799]
  pose: [0.1689, 0.1304, 0.73]
  support: true
  container: true
  color: [0.2, 0.5, 0.3]
- id: ball
  label: ball
  shape: ellipsoid
  size: [0.0583, 0.0586, 0.0596]
  pose: [-0.07, 0.0209, -0.0]
  color: [0.1, 0.4, 0.9]
- id: toy_car
  label: toy car
  shape: box
  size: [0.0902, 0.0455, 0.0349]
  pose: [-0.2206, 0.1403, 0.61]
  color: [0.85, 0.1, 0.2]
- id: coaster
  label: coaster
  shape: cylinder
  size: [0.0981, 0.0996, 0.0079]
  pose: [0.2788, -0.0993, -0.0]
  support: true
  color: [0.45, 0.3, 0.2]
