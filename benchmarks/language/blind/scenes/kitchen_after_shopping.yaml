# Kitchen counter right after unpacking the shopping bags.
name: kitchen_after_shopping
workspace: {size: [0.80, 0.55]}
objects:
  - id: fruit_bowl
    label: fruit bowl
    shape: cylinder
    size: [0.28, 0.28, 0.10]
    pose: [0.25, 0.13, 0]
    support: true
    container: true
    wall: 0.008
    color: [0.85, 0.85, 0.80]
    mass: 0.80
  - id: olive_oil
    label: olive oil
    shape: cylinder
    size: [0.06, 0.06, 0.28]
    pose: [0.04, 0.22, 0]
    stackable: false
    color: [0.30, 0.45, 0.15]     # green glass bottle
    mass: 0.90
  - id: milk
    label: milk
    shape: box
    size: [0.075, 0.075, 0.20]
    pose: [-0.08, 0.21, 0]
    color: [0.97, 0.97, 0.97]     # white carton
    mass: 1.05
  - id: bread
    label: bread
    shape: box
    size: [0.24, 0.10, 0.10]
    pose: [-0.27, 0.21, 0]
    color: [0.80, 0.60, 0.35]     # loaf in a paper bag
    mass: 0.40
  - id: egg_box
    label: egg box
    shape: box
    size: [0.16, 0.10, 0.07]
    pose: [-0.29, 0.03, 0]
    color: [0.70, 0.70, 0.65]
    mass: 0.40
  - id: cream_cheese
    label: cream cheese
    shape: cylinder
    size: [0.095, 0.095, 0.06]
    pose: [-0.10, 0.00, 0]
    color: [0.85, 0.88, 0.95]     # silver-blue tub
    mass: 0.20
  - id: jam
    label: jar of jam
    shape: cylinder
    size: [0.07, 0.07, 0.10]
    pose: [-0.30, -0.09, 0]
    color: [0.65, 0.05, 0.15]
    mass: 0.45
  - id: apple_1
    label: apple
    shape: ellipsoid
    size: [0.075, 0.075, 0.07]
    pose: [0.00, 0.01, 0]
    color: [0.80, 0.10, 0.10]     # red
    mass: 0.18
  - id: apple_2
    label: apple
    shape: ellipsoid
    size: [0.075, 0.075, 0.07]
    pose: [0.08, -0.17, 0]
    color: [0.80, 0.10, 0.10]     # red
    mass: 0.18
  - id: apple_3
    label: apple
    shape: ellipsoid
    size: [0.075, 0.075, 0.07]
    pose: [0.18, -0.08, 0]
    color: [0.45, 0.80, 0.20]     # green
    mass: 0.18
  - id: banana
    label: banana
    shape: ellipsoid
    size: [0.18, 0.04, 0.04]
    pose: [0.28, -0.17, 15]
    color: [0.98, 0.85, 0.20]
    mass: 0.12
  - id: tin_1
    label: tin
    shape: cylinder
    size: [0.075, 0.075, 0.11]
    pose: [0.36, -0.06, 0]
    color: [0.85, 0.15, 0.10]     # chopped tomatoes, red label
    mass: 0.45
  - id: tin_2
    label: tin
    shape: cylinder
    size: [0.07, 0.07, 0.08]
    pose: [-0.10, -0.21, 0]
    color: [0.15, 0.45, 0.75]     # beans, blue label, shorter
    mass: 0.30
  - id: knife
    label: bread knife
    shape: box
    size: [0.24, 0.03, 0.02]
    pose: [-0.27, -0.22, 0]
    color: [0.75, 0.75, 0.78]
    mass: 0.12
