# A crowded desk (12 objects): a notebook fills the tray, sticky notes sit on the coaster,
# the pen lies against a book too wide for the RG2, the phone hems in the glasses case.
name: desk
workspace: {size: [0.70, 0.50]}
objects:
  - {id: tray, label: tray, shape: box, size: [0.24, 0.17, 0.02], pose: [-0.20, 0.14, 0], support: true, color: [0.55, 0.4, 0.25]}
  - {id: notebook, label: notebook, shape: box, size: [0.22, 0.15, 0.02], pose: [-0.20, 0.14, 0], on: tray, color: [0.2, 0.3, 0.7]}
  - {id: book, label: book, shape: box, size: [0.21, 0.15, 0.03], pose: [0.20, 0.14, 0], color: [0.6, 0.1, 0.1]}
  - {id: pen, label: pen, shape: box, size: [0.14, 0.018, 0.02], pose: [0.20, 0.046, 0], color: [0.1, 0.1, 0.6]}
  - {id: mug, label: mug, shape: cylinder, size: [0.08, 0.08, 0.10], pose: [0.02, 0.16, 0], color: [0.9, 0.9, 0.3]}
  - {id: coaster, label: coaster, shape: cylinder, size: [0.11, 0.11, 0.02], pose: [0.05, -0.05, 0], support: true, color: [0.4, 0.3, 0.2]}
  - {id: sticky, label: sticky notes, shape: box, size: [0.076, 0.076, 0.02], pose: [0.05, -0.05, 0], on: coaster, color: [1.0, 1.0, 0.4]}
  - {id: case, label: glasses case, shape: box, size: [0.16, 0.06, 0.04], pose: [-0.18, -0.17, 0], color: [0.1, 0.1, 0.1]}
  - {id: phone, label: phone, shape: box, size: [0.15, 0.075, 0.02], pose: [-0.18, -0.057, 90], color: [0.2, 0.2, 0.2]}
  - {id: tape, label: tape, shape: cylinder, size: [0.09, 0.09, 0.05], pose: [0.22, -0.12, 0], color: [0.8, 0.8, 0.7]}
  - {id: eraser, label: eraser, shape: box, size: [0.05, 0.03, 0.02], pose: [-0.02, -0.18, 0], color: [1.0, 0.6, 0.7]}
  - {id: stapler, label: stapler, shape: box, size: [0.15, 0.04, 0.05], pose: [0.10, -0.20, 0], color: [0.3, 0.3, 0.35]}
