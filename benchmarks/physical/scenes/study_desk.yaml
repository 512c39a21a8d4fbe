name: study_desk
# Homework desk: a phone lies on a notebook, a business card on a closed book, a cork
# coaster on a wooden tray, a box of crayons on a blank sheet of paper, and a
# child's drawing on its own.
workspace: {size: [0.80, 0.55]}
objects:
  - id: notebook
    label: notebook
    shape: box
    size: [0.21, 0.148, 0.012]
    pose: [-0.24, 0.14, 0]
    support: true
    color: [0.20, 0.55, 0.30]
    mass: 0.25
  - id: phone
    label: phone
    shape: box
    size: [0.147, 0.071, 0.008]
    pose: [-0.255, 0.175, 0]
    z: 0.012
    "on": notebook
    color: [0.10, 0.10, 0.10]
    mass: 0.17
  - id: book
    label: book
    shape: box
    size: [0.24, 0.17, 0.03]          # hardcover, lying closed
    pose: [0.03, 0.15, 0]
    support: true
    color: [0.65, 0.12, 0.15]
    mass: 0.70
  - id: card
    label: card
    shape: box
    size: [0.086, 0.054, 0.001]       # business card
    pose: [-0.04, 0.19, 0]
    z: 0.03
    "on": book
    color: [0.98, 0.98, 0.95]
    mass: 0.002
  - id: tray
    label: tray
    shape: box
    size: [0.30, 0.22, 0.02]
    pose: [0.24, -0.12, 0]
    support: true
    color: [0.70, 0.50, 0.30]
    mass: 0.60
  - id: coaster
    label: coaster
    shape: cylinder
    size: [0.10, 0.10, 0.005]         # cork coaster
    pose: [0.16, -0.07, 0]
    z: 0.02
    "on": tray
    support: true
    color: [0.78, 0.62, 0.45]
    mass: 0.01
  - id: paper
    label: paper
    shape: box
    size: [0.297, 0.21, 0.001]        # blank A4 sheet, portrait
    pose: [-0.22, -0.12, 90]
    support: true
    color: [1.00, 1.00, 1.00]
    mass: 0.005
  - id: crayons
    label: crayons
    shape: box
    size: [0.12, 0.09, 0.02]          # a flat box of crayons
    pose: [-0.25, -0.15, 0]
    z: 0.001
    "on": paper
    color: [0.95, 0.75, 0.10]
    mass: 0.12
  - id: drawing
    label: drawing
    shape: box
    size: [0.21, 0.148, 0.001]        # child's drawing, A5
    pose: [0.28, 0.16, 0]
    support: true
    color: [0.98, 0.95, 0.85]
    mass: 0.003
  - id: mug
    label: mug
    shape: cylinder
    size: [0.085, 0.085, 0.095]
    pose: [0.03, -0.03, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.95, 0.95, 0.90]
    mass: 0.32
  - id: glasses_case
    label: glasses case
    shape: box
    size: [0.16, 0.065, 0.04]
    pose: [0.03, -0.17, 90]
    color: [0.20, 0.20, 0.35]
    mass: 0.08
  - id: eraser
    label: eraser
    shape: box
    size: [0.06, 0.025, 0.015]
    pose: [0.30, 0.04, 0]
    color: [0.95, 0.60, 0.70]
    mass: 0.02
