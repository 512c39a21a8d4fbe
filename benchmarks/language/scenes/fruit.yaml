# Language benchmark: a fruit bowl and loose fruit (two green fruits, two red ones).
name: fruit
workspace: {size: [0.70, 0.50]}
objects:
  - {id: bowl, label: bowl, shape: cylinder, size: [0.20, 0.20, 0.07], pose: [0.17, 0.11, 0], support: true, container: true, color: [0.85, 0.85, 0.95]}
  - {id: apple, label: apple, shape: ellipsoid, size: [0.08, 0.08, 0.07], pose: [-0.26, 0.14, 0], color: [0.85, 0.10, 0.10]}
  - {id: pear, label: pear, shape: ellipsoid, size: [0.07, 0.07, 0.10], pose: [-0.09, 0.16, 0], color: [0.55, 0.75, 0.20]}
  - {id: lime, label: lime, shape: ellipsoid, size: [0.05, 0.05, 0.05], pose: [-0.25, -0.05, 0], color: [0.20, 0.70, 0.20]}
  - {id: banana, label: banana, shape: ellipsoid, size: [0.19, 0.05, 0.04], pose: [0.05, -0.15, 10], color: [0.95, 0.85, 0.15]}
  - {id: strawberry, label: strawberry, shape: ellipsoid, size: [0.035, 0.03, 0.03], pose: [-0.10, -0.15, 0], color: [0.90, 0.10, 0.15]}
  - {id: plum, label: plum, shape: ellipsoid, size: [0.05, 0.05, 0.05], pose: [0.28, -0.10, 0], color: [0.45, 0.15, 0.55]}
