name: candle_shop
# Candle shop display: a wooden board with three tealights in a tight row and a small red
# pillar candle, a big cream pillar candle, a glass dome, a heavy glass jar candle, a purple
# ball candle, a gift box, a cork coaster and a matchbox.
workspace: {size: [0.80, 0.55]}
objects:
  - id: board
    label: board
    shape: box
    size: [0.30, 0.20, 0.02]
    pose: [-0.20, -0.12, 0]
    support: true
    color: [0.65, 0.45, 0.25]
    mass: 0.9
    friction: 0.5        # oiled oak
  - id: tealight_1
    label: tealight
    shape: cylinder
    size: [0.038, 0.038, 0.016]
    pose: [-0.30, -0.10, 0]
    z: 0.02
    "on": board
    color: [0.95, 0.95, 0.92]
    mass: 0.015
    friction: 0.4        # aluminium cup
  - id: tealight_2
    label: tealight
    shape: cylinder
    size: [0.038, 0.038, 0.016]
    pose: [-0.255, -0.10, 0]
    z: 0.02
    "on": board
    color: [0.2, 0.3, 0.85]
    mass: 0.015
    friction: 0.4
  - id: tealight_3
    label: tealight
    shape: cylinder
    size: [0.038, 0.038, 0.016]
    pose: [-0.21, -0.10, 0]
    z: 0.02
    "on": board
    color: [0.95, 0.95, 0.92]
    mass: 0.015
    friction: 0.4
  - id: pillar_small
    label: pillar candle
    shape: cylinder
    size: [0.07, 0.07, 0.10]
    pose: [-0.12, -0.12, 0]
    z: 0.02
    "on": board
    color: [0.8, 0.1, 0.1]
    mass: 0.35
    friction: 0.35       # wax
  - id: pillar_big
    label: pillar candle
    shape: cylinder
    size: [0.15, 0.15, 0.15]
    pose: [0.28, 0.17, 0]
    color: [0.95, 0.9, 0.75]
    mass: 2.4
    friction: 0.35
  - id: glass_dome
    label: dome
    shape: cylinder
    size: [0.12, 0.12, 0.18]
    pose: [0.08, 0.18, 0]
    stackable: false
    color: [0.9, 0.95, 1.0]
    mass: 0.6
    friction: 0.25
  - id: jar_candle
    label: jar candle
    shape: cylinder
    size: [0.10, 0.10, 0.11]
    pose: [-0.10, 0.16, 0]
    color: [0.85, 0.55, 0.2]
    mass: 1.1            # thick glass jar with 500 g of wax
    friction: 0.25       # glass
  - id: ball_candle
    label: ball candle
    shape: ellipsoid
    size: [0.08, 0.08, 0.08]
    pose: [-0.28, 0.16, 0]
    color: [0.5, 0.2, 0.6]
    mass: 0.25
    friction: 0.35
  - id: gift_box
    label: gift box
    shape: box
    size: [0.18, 0.12, 0.07]
    pose: [0.22, -0.12, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.95, 0.95, 0.95]
    mass: 0.15
    friction: 0.5
  - id: coaster
    label: coaster
    shape: cylinder
    size: [0.10, 0.10, 0.006]
    pose: [0.02, -0.02, 0]
    color: [0.75, 0.6, 0.4]
    mass: 0.02
    friction: 0.8        # cork
  - id: matchbox
    label: matchbox
    shape: box
    size: [0.055, 0.035, 0.016]
    pose: [0.34, -0.22, 0]
    color: [0.9, 0.8, 0.3]
    mass: 0.02
    friction: 0.5
