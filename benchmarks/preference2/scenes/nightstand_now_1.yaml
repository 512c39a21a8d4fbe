name: nightstand_now_1
workspace: {size: [0.6, 0.45]}
objects:
  - id: lamp
    label: lamp
    shape: cylinder
    size: [0.14, 0.14, 0.38]
    pose: [0.2, 0.12, 0]
    stackable: false
    color: [0.85, 0.8, 0.7]
    mass: 1.8
  - id: alarm_clock
    label: alarm clock
    shape: box
    size: [0.11, 0.06, 0.07]
    pose: [-0.2, 0.17, 0]
    color: [0.95, 0.95, 0.95]
    mass: 0.25
  - id: trinket_dish
    label: dish
    shape: cylinder
    size: [0.16, 0.16, 0.025]
    pose: [-0.02, 0.12, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.9, 0.85, 0.6]
    mass: 0.2
  - id: book
    label: book
    shape: box
    size: [0.18, 0.11, 0.025]
    pose: [-0.15, -0.12, 0]
    color: [0.2, 0.35, 0.55]
    mass: 0.35
  - id: coaster
    label: coaster
    shape: cylinder
    size: [0.1, 0.1, 0.005]
    pose: [0.2, -0.12, 0]
    support: true
    color: [0.6, 0.45, 0.3]
    mass: 0.03
  - id: tea_mug
    label: mug
    shape: cylinder
    size: [0.085, 0.085, 0.095]
    pose: [0.2, -0.12, 0]
    z: 0.005
    "on": coaster
    support: true
    container: true
    wall: 0.006
    color: [0.3, 0.55, 0.45]
    mass: 0.4
  - id: water_glass
    label: glass
    shape: cylinder
    size: [0.075, 0.075, 0.12]
    pose: [0.0, -0.1, 0]
    color: [0.85, 0.92, 0.95]
    mass: 0.25
  - id: phone
    label: phone
    shape: box
    size: [0.15, 0.072, 0.008]
    pose: [0.045, -0.185, 0]
    color: [0.15, 0.15, 0.18]
    mass: 0.19
  - id: glasses_case
    label: glasses case
    shape: box
    size: [0.16, 0.06, 0.04]
    pose: [0.1, -0.06, 90]
    color: [0.55, 0.1, 0.15]
    mass: 0.08
  - id: watch
    label: watch
    shape: box
    size: [0.09, 0.04, 0.012]
    pose: [-0.27, -0.12, 90]
    color: [0.8, 0.7, 0.4]
    mass: 0.07
  - id: hair_clip_1
    label: hair clip
    shape: box
    size: [0.06, 0.03, 0.03]
    pose: [0.095, 0.16, 90]
    color: [0.2, 0.15, 0.1]
    mass: 0.02
