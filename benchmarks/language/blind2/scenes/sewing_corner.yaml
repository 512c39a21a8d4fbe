name: sewing_corner
# A knitting and sewing corner: a wicker knitting basket with one ball of yarn already in it,
# two more balls of yarn, four spools of thread, a button tin, a tape measure and a folded
# piece of fabric.
workspace: {size: [0.70, 0.50]}
objects:
  - id: basket
    label: knitting basket
    shape: box
    size: [0.30, 0.20, 0.14]
    pose: [-0.19, 0.14, 0]
    support: true
    container: true
    wall: 0.01
    color: [0.70, 0.55, 0.35]
    mass: 0.6
  - id: yarn_ball_3
    label: ball of yarn
    shape: ellipsoid
    size: [0.08, 0.08, 0.07]
    pose: [-0.285, 0.185, 0]
    z: 0.01
    "on": basket
    color: [0.95, 0.92, 0.82]
    mass: 0.1
  - id: yarn_ball_1
    label: ball of yarn
    shape: ellipsoid
    size: [0.09, 0.09, 0.08]
    pose: [0.05, 0.17, 0]
    color: [0.85, 0.10, 0.15]
    mass: 0.1
  - id: yarn_ball_2
    label: ball of yarn
    shape: ellipsoid
    size: [0.065, 0.065, 0.06]
    pose: [0.16, 0.17, 0]
    color: [0.15, 0.30, 0.80]
    mass: 0.05
  - id: pincushion
    label: pincushion
    shape: cylinder
    size: [0.07, 0.07, 0.04]
    pose: [0.27, 0.17, 0]
    stackable: false
    color: [0.85, 0.15, 0.15]
    mass: 0.05
  - id: scissors
    label: scissors
    shape: box
    size: [0.20, 0.08, 0.018]
    pose: [-0.20, -0.05, 0]
    stackable: false
    color: [0.95, 0.50, 0.10]
    mass: 0.12
  - id: button_tin
    label: button tin
    shape: cylinder
    size: [0.11, 0.11, 0.05]
    pose: [-0.22, -0.17, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.20, 0.40, 0.75]
    mass: 0.2
  - id: spool_1
    label: spool
    shape: cylinder
    size: [0.035, 0.035, 0.045]
    pose: [-0.01, -0.05, 0]
    color: [0.96, 0.96, 0.96]
    mass: 0.02
  - id: spool_2
    label: spool
    shape: cylinder
    size: [0.035, 0.035, 0.045]
    pose: [0.08, 0.01, 0]
    color: [0.20, 0.60, 0.30]
    mass: 0.02
  - id: spool_3
    label: spool
    shape: cylinder
    size: [0.035, 0.035, 0.045]
    pose: [0.17, -0.04, 0]
    color: [0.08, 0.08, 0.08]
    mass: 0.02
  - id: spool_4
    label: spool
    shape: cylinder
    size: [0.035, 0.035, 0.045]
    pose: [0.27, 0.03, 0]
    color: [0.20, 0.60, 0.30]
    mass: 0.02
  - id: tape_measure
    label: tape measure
    shape: box
    size: [0.065, 0.065, 0.025]
    pose: [0.0, -0.17, 0]
    color: [0.95, 0.85, 0.10]
    mass: 0.08
  - id: fabric
    label: fabric
    shape: box
    size: [0.20, 0.16, 0.03]
    pose: [0.18, -0.16, 0]
    support: true
    color: [0.92, 0.62, 0.72]
    mass: 0.3
