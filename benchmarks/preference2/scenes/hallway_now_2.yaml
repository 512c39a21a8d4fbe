name: hallway_now_2
workspace: {size: [0.8, 0.4]}
objects:
  - id: lamp
    label: lamp
    shape: cylinder
    size: [0.16, 0.16, 0.42]
    pose: [0.3, 0.1, 0]
    stackable: false
    color: [0.93, 0.9, 0.8]
    mass: 2.2
  - id: key_bowl
    label: bowl
    shape: cylinder
    size: [0.15, 0.15, 0.05]
    pose: [-0.04, 0.09, 0]
    support: true
    container: true
    wall: 0.006
    color: [0.15, 0.3, 0.65]
    mass: 0.45
  - id: valet_tray
    label: tray
    shape: box
    size: [0.24, 0.15, 0.03]
    pose: [-0.27, 0.1, 0]
    support: true
    container: true
    wall: 0.008
    color: [0.45, 0.28, 0.15]
    mass: 0.3
  - id: charging_pad
    label: charging pad
    shape: box
    size: [0.1, 0.1, 0.008]
    pose: [0.13, -0.1, 0]
    support: true
    color: [0.1, 0.1, 0.1]
    mass: 0.12
  - id: keys_1
    label: keys
    shape: box
    size: [0.08, 0.04, 0.025]
    pose: [-0.06, 0.1, 80]
    z: 0.006
    "on": key_bowl
    color: [0.75, 0.75, 0.78]
    mass: 0.09
  - id: keys_2
    label: keys
    shape: box
    size: [0.08, 0.04, 0.025]
    pose: [0.25, -0.13, 20]
    color: [0.85, 0.15, 0.15]
    mass: 0.08
  - id: wallet
    label: wallet
    shape: box
    size: [0.11, 0.09, 0.02]
    pose: [-0.3, -0.08, 40]
    color: [0.4, 0.22, 0.1]
    mass: 0.12
  - id: sunglasses_case
    label: sunglasses case
    shape: box
    size: [0.16, 0.065, 0.045]
    pose: [0.3, -0.05, 0]
    color: [0.05, 0.05, 0.05]
    mass: 0.1
  - id: gloves
    label: gloves
    shape: box
    size: [0.22, 0.1, 0.03]
    pose: [-0.05, -0.145, 0]
    color: [0.35, 0.35, 0.38]
    mass: 0.1
    friction: 0.9
  - id: lip_balm
    label: lip balm
    shape: cylinder
    size: [0.02, 0.02, 0.07]
    pose: [0.05, -0.06, 0]
    color: [0.9, 0.55, 0.6]
    mass: 0.02
  - id: lip_balm_2
    label: lip balm
    shape: cylinder
    size: [0.02, 0.02, 0.07]
    pose: [-0.19, -0.03, 0]
    color: [0.3, 0.7, 0.35]
    mass: 0.02
  - id: usb_stick
    label: usb stick
    shape: box
    size: [0.05, 0.02, 0.008]
    pose: [-0.33, 0.13, 0]
    z: 0.008
    "on": valet_tray
    color: [0.1, 0.4, 0.8]
    mass: 0.01
