name: tackle_table
workspace: {size: [0.80, 0.55]}
objects:
  - {id: tackle_box, label: tackle box, shape: box, size: [0.30, 0.18, 0.10], pose: [-0.22, 0.16, 0], support: true, container: true, wall: 0.006, color: [0.2, 0.5, 0.25], mass: 0.8}
  - {id: bait_bucket, label: bucket, shape: cylinder, size: [0.20, 0.20, 0.18], pose: [0.26, 0.15, 0], support: true, container: true, wall: 0.006, color: [1.0, 1.0, 1.0], mass: 0.4}
  - {id: hook_tin_red, label: hook tin, shape: cylinder, size: [0.07, 0.07, 0.02], pose: [0.0, 0.20, 0], support: true, container: true, wall: 0.002, color: [0.85, 0.1, 0.1], mass: 0.05}
  - {id: hook_tin_silver, label: hook tin, shape: cylinder, size: [0.07, 0.07, 0.02], pose: [0.09, 0.20, 0], support: true, container: true, wall: 0.002, color: [0.75, 0.75, 0.78], mass: 0.05}
  - {id: spool_red, label: spool, shape: cylinder, size: [0.06, 0.06, 0.04], pose: [-0.05, 0.02, 0], color: [0.9, 0.1, 0.1], mass: 0.05}
  - {id: spool_yellow, label: spool, shape: cylinder, size: [0.06, 0.06, 0.04], pose: [0.03, 0.02, 0], color: [1.0, 0.9, 0.1], mass: 0.05}
  - {id: spool_green, label: spool, shape: cylinder, size: [0.06, 0.06, 0.04], pose: [0.11, 0.02, 0], color: [0.1, 0.7, 0.2], mass: 0.05}
  - {id: float, label: float, shape: ellipsoid, size: [0.04, 0.04, 0.04], pose: [0.22, -0.02, 0], color: [1.0, 0.2, 0.1], mass: 0.01}
  - {id: lure_yellow, label: lure, shape: ellipsoid, size: [0.08, 0.02, 0.015], pose: [0.14, -0.10, 0], color: [1.0, 0.9, 0.1], mass: 0.015}
  - {id: lure_silver, label: lure, shape: ellipsoid, size: [0.08, 0.02, 0.015], pose: [0.32, -0.08, 0], color: [0.75, 0.75, 0.78], mass: 0.015}
  - {id: cooler, label: cooler, shape: box, size: [0.28, 0.20, 0.25], pose: [-0.24, -0.16, 0], color: [0.2, 0.4, 0.8], mass: 3.0}
  - {id: bait_box, label: bait box, shape: box, size: [0.05, 0.12, 0.045], pose: [-0.072, -0.16, 0], color: [1.0, 0.85, 0.1], mass: 0.1}
  - {id: sinker_box, label: sinker box, shape: box, size: [0.05, 0.12, 0.045], pose: [-0.019, -0.16, 0], color: [0.5, 0.5, 0.5], mass: 0.2}
  - {id: lure_box, label: lure box, shape: box, size: [0.05, 0.12, 0.045], pose: [0.034, -0.16, 0], color: [1.0, 0.5, 0.1], mass: 0.1}
  - {id: pliers, label: pliers, shape: box, size: [0.16, 0.05, 0.015], pose: [0.17, -0.22, 0], color: [0.8, 0.1, 0.1], mass: 0.15}
  - {id: fly_box, label: fly box, shape: box, size: [0.14, 0.10, 0.035], pose: [0.33, -0.20, 0], color: [0.3, 0.3, 0.3], mass: 0.12}
