# Fresh held-out (written after the second round of tuning, run once): four blocks of four
# colours and sizes, a white one resting on the yellow one; a toy box with walls, a ball,
# a toy car, a round coaster.
name: toy_corner
workspace: {size: [0.70, 0.50]}
objects:
  - {id: yellow_block, label: block, shape: box, size: [0.06, 0.06, 0.06], pose: [-0.20, -0.10, 15], color: [0.95, 0.85, 0.1]}
  - {id: white_block, label: block, shape: box, size: [0.04, 0.04, 0.04], pose: [-0.20, -0.10, 15], on: yellow_block, color: [0.95, 0.95, 0.95]}
  - {id: orange_block, label: block, shape: box, size: [0.055, 0.055, 0.05], pose: [0.0, -0.15, 0], color: [0.95, 0.5, 0.1]}
  - {id: purple_block, label: block, shape: box, size: [0.045, 0.045, 0.045], pose: [0.13, -0.16, -20], color: [0.5, 0.2, 0.7]}
  - {id: toy_box, label: toy box, shape: box, size: [0.21, 0.15, 0.08], pose: [0.17, 0.13, 0], container: true, color: [0.2, 0.5, 0.3]}
  - {id: ball, label: ball, shape: ellipsoid, size: [0.06, 0.06, 0.06], pose: [-0.07, 0.02, 0], color: [0.1, 0.4, 0.9]}
  - {id: toy_car, label: toy car, shape: box, size: [0.09, 0.045, 0.035], pose: [-0.22, 0.14, 0], color: [0.85, 0.1, 0.2]}
  - {id: coaster, label: coaster, shape: cylinder, size: [0.10, 0.10, 0.008], pose: [0.28, -0.10, 0], support: true, color: [0.45, 0.3, 0.2]}
