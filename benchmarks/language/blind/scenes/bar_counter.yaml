# A home bar counter while someone mixes drinks for guests.
name: bar_counter
workspace: {size: [0.80, 0.55]}
objects:
  - id: wine_glass
    label: wine glass
    shape: cylinder
    size: [0.08, 0.08, 0.20]
    pose: [-0.32, 0.17, 0]
    stackable: false
    color: [0.92, 0.95, 0.97]
    mass: 0.15
  - id: tumbler_1
    label: tumbler
    shape: cylinder
    size: [0.085, 0.085, 0.09]
    pose: [-0.20, 0.18, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.25, 0.45, 0.85]     # blue glass
    mass: 0.25
  - id: tumbler_2
    label: tumbler
    shape: cylinder
    size: [0.085, 0.085, 0.09]
    pose: [-0.05, -0.05, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.90, 0.93, 0.95]     # clear glass
    mass: 0.25
  - id: pint_glass
    label: pint glass
    shape: cylinder
    size: [0.09, 0.09, 0.15]
    pose: [-0.32, 0.03, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.90, 0.93, 0.95]
    mass: 0.35
  - id: coaster_1
    label: coaster
    shape: cylinder
    size: [0.10, 0.10, 0.006]
    pose: [-0.07, 0.08, 0]
    support: true
    color: [0.72, 0.55, 0.38]     # cork
  - id: coaster_2
    label: coaster
    shape: cylinder
    size: [0.10, 0.10, 0.006]
    pose: [0.06, 0.08, 0]
    support: true
    color: [0.72, 0.55, 0.38]
  - id: beer_bottle
    label: bottle
    shape: cylinder
    size: [0.065, 0.065, 0.24]
    pose: [0.04, 0.21, 0]
    stackable: false
    color: [0.45, 0.25, 0.08]     # brown glass
    mass: 0.55
  - id: soda_can
    label: can
    shape: cylinder
    size: [0.066, 0.066, 0.122]
    pose: [0.14, 0.21, 0]
    color: [0.85, 0.10, 0.10]     # red
    mass: 0.37
  - id: tonic_can
    label: can
    shape: cylinder
    size: [0.066, 0.066, 0.122]
    pose: [0.24, 0.21, 0]
    color: [0.80, 0.80, 0.82]     # silver
    mass: 0.37
  - id: cocktail_shaker
    label: cocktail shaker
    shape: cylinder
    size: [0.09, 0.09, 0.22]
    pose: [0.34, 0.16, 0]
    stackable: false
    color: [0.75, 0.76, 0.78]
    mass: 0.40
  - id: tray
    label: tray
    shape: box
    size: [0.36, 0.22, 0.02]
    pose: [0.20, -0.14, 0]
    support: true
    color: [0.10, 0.10, 0.10]
    mass: 0.60
  - id: cutting_board
    label: cutting board
    shape: box
    size: [0.26, 0.16, 0.02]
    pose: [-0.24, -0.17, 0]
    support: true
    color: [0.70, 0.52, 0.30]
    mass: 0.50
  - id: knife
    label: knife
    shape: box
    size: [0.20, 0.025, 0.02]
    pose: [-0.24, -0.13, 0]
    z: 0.02
    "on": cutting_board
    color: [0.15, 0.15, 0.15]
    mass: 0.08
  - id: lime
    label: lime
    shape: ellipsoid
    size: [0.055, 0.048, 0.048]
    pose: [-0.20, -0.20, 0]
    z: 0.02
    "on": cutting_board
    color: [0.40, 0.75, 0.20]
    mass: 0.07
