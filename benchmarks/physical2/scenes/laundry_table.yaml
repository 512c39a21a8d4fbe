name: laundry_table
# A utility-room table after the dryer: an oval sock basket, an empty plastic bin, bottles,
# loose rolled-up socks and two small folded towels.
workspace: {size: [0.80, 0.55]}
objects:
  - id: laundry_basket
    label: basket
    shape: cylinder                # oval wicker basket (elliptic footprint)
    size: [0.34, 0.24, 0.13]
    pose: [-0.20, 0.12, 0]
    support: true
    container: true
    wall: 0.006
    color: [0.76, 0.60, 0.42]
    mass: 0.6
  - id: socks_grey
    label: socks
    shape: ellipsoid               # a rolled-up pair, already in the basket
    size: [0.09, 0.06, 0.05]
    pose: [-0.28, 0.14, 20]
    z: 0.006
    "on": laundry_basket
    color: [0.55, 0.55, 0.55]
    mass: 0.06
  - id: laundry_bin
    label: bin
    shape: box                     # rectangular plastic laundry bin, empty
    size: [0.30, 0.22, 0.20]
    pose: [0.22, 0.14, 0]
    support: true
    container: true
    wall: 0.005
    color: [0.55, 0.75, 0.90]
    mass: 0.8
  - id: detergent
    label: detergent
    shape: box                     # liquid detergent jug, standing, half full
    size: [0.10, 0.07, 0.24]
    pose: [0.28, -0.15, 0]
    color: [0.95, 0.50, 0.10]
    mass: 1.2
    friction: 0.5
  - id: softener
    label: softener
    shape: cylinder                # fabric softener bottle, standing
    size: [0.075, 0.075, 0.22]
    pose: [0.13, -0.16, 0]
    color: [0.95, 0.60, 0.80]
    mass: 0.9
    friction: 0.5
  - id: socks_white
    label: socks
    shape: ellipsoid
    size: [0.09, 0.06, 0.05]
    pose: [-0.03, -0.09, 0]
    color: [0.97, 0.97, 0.97]
    mass: 0.06
  - id: socks_black
    label: socks
    shape: ellipsoid
    size: [0.09, 0.06, 0.05]
    pose: [-0.16, -0.07, 30]
    color: [0.08, 0.08, 0.08]
    mass: 0.06
  - id: hand_towel
    label: hand towel
    shape: box                     # folded hand towel
    size: [0.20, 0.10, 0.04]
    pose: [-0.27, -0.20, 0]
    color: [0.20, 0.45, 0.70]
    mass: 0.15
  - id: washcloth
    label: washcloth
    shape: box                     # folded washcloth
    size: [0.13, 0.10, 0.025]
    pose: [-0.04, -0.21, 0]
    color: [0.95, 0.95, 0.80]
    mass: 0.05
