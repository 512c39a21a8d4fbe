# "reading" (Sunday 1 June): glasses case out, left of the book; hand cream in front of the lamp.
name: reading
recorded: 2025-06-01
workspace: {size: [0.6, 0.5]}
objects:
  - id: lamp
    label: lamp
    shape: cylinder
    size: [0.16, 0.16, 0.4]
    pose: [-0.19, 0.14, 0.0]
    color: [0.9, 0.85, 0.7]
    mass: 1.5
  - id: coaster
    label: coaster
    shape: cylinder
    size: [0.1, 0.1, 0.006]
    pose: [0.0, 0.16, 0.0]
    support: true
    color: [0.7, 0.55, 0.35]
  - id: glass
    label: glass
    shape: cylinder
    size: [0.07, 0.07, 0.12]
    pose: [0.0, 0.16, 0.0]
    support: true
    container: true
    wall: 0.003
    z: 0.006
    "on": coaster
    color: [0.85, 0.92, 0.95]
  - id: alarm_clock
    label: alarm clock
    shape: box
    size: [0.11, 0.06, 0.08]
    pose: [0.19, 0.17, 0.0]
    color: [0.95, 0.95, 0.95]
  - id: hand_cream
    label: hand cream
    shape: box
    size: [0.15, 0.04, 0.03]
    pose: [-0.19, 0.02, 0.0]
    color: [0.95, 0.85, 0.9]
  - id: earplugs
    label: earplug case
    shape: cylinder
    size: [0.05, 0.05, 0.02]
    pose: [0.04, 0.04, 0.0]
    color: [1.0, 0.55, 0.1]
  - id: book
    label: book
    shape: box
    size: [0.2, 0.13, 0.03]
    pose: [0.12, -0.12, 0.0]
    color: [0.1, 0.15, 0.4]
  - id: glasses_case
    label: glasses case
    shape: box
    size: [0.16, 0.06, 0.04]
    pose: [-0.03, -0.12, 90.0]
    color: [0.45, 0.3, 0.2]
    mass: 0.08
  - id: charger
    label: charging pad
    shape: box
    size: [0.1, 0.1, 0.01]
    pose: [-0.18, -0.12, 0.0]
    support: true
    color: [0.95, 0.95, 0.95]
  - id: phone
    label: phone
    shape: box
    size: [0.15, 0.075, 0.008]
    pose: [-0.18, -0.12, 0.0]
    z: 0.01
    "on": charger
    color: [0.05, 0.05, 0.05]
    mass: 0.18
