name: place_setting
# Laying the table: a dinner plate, a cutting board and a glass at the back; knife,
# fork and spoon lie side by side in front, 2.0 cm and 2.5 cm apart.
workspace: {size: [0.80, 0.55]}
objects:
  - id: plate
    label: plate
    shape: cylinder
    size: [0.26, 0.26, 0.02]
    pose: [0.10, 0.10, 0]
    support: true
    color: [0.96, 0.96, 0.94]
    mass: 0.60
  - id: board
    label: board
    shape: box
    size: [0.28, 0.18, 0.015]         # wooden cutting board
    pose: [-0.24, 0.12, 0]
    support: true
    color: [0.80, 0.62, 0.40]
    mass: 0.50
  - id: glass
    label: glass
    shape: cylinder
    size: [0.07, 0.07, 0.12]
    pose: [0.32, 0.21, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.85, 0.92, 0.95]
    mass: 0.20
  - id: knife
    label: knife
    shape: box
    size: [0.21, 0.02, 0.015]
    pose: [-0.12, -0.15, 90]
    color: [0.75, 0.75, 0.78]
    mass: 0.07
  - id: fork
    label: fork
    shape: box
    size: [0.19, 0.025, 0.015]
    pose: [-0.0775, -0.15, 90]        # 2.0 cm right of the knife
    color: [0.75, 0.75, 0.78]
    mass: 0.05
  - id: spoon
    label: spoon
    shape: box
    size: [0.18, 0.04, 0.02]
    pose: [-0.02, -0.15, 90]          # 2.5 cm right of the fork
    color: [0.75, 0.75, 0.78]
    mass: 0.05
