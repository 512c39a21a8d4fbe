recorded: 2026-12-17
workspace: {size: [0.8, 0.55]}
objects:
  - id: laptop
    label: laptop
    shape: box
    size: [0.31, 0.22, 0.018]
    pose: [0.01, 0.035, 0]
    color: [0.75, 0.75, 0.78]
    mass: 1.4
  - id: lamp
    label: lamp
    shape: cylinder
    size: [0.15, 0.15, 0.42]
    pose: [-0.3, 0.185, 0]
    color: [0.1, 0.1, 0.1]
    mass: 1.8
  - id: pen_tray
    label: pen tray
    shape: box
    size: [0.25, 0.1, 0.025]
    pose: [-0.225, -0.075, 90]
    support: true
    container: true
    wall: 0.004
    color: [0.15, 0.15, 0.15]
    mass: 0.15
  - id: marker_2
    label: marker
    shape: box
    size: [0.135, 0.018, 0.018]
    pose: [-0.255, -0.095, 90]
    z: 0.004
    "on": pen_tray
    color: [0.1, 0.3, 0.85]
    mass: 0.015
  - id: highlighter
    label: highlighter
    shape: box
    size: [0.12, 0.022, 0.02]
    pose: [-0.225, -0.06, 90]
    z: 0.004
    "on": pen_tray
    color: [0.95, 0.9, 0.1]
    mass: 0.012
  - id: marker_1
    label: marker
    shape: box
    size: [0.135, 0.018, 0.018]
    pose: [-0.195, -0.105, 90]
    z: 0.004
    "on": pen_tray
    color: [0.05, 0.05, 0.05]
    mass: 0.015
  - id: mug
    label: mug
    shape: cylinder
    size: [0.085, 0.085, 0.095]
    pose: [0.225, 0.095, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.8, 0.1, 0.1]
    mass: 0.3
  - id: notebook
    label: notebook
    shape: box
    size: [0.148, 0.1, 0.016]
    pose: [0.26, -0.105, 0]
    color: [0.2, 0.5, 0.3]
    mass: 0.2
  - id: sticky_notes
    label: sticky notes
    shape: box
    size: [0.076, 0.076, 0.018]
    pose: [0.25, -0.105, 0]
    z: 0.016
    "on": notebook
    color: [1, 0.5, 0.7]
    mass: 0.05
  - id: water_bottle
    label: water bottle
    shape: cylinder
    size: [0.07, 0.07, 0.22]
    pose: [0.245, 0.21, 0]
    color: [0.2, 0.5, 0.9]
    mass: 0.6
