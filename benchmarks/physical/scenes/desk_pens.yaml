name: desk_pens
# Office desk: a notebook with a phone lying 2 cm to its left, three pens side by
# side (2 cm apart) in front of it, a pencil cup, a stapler and an eraser.
workspace: {size: [0.80, 0.55]}
objects:
  - id: notebook
    label: notebook
    shape: box
    size: [0.21, 0.148, 0.012]        # A5 notebook, 12 mm thick
    pose: [-0.05, 0.10, 0]
    support: true
    color: [0.15, 0.25, 0.60]
    mass: 0.25
  - id: phone
    label: phone
    shape: box
    size: [0.147, 0.071, 0.008]       # 8 mm thick, lying flat
    pose: [-0.2105, 0.10, 90]         # 2 cm left of the notebook
    color: [0.10, 0.10, 0.10]
    mass: 0.17
  - id: pen_blue
    label: pen
    shape: box
    size: [0.145, 0.015, 0.015]       # chunky marker-style pens
    pose: [0.00, -0.08, 0]
    color: [0.10, 0.20, 0.80]
    mass: 0.02
  - id: pen_red
    label: pen
    shape: box
    size: [0.145, 0.015, 0.015]
    pose: [0.00, -0.045, 0]           # 2 cm behind the blue pen
    color: [0.85, 0.10, 0.10]
    mass: 0.02
  - id: pen_black
    label: pen
    shape: box
    size: [0.145, 0.015, 0.015]
    pose: [0.00, -0.01, 0]            # 2 cm behind the red pen
    color: [0.05, 0.05, 0.05]
    mass: 0.02
  - id: pencil_cup
    label: pencil cup
    shape: cylinder
    size: [0.08, 0.08, 0.10]
    pose: [0.25, 0.15, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.50, 0.50, 0.52]
    mass: 0.15
  - id: stapler
    label: stapler
    shape: box
    size: [0.16, 0.04, 0.06]
    pose: [0.22, -0.12, 0]
    color: [0.15, 0.15, 0.15]
    mass: 0.30
  - id: eraser
    label: eraser
    shape: box
    size: [0.06, 0.025, 0.015]
    pose: [-0.25, -0.12, 0]
    color: [0.95, 0.95, 0.95]
    mass: 0.02
