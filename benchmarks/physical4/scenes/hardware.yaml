name: hardware_counter
# Hardware store counter: a heavy vise, a rubber counter mat, a parts tray with two boxes,
# a tin of wood stain wedged in behind a box of wall plugs, a loose hammer head, a polished
# granite countertop sample and a blue plastic bin.
workspace: {size: [0.80, 0.55]}
objects:
  - id: bench_vise
    label: vise
    shape: box
    size: [0.24, 0.10, 0.13]
    pose: [-0.27, 0.17, 0]
    color: [0.25, 0.35, 0.55]
    mass: 6.5            # cast iron bench vise, 4" jaws
    friction: 0.3        # painted cast iron
  - id: counter_mat
    label: mat
    shape: box
    size: [0.30, 0.22, 0.004]
    pose: [0.10, -0.13, 0]
    support: true
    color: [0.1, 0.1, 0.1]
    mass: 0.4
    friction: 1.0        # rubber
  - id: parts_tray
    label: tray
    shape: box
    size: [0.30, 0.18, 0.025]
    pose: [-0.22, -0.16, 0]
    support: true
    color: [0.55, 0.55, 0.55]
    mass: 0.3
    friction: 0.5
  - id: screw_box
    label: box of screws
    shape: box
    size: [0.10, 0.06, 0.04]
    pose: [-0.31, -0.115, 0]
    z: 0.025
    "on": parts_tray
    color: [0.95, 0.8, 0.1]
    mass: 0.5
    friction: 0.5        # cardboard
  - id: tape_measure
    label: tape measure
    shape: box
    size: [0.08, 0.075, 0.04]
    pose: [-0.30, -0.205, 0]
    z: 0.025
    "on": parts_tray
    color: [0.95, 0.75, 0.0]
    mass: 0.35
    friction: 0.9        # rubber overmould
  - id: stain_tin
    label: wood stain
    shape: cylinder
    size: [0.10, 0.10, 0.11]
    pose: [0.10, 0.186, 0]
    color: [0.35, 0.2, 0.1]
    mass: 0.95           # 750 ml of wood stain in a steel tin
    friction: 0.35
  - id: hammer_head
    label: hammer head
    shape: box
    size: [0.12, 0.045, 0.045]
    pose: [-0.06, 0.04, 0]
    color: [0.1, 0.1, 0.1]
    mass: 1.2            # 2.5 lb club hammer head, no handle
    friction: 0.4
  - id: parts_bin
    label: bin
    shape: box
    size: [0.15, 0.10, 0.07]
    pose: [0.30, 0.15, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.1, 0.3, 0.85]
    mass: 0.12
    friction: 0.5
  - id: granite_sample
    label: granite sample
    shape: box
    size: [0.10, 0.10, 0.02]
    pose: [0.33, -0.15, 0]
    color: [0.2, 0.2, 0.22]
    mass: 0.54           # 2 cm polished granite, 2700 kg/m^3
    friction: 0.2        # polished stone
  - id: plug_box
    label: box of wall plugs
    shape: box
    size: [0.06, 0.06, 0.05]
    pose: [0.10, 0.10, 0]
    color: [0.85, 0.15, 0.1]
    mass: 0.15
    friction: 0.5
  - id: nail_box
    label: box of nails
    shape: box
    size: [0.06, 0.05, 0.06]
    pose: [0.034, 0.10, 0]
    color: [0.2, 0.6, 0.25]
    mass: 1.0            # 1 kg of nails
    friction: 0.5
  - id: filler_tub
    label: wood filler
    shape: cylinder
    size: [0.08, 0.08, 0.07]
    pose: [0.10, 0.024, 0]
    color: [0.95, 0.95, 0.95]
    mass: 0.35           # tub of wood filler
    friction: 0.5
