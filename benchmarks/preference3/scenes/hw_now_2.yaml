name: hw_now_2
workspace:
  size: [0.7, 0.5]
objects:
- id: lamp
  label: desk lamp
  shape: cylinder
  size: [0.16, 0.16, 0.4]
  pose: [-0.26, 0.15, 0]
  mass: 1.8
  color: [0.5, 0.5, 0.5]
- id: workbook
  label: workbook
  shape: box
  size: [0.21, 0.28, 0.008]
  pose: [0.0, -0.05, 0]
  support: true
  color: [0.2, 0.4, 0.85]
- id: pencil_case
  label: pencil case
  shape: box
  size: [0.21, 0.07, 0.035]
  pose: [0.0, 0.14, 0]
  support: true
  container: true
  wall: 0.003
  color: [0.85, 0.15, 0.15]
- id: pencil_1
  label: pencil
  shape: box
  size: [0.175, 0.008, 0.008]
  pose: [0.0, 0.125, 0]
  'on': pencil_case
  color: &id001 [0.95, 0.8, 0.1]
  z: 0.003
- id: pencil_2
  label: pencil
  shape: box
  size: [0.175, 0.008, 0.008]
  pose: [-0.12, -0.21, 0]
  color: *id001
- id: calculator
  label: calculator
  shape: box
  size: [0.08, 0.15, 0.015]
  pose: [0.17, -0.06, 0]
  color: [0.15, 0.15, 0.15]
- id: ruler
  label: ruler
  shape: box
  size: [0.3, 0.03, 0.006]
  pose: [0.0, 0.205, 0]
  color: [0.8, 0.65, 0.4]
- id: water_bottle
  label: water bottle
  shape: cylinder
  size: [0.07, 0.07, 0.22]
  pose: [0.28, 0.16, 0]
  color: [0.2, 0.7, 0.3]
- id: pen
  label: pen
  shape: box
  size: [0.14, 0.012, 0.012]
  pose: [0.2, -0.2, 15]
  color: [0.1, 0.2, 0.8]
- id: phone
  label: phone
  shape: box
  size: [0.075, 0.155, 0.008]
  pose: [0.19, 0.06, 90]
  color: [0.1, 0.1, 0.1]
