# A child's play table mid-afternoon: toys, play-doh and a snack corner.
name: kids_play_table
workspace: {size: [0.80, 0.55]}
objects:
  - id: toy_box
    label: toy box
    shape: box
    size: [0.30, 0.22, 0.14]
    pose: [0.24, 0.13, 0]
    support: true
    container: true
    wall: 0.01
    color: [0.95, 0.75, 0.20]
    mass: 0.90
  - id: plate
    label: plate
    shape: cylinder
    size: [0.20, 0.20, 0.015]
    pose: [-0.24, 0.10, 0]
    support: true
    color: [0.30, 0.55, 0.90]     # blue plastic kids' plate
    mass: 0.10
  - id: sippy_cup
    label: sippy cup
    shape: cylinder
    size: [0.07, 0.07, 0.12]
    pose: [-0.08, 0.17, 0]
    stackable: false
    color: [0.60, 0.35, 0.80]     # purple
    mass: 0.15
  - id: juice_box
    label: juice box
    shape: box
    size: [0.06, 0.04, 0.10]
    pose: [-0.08, 0.06, 0]
    color: [0.98, 0.55, 0.10]     # orange
    mass: 0.21
  - id: teddy_bear
    label: teddy bear
    shape: ellipsoid
    size: [0.11, 0.08, 0.14]
    pose: [0.025, 0.20, 0]
    color: [0.55, 0.35, 0.20]
    mass: 0.12
  - id: block_1
    label: block
    shape: box
    size: [0.04, 0.04, 0.04]
    pose: [-0.27, 0.08, 0]
    z: 0.015
    "on": plate
    color: [0.90, 0.15, 0.15]     # small red
    mass: 0.03
  - id: block_2
    label: block
    shape: box
    size: [0.06, 0.06, 0.06]
    pose: [-0.10, -0.12, 0]
    color: [0.15, 0.35, 0.90]     # medium blue
    mass: 0.08
  - id: block_3
    label: block
    shape: box
    size: [0.08, 0.08, 0.08]
    pose: [0.04, -0.20, 0]
    color: [0.15, 0.70, 0.25]     # large green
    mass: 0.18
  - id: playdoh_1
    label: play-doh
    shape: cylinder
    size: [0.06, 0.06, 0.07]
    pose: [0.00, 0.02, 0]
    color: [0.98, 0.90, 0.15]     # yellow tub
    mass: 0.14
  - id: playdoh_2
    label: play-doh
    shape: cylinder
    size: [0.06, 0.06, 0.07]
    pose: [0.17, -0.07, 0]
    color: [0.98, 0.50, 0.70]     # pink tub
    mass: 0.14
  - id: toy_car
    label: toy car
    shape: box
    size: [0.10, 0.05, 0.04]
    pose: [0.28, -0.08, 0]
    color: [0.85, 0.10, 0.10]     # red
    mass: 0.09
  - id: rubber_duck
    label: rubber duck
    shape: ellipsoid
    size: [0.08, 0.06, 0.07]
    pose: [0.30, -0.20, 0]
    color: [0.98, 0.85, 0.10]
    mass: 0.03
  - id: crayons
    label: box of crayons
    shape: box
    size: [0.12, 0.09, 0.02]
    pose: [0.16, -0.22, 0]
    color: [0.20, 0.60, 0.30]
    mass: 0.12
