name: nursery_changing_table
# The top of a nursery changing table, mid nappy change.
workspace: {size: [0.80, 0.55]}
objects:
  - id: changing_pad
    label: changing pad
    shape: box
    size: [0.36, 0.26, 0.04]          # foam pad: a support, far too wide to grip
    pose: [-0.20, -0.10, 0]
    support: true
    color: [0.70, 0.85, 0.95]
  - id: onesie
    label: onesie
    shape: box
    size: [0.16, 0.10, 0.03]          # folded
    pose: [-0.27, -0.13, 0]
    z: 0.04
    "on": changing_pad
    color: [0.98, 0.90, 0.35]
  - id: pacifier_1
    label: pacifier
    shape: ellipsoid
    size: [0.055, 0.04, 0.03]
    pose: [-0.10, -0.05, 0]
    z: 0.04
    "on": changing_pad
    color: [0.30, 0.55, 0.95]
  - id: basket
    label: basket
    shape: box
    size: [0.30, 0.22, 0.12]
    pose: [0.23, 0.155, 0]
    support: true
    container: true
    wall: 0.008
    color: [0.75, 0.60, 0.40]
  - id: wipes
    label: wipes
    shape: box
    size: [0.18, 0.10, 0.05]
    pose: [-0.29, 0.18, 0]
    color: [0.40, 0.75, 0.45]
  - id: baby_powder
    label: powder
    shape: cylinder
    size: [0.06, 0.06, 0.14]
    pose: [-0.15, 0.18, 0]
    color: [0.97, 0.97, 0.97]
  - id: diaper_cream
    label: cream
    shape: cylinder
    size: [0.07, 0.07, 0.05]
    pose: [-0.06, 0.14, 0]
    color: [0.30, 0.50, 0.85]
  - id: baby_bottle
    label: bottle
    shape: cylinder
    size: [0.07, 0.07, 0.17]
    pose: [0.02, 0.20, 0]
    color: [0.90, 0.92, 0.95]
  - id: pacifier_2
    label: pacifier
    shape: ellipsoid
    size: [0.055, 0.04, 0.03]
    pose: [0.03, 0.01, 0]
    color: [0.98, 0.55, 0.75]
  - id: rattle
    label: rattle
    shape: box
    size: [0.12, 0.04, 0.04]
    pose: [0.22, -0.03, 0]
    color: [0.98, 0.85, 0.15]
  - id: diaper_1
    label: diaper
    shape: box
    size: [0.13, 0.09, 0.03]
    pose: [0.06, -0.18, 90]
    color: [0.97, 0.97, 0.97]
  - id: diaper_2
    label: diaper
    shape: box
    size: [0.13, 0.09, 0.03]
    pose: [0.18, -0.18, 90]
    color: [0.97, 0.97, 0.97]
  - id: diaper_3
    label: diaper
    shape: box
    size: [0.13, 0.09, 0.03]
    pose: [0.30, -0.18, 90]
    color: [0.97, 0.97, 0.97]
