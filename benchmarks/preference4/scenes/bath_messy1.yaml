# Messy counter: soap out of its dish, comb left on the tissue box, lotion, razor and toothpaste
# dropped along the front; a second (pink) razor and nail clippers are new.
name: bath_messy1
workspace: {size: [0.7, 0.5]}
objects:
  - id: tissue_box
    label: tissue box
    shape: box
    size: [0.24, 0.12, 0.09]
    pose: [-0.21, 0.16, 0.0]
    color: [0.95, 0.95, 0.95]
  - id: tooth_cup
    label: cup
    shape: cylinder
    size: [0.08, 0.08, 0.11]
    pose: [-0.01, 0.17, 0.0]
    support: true
    container: true
    wall: 0.004
    color: [0.6, 0.8, 0.95]
  - id: tray
    label: tray
    shape: box
    size: [0.26, 0.13, 0.02]
    pose: [0.19, 0.16, 0.0]
    support: true
    container: true
    wall: 0.005
    color: [0.66, 0.47, 0.28]
  - id: lotion
    label: lotion
    shape: cylinder
    size: [0.06, 0.06, 0.16]
    pose: [-0.3, -0.21, 0.0]
    color: [0.96, 0.92, 0.8]
  - id: mouthwash
    label: mouthwash
    shape: box
    size: [0.07, 0.05, 0.2]
    pose: [0.24, 0.16, 0.0]
    z: 0.005
    "on": tray
    color: [0.1, 0.6, 0.35]
  - id: soap_dish
    label: soap dish
    shape: box
    size: [0.12, 0.09, 0.025]
    pose: [0.24, -0.1, 0.0]
    support: true
    container: true
    wall: 0.004
    color: [0.9, 0.9, 0.88]
  - id: soap
    label: soap
    shape: box
    size: [0.09, 0.06, 0.03]
    pose: [0.22, 0.04, 10.0]
    color: [0.95, 0.7, 0.8]
  - id: toothpaste
    label: toothpaste
    shape: box
    size: [0.18, 0.045, 0.035]
    pose: [0.22, -0.215, 0.0]
    color: [0.95, 0.95, 1.0]
  - id: comb
    label: comb
    shape: box
    size: [0.18, 0.035, 0.008]
    pose: [-0.21, 0.16, 10.0]
    z: 0.09
    "on": tissue_box
    color: [0.1, 0.1, 0.1]
  - id: razor_1
    label: razor
    shape: box
    size: [0.15, 0.04, 0.03]
    pose: [-0.17, -0.222, 5.0]
    color: [0.2, 0.35, 0.8]
  - id: hairbrush
    label: hairbrush
    shape: box
    size: [0.23, 0.07, 0.05]
    pose: [0.02, -0.14, 0.0]
    color: [0.45, 0.28, 0.15]
    mass: 0.12
  - id: razor_2
    label: razor
    shape: box
    size: [0.15, 0.04, 0.03]
    pose: [0.03, -0.222, -5.0]
    color: [0.95, 0.5, 0.7]
  - id: nail_clippers
    label: nail clippers
    shape: box
    size: [0.08, 0.02, 0.012]
    pose: [0.12, 0.0, 30.0]
    color: [0.75, 0.75, 0.78]
