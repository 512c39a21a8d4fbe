name: camping
workspace:
  size: [0.8, 0.55]
objects:
- id: stove
  label: stove
  shape: cylinder
  size: [0.2, 0.2, 0.1]
  pose: [-0.22, 0.12, 0]
  support: true
  color: [0.6, 0.6, 0.6]
  mass: 1.2
- id: pot
  label: pot
  shape: cylinder
  size: [0.18, 0.18, 0.1]
  pose: [0.05, 0.16, 0]
  support: true
  container: true
  wall: 0.005
  color: [0.6, 0.6, 0.6]
  mass: 0.35
- id: canister
  label: gas canister
  shape: cylinder
  size: [0.1, 0.1, 0.08]
  pose: [0.22, 0.19, 0]
  stackable: false
  color: [0.15, 0.3, 0.8]
  mass: 0.35
- id: lantern
  label: lantern
  shape: cylinder
  size: [0.1, 0.1, 0.2]
  pose: [0.34, 0.12, 0]
  stackable: false
  color: [0.2, 0.4, 0.2]
  mass: 0.4
- id: mug_1
  label: mug
  shape: cylinder
  size: [0.085, 0.085, 0.09]
  pose: [-0.3, -0.12, 0]
  support: true
  container: true
  wall: 0.005
  color: [0.2, 0.65, 0.2]
  mass: 0.12
- id: mug_2
  label: mug
  shape: cylinder
  size: [0.085, 0.085, 0.09]
  pose: [0.0, -0.05, 0]
  support: true
  container: true
  wall: 0.005
  color: [0.8, 0.1, 0.1]
  mass: 0.12
- id: can_1
  label: can
  shape: cylinder
  size: [0.075, 0.075, 0.11]
  pose: [0.15, -0.02, 0]
  color: [0.8, 0.3, 0.2]
  mass: 0.45
- id: can_2
  label: can
  shape: cylinder
  size: [0.075, 0.075, 0.11]
  pose: [0.26, -0.02, 0]
  color: [0.8, 0.3, 0.2]
  mass: 0.45
- id: map
  label: map
  shape: box
  size: [0.3, 0.21, 0.001]
  pose: [0.2, -0.17, 0]
  support: true
  color: [0.9, 0.9, 0.8]
  mass: 0.02
- id: compass
  label: compass
  shape: cylinder
  size: [0.05, 0.05, 0.015]
  pose: [0.15, -0.15, 0]
  z: 0.001
  'on': map
  color: [0.8, 0.1, 0.1]
  mass: 0.04
- id: knife
  label: knife
  shape: box
  size: [0.1, 0.025, 0.015]
  pose: [-0.3, -0.18, 0]
  color: [0.8, 0.1, 0.1]
  mass: 0.08
- id: headlamp
  label: headlamp
  shape: ellipsoid
  size: [0.08, 0.06, 0.05]
  pose: [-0.05, -0.18, 0]
  color: [0.08, 0.08, 0.08]
  mass: 0.09
- id: matches
  label: matches
  shape: box
  size: [0.05, 0.035, 0.015]
  pose: [-0.36, -0.02, 0]
  color: [0.9, 0.8, 0.3]
  mass: 0.02
