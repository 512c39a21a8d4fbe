name: toddler_toy_table
# A low play table: a sand bucket, a play-kitchen pot, three nesting cups, wooden blocks of
# three sizes, a ball, a rubber duck, toy food, a dump truck and three little cars parked
# side by side.
workspace: {size: [0.80, 0.55]}
objects:
  - id: toy_bucket
    label: bucket
    shape: cylinder
    size: [0.16, 0.16, 0.14]
    pose: [-0.30, 0.17, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.90, 0.15, 0.15]
    mass: 0.15
  - id: toy_pot
    label: pot
    shape: cylinder                # play-kitchen cooking pot
    size: [0.16, 0.16, 0.09]
    pose: [-0.10, 0.17, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.80, 0.80, 0.85]
    mass: 0.2
  - id: cup_blue
    label: cup
    shape: cylinder                # biggest nesting cup
    size: [0.11, 0.11, 0.075]
    pose: [0.07, 0.19, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.15, 0.35, 0.85]
    mass: 0.03
  - id: cup_green
    label: cup
    shape: cylinder
    size: [0.095, 0.095, 0.07]
    pose: [0.19, 0.19, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.20, 0.70, 0.30]
    mass: 0.025
  - id: cup_yellow
    label: cup
    shape: cylinder                # smallest nesting cup
    size: [0.08, 0.08, 0.065]
    pose: [0.30, 0.19, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.98, 0.85, 0.15]
    mass: 0.02
  - id: block_big
    label: block
    shape: box
    size: [0.08, 0.08, 0.08]
    pose: [-0.30, 0.00, 0]
    color: [0.85, 0.15, 0.15]
    mass: 0.25
  - id: block_medium
    label: block
    shape: box
    size: [0.06, 0.06, 0.06]
    pose: [-0.18, 0.00, 10]
    color: [0.15, 0.35, 0.85]
    mass: 0.11
  - id: block_small
    label: block
    shape: box
    size: [0.04, 0.04, 0.04]
    pose: [-0.08, 0.00, 0]
    color: [0.98, 0.85, 0.15]
    mass: 0.035
  - id: ball
    label: ball
    shape: ellipsoid
    size: [0.07, 0.07, 0.07]
    pose: [0.02, 0.02, 0]
    color: [0.98, 0.55, 0.10]
    mass: 0.05
  - id: duck
    label: duck
    shape: ellipsoid               # rubber duck
    size: [0.09, 0.07, 0.08]
    pose: [0.14, 0.03, 0]
    color: [0.98, 0.90, 0.10]
    mass: 0.04
  - id: dump_truck
    label: truck
    shape: box                     # plastic dump truck
    size: [0.22, 0.10, 0.10]
    pose: [0.26, -0.18, 0]
    color: [0.98, 0.80, 0.10]
    mass: 0.35
  - id: carrot
    label: carrot
    shape: ellipsoid               # toy carrot
    size: [0.12, 0.03, 0.03]
    pose: [-0.02, -0.15, 0]
    color: [0.98, 0.50, 0.10]
    mass: 0.02
  - id: tomato
    label: tomato
    shape: ellipsoid               # toy tomato
    size: [0.05, 0.05, 0.045]
    pose: [0.08, -0.21, 0]
    color: [0.90, 0.10, 0.10]
    mass: 0.02
  # three toy cars parked side by side, 2.5 cm apart, noses pointing away
  - id: car_red
    label: car
    shape: box
    size: [0.08, 0.04, 0.035]
    pose: [-0.30, -0.17, 90]
    color: [0.90, 0.10, 0.10]
    mass: 0.06
  - id: car_blue
    label: car
    shape: box
    size: [0.08, 0.04, 0.035]
    pose: [-0.235, -0.17, 90]
    color: [0.15, 0.35, 0.85]
    mass: 0.06
  - id: car_green
    label: car
    shape: box
    size: [0.08, 0.04, 0.035]
    pose: [-0.17, -0.17, 90]
    color: [0.20, 0.70, 0.30]
    mass: 0.06
