# A crowded breakfast table (15 objects): a cup on the saucer, an apple in the bowl, toast
# on the plate, a knife boxed in between the butter and the jam, a spoon beside the salt.
name: breakfast
workspace: {size: [0.70, 0.50]}
objects:
  - {id: saucer, label: saucer, shape: cylinder, size: [0.14, 0.14, 0.015], pose: [-0.25, 0.15, 0], support: true, color: [0.9, 0.9, 0.95]}
  - {id: cup, label: cup, shape: cylinder, size: [0.08, 0.08, 0.09], pose: [-0.25, 0.15, 0], on: saucer, color: [0.8, 0.3, 0.2]}
  - {id: bowl, label: bowl, shape: cylinder, size: [0.15, 0.15, 0.06], pose: [-0.06, 0.16, 0], support: true, container: true, color: [0.95, 0.95, 0.9]}
  - {id: apple, label: apple, shape: ellipsoid, size: [0.075, 0.075, 0.07], pose: [-0.06, 0.16, 0], on: bowl, color: [0.8, 0.1, 0.1]}
  - {id: plate, label: plate, shape: cylinder, size: [0.22, 0.22, 0.02], pose: [0.18, 0.13, 0], support: true, color: [0.92, 0.92, 0.88]}
  - {id: toast, label: toast, shape: box, size: [0.10, 0.09, 0.02], pose: [0.18, 0.13, 10], on: plate, color: [0.85, 0.65, 0.35]}
  - {id: milk, label: milk carton, shape: box, size: [0.07, 0.07, 0.20], pose: [0.31, -0.05, 0], color: [0.95, 0.95, 1.0]}
  - {id: butter, label: butter, shape: box, size: [0.06, 0.10, 0.04], pose: [-0.20, -0.04, 0], color: [1.0, 0.95, 0.6]}
  - {id: knife, label: knife, shape: box, size: [0.20, 0.02, 0.02], pose: [-0.20, -0.108, 0], color: [0.7, 0.7, 0.75]}
  - {id: jam, label: jam jar, shape: cylinder, size: [0.07, 0.07, 0.09], pose: [-0.20, -0.161, 90], color: [0.6, 0.1, 0.3]}
  - {id: spoon, label: spoon, shape: box, size: [0.15, 0.03, 0.02], pose: [0.02, -0.16, 0], color: [0.75, 0.75, 0.8]}
  - {id: salt, label: salt shaker, shape: cylinder, size: [0.05, 0.05, 0.09], pose: [0.02, -0.112, 90], color: [0.95, 0.95, 0.95]}
  - {id: orange, label: orange, shape: ellipsoid, size: [0.08, 0.08, 0.075], pose: [0.14, -0.06, 0], color: [1.0, 0.55, 0.0]}
  - {id: pear, label: pear, shape: ellipsoid, size: [0.07, 0.07, 0.09], pose: [0.22, -0.17, 0], color: [0.7, 0.8, 0.2]}
  - {id: banana, label: banana, shape: ellipsoid, size: [0.18, 0.04, 0.04], pose: [-0.06, 0.02, 0], color: [0.95, 0.85, 0.2]}
