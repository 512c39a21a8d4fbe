name: pharmacy
workspace:
  size: [0.7, 0.5]
objects:
- id: scale
  label: scale
  shape: box
  size: [0.13, 0.11, 0.035]
  pose: [0.22, 0.15, 0]
  support: true
  color: [0.95, 0.95, 0.95]
  mass: 0.6
- id: bandages
  label: bandages
  shape: box
  size: [0.12, 0.1, 0.05]
  pose: [0.22, 0.15, 0]
  z: 0.035
  'on': scale
  color: [0.95, 0.9, 0.85]
  mass: 0.1
- id: tray
  label: tray
  shape: box
  size: [0.28, 0.14, 0.02]
  pose: [-0.2, 0.15, 0]
  support: true
  color: [0.6, 0.8, 0.9]
  mass: 0.3
- id: blister_1
  label: blister pack
  shape: box
  size: [0.09, 0.045, 0.006]
  pose: [-0.28, 0.15, 0]
  z: 0.02
  'on': tray
  color: [0.8, 0.8, 0.85]
  mass: 0.01
- id: blister_2
  label: blister pack
  shape: box
  size: [0.09, 0.045, 0.006]
  pose: [-0.18, 0.15, 0]
  z: 0.02
  'on': tray
  color: [0.8, 0.8, 0.85]
  mass: 0.01
- id: basket
  label: basket
  shape: box
  size: [0.14, 0.15, 0.08]
  pose: [0.02, 0.165, 0]
  support: true
  container: true
  wall: 0.005
  color: [0.15, 0.3, 0.8]
  mass: 0.15
- id: med_red
  label: medicine box
  shape: box
  size: [0.06, 0.06, 0.04]
  pose: [-0.18, -0.1, 0]
  color: [0.8, 0.1, 0.1]
  mass: 0.05
- id: med_left
  label: medicine box
  shape: box
  size: [0.06, 0.06, 0.04]
  pose: [-0.243, -0.1, 0]
  color: [0.95, 0.95, 0.95]
  mass: 0.05
- id: med_right
  label: medicine box
  shape: box
  size: [0.06, 0.06, 0.04]
  pose: [-0.117, -0.1, 0]
  color: [0.95, 0.95, 0.95]
  mass: 0.05
- id: med_front
  label: medicine box
  shape: box
  size: [0.06, 0.06, 0.04]
  pose: [-0.18, -0.163, 0]
  color: [0.15, 0.3, 0.8]
  mass: 0.05
- id: med_back
  label: medicine box
  shape: box
  size: [0.06, 0.06, 0.04]
  pose: [-0.18, -0.037, 0]
  color: [0.2, 0.65, 0.2]
  mass: 0.05
- id: bottle_1
  label: pill bottle
  shape: cylinder
  size: [0.045, 0.045, 0.08]
  pose: [0.0, -0.03, 0]
  color: [0.95, 0.5, 0.1]
  mass: 0.06
- id: bottle_2
  label: pill bottle
  shape: cylinder
  size: [0.05, 0.05, 0.1]
  pose: [0.09, -0.04, 0]
  color: [0.95, 0.95, 0.95]
  mass: 0.08
- id: bottle_3
  label: pill bottle
  shape: cylinder
  size: [0.04, 0.04, 0.065]
  pose: [0.18, -0.02, 0]
  color: [0.95, 0.5, 0.1]
  mass: 0.04
- id: sanitizer
  label: sanitizer
  shape: cylinder
  size: [0.07, 0.07, 0.19]
  pose: [0.3, -0.05, 0]
  stackable: false
  color: [0.7, 0.9, 1.0]
  mass: 0.45
- id: scissors
  label: scissors
  shape: box
  size: [0.16, 0.07, 0.015]
  pose: [0.05, -0.19, 0]
  color: [0.6, 0.6, 0.6]
  mass: 0.06
- id: thermometer
  label: thermometer
  shape: box
  size: [0.13, 0.02, 0.015]
  pose: [0.22, -0.14, 0]
  color: [0.95, 0.95, 0.95]
  mass: 0.02
- id: syringe
  label: syringe
  shape: box
  size: [0.12, 0.015, 0.015]
  pose: [0.22, -0.2, 0]
  color: [0.85, 0.92, 0.95]
  mass: 0.01
- id: receipt
  label: receipt
  shape: box
  size: [0.08, 0.14, 0.001]
  pose: [-0.3, 0.0, 0]
  support: true
  color: [0.95, 0.95, 0.95]
  mass: 0.002
