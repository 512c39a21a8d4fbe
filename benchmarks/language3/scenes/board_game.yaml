name: board_game
workspace:
  size: [0.8, 0.55]
objects:
- id: board
  label: board
  shape: box
  size: [0.4, 0.4, 0.01]
  pose: [-0.12, 0.0, 0]
  support: true
  color: [0.9, 0.85, 0.7]
  mass: 0.5
- id: pawn_red
  label: pawn
  shape: cylinder
  size: [0.025, 0.025, 0.045]
  pose: [-0.25, -0.12, 0]
  z: 0.01
  'on': board
  stackable: false
  color: [0.8, 0.1, 0.1]
  mass: 0.01
- id: pawn_blue
  label: pawn
  shape: cylinder
  size: [0.025, 0.025, 0.045]
  pose: [-0.1, 0.05, 0]
  z: 0.01
  'on': board
  stackable: false
  color: [0.15, 0.3, 0.8]
  mass: 0.01
- id: pawn_green
  label: pawn
  shape: cylinder
  size: [0.025, 0.025, 0.045]
  pose: [0.0, 0.12, 0]
  z: 0.01
  'on': board
  stackable: false
  color: [0.2, 0.65, 0.2]
  mass: 0.01
- id: pawn_yellow
  label: pawn
  shape: cylinder
  size: [0.025, 0.025, 0.045]
  pose: [-0.2, 0.14, 0]
  z: 0.01
  'on': board
  stackable: false
  color: [0.95, 0.85, 0.2]
  mass: 0.01
- id: box
  label: box
  shape: box
  size: [0.3, 0.2, 0.06]
  pose: [0.25, 0.16, 0]
  support: true
  container: true
  wall: 0.005
  color: [0.3, 0.2, 0.5]
  mass: 0.3
- id: cards
  label: cards
  shape: box
  size: [0.09, 0.065, 0.02]
  pose: [0.16, -0.01, 0]
  color: [0.8, 0.1, 0.1]
  mass: 0.1
- id: hourglass
  label: hourglass
  shape: cylinder
  size: [0.06, 0.06, 0.12]
  pose: [0.35, -0.02, 0]
  stackable: false
  color: [0.8, 0.7, 0.4]
  mass: 0.15
- id: bowl
  label: bowl
  shape: cylinder
  size: [0.16, 0.16, 0.07]
  pose: [0.18, -0.18, 0]
  support: true
  container: true
  wall: 0.004
  color: [0.95, 0.95, 0.95]
  mass: 0.3
- id: die_1
  label: die
  shape: box
  size: [0.016, 0.016, 0.016]
  pose: [0.31, -0.13, 0]
  color: [0.95, 0.95, 0.95]
  mass: 0.005
- id: die_2
  label: die
  shape: box
  size: [0.016, 0.016, 0.016]
  pose: [0.35, -0.15, 0]
  color: [0.8, 0.1, 0.1]
  mass: 0.005
- id: pencil
  label: pencil
  shape: box
  size: [0.17, 0.008, 0.008]
  pose: [-0.12, -0.24, 0]
  color: [0.95, 0.85, 0.2]
  mass: 0.005
- id: score_sheet
  label: score sheet
  shape: box
  size: [0.07, 0.1, 0.001]
  pose: [-0.36, 0.15, 0]
  support: true
  color: [0.95, 0.95, 0.95]
  mass: 0.003
