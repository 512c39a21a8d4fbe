# Held out: four blocks of other sizes and colours, a tray.
name: four_blocks_tray
workspace: {size: [0.70, 0.50]}
objects:
  - {id: big_cube, label: cube, shape: box, size: [0.06, 0.06, 0.04], pose: [-0.22, -0.10, 45], color: [0.9, 0.5, 0.1]}
  - {id: purple_cube, label: cube, shape: box, size: [0.05, 0.05, 0.04], pose: [-0.08, -0.14, 0], color: [0.55, 0.2, 0.7]}
  - {id: white_cube, label: cube, shape: box, size: [0.045, 0.045, 0.035], pose: [0.06, -0.13, -30], color: [0.95, 0.95, 0.95]}
  - {id: black_cube, label: cube, shape: box, size: [0.04, 0.04, 0.03], pose: [0.20, -0.10, 10], color: [0.1, 0.1, 0.1]}
  - {id: tray, label: tray, shape: box, size: [0.22, 0.16, 0.02], pose: [0.10, 0.11, 0], support: true, color: [0.5, 0.5, 0.55]}
  - {id: bowl, label: bowl, shape: cylinder, size: [0.15, 0.15, 0.05], pose: [-0.18, 0.11, 0], container: true, color: [0.3, 0.6, 0.6]}
