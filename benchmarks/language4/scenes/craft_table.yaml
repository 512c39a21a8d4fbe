name: craft_table
# A child's craft table after an afternoon of drawing and pom-pom gluing.
workspace: {size: [0.80, 0.55]}
objects:
  - id: paper
    label: paper
    shape: box
    size: [0.297, 0.21, 0.0005]      # an A4 sheet lying flat: a support, cannot be picked
    pose: [-0.22, -0.13, 0]
    support: true
    color: [0.97, 0.97, 0.95]
  - id: crayon_1
    label: crayon
    shape: box
    size: [0.09, 0.012, 0.012]
    pose: [-0.27, -0.09, 0]
    z: 0.0005
    "on": paper
    color: [0.85, 0.10, 0.10]
  - id: tray
    label: tray
    shape: box
    size: [0.30, 0.20, 0.015]
    pose: [-0.22, 0.15, 0]
    support: true
    color: [0.60, 0.80, 0.95]
  - id: crayon_2
    label: crayon
    shape: box
    size: [0.09, 0.012, 0.012]
    pose: [-0.30, 0.20, 0]
    z: 0.015
    "on": tray
    color: [0.10, 0.25, 0.85]
  - id: pompom_1
    label: pom pom
    shape: ellipsoid
    size: [0.035, 0.035, 0.03]
    pose: [-0.14, 0.11, 0]
    z: 0.015
    "on": tray
    color: [0.98, 0.45, 0.70]
  - id: bowl
    label: bowl
    shape: cylinder
    size: [0.10, 0.10, 0.05]
    pose: [0.30, -0.17, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.20, 0.70, 0.30]
  - id: pompom_2
    label: pom pom
    shape: ellipsoid
    size: [0.05, 0.05, 0.045]
    pose: [0.30, -0.17, 0]
    z: 0.005
    "on": bowl
    color: [0.98, 0.45, 0.70]
  - id: glue_stick
    label: glue stick
    shape: cylinder
    size: [0.03, 0.03, 0.09]
    pose: [0.02, -0.19, 0]
    color: [0.55, 0.25, 0.75]
  - id: scissors
    label: scissors
    shape: box
    size: [0.13, 0.06, 0.012]
    pose: [0.14, -0.15, 0]
    color: [1.00, 0.55, 0.10]
  - id: cup_1
    label: cup
    shape: cylinder
    size: [0.07, 0.07, 0.08]
    pose: [0.02, 0.06, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.98, 0.85, 0.15]
  - id: cup_2
    label: cup
    shape: cylinder
    size: [0.07, 0.07, 0.08]
    pose: [0.13, 0.06, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.90, 0.15, 0.15]
  - id: cup_3
    label: cup
    shape: cylinder
    size: [0.085, 0.085, 0.10]
    pose: [0.28, 0.17, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.95, 0.95, 0.95]
  - id: crayon_3
    label: crayon
    shape: box
    size: [0.09, 0.012, 0.012]
    pose: [0.33, -0.02, 90]
    color: [0.15, 0.65, 0.20]
