name: mending
recorded: 2026-12-20
workspace:
  size: [0.8, 0.5]
objects:
- id: sewing_machine
  label: sewing machine
  shape: box
  size: [0.4, 0.18, 0.3]
  pose: [0.18, 0.15, 0]
  mass: 7.0
  color: [0.95, 0.95, 0.95]
- id: pin_cushion
  label: pin cushion
  shape: ellipsoid
  size: [0.08, 0.08, 0.045]
  pose: [-0.1, 0.18, 0]
  color: [0.85, 0.1, 0.15]
- id: spool_tray
  label: spool tray
  shape: box
  size: [0.18, 0.08, 0.02]
  pose: [-0.25, 0.18, 0]
  support: true
  container: true
  wall: 0.004
  color: [0.7, 0.55, 0.35]
- id: spool_1
  label: spool
  shape: cylinder
  size: [0.03, 0.03, 0.05]
  pose: [-0.3, 0.18, 0]
  'on': spool_tray
  color: [0.9, 0.1, 0.1]
  z: 0.004
- id: spool_2
  label: spool
  shape: cylinder
  size: [0.03, 0.03, 0.05]
  pose: [-0.26, 0.18, 0]
  'on': spool_tray
  color: [0.1, 0.2, 0.9]
  z: 0.004
- id: spool_3
  label: spool
  shape: cylinder
  size: [0.03, 0.03, 0.05]
  pose: [-0.22, 0.18, 0]
  'on': spool_tray
  color: [0.95, 0.95, 0.95]
  z: 0.004
- id: scissors
  label: scissors
  shape: box
  size: [0.21, 0.08, 0.015]
  pose: [0.12, -0.05, 0]
  color: [0.95, 0.5, 0.1]
- id: button_tin
  label: button tin
  shape: cylinder
  size: [0.1, 0.1, 0.04]
  pose: [-0.05, -0.05, 0]
  support: true
  container: true
  wall: 0.003
  color: [0.2, 0.4, 0.8]
- id: thimble
  label: thimble
  shape: cylinder
  size: [0.02, 0.02, 0.025]
  pose: [-0.05, -0.05, 0]
  'on': button_tin
  color: [0.75, 0.75, 0.78]
  z: 0.003
- id: tape_measure
  label: tape measure
  shape: cylinder
  size: [0.06, 0.06, 0.02]
  pose: [-0.2, -0.05, 0]
  color: [1.0, 0.9, 0.2]
- id: seam_ripper
  label: seam ripper
  shape: box
  size: [0.11, 0.015, 0.015]
  pose: [-0.1, 0.1, 0]
  color: [0.2, 0.6, 0.9]
