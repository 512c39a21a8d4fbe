recorded: 2026-12-12
workspace: {size: [0.8, 0.55]}
objects:
  - id: cutting_mat
    label: cutting mat
    shape: box
    size: [0.45, 0.3, 0.003]
    pose: [0.1, -0.1, 0]
    support: true
    color: [0.15, 0.5, 0.3]
    mass: 0.4
  - id: sketchbook
    label: sketchbook
    shape: box
    size: [0.297, 0.21, 0.015]
    pose: [-0.25, -0.11, 90]
    color: [0.1, 0.1, 0.12]
    mass: 0.6
  - id: pencil_tray
    label: pencil tray
    shape: box
    size: [0.24, 0.12, 0.025]
    pose: [-0.24, 0.19, 0]
    support: true
    container: true
    wall: 0.006
    color: [0.8, 0.65, 0.45]
    mass: 0.25
  - id: tape_tin
    label: tin
    shape: cylinder
    size: [0.13, 0.13, 0.06]
    pose: [0.05, 0.19, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.7, 0.72, 0.75]
    mass: 0.15
  - id: pen_1
    label: pen
    shape: box
    size: [0.14, 0.012, 0.012]
    pose: [-0.24, 0.15, 0]
    z: 0.006
    "on": pencil_tray
    color: [0.05, 0.05, 0.05]
    mass: 0.01
  - id: pen_2
    label: pen
    shape: box
    size: [0.14, 0.012, 0.012]
    pose: [-0.245, 0.168, 0]
    z: 0.006
    "on": pencil_tray
    color: [0.1, 0.2, 0.8]
    mass: 0.01
  - id: pencil
    label: pencil
    shape: box
    size: [0.175, 0.008, 0.008]
    pose: [-0.24, 0.186, 0]
    z: 0.006
    "on": pencil_tray
    color: [0.95, 0.8, 0.1]
    mass: 0.006
  - id: craft_knife
    label: craft knife
    shape: box
    size: [0.15, 0.014, 0.012]
    pose: [-0.235, 0.206, 0]
    z: 0.006
    "on": pencil_tray
    color: [0.95, 0.75, 0.05]
    mass: 0.02
  - id: scissors
    label: scissors
    shape: box
    size: [0.17, 0.07, 0.012]
    pose: [-0.07, 0.17, 90]
    color: [0.95, 0.45, 0.1]
    mass: 0.06
  - id: tape_1
    label: washi tape
    shape: cylinder
    size: [0.05, 0.05, 0.015]
    pose: [0.022, 0.19, 0]
    z: 0.004
    "on": tape_tin
    color: [0.95, 0.6, 0.7]
    mass: 0.01
  - id: tape_2
    label: washi tape
    shape: cylinder
    size: [0.05, 0.05, 0.015]
    pose: [0.078, 0.19, 0]
    z: 0.004
    "on": tape_tin
    color: [0.55, 0.9, 0.75]
    mass: 0.01
  - id: glue_stick
    label: glue stick
    shape: cylinder
    size: [0.025, 0.025, 0.09]
    pose: [0.15, 0.19, 0]
    color: [0.55, 0.3, 0.75]
    mass: 0.03
  - id: bead_box
    label: bead box
    shape: box
    size: [0.1, 0.06, 0.03]
    pose: [0.25, 0.19, 0]
    color: [0.85, 0.85, 0.95]
    mass: 0.08
