# A crowded workbench (12 objects): the screw box fills the parts tray, the screwdriver
# lies against the glue bottle, the toolbox is too big for the RG2.
name: workbench
workspace: {size: [0.70, 0.50]}
objects:
  - {id: toolbox, label: toolbox, shape: box, size: [0.30, 0.16, 0.12], pose: [0.18, 0.15, 0], color: [0.8, 0.1, 0.1]}
  - {id: tray, label: parts tray, shape: box, size: [0.16, 0.12, 0.02], pose: [-0.22, 0.15, 0], support: true, color: [0.3, 0.3, 0.35]}
  - {id: screws, label: screw box, shape: box, size: [0.08, 0.06, 0.03], pose: [-0.22, 0.15, 0], on: tray, color: [0.9, 0.8, 0.3]}
  - {id: screwdriver, label: screwdriver, shape: box, size: [0.20, 0.025, 0.025], pose: [-0.05, -0.05, 0], color: [0.1, 0.3, 0.8]}
  - {id: glue, label: glue bottle, shape: cylinder, size: [0.05, 0.05, 0.12], pose: [-0.05, -0.0045, 90], color: [0.95, 0.95, 0.9]}
  - {id: hammer, label: hammer, shape: box, size: [0.25, 0.035, 0.03], pose: [0.05, -0.17, 0], color: [0.4, 0.25, 0.1]}
  - {id: tape_roll, label: tape roll, shape: cylinder, size: [0.10, 0.10, 0.05], pose: [-0.25, -0.12, 0], color: [0.6, 0.6, 0.6]}
  - {id: pliers, label: pliers, shape: box, size: [0.16, 0.05, 0.02], pose: [-0.23, 0.01, 0], color: [0.8, 0.2, 0.2]}
  - {id: battery, label: drill battery, shape: box, size: [0.08, 0.06, 0.09], pose: [0.25, -0.05, 0], color: [0.2, 0.2, 0.2]}
  - {id: glasses, label: safety glasses, shape: box, size: [0.15, 0.05, 0.05], pose: [0.27, -0.17, 0], color: [0.9, 0.9, 0.2]}
  - {id: tape_measure, label: tape measure, shape: box, size: [0.07, 0.07, 0.04], pose: [0.10, 0.01, 0], color: [1.0, 0.8, 0.0]}
  - {id: nuts, label: nut box, shape: box, size: [0.05, 0.04, 0.03], pose: [0.12, -0.08, 0], color: [0.5, 0.5, 0.8]}
