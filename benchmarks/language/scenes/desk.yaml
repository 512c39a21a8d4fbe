# Language benchmark: an office desk (new objects; not the paper's scenes).
name: desk
workspace: {size: [0.70, 0.50]}
objects:
  - {id: tray, label: tray, shape: box, size: [0.20, 0.14, 0.02], pose: [0.20, 0.12, 0], support: true, color: [0.55, 0.35, 0.20]}
  - {id: phone, label: phone, shape: box, size: [0.07, 0.14, 0.01], pose: [-0.26, 0.13, 0], color: [0.08, 0.08, 0.08]}
  - {id: pen, label: pen, shape: box, size: [0.14, 0.015, 0.015], pose: [-0.05, -0.17, 0], color: [0.15, 0.30, 0.85]}
  - {id: marker, label: marker, shape: box, size: [0.13, 0.02, 0.02], pose: [-0.08, 0.17, 0], color: [0.85, 0.10, 0.10]}
  - {id: stapler, label: stapler, shape: box, size: [0.15, 0.04, 0.05], pose: [0.22, -0.14, 0], color: [0.10, 0.10, 0.10]}
  - {id: eraser, label: eraser, shape: box, size: [0.05, 0.02, 0.01], pose: [0.20, 0.12, 0], on: tray, color: [0.95, 0.55, 0.70]}
  - {id: mug, label: mug, shape: cylinder, size: [0.08, 0.08, 0.10], pose: [-0.22, -0.10, 0], color: [0.95, 0.95, 0.95]}
  - {id: tape, label: tape, shape: cylinder, size: [0.09, 0.09, 0.05], pose: [0.03, 0.00, 0], color: [0.50, 0.50, 0.50]}
