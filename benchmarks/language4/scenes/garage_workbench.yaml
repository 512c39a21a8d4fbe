name: garage_workbench
# A garage workbench in the middle of fixing a shelf.
workspace: {size: [0.80, 0.55]}
objects:
  - id: toolbox
    label: toolbox
    shape: box
    size: [0.40, 0.20, 0.15]
    pose: [-0.18, 0.17, 0]
    support: true
    container: true
    wall: 0.01
    color: [0.80, 0.10, 0.10]
  - id: drill
    label: drill
    shape: box
    size: [0.22, 0.08, 0.20]
    pose: [0.20, 0.22, 0]
    mass: 1.3
    color: [0.20, 0.60, 0.25]
  - id: jar_1
    label: jar
    shape: cylinder
    size: [0.08, 0.08, 0.10]          # screws
    pose: [0.17, 0.10, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.85, 0.90, 0.92]
  - id: jar_2
    label: jar
    shape: cylinder
    size: [0.08, 0.08, 0.10]          # nails
    pose: [0.32, -0.06, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.85, 0.90, 0.92]
  - id: tape_measure
    label: tape measure
    shape: box
    size: [0.07, 0.07, 0.045]
    pose: [0.32, 0.06, 0]
    color: [0.98, 0.80, 0.10]
  - id: screwdriver_1
    label: screwdriver
    shape: box
    size: [0.20, 0.03, 0.03]
    pose: [0.02, 0.04, 0]
    color: [0.85, 0.15, 0.15]
  - id: tray
    label: tray
    shape: box
    size: [0.25, 0.15, 0.02]          # magnetic parts tray
    pose: [-0.22, -0.06, 0]
    support: true
    color: [0.50, 0.50, 0.52]
  - id: wrench
    label: wrench
    shape: box
    size: [0.18, 0.04, 0.01]
    pose: [-0.24, -0.03, 0]
    z: 0.02
    "on": tray
    color: [0.75, 0.75, 0.78]
  - id: screwdriver_2
    label: screwdriver
    shape: box
    size: [0.15, 0.025, 0.025]
    pose: [-0.22, -0.10, 0]
    z: 0.02
    "on": tray
    color: [0.98, 0.85, 0.10]
  - id: hammer
    label: hammer
    shape: box
    size: [0.30, 0.09, 0.035]
    pose: [-0.20, -0.21, 0]
    mass: 0.6
    color: [0.45, 0.30, 0.20]
  - id: utility_knife
    label: utility knife
    shape: box
    size: [0.15, 0.03, 0.02]
    pose: [-0.02, -0.19, 90]
    color: [1.00, 0.55, 0.10]
  - id: rag
    label: rag
    shape: box
    size: [0.22, 0.20, 0.004]         # oily shop rag spread flat
    pose: [0.12, -0.16, 0]
    support: true
    color: [0.70, 0.20, 0.20]
  - id: pliers
    label: pliers
    shape: box
    size: [0.17, 0.06, 0.02]
    pose: [0.12, -0.12, 0]
    z: 0.004
    "on": rag
    color: [0.15, 0.35, 0.80]
