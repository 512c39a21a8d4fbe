# The morning after a night out: the night-out kit still at the front left, a lip gloss (never
# seen before) and a hair clip (no rule) on the table; the foundation is not there.
name: vanity_c2
workspace: {size: [0.75, 0.5]}
objects:
  - id: mirror
    label: mirror
    shape: box
    size: [0.32, 0.1, 0.4]
    pose: [0.0, 0.18, 0.0]
    color: [0.85, 0.85, 0.88]
    mass: 3.0
  - id: perfume_tray
    label: tray
    shape: box
    size: [0.18, 0.12, 0.02]
    pose: [-0.27, 0.16, 0.0]
    support: true
    container: true
    wall: 0.005
    color: [0.8, 0.8, 0.82]
  - id: perfume_1
    label: perfume
    shape: box
    size: [0.06, 0.04, 0.11]
    pose: [-0.31, 0.16, 0.0]
    z: 0.005
    "on": perfume_tray
    color: [0.85, 0.7, 0.3]
  - id: perfume_2
    label: perfume
    shape: cylinder
    size: [0.05, 0.05, 0.12]
    pose: [-0.3, -0.15, 0.0]
    color: [0.95, 0.6, 0.75]
  - id: organizer
    label: lipstick holder
    shape: box
    size: [0.16, 0.08, 0.06]
    pose: [0.26, 0.16, 0.0]
    support: true
    container: true
    wall: 0.004
    color: [0.88, 0.92, 0.96]
  - id: lipstick_1
    label: lipstick
    shape: cylinder
    size: [0.022, 0.022, 0.08]
    pose: [-0.24, -0.15, 0.0]
    color: [0.8, 0.05, 0.1]
  - id: lipstick_2
    label: lipstick
    shape: cylinder
    size: [0.022, 0.022, 0.08]
    pose: [0.24, 0.16, 0.0]
    z: 0.004
    "on": organizer
    color: [0.95, 0.45, 0.6]
  - id: lipstick_3
    label: lipstick
    shape: cylinder
    size: [0.022, 0.022, 0.08]
    pose: [0.275, 0.16, 0.0]
    z: 0.004
    "on": organizer
    color: [0.8, 0.6, 0.5]
  - id: ring_dish
    label: ring dish
    shape: cylinder
    size: [0.09, 0.09, 0.02]
    pose: [-0.08, -0.02, 0.0]
    support: true
    container: true
    wall: 0.003
    color: [0.97, 0.97, 0.97]
  - id: ring
    label: ring
    shape: cylinder
    size: [0.022, 0.022, 0.007]
    pose: [-0.08, -0.02, 0.0]
    z: 0.003
    "on": ring_dish
    color: [0.9, 0.75, 0.3]
  - id: compact
    label: compact
    shape: cylinder
    size: [0.07, 0.07, 0.015]
    pose: [-0.17, -0.15, 0.0]
    color: [0.1, 0.1, 0.1]
  - id: palette
    label: eyeshadow palette
    shape: box
    size: [0.18, 0.09, 0.015]
    pose: [0.0, -0.15, 0.0]
    color: [0.85, 0.6, 0.6]
  - id: nail_polish_1
    label: nail polish
    shape: cylinder
    size: [0.035, 0.035, 0.07]
    pose: [0.24, -0.03, 0.0]
    color: [0.85, 0.1, 0.15]
  - id: nail_polish_2
    label: nail polish
    shape: cylinder
    size: [0.035, 0.035, 0.07]
    pose: [0.3, -0.03, 0.0]
    color: [0.1, 0.6, 0.6]
  - id: lip_gloss
    label: lip gloss
    shape: cylinder
    size: [0.02, 0.02, 0.09]
    pose: [0.12, 0.04, 0.0]
    color: [0.95, 0.7, 0.8]
  - id: hair_clip
    label: hair clip
    shape: box
    size: [0.09, 0.03, 0.02]
    pose: [0.16, -0.08, 20.0]
    color: [0.2, 0.2, 0.6]
