recorded: 2026-12-20
workspace: {size: [0.8, 0.55]}
objects:
  - id: tissue_box
    label: tissue box
    shape: box
    size: [0.24, 0.12, 0.09]
    pose: [0.27, 0.19, 0]
    color: [0.9, 0.9, 1]
    mass: 0.15
  - id: tray
    label: tray
    shape: box
    size: [0.34, 0.15, 0.025]
    pose: [-0.19, 0.18, 0]
    support: true
    container: true
    wall: 0.006
    color: [0.8, 0.65, 0.3]
    mass: 0.4
  - id: basket
    label: basket
    shape: box
    size: [0.28, 0.2, 0.07]
    pose: [-0.22, -0.11, 0]
    support: true
    container: true
    wall: 0.006
    color: [0.7, 0.55, 0.35]
    mass: 0.3
  - id: soap_dish
    label: soap dish
    shape: box
    size: [0.13, 0.09, 0.02]
    pose: [0.1, -0.1, 0]
    support: true
    color: [1, 1, 1]
    mass: 0.15
  - id: cup
    label: cup
    shape: cylinder
    size: [0.075, 0.075, 0.1]
    pose: [0.04, 0.19, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.2, 0.6, 0.6]
    mass: 0.15
  - id: jar
    label: jar
    shape: cylinder
    size: [0.08, 0.08, 0.1]
    pose: [0.1, 0.06, 0]
    color: [0.95, 0.95, 0.95]
    mass: 0.2
  - id: perfume
    label: perfume
    shape: box
    size: [0.07, 0.04, 0.1]
    pose: [-0.31, 0.18, 0]
    z: 0.006
    "on": tray
    color: [0.95, 0.6, 0.75]
    mass: 0.2
  - id: lotion
    label: lotion
    shape: cylinder
    size: [0.065, 0.065, 0.18]
    pose: [-0.23, 0.18, 0]
    z: 0.006
    "on": tray
    color: [0.97, 0.97, 0.97]
    mass: 0.35
  - id: soap
    label: soap
    shape: box
    size: [0.09, 0.06, 0.03]
    pose: [0.1, -0.1, 5]
    z: 0.02
    "on": soap_dish
    color: [0.9, 0.85, 0.6]
    mass: 0.1
  - id: hairbrush
    label: hairbrush
    shape: box
    size: [0.23, 0.07, 0.045]
    pose: [-0.22, -0.16, 0]
    z: 0.006
    "on": basket
    color: [0.1, 0.1, 0.1]
    mass: 0.1
  - id: comb
    label: comb
    shape: box
    size: [0.18, 0.04, 0.015]
    pose: [-0.19, -0.095, 0]
    z: 0.006
    "on": basket
    color: [0.3, 0.2, 0.15]
    mass: 0.03
  - id: deodorant
    label: deodorant
    shape: cylinder
    size: [0.05, 0.05, 0.15]
    pose: [-0.16, 0.18, 0]
    z: 0.006
    "on": tray
    color: [0.2, 0.3, 0.5]
    mass: 0.15
  - id: razor
    label: razor
    shape: box
    size: [0.14, 0.04, 0.03]
    pose: [0.25, -0.1, 90]
    color: [0.2, 0.4, 0.9]
    mass: 0.05
