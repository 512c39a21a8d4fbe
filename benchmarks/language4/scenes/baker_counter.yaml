name: baker_counter
# A home baker's counter, about to make a sponge cake.
workspace: {size: [0.80, 0.55]}
objects:
  - id: rolling_pin
    label: rolling pin
    shape: box
    size: [0.40, 0.05, 0.05]
    pose: [-0.20, 0.245, 0]
    color: [0.85, 0.70, 0.50]
  - id: flour_bag
    label: flour
    shape: box
    size: [0.13, 0.09, 0.22]
    pose: [0.08, 0.20, 0]
    mass: 1.0
    color: [0.96, 0.94, 0.88]
  - id: bowl_1
    label: bowl
    shape: cylinder
    size: [0.22, 0.22, 0.11]
    pose: [0.28, 0.16, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.97, 0.97, 0.97]
  - id: bowl_2
    label: bowl
    shape: cylinder
    size: [0.13, 0.13, 0.07]
    pose: [-0.26, 0.10, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.97, 0.97, 0.97]
  - id: egg_1
    label: egg
    shape: ellipsoid
    size: [0.06, 0.045, 0.045]
    pose: [-0.26, 0.10, 0]
    z: 0.005
    "on": bowl_2
    color: [0.75, 0.55, 0.35]
  - id: measuring_cup_1
    label: measuring cup
    shape: cylinder
    size: [0.095, 0.095, 0.07]
    pose: [-0.10, 0.11, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.85, 0.15, 0.15]
  - id: board
    label: board
    shape: box
    size: [0.36, 0.26, 0.02]          # wooden pastry board
    pose: [-0.20, -0.135, 0]
    support: true
    color: [0.80, 0.62, 0.40]
  - id: butter
    label: butter
    shape: box
    size: [0.12, 0.06, 0.035]
    pose: [-0.29, -0.20, 0]
    z: 0.02
    "on": board
    color: [0.98, 0.90, 0.45]
  - id: egg_3
    label: egg
    shape: ellipsoid
    size: [0.06, 0.045, 0.045]
    pose: [-0.10, -0.06, 0]
    z: 0.02
    "on": board
    color: [0.97, 0.95, 0.90]
  - id: egg_2
    label: egg
    shape: ellipsoid
    size: [0.06, 0.045, 0.045]
    pose: [0.06, -0.04, 0]
    color: [0.75, 0.55, 0.35]
  - id: measuring_cup_2
    label: measuring cup
    shape: cylinder
    size: [0.07, 0.07, 0.05]
    pose: [0.30, -0.04, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.85, 0.15, 0.15]
  - id: whisk
    label: whisk
    shape: box
    size: [0.28, 0.06, 0.06]
    pose: [0.21, -0.14, 0]
    color: [0.80, 0.80, 0.82]
  - id: spatula
    label: spatula
    shape: box
    size: [0.25, 0.05, 0.015]
    pose: [0.21, -0.235, 0]
    color: [0.20, 0.20, 0.20]
