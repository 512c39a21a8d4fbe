name: bathroom_counter
# A bathroom counter beside the sink in the morning.
workspace: {size: [0.70, 0.50]}
objects:
  - id: tray
    label: tray
    shape: box
    size: [0.28, 0.18, 0.015]
    pose: [-0.19, 0.14, 0]
    support: true
    color: [0.78, 0.78, 0.80]
  - id: bottle_1
    label: bottle
    shape: cylinder
    size: [0.06, 0.06, 0.15]          # lotion
    pose: [-0.28, 0.17, 0]
    z: 0.015
    "on": tray
    color: [0.96, 0.96, 0.94]
  - id: nail_polish_1
    label: nail polish
    shape: cylinder
    size: [0.03, 0.03, 0.07]
    pose: [-0.20, 0.11, 0]
    z: 0.015
    "on": tray
    color: [0.85, 0.05, 0.10]
  - id: nail_polish_2
    label: nail polish
    shape: cylinder
    size: [0.03, 0.03, 0.07]
    pose: [0.02, 0.15, 0]
    color: [0.98, 0.60, 0.75]
  - id: bottle_2
    label: bottle
    shape: cylinder
    size: [0.07, 0.07, 0.22]          # shampoo
    pose: [0.12, 0.19, 0]
    color: [0.15, 0.35, 0.85]
  - id: cup
    label: cup
    shape: cylinder
    size: [0.075, 0.075, 0.10]        # toothbrush cup
    pose: [0.27, 0.19, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.55, 0.55, 0.58]
  - id: basket
    label: basket
    shape: box
    size: [0.24, 0.16, 0.08]
    pose: [0.21, -0.14, 0]
    support: true
    container: true
    wall: 0.008
    color: [0.70, 0.55, 0.35]
  - id: soap_dish
    label: soap dish
    shape: box
    size: [0.12, 0.09, 0.02]
    pose: [0.22, 0.04, 0]
    support: true
    color: [0.97, 0.97, 0.97]
  - id: soap
    label: soap
    shape: box
    size: [0.085, 0.055, 0.025]
    pose: [0.22, 0.04, 0]
    z: 0.02
    "on": soap_dish
    color: [0.55, 0.80, 0.45]
  - id: toothbrush_1
    label: toothbrush
    shape: box
    size: [0.19, 0.02, 0.02]
    pose: [-0.17, -0.06, 0]
    color: [0.10, 0.40, 0.90]
  - id: toothbrush_2
    label: toothbrush
    shape: box
    size: [0.19, 0.02, 0.02]
    pose: [-0.17, -0.16, 0]
    color: [0.20, 0.75, 0.30]
  - id: toothpaste
    label: toothpaste
    shape: box
    size: [0.19, 0.045, 0.035]
    pose: [0.00, -0.12, 90]
    color: [0.97, 0.97, 0.97]
  - id: razor
    label: razor
    shape: box
    size: [0.15, 0.04, 0.03]
    pose: [0.04, 0.05, 0]
    color: [1.00, 0.55, 0.10]
