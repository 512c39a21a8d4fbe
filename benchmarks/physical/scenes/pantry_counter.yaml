name: pantry_counter
# Unpacking shopping on a kitchen counter: a wicker basket, a saucepan, an open
# cardboard box and an oval baking dish along the back; bottles, mugs, a cup and
# vegetables in front.
workspace: {size: [0.80, 0.55]}
objects:
  - id: basket
    label: basket
    shape: box
    size: [0.25, 0.18, 0.10]          # rectangular wicker basket, 10 cm deep
    pose: [-0.25, 0.15, 0]
    support: true
    container: true
    wall: 0.006
    color: [0.72, 0.55, 0.33]
    mass: 0.45
  - id: pot
    label: pot
    shape: cylinder
    size: [0.16, 0.16, 0.10]          # saucepan, handle ignored
    pose: [0.00, 0.16, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.60, 0.62, 0.65]
    mass: 0.90
  - id: box
    label: box
    shape: box
    size: [0.15, 0.15, 0.08]          # open square cardboard box
    pose: [0.27, 0.17, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.76, 0.60, 0.42]
    mass: 0.15
  - id: dish
    label: dish
    shape: cylinder
    size: [0.24, 0.15, 0.05]          # oval baking dish
    pose: [0.27, -0.185, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.96, 0.95, 0.90]
    mass: 0.80
  - id: ketchup
    label: ketchup bottle
    shape: cylinder
    size: [0.06, 0.06, 0.20]
    pose: [-0.33, -0.02, 0]
    color: [0.80, 0.05, 0.05]
    mass: 0.50
  - id: mustard
    label: mustard bottle
    shape: cylinder
    size: [0.055, 0.055, 0.19]
    pose: [-0.25, -0.02, 0]
    color: [0.95, 0.80, 0.10]
    mass: 0.40
  - id: mug_red
    label: mug
    shape: cylinder
    size: [0.085, 0.085, 0.095]
    pose: [-0.12, 0.00, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.85, 0.15, 0.15]
    mass: 0.32
  - id: mug_green
    label: mug
    shape: cylinder
    size: [0.085, 0.085, 0.095]
    pose: [-0.02, 0.00, 0]
    support: true
    container: true
    wall: 0.004
    color: [0.20, 0.60, 0.25]
    mass: 0.32
  - id: onion
    label: onion
    shape: ellipsoid
    size: [0.075, 0.075, 0.07]
    pose: [0.10, -0.02, 0]
    color: [0.75, 0.55, 0.30]
    mass: 0.15
  - id: potato_1
    label: potato
    shape: ellipsoid
    size: [0.09, 0.06, 0.05]
    pose: [-0.34, -0.21, 10]
    color: [0.75, 0.62, 0.40]
    mass: 0.17
  - id: potato_2
    label: potato
    shape: ellipsoid
    size: [0.09, 0.06, 0.05]
    pose: [-0.235, -0.21, -15]
    color: [0.75, 0.62, 0.40]
    mass: 0.17
  - id: cup
    label: cup
    shape: cylinder
    size: [0.075, 0.075, 0.08]        # small tea cup
    pose: [-0.13, -0.20, 0]
    support: true
    container: true
    wall: 0.003
    color: [0.98, 0.98, 0.98]
    mass: 0.18
  - id: egg
    label: egg
    shape: ellipsoid
    size: [0.06, 0.045, 0.045]
    pose: [-0.05, -0.21, 0]
    color: [0.90, 0.80, 0.65]
    mass: 0.06
  - id: tea_box
    label: tea box
    shape: box
    size: [0.13, 0.07, 0.065]
    pose: [0.05, -0.20, 0]
    color: [0.20, 0.45, 0.30]
    mass: 0.10
