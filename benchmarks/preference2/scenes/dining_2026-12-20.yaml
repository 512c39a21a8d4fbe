recorded: 2026-12-20
workspace: {size: [0.8, 0.55]}
objects:
  - id: plate
    label: plate
    shape: cylinder
    size: [0.27, 0.27, 0.025]
    pose: [0.0, -0.1, 0]
    support: true
    color: [0.97, 0.97, 0.95]
    mass: 0.6
  - id: napkin
    label: napkin
    shape: box
    size: [0.2, 0.1, 0.012]
    pose: [-0.2, -0.1, 90]
    color: [0.7, 0.1, 0.15]
    mass: 0.03
    friction: 0.9
  - id: fork
    label: fork
    shape: box
    size: [0.19, 0.025, 0.015]
    pose: [-0.2, -0.1, 90]
    z: 0.012
    "on": napkin
    color: [0.8, 0.8, 0.82]
    mass: 0.05
  - id: knife
    label: knife
    shape: box
    size: [0.22, 0.02, 0.012]
    pose: [0.16, -0.1, 90]
    color: [0.8, 0.8, 0.82]
    mass: 0.07
  - id: spoon
    label: spoon
    shape: box
    size: [0.17, 0.035, 0.015]
    pose: [0.21, -0.1, 90]
    color: [0.8, 0.8, 0.82]
    mass: 0.04
  - id: water_glass
    label: water glass
    shape: cylinder
    size: [0.075, 0.075, 0.12]
    pose: [0.165, 0.08, 0]
    color: [0.85, 0.92, 0.95]
    mass: 0.25
  - id: salt_shaker
    label: salt shaker
    shape: cylinder
    size: [0.04, 0.04, 0.09]
    pose: [-0.025, 0.1, 0]
    color: [0.97, 0.97, 0.97]
    mass: 0.08
  - id: pepper_shaker
    label: pepper shaker
    shape: cylinder
    size: [0.04, 0.04, 0.09]
    pose: [0.025, 0.1, 0]
    color: [0.1, 0.1, 0.1]
    mass: 0.08
