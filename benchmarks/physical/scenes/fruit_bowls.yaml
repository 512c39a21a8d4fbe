name: fruit_bowls
# Kitchen counter: three bowls of different sizes, a side plate and loose fruit.
# The blue bowl already holds an orange.
workspace: {size: [0.80, 0.55]}
objects:
  - id: bowl_big
    label: bowl
    shape: cylinder
    size: [0.20, 0.20, 0.09]          # 20 cm serving bowl
    pose: [-0.26, 0.15, 0]
    support: true
    container: true
    wall: 0.006
    color: [0.93, 0.89, 0.80]
    mass: 0.55
  - id: bowl_blue
    label: bowl
    shape: cylinder
    size: [0.15, 0.15, 0.07]          # 15 cm cereal bowl, wider than the gripper opens
    pose: [-0.02, 0.16, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.15, 0.30, 0.75]
    mass: 0.35
  - id: orange
    label: orange
    shape: ellipsoid
    size: [0.075, 0.075, 0.07]
    pose: [-0.02, 0.16, 0]
    z: 0.005                          # on the floor of the blue bowl
    "on": bowl_blue
    color: [1.00, 0.55, 0.05]
    mass: 0.18
  - id: bowl_small
    label: bowl
    shape: cylinder
    size: [0.12, 0.12, 0.06]          # 12 cm dessert bowl
    pose: [0.22, 0.17, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.97, 0.97, 0.97]
    mass: 0.20
  - id: plate
    label: plate
    shape: cylinder
    size: [0.20, 0.20, 0.018]         # side plate
    pose: [0.25, -0.12, 0]
    support: true
    color: [0.95, 0.95, 0.92]
    mass: 0.40
  - id: apple
    label: apple
    shape: ellipsoid
    size: [0.08, 0.08, 0.075]
    pose: [-0.06, -0.04, 0]
    color: [0.80, 0.10, 0.10]
    mass: 0.20
  - id: pear
    label: pear
    shape: ellipsoid
    size: [0.07, 0.07, 0.10]
    pose: [-0.17, -0.10, 0]
    color: [0.65, 0.80, 0.25]
    mass: 0.18
  - id: lemon
    label: lemon
    shape: ellipsoid
    size: [0.07, 0.055, 0.055]
    pose: [0.30, 0.03, 20]
    color: [0.98, 0.90, 0.20]
    mass: 0.11
  - id: banana
    label: banana
    shape: box
    size: [0.19, 0.04, 0.035]
    pose: [-0.31, -0.12, 90]
    color: [0.98, 0.85, 0.30]
    mass: 0.12
