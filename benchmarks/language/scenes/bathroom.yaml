# Language benchmark, fresh part: a bathroom shelf (two cups of different sizes).
name: bathroom
workspace: {size: [0.70, 0.50]}
objects:
  - {id: tray, label: tray, shape: box, size: [0.22, 0.15, 0.02], pose: [0.18, 0.12, 0], support: true, color: [0.90, 0.90, 0.90]}
  - {id: soap, label: soap, shape: box, size: [0.08, 0.05, 0.03], pose: [-0.25, 0.14, 0], color: [0.30, 0.70, 0.30]}
  - {id: toothbrush, label: toothbrush, shape: box, size: [0.18, 0.02, 0.02], pose: [-0.08, 0.18, 0], color: [0.15, 0.30, 0.85]}
  - {id: sponge, label: sponge, shape: box, size: [0.10, 0.07, 0.04], pose: [-0.22, -0.12, 0], color: [0.95, 0.85, 0.15]}
  - {id: bottle, label: bottle, shape: cylinder, size: [0.06, 0.06, 0.15], pose: [0.03, -0.02, 0], color: [0.80, 0.10, 0.20]}
  - {id: comb, label: comb, shape: box, size: [0.15, 0.03, 0.01], pose: [0.15, -0.16, 0], color: [0.08, 0.08, 0.08]}
  - {id: cup_1, label: cup, shape: cylinder, size: [0.07, 0.07, 0.09], pose: [-0.05, -0.15, 0], color: [0.95, 0.95, 0.95]}
  - {id: cup_2, label: cup, shape: cylinder, size: [0.09, 0.09, 0.10], pose: [0.28, -0.05, 0], color: [0.95, 0.55, 0.70]}
