name: tea_for_guests
# Tea set out for guests: teapot, milk jug and sugar bowl on a silver tray, one white cup
# already on its saucer, a second saucer still empty, two loose cups, two teaspoons (one
# silver, one gold) and a muffin on a cake plate.
workspace: {size: [0.80, 0.55]}
objects:
  - id: tray
    label: tray
    shape: box
    size: [0.42, 0.28, 0.02]
    pose: [-0.16, 0.12, 0]
    support: true
    color: [0.78, 0.78, 0.80]
    mass: 0.8
  - id: teapot
    label: teapot
    shape: ellipsoid
    size: [0.17, 0.10, 0.13]
    pose: [-0.25, 0.16, 0]
    z: 0.02
    "on": tray
    color: [0.95, 0.95, 0.97]
    mass: 0.7
  - id: milk_jug
    label: milk jug
    shape: cylinder
    size: [0.07, 0.07, 0.10]
    pose: [-0.10, 0.19, 0]
    z: 0.02
    "on": tray
    stackable: false
    color: [0.95, 0.95, 0.97]
    mass: 0.25
  - id: sugar_bowl
    label: sugar bowl
    shape: cylinder
    size: [0.09, 0.09, 0.07]
    pose: [0.0, 0.19, 0]
    z: 0.02
    "on": tray
    support: true
    container: true
    wall: 0.004
    color: [0.95, 0.95, 0.97]
    mass: 0.25
  - id: saucer_1
    label: saucer
    shape: cylinder
    size: [0.14, 0.14, 0.015]
    pose: [0.16, 0.15, 0]
    support: true
    color: [0.96, 0.96, 0.96]
    mass: 0.15
  - id: cup_1
    label: cup
    shape: cylinder
    size: [0.085, 0.085, 0.065]
    pose: [0.16, 0.15, 0]
    z: 0.015
    "on": saucer_1
    support: true
    container: true
    wall: 0.004
    color: [0.96, 0.96, 0.96]
    mass: 0.2
  - id: saucer_2
    label: saucer
    shape: cylinder
    size: [0.14, 0.14, 0.015]
    pose: [0.32, 0.15, 0]
    support: true
    color: [0.96, 0.96, 0.96]
    mass: 0.15
  - id: cup_2
    label: cup
    shape: cylinder
    size: [0.085, 0.085, 0.065]
    pose: [0.16, -0.05, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.96, 0.96, 0.96]
    mass: 0.2
  - id: cup_3
    label: cup
    shape: cylinder
    size: [0.085, 0.085, 0.065]
    pose: [0.30, -0.05, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.25, 0.40, 0.80]
    mass: 0.2
  - id: teaspoon_1
    label: teaspoon
    shape: box
    size: [0.13, 0.025, 0.015]
    pose: [0.05, -0.17, 0]
    stackable: false
    color: [0.80, 0.80, 0.82]
    mass: 0.02
  - id: teaspoon_2
    label: teaspoon
    shape: box
    size: [0.13, 0.025, 0.015]
    pose: [0.24, -0.22, 0]
    stackable: false
    color: [0.85, 0.68, 0.25]
    mass: 0.02
  - id: cake_plate
    label: cake plate
    shape: cylinder
    size: [0.24, 0.24, 0.02]
    pose: [-0.24, -0.15, 0]
    support: true
    color: [0.82, 0.92, 0.80]
    mass: 0.5
  - id: muffin
    label: muffin
    shape: ellipsoid
    size: [0.07, 0.07, 0.06]
    pose: [-0.24, -0.15, 0]
    z: 0.02
    "on": cake_plate
    color: [0.55, 0.35, 0.18]
    mass: 0.08
