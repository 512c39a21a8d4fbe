name: blocks
# Play table: three wooden blocks of different sizes, three gift boxes (the small one
# sits on the middle one), three thick wooden coasters and a tennis ball.
workspace: {size: [0.80, 0.55]}
objects:
  - id: block_big
    label: block
    shape: box
    size: [0.08, 0.08, 0.08]
    pose: [-0.25, 0.12, 0]
    color: [0.20, 0.65, 0.25]
    mass: 0.30
  - id: block_blue
    label: block
    shape: box
    size: [0.06, 0.06, 0.06]
    pose: [-0.12, 0.12, 0]
    color: [0.15, 0.30, 0.85]
    mass: 0.13
  - id: block_small
    label: block
    shape: box
    size: [0.04, 0.04, 0.04]
    pose: [0.095, 0.12, 0]
    color: [0.95, 0.85, 0.10]
    mass: 0.04
  - id: box_big
    label: box
    shape: box
    size: [0.10, 0.10, 0.06]
    pose: [-0.26, -0.10, 0]
    color: [0.80, 0.20, 0.20]
    mass: 0.10
  - id: box_mid
    label: box
    shape: box
    size: [0.08, 0.08, 0.05]
    pose: [-0.12, -0.10, 0]
    color: [0.95, 0.95, 0.95]
    mass: 0.07
  - id: box_small
    label: box
    shape: box
    size: [0.06, 0.06, 0.04]
    pose: [-0.12, -0.10, 0]
    z: 0.05
    "on": box_mid
    color: [0.60, 0.30, 0.70]
    mass: 0.05
  - id: coaster_1
    label: coaster
    shape: cylinder
    size: [0.10, 0.10, 0.018]         # thick wooden slice
    pose: [0.12, -0.12, 0]
    support: true
    color: [0.70, 0.52, 0.35]
    mass: 0.08
  - id: coaster_2
    label: coaster
    shape: cylinder
    size: [0.10, 0.10, 0.018]
    pose: [0.24, -0.12, 0]
    support: true
    color: [0.70, 0.52, 0.35]
    mass: 0.08
  - id: coaster_3
    label: coaster
    shape: cylinder
    size: [0.10, 0.10, 0.018]
    pose: [0.30, 0.05, 0]
    support: true
    color: [0.70, 0.52, 0.35]
    mass: 0.08
  - id: ball
    label: ball
    shape: ellipsoid
    size: [0.065, 0.065, 0.065]
    pose: [0.20, 0.15, 0]
    color: [0.80, 0.90, 0.20]
    mass: 0.06
