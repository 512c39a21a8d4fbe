# Dev: a cup stands on a yellow block, a bowl with walls, an apple, a small box.
name: stacked_kitchen
workspace: {size: [0.70, 0.50]}
objects:
  - {id: yellow_block, label: block, shape: box, size: [0.06, 0.06, 0.05], pose: [-0.15, -0.05, 0], color: [0.9, 0.8, 0.1]}
  - {id: cup, label: cup, shape: cylinder, size: [0.07, 0.07, 0.08], pose: [-0.15, -0.05, 0], on: yellow_block, color: [0.95, 0.95, 0.95]}
  - {id: bowl, label: bowl, shape: cylinder, size: [0.16, 0.16, 0.05], pose: [0.12, 0.08, 0], container: true, color: [0.6, 0.4, 0.2]}
  - {id: apple, label: apple, shape: ellipsoid, size: [0.07, 0.07, 0.07], pose: [0.02, -0.12, 0], color: [0.8, 0.1, 0.1]}
  - {id: sugar_box, label: box, shape: box, size: [0.08, 0.05, 0.04], pose: [0.18, -0.12, 90], color: [0.3, 0.5, 0.9]}
  - {id: plate, label: plate, shape: cylinder, size: [0.20, 0.20, 0.02], pose: [-0.18, 0.12, 0], support: true, color: [0.92, 0.92, 0.88]}
  - {id: mug, label: mug, shape: cylinder, size: [0.09, 0.09, 0.09], pose: [0.27, 0.04, 0], container: true, color: [0.2, 0.5, 0.8]}
  - {id: jar, label: jar, shape: cylinder, size: [0.06, 0.06, 0.07], pose: [0.28, -0.16, 0], container: true, color: [0.8, 0.85, 0.9]}
