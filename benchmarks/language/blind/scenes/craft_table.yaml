# A crafts afternoon: knitting and painting things spread over a table.
name: craft_table
workspace: {size: [0.80, 0.55]}
objects:
  - id: cutting_mat
    label: cutting mat
    shape: box
    size: [0.30, 0.22, 0.003]
    pose: [-0.20, -0.12, 0]
    support: true
    color: [0.10, 0.45, 0.30]
  - id: craft_knife
    label: craft knife
    shape: box
    size: [0.15, 0.02, 0.015]
    pose: [-0.25, -0.19, 0]
    z: 0.003
    "on": cutting_mat
    color: [0.95, 0.80, 0.10]     # yellow handle
    mass: 0.03
  - id: scissors
    label: scissors
    shape: box
    size: [0.17, 0.07, 0.015]
    pose: [-0.15, -0.08, 0]
    z: 0.003
    "on": cutting_mat
    color: [0.95, 0.45, 0.10]     # orange handles
    mass: 0.06
  - id: paintbrush
    label: paintbrush
    shape: box
    size: [0.18, 0.02, 0.02]
    pose: [0.00, -0.12, 90]
    color: [0.60, 0.35, 0.15]
    mass: 0.02
  - id: yarn_1
    label: ball of yarn
    shape: ellipsoid
    size: [0.09, 0.09, 0.08]
    pose: [-0.33, 0.17, 0]
    color: [0.80, 0.10, 0.15]     # red
    mass: 0.10
  - id: yarn_2
    label: ball of yarn
    shape: ellipsoid
    size: [0.09, 0.09, 0.08]
    pose: [-0.22, 0.18, 0]
    color: [0.15, 0.30, 0.80]     # blue
    mass: 0.10
  - id: yarn_3
    label: ball of yarn
    shape: ellipsoid
    size: [0.07, 0.07, 0.06]
    pose: [0.00, 0.10, 0]
    color: [0.55, 0.55, 0.55]     # grey, smaller
    mass: 0.05
  - id: glue_stick
    label: glue stick
    shape: cylinder
    size: [0.03, 0.03, 0.10]
    pose: [-0.06, 0.06, 0]
    color: [0.55, 0.20, 0.65]     # purple
    mass: 0.03
  - id: basket
    label: basket
    shape: box
    size: [0.30, 0.20, 0.10]
    pose: [0.22, 0.14, 0]
    support: true
    container: true
    wall: 0.01
    color: [0.75, 0.60, 0.35]     # wicker
    mass: 0.40
  - id: tape_measure
    label: tape measure
    shape: box
    size: [0.07, 0.07, 0.045]
    pose: [0.33, 0.00, 0]
    color: [0.95, 0.85, 0.10]     # yellow
    mass: 0.20
  - id: sewing_tin
    label: sewing tin
    shape: cylinder
    size: [0.22, 0.22, 0.07]
    pose: [0.28, -0.165, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.20, 0.35, 0.60]
    mass: 0.30
  - id: paint_pot_1
    label: paint pot
    shape: cylinder
    size: [0.05, 0.05, 0.05]
    pose: [0.07, -0.20, 0]
    color: [0.85, 0.10, 0.10]     # red
    mass: 0.08
  - id: paint_pot_2
    label: paint pot
    shape: cylinder
    size: [0.05, 0.05, 0.05]
    pose: [0.13, -0.20, 0]
    color: [0.10, 0.65, 0.20]     # green
    mass: 0.08
  - id: paint_pot_3
    label: paint pot
    shape: cylinder
    size: [0.05, 0.05, 0.05]
    pose: [0.10, -0.12, 0]
    color: [0.97, 0.97, 0.97]     # white
    mass: 0.08
