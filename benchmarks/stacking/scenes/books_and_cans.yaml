# Held out: a wide book, tin cans, an eraser, a basket with walls.
name: books_and_cans
workspace: {size: [0.70, 0.50]}
objects:
  - {id: book, label: book, shape: box, size: [0.18, 0.12, 0.03], pose: [-0.18, 0.08, 10], color: [0.2, 0.35, 0.6]}
  - {id: can, label: can, shape: cylinder, size: [0.066, 0.066, 0.10], pose: [0.05, -0.10, 0], color: [0.75, 0.75, 0.78]}
  - {id: tuna_can, label: tin, shape: cylinder, size: [0.085, 0.085, 0.04], pose: [0.20, -0.06, 0], color: [0.7, 0.6, 0.3]}
  - {id: eraser, label: eraser, shape: box, size: [0.05, 0.025, 0.015], pose: [-0.05, -0.14, 30], color: [0.95, 0.5, 0.6]}
  - {id: basket, label: basket, shape: box, size: [0.20, 0.15, 0.06], pose: [0.16, 0.12, 0], container: true, color: [0.6, 0.45, 0.25]}
  - {id: pear, label: pear, shape: ellipsoid, size: [0.07, 0.065, 0.09], pose: [-0.22, -0.10, 0], color: [0.7, 0.8, 0.2]}
  - {id: glass, label: glass, shape: cylinder, size: [0.065, 0.065, 0.10], pose: [0.28, -0.16, 0], container: true, color: [0.85, 0.9, 0.95]}
  - {id: board, label: board, shape: box, size: [0.18, 0.05, 0.02], pose: [-0.04, 0.21, 0], color: [0.6, 0.45, 0.3]}
