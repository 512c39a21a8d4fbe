# Language benchmark: vegetables and a cutting board (two tomatoes, left and right).
name: garden
workspace: {size: [0.70, 0.50]}
objects:
  - {id: board, label: cutting_board, shape: box, size: [0.26, 0.18, 0.02], pose: [0.17, 0.11, 0], support: true, color: [0.75, 0.55, 0.35]}
  - {id: zucchini, label: zucchini, shape: ellipsoid, size: [0.20, 0.05, 0.05], pose: [-0.15, 0.17, 0], color: [0.15, 0.45, 0.15]}
  - {id: tomato_1, label: tomato, shape: ellipsoid, size: [0.06, 0.06, 0.05], pose: [-0.28, -0.04, 0], color: [0.90, 0.20, 0.10]}
  - {id: tomato_2, label: tomato, shape: ellipsoid, size: [0.06, 0.06, 0.05], pose: [-0.04, -0.04, 0], color: [0.90, 0.20, 0.10]}
  - {id: onion, label: onion, shape: ellipsoid, size: [0.07, 0.07, 0.06], pose: [0.05, -0.17, 0], color: [0.85, 0.75, 0.55]}
  - {id: pepper, label: pepper, shape: ellipsoid, size: [0.08, 0.07, 0.09], pose: [0.27, -0.14, 0], color: [0.95, 0.50, 0.10]}
  - {id: garlic, label: garlic, shape: ellipsoid, size: [0.05, 0.05, 0.05], pose: [-0.26, -0.19, 0], color: [0.95, 0.95, 0.90]}
