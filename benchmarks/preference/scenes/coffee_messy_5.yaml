# coffee table: bowl and candle put in the tray, remotes out
name: coffee_messy_5
workspace: {size: [0.8, 0.55]}
objects:
  - id: plant
    label: plant
    shape: cylinder
    size: [0.17, 0.17, 0.35]
    pose: [-0.3, 0.17, 0]
    color: [0.25, 0.55, 0.25]
    mass: 3
  - id: book
    label: book
    shape: box
    size: [0.24, 0.17, 0.03]
    pose: [-0.2, -0.12, 0]
    color: [0.15, 0.2, 0.4]
    mass: 1
  - id: tray
    label: tray
    shape: box
    size: [0.36, 0.22, 0.03]
    pose: [0.15, 0.14, 0]
    support: true
    container: true
    wall: 0.008
    color: [0.35, 0.22, 0.12]
    mass: 0.8
  - id: candle
    label: candle
    shape: cylinder
    size: [0.08, 0.08, 0.1]
    pose: [0.05, 0.17, 0]
    z: 0.008
    "on": tray
    color: [0.97, 0.95, 0.88]
    mass: 0.4
  - id: bowl
    label: bowl
    shape: cylinder
    size: [0.15, 0.15, 0.06]
    pose: [0.23, 0.14, 0]
    z: 0.008
    "on": tray
    support: true
    container: true
    wall: 0.005
    color: [0.9, 0.5, 0.2]
    mass: 0.35
  - id: remote_1
    label: remote
    shape: box
    size: [0.19, 0.05, 0.025]
    pose: [0.02, -0.21, 170]
    color: [0.05, 0.05, 0.05]
    mass: 0.15
  - id: remote_2
    label: remote
    shape: box
    size: [0.15, 0.045, 0.022]
    pose: [0, -0.01, 0]
    color: [0.55, 0.55, 0.58]
    mass: 0.1
  - id: controller
    label: controller
    shape: box
    size: [0.155, 0.1, 0.06]
    pose: [0.26, -0.18, 0]
    color: [0.1, 0.1, 0.12]
    mass: 0.25
  - id: glasses_case
    label: glasses case
    shape: box
    size: [0.16, 0.06, 0.04]
    pose: [-0.18, -0.12, 80]
    z: 0.03
    "on": book
    color: [0.5, 0.3, 0.15]
    mass: 0.08
