# Dev: three cubes of decreasing size and a plate.
name: blocks_and_plate
workspace: {size: [0.70, 0.50]}
objects:
  - {id: red_block, label: block, shape: box, size: [0.05, 0.05, 0.05], pose: [-0.20, -0.08, 0], color: [0.85, 0.15, 0.15]}
  - {id: green_block, label: block, shape: box, size: [0.045, 0.045, 0.045], pose: [-0.02, -0.12, 20], color: [0.15, 0.7, 0.2]}
  - {id: blue_block, label: block, shape: box, size: [0.04, 0.04, 0.04], pose: [0.12, -0.06, -15], color: [0.15, 0.3, 0.85]}
  - {id: plate, label: plate, shape: cylinder, size: [0.22, 0.22, 0.02], pose: [0.10, 0.10, 0], support: true, color: [0.92, 0.92, 0.88]}
  - {id: apple, label: apple, shape: ellipsoid, size: [0.07, 0.07, 0.07], pose: [-0.20, 0.10, 0], color: [0.8, 0.1, 0.1]}
  - {id: plank, label: plank, shape: box, size: [0.16, 0.04, 0.02], pose: [-0.10, -0.20, 0], color: [0.75, 0.6, 0.4]}
