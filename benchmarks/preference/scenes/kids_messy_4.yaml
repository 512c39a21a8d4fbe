# kid's room table: ball and orange dinosaur missing, a new blue dinosaur
name: kids_messy_4
workspace: {size: [0.8, 0.55]}
objects:
  - id: lamp
    label: lamp
    shape: cylinder
    size: [0.12, 0.12, 0.3]
    pose: [-0.31, 0.18, 0]
    color: [0.95, 0.95, 0.85]
    mass: 1.2
  - id: book
    label: book
    shape: box
    size: [0.24, 0.19, 0.02]
    pose: [-0.13, -0.1, 0]
    color: [0.3, 0.6, 0.9]
    mass: 0.5
  - id: block_box
    label: box
    shape: box
    size: [0.19, 0.13, 0.07]
    pose: [0, 0.19, 0]
    support: true
    container: true
    wall: 0.006
    color: [0.85, 0.7, 0.45]
    mass: 0.3
  - id: basket
    label: basket
    shape: box
    size: [0.28, 0.17, 0.1]
    pose: [0.255, 0.16, 0]
    support: true
    container: true
    wall: 0.008
    color: [0.2, 0.4, 0.8]
    mass: 0.4
  - id: teddy
    label: teddy
    shape: ellipsoid
    size: [0.13, 0.1, 0.2]
    pose: [0.1, -0.15, 90]
    color: [0.6, 0.4, 0.2]
    mass: 0.15
  - id: crayon_box
    label: crayons
    shape: box
    size: [0.12, 0.09, 0.025]
    pose: [-0.1, -0.08, 10]
    z: 0.02
    "on": book
    color: [0.2, 0.6, 0.2]
    mass: 0.12
  - id: car_1
    label: car
    shape: box
    size: [0.09, 0.045, 0.04]
    pose: [-0.33, -0.02, 10]
    color: [0.9, 0.1, 0.1]
    mass: 0.08
  - id: car_2
    label: car
    shape: box
    size: [0.09, 0.045, 0.04]
    pose: [0.2, 0.16, 90]
    z: 0.008
    "on": basket
    color: [0.95, 0.85, 0.1]
    mass: 0.08
  - id: block_1
    label: block
    shape: box
    size: [0.04, 0.04, 0.04]
    pose: [0.2, -0.2, 0]
    color: [0.9, 0.1, 0.1]
    mass: 0.04
  - id: block_2
    label: block
    shape: box
    size: [0.04, 0.04, 0.04]
    pose: [0, 0.22, 0]
    z: 0.006
    "on": block_box
    color: [0.1, 0.3, 0.9]
    mass: 0.04
  - id: block_3
    label: block
    shape: box
    size: [0.04, 0.04, 0.04]
    pose: [-0.2, -0.15, 30]
    z: 0.02
    "on": book
    color: [0.95, 0.85, 0.1]
    mass: 0.04
  - id: dino_1
    label: dinosaur
    shape: box
    size: [0.12, 0.05, 0.08]
    pose: [0.33, -0.14, 80]
    color: [0.3, 0.7, 0.2]
    mass: 0.1
  - id: dino_3
    label: dinosaur
    shape: box
    size: [0.12, 0.05, 0.08]
    pose: [-0.02, 0.05, 160]
    color: [0.2, 0.4, 0.9]
    mass: 0.1
