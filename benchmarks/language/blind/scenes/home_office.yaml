# A home-office desk on a busy work-from-home morning.
name: home_office
workspace: {size: [0.80, 0.55]}
objects:
  - id: laptop
    label: laptop
    shape: box
    size: [0.32, 0.22, 0.02]
    pose: [0.00, 0.12, 0]
    stackable: false
    color: [0.55, 0.56, 0.58]
    mass: 1.40
  - id: mouse_pad
    label: mouse pad
    shape: box
    size: [0.22, 0.18, 0.003]
    pose: [0.275, 0.12, 0]
    support: true
    color: [0.15, 0.15, 0.18]
  - id: mouse
    label: mouse
    shape: ellipsoid
    size: [0.11, 0.06, 0.035]
    pose: [0.25, -0.10, 0]
    color: [0.10, 0.10, 0.10]
    mass: 0.09
  - id: mug_1
    label: mug
    shape: cylinder
    size: [0.085, 0.085, 0.095]
    pose: [-0.22, 0.17, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.96, 0.96, 0.96]     # white
    mass: 0.32
  - id: mug_2
    label: mug
    shape: cylinder
    size: [0.085, 0.085, 0.095]
    pose: [0.08, -0.15, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.08, 0.08, 0.08]     # black
    mass: 0.32
  - id: water_bottle
    label: water bottle
    shape: cylinder
    size: [0.07, 0.07, 0.22]
    pose: [-0.28, 0.06, 0]
    stackable: false
    color: [0.20, 0.45, 0.85]
    mass: 0.60
  - id: pen_tray
    label: pen tray
    shape: box
    size: [0.24, 0.09, 0.03]
    pose: [-0.25, -0.05, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.35, 0.35, 0.38]
    mass: 0.15
  - id: highlighter
    label: highlighter
    shape: box
    size: [0.12, 0.02, 0.02]
    pose: [-0.25, -0.05, 0]
    z: 0.005
    "on": pen_tray
    color: [0.98, 0.95, 0.15]     # yellow
    mass: 0.02
  - id: pen_1
    label: pen
    shape: box
    size: [0.14, 0.012, 0.015]
    pose: [-0.05, -0.08, 10]
    color: [0.10, 0.25, 0.85]     # blue
    mass: 0.01
  - id: pen_2
    label: pen
    shape: box
    size: [0.14, 0.012, 0.015]
    pose: [-0.16, -0.14, -5]
    color: [0.05, 0.05, 0.05]     # black
    mass: 0.01
  - id: pen_3
    label: pen
    shape: box
    size: [0.14, 0.012, 0.015]
    pose: [0.30, -0.03, 0]
    color: [0.85, 0.10, 0.10]     # red
    mass: 0.01
  - id: stapler
    label: stapler
    shape: box
    size: [0.15, 0.04, 0.06]
    pose: [-0.25, -0.20, 0]
    color: [0.12, 0.12, 0.12]
    mass: 0.30
  - id: sticky_notes
    label: sticky notes
    shape: box
    size: [0.076, 0.076, 0.02]
    pose: [-0.08, -0.23, 0]
    color: [0.98, 0.92, 0.30]     # yellow pad
    mass: 0.05
  - id: tape_dispenser
    label: tape dispenser
    shape: box
    size: [0.12, 0.05, 0.06]
    pose: [0.22, -0.22, 0]
    color: [0.20, 0.20, 0.22]
    mass: 0.35
