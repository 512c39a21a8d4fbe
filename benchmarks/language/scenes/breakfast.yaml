# Language benchmark: a breakfast setting with cutlery, an egg, toast and a jam jar.
name: breakfast
workspace: {size: [0.70, 0.50]}
objects:
  - {id: plate, label: plate, shape: cylinder, size: [0.22, 0.22, 0.02], pose: [0.17, 0.10, 0], support: true, color: [0.95, 0.95, 0.95]}
  - {id: fork, label: fork, shape: box, size: [0.18, 0.025, 0.01], pose: [-0.12, 0.17, 0], color: [0.60, 0.60, 0.62]}
  - {id: knife, label: knife, shape: box, size: [0.20, 0.02, 0.01], pose: [-0.12, -0.17, 0], color: [0.60, 0.60, 0.62]}
  - {id: spoon, label: spoon, shape: box, size: [0.15, 0.03, 0.01], pose: [0.18, -0.16, 0], color: [0.60, 0.60, 0.62]}
  - {id: egg, label: egg, shape: ellipsoid, size: [0.06, 0.045, 0.045], pose: [-0.27, 0.02, 0], color: [0.97, 0.95, 0.88]}
  - {id: toast, label: toast, shape: box, size: [0.10, 0.10, 0.015], pose: [-0.07, 0.01, 0], color: [0.80, 0.60, 0.30]}
  - {id: jar, label: jam_jar, shape: cylinder, size: [0.07, 0.07, 0.09], pose: [0.30, -0.10, 0], color: [0.70, 0.05, 0.15]}
