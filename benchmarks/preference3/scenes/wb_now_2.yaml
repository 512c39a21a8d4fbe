name: wb_now_2
workspace:
  size: [0.8, 0.55]
objects:
- id: vise
  label: vise
  shape: box
  size: [0.2, 0.15, 0.12]
  pose: [-0.29, 0.17, 0]
  mass: 6.0
  color: [0.3, 0.35, 0.4]
- id: bench_grinder
  label: bench grinder
  shape: box
  size: [0.26, 0.16, 0.2]
  pose: [0.26, 0.15, 0]
  mass: 8.0
  color: [0.2, 0.3, 0.6]
- id: tool_caddy
  label: tool caddy
  shape: box
  size: [0.3, 0.12, 0.08]
  pose: [-0.03, 0.19, 0]
  support: true
  container: true
  wall: 0.005
  color: [0.7, 0.1, 0.1]
- id: screwdriver_1
  label: screwdriver
  shape: box
  size: [0.2, 0.03, 0.03]
  pose: [-0.16, -0.05, 80]
  color: [0.9, 0.1, 0.1]
- id: screwdriver_2
  label: screwdriver
  shape: box
  size: [0.2, 0.03, 0.03]
  pose: [-0.07, 0.195, 0]
  'on': tool_caddy
  color: [0.95, 0.85, 0.1]
  z: 0.005
- id: pliers
  label: pliers
  shape: box
  size: [0.18, 0.06, 0.02]
  pose: [0.25, 0.02, 0]
  color: [0.1, 0.3, 0.8]
- id: parts_tray
  label: parts tray
  shape: box
  size: [0.2, 0.12, 0.035]
  pose: [0.05, -0.05, 0]
  support: true
  container: true
  wall: 0.004
  color: [0.6, 0.6, 0.6]
- id: tape_measure
  label: tape measure
  shape: cylinder
  size: [0.075, 0.075, 0.045]
  pose: [0.28, -0.12, 0]
  color: [1.0, 0.85, 0.0]
- id: bits_box
  label: drill bit box
  shape: box
  size: [0.08, 0.05, 0.025]
  pose: [0.1, -0.06, 0]
  'on': parts_tray
  color: [0.2, 0.2, 0.2]
  z: 0.004
- id: utility_knife
  label: utility knife
  shape: box
  size: [0.15, 0.025, 0.02]
  pose: [-0.3, -0.19, 0]
  color: [1.0, 0.5, 0.0]
- id: screwdriver_3
  label: screwdriver
  shape: box
  size: [0.2, 0.03, 0.03]
  pose: [0.17, -0.2, 20]
  color: [0.1, 0.7, 0.2]
- id: glue
  label: wood glue
  shape: cylinder
  size: [0.06, 0.06, 0.16]
  pose: [-0.1, -0.21, 0]
  color: [0.95, 0.95, 0.9]
