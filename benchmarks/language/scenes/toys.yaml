# Language benchmark: a child's play table with a basket (two blocks, one small, one big).
name: toys
workspace: {size: [0.70, 0.50]}
objects:
  - {id: basket, label: basket, shape: box, size: [0.20, 0.18, 0.08], pose: [0.20, 0.12, 0], support: true, container: true, color: [0.80, 0.65, 0.40]}
  - {id: toy_car, label: toy_car, shape: box, size: [0.10, 0.05, 0.04], pose: [-0.22, 0.15, 0], color: [0.85, 0.10, 0.10]}
  - {id: teddy, label: teddy_bear, shape: ellipsoid, size: [0.10, 0.08, 0.12], pose: [-0.05, 0.15, 0], color: [0.50, 0.32, 0.18]}
  - {id: ball, label: ball, shape: ellipsoid, size: [0.07, 0.07, 0.07], pose: [0.00, -0.12, 0], color: [0.15, 0.30, 0.85]}
  - {id: block_1, label: block, shape: box, size: [0.04, 0.04, 0.04], pose: [-0.26, -0.12, 0], color: [0.15, 0.65, 0.20]}
  - {id: block_2, label: block, shape: box, size: [0.07, 0.07, 0.07], pose: [0.22, -0.14, 0], color: [0.95, 0.85, 0.15]}
  - {id: doll, label: doll, shape: ellipsoid, size: [0.12, 0.05, 0.04], pose: [-0.13, -0.01, 0], color: [0.95, 0.55, 0.70]}
