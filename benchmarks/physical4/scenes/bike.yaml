name: bike_repair_bench
# Bench next to a bike repair stand: a parts tray holding a greasy cassette and a multitool,
# a full water bottle, a small parts cup, a loose disc brake rotor, chain lube, a tyre lever,
# a bell, a folded inner tube and a parts bin.
workspace: {size: [0.80, 0.55]}
objects:
  - id: parts_tray
    label: tray
    shape: box
    size: [0.28, 0.18, 0.02]
    pose: [-0.22, -0.14, 0]
    support: true
    color: [0.5, 0.5, 0.5]
    mass: 0.35
    friction: 0.6
  - id: cassette
    label: cassette
    shape: cylinder
    size: [0.104, 0.104, 0.04]
    pose: [-0.29, -0.14, 0]
    z: 0.02
    "on": parts_tray
    color: [0.55, 0.55, 0.55]
    mass: 0.32           # 11-speed 11-34 steel cassette
    friction: 0.15       # greasy steel
  - id: multitool
    label: multitool
    shape: box
    size: [0.085, 0.045, 0.02]
    pose: [-0.17, -0.12, 0]
    z: 0.02
    "on": parts_tray
    color: [0.1, 0.1, 0.1]
    mass: 0.17
    friction: 0.4
  - id: water_bottle
    label: water bottle
    shape: cylinder
    size: [0.074, 0.074, 0.22]
    pose: [0.25, 0.17, 0]
    color: [0.1, 0.4, 0.9]
    mass: 0.65           # 620 ml, full
    friction: 0.6        # soft plastic
  - id: parts_cup
    label: cup
    shape: cylinder
    size: [0.075, 0.075, 0.06]
    pose: [0.10, 0.17, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.1, 0.1, 0.1]
    mass: 0.08
    friction: 0.5
  - id: brake_rotor
    label: brake rotor
    shape: cylinder
    size: [0.16, 0.16, 0.0018]
    pose: [0.12, -0.12, 0]
    color: [0.75, 0.75, 0.78]
    mass: 0.12
    friction: 0.4
  - id: chain_lube
    label: lube
    shape: cylinder
    size: [0.045, 0.045, 0.13]
    pose: [-0.05, 0.10, 0]
    color: [0.1, 0.7, 0.2]
    mass: 0.14
    friction: 0.3        # oily plastic bottle
  - id: tire_lever
    label: tyre lever
    shape: box
    size: [0.115, 0.022, 0.006]
    pose: [0.30, -0.05, 90]
    color: [1.0, 0.85, 0.0]
    mass: 0.012
    friction: 0.5
  - id: bike_bell
    label: bell
    shape: cylinder
    size: [0.055, 0.055, 0.035]
    pose: [-0.20, 0.17, 0]
    color: [0.8, 0.8, 0.82]
    mass: 0.06
    friction: 0.3        # chrome
  - id: inner_tube
    label: inner tube
    shape: box
    size: [0.10, 0.08, 0.04]
    pose: [-0.33, 0.15, 0]
    color: [0.05, 0.05, 0.05]
    mass: 0.12
    friction: 1.0        # folded butyl rubber
  - id: parts_bin
    label: bin
    shape: box
    size: [0.18, 0.13, 0.06]
    pose: [0.30, -0.20, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.9, 0.3, 0.1]
    mass: 0.2
    friction: 0.5
