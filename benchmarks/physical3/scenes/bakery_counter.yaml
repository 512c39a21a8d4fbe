name: bakery_counter
workspace: {size: [0.80, 0.55]}
objects:
  - {id: display_tray, label: tray, shape: box, size: [0.30, 0.22, 0.02], pose: [-0.24, 0.13, 0], support: true, container: true, wall: 0.004, color: [0.75, 0.75, 0.78], mass: 0.6}
  - {id: croissant_1, label: croissant, shape: ellipsoid, size: [0.13, 0.06, 0.05], pose: [-0.24, 0.18, 0], z: 0.004, "on": display_tray, color: [0.85, 0.6, 0.3], mass: 0.06}
  - {id: croissant_2, label: croissant, shape: ellipsoid, size: [0.13, 0.06, 0.05], pose: [-0.24, 0.08, 0], z: 0.004, "on": display_tray, color: [0.85, 0.6, 0.3], mass: 0.06}
  - {id: cookie_tin, label: cookie tin, shape: box, size: [0.12, 0.12, 0.06], pose: [-0.015, 0.17, 0], support: true, container: true, wall: 0.003, color: [0.2, 0.3, 0.7], mass: 0.25}
  - {id: bread_basket, label: bread basket, shape: cylinder, size: [0.26, 0.18, 0.09], pose: [0.25, 0.15, 0], support: true, container: true, wall: 0.008, color: [0.6, 0.42, 0.22], mass: 0.3}
  - {id: cake_tin, label: cake tin, shape: cylinder, size: [0.20, 0.20, 0.07], pose: [-0.27, -0.15, 0], support: true, container: true, wall: 0.004, color: [0.7, 0.7, 0.72], mass: 0.35}
  - {id: cake_box, label: cake box, shape: box, size: [0.24, 0.22, 0.10], pose: [0.26, -0.14, 0], color: [1.0, 1.0, 1.0], mass: 0.9}
  - {id: paper_bag, label: paper bag, shape: box, size: [0.22, 0.13, 0.002], pose: [-0.03, -0.17, 0], support: true, color: [0.8, 0.7, 0.55], mass: 0.01}
  - {id: roll_1, label: roll, shape: ellipsoid, size: [0.09, 0.07, 0.05], pose: [-0.09, -0.17, 0], z: 0.002, "on": paper_bag, color: [0.8, 0.55, 0.3], mass: 0.05}
  - {id: roll_2, label: roll, shape: ellipsoid, size: [0.09, 0.07, 0.05], pose: [0.07, 0.065, 0], color: [0.8, 0.55, 0.3], mass: 0.05}
  - {id: cupcake_1, label: cupcake, shape: cylinder, size: [0.06, 0.06, 0.07], pose: [-0.10, -0.02, 0], color: [1.0, 0.6, 0.75], mass: 0.06}
  - {id: cupcake_2, label: cupcake, shape: cylinder, size: [0.06, 0.06, 0.07], pose: [-0.02, -0.02, 0], color: [1.0, 0.6, 0.75], mass: 0.06}
  - {id: cupcake_3, label: cupcake, shape: cylinder, size: [0.06, 0.06, 0.07], pose: [0.06, -0.02, 0], color: [1.0, 0.6, 0.75], mass: 0.06}
  - {id: tongs, label: tongs, shape: box, size: [0.20, 0.03, 0.02], pose: [0.0, -0.255, 0], color: [0.75, 0.75, 0.78], mass: 0.08}
