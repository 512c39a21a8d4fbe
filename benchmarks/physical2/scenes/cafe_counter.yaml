name: cafe_counter
# The pick-up end of a cafe counter: a serving tray with a coaster, two croissants and the
# bill, a tip jar, an empty bread basket, a glass bowl for lemons, two mugs and a row of
# cutlery and pastry tongs laid out a couple of centimetres apart.
workspace: {size: [0.80, 0.55]}
objects:
  - id: tray
    label: tray
    shape: box
    size: [0.36, 0.26, 0.02]
    pose: [-0.20, 0.12, 0]
    support: true
    color: [0.35, 0.22, 0.12]
    mass: 0.5
  - id: coaster
    label: coaster
    shape: cylinder                # cork coaster lying on the tray
    size: [0.10, 0.10, 0.006]
    pose: [-0.31, 0.19, 0]
    z: 0.02
    "on": tray
    support: true
    color: [0.80, 0.65, 0.45]
    mass: 0.01
  - id: croissant_1
    label: croissant
    shape: ellipsoid
    size: [0.12, 0.06, 0.04]
    pose: [-0.13, 0.19, 0]
    z: 0.02
    "on": tray
    color: [0.85, 0.60, 0.25]
    mass: 0.05
  - id: croissant_2
    label: croissant
    shape: ellipsoid
    size: [0.12, 0.06, 0.04]
    pose: [-0.13, 0.09, 0]
    z: 0.02
    "on": tray
    color: [0.85, 0.60, 0.25]
    mass: 0.05
  - id: receipt
    label: receipt
    shape: box                     # the printed bill, paper
    size: [0.07, 0.13, 0.001]
    pose: [-0.30, 0.065, 0]
    z: 0.02
    "on": tray
    color: [1.0, 1.0, 1.0]
    mass: 0.002
  - id: tip_jar
    label: tip jar
    shape: cylinder
    size: [0.11, 0.11, 0.14]
    pose: [0.05, 0.19, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.85, 0.92, 0.95]
    mass: 0.4
  - id: bread_basket
    label: bread basket
    shape: box                     # rectangular wicker bread basket, empty
    size: [0.25, 0.16, 0.08]
    pose: [0.26, 0.17, 0]
    support: true
    container: true
    wall: 0.006
    color: [0.70, 0.52, 0.30]
    mass: 0.3
  - id: bowl
    label: bowl
    shape: cylinder                # round glass bowl, empty
    size: [0.17, 0.17, 0.07]
    pose: [0.19, -0.17, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.85, 0.92, 0.95]
    mass: 0.5
  - id: lemon_1
    label: lemon
    shape: ellipsoid
    size: [0.07, 0.055, 0.055]
    pose: [0.33, -0.21, 0]
    color: [0.98, 0.90, 0.20]
    mass: 0.1
  - id: lemon_2
    label: lemon
    shape: ellipsoid
    size: [0.07, 0.055, 0.055]
    pose: [0.34, -0.10, 40]
    color: [0.98, 0.90, 0.20]
    mass: 0.1
  - id: mug_white
    label: mug
    shape: cylinder
    size: [0.085, 0.085, 0.095]
    pose: [-0.09, -0.18, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.95, 0.95, 0.95]
    mass: 0.3
  - id: mug_blue
    label: mug
    shape: cylinder
    size: [0.085, 0.085, 0.095]
    pose: [0.05, -0.18, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.15, 0.30, 0.70]
    mass: 0.3
  # cutlery row, each lying along y, about 2-2.5 cm apart
  - id: knife
    label: knife
    shape: box
    size: [0.21, 0.02, 0.01]
    pose: [-0.34, -0.14, 90]
    color: [0.75, 0.75, 0.78]
    mass: 0.05
  - id: fork
    label: fork
    shape: box
    size: [0.19, 0.025, 0.015]
    pose: [-0.29, -0.14, 90]
    color: [0.75, 0.75, 0.78]
    mass: 0.04
  - id: spoon
    label: spoon
    shape: box
    size: [0.18, 0.04, 0.015]
    pose: [-0.235, -0.14, 90]
    color: [0.75, 0.75, 0.78]
    mass: 0.04
  - id: tongs
    label: tongs
    shape: box                     # pastry tongs, closed
    size: [0.20, 0.04, 0.03]
    pose: [-0.175, -0.14, 90]
    color: [0.70, 0.70, 0.72]
    mass: 0.08
