name: picnic
workspace:
  size: [0.8, 0.55]
objects:
- id: basket
  label: basket
  shape: box
  size: [0.34, 0.24, 0.18]
  pose: [-0.21, 0.135, 0]
  support: true
  container: true
  wall: 0.01
  color: [0.55, 0.35, 0.18]
  mass: 0.6
- id: plate
  label: plate
  shape: cylinder
  size: [0.24, 0.24, 0.02]
  pose: [0.12, 0.13, 0]
  support: true
  color: [0.95, 0.95, 0.95]
  mass: 0.3
- id: sandwich
  label: sandwich
  shape: box
  size: [0.12, 0.1, 0.04]
  pose: [0.12, 0.13, 0]
  z: 0.02
  'on': plate
  color: [0.9, 0.8, 0.55]
  mass: 0.15
- id: bottle_1
  label: bottle
  shape: cylinder
  size: [0.07, 0.07, 0.26]
  pose: [0.33, 0.21, 0]
  color: [0.6, 0.8, 0.95]
  mass: 0.55
  friction: 0.5
- id: bottle_2
  label: bottle
  shape: cylinder
  size: [0.065, 0.065, 0.19]
  pose: [0.33, 0.07, 0]
  color: [0.95, 0.85, 0.2]
  mass: 0.4
  friction: 0.5
- id: cup_1
  label: cup
  shape: cylinder
  size: [0.08, 0.08, 0.1]
  pose: [-0.3, -0.16, 0]
  support: true
  container: true
  wall: 0.003
  color: [0.8, 0.1, 0.1]
  mass: 0.02
- id: cup_2
  label: cup
  shape: cylinder
  size: [0.08, 0.08, 0.1]
  pose: [-0.17, -0.18, 0]
  support: true
  container: true
  wall: 0.003
  color: [0.15, 0.3, 0.8]
  mass: 0.02
- id: apple_1
  label: apple
  shape: ellipsoid
  size: [0.08, 0.08, 0.075]
  pose: [0.04, -0.19, 0]
  color: [0.8, 0.1, 0.1]
  mass: 0.18
- id: apple_2
  label: apple
  shape: ellipsoid
  size: [0.08, 0.08, 0.075]
  pose: [0.14, -0.2, 0]
  color: [0.8, 0.1, 0.1]
  mass: 0.18
- id: apple_3
  label: apple
  shape: ellipsoid
  size: [0.08, 0.08, 0.075]
  pose: [0.24, -0.18, 0]
  color: [0.5, 0.8, 0.2]
  mass: 0.17
- id: banana
  label: banana
  shape: ellipsoid
  size: [0.19, 0.04, 0.04]
  pose: [0.35, -0.12, 90]
  color: [0.95, 0.85, 0.2]
  mass: 0.12
- id: knife
  label: knife
  shape: box
  size: [0.21, 0.02, 0.015]
  pose: [-0.05, -0.06, 0]
  color: [0.6, 0.6, 0.6]
  mass: 0.08
- id: sunscreen
  label: sunscreen
  shape: box
  size: [0.15, 0.05, 0.035]
  pose: [-0.3, -0.04, 0]
  color: [0.95, 0.5, 0.1]
  mass: 0.2
