# Language benchmark: a workbench with hand tools and a crate (two screwdrivers of different sizes).
name: workshop
workspace: {size: [0.70, 0.50]}
objects:
  - {id: crate, label: crate, shape: box, size: [0.24, 0.18, 0.06], pose: [0.20, 0.11, 0], support: true, color: [0.60, 0.45, 0.25]}
  - {id: screwdriver_1, label: screwdriver, shape: box, size: [0.22, 0.03, 0.03], pose: [-0.18, 0.18, 0], color: [0.95, 0.80, 0.10]}
  - {id: screwdriver_2, label: screwdriver, shape: box, size: [0.14, 0.025, 0.025], pose: [-0.20, 0.04, 0], color: [0.15, 0.30, 0.85]}
  - {id: hammer, label: hammer, shape: box, size: [0.25, 0.05, 0.04], pose: [-0.14, -0.16, 0], color: [0.45, 0.30, 0.20]}
  - {id: wrench, label: wrench, shape: box, size: [0.17, 0.04, 0.01], pose: [0.17, -0.17, 0], color: [0.55, 0.55, 0.55]}
  - {id: pliers, label: pliers, shape: box, size: [0.15, 0.05, 0.02], pose: [0.03, 0.02, 90], color: [0.85, 0.10, 0.10]}
  - {id: tape_measure, label: tape_measure, shape: cylinder, size: [0.07, 0.07, 0.04], pose: [0.30, -0.05, 0], color: [0.95, 0.85, 0.15]}
