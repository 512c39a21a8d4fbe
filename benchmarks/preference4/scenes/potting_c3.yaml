# Both seed packets have been moved to the right.
name: potting_c3
workspace: {size: [0.8, 0.55]}
objects:
  - id: soil_bag
    label: soil bag
    shape: box
    size: [0.28, 0.17, 0.12]
    pose: [-0.24, 0.165, 0.0]
    color: [0.35, 0.25, 0.15]
    mass: 5.0
  - id: gloves
    label: gloves
    shape: box
    size: [0.2, 0.1, 0.03]
    pose: [-0.24, 0.165, 0.0]
    z: 0.12
    "on": soil_bag
    color: [0.3, 0.6, 0.3]
    mass: 0.1
  - id: pot_1
    label: pot
    shape: cylinder
    size: [0.09, 0.09, 0.08]
    pose: [0.0, 0.2, 0.0]
    support: true
    container: true
    wall: 0.008
    color: [0.78, 0.42, 0.28]
  - id: pot_2
    label: pot
    shape: cylinder
    size: [0.09, 0.09, 0.08]
    pose: [0.11, 0.2, 0.0]
    support: true
    container: true
    wall: 0.008
    color: [0.78, 0.42, 0.28]
  - id: pot_3
    label: pot
    shape: cylinder
    size: [0.09, 0.09, 0.08]
    pose: [0.22, 0.2, 0.0]
    support: true
    container: true
    wall: 0.008
    color: [0.78, 0.42, 0.28]
  - id: caddy
    label: tool caddy
    shape: box
    size: [0.34, 0.2, 0.08]
    pose: [-0.22, -0.14, 0.0]
    support: true
    container: true
    wall: 0.006
    color: [0.2, 0.35, 0.6]
  - id: trowel
    label: trowel
    shape: box
    size: [0.28, 0.08, 0.04]
    pose: [-0.22, -0.185, 0.0]
    z: 0.006
    "on": caddy
    color: [0.6, 0.6, 0.62]
    mass: 0.25
  - id: hand_fork
    label: hand fork
    shape: box
    size: [0.26, 0.07, 0.035]
    pose: [-0.22, -0.09, 0.0]
    z: 0.006
    "on": caddy
    color: [0.55, 0.55, 0.58]
    mass: 0.2
  - id: pruners
    label: pruners
    shape: box
    size: [0.2, 0.06, 0.025]
    pose: [0.08, -0.2, 0.0]
    color: [0.85, 0.1, 0.1]
  - id: twine
    label: twine
    shape: cylinder
    size: [0.09, 0.09, 0.07]
    pose: [0.3, -0.08, 0.0]
    color: [0.3, 0.55, 0.2]
  - id: plant_labels
    label: plant labels
    shape: box
    size: [0.12, 0.03, 0.02]
    pose: [0.32, -0.2, 0.0]
    color: [1.0, 1.0, 1.0]
  - id: seed_packet_1
    label: seed packet
    shape: box
    size: [0.08, 0.12, 0.002]
    pose: [0.22, 0.07, 0.0]
    color: [0.9, 0.6, 0.2]
  - id: seed_packet_2
    label: seed packet
    shape: box
    size: [0.08, 0.12, 0.002]
    pose: [0.33, 0.07, 0.0]
    color: [0.4, 0.7, 0.9]
