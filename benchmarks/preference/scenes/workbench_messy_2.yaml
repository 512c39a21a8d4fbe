# workbench mostly tidy; a new green screwdriver and the red one lying out
name: workbench_messy_2
workspace: {size: [0.8, 0.55]}
objects:
  - id: vise
    label: vise
    shape: box
    size: [0.16, 0.12, 0.13]
    pose: [0.29, 0.18, 0]
    color: [0.35, 0.4, 0.45]
    mass: 6
  - id: tool_tray
    label: tool tray
    shape: box
    size: [0.44, 0.19, 0.06]
    pose: [-0.17, 0.17, 0]
    support: true
    container: true
    wall: 0.006
    color: [0.8, 0.15, 0.1]
    mass: 0.9
  - id: screwdriver_1
    label: screwdriver
    shape: box
    size: [0.2, 0.03, 0.03]
    pose: [-0.27, 0.11, 0]
    z: 0.006
    "on": tool_tray
    color: [0.95, 0.8, 0.1]
    mass: 0.1
  - id: screwdriver_2
    label: screwdriver
    shape: box
    size: [0.2, 0.03, 0.03]
    pose: [0.28, -0.22, 10]
    color: [0.85, 0.1, 0.1]
    mass: 0.1
  - id: pliers
    label: pliers
    shape: box
    size: [0.18, 0.06, 0.02]
    pose: [-0.055, 0.215, 0]
    z: 0.006
    "on": tool_tray
    color: [0.1, 0.3, 0.8]
    mass: 0.25
  - id: hammer
    label: hammer
    shape: box
    size: [0.3, 0.1, 0.035]
    pose: [-0.17, 0, 0]
    color: [0.55, 0.35, 0.2]
    mass: 0.6
  - id: tape_measure
    label: tape measure
    shape: box
    size: [0.075, 0.075, 0.045]
    pose: [0.1, 0.17, 0]
    color: [1, 0.85, 0]
    mass: 0.3
  - id: jar
    label: jar
    shape: cylinder
    size: [0.09, 0.09, 0.11]
    pose: [0.27, 0.03, 0]
    color: [0.85, 0.9, 0.9]
    mass: 0.5
  - id: drill
    label: drill
    shape: box
    size: [0.24, 0.08, 0.2]
    pose: [0.13, -0.12, 0]
    color: [0.1, 0.5, 0.3]
    mass: 1.5
  - id: safety_glasses
    label: safety glasses
    shape: ellipsoid
    size: [0.15, 0.06, 0.05]
    pose: [0.35, -0.06, 90]
    color: [0.9, 0.9, 0.3]
    mass: 0.05
  - id: screwdriver_3
    label: screwdriver
    shape: box
    size: [0.2, 0.03, 0.03]
    pose: [-0.2, -0.2, 170]
    color: [0.2, 0.7, 0.2]
    mass: 0.1
