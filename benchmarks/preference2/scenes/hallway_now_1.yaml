name: hallway_now_1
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
  - id: wallet
    label: wallet
    shape: box
    size: [0.11, 0.09, 0.02]
    pose: [-0.32, -0.11, 15]
    color: [0.4, 0.22, 0.1]
    mass: 0.12
  - id: phone
    label: phone
    shape: box
    size: [0.15, 0.072, 0.008]
    pose: [-0.21, -0.12, 90]
    color: [0.2, 0.2, 0.22]
    mass: 0.19
  - id: lip_balm
    label: lip balm
    shape: cylinder
    size: [0.02, 0.02, 0.07]
    pose: [-0.13, -0.03, 0]
    color: [0.9, 0.55, 0.6]
    mass: 0.02
  - id: sunglasses_case
    label: sunglasses case
    shape: box
    size: [0.16, 0.065, 0.045]
    pose: [-0.04, -0.16, 0]
    color: [0.05, 0.05, 0.05]
    mass: 0.1
  - id: keys_1
    label: keys
    shape: box
    size: [0.08, 0.04, 0.025]
    pose: [0.085, 0.095, 80]
    color: [0.75, 0.75, 0.78]
    mass: 0.09
  - id: earbuds
    label: earbuds case
    shape: box
    size: [0.06, 0.05, 0.025]
    pose: [0.22, -0.175, 0]
    color: [0.97, 0.97, 0.97]
    mass: 0.05
  - id: dog_leash
    label: dog leash
    shape: ellipsoid
    size: [0.13, 0.1, 0.04]
    pose: [0.33, -0.13, 0]
    color: [0.8, 0.1, 0.1]
    mass: 0.15
