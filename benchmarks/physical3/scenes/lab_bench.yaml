name: lab_bench
workspace: {size: [0.80, 0.55]}
objects:
  - {id: hot_plate, label: hot plate, shape: box, size: [0.18, 0.18, 0.10], pose: [-0.28, 0.15, 0], support: true, color: [0.85, 0.85, 0.85], mass: 2.5}
  - {id: beaker_600, label: beaker, shape: cylinder, size: [0.09, 0.09, 0.125], pose: [-0.32, 0.15, 0], z: 0.10, "on": hot_plate, support: true, container: true, wall: 0.002, mass: 0.17}
  - {id: beaker_250, label: beaker, shape: cylinder, size: [0.07, 0.07, 0.095], pose: [-0.10, 0.20, 0], support: true, container: true, wall: 0.002, mass: 0.08}
  - {id: beaker_1000, label: beaker, shape: cylinder, size: [0.105, 0.105, 0.145], pose: [0.0, 0.19, 0], support: true, container: true, wall: 0.002, mass: 0.3}
  - {id: petri_1, label: petri dish, shape: cylinder, size: [0.09, 0.09, 0.015], pose: [0.14, 0.19, 0], mass: 0.02}
  - {id: petri_2, label: petri dish, shape: cylinder, size: [0.09, 0.09, 0.015], pose: [0.25, 0.19, 0], mass: 0.02}
  - {id: petri_3, label: petri dish, shape: cylinder, size: [0.09, 0.09, 0.015], pose: [0.35, 0.19, 0], mass: 0.02}
  - {id: lab_notebook, label: notebook, shape: box, size: [0.21, 0.28, 0.012], pose: [0.26, -0.12, 0], support: true, color: [0.1, 0.2, 0.5], mass: 0.4}
  - {id: phone, label: phone, shape: box, size: [0.15, 0.072, 0.008], pose: [0.26, -0.06, 90], z: 0.012, "on": lab_notebook, color: [0.1, 0.1, 0.1], mass: 0.18}
  - {id: tip_box, label: tip box, shape: box, size: [0.12, 0.08, 0.06], pose: [0.04, -0.05, 0], color: [0.2, 0.4, 0.9], mass: 0.15}
  - {id: tube_rack, label: tube rack, shape: box, size: [0.25, 0.10, 0.07], pose: [-0.18, -0.05, 0], color: [1.0, 1.0, 1.0], mass: 0.12}
  - {id: ice_bucket, label: ice bucket, shape: box, size: [0.20, 0.15, 0.12], pose: [-0.22, -0.19, 0], support: true, container: true, wall: 0.01, color: [1.0, 1.0, 1.0], mass: 0.15}
  - {id: flask, label: flask, shape: cylinder, size: [0.085, 0.085, 0.14], pose: [0.0, -0.19, 0], stackable: false, mass: 0.12}
  - {id: sample_tin, label: sample tin, shape: cylinder, size: [0.08, 0.08, 0.05], pose: [0.10, 0.06, 0], support: true, container: true, wall: 0.002, color: [0.7, 0.7, 0.72], mass: 0.05}
  - {id: marker, label: marker, shape: box, size: [0.13, 0.015, 0.015], pose: [-0.10, 0.09, 0], color: [0.1, 0.1, 0.1], mass: 0.015}
