# "batch painting" (Wednesday 9 July): red, blue and yellow paint out in a row at the front.
name: batch painting
recorded: 2025-07-09
workspace: {size: [0.75, 0.5]}
objects:
  - id: paint_rack
    label: paint rack
    shape: box
    size: [0.28, 0.07, 0.05]
    pose: [-0.05, 0.18, 0.0]
    support: true
    container: true
    wall: 0.004
    color: [0.55, 0.4, 0.25]
  - id: paint_1
    label: paint
    shape: cylinder
    size: [0.03, 0.03, 0.08]
    pose: [0.09, -0.205, 0.0]
    color: [0.85, 0.1, 0.1]
  - id: paint_2
    label: paint
    shape: cylinder
    size: [0.03, 0.03, 0.08]
    pose: [0.135, -0.205, 0.0]
    color: [0.1, 0.25, 0.85]
  - id: paint_3
    label: paint
    shape: cylinder
    size: [0.03, 0.03, 0.08]
    pose: [0.18, -0.205, 0.0]
    color: [0.95, 0.85, 0.1]
  - id: paint_4
    label: paint
    shape: cylinder
    size: [0.03, 0.03, 0.08]
    pose: [-0.025, 0.18, 0.0]
    z: 0.004
    "on": paint_rack
    color: [0.97, 0.97, 0.97]
  - id: paint_5
    label: paint
    shape: cylinder
    size: [0.03, 0.03, 0.08]
    pose: [0.02, 0.18, 0.0]
    z: 0.004
    "on": paint_rack
    color: [0.05, 0.05, 0.05]
  - id: lamp
    label: lamp
    shape: cylinder
    size: [0.15, 0.15, 0.05]
    pose: [0.27, 0.17, 0.0]
    color: [0.2, 0.2, 0.2]
    mass: 2.0
  - id: primer
    label: primer can
    shape: cylinder
    size: [0.065, 0.065, 0.18]
    pose: [-0.3, 0.17, 0.0]
    color: [0.3, 0.3, 0.3]
  - id: palette
    label: palette
    shape: box
    size: [0.17, 0.1, 0.02]
    pose: [0.0, -0.1, 0.0]
    support: true
    color: [0.95, 0.95, 0.95]
  - id: water_pot
    label: water pot
    shape: cylinder
    size: [0.08, 0.08, 0.09]
    pose: [0.16, -0.09, 0.0]
    support: true
    container: true
    wall: 0.003
    color: [0.75, 0.85, 0.95]
  - id: brush_rest
    label: brush rest
    shape: box
    size: [0.1, 0.2, 0.012]
    pose: [-0.2, -0.06, 0.0]
    support: true
    color: [0.6, 0.6, 0.65]
  - id: brush_1
    label: brush
    shape: box
    size: [0.17, 0.01, 0.01]
    pose: [-0.235, -0.06, 90.0]
    z: 0.012
    "on": brush_rest
    color: [0.8, 0.1, 0.1]
  - id: brush_2
    label: brush
    shape: box
    size: [0.17, 0.01, 0.01]
    pose: [-0.21, -0.06, 90.0]
    z: 0.012
    "on": brush_rest
    color: [0.1, 0.5, 0.2]
  - id: brush_3
    label: brush
    shape: box
    size: [0.17, 0.01, 0.01]
    pose: [-0.185, -0.06, 90.0]
    z: 0.012
    "on": brush_rest
    color: [0.1, 0.1, 0.1]
  - id: miniature
    label: miniature
    shape: cylinder
    size: [0.035, 0.035, 0.09]
    pose: [0.14, 0.05, 0.0]
    color: [0.6, 0.6, 0.6]
  - id: tool_tin
    label: tool tin
    shape: box
    size: [0.18, 0.1, 0.04]
    pose: [-0.03, 0.05, 0.0]
    support: true
    container: true
    wall: 0.004
    color: [0.7, 0.7, 0.72]
  - id: clippers
    label: clippers
    shape: box
    size: [0.12, 0.05, 0.015]
    pose: [-0.045, 0.035, 0.0]
    z: 0.004
    "on": tool_tin
    color: [0.1, 0.4, 0.8]
  - id: hobby_knife
    label: hobby knife
    shape: box
    size: [0.15, 0.015, 0.015]
    pose: [-0.03, 0.08, 0.0]
    z: 0.004
    "on": tool_tin
    color: [0.85, 0.85, 0.2]
  - id: paper_towel
    label: paper towel
    shape: box
    size: [0.12, 0.12, 0.004]
    pose: [0.28, -0.12, 0.0]
    color: [1.0, 1.0, 1.0]
