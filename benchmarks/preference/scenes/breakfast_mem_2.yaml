recorded: 2026-12-16
workspace: {size: [0.8, 0.55]}
objects:
  - id: plate
    label: plate
    shape: cylinder
    size: [0.25, 0.25, 0.02]
    pose: [0.01, -0.08, 0]
    support: true
    color: [0.96, 0.96, 0.94]
    mass: 0.5
  - id: fork
    label: fork
    shape: box
    size: [0.19, 0.025, 0.015]
    pose: [-0.145, -0.08, 90]
    color: [0.75, 0.75, 0.77]
    mass: 0.05
  - id: knife
    label: knife
    shape: box
    size: [0.21, 0.02, 0.015]
    pose: [0.16, -0.08, 90]
    color: [0.75, 0.75, 0.77]
    mass: 0.06
  - id: spoon
    label: spoon
    shape: box
    size: [0.16, 0.035, 0.015]
    pose: [0.195, -0.08, 90]
    color: [0.75, 0.75, 0.77]
    mass: 0.04
  - id: glass
    label: glass
    shape: cylinder
    size: [0.07, 0.07, 0.12]
    pose: [0.15, 0.13, 0]
    color: [0.85, 0.9, 0.95]
    mass: 0.2
  - id: fruit_bowl
    label: fruit bowl
    shape: cylinder
    size: [0.24, 0.24, 0.08]
    pose: [-0.24, 0.14, 0]
    support: true
    container: true
    wall: 0.006
    color: [0.55, 0.35, 0.2]
    mass: 0.6
  - id: apple_1
    label: apple
    shape: ellipsoid
    size: [0.075, 0.075, 0.07]
    pose: [-0.279, 0.179, 0]
    z: 0.006
    "on": fruit_bowl
    color: [0.8, 0.1, 0.1]
    mass: 0.18
  - id: apple_2
    label: apple
    shape: ellipsoid
    size: [0.075, 0.075, 0.07]
    pose: [-0.201, 0.101, 0]
    z: 0.006
    "on": fruit_bowl
    color: [0.5, 0.8, 0.2]
    mass: 0.18
  - id: cereal_bowl
    label: bowl
    shape: cylinder
    size: [0.15, 0.15, 0.06]
    pose: [0.01, -0.08, 0]
    z: 0.02
    "on": plate
    support: true
    container: true
    wall: 0.005
    color: [0.95, 0.95, 0.9]
    mass: 0.3
  - id: mug
    label: mug
    shape: cylinder
    size: [0.085, 0.085, 0.095]
    pose: [0.27, 0.05, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.15, 0.3, 0.7]
    mass: 0.3
  - id: jam_jar
    label: jam jar
    shape: cylinder
    size: [0.07, 0.07, 0.09]
    pose: [-0.05, 0.11, 0]
    color: [0.6, 0.1, 0.25]
    mass: 0.35
  - id: butter_dish
    label: butter dish
    shape: box
    size: [0.12, 0.08, 0.055]
    pose: [0.05, 0.16, 0]
    color: [0.98, 0.95, 0.8]
    mass: 0.3
