name: garden_potting_bench
# A potting bench in spring: a bag of soil, three pots, two seedlings waiting to be potted,
# hand tools along the left edge and seed packets lying flat at the front.
workspace: {size: [0.80, 0.55]}
objects:
  - id: soil_bag
    label: soil bag
    shape: box
    size: [0.30, 0.20, 0.12]
    pose: [-0.23, 0.165, 0]
    stackable: false
    color: [0.35, 0.24, 0.14]
    mass: 5.0
  - id: pot_1
    label: pot
    shape: cylinder
    size: [0.15, 0.15, 0.13]
    pose: [0.01, 0.18, 0]
    support: true
    container: true
    wall: 0.01
    color: [0.80, 0.42, 0.25]
    mass: 0.9
  - id: watering_can
    label: watering can
    shape: box
    size: [0.28, 0.12, 0.24]
    pose: [0.24, 0.19, 0]
    stackable: false
    color: [0.20, 0.55, 0.30]
    mass: 1.2
  - id: hand_rake
    label: hand-rake
    shape: box
    size: [0.25, 0.08, 0.03]
    pose: [-0.25, -0.03, 0]
    color: [0.95, 0.50, 0.10]
    mass: 0.25
  - id: trowel
    label: trowel
    shape: box
    size: [0.27, 0.07, 0.035]
    pose: [-0.25, -0.15, 0]
    color: [0.55, 0.57, 0.60]
    mass: 0.3
  - id: shears
    label: pruning shears
    shape: box
    size: [0.20, 0.07, 0.025]
    pose: [-0.25, -0.235, 0]
    color: [0.80, 0.10, 0.10]
    mass: 0.25
  - id: pot_2
    label: pot
    shape: cylinder
    size: [0.09, 0.09, 0.08]
    pose: [-0.04, -0.01, 0]
    support: true
    container: true
    wall: 0.007
    color: [0.80, 0.42, 0.25]
    mass: 0.3
  - id: seedling_1
    label: seedling
    shape: cylinder
    size: [0.06, 0.06, 0.12]
    pose: [0.06, -0.02, 0]
    stackable: false
    color: [0.30, 0.65, 0.25]
    mass: 0.12
  - id: seedling_2
    label: seedling
    shape: cylinder
    size: [0.06, 0.06, 0.12]
    pose: [0.15, -0.02, 0]
    stackable: false
    color: [0.30, 0.65, 0.25]
    mass: 0.12
  - id: pot_3
    label: pot
    shape: cylinder
    size: [0.11, 0.11, 0.10]
    pose: [0.33, -0.05, 0]
    support: true
    container: true
    wall: 0.008
    color: [0.20, 0.35, 0.75]
    mass: 0.5
  - id: seed_packet_1
    label: seed packet
    shape: box
    size: [0.08, 0.12, 0.004]
    pose: [-0.04, -0.20, 0]
    stackable: false
    color: [0.85, 0.15, 0.12]
    mass: 0.01
  - id: seed_packet_2
    label: seed packet
    shape: box
    size: [0.08, 0.12, 0.004]
    pose: [0.06, -0.20, 0]
    stackable: false
    color: [0.95, 0.85, 0.15]
    mass: 0.01
  - id: gloves
    label: gardening gloves
    shape: box
    size: [0.20, 0.10, 0.03]
    pose: [0.285, -0.215, 0]
    stackable: false
    color: [0.95, 0.55, 0.70]
    mass: 0.1
