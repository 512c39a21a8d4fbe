name: bar_now_3
workspace:
  size: [0.7, 0.45]
objects:
- id: gin
  label: gin bottle
  shape: cylinder
  size: [0.08, 0.08, 0.28]
  pose: [-0.28, 0.14, 0]
  mass: 1.1
  color: [0.6, 0.85, 0.7]
- id: vermouth
  label: vermouth bottle
  shape: cylinder
  size: [0.08, 0.08, 0.3]
  pose: [-0.18, 0.14, 0]
  mass: 1.2
  color: [0.5, 0.15, 0.1]
- id: shaker
  label: shaker
  shape: cylinder
  size: [0.09, 0.09, 0.22]
  pose: [-0.07, 0.14, 0]
  color: [0.8, 0.8, 0.82]
- id: jigger
  label: jigger
  shape: cylinder
  size: [0.045, 0.045, 0.08]
  pose: [0.24, 0.12, 0]
  color: [0.75, 0.75, 0.78]
  'on': ice_bucket
  z: 0.006
- id: ice_bucket
  label: ice bucket
  shape: cylinder
  size: [0.18, 0.18, 0.2]
  pose: [0.24, 0.12, 0]
  support: true
  container: true
  wall: 0.006
  mass: 0.8
  color: [0.7, 0.7, 0.72]
- id: bar_spoon
  label: bar spoon
  shape: box
  size: [0.3, 0.02, 0.01]
  pose: [0.15, 0.0, 0]
  color: [0.8, 0.8, 0.8]
- id: glass_1
  label: glass
  shape: cylinder
  size: [0.08, 0.08, 0.1]
  pose: [-0.3, 0.03, 0]
  support: true
  container: true
  wall: 0.003
  color: &id001 [0.85, 0.92, 0.95]
- id: glass_2
  label: glass
  shape: cylinder
  size: [0.08, 0.08, 0.1]
  pose: [-0.16, -0.13, 0]
  support: true
  container: true
  wall: 0.003
  color: *id001
- id: glass_3
  label: glass
  shape: cylinder
  size: [0.08, 0.08, 0.1]
  pose: [-0.07, -0.13, 0]
  support: true
  container: true
  wall: 0.003
  color: *id001
- id: lime_bowl
  label: lime bowl
  shape: cylinder
  size: [0.18, 0.18, 0.06]
  pose: [0.08, -0.12, 0]
  support: true
  container: true
  wall: 0.005
  color: [0.95, 0.95, 0.9]
- id: lime_1
  label: lime
  shape: ellipsoid
  size: [0.055, 0.05, 0.05]
  pose: [0.05, -0.14, 0]
  'on': lime_bowl
  color: [0.4, 0.8, 0.2]
  z: 0.005
- id: lime_2
  label: lime
  shape: ellipsoid
  size: [0.055, 0.05, 0.05]
  pose: [0.11, -0.14, 0]
  'on': lime_bowl
  color: [0.4, 0.8, 0.2]
  z: 0.005
- id: napkins
  label: cocktail napkins
  shape: box
  size: [0.12, 0.12, 0.004]
  pose: [0.26, -0.13, 0]
  support: true
  color: [0.9, 0.2, 0.2]
- id: sunglasses
  label: sunglasses
  shape: box
  size: [0.14, 0.05, 0.04]
  pose: [0.05, 0.14, 0]
  color: [0.1, 0.1, 0.1]
