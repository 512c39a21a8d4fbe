name: post_office_counter
# Post office counter: a postal scale, a big brown and a small white parcel, a postcard, a mail tray
# with an envelope and a roll of stamps on it, a coin dish, a pen cup with a pen, a weighted
# tape dispenser and a customer's wallet.
workspace: {size: [0.80, 0.55]}
objects:
  - id: scale
    label: scale
    shape: box
    size: [0.20, 0.20, 0.05]
    pose: [0.25, 0.14, 0]
    support: true
    color: [0.8, 0.8, 0.8]
    mass: 1.8
    friction: 0.6
  - id: parcel_big
    label: parcel
    shape: box
    size: [0.25, 0.18, 0.12]
    pose: [-0.26, 0.15, 0]
    color: [0.7, 0.55, 0.35]
    mass: 1.4
    friction: 0.5        # cardboard
  - id: parcel_small
    label: parcel
    shape: box
    size: [0.16, 0.10, 0.08]
    pose: [0.00, 0.16, 0]
    color: [0.93, 0.93, 0.9]
    mass: 0.6
    friction: 0.5
  - id: postcard
    label: postcard
    shape: box
    size: [0.148, 0.105, 0.0004]
    pose: [-0.30, -0.12, 0]
    color: [0.3, 0.6, 0.9]
    mass: 0.003
    friction: 0.4
  - id: mail_tray
    label: tray
    shape: box
    size: [0.24, 0.18, 0.03]
    pose: [0.22, -0.14, 0]
    support: true
    color: [0.2, 0.2, 0.2]
    mass: 0.5
    friction: 0.5
  - id: envelope
    label: envelope
    shape: box
    size: [0.162, 0.114, 0.003]
    pose: [0.185, -0.14, 0]
    z: 0.03
    "on": mail_tray
    color: [0.95, 0.95, 0.9]
    mass: 0.02
    friction: 0.4
  - id: stamp_roll
    label: stamp roll
    shape: cylinder
    size: [0.06, 0.06, 0.025]
    pose: [0.30, -0.14, 0]
    z: 0.03
    "on": mail_tray
    color: [0.9, 0.2, 0.2]
    mass: 0.05
    friction: 0.5
  - id: coin_dish
    label: dish
    shape: cylinder
    size: [0.10, 0.10, 0.025]
    pose: [0.02, -0.19, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.6, 0.6, 0.6]
    mass: 0.1
    friction: 0.4
  - id: pen_cup
    label: pen cup
    shape: cylinder
    size: [0.08, 0.08, 0.10]
    pose: [-0.05, 0.02, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.1, 0.1, 0.1]
    mass: 0.15
    friction: 0.5
  - id: pen
    label: pen
    shape: cylinder
    size: [0.012, 0.012, 0.14]
    pose: [-0.05, 0.02, 0]
    z: 0.004
    "on": pen_cup
    color: [0.1, 0.2, 0.8]
    mass: 0.012
    friction: 0.4
  - id: tape_dispenser
    label: tape dispenser
    shape: box
    size: [0.15, 0.06, 0.08]
    pose: [0.10, 0.00, 0]
    color: [0.15, 0.15, 0.15]
    mass: 0.7            # weighted desk dispenser
    friction: 0.9        # rubber base and sides
  - id: wallet
    label: wallet
    shape: box
    size: [0.115, 0.09, 0.010]
    pose: [-0.10, -0.12, 0]
    color: [0.35, 0.2, 0.1]
    mass: 0.12
    friction: 0.6        # leather
