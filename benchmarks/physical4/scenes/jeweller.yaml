name: jewellers_bench
# A jeweller's bench: a small steel anvil, a bench block, a ring mandrel, a leather mat with
# two ring boxes and a loupe packed close together, a velvet tray, a glass jar of polishing
# beads, a little ceramic dish with a ring in it and the jeweller's phone.
workspace: {size: [0.80, 0.55]}
objects:
  - id: anvil
    label: anvil
    shape: box
    size: [0.15, 0.055, 0.08]
    pose: [-0.28, 0.18, 0]
    color: [0.6, 0.6, 0.65]
    mass: 3.5            # small horn anvil, solid steel
    friction: 0.18       # polished, lightly oiled steel
  - id: bench_block
    label: bench block
    shape: box
    size: [0.065, 0.065, 0.02]
    pose: [-0.12, 0.19, 0]
    color: [0.55, 0.55, 0.6]
    mass: 0.65           # 2.5" steel bench block
    friction: 0.3
  - id: ring_mandrel
    label: ring mandrel
    shape: box
    size: [0.30, 0.025, 0.025]
    pose: [0.10, 0.22, 0]
    color: [0.7, 0.7, 0.72]
    mass: 0.6
    friction: 0.25       # polished steel rod
  - id: bench_mat
    label: mat
    shape: box
    size: [0.30, 0.20, 0.003]
    pose: [-0.20, -0.12, 0]
    support: true
    color: [0.45, 0.3, 0.15]
    mass: 0.2
    friction: 0.8        # leather
  - id: ring_box_1
    label: ring box
    shape: box
    size: [0.05, 0.05, 0.04]
    pose: [-0.25, -0.10, 0]
    z: 0.003
    "on": bench_mat
    color: [0.8, 0.1, 0.15]
    mass: 0.05
    friction: 0.7        # velvet covered
  - id: ring_box_2
    label: ring box
    shape: box
    size: [0.05, 0.05, 0.04]
    pose: [-0.194, -0.10, 0]
    z: 0.003
    "on": bench_mat
    color: [0.05, 0.05, 0.05]
    mass: 0.05
    friction: 0.7
  - id: loupe
    label: loupe
    shape: cylinder
    size: [0.04, 0.04, 0.03]
    pose: [-0.143, -0.10, 0]
    z: 0.003
    "on": bench_mat
    color: [0.1, 0.1, 0.1]
    mass: 0.03
    friction: 0.4
  - id: ring_tray
    label: tray
    shape: box
    size: [0.24, 0.16, 0.02]
    pose: [0.20, -0.12, 0]
    support: true
    color: [0.1, 0.1, 0.4]
    mass: 0.25
    friction: 0.9        # velvet lined
  - id: bead_jar
    label: jar
    shape: cylinder
    size: [0.075, 0.075, 0.09]
    pose: [0.05, 0.05, 0]
    color: [0.85, 0.9, 0.95]
    mass: 0.45           # glass jar of steel polishing shot
    friction: 0.25       # glass
  - id: dish
    label: dish
    shape: cylinder
    size: [0.09, 0.09, 0.025]
    pose: [0.22, 0.05, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.97, 0.97, 0.97]
    mass: 0.15
    friction: 0.5        # glazed ceramic
  - id: ring
    label: ring
    shape: cylinder
    size: [0.022, 0.022, 0.008]
    pose: [0.22, 0.05, 0]
    z: 0.005
    "on": dish
    color: [0.9, 0.75, 0.2]
    mass: 0.006
    friction: 0.3
  - id: phone
    label: phone
    shape: box
    size: [0.147, 0.071, 0.008]
    pose: [0.30, 0.19, 90]
    color: [0.05, 0.05, 0.05]
    mass: 0.19
    friction: 0.5
