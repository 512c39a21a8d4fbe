# A crowded kitchen counter (14 objects): garlic in the small bowl, a carrot and an onion on
# the cutting board, the peeler against the spice jar, the tomato against the grater.
name: kitchen
workspace: {size: [0.70, 0.50]}
objects:
  - {id: board, label: cutting board, shape: box, size: [0.28, 0.18, 0.02], pose: [-0.18, 0.13, 0], support: true, color: [0.75, 0.55, 0.35]}
  - {id: carrot, label: carrot, shape: ellipsoid, size: [0.16, 0.035, 0.035], pose: [-0.20, 0.18, 0], on: board, color: [1.0, 0.5, 0.1]}
  - {id: onion, label: onion, shape: ellipsoid, size: [0.08, 0.08, 0.07], pose: [-0.09, 0.10, 0], on: board, color: [0.8, 0.6, 0.4]}
  - {id: pot, label: pot, shape: cylinder, size: [0.20, 0.20, 0.12], pose: [0.22, 0.14, 0], color: [0.5, 0.5, 0.55]}
  - {id: small_bowl, label: small bowl, shape: cylinder, size: [0.12, 0.12, 0.05], pose: [0.04, 0.17, 0], support: true, container: true, color: [0.3, 0.5, 0.8]}
  - {id: garlic, label: garlic, shape: ellipsoid, size: [0.05, 0.05, 0.045], pose: [0.04, 0.17, 0], on: small_bowl, color: [0.95, 0.95, 0.85]}
  - {id: peeler, label: peeler, shape: box, size: [0.16, 0.025, 0.02], pose: [0.0, -0.05, 0], color: [0.2, 0.6, 0.3]}
  - {id: spice, label: spice jar, shape: cylinder, size: [0.05, 0.05, 0.10], pose: [0.0, -0.0045, 90], color: [0.6, 0.2, 0.1]}
  - {id: tomato, label: tomato, shape: ellipsoid, size: [0.07, 0.07, 0.06], pose: [0.20, -0.06, 0], color: [0.9, 0.1, 0.1]}
  - {id: grater, label: grater, shape: box, size: [0.10, 0.08, 0.15], pose: [0.20, -0.153, 90], color: [0.7, 0.7, 0.7]}
  - {id: lemon, label: lemon, shape: ellipsoid, size: [0.07, 0.06, 0.06], pose: [-0.25, -0.125, 0], color: [0.95, 0.9, 0.2]}
  - {id: oil, label: oil bottle, shape: cylinder, size: [0.07, 0.07, 0.25], pose: [0.31, -0.02, 0], color: [0.8, 0.7, 0.2]}
  - {id: sponge, label: sponge, shape: box, size: [0.09, 0.06, 0.03], pose: [-0.10, -0.19, 0], color: [0.3, 0.8, 0.4]}
  - {id: measuring_cup, label: measuring cup, shape: cylinder, size: [0.08, 0.08, 0.07], pose: [-0.27, -0.01, 0], color: [0.9, 0.9, 0.95]}
