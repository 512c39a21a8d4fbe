name: chem_lab_bench
# A school chemistry bench: three beakers of different sizes (the smallest sits in the lab
# tray), two Erlenmeyer flasks (one holds a blue solution), two identical brown reagent
# bottles, a wash bottle, a Bunsen burner, a test-tube rack, safety goggles and a thin
# glass stirring rod.
workspace: {size: [0.75, 0.50]}
objects:
  - id: burner
    label: bunsen burner
    shape: cylinder
    size: [0.09, 0.09, 0.15]
    pose: [-0.28, 0.17, 0]
    stackable: false
    color: [0.20, 0.30, 0.70]
    mass: 0.6
  - id: rack
    label: test-tube rack
    shape: box
    size: [0.20, 0.07, 0.08]
    pose: [-0.08, 0.19, 0]
    stackable: false
    color: [0.95, 0.95, 0.95]
    mass: 0.3
  - id: lab_tray
    label: lab tray
    shape: box
    size: [0.28, 0.20, 0.04]
    pose: [0.22, 0.13, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.80, 0.80, 0.80]
    mass: 0.4
  - id: beaker_3
    label: beaker
    shape: cylinder
    size: [0.05, 0.05, 0.07]
    pose: [0.14, 0.09, 0]
    z: 0.005
    "on": lab_tray
    support: true
    container: true
    wall: 0.002
    color: [0.85, 0.92, 0.95]
    mass: 0.05
  - id: beaker_1
    label: beaker
    shape: cylinder
    size: [0.09, 0.09, 0.125]
    pose: [-0.12, 0.02, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.85, 0.92, 0.95]
    mass: 0.15
  - id: beaker_2
    label: beaker
    shape: cylinder
    size: [0.07, 0.07, 0.095]
    pose: [0.03, 0.03, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.85, 0.92, 0.95]
    mass: 0.09
  - id: flask_1
    label: flask
    shape: cylinder
    size: [0.085, 0.085, 0.14]
    pose: [-0.27, -0.05, 0]
    stackable: false
    color: [0.85, 0.92, 0.95]
    mass: 0.12
  - id: flask_2
    label: flask
    shape: cylinder
    size: [0.085, 0.085, 0.14]
    pose: [0.10, -0.09, 0]
    stackable: false
    color: [0.25, 0.45, 0.90]
    mass: 0.3
  - id: reagent_bottle_1
    label: reagent bottle
    shape: cylinder
    size: [0.06, 0.06, 0.12]
    pose: [0.26, -0.05, 0]
    stackable: false
    color: [0.45, 0.25, 0.10]
    mass: 0.3
  - id: reagent_bottle_2
    label: reagent bottle
    shape: cylinder
    size: [0.06, 0.06, 0.12]
    pose: [0.33, -0.05, 0]
    stackable: false
    color: [0.45, 0.25, 0.10]
    mass: 0.3
  - id: wash_bottle
    label: wash bottle
    shape: cylinder
    size: [0.07, 0.07, 0.18]
    pose: [-0.02, -0.18, 0]
    stackable: false
    color: [0.95, 0.95, 0.95]
    mass: 0.25
  - id: goggles
    label: safety goggles
    shape: box
    size: [0.17, 0.07, 0.06]
    pose: [-0.24, -0.19, 0]
    stackable: false
    color: [0.95, 0.60, 0.20]
    mass: 0.08
  - id: glass_rod
    label: glass rod
    shape: box
    size: [0.25, 0.008, 0.008]
    pose: [0.24, -0.21, 0]
    stackable: false
    color: [0.88, 0.94, 0.96]
    mass: 0.02
