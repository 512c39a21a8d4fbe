name: lab_bench
workspace:
  size: [0.7, 0.5]
objects:
- id: tray
  label: tray
  shape: box
  size: [0.3, 0.2, 0.02]
  pose: [-0.18, 0.12, 0]
  support: true
  color: [0.95, 0.95, 0.95]
  mass: 0.4
- id: flask
  label: flask
  shape: cylinder
  size: [0.08, 0.08, 0.14]
  pose: [-0.26, 0.12, 0]
  z: 0.02
  'on': tray
  support: true
  container: true
  wall: 0.003
  color: [0.85, 0.92, 0.95]
  mass: 0.15
  friction: 0.4
- id: petri_dish
  label: petri dish
  shape: cylinder
  size: [0.09, 0.09, 0.015]
  pose: [-0.12, 0.12, 0]
  z: 0.02
  'on': tray
  support: true
  container: true
  wall: 0.002
  color: [0.85, 0.92, 0.95]
  mass: 0.03
  friction: 0.4
- id: beaker_1
  label: beaker
  shape: cylinder
  size: [0.05, 0.05, 0.07]
  pose: [0.04, -0.02, 0]
  support: true
  container: true
  wall: 0.002
  color: [0.85, 0.92, 0.95]
  mass: 0.05
  friction: 0.4
- id: beaker_2
  label: beaker
  shape: cylinder
  size: [0.07, 0.07, 0.09]
  pose: [0.14, -0.02, 0]
  support: true
  container: true
  wall: 0.002
  color: [0.85, 0.92, 0.95]
  mass: 0.08
  friction: 0.4
- id: beaker_3
  label: beaker
  shape: cylinder
  size: [0.09, 0.09, 0.12]
  pose: [0.26, -0.02, 0]
  support: true
  container: true
  wall: 0.003
  color: [0.85, 0.92, 0.95]
  mass: 0.14
  friction: 0.4
- id: rack
  label: test tube rack
  shape: box
  size: [0.18, 0.07, 0.08]
  pose: [0.18, 0.17, 0]
  stackable: false
  color: [0.15, 0.3, 0.8]
  mass: 0.25
- id: bunsen_burner
  label: bunsen burner
  shape: cylinder
  size: [0.09, 0.09, 0.15]
  pose: [0.28, -0.18, 0]
  stackable: false
  color: [0.6, 0.6, 0.6]
  mass: 0.6
- id: wash_bottle
  label: wash bottle
  shape: cylinder
  size: [0.07, 0.07, 0.18]
  pose: [0.02, 0.16, 0]
  stackable: false
  color: [0.95, 0.95, 0.95]
  mass: 0.3
- id: goggles
  label: goggles
  shape: box
  size: [0.17, 0.07, 0.06]
  pose: [-0.24, -0.12, 0]
  stackable: false
  color: [0.7, 0.9, 0.7]
  mass: 0.08
- id: notebook
  label: notebook
  shape: box
  size: [0.21, 0.15, 0.01]
  pose: [0.05, -0.17, 0]
  support: true
  color: [0.2, 0.3, 0.6]
  mass: 0.2
- id: scalpel
  label: scalpel
  shape: box
  size: [0.14, 0.012, 0.008]
  pose: [-0.2, -0.21, 0]
  color: [0.6, 0.6, 0.6]
  mass: 0.02
- id: pipette
  label: pipette
  shape: box
  size: [0.15, 0.015, 0.015]
  pose: [-0.1, -0.04, 0]
  color: [0.85, 0.92, 0.95]
  mass: 0.01
