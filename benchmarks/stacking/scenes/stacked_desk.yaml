# Held out: a tin stands on a box, a small can on the tin; a mug with walls, a lemon.
name: stacked_desk
workspace: {size: [0.70, 0.50]}
objects:
  - {id: shoe_box, label: box, shape: box, size: [0.10, 0.08, 0.05], pose: [0.12, -0.06, 0], color: [0.55, 0.35, 0.2]}
  - {id: tin, label: tin, shape: cylinder, size: [0.08, 0.08, 0.04], pose: [0.12, -0.06, 0], on: shoe_box, color: [0.7, 0.6, 0.3]}
  - {id: spice_can, label: can, shape: cylinder, size: [0.05, 0.05, 0.06], pose: [0.12, -0.06, 0], on: tin, color: [0.8, 0.3, 0.2]}
  - {id: mug, label: mug, shape: cylinder, size: [0.10, 0.10, 0.09], pose: [-0.16, 0.10, 0], container: true, color: [0.2, 0.5, 0.8]}
  - {id: lemon, label: lemon, shape: ellipsoid, size: [0.06, 0.05, 0.05], pose: [-0.20, -0.10, 0], color: [0.95, 0.9, 0.2]}
  - {id: coaster, label: coaster, shape: cylinder, size: [0.11, 0.11, 0.01], pose: [0.04, 0.14, 0], support: true, color: [0.4, 0.3, 0.25]}
