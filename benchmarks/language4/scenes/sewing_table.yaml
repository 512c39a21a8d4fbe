name: sewing_table
# A sewing table halfway through hemming a skirt.
workspace: {size: [0.80, 0.55]}
objects:
  - id: sewing_box
    label: sewing box
    shape: box
    size: [0.26, 0.18, 0.09]
    pose: [-0.25, 0.16, 0]
    support: true
    container: true
    wall: 0.008
    color: [0.55, 0.35, 0.20]
  - id: button_tin
    label: tin
    shape: cylinder
    size: [0.10, 0.10, 0.05]          # old biscuit tin full of buttons
    pose: [-0.02, 0.19, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.75, 0.75, 0.78]
  - id: wool
    label: wool
    shape: ellipsoid
    size: [0.06, 0.06, 0.055]         # a ball of darning wool dropped into the tin
    pose: [-0.02, 0.19, 0]
    z: 0.003
    "on": button_tin
    color: [0.55, 0.30, 0.65]
  - id: fabric_1
    label: fabric
    shape: box
    size: [0.25, 0.20, 0.004]         # folded floral cotton, too flat and wide to grip
    pose: [0.25, 0.13, 0]
    support: true
    color: [0.90, 0.60, 0.70]
  - id: scissors
    label: scissors
    shape: box
    size: [0.22, 0.08, 0.015]         # fabric shears
    pose: [-0.26, -0.03, 0]
    color: [0.15, 0.15, 0.15]
  - id: spool_1
    label: spool
    shape: cylinder
    size: [0.035, 0.035, 0.045]
    pose: [-0.08, -0.03, 0]
    color: [0.98, 0.85, 0.10]
  - id: pincushion
    label: pincushion
    shape: ellipsoid
    size: [0.08, 0.08, 0.05]
    pose: [0.04, -0.03, 0]
    color: [0.85, 0.10, 0.15]
  - id: spool_2
    label: spool
    shape: cylinder
    size: [0.035, 0.035, 0.045]
    pose: [0.14, -0.03, 0]
    color: [0.10, 0.25, 0.85]
  - id: spool_3
    label: spool
    shape: cylinder
    size: [0.035, 0.035, 0.045]
    pose: [0.22, -0.03, 0]
    color: [0.96, 0.96, 0.96]
  - id: fabric_2
    label: fabric
    shape: box
    size: [0.20, 0.15, 0.003]         # a blue fat quarter lying flat
    pose: [-0.22, -0.18, 0]
    support: true
    color: [0.20, 0.35, 0.80]
  - id: chalk
    label: chalk
    shape: box
    size: [0.05, 0.04, 0.008]         # tailor's chalk
    pose: [-0.20, -0.17, 0]
    z: 0.003
    "on": fabric_2
    color: [0.96, 0.96, 0.96]
  - id: seam_ripper
    label: seam ripper
    shape: box
    size: [0.12, 0.015, 0.015]
    pose: [0.00, -0.17, 0]
    color: [0.20, 0.45, 0.90]
  - id: thimble
    label: thimble
    shape: cylinder
    size: [0.02, 0.02, 0.025]
    pose: [0.12, -0.18, 0]
    color: [0.75, 0.75, 0.78]
