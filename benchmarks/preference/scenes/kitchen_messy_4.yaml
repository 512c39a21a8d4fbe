# kitchen counter: no oil bottle today, a honey jar is new
name: kitchen_messy_4
workspace: {size: [0.8, 0.55]}
objects:
  - id: cutting_board
    label: cutting board
    shape: box
    size: [0.38, 0.25, 0.02]
    pose: [-0.02, -0.11, 0]
    support: true
    color: [0.75, 0.55, 0.3]
    mass: 1.2
  - id: knife_block
    label: knife block
    shape: box
    size: [0.12, 0.17, 0.23]
    pose: [0.32, 0.17, 0]
    color: [0.2, 0.15, 0.1]
    mass: 2
  - id: kettle
    label: kettle
    shape: cylinder
    size: [0.17, 0.17, 0.24]
    pose: [-0.3, 0.17, 0]
    color: [0.8, 0.8, 0.82]
    mass: 1.1
  - id: bowl
    label: bowl
    shape: cylinder
    size: [0.22, 0.22, 0.08]
    pose: [0.285, -0.13, 0]
    support: true
    container: true
    wall: 0.006
    color: [0.95, 0.95, 0.95]
    mass: 0.6
  - id: salt
    label: salt
    shape: cylinder
    size: [0.045, 0.045, 0.1]
    pose: [-0.05, -0.08, 0]
    z: 0.02
    "on": cutting_board
    color: [0.97, 0.97, 0.97]
    mass: 0.15
  - id: lemon_1
    label: lemon
    shape: ellipsoid
    size: [0.08, 0.06, 0.06]
    pose: [-0.13, -0.17, 30]
    z: 0.02
    "on": cutting_board
    color: [1, 0.9, 0.1]
    mass: 0.1
  - id: sponge
    label: sponge
    shape: box
    size: [0.1, 0.07, 0.035]
    pose: [0.09, -0.17, 20]
    z: 0.02
    "on": cutting_board
    color: [1, 0.85, 0.2]
    mass: 0.02
  - id: pepper
    label: pepper
    shape: cylinder
    size: [0.05, 0.05, 0.17]
    pose: [0.16, 0.07, 0]
    color: [0.1, 0.1, 0.1]
    mass: 0.25
  - id: lemon_2
    label: lemon
    shape: ellipsoid
    size: [0.08, 0.06, 0.06]
    pose: [0.35, 0.05, 0]
    color: [1, 0.92, 0.15]
    mass: 0.1
  - id: canister
    label: canister
    shape: cylinder
    size: [0.1, 0.1, 0.15]
    pose: [0.04, 0.09, 0]
    color: [0.8, 0.15, 0.1]
    mass: 0.5
  - id: dish_soap
    label: dish soap
    shape: cylinder
    size: [0.065, 0.065, 0.2]
    pose: [0.24, 0.04, 0]
    color: [0.1, 0.5, 0.9]
    mass: 0.5
  - id: honey
    label: honey jar
    shape: cylinder
    size: [0.08, 0.08, 0.11]
    pose: [-0.13, 0.07, 0]
    color: [0.9, 0.6, 0.1]
    mass: 0.5
