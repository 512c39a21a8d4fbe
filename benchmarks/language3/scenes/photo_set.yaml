name: photo_set
workspace:
  size: [0.7, 0.5]
objects:
- id: camera
  label: camera
  shape: box
  size: [0.13, 0.08, 0.09]
  pose: [-0.15, -0.1, 0]
  color: [0.08, 0.08, 0.08]
  mass: 0.7
- id: lens_1
  label: lens
  shape: cylinder
  size: [0.08, 0.08, 0.15]
  pose: [0.05, 0.15, 0]
  color: [0.08, 0.08, 0.08]
  mass: 0.6
- id: lens_2
  label: lens
  shape: cylinder
  size: [0.07, 0.07, 0.06]
  pose: [0.15, 0.15, 0]
  color: [0.08, 0.08, 0.08]
  mass: 0.3
- id: lens_3
  label: lens
  shape: cylinder
  size: [0.065, 0.065, 0.025]
  pose: [0.25, 0.15, 0]
  color: [0.08, 0.08, 0.08]
  mass: 0.12
- id: lens_cap
  label: lens cap
  shape: cylinder
  size: [0.07, 0.07, 0.01]
  pose: [-0.02, 0.03, 0]
  color: [0.08, 0.08, 0.08]
  mass: 0.01
- id: reflector
  label: reflector
  shape: cylinder
  size: [0.25, 0.25, 0.003]
  pose: [-0.2, 0.12, 0]
  support: true
  color: [0.85, 0.85, 0.9]
  mass: 0.1
- id: perfume
  label: perfume bottle
  shape: box
  size: [0.06, 0.04, 0.1]
  pose: [-0.2, 0.1, 0]
  z: 0.003
  'on': reflector
  stackable: false
  color: [0.9, 0.6, 0.7]
  mass: 0.25
  friction: 0.4
- id: vase
  label: vase
  shape: cylinder
  size: [0.1, 0.1, 0.22]
  pose: [0.2, -0.05, 0]
  support: true
  container: true
  wall: 0.005
  color: [0.2, 0.5, 0.5]
  mass: 0.5
- id: case
  label: case
  shape: box
  size: [0.1, 0.1, 0.08]
  pose: [-0.29, -0.17, 0]
  support: true
  container: true
  wall: 0.005
  color: [0.6, 0.6, 0.6]
  mass: 0.15
- id: battery_1
  label: battery
  shape: box
  size: [0.04, 0.055, 0.02]
  pose: [0.26, -0.19, 0]
  color: [0.08, 0.08, 0.08]
  mass: 0.05
- id: battery_2
  label: battery
  shape: box
  size: [0.04, 0.055, 0.02]
  pose: [0.31, -0.19, 0]
  color: [0.08, 0.08, 0.08]
  mass: 0.05
- id: memory_card
  label: memory card
  shape: box
  size: [0.024, 0.032, 0.002]
  pose: [0.15, -0.21, 0]
  color: [0.15, 0.3, 0.8]
  mass: 0.002
- id: lens_cloth
  label: lens cloth
  shape: box
  size: [0.14, 0.14, 0.002]
  pose: [0.02, -0.175, 0]
  support: true
  color: [0.95, 0.85, 0.2]
  mass: 0.01
