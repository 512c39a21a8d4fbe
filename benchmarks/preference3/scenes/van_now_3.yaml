name: van_now_3
workspace:
  size: [0.7, 0.5]
objects:
- id: mirror
  label: mirror
  shape: box
  size: [0.35, 0.12, 0.4]
  pose: [-0.01, 0.175, 6]
  mass: 3.0
  color: [0.85, 0.85, 0.9]
- id: makeup_tray
  label: makeup tray
  shape: box
  size: [0.24, 0.14, 0.03]
  pose: [0.0, -0.02, 0]
  support: true
  container: true
  wall: 0.004
  color: [0.95, 0.8, 0.85]
- id: brush_1
  label: brush
  shape: box
  size: [0.17, 0.015, 0.015]
  pose: [-0.02, -0.06, 0]
  'on': makeup_tray
  color: [0.1, 0.1, 0.1]
  z: 0.004
- id: brush_2
  label: brush
  shape: box
  size: [0.17, 0.015, 0.015]
  pose: [-0.02, -0.04, 0]
  'on': makeup_tray
  color: [0.6, 0.4, 0.3]
  z: 0.004
- id: compact
  label: compact
  shape: cylinder
  size: [0.07, 0.07, 0.015]
  pose: [0.25, -0.15, 0]
  color: [0.95, 0.6, 0.7]
- id: lipstick_holder
  label: lipstick holder
  shape: box
  size: [0.1, 0.05, 0.04]
  pose: [0.25, 0.1, 0]
  support: true
  container: true
  wall: 0.003
  color: [0.9, 0.9, 0.9]
- id: lipstick_1
  label: lipstick
  shape: cylinder
  size: [0.022, 0.022, 0.075]
  pose: [0.22, 0.1, 0]
  'on': lipstick_holder
  color: [0.95, 0.5, 0.6]
  z: 0.003
- id: lipstick_2
  label: lipstick
  shape: cylinder
  size: [0.022, 0.022, 0.075]
  pose: [0.25, 0.1, 0]
  'on': lipstick_holder
  color: [0.8, 0.05, 0.1]
  z: 0.003
- id: palette
  label: palette
  shape: box
  size: [0.18, 0.1, 0.012]
  pose: [-0.22, -0.15, 0]
  color: [0.3, 0.2, 0.25]
- id: perfume
  label: perfume
  shape: box
  size: [0.06, 0.04, 0.1]
  pose: [-0.25, 0.15, 0]
  color: [0.9, 0.8, 0.4]
- id: mascara
  label: mascara
  shape: box
  size: [0.12, 0.016, 0.016]
  pose: [0.21, -0.03, 0]
  color: [0.05, 0.05, 0.05]
- id: glass
  label: glass of water
  shape: cylinder
  size: [0.075, 0.075, 0.12]
  pose: [0.04, -0.17, 0]
  color: [0.8, 0.9, 1.0]
