# Fresh held-out (written after the second round of tuning, run once): tins and a jar,
# a crate and a bowl with walls, fruit and an egg, a flat tray; a lemon lies in the bowl.
name: pantry_shelf
workspace: {size: [0.70, 0.50]}
objects:
  - {id: crate, label: crate, shape: box, size: [0.22, 0.16, 0.07], pose: [0.17, 0.13, 0], container: true, color: [0.65, 0.5, 0.3]}
  - {id: bowl, label: bowl, shape: cylinder, size: [0.17, 0.17, 0.06], pose: [-0.19, 0.12, 0], container: true, color: [0.9, 0.9, 0.85]}
  - {id: lemon, label: lemon, shape: ellipsoid, size: [0.065, 0.05, 0.05], pose: [-0.21, 0.12, 0], on: bowl, color: [0.95, 0.9, 0.2]}
  - {id: red_tin, label: tin, shape: cylinder, size: [0.07, 0.07, 0.08], pose: [0.02, -0.14, 0], color: [0.8, 0.1, 0.1]}
  - {id: yellow_tin, label: tin, shape: cylinder, size: [0.065, 0.065, 0.07], pose: [0.16, -0.12, 0], color: [0.9, 0.8, 0.1]}
  - {id: jar, label: jar, shape: cylinder, size: [0.075, 0.075, 0.09], pose: [-0.05, 0.06, 0], color: [0.6, 0.75, 0.7]}
  - {id: apple, label: apple, shape: ellipsoid, size: [0.075, 0.075, 0.07], pose: [-0.26, -0.14, 0], color: [0.75, 0.15, 0.1]}
  - {id: egg, label: egg, shape: ellipsoid, size: [0.045, 0.045, 0.058], pose: [-0.12, -0.17, 0], color: [0.95, 0.9, 0.8]}
  - {id: tray, label: tray, shape: box, size: [0.20, 0.13, 0.015], pose: [0.27, -0.07, 90], support: true, color: [0.3, 0.3, 0.32]}
