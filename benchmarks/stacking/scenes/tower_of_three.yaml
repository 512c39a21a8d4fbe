# Dev: a three-block tower already built (unstacking, taking off).
name: tower_of_three
workspace: {size: [0.70, 0.50]}
objects:
  - {id: red_block, label: block, shape: box, size: [0.05, 0.05, 0.05], pose: [0.0, -0.02, 0], color: [0.85, 0.15, 0.15]}
  - {id: green_block, label: block, shape: box, size: [0.045, 0.045, 0.045], pose: [0.0, -0.02, 0], on: red_block, color: [0.15, 0.7, 0.2]}
  - {id: blue_block, label: block, shape: box, size: [0.04, 0.04, 0.04], pose: [0.0, -0.02, 0], on: green_block, color: [0.15, 0.3, 0.85]}
  - {id: tray, label: tray, shape: box, size: [0.24, 0.16, 0.02], pose: [0.18, 0.10, 0], support: true, color: [0.5, 0.5, 0.55]}
