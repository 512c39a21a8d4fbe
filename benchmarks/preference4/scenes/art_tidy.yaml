# Child's art table, tidy (remembered Monday 19 May): crayons and markers in their boxes, paint things on
# the tray, playdough at the back left, glue stick and scissors right of the drawing paper.
name: art-2025-05-19
recorded: 2025-05-19
workspace: {size: [0.8, 0.55]}
objects:
  - id: paper
    label: paper
    shape: box
    size: [0.297, 0.21, 0.0005]
    pose: [0.0, -0.08, 0.0]
    support: true
    color: [1.0, 1.0, 1.0]
  - id: crayon_box
    label: crayon box
    shape: box
    size: [0.16, 0.11, 0.03]
    pose: [-0.28, -0.1, 0.0]
    support: true
    container: true
    wall: 0.003
    color: [0.95, 0.8, 0.1]
  - id: crayon_1
    label: crayon
    shape: box
    size: [0.09, 0.012, 0.012]
    pose: [-0.28, -0.1375, 0.0]
    z: 0.003
    "on": crayon_box
    color: [0.9, 0.1, 0.1]
  - id: crayon_2
    label: crayon
    shape: box
    size: [0.09, 0.012, 0.012]
    pose: [-0.28, -0.1125, 0.0]
    z: 0.003
    "on": crayon_box
    color: [0.1, 0.3, 0.9]
  - id: crayon_3
    label: crayon
    shape: box
    size: [0.09, 0.012, 0.012]
    pose: [-0.28, -0.0875, 0.0]
    z: 0.003
    "on": crayon_box
    color: [0.1, 0.7, 0.2]
  - id: marker_box
    label: marker box
    shape: box
    size: [0.18, 0.16, 0.035]
    pose: [-0.28, 0.08, 0.0]
    support: true
    container: true
    wall: 0.004
    color: [0.2, 0.4, 0.85]
  - id: marker_1
    label: marker
    shape: box
    size: [0.14, 0.016, 0.016]
    pose: [-0.28, 0.0296, 0.0]
    z: 0.004
    "on": marker_box
    color: [0.9, 0.1, 0.1]
  - id: marker_2
    label: marker
    shape: box
    size: [0.14, 0.016, 0.016]
    pose: [-0.28, 0.0632, 0.0]
    z: 0.004
    "on": marker_box
    color: [0.1, 0.3, 0.9]
  - id: marker_3
    label: marker
    shape: box
    size: [0.14, 0.016, 0.016]
    pose: [-0.28, 0.0968, 0.0]
    z: 0.004
    "on": marker_box
    color: [0.1, 0.7, 0.2]
  - id: playdough_1
    label: playdough
    shape: cylinder
    size: [0.07, 0.07, 0.08]
    pose: [-0.32, 0.22, 0.0]
    color: [0.9, 0.15, 0.15]
  - id: playdough_2
    label: playdough
    shape: cylinder
    size: [0.07, 0.07, 0.08]
    pose: [-0.23, 0.22, 0.0]
    color: [0.95, 0.85, 0.2]
  - id: art_tray
    label: tray
    shape: box
    size: [0.3, 0.2, 0.015]
    pose: [0.24, 0.15, 0.0]
    support: true
    container: true
    wall: 0.005
    color: [0.3, 0.75, 0.7]
  - id: paint_set
    label: paint box
    shape: box
    size: [0.2, 0.08, 0.02]
    pose: [0.21, 0.195, 0.0]
    z: 0.005
    "on": art_tray
    color: [0.95, 0.95, 0.95]
  - id: water_cup
    label: water cup
    shape: cylinder
    size: [0.075, 0.075, 0.09]
    pose: [0.345, 0.1, 0.0]
    support: true
    container: true
    wall: 0.003
    z: 0.005
    "on": art_tray
    color: [0.8, 0.9, 1.0]
  - id: paintbrush_1
    label: paintbrush
    shape: box
    size: [0.17, 0.012, 0.012]
    pose: [0.19, 0.1, 0.0]
    z: 0.005
    "on": art_tray
    color: [0.8, 0.6, 0.3]
  - id: paintbrush_2
    label: paintbrush
    shape: box
    size: [0.17, 0.012, 0.012]
    pose: [0.19, 0.075, 0.0]
    z: 0.005
    "on": art_tray
    color: [0.3, 0.3, 0.3]
  - id: glue_stick
    label: glue stick
    shape: cylinder
    size: [0.03, 0.03, 0.1]
    pose: [0.22, -0.06, 0.0]
    color: [0.6, 0.3, 0.8]
  - id: scissors
    label: scissors
    shape: box
    size: [0.13, 0.06, 0.012]
    pose: [0.22, -0.17, 0.0]
    color: [1.0, 0.5, 0.1]
  - id: stickers
    label: sticker sheet
    shape: box
    size: [0.15, 0.1, 0.001]
    pose: [0.0, 0.17, 0.0]
    color: [0.9, 0.9, 0.5]
