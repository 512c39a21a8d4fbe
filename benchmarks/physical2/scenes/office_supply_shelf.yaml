name: office_supply_shelf
# The supply shelf by the printer: a magazine with someone's wallet on it, an A4 notebook
# with a phone on it, a pen cup with two pens standing in it, a glue stick, a stapler, two
# remotes (projector and air conditioning), a row of markers, sticky-note pads of three sizes
# and three small supply boxes.
workspace: {size: [0.80, 0.55]}
objects:
  - id: magazine
    label: magazine
    shape: box
    size: [0.28, 0.21, 0.005]
    pose: [-0.24, 0.14, 0]
    support: true
    color: [0.85, 0.30, 0.30]
    mass: 0.2
  - id: wallet
    label: wallet
    shape: box
    size: [0.11, 0.09, 0.02]
    pose: [-0.30, 0.17, 0]
    z: 0.005
    "on": magazine
    color: [0.40, 0.25, 0.12]
    mass: 0.15
  - id: notebook
    label: notebook
    shape: box                     # A4 spiral notebook
    size: [0.297, 0.21, 0.01]
    pose: [0.06, 0.14, 0]
    support: true
    color: [0.15, 0.30, 0.60]
    mass: 0.4
  - id: phone
    label: phone
    shape: box
    size: [0.15, 0.072, 0.008]
    pose: [0.15, 0.14, 90]
    z: 0.01
    "on": notebook
    color: [0.10, 0.10, 0.10]
    mass: 0.18
  - id: pen_cup
    label: pen cup
    shape: cylinder
    size: [0.08, 0.08, 0.10]
    pose: [0.32, 0.20, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.20, 0.20, 0.20]
    mass: 0.15
  - id: pen_1
    label: pen
    shape: cylinder                # standing in the pen cup
    size: [0.012, 0.012, 0.14]
    pose: [0.31, 0.21, 0]
    z: 0.003
    "on": pen_cup
    color: [0.10, 0.20, 0.70]
    mass: 0.01
  - id: pen_2
    label: pen
    shape: cylinder
    size: [0.012, 0.012, 0.14]
    pose: [0.33, 0.19, 0]
    z: 0.003
    "on": pen_cup
    color: [0.10, 0.10, 0.10]
    mass: 0.01
  - id: glue_stick
    label: glue stick
    shape: cylinder                # standing on its cap
    size: [0.025, 0.025, 0.09]
    pose: [0.33, 0.07, 0]
    color: [0.55, 0.25, 0.70]
    mass: 0.03
  - id: stapler
    label: stapler
    shape: box
    size: [0.15, 0.04, 0.06]
    pose: [0.30, -0.03, 0]
    color: [0.10, 0.10, 0.10]
    mass: 0.3
  - id: remote_black
    label: remote
    shape: box                     # projector remote
    size: [0.17, 0.05, 0.02]
    pose: [0.20, -0.17, 90]
    color: [0.10, 0.10, 0.10]
    mass: 0.12
  - id: remote_white
    label: remote
    shape: box                     # air-conditioning remote
    size: [0.17, 0.05, 0.02]
    pose: [0.27, -0.17, 90]
    color: [0.95, 0.95, 0.95]
    mass: 0.12
  # markers lying side by side along y, 2.5 cm apart
  - id: marker_red
    label: marker
    shape: box
    size: [0.13, 0.018, 0.018]
    pose: [-0.10, -0.17, 90]
    color: [0.90, 0.10, 0.10]
    mass: 0.015
  - id: marker_blue
    label: marker
    shape: box
    size: [0.13, 0.018, 0.018]
    pose: [-0.057, -0.17, 90]
    color: [0.10, 0.25, 0.85]
    mass: 0.015
  - id: marker_green
    label: marker
    shape: box
    size: [0.13, 0.018, 0.018]
    pose: [-0.014, -0.17, 90]
    color: [0.10, 0.65, 0.25]
    mass: 0.015
  - id: marker_black
    label: marker
    shape: box
    size: [0.13, 0.018, 0.018]
    pose: [0.029, -0.17, 90]
    color: [0.05, 0.05, 0.05]
    mass: 0.015
  - id: sticky_yellow
    label: sticky notes
    shape: box                     # 10 x 10 cm pad
    size: [0.10, 0.10, 0.02]
    pose: [-0.33, -0.07, 0]
    color: [0.98, 0.92, 0.30]
    mass: 0.08
  - id: sticky_pink
    label: sticky notes
    shape: box                     # 76 x 76 mm pad
    size: [0.076, 0.076, 0.018]
    pose: [-0.21, -0.06, 0]
    color: [0.98, 0.55, 0.75]
    mass: 0.05
  - id: sticky_green
    label: sticky notes
    shape: box                     # 5 x 5 cm pad
    size: [0.05, 0.05, 0.015]
    pose: [-0.30, -0.20, 0]
    color: [0.55, 0.90, 0.45]
    mass: 0.02
  - id: box_cards
    label: box
    shape: box                     # box of index cards
    size: [0.13, 0.09, 0.06]
    pose: [-0.20, -0.20, 0]
    color: [0.90, 0.85, 0.70]
    mass: 0.3
  - id: box_staples
    label: box
    shape: box                     # box of staples
    size: [0.10, 0.06, 0.03]
    pose: [0.10, -0.04, 0]
    color: [0.20, 0.40, 0.80]
    mass: 0.2
  - id: box_clips
    label: box
    shape: box                     # small box of paper clips
    size: [0.06, 0.04, 0.02]
    pose: [-0.03, -0.04, 0]
    color: [0.85, 0.20, 0.20]
    mass: 0.08
